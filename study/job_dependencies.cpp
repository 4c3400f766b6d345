#include "study/job_dependencies.h"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace hisnet::study {

namespace {

std::shared_ptr<const std::vector<double>> one_per_task(std::vector<double> level, std::size_t n) {
  if (level.size() != n) throw std::invalid_argument("ReadyQueue: one level per task");
  return std::make_shared<const std::vector<double>>(std::move(level));
}

void check_acyclic(std::size_t n, const std::vector<std::vector<std::size_t>>& deps) {
  std::vector<int> state(n, 0);  // 0 new, 1 on the stack, 2 done
  std::vector<std::pair<std::size_t, std::size_t>> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (state[s] != 0) continue;
    stack.push_back({s, 0});
    state[s] = 1;
    while (!stack.empty()) {
      auto& [v, next] = stack.back();
      if (next < deps[v].size()) {
        const std::size_t w = deps[v][next++];
        if (w >= n) {
          throw std::invalid_argument("task " + std::to_string(v) + " depends on task " +
                                      std::to_string(w) + " of " + std::to_string(n));
        }
        if (state[w] == 1)
          throw std::invalid_argument("dependency cycle through task " + std::to_string(w));
        if (state[w] == 0) {
          state[w] = 1;
          stack.push_back({w, 0});
        }
      } else {
        state[v] = 2;
        stack.pop_back();
      }
    }
  }
}

}  // namespace

std::vector<double> task_levels(const std::vector<std::vector<std::size_t>>& deps,
                                const std::vector<double>& weights) {
  const std::size_t n = deps.size();
  std::vector<double> level(n, 0.0);
  if (weights.empty()) return level;
  // level[i] = w[i] + max over dependents; relax in reverse topological order (a dependent is
  // finished before the tasks it depends on), found by a depth-first post-order.
  std::vector<std::vector<std::size_t>> dependents(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t d : deps[i]) dependents[d].push_back(i);
  }
  std::vector<char> done(n, 0);
  std::vector<std::pair<std::size_t, std::size_t>> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (done[s]) continue;
    stack.push_back({s, 0});
    while (!stack.empty()) {
      auto& [v, next] = stack.back();
      if (next < dependents[v].size()) {
        const std::size_t w = dependents[v][next++];
        if (!done[w]) stack.push_back({w, 0});
        continue;
      }
      double longest = 0.0;
      for (std::size_t w : dependents[v]) longest = std::max(longest, level[w]);
      level[v] = weights[v] + longest;
      done[v] = 1;
      stack.pop_back();
    }
  }
  return level;
}

ReadyQueue::ReadyQueue(const std::vector<std::vector<std::size_t>>& deps, std::vector<double> level,
                       const std::vector<char>& done)
    : dependents_(deps.size()),
      unfinished_(deps.size(), 0),
      ready_(Later{one_per_task(std::move(level), deps.size())}) {
  const std::size_t n = deps.size();
  if (!done.empty() && done.size() != n) {
    throw std::invalid_argument("ReadyQueue: one done flag per task");
  }
  auto finished_before = [&](std::size_t i) { return !done.empty() && done[i]; };
  for (std::size_t i = 0; i < n; ++i) {
    if (finished_before(i))
      continue;  // never offered, so never waits (its dependencies may not be done)
    for (std::size_t d : deps[i]) {
      if (finished_before(d)) continue;
      dependents_[d].push_back(i);
      ++unfinished_[i];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!finished_before(i) && unfinished_[i] == 0) ready_.push(i);
  }
}

std::optional<std::size_t> ReadyQueue::take() {
  if (ready_.empty()) return std::nullopt;
  const std::size_t k = ready_.top();
  ready_.pop();
  return k;
}

void ReadyQueue::finish(std::size_t k) {
  for (std::size_t i : dependents_[k]) {
    if (--unfinished_[i] == 0) ready_.push(i);
  }
}

void run_with_dependencies(std::size_t n, const std::vector<std::vector<std::size_t>>& deps,
                           int threads, const std::function<void(std::size_t)>& task,
                           const std::vector<double>& weights) {
  if (deps.size() != n) throw std::invalid_argument("run_with_dependencies: one list per task");
  if (!weights.empty() && weights.size() != n) {
    throw std::invalid_argument("run_with_dependencies: one weight per task");
  }
  check_acyclic(n, deps);
  ReadyQueue queue(deps, task_levels(deps, weights));
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t done = 0;
  std::exception_ptr failure;
  auto worker = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      std::optional<std::size_t> pick;
      changed.wait(lock, [&] {
        if (failure || done == n) return true;
        pick = queue.take();
        return pick.has_value();
      });
      if (failure || !pick) return;
      lock.unlock();
      try {
        task(*pick);
      } catch (...) {
        lock.lock();
        if (!failure) failure = std::current_exception();
        changed.notify_all();
        return;
      }
      lock.lock();
      queue.finish(*pick);
      ++done;
      changed.notify_all();
    }
  };
  const int t = std::max(1, std::min<int>(threads, static_cast<int>(std::max<std::size_t>(1, n))));
  if (t == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int i = 0; i < t; ++i) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace hisnet::study
