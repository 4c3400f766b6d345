#pragma once
/// \file
/// Builds the evaluators hisnet ships: the half-car host (transfer-function coefficients as
/// functions of the host parameters and the branch operators' polynomial coefficients) and, per
/// candidate network, its branch evaluator (element values and C_A → coefficients of
/// G = s Z_N + 1/C_A). Used by `hisnet-gen` (generated/) and by on-demand compilation.

#include <string>
#include <vector>

#include "codegen/emitter.h"
#include "codegen/generated_file.h"
#include "network/sp_network.h"

namespace hisnet::codegen {

struct CandidateSpec {
  std::string id;
  std::string expr;
};

struct CandidateSetSpec {
  std::string name;
  std::string elements;
  std::vector<CandidateSpec> candidates;
};

struct GenerationSpec {
  std::string path;  ///< repository-relative
  std::string text;  ///< the spec file's bytes (hashed into every banner)
  std::string host_name;
  int deg_p = 3, deg_q = 2;
  std::string state_space_name;  ///< file of the state-space evaluator; empty = none
  std::vector<CandidateSetSpec> candidate_sets;
};

/// Reads specs/generated.json; errors name the file and the key.
GenerationSpec read_generation_spec(const std::string& repo_root, const std::string& spec_path);

/// Host evaluator `<name>`: inputs = half_car_host_parameters() then P_A0..P_A<p>, Q_A0..Q_A<q>,
/// P_B..., Q_B...; outputs = den[0..Dd] then num[o][u][0..Dd+1] for the 9 outputs × 3 inputs
/// (ascending powers of s, zero-padded). And `layout`: no inputs, outputs
/// [deg_p, deg_q, Dd].
std::vector<EvaluatorFunction> host_functions(const std::string& name, int deg_p, int deg_q);

/// The mechanical part of the half-car state space in closed form
/// (symbolic/half_car_state_space_derivation.h): inputs = half_car_host_parameters() then A_g0,
/// A_g1, A_g2, B_g0, B_g1, B_g2; outputs = A (8×8), B (8×3), C (9×8), D (9×3), D1 (9×3),
/// xi (2×4), coupling (2×4), output (2×9), row-major, named "A[i][j]" etc. With
/// without_inertance, A_g2 and B_g2 are taken as 0 (inputs kept, unused): the mass matrix is
/// diagonal and the evaluator much shorter; the runtime uses it when both g2 are exactly 0.
EvaluatorFunction state_space_function(const std::string& name, bool without_inertance);

/// Branch evaluator of one network: inputs = the network's element names (canonical order)
/// then C_A; outputs = P0..P<deg_p>, Q0..Q<deg_q> of G = s Z_N + 1/C_A in lowest terms. Throws
/// ValueError when G needs higher degrees than the host provides.
EvaluatorFunction branch_function(const std::string& name, const SpNetwork& network, int deg_p,
                                  int deg_q);

/// Every file of generated/ for the spec.
std::vector<GeneratedFile> generate_all(const GenerationSpec& spec);

}  // namespace hisnet::codegen
