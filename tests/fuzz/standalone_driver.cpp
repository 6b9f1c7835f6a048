// Runs a fuzz target without libFuzzer, for every build and CTest: each seed as it is,
// then a fixed number of seeded mutations of the seeds (bit flips, interesting bytes and
// numbers, cut, copied and repeated chunks), so a run is reproducible from its seed.
//   TARGET [--iterations N] [--seed S] SEED_FILE_OR_DIR...
// A finding crashes the process (an escaping exception, a signal, a sanitizer under
// scripts/test sanitize); otherwise it prints how many inputs ran.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using Bytes = std::vector<std::uint8_t>;

struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(next() % n) : 0; }
};

const char* const kTokens[] = {"1e400", "-1e400", "1e-400", "-0", "nan", "inf", "0", "-1",
                               "99999999999999999999", "null", "[]", "{}", "\"\"", "true",
                               "\xef\xbb\xbf", "\r\n", ",,", "\"a\":", "1D+03", "\t"};
const std::uint8_t kBytes[] = {0, 0xff, 0x7f, 0x80, '"', '{', '}', '[', ']', ',', ':', '-', '.',
                               'e', '9', '\n', ' ', '\\'};

void mutate(Bytes& b, Rng& r, const std::vector<Bytes>& seeds) {
  const int n = 1 + static_cast<int>(r.below(4));
  for (int k = 0; k < n; ++k) {
    const std::size_t at = r.below(b.size() + 1);
    switch (r.below(7)) {
      case 0:
        if (!b.empty()) b[r.below(b.size())] ^= static_cast<std::uint8_t>(1u << r.below(8));
        break;
      case 1:
        if (!b.empty()) b[r.below(b.size())] = kBytes[r.below(std::size(kBytes))];
        break;
      case 2: {
        const std::string t = kTokens[r.below(std::size(kTokens))];
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), t.begin(), t.end());
        break;
      }
      case 3:
        if (at < b.size()) b.erase(b.begin() + static_cast<std::ptrdiff_t>(at),
                                   b.begin() + static_cast<std::ptrdiff_t>(std::min(b.size(), at + 1 + r.below(32))));
        break;
      case 4:
        b.resize(at);
        break;
      case 5: {  // a chunk of this or another seed copied in
        const Bytes& src = seeds[r.below(seeds.size())];
        if (src.empty()) break;
        const std::size_t from = r.below(src.size()), len = 1 + r.below(std::min<std::size_t>(64, src.size() - from));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), src.begin() + static_cast<std::ptrdiff_t>(from),
                 src.begin() + static_cast<std::ptrdiff_t>(from + len));
        break;
      }
      default: {  // a digit replaced by a run of digits (huge counts, long numbers)
        for (std::size_t i = at; i < b.size(); ++i)
          if (b[i] >= '0' && b[i] <= '9') {
            b.insert(b.begin() + static_cast<std::ptrdiff_t>(i), 1 + r.below(12), '9');
            break;
          }
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  long iterations = 2000;
  std::uint64_t seed = 20261217;
  std::vector<Bytes> seeds;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--iterations" && i + 1 < argc) {
      iterations = std::atol(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else {
      std::vector<std::filesystem::path> files;
      if (std::filesystem::is_directory(a)) {
        for (const auto& e : std::filesystem::directory_iterator(a)) files.push_back(e.path());
        std::sort(files.begin(), files.end());
      } else {
        files.emplace_back(a);
      }
      for (const auto& f : files) {
        std::ifstream in(f, std::ios::binary);
        if (!in) {
          std::fprintf(stderr, "cannot read seed %s\n", f.c_str());
          return 2;
        }
        seeds.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      }
    }
  }
  if (seeds.empty()) {
    std::fprintf(stderr, "usage: %s [--iterations N] [--seed S] SEED_FILE_OR_DIR...\n", argv[0]);
    return 2;
  }
  for (const Bytes& s : seeds) LLVMFuzzerTestOneInput(s.data(), s.size());
  Rng r{seed | 1};
  for (long i = 0; i < iterations; ++i) {
    Bytes b = seeds[r.below(seeds.size())];
    mutate(b, r, seeds);
    LLVMFuzzerTestOneInput(b.data(), b.size());
  }
  std::printf("%s: %zu seeds and %ld mutations, no finding\n", argv[0], seeds.size(), iterations);
  return 0;
}
