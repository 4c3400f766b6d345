#pragma once
/// \file
/// Realising a network as physical parts (the paper's step 3; docs/MODEL.md §4, §9): every element
/// keeps its place in the topology and becomes a part whose linearised law starts at the
/// linear optimum's value (the element laws of docs/MODEL.md §4 inverted):
///   R → orifice:   d_o from R_eq = (3/8) ρ Q_max/(C_d² A_o²), Q_max the physical
///                  benchmark's peak branch flow; when pipes are in series with the orifice
///                  their laminar resistance is taken off R first (the orifice supplies the
///                  rest, at least a tenth of R).
///   I → pipe, coiled into a helix of mean diameter `coil_diameter` by default (0: straight;
///                  components/pipe.h): I = ρL/A_p fixes L for a diameter d; d is chosen so the
///                  pipe's own laminar resistance 128μL/(πd⁴) is `pipe_resistance_share` of the R
///                  in series with it, or, with no series R, `parasitic_ratio` of the inertance's
///                  impedance I·2π f_ref (I/R_lam = ρd²/(32μ), docs/MODEL.md §4).
///   C → dual-spring device: C = A_d²/(k_1 + k_2) with k_1 = k_2 and the default piston
///                  area, adjusted when k would leave its bounds.
///   C_A → accumulator: V_g0 = C_A n p_0 (docs/MODEL.md §4), V_acc = V_g0 (p_0/p_pre)^{1/n_c} at
///                  the base precharge ratio p_pre/p_0.
/// Values clamped to the design-variable bounds are reported (`adjustments`).

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "physical/branch_design.h"
#include "physical/physical_parameters.h"

namespace hisnet::physical {

/// One accumulator-branch design of both pipelines: the parts and the accumulator.
struct PhysicalDesign {
  BranchDesign branch;
  double accumulator_volume = 1.4e-3;  ///< V_acc (m^3)
  double precharge_pressure = 1.5e6;   ///< p_pre absolute (Pa)

  /// params with the accumulator volume and precharge replaced.
  PhysicalParameters apply(const PhysicalParameters& params) const;
  /// {"name": {"value", "unit"}} of every design parameter (parts, then the accumulator).
  nlohmann::json parameters_json() const;
};

/// Box bounds of the physical design variables (SI).
struct PartBounds {
  double orifice_diameter_min = 1e-3, orifice_diameter_max = 0.03;
  double pipe_diameter_min = 4e-3, pipe_diameter_max = 0.05;
  double pipe_length_min = 0.05, pipe_length_max = 100.0;
  double spring_rate_min = 1e2, spring_rate_max = 1e7;  ///< k_1 + k_2
  double piston_area_min = 2e-4, piston_area_max = 2e-2;
  double accumulator_volume_min = 1e-4, accumulator_volume_max = 6e-3;
  double precharge_ratio_min = 0.2, precharge_ratio_max = 0.95;  ///< p_pre / p_0

  /// Every field (physical/options_json.cpp), for the physical study's config hash.
  nlohmann::ordered_json to_json() const;
  void validate() const;  ///< throws runtime::OptionError
};

struct RealisationRules {
  double pipe_resistance_share = 0.5;  ///< R_lam of a pipe / the R in series with it
  double parasitic_ratio = 0.1;        ///< R_lam / (I 2π f_ref) without a series R
  double reference_frequency = 1.5;    ///< f_ref (Hz), body modes
  double piston_area = 1.9635e-3;      ///< default A_d (m^2): 50 mm bore
  /// Mean coil diameter D_c of a realised inertance (m), 0 for a straight pipe. 0.12 m: a
  /// coil that sits beside a 50 mm cylinder; raised to 3 bores for a wider pipe.
  double coil_diameter = 0.12;
  PartBounds bounds;

  /// Every field (physical/options_json.cpp), for the physical study's config hash.
  nlohmann::ordered_json to_json() const;
};

struct InitialDesign {
  PhysicalDesign design;
  std::vector<std::string> adjustments;  ///< values moved onto a bound, in words
};

/// The starting physical design for `network` with linear element values (every element of
/// the network, plus "C_A"). Throws runtime::ParameterError for a missing or non-positive value.
InitialDesign initial_design(const SpNetwork& network, const std::map<std::string, double>& values,
                             const PhysicalParameters& params, double flow_max,
                             const RealisationRules& rules = {});

/// One optimisation variable of a physical design.
struct DesignVariable {
  std::string name;
  std::string unit;
  double lower;
  double upper;
  std::function<double(const PhysicalDesign&)> get;
  std::function<void(PhysicalDesign&, double)> set;
};
/// Orifice diameters, pipe diameters and lengths, device spring rates (k_1 = k_2 = k/2) and
/// piston areas, V_acc and p_pre (bounds from rules.bounds, p_pre as a fraction of p_0). A coiled
/// pipe's coil is rules.coil_diameter, widened to 3 bores as its bore grows.
std::vector<DesignVariable> design_variables(const PhysicalDesign& design,
                                             const PhysicalParameters& params,
                                             const RealisationRules& rules);

/// Linearised element values of a design at the static point (docs/MODEL.md §4): orifice tangent
/// resistance at zero flow, pipe inertance ρL/A (its laminar resistance as "<I>.R_lam"),
/// device compliance A_d²/(k_1+k_2) (piston inertance as "<C>.I_p"), C_A = V_g0/(n p_0).
std::map<std::string, double> linearised_values(const PhysicalDesign& design,
                                                const PhysicalParameters& params);

}  // namespace hisnet::physical
