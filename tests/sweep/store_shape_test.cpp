// Results files are checked on open: a format_version this broach does not know, a
// summary column shorter than the jobs, a trace dataset declared larger than the data the
// file holds. Each is refused naming the file and the dataset or attribute (exit 2 from
// the commands), instead of being read silently, past the end of a column, or into an
// allocation of the declared size.
#include <gtest/gtest.h>
#include <hdf5.h>

#include "solver/simulation.hpp"
#include "sweep/store.hpp"
#include "sweep_test_util.hpp"

namespace broach::sweep::test {
namespace {

const std::string kId = "00000000000000a1";

// A compacted one-run store, as a sweep leaves it.
fs::path one_run_store(const fs::path& dir) {
  const RunPoint on_the_grid{"bare", 0.3, 0.06, 1.0, 0.0};  // a Job and its RunRecord share it
  RunRecord r;
  r.point = on_the_grid;
  r.job_id = kId;
  r.status = RunStatus::completed;
  r.end_time_s = 1;
  r.dt_s = 0.1;
  r.steps = 10;
  r.rows = 11;
  r.channels = kChannels;
  r.trace.assign(r.rows * r.channels, 0.0);
  for (std::size_t i = 0; i < r.rows; ++i) r.trace[i * r.channels] = 0.1 * static_cast<double>(i);
  const fs::path out = dir / "store.h5";
  fs::create_directories(StorePaths{out}.parts());
  std::map<std::string, RunLocation> runs{{kId, write_part(StorePaths{out}.parts(), r)}};
  StoreHeader h;
  h.spec_canonical = "{}";
  h.case_text = read_text(kCase);
  h.state = "complete";
  Job j;
  j.point = on_the_grid;
  j.id = kId;
  write_store(out, h, {j}, runs, true);
  fs::remove_all(StorePaths{out}.parts());
  return out;
}

// Opens the store read-write for a test to damage it.
struct Writable {
  hid_t f;
  explicit Writable(const fs::path& p) : f(H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT)) {
    EXPECT_GE(f, 0);
  }
  ~Writable() { H5Fclose(f); }
};

std::string refusal(const fs::path& store, bool traces) {
  try {
    read_store(store, traces);
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].where, store.string());
    return e.issues()[0].message;
  }
  ADD_FAILURE() << "expected InputError";
  return "";
}

TEST(StoreShapes, SummaryColumnShorterThanTheJobsIsRefusedNamingIt) {
  const auto d = scratch();
  const fs::path store = one_run_store(d);
  {
    Writable w(store);
    H5Ldelete(w.f, "summary/Fr", H5P_DEFAULT);
    const hsize_t n = 0;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    H5Dclose(H5Dcreate2(w.f, "summary/Fr", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                        H5P_DEFAULT));
    H5Sclose(space);
  }
  EXPECT_NE(refusal(store, false).find("/summary/Fr has 0 rows"), std::string::npos);
  const auto r = run_broach({"classify", store.string()}, d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("/summary/Fr"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("range_check"), std::string::npos) << r.err;
}

TEST(StoreShapes, TraceDeclaredWithATrillionRowsIsRefusedBeforeAllocating) {
  const auto d = scratch();
  const fs::path store = one_run_store(d);
  {
    Writable w(store);
    const std::string trace = "runs/" + kId + "/trace";
    H5Ldelete(w.f, trace.c_str(), H5P_DEFAULT);
    const hsize_t dims[2] = {1000000000000ULL, static_cast<hsize_t>(kChannels)};
    const hsize_t chunk[2] = {512, static_cast<hsize_t>(kChannels)};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 2, chunk);
    H5Dclose(H5Dcreate2(w.f, trace.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT));
    H5Pclose(dcpl);
    H5Sclose(space);
  }
  EXPECT_LT(fs::file_size(store), 1u << 20);
  const std::string why = refusal(store, true);
  EXPECT_NE(why.find("/runs/" + kId + "/trace is declared 1000000000000 x"), std::string::npos)
      << why;
  const auto r = run_broach({"classify", store.string()}, d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("/runs/" + kId + "/trace"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
}

TEST(StoreShapes, FormatVersionThisBroachDoesNotKnowIsRefused) {
  const auto d = scratch();
  const fs::path store = one_run_store(d);
  {
    Writable w(store);
    H5Adelete(w.f, "format_version");
    const long long v = 99;
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a =
        H5Acreate2(w.f, "format_version", H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_LLONG, &v);
    H5Aclose(a);
    H5Sclose(space);
  }
  EXPECT_NE(refusal(store, false).find("format_version = 99"), std::string::npos);
  for (const char* command : {"classify", "maps"}) {
    std::vector<std::string> args{command, store.string()};
    if (std::string(command) == "maps")
      args.insert(args.end(), {"--out", (d / "maps").string(), "--no-plots"});
    const auto r = run_broach(args, d);
    EXPECT_EQ(r.code, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("format_version"), std::string::npos) << command << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(d / "maps"));
}

}  // namespace
}  // namespace broach::sweep::test
