#include "runtime/optimization/optimizer_presets.h"

namespace hisnet::optimization::presets {

OptimizerOptions design_start_set() {
  OptimizerOptions o;
  o.global = GlobalAlgorithm::kLatinHypercube;
  o.global_fraction = 0.5;
  o.local = LocalAlgorithm::kSlsqp;
  o.local_starts = 6;
  o.start_separation = 0.15;
  o.local_initial_step = 0.1;
  o.xtol_abs = 1e-5;
  o.ftol_rel = 1e-7;
  return o;
}

OptimizerOptions linear_network_start() { return design_start_set(); }

OptimizerOptions physical_design(int max_evaluations, double max_seconds, std::uint64_t seed) {
  OptimizerOptions o;
  o.max_evaluations = max_evaluations;
  o.max_seconds = max_seconds;
  o.seed = seed;
  return o;
}

}  // namespace hisnet::optimization::presets
