#pragma once
// Files broach writes, one rule for every command:
//  - a file the user named (an option such as --csv, or a file broach writes beside the
//    user's own, such as corrections.json) that already exists is not replaced unless the
//    command is given --force; refuse_existing() records that before any work is done;
//  - a file is never rewritten in place: it is written whole to FILE.partial beside it,
//    flushed to disk and renamed over FILE (atomic on POSIX), so the old FILE stays whole
//    until the new one is complete, and a failure leaves the old file (or none) and no
//    FILE.partial.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

#include "solver/core/input_error.hpp"

namespace broach {

/// Records an issue at `where` (the option or JSON path that names the file) when `file`
/// exists and `force` is false.
void refuse_existing(const std::filesystem::path& file, const std::string& where, bool force,
                     InputIssues& issues);

/// FILE.partial beside `target`, renamed onto `target` by commit(); removed when the object
/// goes away uncommitted (an exception on the way).
class ReplacingFile {
 public:
  explicit ReplacingFile(std::filesystem::path target);
  ReplacingFile(const ReplacingFile&) = delete;
  ReplacingFile& operator=(const ReplacingFile&) = delete;
  ~ReplacingFile();
  const std::filesystem::path& temp() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  /// fsync the temporary, rename it onto the target, fsync the folder. std::runtime_error
  /// naming the file (with the system's reason) if any step fails.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

/// Writes `target` whole through a ReplacingFile: `body` writes the bytes. InputError
/// naming `target` if it cannot be created (a missing or read-only folder);
/// std::runtime_error if writing fails on the way (disk full), the old file kept.
void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(std::ostream&)>& body);
/// The same with the whole text at once.
void write_file_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace broach
