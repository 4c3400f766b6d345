#pragma once
/// \file
/// A study across processes with MPI (docs/DESIGN.md, "Studies on MPI"): `mpirun -np N hisnet
/// design ...` runs one study on N ranks. Every rank builds the same jobs (the same command
/// line, deterministic enumeration); rank 0, the coordinator, reads the result store, hands out
/// jobs one at a time to whichever worker thread asks (a work queue: candidate costs differ by
/// 10–100x), sends each job the results of the jobs it depends on, and appends every result to
/// the store as it arrives. A result does not depend on the rank that computed it: the seeds
/// come from the candidate, and a dependency's result arrives as its exact JSON record.
///
/// Without MPI (HISNET_WITH_MPI off, or a program not started by mpirun) size() is 1 and
/// nothing here is used: the study runs as it always did (job_runner.h).

#include "study/job_runner.h"

namespace hisnet::study::distributed {

/// Starts MPI when the program was launched by mpirun/srun (their environment variables say
/// so) and hisnet was built with MPI; else does nothing. Ends MPI on destruction.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

/// True when hisnet was built with MPI (HISNET_WITH_MPI).
bool built_with_mpi();
/// This process's rank, 0 without MPI.
int rank();
/// The number of ranks, 1 without MPI.
int size();
/// rank() == 0: the rank that owns the result store and writes the report.
inline bool is_coordinator() { return rank() == 0; }

/// Ends every rank at once with `exit_code` (MPI_Abort) when size() > 1, so that an error on
/// one rank never leaves the others waiting; does nothing otherwise.
void abort_all(int exit_code);

/// run_jobs (job_runner.h) across every rank; call it on every rank with the same jobs.
/// `store` is used on rank 0 only (may be null elsewhere); `threads` is per rank. Callbacks:
/// `reuse` adopts stored records (every rank, before any job runs) and, when `adopt` is not
/// set, the records of jobs computed elsewhere; `compute` runs on any rank; `finished` on rank 0
/// only. The first exception of a job (on any rank) stops further jobs and is rethrown on rank 0
/// as an error naming the rank and the job; other ranks return normally.
JobRunSummary run_jobs(const std::vector<StudyJob>& jobs, int threads, ResultStore* store,
                       const JobCallbacks& callbacks);

}  // namespace hisnet::study::distributed
