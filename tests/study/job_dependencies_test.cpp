#include "study/job_dependencies.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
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

}  // namespace
}  // namespace hisnet::study
