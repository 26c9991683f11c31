// The child-process runner that isolates assimp: its answer, and crashes, hangs, exceptions and runaway memory
// turned into outcomes.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <vector>

#include "child_process.h"

namespace io = pinch::io;
using Outcome = io::ChildResult::Outcome;

TEST(ChildProcess, ReturnsAnAnswerLargerThanThePipeHolds) {
  std::string expected(5 << 20, '\0');
  for (std::size_t k = 0; k < expected.size(); ++k) expected[k] = static_cast<char>(k * 2654435761u >> 13);
  const auto r = io::run_in_child([&] { return expected; }, io::ChildLimits{});
  ASSERT_EQ(r.outcome, Outcome::kFinished);
  EXPECT_EQ(r.output.size(), expected.size());
  EXPECT_TRUE(r.output == expected);
}

TEST(ChildProcess, AnAbortIsACrashNamingTheSignal) {
  const auto r = io::run_in_child([]() -> std::string { std::abort(); }, io::ChildLimits{});
  EXPECT_EQ(r.outcome, Outcome::kCrashed);
  EXPECT_EQ(r.signal, SIGABRT);
  EXPECT_TRUE(r.output.empty());
  EXPECT_NE(io::describe_failure(r, io::ChildLimits{}).find("crashed (Aborted)"), std::string::npos);
}

TEST(ChildProcess, ASegmentationFaultIsACrash) {
  // under AddressSanitizer the child reports the SEGV and exits with 1 rather than dying by the signal
  const auto r = io::run_in_child([]() -> std::string { std::raise(SIGSEGV); return "not reached"; }, io::ChildLimits{});
  EXPECT_EQ(r.outcome, Outcome::kCrashed);
  EXPECT_TRUE(r.output.empty());
}

TEST(ChildProcess, AnExceptionIsACrash) {
  const auto r = io::run_in_child([]() -> std::string { throw std::runtime_error("x"); }, io::ChildLimits{});
  EXPECT_EQ(r.outcome, Outcome::kCrashed);
  EXPECT_EQ(r.signal, SIGABRT);
}

TEST(ChildProcess, AHangIsKilledAtTheDeadline) {
  io::ChildLimits limits;
  limits.seconds = 0.3;
  const auto r = io::run_in_child(
      [] {
        std::this_thread::sleep_for(std::chrono::seconds(60));
        return std::string("late");
      },
      limits);
  EXPECT_EQ(r.outcome, Outcome::kTimedOut);
  EXPECT_TRUE(r.output.empty());
  EXPECT_NE(io::describe_failure(r, limits).find("did not finish within 0.3 s"), std::string::npos);
}

TEST(ChildProcess, RunawayMemoryStopsAtTheLimit) {
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
  GTEST_SKIP() << "a sanitizer's shadow memory does not fit under an address-space limit";
#endif
  io::ChildLimits limits;
  limits.address_space = std::size_t{512} << 20;
  const auto r = io::run_in_child(
      [] {
        std::vector<char> big(std::size_t{2} << 30, 1);
        return std::string(1, big[12345]);
      },
      limits);
  EXPECT_EQ(r.outcome, Outcome::kOutOfMemory);
  EXPECT_NE(io::describe_failure(r, limits).find("limited to 512 MB"), std::string::npos);
}

TEST(ChildProcess, AddressSpaceInUseIsThisProcesssVirtualSize) {
  const std::size_t before = io::address_space_in_use();
  EXPECT_GT(before, std::size_t{1} << 20) << "a running test program maps more than a megabyte";
  // a fresh 256 MB mapping (reserved, never touched) shows in the virtual size
  std::vector<char>* big = new std::vector<char>();
  big->reserve(std::size_t{256} << 20);
  EXPECT_GE(io::address_space_in_use(), before + (std::size_t{250} << 20));
  delete big;
}
