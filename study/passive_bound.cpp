// The passive bound of one degree (passive_bound.h).
#include "study/passive_bound.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <thread>

#include "network/sp_network.h"
#include "runtime/errors.h"
#include "runtime/optimization/certified_search.h"
#include "runtime/optimization/optimizer.h"
#include "runtime/optimization/point_cost.h"
#include "study/bound_problem.h"
#include "study/config_hash.h"
#include "study/design_record.h"
#include "study/network_storage_form.h"

namespace hisnet::study {

using optimization::Evaluation;
using optimization::OptimizeResult;
using optimization::PointCost;
using optimization::Variable;
using runtime::OptionError;
using runtime::PassiveImpedanceFamily;
using runtime::PassiveRealisation;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRadToDeg = 180.0 / M_PI;
/// The bound is "met" by a network within this relative gap (the certificate's tolerance).
constexpr double kMetTolerance = 5e-4;

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::vector<std::complex<double>> roots(const runtime::Polynomial& p) {
  const runtime::Polynomial q = runtime::trimmed(p);
  const int d = runtime::degree(q);
  if (d < 1) return {};
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(d, d);
  for (int i = 0; i < d; ++i) companion(0, i) = -q[static_cast<std::size_t>(d - 1 - i)] / q.back();
  for (int i = 1; i < d; ++i) companion(i, i - 1) = 1.0;
  const Eigen::VectorXcd r = companion.eigenvalues();
  std::vector<std::complex<double>> out(r.data(), r.data() + r.size());
  std::sort(out.begin(), out.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return out;
}

struct WarmStart {
  std::string id;
  double J;
  std::vector<double> x;
};

// The study's feasible optima of at most `degree` reactive elements, mapped exactly into the
// family's parameters (lowest J first).
std::vector<WarmStart> warm_starts(const DesignReport& design, const PassiveImpedanceFamily& family,
                                   int degree, std::vector<std::string>& unmapped) {
  std::vector<const CandidateResult*> results{&design.optimised_benchmark};
  for (const CandidateResult& c : design.candidates) results.push_back(&c);
  std::vector<WarmStart> out;
  for (const CandidateResult* c : results) {
    if (!c->feasible || c->at_limit || !usable_status(c->status)) continue;
    if (reactive_elements(c->network) > degree) continue;
    const auto C_A = c->values.find("C_A");
    if (C_A == c->values.end()) continue;
    PassiveRealisation r;
    try {
      r = storage_form(parse_sp_network(c->network), c->values);
    } catch (const std::exception&) {
      unmapped.push_back(c->id);  // an element without a finite value: no exact map
      continue;
    }
    if (r.states() > family.states() || (r.l > 0 && !family.improper()))
      continue;  // not its family
    const auto u = family.parameters_of(padded(r, family.states() - r.states()));
    if (!u) {
      unmapped.push_back(c->id);  // an entry beyond the range: the bound may miss it
      continue;
    }
    std::vector<double> x;
    for (const double ui : *u) x.push_back(carried(ui));
    x.push_back(C_A->second);
    out.push_back({c->id, c->J, std::move(x)});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.J < b.J; });
  return out;
}

BoundFamilyResult search_family(const PassiveImpedanceFamily& family, const DesignReport& design,
                                const optimization::DesignEvaluator& evaluator,
                                const BoundOptions& options, double J_ref, double theta_ref,
                                std::uint64_t seed) {
  const auto t0 = std::chrono::steady_clock::now();
  BoundProblem problem(family, design, evaluator, J_ref, theta_ref);
  std::vector<Variable> vars;
  for (const std::string& name : family.parameter_names()) {
    vars.push_back({name, 1.0, std::exp(2.0), std::exp(1.0)});
  }
  const ValueBounds ca = design.options.bounds.for_parameter("C_A");
  vars.push_back({"C_A", ca.lower, ca.upper, std::clamp(design.vehicle.C_A, ca.lower, ca.upper)});
  std::vector<std::string> unmapped;
  const std::vector<WarmStart> starts = options.warm_starts
                                            ? warm_starts(design, family, options.degree, unmapped)
                                            : std::vector<WarmStart>{};

  // The certified search (docs/DESIGN.md, "Certified search"): independent start sets, each a
  // Latin-hypercube sample, LN_COBYLA polishes and zoom rounds, that must agree; the networks'
  // optima are its warm set, which never counts towards the certificate.
  optimization::CertifiedSearchOptions cs;
  cs.set = design.options.optimizer;
  cs.set.global = optimization::GlobalAlgorithm::kLatinHypercube;
  cs.set.local = options.gradients ? optimization::LocalAlgorithm::kSlsqp
                                   : optimization::LocalAlgorithm::kCobyla;
  if (options.gradients) {
    cs.set.evaluate_with_gradient = [&](std::span<const double> x) {
      return problem.evaluate_with_gradient(x);
    };
  } else {
    cs.set.evaluate_with_gradient = nullptr;
  }
  cs.set.extra_constraints = 1;
  cs.set.objective_parts = design.options.cost.norm == runtime::CostNorm::kPeak ? 2 : 0;
  cs.start_sets = 3;
  cs.tolerance = kMetTolerance;
  cs.max_sets = 6;
  cs.set_evaluations = 1000 + 400 * static_cast<int>(vars.size());
  cs.max_evaluations =
      options.evaluations > 0 ? options.evaluations : cs.set_evaluations * (cs.max_sets + 1);
  cs.set_evaluations = std::min(cs.set_evaluations, cs.max_evaluations);
  cs.seed = seed;
  for (const WarmStart& w : starts) cs.warm_starts.push_back(w.x);
  const optimization::CertifiedSearchResult search = optimization::certified_search(
      vars, [&](std::span<const double> x) { return problem.evaluate(x); }, cs);
  const OptimizeResult& res = search.best;

  BoundFamilyResult out;
  out.states = family.states();
  out.improper = family.improper();
  out.evaluations = search.evaluations;
  out.status = optimization::to_string(res.status);
  out.certified = search.certified;
  out.spread_pct = search.spread_pct;
  out.agreeing_sets = search.agreeing_sets;
  for (const auto& set : search.sets) {
    if (!set.warm && set.feasible) {
      out.independent_J = std::min(out.independent_J, set.f * J_ref);
    }
  }
  const std::size_t p = static_cast<std::size_t>(family.parameter_count());
  for (std::size_t i = 0; i < p; ++i) out.parameters.push_back(uncarried(res.x[i]));
  out.C_A = res.x[p];
  out.realisation = family.realise(out.parameters);
  const PointCost c = problem.cost(res.x);
  out.feasible = res.usable() && c.ok && c.peak_roll <= theta_ref;
  out.J = out.feasible ? c.J : kInf;
  out.peak_roll = c.ok ? c.peak_roll : kInf;
  out.start_J = starts.empty() ? kInf : starts.front().J;
  // Which start it came from: a warm start it did not improve on, else the search.
  out.start = "search";
  for (const WarmStart& w : starts) {
    if (std::abs(w.J - out.J) <= 1e-9 * w.J) out.start = w.id;
  }
  out.warm_starts = static_cast<int>(starts.size());
  out.unmapped = unmapped;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

nlohmann::ordered_json complex_list(const std::vector<std::complex<double>>& v) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& z : v) out.push_back({z.real(), z.imag()});
  return out;
}

}  // namespace

int reactive_elements(const std::string& network) {
  try {
    const auto counts = parse_sp_network(network).kind_counts();
    return counts[1] + counts[2];
  } catch (const std::exception&) {
    return std::numeric_limits<int>::max();  // a netlist (a bridge): no series-parallel text
  }
}

void BoundOptions::validate() const {
  if (degree < 1 || degree > 4) {
    throw OptionError("degree", std::to_string(degree) + " is out of range [1, 4]");
  }
  if (evaluations != 0 && (evaluations < 10 || evaluations > 10000000)) {
    throw OptionError("evaluations",
                      std::to_string(evaluations) + " is out of range: 0 (automatic) or [10, 1e7]");
  }
  if (!(w0 > 0 && std::isfinite(w0))) {
    throw OptionError("w0", number(w0) + " rad/s is out of range (> 0)");
  }
}

nlohmann::ordered_json BoundOptions::to_json() const {
  return {{"degree", degree},
          {"evaluations", evaluations},
          {"w0", w0},
          {"warm_starts", warm_starts},
          {"gradients", gradients}};
}

nlohmann::ordered_json BoundReport::to_json() const {
  nlohmann::ordered_json fams = nlohmann::ordered_json::array();
  for (const BoundFamilyResult& f : families) {
    fams.push_back({{"states", f.states},
                    {"improper", f.improper},
                    {"feasible", f.feasible},
                    {"J", finite_or_null(f.J)},
                    {"peak_roll_deg", finite_or_null(f.peak_roll * kRadToDeg)},
                    {"C_A", f.C_A},
                    {"parameters", f.parameters},
                    {"start", f.start},
                    {"best_start_J", finite_or_null(f.start_J)},
                    {"certified", f.certified},
                    {"spread_pct", finite_or_null(f.spread_pct)},
                    {"agreeing_sets", f.agreeing_sets},
                    {"independent_J", finite_or_null(f.independent_J)},
                    {"warm_starts", f.warm_starts},
                    {"unmapped", f.unmapped},
                    {"evaluations", f.evaluations},
                    {"seconds", f.seconds},
                    {"status", f.status}});
  }
  const BoundFamilyResult* b = best();
  return {{"options", options.to_json()},
          {"benchmark", {{"J", J_ref}, {"peak_roll_deg", theta_ref * kRadToDeg}}},
          {"J_bound", finite_or_null(b ? b->J : kInf)},
          {"C_A", b ? nlohmann::ordered_json(b->C_A) : nlohmann::ordered_json(nullptr)},
          {"network", {{"id", network_id}, {"network", network}, {"J", finite_or_null(network_J)}}},
          {"headroom_pct", headroom_pct},
          {"met", met},
          {"network_beats_bound", network_beats_bound},
          {"impedance", {{"num", impedance.num}, {"den", impedance.den}}},
          {"poles", complex_list(poles)},
          {"zeros", complex_list(zeros)},
          {"storage_violation", storage_violation},
          {"min_real_part_ratio", min_real_part_ratio},
          {"families", fams},
          {"seconds", seconds}};
}

BoundReport run_bound(const DesignReport& design, const std::vector<DesignCandidate>& candidates,
                      const BoundOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  if (design.candidates.size() != candidates.size()) {
    throw OptionError("run_bound: " + std::to_string(design.candidates.size()) + " results for " +
                      std::to_string(candidates.size()) + " candidates");
  }
  if (design.options.full_car) {
    throw OptionError(
        "run_bound: the passive bound is the half car's; the design study ran on "
        "the full car");
  }
  BoundReport report;
  report.options = options;
  report.J_ref = design.benchmark.J;
  report.theta_ref = design.theta_ref_deg / kRadToDeg;
  const optimization::DesignEvaluator evaluator(design.vehicle, design.options.cost);
  // The benchmark's roll exactly as the study took it: evaluated again.
  {
    runtime::ChannelWorkspace ws;
    const runtime::NetworkModel bench = runtime::NetworkModel::find_builtin("benchmark");
    const PointCost bc = optimization::evaluate_point(bench, design.vehicle, evaluator,
                                                      bench.bind(design.vehicle, {}), ws,
                                                      design.options.max_pole_magnitude);
    if (bc.ok) {
      report.J_ref = bc.J;
      report.theta_ref = bc.peak_roll;
    }
  }
  const double Z0 = design.vehicle.R_a;
  const std::vector<PassiveImpedanceFamily> families{
      PassiveImpedanceFamily(options.degree, false, Z0, options.w0),
      PassiveImpedanceFamily(options.degree - 1, true, Z0, options.w0)};
  report.families.resize(families.size());
  const std::uint64_t seed = candidate_seed(design.options.seed, "passive-bound");
  const auto run = [&](std::size_t k) {
    report.families[k] = search_family(families[k], design, evaluator, options, report.J_ref,
                                       report.theta_ref, seed + k);
  };
  // The two families on two threads; an exception of either is rethrown after both ended.
  std::vector<std::exception_ptr> failed(families.size());
  const auto guarded = [&](std::size_t k) {
    try {
      run(k);
    } catch (...) {
      failed[k] = std::current_exception();
    }
  };
  if (design.options.threads == 1) {
    for (std::size_t k = 0; k < families.size(); ++k) guarded(k);
  } else {
    std::thread other(guarded, 1);
    guarded(0);
    other.join();
  }
  for (const std::exception_ptr& e : failed) {
    if (e) std::rethrow_exception(e);
  }
  for (std::size_t k = 0; k < report.families.size(); ++k) {
    const BoundFamilyResult& f = report.families[k];
    if (f.feasible && (report.best_family < 0 || f.J < report.best()->J)) {
      report.best_family = static_cast<int>(k);
    }
  }
  // The best network of at most `degree` reactive elements.
  report.network_J = kInf;
  for (const CandidateResult& c : design.candidates) {
    // An optimum at a limit is its simpler network's, which is a candidate of its own.
    if (!c.feasible || c.at_limit || !usable_status(c.status)) continue;
    if (reactive_elements(c.network) > options.degree || !(c.J < report.network_J)) continue;
    report.network_J = c.J;
    report.network_id = c.id;
    report.network = c.network;
  }
  if (const BoundFamilyResult* b = report.best()) {
    report.impedance = runtime::impedance_polynomials(b->realisation);
    report.impedance.num = runtime::trimmed(report.impedance.num);
    report.poles = roots(report.impedance.den);
    report.zeros = roots(report.impedance.num);
    // In the normalised units, where the entries are O(1) and rounding is 1e-16 of them.
    report.storage_violation = runtime::storage_violation(
        PassiveImpedanceFamily(b->states, b->improper, 1.0, 1.0).realise(b->parameters));
    report.min_real_part_ratio = runtime::min_real_part_ratio(report.impedance, 1e-2, 1e4, 2000);
    if (std::isfinite(report.network_J)) {
      report.headroom_pct = 100.0 * (report.network_J - b->J) / report.network_J;
      // A network better than the bound (beyond the tolerance) was not inside the family (its
      // warm start did not map): not met, and said so (BoundReport::network_beats_bound).
      report.met = std::abs(report.headroom_pct) <= 100.0 * kMetTolerance;
      report.network_beats_bound = report.headroom_pct < -100.0 * kMetTolerance;
    }
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace hisnet::study
