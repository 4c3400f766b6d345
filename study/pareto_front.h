#pragma once
/// \file
/// The ride-roll trade of one design (docs/DESIGN.md, "Pareto fronts"; docs/MODEL.md §5.5): the
/// front of the bump cost J against the peak fishhook roll, by the epsilon-constraint method.
/// For each roll limit theta_k = r_k theta_ref of an ascending grid that contains r = 1, the
/// element values and C_A minimise J subject to peak |theta| <= theta_k. The point at r = 1 is
/// the network-level study's certified optimum itself; the sweep runs outward from it, each point
/// warm-started from its neighbour's optimum (and the study's), and a point never keeps a J worse
/// than its tighter neighbour's (that point satisfies the looser limit too), so J is
/// non-increasing along the front.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/models/network_model.h"
#include "runtime/optimization/design_evaluator.h"
#include "runtime/vehicle/parameters.h"
#include "study/candidate_result.h"
#include "study/design_options.h"

namespace hisnet::study {

/// Version of a stored front's schema (pareto fronts in OUT/fronts.jsonl).
inline constexpr const char* kParetoFrontFormat = "hisnet-pareto-front-1";

struct ParetoOptions {
  /// Roll limits of the grid, spaced evenly over [roll_low, roll_high] times theta_ref, plus
  /// r = 1 when the spacing misses it. [3, 200].
  int points = 11;
  double roll_low = 0.8;   ///< (0, 1]: the tightest limit / theta_ref
  double roll_high = 1.2;  ///< [1, 10]: the loosest limit / theta_ref (> roll_low)
  /// Evaluations of one front point; 0 = default_point_evaluations(number of variables).
  int point_evaluations = 0;

  /// The grid's ratios r_k, ascending, with 1 among them.
  std::vector<double> roll_ratios() const;
  /// Throws OptionError (name, value, allowed range).
  void validate() const;
  /// Every field (the fronts' config hashes are built from it).
  nlohmann::ordered_json to_json() const;
};

/// Evaluations of one front point for n variables: 150 + 100 n.
int default_point_evaluations(std::size_t n);

/// One point of a front: the optimum under one roll limit.
struct FrontPoint {
  double roll_ratio = 1.0;               ///< theta_k / theta_ref
  double roll_limit = 0.0;               ///< theta_k (rad)
  bool feasible = false;                 ///< peak roll <= theta_k at a usable optimum
  double J = 0.0;                        ///< N (inf when no feasible point was found)
  double peak_roll = 0.0;                ///< rad (inf when the point could not be evaluated)
  std::map<std::string, double> values;  ///< SI, by parameter name
  int evaluations = 0;                   ///< spent on this point (0 for the study's own optimum)
  /// Where the point comes from: "design" (the study's certified optimum, r = 1), "sweep" (its
  /// own epsilon-constraint optimisation), "tighter_limit" (its tighter neighbour's optimum,
  /// which was better) or "limit ID" (the front of a simpler network ID it contains was better
  /// at this roll limit: values then hold 0 or inf for the element that vanishes, as an at-limit
  /// optimum of the study does).
  std::string source;
  std::string status;  ///< the optimiser's status (OptimizeStatus name), or the design's

  nlohmann::ordered_json to_json() const;
  static FrontPoint from_json(const nlohmann::json& j);
};

/// The front of one design (the optimised benchmark or a candidate).
struct ParetoFront {
  std::string id;                  ///< report id: "optimised_benchmark", "N17", ...
  std::string role;                ///< "optimised_benchmark" or "candidate"
  std::string network;             ///< network text
  std::vector<FrontPoint> points;  ///< ascending roll limit (ParetoOptions::roll_ratios())
  int evaluations = 0;             ///< over the sweep (the study's optimum not counted)
  double seconds = 0.0;            ///< wall time of the sweep
  std::string config_hash;         ///< the anchor's config hash and the Pareto options
  bool reused = false;             ///< taken from the front store, not recomputed

  /// The point at r = 1 (the study's optimum).
  const FrontPoint& anchor() const;
  nlohmann::ordered_json to_json() const;  ///< with "format" first
  static ParetoFront from_json(const nlohmann::json& j);
};

/// What every front is measured against: the un-optimised benchmark's J and peak roll.
struct ParetoReferences {
  double J = 0.0;      ///< N
  double theta = 0.0;  ///< rad
};

/// Sweeps the front of `model` from the study's optimum `anchor` (its values; an at-limit
/// optimum's 0 and inf are taken to the bounds for the sweep's starts). `variables` are the
/// study's for this model. Seeds derive from `seed` and the grid index. Not ok points (nothing
/// feasible under a tight limit) are kept with feasible = false.
ParetoFront sweep_front(const runtime::NetworkModel& model, const CandidateResult& anchor,
                        const std::vector<optimization::Variable>& variables,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        const optimization::DesignEvaluator& evaluator, const ParetoReferences& ref,
                        const ParetoOptions& pareto, std::uint64_t seed);

}  // namespace hisnet::study
