#pragma once
/// \file
/// CPU time of the calling thread. A design study's job runs on one thread from start to end,
/// so the difference of two readings is that job's CPU time, which, unlike wall time, does not
/// count a paused process or the other jobs of a loaded machine.

namespace hisnet::support {

/// Seconds of CPU the calling thread has used (CLOCK_THREAD_CPUTIME_ID); < 0 when the clock
/// is not available.
double thread_cpu_seconds();

}  // namespace hisnet::support
