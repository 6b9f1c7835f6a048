#pragma once
// Small HDF5 helpers shared by the sweep's results store (store.cpp) and the hydrodynamic
// database files (hydro_database_store.cpp): identifiers closed at scope exit, scalar
// attributes, string and number datasets, and the durable commit (fsync + rename). Every
// failure throws StoreError (disk full told apart), with HDF5's own message.
#include <hdf5.h>

#include <cerrno>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "solver/core/input_error.hpp"
#include "sweep/store.hpp"

namespace broach::sweep::h5 {

/// Throws StoreError for `what`, with errno's and HDF5's explanation.
[[noreturn]] void fail(const std::string& what);

/// Throws a disk-full StoreError, "<what>: disk full (No space left on device): about N MB
/// needed, M MB free<then>", unless the folder that holds (or will hold) `file` has `need`
/// bytes available; nothing if its free space cannot be read.
void require_free_space(const std::filesystem::path& file, std::uintmax_t need,
                        const std::string& what, const std::string& then = "");

/// A file whose layout is not what this reader knows (a version it does not read, a
/// column of the wrong length, a dataset whose declared shape the file holds no data
/// for): bad input, exit 2. Throws InputError naming the file, with `what` naming the
/// dataset or attribute.
[[noreturn]] void bad_layout(hid_t obj, const std::string& what);

/// The dataset's full name in its file ("/runs/<id>/trace").
std::string object_name(hid_t obj);

/// bad_layout unless the data of every element `dataset` declares is in the file: all its
/// chunks written (chunked) or its whole extent allocated (contiguous). Checked before a
/// read allocates memory for the declared shape.
void require_stored(hid_t dataset);

/// Closes an HDF5 identifier with the right function when it goes out of scope.
class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  ~Id() { reset(); }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }
  /// Closes now and reports failure (a file's close is where buffered writes fail).
  void close_checked(const std::string& what) {
    if (id_ < 0) return;
    errno = 0;
    const herr_t r = close_(id_);
    id_ = -1;
    if (r < 0) fail(what);
  }
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

Id checked(hid_t id, herr_t (*close)(hid_t), const std::string& what);
void check(herr_t r, const std::string& what);
Id string_type();  ///< variable-length UTF-8
/// A new group `name` in the file's root `file`; StoreError "creating /<name>" if it fails.
Id create_root_group(hid_t file, const char* name);

void attr_string(hid_t obj, const char* name, const std::string& value);
void attr_double(hid_t obj, const char* name, double v);
void attr_int(hid_t obj, const char* name, long long v);
std::optional<std::string> get_attr_string(hid_t obj, const char* name);
double get_attr_double(hid_t obj, const char* name, double fallback = 0);
long long get_attr_int(hid_t obj, const char* name, long long fallback = 0);

void dataset_string(hid_t loc, const char* name, const std::string& value);
std::string read_dataset_string(hid_t loc, const char* name);  ///< empty if absent
void column_strings(hid_t loc, const char* name, const std::vector<std::string>& v);
std::vector<std::string> read_strings(hid_t loc, const char* name);

/// A 1-D dataset of numbers (file type e.g. H5T_IEEE_F64LE, memory type H5T_NATIVE_DOUBLE).
template <class T>
void column_numbers(hid_t loc, const char* name, const std::vector<T>& v, hid_t file_type,
                    hid_t mem_type) {
  const hsize_t n = v.size();
  Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Id d = checked(H5Dcreate2(loc, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 H5Dclose, std::string("creating column ") + name);
  if (n)
    check(H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
          std::string("writing column ") + name);
}
/// Every number of a dataset of any shape, in storage order (empty if absent).
template <class T>
std::vector<T> read_numbers(hid_t loc, const char* name, hid_t mem_type) {
  std::vector<T> out;
  if (H5Lexists(loc, name, H5P_DEFAULT) <= 0) return out;
  Id d(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail(std::string("opening ") + name);
  require_stored(d);
  Id space(H5Dget_space(d), H5Sclose);
  out.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (!out.empty() && H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(std::string("reading ") + name);
  return out;
}

/// An N-D dataset of doubles (row-major `data`, dims.size() dimensions) and its reverse:
/// the values in storage order and the dimensions (empty vector if absent).
void dataset_doubles(hid_t loc, const char* name, const std::vector<hsize_t>& dims,
                     const double* data);
std::vector<double> read_doubles(hid_t loc, const char* name, std::vector<hsize_t>& dims);

void fsync_path(const std::filesystem::path& p, bool directory, const std::string& what);
/// fsync `from`, rename it to `to` (atomic on POSIX), fsync the directory.
void rename_durably(const std::filesystem::path& from, const std::filesystem::path& to);
Id open_read(const std::filesystem::path& p);  ///< not ok() if it cannot be opened

/// Creates the HDF5 file `tmp`, fills it (`fill(file)`), closes it (checked), fsyncs it and
/// renames it onto `path`: either the whole file exists or none. `tmp` is removed on any
/// failure, which is rethrown (StoreError for the file's own steps).
template <class Fill>
void write_through(const std::filesystem::path& tmp, const std::filesystem::path& path, Fill&& fill) {
  try {
    errno = 0;
    Id f = checked(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                   "creating " + tmp.string());
    fill(f);
    f.close_checked("writing " + tmp.string());
    rename_durably(tmp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

/// The 2-D dataset "trace" of a run group into r.trace, r.rows, r.channels; StoreError
/// naming the run (`run`) if it is absent, not 2-D or unreadable.
void read_trace(hid_t run_group, RunRecord& r, const std::string& run);

}  // namespace broach::sweep::h5
