#pragma once
/// \file
/// The table of checked-in evaluators (hand-written interface; generated/catalogue.cpp, its
/// contents, is written by `make regenerate`).

#include <string>
#include <vector>

namespace hisnet::generated {

/// Signature of every generated evaluator: inputs in, outputs out; noexcept, allocation-free.
using Evaluator = void (*)(const double* in, double* out) noexcept;

/// The half-car host: transfer-function coefficients from host parameters and branch
/// coefficients (see generated/README.md for the layout).
struct HostEntry {
  const char* name;
  Evaluator tf;
  Evaluator layout;  ///< no inputs; outputs deg_p, deg_q, deg_den
  int deg_p;
  int deg_q;
  const char* spec_hash;
};

/// One candidate network's branch evaluator: parameters (element names, then C_A) →
/// P0..P<deg_p>, Q0..Q<deg_q> of G = s Z_N + 1/C_A.
struct BranchEntry {
  const char* set;
  const char* id;
  const char* expr;
  std::vector<std::string> parameters;
  Evaluator fn;
  /// Its exact Jacobian with respect to every parameter, out[i * parameters.size() + j] =
  /// d out_i / d parameters[j] (row-major over fn's outputs); nullptr when the candidate set
  /// was generated without one.
  Evaluator jacobian;
};

const HostEntry& host() noexcept;
const std::vector<BranchEntry>& branches();

}  // namespace hisnet::generated
