// Runs one function in a forked child process, so that a crash, hang or runaway allocation inside a third-party
// reader (assimp) ends the child and becomes an error message, not the end of the program.
#pragma once
#include <cstddef>
#include <functional>
#include <string>

namespace pinch::io {

struct ChildLimits {
  double seconds = 60.0;             ///< the child is killed after this wall time
  std::size_t address_space = 0;     ///< RLIMIT_AS of the child in bytes (never above the parent's); 0 keeps the parent's
};

struct ChildResult {
  enum class Outcome { kFinished, kCrashed, kTimedOut, kOutOfMemory, kNotStarted };
  Outcome outcome = Outcome::kNotStarted;
  int signal = 0;        ///< the signal that ended a crashed child
  std::string output;    ///< what the child's function returned (kFinished only)
};

/// Calls `work` in a child process and returns its result bytes. kNotStarted means fork() failed (the caller may
/// run `work` itself); the child's own exceptions other than std::bad_alloc count as a crash (SIGABRT).
ChildResult run_in_child(const std::function<std::string()>& work, const ChildLimits& limits);

/// This process's virtual size in bytes (a child's address-space limit is set on top of it: the child starts as a
/// copy, and a GL driver alone can reserve gigabytes of address space). 0 if it cannot be read.
std::size_t address_space_in_use();

/// A one-line description of an outcome other than kFinished, for error messages.
std::string describe_failure(const ChildResult& result, const ChildLimits& limits);

}  // namespace pinch::io
