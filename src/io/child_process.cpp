// fork(), a pipe for the result, poll() against a deadline, and waitpid(): see child_process.h.
#include "child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <new>

// under libFuzzer or a sanitizer, a crash in the child would run the parent's death callback (libFuzzer's writes a
// crash artifact for an input the parent then refuses cleanly); the child clears it. Weak: absent in plain builds.
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

namespace pinch::io {

namespace {
constexpr int kExitOutOfMemory = 86;
constexpr int kExitException = 87;

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void child_main(int fd, const std::function<std::string()>& work, const ChildLimits& limits) {
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
  if (limits.address_space > 0) {
    // never above a limit the parent already runs under (a test's ulimit -v, say)
    rlimit lim{};
    ::getrlimit(RLIMIT_AS, &lim);
    const rlim_t wanted = std::min<rlim_t>(limits.address_space, lim.rlim_max);
    lim.rlim_cur = lim.rlim_max = wanted;
    ::setrlimit(RLIMIT_AS, &lim);
  }
  int code = 0;
  try {
    const std::string out = work();
    if (!write_all(fd, out.data(), out.size())) code = kExitException;
  } catch (const std::bad_alloc&) {
    code = kExitOutOfMemory;
  } catch (...) {
    code = kExitException;
  }
  ::close(fd);
  // _exit: no atexit handlers, no stdio flush, no leak check of the parent's copied heap
  ::_exit(code);
}
}  // namespace

ChildResult run_in_child(const std::function<std::string()>& work, const ChildLimits& limits) {
  ChildResult result;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return result;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return result;
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], work, limits);
  }
  ::close(fds[1]);

  // The loop is plain C on purpose: how often it turns depends on timing (partial reads, signals), and in the
  // fuzzing build a C++ inline function called here (std::string::append, std::chrono) may be the copy another
  // file instrumented for coverage, which would put that timing into the fuzzer's coverage. One append at the end.
  const auto now_ms = [] {
    timespec t{};
    ::clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<long long>(t.tv_sec) * 1000 + t.tv_nsec / 1000000;
  };
  const long long deadline = now_ms() + static_cast<long long>(limits.seconds * 1000.0);
  bool timed_out = false;
  char buffer[1 << 16];
  char* answer = nullptr;
  std::size_t answer_size = 0, answer_capacity = 0;
  bool out_of_memory = false;
  for (;;) {
    const long long left = deadline - now_ms();
    if (left <= 0) { timed_out = true; break; }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left < 1000 ? left : 1000));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;  // end of file: the child closed its end (finished or died)
    if (answer_size + static_cast<std::size_t>(n) > answer_capacity) {
      const std::size_t grown = (answer_capacity ? 2 * answer_capacity : sizeof buffer) + static_cast<std::size_t>(n);
      char* bigger = static_cast<char*>(std::realloc(answer, grown));
      if (!bigger) { out_of_memory = true; break; }
      answer = bigger, answer_capacity = grown;
    }
    std::memcpy(answer + answer_size, buffer, static_cast<std::size_t>(n));
    answer_size += static_cast<std::size_t>(n);
  }
  if (answer_size > 0 && !out_of_memory) result.output.assign(answer, answer_size);
  std::free(answer);
  if (out_of_memory) ::kill(pid, SIGKILL);
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    result.outcome = ChildResult::Outcome::kTimedOut;
  } else if (out_of_memory) {
    result.outcome = ChildResult::Outcome::kOutOfMemory;  // this process could not hold the answer
  } else if (WIFSIGNALED(status)) {
    result.outcome = ChildResult::Outcome::kCrashed;
    result.signal = WTERMSIG(status);
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    result.outcome = ChildResult::Outcome::kFinished;
    return result;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == kExitOutOfMemory) {
    result.outcome = ChildResult::Outcome::kOutOfMemory;
  } else {
    // an exception, or a sanitizer's report (which exits with 1): both are crashes of the child's work
    result.outcome = ChildResult::Outcome::kCrashed;
    result.signal = WIFEXITED(status) && WEXITSTATUS(status) == kExitException ? SIGABRT : 0;
  }
  result.output.clear();
  return result;
}

std::size_t address_space_in_use() {
  // the first field of /proc/self/statm is the whole virtual size in pages
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long pages = 0;
  const int read = std::fscanf(f, "%lu", &pages);
  std::fclose(f);
  return read == 1 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) : 0;
}

std::string describe_failure(const ChildResult& result, const ChildLimits& limits) {
  switch (result.outcome) {
    case ChildResult::Outcome::kFinished: return "finished";
    case ChildResult::Outcome::kCrashed:
      return result.signal ? std::string("crashed (") + ::strsignal(result.signal) + ")" : std::string("crashed");
    case ChildResult::Outcome::kTimedOut:
    {
      char text[64];
      std::snprintf(text, sizeof text, "did not finish within %.3g s", limits.seconds);
      return text;
    }
    case ChildResult::Outcome::kOutOfMemory:
      return "ran out of memory (its address space was limited to " + std::to_string(limits.address_space >> 20) + " MB)";
    case ChildResult::Outcome::kNotStarted: return "could not be started (fork failed)";
  }
  return "failed";
}

}  // namespace pinch::io
