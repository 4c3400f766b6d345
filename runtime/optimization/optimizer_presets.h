#pragma once
/// \file
/// Named optimiser settings: every place that runs optimize() with settings of its own takes
/// them from here, so one choice is written once (docs/DESIGN.md "The optimiser").

#include <cstdint>

#include "runtime/optimization/optimizer.h"

namespace hisnet::optimization::presets {

/// One start set of the certified design search (design_optimizer_defaults()): a 50 %
/// Latin-hypercube sample, then LD_SLSQP on the exact gradients from 6 starts 0.15 apart
/// (docs/DESIGN.md "Exact gradients"; a model without a branch Jacobian falls back to COBYLA),
/// initial step 0.1, xtol 1e-5 in u, ftol 1e-7 relative. max_evaluations and seed are the
/// caller's.
OptimizerOptions design_start_set();

/// The linear design study that gives a network's physical stage its start values
/// (study/linear_start.cpp): the same start sets as the design study.
OptimizerOptions linear_network_start();

/// The physical stage's optimisation of one physical design (study/physical_study.cpp): the
/// optimiser's defaults (GN_ISRES, 60 %, then LN_COBYLA from 3 starts) within the stage's
/// budget, time limit and seed.
OptimizerOptions physical_design(int max_evaluations, double max_seconds, std::uint64_t seed);

}  // namespace hisnet::optimization::presets
