#pragma once
/// \file
/// Shared by the port-model tests: seeded random element values, the generated pipeline
/// evaluators run by the IR interpreter (the same double operations as the compiled code), and
/// GiNaC's H = s Z of a pipeline evaluated exactly (symbolic/rational_function.h's evaluate).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "codegen/ir.h"
#include "codegen/models/port_generator.h"
#include "symbolic/nodal_analysis.h"
#include "symbolic/rational_function.h"

namespace hisnet::testing {

using cd = std::complex<double>;

/// A log-uniform value of an element kind in the design study's ranges (a decade inside them).
inline double random_value(ElementKind kind, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) {
    return std::exp(std::log(lo) + u(rng) * (std::log(hi) - std::log(lo)));
  };
  switch (kind) {
    case ElementKind::Resistance:
      return log_uniform(1e6, 1e10);
    case ElementKind::Inertance:
      return log_uniform(1e4, 1e9);
    case ElementKind::Compliance:
      return log_uniform(1e-12, 1e-8);
  }
  return 1.0;
}

/// Random values of every parameter of a netlist, by name.
inline std::map<std::string, double> random_values(const Netlist& netlist, std::mt19937_64& rng) {
  std::map<std::string, double> out;
  for (const auto& p : netlist.parameter_names()) {
    out[p] = random_value(netlist.parameter_kind(p), rng);
  }
  return out;
}

/// A random complex frequency with |s| in [0.3, 3000] rad/s and a phase in (0, pi).
inline cd random_s(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = std::exp(std::log(0.3) + u(rng) * std::log(1e4));
  const double phase = 0.05 + u(rng) * (M_PI - 0.1);
  return std::polar(r, phase);
}

inline cd polynomial(const double* c, int degree, cd s) {
  cd out = 0;
  for (int k = degree; k >= 0; --k) out = out * s + c[k];
  return out;
}

/// H(s) of pipeline k from the generated evaluator (interpreted), for values by name.
inline Eigen::MatrixXcd generated_h(const codegen::PortModelDerivation& d,
                                    const std::vector<codegen::EvaluatorFunction>& functions,
                                    std::size_t k, const std::map<std::string, double>& values,
                                    cd s) {
  std::vector<double> bound;
  for (const auto& n : d.input_names) bound.push_back(values.at(n));
  const std::vector<double> out = codegen::evaluate(functions[k].program, bound);
  const auto& h = d.operators[k];
  const int ports = static_cast<int>(h.ports.size());
  const int dd = h.deg_den(), dn = h.deg_num();
  const cd den = polynomial(out.data(), dd, s);
  Eigen::MatrixXcd m(ports, ports);
  std::size_t at = static_cast<std::size_t>(dd + 1);
  for (int i = 0; i < ports; ++i) {
    for (int j = i; j < ports; ++j) {
      m(i, j) = m(j, i) = polynomial(out.data() + at, dn, s) / den;
      at += static_cast<std::size_t>(dn + 1);
    }
  }
  return m;
}

/// GiNaC's H = s Z of a pipeline netlist (nodal analysis in a table of its own, every entry
/// computed, no reciprocity assumed), evaluated exactly at the values.
inline Eigen::MatrixXcd symbolic_h(const Netlist& pipeline,
                                   const std::map<std::string, double>& values, cd s) {
  symbolic::SymbolTable t;
  const auto z = symbolic::nodal_impedance(pipeline, t, {.use_reciprocity = false});
  const auto k = static_cast<Eigen::Index>(z.ports.size());
  Eigen::MatrixXcd m(k, k);
  for (Eigen::Index i = 0; i < k; ++i) {
    for (Eigen::Index j = 0; j < k; ++j) {
      m(i, j) =
          s * symbolic::evaluate(z.Z[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], t,
                                 values, s);
    }
  }
  return m;
}

/// max over entries of |a - b| / |b| (an entry that vanishes measured against the largest).
inline double relative_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  const double scale = b.cwiseAbs().maxCoeff();
  double worst = 0;
  for (Eigen::Index i = 0; i < b.rows(); ++i) {
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      worst = std::max(worst, std::abs(a(i, j) - b(i, j)) / (std::abs(b(i, j)) + 1e-14 * scale));
    }
  }
  return worst;
}

}  // namespace hisnet::testing
