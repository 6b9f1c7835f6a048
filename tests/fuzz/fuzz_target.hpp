#pragma once
// Helpers of the fuzz targets (one parser each, tests/fuzz/*_fuzz.cpp). A target takes
// arbitrary bytes; bad input must come back as broach's InputError, the one-line-per-
// problem message a user sees. Any other exception escapes (std::terminate), and a crash
// or a sanitizer report stops the fuzzer: each is a finding.
//
// The same target links either with libFuzzer (scripts/fuzz: clang, -fsanitize=fuzzer,
// address, undefined) or with standalone_driver.cpp (every build: the seed corpus and a
// bounded number of seeded mutations of it, run by CTest).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "solver/core/input_error.hpp"

namespace broach::fuzz {

/// Runs `parse`; InputError is the expected answer to bad input and is swallowed.
template <class F>
void expect_only_input_errors(F&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  }
}

/// The bytes written to this process's own scratch file with extension `ext`, for the
/// parsers that read files; returns its path.
inline std::string scratch_file(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  const std::string path = "/tmp/broach-fuzz-" + std::to_string(::getpid()) + ext;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace broach::fuzz
