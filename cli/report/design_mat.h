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
///                         matrices are empty when they are (a failed candidate)
///   best                  the best candidate's id ('' when none is feasible), theta_ref_deg

#include <vector>

#include "cli/report/mat_file.h"
#include "runtime/models/network_model.h"
#include "runtime/vehicle/parameters.h"
#include "study/design_study.h"

namespace hisnet::cli::report {

/// The state-space fields A, B, C, D, D1, state_names, input_names, output_names of `s`.
void write_state_space_fields(MatStruct& s, const runtime::StateSpace& ss);

/// Writes the variables above into `mat` (not committed). `candidates` are the study's, in the
/// report's input order (report.candidates[i] is candidates[i]).
void write_design_mat(MatFileWriter& mat, const study::DesignReport& report,
                      const runtime::NetworkModel& benchmark,
                      const std::vector<study::DesignCandidate>& candidates,
                      const runtime::VehicleParameters& vehicle);

}  // namespace hisnet::cli::report
