#include "runtime/optimization/optimizer_starts.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

namespace hisnet::optimization {

namespace {

double max_norm_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

}  // namespace

std::vector<std::vector<double>> distinct_archive_points(const std::vector<Record>& archive,
                                                         const OptimizerOptions& options,
                                                         std::size_t max_starts) {
  std::vector<const Record*> order;
  order.reserve(archive.size());
  for (const Record& r : archive) order.push_back(&r);
  const double tol = options.feasibility_tolerance;
  std::stable_sort(order.begin(), order.end(), [tol](const Record* a, const Record* b) {
    const bool fa = a->g <= tol, fb = b->g <= tol;
    if (fa != fb) return fa;
    return fa ? a->f < b->f : a->g < b->g;
  });
  std::vector<std::vector<double>> starts;
  for (const Record* r : order) {
    if (starts.size() >= max_starts) break;
    bool distinct = true;
    for (const auto& s : starts) {
      if (max_norm_distance(s, r->u) < options.start_separation) {
        distinct = false;
        break;
      }
    }
    if (distinct) starts.push_back(r->u);
  }
  return starts;
}

std::vector<std::vector<double>> choose_starts(const std::vector<Record>& archive,
                                               const std::vector<std::vector<double>>& warm,
                                               const std::vector<double>& initial,
                                               const OptimizerOptions& options) {
  std::vector<std::vector<double>> starts = distinct_archive_points(archive, options, kMaxStarts);
  if (!warm.empty()) {  // warm starts first, then the archive's points not too near them
    std::vector<std::vector<double>> merged = warm;
    for (auto& s : starts) {
      bool distinct = true;
      for (const auto& w : warm) {
        distinct = distinct && max_norm_distance(s, w) >= options.start_separation;
      }
      if (distinct) merged.push_back(std::move(s));
    }
    starts = std::move(merged);
  }
  if (options.global == GlobalAlgorithm::kNone) {
    std::mt19937_64 rng(stage_seed(options.seed, 1));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    if (warm.empty()) starts.assign(1, initial);
    while (starts.size() < kMaxStarts) {
      std::vector<double> u(initial.size());
      for (double& v : u) v = unit(rng);
      starts.push_back(std::move(u));
    }
  }
  return starts;
}

}  // namespace hisnet::optimization
