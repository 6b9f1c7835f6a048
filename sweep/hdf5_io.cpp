#include "sweep/hdf5_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace broach::sweep::h5 {
namespace fs = std::filesystem;

// ---- errors ---------------------------------------------------------------------------

void require_free_space(const fs::path& file, std::uintmax_t need, const std::string& what,
                        const std::string& then) {
  std::error_code ec;
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const fs::space_info sp = fs::space(dir, ec);
  if (ec || sp.available >= need) return;
  const auto mb = [](std::uintmax_t b) { return std::to_string((b + (1u << 19)) >> 20) + " MB"; };
  throw StoreError(what + ": disk full (No space left on device): about " + mb(need) +
                       " needed, " + mb(sp.available) + " free" + then,
                   true);
}

namespace {
herr_t collect_error(unsigned n, const H5E_error2_t* e, void* data) {
  auto* out = static_cast<std::string*>(data);
  if (n < 4 && e->desc && *e->desc) *out += std::string(out->empty() ? "" : "; ") + e->desc;
  return 0;
}

}  // namespace

void fail(const std::string& what) {
  const int err = errno;
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_error, &detail);
  H5Eclear2(H5E_DEFAULT);
  const bool full = err == ENOSPC || err == EDQUOT || detail.find("No space") != std::string::npos;
  std::string msg = what;
  if (full)
    msg += ": disk full (No space left on device)";
  else if (err != 0)
    msg += std::string(": ") + std::strerror(err);
  if (!detail.empty()) msg += " [HDF5: " + detail + "]";
  throw StoreError(msg, full);
}

std::string object_name(hid_t obj) {
  const ssize_t n = H5Iget_name(obj, nullptr, 0);
  if (n <= 0) return "?";
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  H5Iget_name(obj, s.data(), s.size());
  s.resize(static_cast<std::size_t>(n));
  return s;
}

void bad_layout(hid_t obj, const std::string& what) {
  H5Eclear2(H5E_DEFAULT);
  std::string file = "?";
  if (const ssize_t n = H5Fget_name(obj, nullptr, 0); n > 0) {
    file.assign(static_cast<std::size_t>(n) + 1, '\0');
    H5Fget_name(obj, file.data(), file.size());
    file.resize(static_cast<std::size_t>(n));
  }
  throw InputError(file, what);
}

void require_stored(hid_t d) {
  Id space(H5Dget_space(d), H5Sclose);
  Id dcpl(H5Dget_create_plist(d), H5Pclose);
  Id type(H5Dget_type(d), H5Tclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (!space.ok() || !dcpl.ok() || !type.ok() || rank < 0)
    fail("reading the shape of " + object_name(d));
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  std::string shape;
  for (hsize_t v : dims) shape += (shape.empty() ? "" : " x ") + std::to_string(v);
  const hssize_t points = H5Sget_simple_extent_npoints(space);
  if (points <= 0) return;
  const H5D_layout_t layout = H5Pget_layout(dcpl);
  if (layout == H5D_CHUNKED) {
    std::vector<hsize_t> chunk(dims.size());
    if (H5Pget_chunk(dcpl, rank, chunk.data()) != rank)
      fail("reading the chunks of " + object_name(d));
    hsize_t expected = 1;
    for (std::size_t i = 0; i < dims.size(); ++i)
      expected *= (dims[i] + chunk[i] - 1) / std::max<hsize_t>(chunk[i], 1);
    hsize_t stored = 0;
    if (H5Dget_num_chunks(d, space, &stored) < 0) fail("counting the chunks of " + object_name(d));
    if (stored < expected)
      bad_layout(d, "dataset " + object_name(d) + " is declared " + shape +
                        " but holds data for only " + std::to_string(stored) + " of its " +
                        std::to_string(expected) + " chunks: not a file broach wrote whole");
  } else if (layout == H5D_CONTIGUOUS) {
    const hsize_t need = static_cast<hsize_t>(points) * H5Tget_size(type);
    if (H5Dget_storage_size(d) < need)
      bad_layout(d, "dataset " + object_name(d) + " is declared " + shape +
                        " but the file holds only " + std::to_string(H5Dget_storage_size(d)) +
                        " of its " + std::to_string(need) + " bytes");
  }
}

Id checked(hid_t id, herr_t (*close)(hid_t), const std::string& what) {
  if (id < 0) fail(what);
  return Id(id, close);
}
void check(herr_t r, const std::string& what) {
  if (r < 0) fail(what);
}
Id create_root_group(hid_t file, const char* name) {
  return checked(H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                 std::string("creating /") + name);
}

Id string_type() {
  Id t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

// ---- attributes -----------------------------------------------------------------------

void attr_string(hid_t obj, const char* name, const std::string& value) {
  Id type = string_type();
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id a = checked(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                 std::string("creating attribute ") + name);
  const char* p = value.c_str();
  check(H5Awrite(a, type, &p), std::string("writing attribute ") + name);
}
void attr_double(hid_t obj, const char* name, double v) {
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id a = checked(H5Acreate2(obj, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                 std::string("creating attribute ") + name);
  check(H5Awrite(a, H5T_NATIVE_DOUBLE, &v), std::string("writing attribute ") + name);
}
void attr_int(hid_t obj, const char* name, long long v) {
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id a = checked(H5Acreate2(obj, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                 std::string("creating attribute ") + name);
  check(H5Awrite(a, H5T_NATIVE_LLONG, &v), std::string("writing attribute ") + name);
}

std::optional<std::string> get_attr_string(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return std::nullopt;
  Id a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!a.ok()) return std::nullopt;
  Id type = string_type();
  char* p = nullptr;
  if (H5Aread(a, type, &p) < 0) return std::nullopt;
  std::string s = p ? p : "";
  Id space(H5Aget_space(a), H5Sclose);
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, &p);
  return s;
}
double get_attr_double(hid_t obj, const char* name, double fallback) {
  if (H5Aexists(obj, name) <= 0) return fallback;
  Id a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  double v = fallback;
  if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) return fallback;
  return v;
}
long long get_attr_int(hid_t obj, const char* name, long long fallback) {
  if (H5Aexists(obj, name) <= 0) return fallback;
  Id a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  long long v = fallback;
  if (H5Aread(a, H5T_NATIVE_LLONG, &v) < 0) return fallback;
  return v;
}

// ---- datasets -------------------------------------------------------------------------

void dataset_string(hid_t loc, const char* name, const std::string& value) {
  Id type = string_type();
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id d = checked(H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 H5Dclose, std::string("creating ") + name);
  const char* p = value.c_str();
  check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), std::string("writing ") + name);
}
std::string read_dataset_string(hid_t loc, const char* name) {
  if (H5Lexists(loc, name, H5P_DEFAULT) <= 0) return {};
  Id d(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose);
  if (!d.ok()) return {};
  Id type = string_type();
  char* p = nullptr;
  if (H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) < 0) return {};
  std::string s = p ? p : "";
  Id space(H5Dget_space(d), H5Sclose);
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, &p);
  return s;
}

void column_strings(hid_t loc, const char* name, const std::vector<std::string>& v) {
  Id type = string_type();
  const hsize_t n = v.size();
  Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Id d = checked(H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 H5Dclose, std::string("creating column ") + name);
  std::vector<const char*> p;
  for (const auto& s : v) p.push_back(s.c_str());
  if (n)
    check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()),
          std::string("writing column ") + name);
}
std::vector<std::string> read_strings(hid_t loc, const char* name) {
  std::vector<std::string> out;
  if (H5Lexists(loc, name, H5P_DEFAULT) <= 0) return out;
  Id d(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail(std::string("opening ") + name);
  require_stored(d);
  Id space(H5Dget_space(d), H5Sclose);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  if (!n) return out;
  Id type = string_type();
  std::vector<char*> p(n, nullptr);
  if (H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) < 0)
    fail(std::string("reading ") + name);
  for (char* s : p) out.emplace_back(s ? s : "");
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, p.data());
  return out;
}
void dataset_doubles(hid_t loc, const char* name, const std::vector<hsize_t>& dims,
                     const double* data) {
  Id space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Id d =
      checked(H5Dcreate2(loc, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              H5Dclose, std::string("creating ") + name);
  hsize_t n = 1;
  for (hsize_t v : dims) n *= v;
  if (n)
    check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          std::string("writing ") + name);
}

std::vector<double> read_doubles(hid_t loc, const char* name, std::vector<hsize_t>& dims) {
  dims.clear();
  if (H5Lexists(loc, name, H5P_DEFAULT) <= 0) return {};
  Id d(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail(std::string("opening ") + name);
  Id space(H5Dget_space(d), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail(std::string("reading the shape of ") + name);
  dims.resize(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  require_stored(d);
  std::vector<double> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (!out.empty() && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(std::string("reading ") + name);
  return out;
}

void fsync_path(const fs::path& p, bool directory, const std::string& what) {
  const int fd = ::open(p.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) {
    errno = errno ? errno : EIO;
    fail("opening " + p.string() + " to flush it (" + what + ")");
  }
  errno = 0;
  const int r = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (r != 0) {
    errno = err;
    fail("flushing " + p.string() + " to disk (" + what + ")");
  }
}

void rename_durably(const fs::path& from, const fs::path& to) {
  fsync_path(from, false, "commit");
  errno = 0;
  if (std::rename(from.c_str(), to.c_str()) != 0)
    fail("renaming " + from.string() + " to " + to.string());
  fsync_path(to.parent_path().empty() ? fs::path(".") : to.parent_path(), true, "commit");
}

Id open_read(const fs::path& p) {
  return Id(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
}

void read_trace(hid_t run_group, RunRecord& r, const std::string& run) {
  Id d(H5Dopen2(run_group, "trace", H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail("opening the trace of run " + run);
  Id space(H5Dget_space(d), H5Sclose);
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(space) != 2)
    bad_layout(d, "dataset " + object_name(d) + " (the trace of run " + run + ") is not 2-D");
  H5Sget_simple_extent_dims(space, dims, nullptr);
  require_stored(d);
  r.rows = dims[0];
  r.channels = dims[1];
  r.trace.resize(r.rows * r.channels);
  if (!r.trace.empty() &&
      H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, r.trace.data()) < 0)
    fail("reading the trace of run " + run);
}

}  // namespace broach::sweep::h5
