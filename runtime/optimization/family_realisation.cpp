// Fitting a family member's values to its representative's branch operator (family_realisation.h,
// docs/DESIGN.md "Families").
#include "runtime/optimization/family_realisation.h"

#include <nlopt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <random>

#include "runtime/models/transfer_matrix.h"

namespace hisnet::optimization {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::array<double, kFitFrequencies>& fit_frequencies() {
  static const std::array<double, kFitFrequencies> w = [] {
    std::array<double, kFitFrequencies> out{};
    for (int k = 0; k < kFitFrequencies; ++k) {
      out[static_cast<std::size_t>(k)] = std::pow(10.0, -2.0 + 8.0 * k / (kFitFrequencies - 1));
    }
    return out;
  }();
  return w;
}

std::complex<double> branch_at(const runtime::BranchOperator& g, double w) {
  return runtime::evaluate_ratio(g.P, g.Q, {0.0, w});
}

struct FitProblem {
  const runtime::NetworkModel* member;
  const std::vector<Variable>* vars;
  std::array<std::complex<double>, kFitFrequencies> target{};
  std::vector<double> values;  // scratch, physical
  int evaluations = 0;

  double value_of(std::size_t i, double u) const {
    const Variable& v = (*vars)[i];
    return v.lower * std::pow(v.upper / v.lower, std::clamp(u, 0.0, 1.0));
  }
  double unit_of(std::size_t i, double value) const {
    const Variable& v = (*vars)[i];
    if (!(value > 0)) return 0.5;
    return std::clamp(std::log(value / v.lower) / std::log(v.upper / v.lower), 0.0, 1.0);
  }
  // Sum of squared relative errors over the grid; a smooth objective for BOBYQA.
  double residual(const double* u) {
    ++evaluations;
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = value_of(i, u[i]);
    runtime::BranchOperator g;
    try {
      g = member->branch(values);
    } catch (const std::exception&) {
      return 1e30;
    }
    double sum = 0.0;
    const auto& w = fit_frequencies();
    for (std::size_t k = 0; k < w.size(); ++k) {
      const std::complex<double> e = branch_at(g, w[k]) / target[k] - 1.0;
      sum += std::norm(e);
    }
    return std::isfinite(sum) ? sum : 1e30;
  }
};

double fit_objective(unsigned n, const double* u, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free
  return static_cast<FitProblem*>(data)->residual(u);
}

// One BOBYQA run from u (in place); returns the best residual.
double polish(FitProblem& problem, std::vector<double>& u) {
  const unsigned n = static_cast<unsigned>(u.size());
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, n);
  const std::vector<double> lo(n, 0.0), hi(n, 1.0);
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, fit_objective, &problem);
  nlopt_set_stopval(opt, 1e-26);  // far below kRealisedMismatch^2
  nlopt_set_xtol_rel(opt, 1e-15);
  nlopt_set_maxeval(opt, 300 * static_cast<int>(n) + 200);
  nlopt_set_initial_step1(opt, 0.05);
  double f = kInf;
  const nlopt_result rc = nlopt_optimize(opt, u.data(), &f);
  nlopt_destroy(opt);
  if (rc < 0 && rc != NLOPT_ROUNDOFF_LIMITED) f = problem.residual(u.data());
  return f;
}

}  // namespace

double branch_mismatch(const runtime::BranchOperator& a, const runtime::BranchOperator& b) {
  double worst = 0.0;
  for (const double w : fit_frequencies()) {
    const double e = std::abs(branch_at(a, w) / branch_at(b, w) - 1.0);
    if (!std::isfinite(e)) return kInf;
    worst = std::max(worst, e);
  }
  return worst;
}

FamilyRealisation realise_branch(const runtime::NetworkModel& member,
                                 const std::vector<Variable>& vars,
                                 const runtime::BranchOperator& target,
                                 const std::vector<std::vector<double>>& starts,
                                 std::uint64_t seed) {
  FitProblem problem{&member, &vars, {}, std::vector<double>(vars.size()), 0};
  const auto& w = fit_frequencies();
  for (std::size_t k = 0; k < w.size(); ++k) problem.target[k] = branch_at(target, w[k]);

  std::vector<std::vector<double>> units;
  for (const auto& s : starts) {
    if (s.size() != vars.size()) continue;
    std::vector<double> u(vars.size());
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = s[i] > 0 ? problem.unit_of(i, s[i]) : 0.5;
    units.push_back(std::move(u));
  }
  units.emplace_back(vars.size(), 0.5);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int r = 0; r < 8; ++r) {
    std::vector<double> u(vars.size());
    for (double& x : u) x = uniform(rng);
    units.push_back(std::move(u));
  }

  FamilyRealisation best;
  best.mismatch = kInf;
  for (std::vector<double>& u : units) {
    polish(problem, u);
    std::vector<double> values(vars.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = problem.value_of(i, u[i]);
    double mismatch = kInf;
    try {
      mismatch = branch_mismatch(member.branch(values), target);
    } catch (const std::exception&) {
    }
    if (mismatch < best.mismatch) {
      best.mismatch = mismatch;
      best.values = std::move(values);
    }
    if (best.mismatch <= kRealisedMismatch) break;
  }
  best.realised = best.mismatch <= kRealisedMismatch;
  best.evaluations = problem.evaluations;
  return best;
}

}  // namespace hisnet::optimization
