#include "sweep/store_outcomes.hpp"

#include <hdf5.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "sweep/hdf5_io.hpp"
#include "sweep/lock.hpp"

namespace broach::sweep {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The sweep's HDF5 helpers (hdf5_io.hpp), under the names this file uses.
using h5::fail;
using H5Handle = h5::Id;
H5Handle must(hid_t id, herr_t (*close)(hid_t), const std::string& what) {
  return h5::checked(id, close, what);
}
void must(herr_t r, const std::string& what) { h5::check(r, what); }
H5Handle vlen_string() { return h5::string_type(); }

// ---- columns ----------------------------------------------------------------------------

void put_strings(hid_t g, const std::string& name, const std::vector<std::string>& v) {
  h5::column_strings(g, name.c_str(), v);
}
template <class T>
void put_numbers(hid_t g, const std::string& name, const std::vector<T>& v, hid_t file_type,
                 hid_t mem_type) {
  h5::column_numbers(g, name.c_str(), v, file_type, mem_type);
}
void put_attr(hid_t obj, const char* name, const std::string& value) {
  if (H5Aexists(obj, name) > 0)
    must(H5Adelete(obj, name), std::string("replacing attribute ") + name);
  h5::attr_string(obj, name, value);
}

std::size_t column_length(hid_t g, const std::string& name) {
  H5Handle d(H5Dopen2(g, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail("opening summary column " + name);
  H5Handle space(H5Dget_space(d), H5Sclose);
  return static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
}
// A summary column must exist (h5::read_* return empty for an absent one).
void require_column(hid_t g, const std::string& name) {
  if (H5Lexists(g, name.c_str(), H5P_DEFAULT) <= 0) fail("opening summary column " + name);
}
std::vector<std::string> get_strings(hid_t g, const std::string& name) {
  require_column(g, name);
  return h5::read_strings(g, name.c_str());
}
template <class T>
std::vector<T> get_numbers(hid_t g, const std::string& name, hid_t mem_type) {
  require_column(g, name);
  return h5::read_numbers<T>(g, name.c_str(), mem_type);
}
std::string get_attr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return {};
  H5Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  H5Handle type = vlen_string();
  char* p = nullptr;
  if (!a.ok() || H5Aread(a, type, &p) < 0) return {};
  std::string s = p ? p : "";
  H5Handle space(H5Aget_space(a), H5Sclose);
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, &p);
  return s;
}

// Column order as written (and as listed in docs/maps.md).
const char* const kStringColumns[] = {"surf", "broach", "broach_side", "classify_message"};
const char* const kDoubleColumns[] = {
    "max_heading_dev_deg",    "broach_time_s",  "mean_speed_vs_celerity_pct",
    "mean_speed_vs_calm_pct", "mean_speed_mps", "peak_speed_over_celerity",
    "xi_over_lambda",         "celerity_mps",   "calm_speed_mps"};

std::vector<std::string>& string_column(OutcomeColumns& c, std::size_t i) {
  std::vector<std::string>* cols[] = {&c.surf, &c.broach, &c.broach_side, &c.classify_message};
  return *cols[i];
}
std::vector<double>& double_column(OutcomeColumns& c, std::size_t i) {
  std::vector<double>* cols[] = {
      &c.max_heading_dev_deg,    &c.broach_time_s,  &c.mean_speed_vs_celerity_pct,
      &c.mean_speed_vs_calm_pct, &c.mean_speed_mps, &c.peak_speed_over_celerity,
      &c.xi_over_lambda,         &c.celerity_mps,   &c.calm_speed_mps};
  return *cols[i];
}

}  // namespace

OutcomeColumns OutcomeColumns::unlabelled(std::size_t n) {
  OutcomeColumns c;
  for (std::size_t i = 0; i < std::size(kStringColumns); ++i) string_column(c, i).assign(n, "");
  for (std::size_t i = 0; i < std::size(kDoubleColumns); ++i) double_column(c, i).assign(n, kNaN);
  c.wave_encounters.assign(n, -1);
  return c;
}

const std::vector<std::string>& outcome_column_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v(std::begin(kStringColumns), std::end(kStringColumns));
    v.insert(v.end(), std::begin(kDoubleColumns), std::end(kDoubleColumns));
    v.emplace_back("wave_encounters");
    return v;
  }();
  return names;
}

void write_outcomes(const fs::path& out, const OutcomeColumns& columns_in) {
  quiet_hdf5();
  OutcomeColumns columns = columns_in;  // the accessors below need a mutable object
  const std::size_t n = columns.size();
  for (std::size_t i = 0; i < std::size(kStringColumns); ++i)
    if (string_column(columns, i).size() != n)
      throw StoreError(std::string("outcome column ") + kStringColumns[i] + " has the wrong length",
                       false);
  for (std::size_t i = 0; i < std::size(kDoubleColumns); ++i)
    if (double_column(columns, i).size() != n)
      throw StoreError(std::string("outcome column ") + kDoubleColumns[i] + " has the wrong length",
                       false);
  if (columns.wave_encounters.size() != n)
    throw StoreError("outcome column wave_encounters has the wrong length", false);

  const OutputLock lock(StorePaths{out}.lock());
  const fs::path tmp = out.string() + ".outcomes.tmp";
  try {
    // The copy and the outcome columns (a few hundred bytes a run) with HDF5's overhead.
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(out, ec);
    const std::uintmax_t need = (ec ? 0 : size + size / 10) + (1u << 20);
    const std::string what = "writing the outcomes into " + out.string();
    const std::string kept = "; " + out.string() + " is unchanged";
    h5::require_free_space(out, need, what, kept);
    errno = 0;
    fs::copy_file(out, tmp, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      const int copy_error = ec.value();
      fs::remove(tmp, ec);
      h5::require_free_space(out, need, what, kept);  // a copy that ran out of room says EIO
      errno = copy_error;
      fail("copying " + out.string() + " to " + tmp.string());
    }
    errno = 0;
    H5Handle f =
        must(H5Fopen(tmp.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "opening " + tmp.string());
    {
      H5Handle g =
          must(H5Gopen2(f, "summary", H5P_DEFAULT), H5Gclose, out.string() + " has no /summary");
      const std::size_t rows = column_length(g, "job_id");
      if (rows != n)
        throw StoreError(out.string() + ": " + std::to_string(n) +
                             " outcome rows for a summary of " + std::to_string(rows),
                         false);
      for (const auto& name : outcome_column_names())
        if (H5Lexists(g, name.c_str(), H5P_DEFAULT) > 0)
          must(H5Ldelete(g, name.c_str(), H5P_DEFAULT), "replacing summary column " + name);
      for (std::size_t i = 0; i < std::size(kStringColumns); ++i)
        put_strings(g, kStringColumns[i], string_column(columns, i));
      for (std::size_t i = 0; i < std::size(kDoubleColumns); ++i)
        put_numbers(g, kDoubleColumns[i], double_column(columns, i), H5T_IEEE_F64LE,
                    H5T_NATIVE_DOUBLE);
      put_numbers(g, "wave_encounters", columns.wave_encounters, H5T_STD_I64LE, H5T_NATIVE_LLONG);
      put_attr(g, "classified_utc", columns.classified_utc);
      put_attr(g, "classify_params", columns.params_json);
    }
    f.close_checked("writing " + tmp.string());
    h5::rename_durably(tmp, out);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

std::optional<OutcomeColumns> read_outcomes(const fs::path& out) {
  quiet_hdf5();
  H5Handle f(H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.ok()) fail(out.string() + " is not a readable HDF5 file");
  H5Handle g(H5Gopen2(f, "summary", H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail(out.string() + " has no /summary");
  for (const auto& name : outcome_column_names())
    if (H5Lexists(g, name.c_str(), H5P_DEFAULT) <= 0) return std::nullopt;
  OutcomeColumns c;
  for (std::size_t i = 0; i < std::size(kStringColumns); ++i)
    string_column(c, i) = get_strings(g, kStringColumns[i]);
  for (std::size_t i = 0; i < std::size(kDoubleColumns); ++i)
    double_column(c, i) = get_numbers<double>(g, kDoubleColumns[i], H5T_NATIVE_DOUBLE);
  c.wave_encounters = get_numbers<long long>(g, "wave_encounters", H5T_NATIVE_LLONG);
  c.classified_utc = get_attr(g, "classified_utc");
  c.params_json = get_attr(g, "classify_params");
  const std::size_t rows = column_length(g, "job_id");
  for (const auto& name : outcome_column_names())
    if (column_length(g, name) != rows)
      throw StoreError(out.string() + ": summary column " + name + " has " +
                           std::to_string(column_length(g, name)) + " rows, the summary " +
                           std::to_string(rows),
                       false);
  return c;
}

RunRecord read_run(const RunLocation& loc) {
  quiet_hdf5();
  RunRecord r = loc.meta;
  H5Handle f(H5Fopen(loc.file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.ok()) fail("opening " + loc.file.string());
  H5Handle g(H5Oopen(f, loc.object.c_str(), H5P_DEFAULT), H5Oclose);
  if (!g.ok()) fail("opening run " + loc.meta.job_id + " in " + loc.file.string());
  h5::read_trace(g, r, loc.meta.job_id);
  return r;
}

}  // namespace broach::sweep
