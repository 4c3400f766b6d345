// A job that throws does not end the study (docs/DESIGN.md, "A candidate that fails"): its
// result is the failure, with the message, and the study goes on without it.
#include <chrono>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "network/errors.h"
#include "study/study_job.h"
#include "support/cpu_time.h"

namespace hisnet::study::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The test hook: the ids listed in $HISNET_TEST_FAIL_CANDIDATES (comma-separated) throw.
bool fault_injected(const std::string& id) {
  const char* list = std::getenv(kFaultInjectionVariable);
  if (!list) return false;
  std::istringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    if (item == id) return true;
  }
  return false;
}

CandidateResult timed(CandidateResult r, double cpu0) {
  const double cpu1 = support::thread_cpu_seconds();
  r.cpu_seconds = cpu0 >= 0 && cpu1 >= cpu0 ? cpu1 - cpu0 : -1.0;
  return r;
}

}  // namespace

CandidateResult failed_result(const Job& job, const std::string& hash, const std::string& message,
                              double seconds) {
  CandidateResult r = result_of(job);
  r.J = kInf;
  r.peak_roll_deg = kInf;
  r.constraint_margin_deg = -kInf;
  r.constraint_margin_pct = -kInf;
  r.feasible = false;
  r.status = "failed";
  r.message = message;
  r.seconds = seconds;
  r.config_hash = hash;
  return r;
}

CandidateResult run_job_or_failure(const Job& job, const std::vector<Job>& jobs,
                                   const StudyContext& ctx, const std::string& hash) {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = support::thread_cpu_seconds();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  try {
    if (fault_injected(job.id)) {
      throw InternalError(std::string("fault injected by $") + kFaultInjectionVariable +
                          " (a test hook)");
    }
    CandidateResult r = run_job(job, jobs, ctx, hash);
    std::string failed;
    for (const LimitLink& l : job.limits) {
      if (jobs[l.candidate].out->status == "failed") failed += ", " + jobs[l.candidate].id;
    }
    if (job.family_source && jobs[*job.family_source].out->status == "failed") {
      failed += ", " + jobs[*job.family_source].id;
    }
    if (!failed.empty()) {
      r.message += (r.message.empty() ? "" : "; ") + std::string("started without the result of ") +
                   failed.substr(2) + " (failed; a rerun recomputes both)";
    }
    return timed(std::move(r), cpu0);
  } catch (const std::exception& e) {
    return timed(failed_result(job, hash, e.what(), elapsed()), cpu0);
  } catch (...) {
    return timed(failed_result(job, hash, "an exception that is not a std::exception", elapsed()),
                 cpu0);
  }
}

}  // namespace hisnet::study::detail
