#pragma once
// Starting programs from the tests (broach itself, Python checks) as broach starts its own:
// from an argument vector with posix_spawn, never through a shell, with standard output and
// error to files and, when asked, in another folder.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace broach::testing {

/// Words as a test writes a command line: split at spaces and tabs outside quotes; '...'
/// and "..." group a word and are dropped. No other shell syntax: no variables, globs or
/// redirections.
inline std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool in_word = false;
  char quote = 0;
  for (char c : line) {
    if (quote) {
      if (c == quote) quote = 0;
      else cur += c;
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == ' ' || c == '\t') {
      if (in_word) out.push_back(cur);
      cur.clear();
      in_word = false;
    } else {
      cur += c;
      in_word = true;
    }
  }
  if (in_word) out.push_back(cur);
  return out;
}

/// Starts argv[0] (an absolute path) with `argv`, standard output to `out_file`, standard
/// error to `err_file` (to `out_file` with it when empty), in `cwd` when given. -1 if it
/// could not be started.
inline pid_t start(const std::vector<std::string>& argv, const std::filesystem::path& out_file,
                   const std::filesystem::path& err_file = {}, const std::filesystem::path& cwd = {}) {
  std::vector<std::string> words = argv;
  std::vector<char*> args;
  for (auto& a : words) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  posix_spawn_file_actions_addopen(&fa, 1, std::filesystem::absolute(out_file).c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (err_file.empty())
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
  else
    posix_spawn_file_actions_addopen(&fa, 2, std::filesystem::absolute(err_file).c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, words.front().c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

/// The exit status of `pid`: its exit code, 128 + the signal that ended it, or -1.
inline int wait_exit(pid_t pid) {
  if (pid < 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

struct Ran {
  int exit_code = -1;
  std::string out, err;  ///< err is empty with merge_err (it is in out)
};

/// The whole content of a file (empty if it cannot be read).
inline std::string slurp_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Runs `argv` to its end in `cwd` (when given) and returns its exit code and output.
inline Ran run(const std::vector<std::string>& argv, const std::filesystem::path& cwd = {},
               bool merge_err = false) {
  namespace fs = std::filesystem;
  std::string tmpl = (fs::temp_directory_path() / "broach_test_XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot make a folder under " + fs::temp_directory_path().string());
  const fs::path dir = tmpl;
  const fs::path out = dir / "stdout", err = dir / "stderr";
  Ran r;
  r.exit_code = wait_exit(start(argv, out, merge_err ? fs::path() : err, cwd));
  r.out = slurp_file(out);
  if (!merge_err) r.err = slurp_file(err);
  fs::remove_all(dir);
  return r;
}

}  // namespace broach::testing
