#pragma once
/// \file
/// `hisnet design --mat FILE`: the study in one MAT-file (README.md, "MATLAB, Octave and
/// Python"; docs/CLI.md). Variables:
///   table                 the ranked table as a struct of columns, one row per design
///                         (benchmark, optimised benchmark, then the candidates by rank):
///                         id, network, role, J, peak_roll_deg, feasible, certified,
///                         spread_pct, improvement_vs_benchmark_pct,
///                         improvement_vs_optimised_benchmark_pct, status, evaluations, rank;
///                         MATLAB's struct2table(s.table) makes it a table
///   benchmark, optimised_benchmark
///                         one struct each (the fields below)
///   candidates            1 x n struct array, by rank: each design's record (id, network,
///                         role, J, ...), parameters (cell), value_vector (in parameter
///                         order), values (a struct by parameter name, each made a MATLAB
///                         identifier: R@R_Au is R_R_Au), and the optimised
///                         state space: A, B, C, D, D1, state_names, input_names,
///                         output_names, poles_re, poles_im, stable; ss_message says why the
///                         matrices are empty when they are (a failed candidate);
///                         state_space_of names the design whose model and values built them:
///                         its own id, or for an optimum at a limit (an element at 0 or inf)
///                         the simpler candidate it reduces to
///   best                  the best candidate's id ('' when none is feasible), theta_ref_deg
///   vehicle_model         'half-car' or 'full-car'; J_unit: 'N', 'm' or 'm/s^2'
/// On the full car (`design --vehicle-model full-car`) every design struct and the table also
/// carry peak_pitch_deg and warp_stiffness_N_per_m, the state spaces are the 7-DOF car's (the
/// layout's or the host's, as the study evaluated them), and pitch_ref_deg, warp_limit_N_per_m
/// are written beside theta_ref_deg.

#include <functional>
#include <vector>

#include "cli/report/mat_file.h"
#include "runtime/models/network_model.h"
#include "runtime/vehicle/parameters.h"
#include "study/design_study.h"

namespace hisnet::cli::report {

/// The state-space fields A, B, C, D, D1, state_names, input_names, output_names of `s`.
void write_state_space_fields(MatStruct& s, const runtime::StateSpace& ss);

/// A design's state space at its bound values: the half car's NetworkModel::state_space, or
/// the full car's evaluator (optimization::FullCarDesignEvaluator::state_space).
using StateSpaceOf = std::function<runtime::StateSpace(const runtime::NetworkModel& model,
                                                       const std::vector<double>& bound)>;

/// Writes the variables above into `mat` (not committed). `candidates` are the study's, in the
/// report's input order (report.candidates[i] is candidates[i]); `state_space` builds each
/// design's matrices.
void write_design_mat(MatFileWriter& mat, const study::DesignReport& report,
                      const runtime::NetworkModel& benchmark,
                      const std::vector<study::DesignCandidate>& candidates,
                      const StateSpaceOf& state_space);

}  // namespace hisnet::cli::report
