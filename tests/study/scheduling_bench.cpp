// scheduling_bench: what the study's scheduler costs per job, apart from the jobs themselves
// (issue 14: rank 0 dispatches every job of a sweep). A synthetic graph shaped like a limit
// lattice (each job depends on 0-11 earlier jobs among the previous 4000, seeded) runs with
// no-op jobs on 2 threads through run_with_dependencies, which orders the ready jobs as rank 0
// does (highest level first). Prints JSON: for each size, the wall time and microseconds per
// job (the median of 3 runs).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "study/job_dependencies.h"

namespace {

std::vector<std::vector<std::size_t>> lattice_like(std::size_t n, std::uint64_t seed) {
  std::vector<std::vector<std::size_t>> deps(n);
  std::uint64_t x = seed;
  auto next = [&] {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;  // an LCG: deterministic
    return x >> 33;
  };
  for (std::size_t i = 1; i < n; ++i) {
    const std::size_t count = std::min<std::size_t>(i, next() % 12);
    const std::size_t window = std::min<std::size_t>(i, 4000);
    for (std::size_t k = 0; k < count; ++k) deps[i].push_back(i - 1 - next() % window);
    std::sort(deps[i].begin(), deps[i].end());
    deps[i].erase(std::unique(deps[i].begin(), deps[i].end()), deps[i].end());
  }
  return deps;
}

}  // namespace

int main(int argc, char** argv) {
  // Sizes from the command line (default: the job counts of R=1,I=1,C=1 to R=2,I=2,C=2 and a
  // tenth and all of R=3,I=3,C=3's 450 705 candidates).
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::strtoull(argv[i], nullptr, 10));
  if (sizes.empty()) sizes = {18, 1924, 20000, 45071, 450706};
  std::string out = "{\"threads\": 2, \"sizes\": [";
  for (std::size_t s = 0; s < sizes.size(); ++s) {
    const std::size_t n = sizes[s];
    const auto deps = lattice_like(n, 17);
    std::vector<double> weights(n);
    for (std::size_t i = 0; i < n; ++i) weights[i] = 300.0 + 250.0 * static_cast<double>(i % 8);
    std::vector<double> seconds;
    for (int run = 0; run < 3; ++run) {
      std::atomic<std::size_t> ran{0};
      const auto t0 = std::chrono::steady_clock::now();
      hisnet::study::run_with_dependencies(
          n, deps, 2, [&](std::size_t) { ran.fetch_add(1, std::memory_order_relaxed); }, weights);
      seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (ran != n) return 1;
    }
    std::sort(seconds.begin(), seconds.end());
    char line[200];
    std::snprintf(line, sizeof line, "%s{\"jobs\": %zu, \"seconds\": %.6f, \"us_per_job\": %.3f}",
                  s == 0 ? "" : ", ", n, seconds[1], 1e6 * seconds[1] / static_cast<double>(n));
    out += line;
    std::fprintf(stderr, "%zu jobs: %.3f s\n", n, seconds[1]);
  }
  std::printf("%s]}\n", out.c_str());
  return 0;
}
