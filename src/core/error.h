// Error types shared by every layer of rotoraero (the CLI's exit status for each:
// docs/user-guide.md, "Exit status").
//
// - InputError: bad user input found at validation time (case file, command line).
//   The CLI prints what() on one line and exits with status 2, writing nothing. A
//   numerical failure of a model built from valid input (e.g. an eigenproblem that
//   loses definiteness) is reported the same way, naming the keys to change.
// - FileError: a file-system failure (an output directory that cannot be created, a
//   file that cannot be written); exit status 4, no file half-written.
// - UsageError: a library function called against its contract (wrong sizes, an
//   argument out of its documented domain): a bug of the caller; exit status 3.
// - ROTORAERO_ASSERT: internal invariants (aborts).
// - Non-convergence is not an exception: solvers return a summary (core/solver_summary.h).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

namespace rotoraero {

class InputError : public std::runtime_error {
 public:
  // `where` is "file" or "file:line"; `key` the dotted key ("blade.x_I").
  InputError(const std::string& where, const std::string& key, const std::string& message)
      : std::runtime_error(Format(where, key, message)),
        where_(where),
        key_(key),
        message_(message) {}
  explicit InputError(const std::string& message)
      : std::runtime_error(message), message_(message) {}

  const std::string& where() const { return where_; }
  const std::string& key() const { return key_; }
  // The message without "where: 'key': ".
  const std::string& message() const { return message_; }

 private:
  static std::string Format(const std::string& where, const std::string& key,
                            const std::string& message) {
    std::string s;
    if (!where.empty()) s += where + ": ";
    if (!key.empty()) s += "'" + key + "': ";
    return s + message;
  }
  std::string where_;
  std::string key_;
  std::string message_;
};

class FileError : public std::runtime_error {
 public:
  // `where` names the path (or the option and path, "--output 'out'").
  FileError(const std::string& where, const std::string& message)
      : std::runtime_error(where.empty() ? message : where + ": " + message), where_(where) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

class UsageError : public std::logic_error {
 public:
  explicit UsageError(const std::string& message) : std::logic_error(message) {}
};

[[noreturn]] inline void AssertFail(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "rotoraero: internal error: assertion '%s' failed at %s:%d\n", expr, file,
               line);
  std::abort();
}

}  // namespace rotoraero

#define ROTORAERO_ASSERT(expr) \
  ((expr) ? (void)0 : ::rotoraero::AssertFail(#expr, __FILE__, __LINE__))
