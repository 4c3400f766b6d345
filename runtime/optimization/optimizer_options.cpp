/// \file
/// OptimizerOptions: its checks and its identity (to_json, for config hashes).

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include <string>
#include "runtime/optimization/optimizer_number.h"

#include "runtime/errors.h"
#include "runtime/optimization/optimizer.h"

namespace hisnet::optimization {

namespace {

void require(bool ok, const std::string& name, double value, const std::string& range) {
  if (!ok) {
    throw runtime::OptionError("optimizer option " + name + " = " + detail::message_number(value) +
                               " is out of range (" + range + ")");
  }
}

}  // namespace

void OptimizerOptions::validate() const {
  require(max_evaluations >= 10, "max_evaluations", max_evaluations, ">= 10");
  require(std::isfinite(max_seconds) && max_seconds > 0, "max_seconds", max_seconds, "finite, > 0");
  require(std::isfinite(global_fraction) && global_fraction >= 0 && global_fraction <= 1,
          "global_fraction", global_fraction, "[0, 1]");
  require(local_starts >= 1 && local_starts <= 1000, "local_starts", local_starts, "[1, 1000]");
  require(std::isfinite(start_separation) && start_separation >= 0 && start_separation <= 1,
          "start_separation", start_separation, "[0, 1]");
  require(std::isfinite(local_initial_step) && local_initial_step > 0 && local_initial_step <= 0.5,
          "local_initial_step", local_initial_step, "(0, 0.5]");
  require(std::isfinite(xtol_abs) && xtol_abs > 0, "xtol_abs", xtol_abs, "finite, > 0");
  require(std::isfinite(ftol_rel) && ftol_rel > 0, "ftol_rel", ftol_rel, "finite, > 0");
  require(std::isfinite(feasibility_tolerance) && feasibility_tolerance >= 0,
          "feasibility_tolerance", feasibility_tolerance, "finite, >= 0");
  require(std::isfinite(penalty_weight) && penalty_weight > 0, "penalty_weight", penalty_weight,
          "finite, > 0");
  require(std::isfinite(failure_objective), "failure_objective", failure_objective, "finite");
  require(std::isfinite(failure_constraint) && failure_constraint > feasibility_tolerance,
          "failure_constraint", failure_constraint, "finite, > feasibility_tolerance");
  require(std::isfinite(bound_tolerance) && bound_tolerance >= 0 && bound_tolerance < 0.5,
          "bound_tolerance", bound_tolerance, "[0, 0.5)");
  require(extra_constraints >= 0 && extra_constraints <= 100, "extra_constraints",
          extra_constraints, "[0, 100]");
  require(objective_parts >= 0 && objective_parts <= 100, "objective_parts", objective_parts,
          "[0, 100]");
  require(isres_population >= 0 && isres_population <= 100000, "isres_population", isres_population,
          "0 (NLopt default) or [1, 100000]");
}

nlohmann::ordered_json OptimizerOptions::to_json() const {
  // Every data member, in declaration order: a field added to OptimizerOptions makes this
  // declaration fail to compile until it is serialised below (or, like
  // evaluate_with_gradient, declared not to affect results), and
  // tests/optimization/optimizer_options_json_test.cpp lists it.
  const auto& [max_evaluations_, max_seconds_, seed_, global_, local_, global_fraction_,
               local_starts_, use_full_budget_, start_separation_, local_initial_step_, xtol_abs_,
               ftol_rel_, feasibility_tolerance_, penalty_weight_, failure_objective_,
               failure_constraint_, bound_tolerance_, isres_population_, extra_constraints_,
               objective_parts_, start_points_, evaluate_with_gradient_] = *this;
  (void)evaluate_with_gradient_;  // the same problem as the evaluation function: no identity
  // The first 16 keys are, in order and value, those of the design study's config hash before
  // this function existed (design.cpp optimizer_json); the fields it missed follow.
  return {{"max_seconds", max_seconds_},
          {"global", static_cast<int>(global_)},
          {"local", static_cast<int>(local_)},
          {"global_fraction", global_fraction_},
          {"local_starts", local_starts_},
          {"use_full_budget", use_full_budget_},
          {"start_separation", start_separation_},
          {"local_initial_step", local_initial_step_},
          {"xtol_abs", xtol_abs_},
          {"ftol_rel", ftol_rel_},
          {"feasibility_tolerance", feasibility_tolerance_},
          {"penalty_weight", penalty_weight_},
          {"failure_objective", failure_objective_},
          {"failure_constraint", failure_constraint_},
          {"bound_tolerance", bound_tolerance_},
          {"isres_population", isres_population_},
          {"max_evaluations", max_evaluations_},
          {"seed", seed_},
          {"extra_constraints", extra_constraints_},
          {"objective_parts", objective_parts_},
          {"start_points", start_points_}};
}

}  // namespace hisnet::optimization
