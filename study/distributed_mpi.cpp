// The study across MPI ranks (distributed.h). Protocol: every worker thread of every rank but
// 0 sends a request to rank 0 (tag kRequestTag: its thread index, and the result or the error
// of its previous job); rank 0 answers on that thread's own tag (kReplyTag + thread) with the
// next ready job and the records of its dependencies that rank has not been sent yet, or with
// "stop". Rank 0 computes jobs on its own threads too; only its main thread calls MPI.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "study/distributed.h"
#include "study/job_dependencies.h"

namespace hisnet::study::distributed {

namespace {

constexpr int kRequestTag = 1;
constexpr int kReplyTag = 100;

bool g_started = false;      // this Session called MPI_Init_thread
bool g_multiple = false;     // MPI_THREAD_MULTIPLE provided: worker ranks may use threads
int g_rank = 0, g_size = 1;  // filled once MPI is up

// mpirun (Open MPI, MPICH/Hydra) and srun (Slurm with PMI/PMIx) set these for every rank.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

void send_text(const std::string& text, int dest, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

// Waits for a message without spinning: Open MPI's blocking probe polls a core at full speed,
// which on a machine with one core per rank takes it from the ranks that compute (a worker
// waiting for a job that depends on one still running would halve the coordinator's speed).
void wait_for_message(int source, int tag, MPI_Status& status) {
  auto pause = std::chrono::microseconds(50);
  for (int flag = 0;;) {
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
    if (flag) return;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(2000));
  }
}

std::string receive_text(int source, int tag, int* from = nullptr) {
  MPI_Status status;
  wait_for_message(source, tag, status);
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  if (from) *from = status.MPI_SOURCE;
  return text;
}

// What every rank knows of the jobs: which are done (reused or computed) and their records.
struct JobTable {
  const std::vector<StudyJob>& jobs;
  std::vector<char> done, running;
  std::vector<std::string> records;  // the JSON text of each done job's record
  std::size_t done_count = 0;

  // The ready jobs in the order of run_with_dependencies: the highest level (the critical path
  // of the limit lattice) first, ties by the lowest index; O(log n) per job, so rank 0's
  // dispatch does not grow with the sweep (job_dependencies.h).
  std::optional<ReadyQueue> ready;

  explicit JobTable(const std::vector<StudyJob>& j)
      : jobs(j), done(j.size(), 0), running(j.size(), 0), records(j.size()) {}
  bool all_done() const { return done_count == jobs.size(); }
  // Called once the reused jobs are known (they weigh nothing and are never taken).
  void order_jobs() {
    std::vector<std::vector<std::size_t>> deps(jobs.size());
    std::vector<double> weights(jobs.size());
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      deps[k] = jobs[k].depends_on;
      weights[k] = done[k] ? 0.0 : jobs[k].weight;
    }
    ready.emplace(deps, task_levels(deps, weights), done);
  }
  // The next ready job, marked running, or nullopt when none is ready now.
  std::optional<std::size_t> take_ready() {
    const std::optional<std::size_t> k = ready->take();
    if (k) running[*k] = 1;
    return k;
  }
  void mark_done(std::size_t k, std::string record) {
    if (done[k]) return;  // a job is done once (a reused one is never taken again)
    done[k] = 1;
    running[k] = 0;
    records[k] = std::move(record);
    ++done_count;
    if (ready) ready->finish(k);
  }
};

// The stored records every rank adopts before any job runs (rank 0 reads the store and sends
// them to the others).
void share_reused(JobTable& table, ResultStore* store, const JobCallbacks& cb,
                  JobRunSummary& summary) {
  std::string text;
  if (g_rank == 0) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t k = 0; k < table.jobs.size() && store; ++k) {
      const auto record = store->find(table.jobs[k].config_hash);
      if (record && cb.reuse && cb.reuse(k, *record)) list.push_back({k, *record});
    }
    text = list.dump();
  }
  long long length = static_cast<long long>(text.size());
  MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  text.resize(static_cast<std::size_t>(length));
  MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
  for (const auto& entry : nlohmann::json::parse(text)) {
    const auto k = entry.at(0).get<std::size_t>();
    if (g_rank != 0 && !(cb.reuse && cb.reuse(k, entry.at(1)))) {
      throw std::runtime_error("rank " + std::to_string(g_rank) + " could not adopt the stored " +
                               "result of " + table.jobs[k].id);
    }
    table.mark_done(k, entry.at(1).dump());
    summary.reused[k] = 1;
    ++summary.reused_count;
    if (g_rank == 0 && cb.finished) cb.finished(k, true);
  }
}

// Rank 0: its own worker threads and the dispatcher of every other rank's requests.
class Coordinator {
 public:
  Coordinator(JobTable& table, ResultStore* store, const JobCallbacks& cb, int remote_threads)
      : table_(table), store_(store), cb_(cb), remote_left_(remote_threads) {}

  void local_worker() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      std::optional<std::size_t> k;
      changed_.wait(lock, [&] {
        if (failure_ || table_.all_done()) return true;
        k = table_.take_ready();
        return k.has_value();
      });
      if (failure_ || !k) return;
      lock.unlock();
      try {
        const nlohmann::ordered_json record = cb_.compute(*k);
        lock.lock();
        finish(*k, record);
      } catch (const std::exception& e) {
        lock.lock();
        fail("rank 0, job " + table_.jobs[*k].id + ": " + e.what());
      }
    }
  }

  // Serves requests until every job is done (or one failed) and every remote thread has been
  // told to stop.
  void dispatch() {
    std::vector<std::pair<int, int>> parked;  // (rank, thread) waiting for a job
    while (remote_left_ > 0) {
      int flag = 0;
      MPI_Iprobe(MPI_ANY_SOURCE, kRequestTag, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
      if (flag) {
        int from = 0;
        const auto request =
            nlohmann::json::parse(receive_text(MPI_ANY_SOURCE, kRequestTag, &from));
        take_result(request, from);
        parked.push_back({from, request.at("thread").get<int>()});
      }
      serve(parked);
      if (!flag) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  void rethrow_failure() const {
    if (failure_) throw std::runtime_error(*failure_);
  }

 private:
  void finish(std::size_t k, const nlohmann::ordered_json& record) {
    if (store_) store_->append(record);
    table_.mark_done(k, record.dump());
    if (cb_.finished) cb_.finished(k, false);
    changed_.notify_all();
  }
  void fail(std::string what) {
    if (!failure_) failure_ = std::move(what);
    changed_.notify_all();
  }

  void take_result(const nlohmann::json& request, int from) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (request.contains("error")) {
      fail("rank " + std::to_string(from) + ", job " +
           table_.jobs[request.at("job").get<std::size_t>()].id + ": " +
           request.at("error").get<std::string>());
      return;
    }
    if (!request.contains("record")) return;
    const auto k = request.at("job").get<std::size_t>();
    const nlohmann::ordered_json record =
        nlohmann::ordered_json::parse(request.at("record").get<std::string>());
    const auto& adopt = cb_.adopt ? cb_.adopt : cb_.reuse;
    if (!adopt || !adopt(k, nlohmann::json::parse(request.at("record").get<std::string>()))) {
      fail("rank 0 could not adopt the result of " + table_.jobs[k].id + " from rank " +
           std::to_string(from));
      return;
    }
    finish(k, record);
  }

  void serve(std::vector<std::pair<int, int>>& parked) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = parked.begin(); it != parked.end();) {
      const auto [rank, thread] = *it;
      if (failure_ || table_.all_done()) {
        send_text(R"({"stop":true})", rank, kReplyTag + thread);
        --remote_left_;
      } else if (const auto k = table_.take_ready()) {
        nlohmann::json reply{{"job", *k}, {"dependencies", nlohmann::json::array()}};
        for (std::size_t d : table_.jobs[*k].depends_on) {
          if (sent_[rank].insert(d).second) reply["dependencies"].push_back({d, table_.records[d]});
        }
        send_text(reply.dump(), rank, kReplyTag + thread);
      } else {
        ++it;
        continue;
      }
      it = parked.erase(it);
    }
  }

  JobTable& table_;
  ResultStore* store_;
  const JobCallbacks& cb_;
  int remote_left_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<std::string> failure_;
  std::map<int, std::set<std::size_t>> sent_;  // dependency records each rank has been sent
};

// A worker thread on a rank other than 0: asks for a job, adopts the records it depends on,
// computes it and sends the record back with its next request.
void remote_worker(int thread, const JobTable& table, const JobCallbacks& cb,
                   std::mutex& adopt_mutex, std::set<std::size_t>& adopted) {
  nlohmann::json request{{"thread", thread}};
  for (;;) {
    send_text(request.dump(), 0, kRequestTag);
    const auto reply = nlohmann::json::parse(receive_text(0, kReplyTag + thread));
    if (reply.contains("stop")) return;
    const auto k = reply.at("job").get<std::size_t>();
    request = {{"thread", thread}, {"job", k}};
    try {
      {
        std::lock_guard<std::mutex> lock(adopt_mutex);
        for (const auto& dep : reply.at("dependencies")) {
          const auto d = dep.at(0).get<std::size_t>();
          if (adopted.count(d)) continue;
          const auto& adopt = cb.adopt ? cb.adopt : cb.reuse;
          if (!adopt || !adopt(d, nlohmann::json::parse(dep.at(1).get<std::string>())))
            throw std::runtime_error("could not adopt the result of " + table.jobs[d].id);
          adopted.insert(d);
        }
      }
      request["record"] = cb.compute(k).dump();
    } catch (const std::exception& e) {
      request["error"] = e.what();
    }
  }
}

}  // namespace

Session::Session(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_MULTIPLE, &provided);
  g_started = true;
  g_multiple = provided >= MPI_THREAD_MULTIPLE;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}

Session::~Session() {
  if (g_started) MPI_Finalize();
}

bool built_with_mpi() { return true; }
int rank() { return g_rank; }
int size() { return g_size; }

void abort_all(int exit_code) {
  if (g_started && g_size > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
}

JobRunSummary run_jobs(const std::vector<StudyJob>& jobs, int threads, ResultStore* store,
                       const JobCallbacks& callbacks) {
  JobRunSummary summary;
  summary.reused.assign(jobs.size(), 0);
  JobTable table(jobs);
  share_reused(table, store, callbacks, summary);
  table.order_jobs();
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  int mine = std::max(1, threads > 0 ? threads : cores);
  if (g_rank != 0 && !g_multiple) mine = 1;  // one MPI-calling thread only
  std::vector<int> counts(static_cast<std::size_t>(g_size), 0);
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (g_rank != 0) {
    std::mutex adopt_mutex;
    std::set<std::size_t> adopted;
    for (std::size_t k = 0; k < jobs.size(); ++k)
      if (table.done[k]) adopted.insert(k);
    std::vector<std::thread> pool;
    for (int t = 1; t < mine; ++t)
      pool.emplace_back(remote_worker, t, std::cref(table), std::cref(callbacks),
                        std::ref(adopt_mutex), std::ref(adopted));
    remote_worker(0, table, callbacks, adopt_mutex, adopted);
    for (auto& t : pool) t.join();
    summary.threads = mine;
    return summary;
  }
  int remote = 0;
  for (int r = 1; r < g_size; ++r) remote += counts[static_cast<std::size_t>(r)];
  Coordinator coordinator(table, store, callbacks, remote);
  std::vector<std::thread> pool;
  for (int t = 0; t < mine; ++t) pool.emplace_back([&] { coordinator.local_worker(); });
  coordinator.dispatch();
  for (auto& t : pool) t.join();
  coordinator.rethrow_failure();
  summary.threads = mine + remote;
  return summary;
}

}  // namespace hisnet::study::distributed
