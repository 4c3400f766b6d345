#pragma once
/// \file
/// Builds the evaluators hisnet ships: the half-car host (transfer-function coefficients as
/// functions of the host parameters and the branch operators' polynomial coefficients) and, per
/// candidate network, its branch evaluator (element values and C_A → coefficients of
/// G = s Z_N + 1/C_A). Used by `hisnet-gen` (generated/) and by on-demand compilation.

#include <memory>
#include <string>
#include <vector>

#include "codegen/emitter.h"
#include "codegen/generated_file.h"
#include "network/sp_network.h"
#include "symbolic/half_car.h"
#include "symbolic/symbol_table.h"

namespace hisnet::codegen {

/// Which inputs an evaluator's Jacobian (<symbol>_jacobian, codegen/emitter.h) differentiates
/// with respect to. Spec key `"jacobian": {"inputs": "all"}` or `{"inputs": ["A_g0", ...]}`;
/// an empty list means no Jacobian.
struct JacobianSpec {
  bool all_inputs = false;
  std::vector<std::string> inputs;  ///< the columns, in order (unless all_inputs)

  static JacobianSpec all() { return {true, {}}; }
  static JacobianSpec none() { return {}; }
  bool enabled() const { return all_inputs || !inputs.empty(); }
  /// The columns as indices into `input_names` (all of them, in order, for all_inputs). Throws
  /// ValueError naming `what` for a name that is not an input or appears twice.
  std::vector<int> columns(const std::vector<std::string>& input_names,
                           const std::string& what) const;
};

struct CandidateSpec {
  std::string id;
  std::string expr;
};

struct CandidateSetSpec {
  std::string name;
  std::string elements;
  std::vector<CandidateSpec> candidates;
  /// Jacobian of every branch evaluator of the set (default: all inputs, element values and C_A).
  JacobianSpec jacobian = JacobianSpec::all();
};

struct GenerationSpec {
  std::string path;  ///< repository-relative
  std::string text;  ///< the spec file's bytes (hashed into every banner)
  std::string host_name;
  int deg_p = 3, deg_q = 2;
  std::string state_space_name;  ///< file of the state-space evaluator; empty = none
  /// Jacobian of both state-space evaluators (default: none); specs/generated.json asks for the
  /// six branch-part inputs A_g0 .. B_g2.
  JacobianSpec state_space_jacobian;
  /// File of the full car's state-space evaluators (cross-axle and per-axle, each with and
  /// without inertance); empty = none.
  std::string full_car_state_space_name;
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
/// With `jacobian` enabled the function also has its exact Jacobian with respect to those inputs,
/// by the chain rule applied to the derivation's own operation sequence (forward mode over the
/// same hash-consed program ring, so the derivatives share the values' subexpressions). Without
/// inertance the g2 columns are exactly 0 (the evaluator does not read g2).
EvaluatorFunction state_space_function(const std::string& name, bool without_inertance,
                                       const JacobianSpec& jacobian = JacobianSpec::none());

/// The mechanical part of the 7-DOF full car's state space with star pipelines in closed form
/// (symbolic/full_car_state_space_derivation.h), for the cross-axle layout (2 pipelines) or,
/// with per_axle, the per-axle one (4): inputs = full_car_host_parameters() then A_g0, A_g1,
/// A_g2, B_g0, ... of each pipeline; outputs = A (14×14), B (14×6), C (16×14), D (16×6),
/// D1 (16×6), xi (P×7), coupling (P×7), output (P×16), row-major, named "A[i][j]" etc.
/// without_inertance as state_space_function's.
EvaluatorFunction full_car_state_space_function(const std::string& name, bool per_axle,
                                                bool without_inertance);

/// A network's branch operator G = s Z_N + 1/C_A, derived with GiNaC (the expensive step, done
/// once per model: its degrees choose the host, then it is lowered; codegen/models/
/// derivation_count.h counts it), with the symbol table it is written in and the evaluator's
/// inputs (element names in canonical order, then C_A).
struct BranchDerivation {
  std::shared_ptr<symbolic::SymbolTable> symbols;
  std::vector<std::string> input_names;
  symbolic::BranchOperator g;
};

/// G of a series-parallel network (the inputs' symbols are made first, as the checked-in
/// evaluators always were, so the emitted code does not depend on the path).
BranchDerivation derive_branch(const SpNetwork& network);

/// The branch evaluator of a derivation: outputs P0..P<deg_p>, Q0..Q<deg_q> (zero-padded to
/// the host's degrees, which must hold G's); with `jacobian` enabled its exact Jacobian too.
/// `what` names the network in errors.
EvaluatorFunction branch_function(const std::string& name, const BranchDerivation& derivation,
                                  int deg_p, int deg_q, const JacobianSpec& jacobian,
                                  const std::string& what);

/// Branch evaluator of one network: inputs = the network's element names (canonical order)
/// then C_A; outputs = P0..P<deg_p>, Q0..Q<deg_q> of G = s Z_N + 1/C_A in lowest terms. Throws
/// ValueError when G needs higher degrees than the host provides. With `jacobian` enabled (the
/// default: every input) the function also has its exact Jacobian: GiNaC's derivatives of the
/// same coefficients, lowered by the same Horner scheme.
EvaluatorFunction branch_function(const std::string& name, const SpNetwork& network, int deg_p,
                                  int deg_q, const JacobianSpec& jacobian = JacobianSpec::all());

/// Every file of generated/ for the spec.
std::vector<GeneratedFile> generate_all(const GenerationSpec& spec);

}  // namespace hisnet::codegen
