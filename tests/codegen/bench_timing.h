#pragma once
/// \file
/// Wall-clock and child-process CPU time for the codegen benchmarks (codegen_size_bench,
/// codegen_half_car_bench): the compile times they report are the compiler's (a child) CPU.

#include <sys/resource.h>

#include <chrono>

namespace hisnet::testing {

using BenchClock = std::chrono::steady_clock;

inline double seconds_since(BenchClock::time_point t) {
  return std::chrono::duration<double>(BenchClock::now() - t).count();
}

/// User + system CPU seconds of all waited-for child processes so far.
inline double child_cpu_seconds() {
  rusage usage{};
  ::getrusage(RUSAGE_CHILDREN, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

}  // namespace hisnet::testing
