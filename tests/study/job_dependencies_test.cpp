#include "study/job_dependencies.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <random>
#include <stdexcept>
#include <vector>

namespace hisnet::study {
namespace {

TEST(DependencyPool, EveryTaskRunsOnceAfterItsDependencies) {
  const std::vector<std::vector<std::size_t>> deps = {{}, {0}, {0}, {1, 2}, {}, {3, 4}};
  for (int threads : {1, 2, 4}) {
    std::mutex m;
    std::vector<int> order;
    run_with_dependencies(deps.size(), deps, threads, [&](std::size_t i) {
      std::lock_guard<std::mutex> lock(m);
      order.push_back(static_cast<int>(i));
    });
    ASSERT_EQ(order.size(), deps.size()) << threads;
    auto pos = [&](int i) { return std::find(order.begin(), order.end(), i) - order.begin(); };
    for (std::size_t i = 0; i < deps.size(); ++i) {
      for (std::size_t d : deps[i]) {
        EXPECT_LT(pos(static_cast<int>(d)), pos(static_cast<int>(i))) << threads;
      }
    }
  }
}

TEST(DependencyPool, CyclesAndBadIndicesAreRejectedBeforeRunning) {
  std::atomic<int> ran{0};
  auto count = [&](std::size_t) { ++ran; };
  EXPECT_THROW(run_with_dependencies(2, {{1}, {0}}, 2, count), std::invalid_argument);
  EXPECT_THROW(run_with_dependencies(2, {{}, {5}}, 2, count), std::invalid_argument);
  EXPECT_THROW(run_with_dependencies(2, {{}}, 2, count), std::invalid_argument);
  EXPECT_EQ(ran.load(), 0);
}

TEST(DependencyPool, TheFirstExceptionStopsFurtherTasksAndIsRethrown) {
  std::atomic<int> ran{0};
  const std::vector<std::vector<std::size_t>> deps = {{}, {0}, {1}};
  EXPECT_THROW(run_with_dependencies(3, deps, 2,
                                     [&](std::size_t i) {
                                       ++ran;
                                       if (i == 0) throw std::runtime_error("task 0 failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 1);  // tasks 1 and 2 depend on 0
}

std::vector<int> order_on_one_thread(const std::vector<std::vector<std::size_t>>& deps,
                                     const std::vector<double>& weights) {
  std::vector<int> order;
  run_with_dependencies(
      deps.size(), deps, 1, [&](std::size_t i) { order.push_back(static_cast<int>(i)); }, weights);
  return order;
}

TEST(DependencyPool, WithoutWeightsTheLowestReadyIndexGoesFirst) {
  const std::vector<std::vector<std::size_t>> deps = {{}, {}, {1}};
  EXPECT_EQ(order_on_one_thread(deps, {}), (std::vector<int>{0, 1, 2}));
}

TEST(DependencyPool, TheReadyTaskOnTheLongestWeightedPathGoesFirst) {
  // 2 (weight 10) waits for 1: 1 and then 2 go before the light, independent 0.
  const std::vector<std::vector<std::size_t>> deps = {{}, {}, {1}};
  EXPECT_EQ(order_on_one_thread(deps, {1.0, 1.0, 10.0}), (std::vector<int>{1, 2, 0}));
  // Equal levels: the lowest index.
  EXPECT_EQ(order_on_one_thread(deps, {2.0, 1.0, 1.0}), (std::vector<int>{0, 1, 2}));
}

TEST(DependencyPool, LevelsAreTheLongestWeightedPathToTheEnd) {
  // 0 -> 1 -> 3, 0 -> 2 -> 3 (3 depends on 1 and 2, both on 0), 4 alone.
  const std::vector<std::vector<std::size_t>> deps = {{}, {0}, {0}, {1, 2}, {}};
  const std::vector<double> level = task_levels(deps, {1.0, 2.0, 5.0, 1.0, 3.0});
  EXPECT_EQ(level, (std::vector<double>{7.0, 3.0, 6.0, 1.0, 3.0}));
  EXPECT_EQ(task_levels(deps, {}), std::vector<double>(5, 0.0));
}

TEST(DependencyPool, AWeightListOfAnotherLengthIsRejected) {
  EXPECT_THROW(run_with_dependencies(2, {{}, {}}, 1, [](std::size_t) {}, {1.0}),
               std::invalid_argument);
}

// The queue gives the order of a scan of every task (the highest level among the ready ones,
// ties by the lowest index) on seeded random graphs, with some tasks finished beforehand.
TEST(ReadyQueue, TakesTasksInTheOrderOfAScanOfEveryTask) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    const std::size_t n = 1 + rng() % 60;
    std::vector<std::vector<std::size_t>> deps(n);
    std::vector<double> level(n);
    std::vector<char> done(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; i > 0 && k < rng() % 4; ++k) deps[i].push_back(rng() % i);
      level[i] = static_cast<double>(rng() % 5);  // ties on purpose
    }
    // Finished beforehand: a task whose dependencies are all finished beforehand too.
    for (std::size_t i = 0; i < n; ++i) {
      bool ok = rng() % 4 == 0;
      for (std::size_t d : deps[i]) ok = ok && done[d];
      done[i] = ok ? 1 : 0;
    }
    ReadyQueue queue(deps, level, done);
    std::vector<char> finished = done, taken = done;
    for (std::size_t step = 0;; ++step) {
      std::optional<std::size_t> expected;
      for (std::size_t i = 0; i < n; ++i) {
        bool ready = !taken[i];
        for (std::size_t d : deps[i]) ready = ready && finished[d];
        if (ready && (!expected || level[i] > level[*expected])) expected = i;
      }
      const std::optional<std::size_t> got = queue.take();
      ASSERT_EQ(got, expected) << "seed " << seed << ", step " << step;
      if (!got) break;
      taken[*got] = 1;
      // Finish every other task at once, the rest one step later: both paths are exercised.
      if (step % 2 == 0) {
        finished[*got] = 1;
        queue.finish(*got);
      } else {
        std::optional<std::size_t> also = queue.take();
        std::optional<std::size_t> scan;
        for (std::size_t i = 0; i < n; ++i) {
          bool ready = !taken[i];
          for (std::size_t d : deps[i]) ready = ready && finished[d];
          if (ready && (!scan || level[i] > level[*scan])) scan = i;
        }
        ASSERT_EQ(also, scan) << "seed " << seed << ", step " << step << " (second take)";
        for (auto k : {got, also}) {
          if (!k) continue;
          taken[*k] = 1;
          finished[*k] = 1;
          queue.finish(*k);
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(taken[i]) << "seed " << seed << ", task " << i;
  }
}

TEST(ReadyQueue, ATaskDoneBeforehandIsNeverTakenEvenWhenItsDependencyIsNot) {
  // 2 depends on 0 and 1; 2 was reused from a store, 0 and 1 were not.
  const std::vector<std::vector<std::size_t>> deps = {{}, {}, {0, 1}, {2}};
  ReadyQueue queue(deps, {3.0, 2.0, 1.0, 0.0}, {0, 0, 1, 0});
  std::vector<std::size_t> taken;
  for (std::optional<std::size_t> k; (k = queue.take());) {
    taken.push_back(*k);
    queue.finish(*k);
  }
  EXPECT_EQ(taken, (std::vector<std::size_t>{0, 1, 3}));
}

TEST(ReadyQueue, ListsOfAnotherLengthAreRejected) {
  const std::vector<std::vector<std::size_t>> deps = {{}, {0}};
  EXPECT_THROW(ReadyQueue(deps, {1.0}), std::invalid_argument);
  EXPECT_THROW(ReadyQueue(deps, {1.0, 2.0}, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace hisnet::study
