#pragma once
/// \file
/// What a network-level design study is asked to do (docs/DESIGN.md, "The problem for one
/// candidate"): the load cases and cost, the search bounds of the element values by kind, the
/// certified search's settings and the optimiser's. Validated once, before any optimisation.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "runtime/optimization/full_car_design_evaluator.h"
#include "runtime/optimization/optimizer.h"
#include "runtime/vehicle/cost_evaluator.h"

namespace hisnet::study {

/// [lower, upper] of one positive value (SI units).
struct ValueBounds {
  double lower = 0.0;
  double upper = 0.0;
};

/// What a study parameter is: an element of the candidate branch (its kind from the network
/// layer's naming rule, network/element.h) or the accumulator compliance C_A.
enum class ParameterKind { kResistance, kInertance, kCompliance, kAccumulator };

/// The kind of a model parameter ("C_A", or an element name such as "R1", "I", "C2"). Throws
/// OptionError for a name that is neither.
ParameterKind parameter_kind(const std::string& name);
/// True for C_A and for an element name, also with a site suffix (R1@R_Au, a value of its own at
/// one site: enumeration/placement.h).
bool is_parameter_name(const std::string& name);
/// SI unit of a kind: "Pa s/m^3", "kg/m^4", "m^3/Pa".
const char* parameter_unit(ParameterKind kind);
/// Unit of a parameter by its kind; "" for a name of no kind.
std::string parameter_unit(const std::string& name);

/// Search bounds of the element values (docs/MODEL.md §7). A parameter's bounds come from
/// `overrides` by its exact name (e.g. "R1", "C_A"), else from its kind.
struct DesignBounds {
  ValueBounds R{1e5, 1e11};      ///< resistance (Pa s/m^3)
  ValueBounds I{1e3, 1e10};      ///< inertance (kg/m^4)
  ValueBounds C{1e-13, 1e-7};    ///< compliance (m^3/Pa)
  ValueBounds C_A{5e-11, 2e-9};  ///< accumulator compliance (m^3/Pa)
  std::map<std::string, ValueBounds> overrides;

  /// Bounds of one parameter; throws OptionError for a name of no known kind.
  ValueBounds for_parameter(const std::string& name) const;
  /// Sets R, I, C, C_A, or an override for any other name. Throws OptionError when the bounds
  /// are not 0 < lower < upper < inf (the message names the parameter and the values).
  void set(const std::string& name, ValueBounds bounds);
  /// Throws OptionError naming the first bad entry.
  void validate() const;
  nlohmann::ordered_json to_json() const;
};

/// The settings of one start set of the study (docs/DESIGN.md): a Latin-hypercube sample of
/// half the set's evaluations, then LD_SLSQP from the best distinct points with exact gradients.
optimization::OptimizerOptions design_optimizer_defaults();

/// Evaluations of one start set for a problem of n variables (grows with n).
int default_set_evaluations(std::size_t n);

struct DesignOptions {
  runtime::CostOptions cost;  ///< load cases, step, hold, J norm (peak or RMS)
  DesignBounds bounds;
  /// Whether `bounds` also applies to the optimised benchmark. By default it is optimised within
  /// the default DesignBounds, so narrowing the candidates' ranges never handicaps the
  /// reference the improvements are measured against.
  bool bound_benchmark = false;
  /// Cap on the evaluations of one candidate over all its start sets (>= 10); the search stops
  /// earlier when the candidate is certified.
  int budget = 60000;
  int start_sets = 3;       ///< independent start sets that must agree (certificate), [1, 100]
  double tolerance = 5e-4;  ///< relative agreement of the start sets, (0, 0.1]
  int max_sets = 24;        ///< independent start sets run at most, [start_sets, 1000]
  /// Evaluations of one start set; 0 = default_set_evaluations(number of variables).
  int set_evaluations = 0;
  /// Evaluations of the gradient polish that ends every start set (LD_SLSQP from the set's
  /// best point with exact gradients, certified_search.h); 0 = none (the default: the sets'
  /// local solver is SLSQP already; a polish helps derivative-free sets, e.g. --local cobyla).
  /// Used for models with a branch Jacobian (every generated and compiled one). [0, 10000].
  int gradient_polish = 0;
  /// Global seed; each candidate's seed is derived from it and the candidate network's
  /// structural signature (config_hash.h), so a network gets the same stream in any study.
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0 = every core (std::thread::hardware_concurrency); no effect on results
  /// A point whose fastest pole exceeds this (rad/s) is infeasible: with element values at
  /// extreme ratios (e.g. R/I ~ 1e8 s^-1) the branch realisation carries large cancelling
  /// terms and the simulated peaks lose accuracy (measured: 0.006 % at 1e6, 0.3 % at 1e7,
  /// > 20 % at 1e8 rad/s). Must be > 0.
  double max_pole_magnitude = 1e6;
  /// Base optimiser settings; max_evaluations, seed and extra_constraints are set per
  /// candidate. Default: design_optimizer_defaults().
  optimization::OptimizerOptions optimizer = design_optimizer_defaults();
  /// The canonical text, values included, of a host netlist of the user's own (`design --host`
  /// with another host than the shipped one); empty otherwise. Every result depends on the
  /// host's numbers (the benchmark and its roll reference among them), so it is in every config
  /// hash; written to the JSON only when set, so the hashes of other studies are unchanged.
  std::string host_netlist;
  /// The full car's study (`design --vehicle-model full-car`, docs/MODEL.md §5.8): the
  /// candidates' branch at the accumulator branches of the full car's layout, J over the bump
  /// at its corner, and the pitch-in-braking and warp-stiffness constraints beside the roll one.
  /// Unset: the half car's study. Written to the JSON only when set, so half-car hashes stay.
  std::optional<optimization::FullCarCostOptions> full_car;

  /// Throws OptionError (name, value, allowed range) for any bad entry, including the load
  /// cases' own options.
  void validate() const;
  /// Every field (config hashes are built from it; tests/study/design_options_test.cpp fails
  /// when a field is added without being written here).
  nlohmann::ordered_json to_json() const;
};

}  // namespace hisnet::study
