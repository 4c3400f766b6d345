#pragma once
/// \file
/// Sizing the physical benchmark's orifices from the network benchmark's linear resistances
/// (the paper's Fig. 5 step; docs/MODEL.md §4): the least-squares line through the origin fitted to
/// the turbulent orifice law Δp = ρ Q²/(2 C_d² A_o²) over 0 <= Q <= Q_max has slope
/// R_eq = (3/8) ρ Q_max/(C_d² A_o²), so d_o follows from R_eq and Q_max. Q_max is the peak flow
/// through that orifice in the bump run: first from the linear network benchmark, then from the
/// physical benchmark itself until the sizing is self-consistent (fixed point).

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "physical/branch_design.h"
#include "physical/physical_cost.h"
#include "physical/physical_parameters.h"
#include "physical/plot.h"
#include "runtime/vehicle/parameters.h"

namespace hisnet::physical {

struct OrificeFit {
  std::string name;  ///< "d_a", "d_u", "d_l"
  std::string description;
  double target_resistance = 0.0;  ///< the linear R being replaced (Pa s/m^3)
  double flow_max = 0.0;           ///< Q_max (m^3/s)
  double diameter = 0.0;           ///< fitted d_o (m)
  double discharge_coefficient = 0.0;
  /// Numerical least-squares slope of the sampled turbulent law over [0, Q_max] at d_o
  /// (equals target_resistance up to the sampling; a check of the closed form).
  double sampled_fit_resistance = 0.0;
  /// The same fit of the full law (with its laminar zone) actually simulated.
  double full_law_fit_resistance = 0.0;
  /// Small-signal resistance of the orifice at zero flow, sqrt(p_cr)/K.
  double zero_flow_tangent_resistance = 0.0;

  nlohmann::json to_json() const;
};

/// Fits one orifice (C_d, λ_cr and ρ from params). Throws runtime::ParameterError for a
/// non-positive resistance or flow.
OrificeFit fit_orifice(const std::string& name, const std::string& description, double resistance,
                       double flow_max, const PhysicalParameters& params);

/// Δp–Q curve vs fitted line and R_eq vs d_o (the paper's Fig. 5 (a) and (b)).
PlotFiles write_fit_plot(const OrificeFit& fit, const PhysicalParameters& params,
                         const std::filesystem::path& dir);

struct BenchmarkSizing {
  PhysicalParameters params;  ///< input params with d_u, d_l from the fit
  BranchDesign branch;        ///< the accumulator-inlet orifice `R_a` with d_a from the fit
  OrificeFit accumulator_inlet, upper_valve, lower_valve;
  std::vector<double> branch_flow_history;  ///< Q_max of the accumulator inlet per iteration
  int iterations = 0;
  bool converged = false;  ///< relative change of every Q_max below the tolerance
};

/// Sizes d_a (from vehicle.R_a), and d_u, d_l (from R_u, R_l) when params.valve_model is
/// kOrifice. Iterates at most max_iterations physical bump runs, stopping when every Q_max
/// changes by less than tolerance (relative). Throws SolverError if a bump run fails.
BenchmarkSizing size_physical_benchmark(const runtime::VehicleParameters& vehicle,
                                        const PhysicalParameters& params,
                                        const PhysicalCostOptions& options, int max_iterations = 6,
                                        double tolerance = 0.01);

/// The physical benchmark branch: one orifice `R_a` of diameter d_a.
BranchDesign benchmark_branch_design(double accumulator_orifice_diameter,
                                     const PhysicalParameters& params);

}  // namespace hisnet::physical
