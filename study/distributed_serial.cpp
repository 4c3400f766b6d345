// The study without MPI (HISNET_WITH_MPI off): one process, and the distributed runner is never
// used (distributed.h).
#include <stdexcept>

#include "study/distributed.h"

namespace hisnet::study::distributed {

Session::Session(int&, char**&) {}
Session::~Session() = default;

bool built_with_mpi() { return false; }
int rank() { return 0; }
int size() { return 1; }
void abort_all(int) {}

JobRunSummary run_jobs(const std::vector<StudyJob>& jobs, int threads, ResultStore* store,
                       const JobCallbacks& callbacks) {
  return study::run_jobs(jobs, threads, store, callbacks);
}

}  // namespace hisnet::study::distributed
