// One design's epsilon-constraint front (pareto_front.h; docs/DESIGN.md, "Pareto fronts").
#include "study/pareto_front.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "runtime/errors.h"
#include "runtime/optimization/optimizer.h"
#include "study/design_problem.h"
#include "study/design_record.h"

namespace hisnet::study {

using optimization::Evaluation;
using optimization::LocalAlgorithm;
using optimization::OptimizeResult;
using optimization::OptimizerOptions;
using optimization::PointCost;
using optimization::Variable;
using runtime::OptionError;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Ratios closer than this are the same grid point (so r = 1 is not added twice).
constexpr double kSameRatio = 1e-9;

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

double number_or_inf(const nlohmann::json& v) { return v.is_null() ? kInf : v.get<double>(); }

// The study's optimum as a start of this model's search: 0 and inf (an at-limit optimum) and
// the values of elements that vanished with it become the nearest bound or the mid-point.
std::vector<double> start_of(const CandidateResult& anchor, const std::vector<Variable>& vars) {
  std::vector<double> x;
  for (const Variable& v : vars) {
    const auto it = anchor.values.find(v.name);
    const double value = it == anchor.values.end() || std::isnan(it->second)
                             ? std::sqrt(v.lower * v.upper)
                             : it->second;
    x.push_back(std::clamp(value, v.lower, v.upper));
  }
  return x;
}

std::map<std::string, double> values_of(const std::vector<Variable>& vars,
                                        const std::vector<double>& x) {
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < vars.size(); ++i) out[vars[i].name] = x[i];
  return out;
}

// A distinct stream per grid point: splitmix64 of the design's seed and the index.
std::uint64_t point_seed(std::uint64_t seed, std::size_t k) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (k + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return (z ^ (z >> 31)) | 1u;
}

// min J s.t. peak |theta| <= theta_k, from the given starts (the neighbour's optimum first).
FrontPoint optimise_point(const runtime::NetworkModel& model, const std::vector<Variable>& vars,
                          const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                          const optimization::DesignEvaluator& evaluator,
                          const ParetoReferences& ref, double ratio, int evaluations,
                          const std::vector<std::vector<double>>& starts, std::uint64_t seed) {
  const double limit = ratio * ref.theta;
  // The constraint is scaled by theta_k itself: g = (theta - theta_k) / theta_k <= 0.
  DesignProblem problem(model, vars, vehicle, options, evaluator, ref.J, limit);
  OptimizerOptions o = options.optimizer;
  o.max_evaluations = evaluations;
  o.seed = seed;
  o.extra_constraints = DesignProblem::kExtraConstraints;
  o.objective_parts = problem.objective_parts();
  o.start_points = starts;
  // The warm starts are polished first; the global sample only guards against a basin the
  // neighbour's optimum is not in.
  o.global_fraction = 0.1;
  o.local_starts = 2;
  o.use_full_budget = false;
  if (problem.has_gradient()) {
    o.evaluate_with_gradient = [&](std::span<const double> x) {
      return problem.evaluate_with_gradient(x);
    };
  } else if (o.local == LocalAlgorithm::kSlsqp || o.local == LocalAlgorithm::kCcsaq) {
    o.local = LocalAlgorithm::kCobyla;
  }
  const OptimizeResult res = optimization::optimize(
      vars, [&](std::span<const double> x) { return problem.evaluate(x); }, o);
  FrontPoint p;
  p.roll_ratio = ratio;
  p.roll_limit = limit;
  p.evaluations = res.evaluations;
  p.status = optimization::to_string(res.status);
  p.source = "sweep";
  p.values = values_of(vars, res.x);
  const PointCost c = problem.cost(res.x);
  p.feasible = res.usable() && c.ok && c.peak_roll <= limit;
  p.J = p.feasible ? c.J : kInf;
  p.peak_roll = c.ok ? c.peak_roll : kInf;
  return p;
}

}  // namespace

// ----- options ---------------------------------------------------------------------------------

std::vector<double> ParetoOptions::roll_ratios() const {
  std::vector<double> r;
  for (int k = 0; k < points; ++k) {
    r.push_back(roll_low + (roll_high - roll_low) * k / (points - 1));
  }
  const bool has_one =
      std::any_of(r.begin(), r.end(), [](double x) { return std::abs(x - 1.0) <= kSameRatio; });
  if (!has_one) r.push_back(1.0);
  std::sort(r.begin(), r.end());
  for (double& x : r) {
    if (std::abs(x - 1.0) <= kSameRatio) x = 1.0;  // exactly the benchmark's roll
  }
  return r;
}

void ParetoOptions::validate() const {
  if (points < 3 || points > 200) {
    throw OptionError("points", std::to_string(points) + " is out of range [3, 200]");
  }
  if (!(roll_low > 0 && roll_low <= 1)) {
    throw OptionError("roll_low", number(roll_low) + " is out of range (0, 1] (x theta_ref)");
  }
  if (!(roll_high >= 1 && roll_high <= 10)) {
    throw OptionError("roll_high", number(roll_high) + " is out of range [1, 10] (x theta_ref)");
  }
  if (!(roll_high > roll_low)) {
    throw OptionError("roll_high", number(roll_high) + " must be > roll_low = " + number(roll_low));
  }
  if (point_evaluations != 0 && (point_evaluations < 10 || point_evaluations > 1000000)) {
    throw OptionError("point_evaluations", std::to_string(point_evaluations) +
                                               " is out of range: 0 (automatic) or [10, 1e6]");
  }
}

nlohmann::ordered_json ParetoOptions::to_json() const {
  return {{"points", points},
          {"roll_low", roll_low},
          {"roll_high", roll_high},
          {"point_evaluations", point_evaluations}};
}

int default_point_evaluations(std::size_t n) { return 150 + 100 * static_cast<int>(n); }

// ----- points and fronts -----------------------------------------------------------------------

nlohmann::ordered_json FrontPoint::to_json() const {
  nlohmann::ordered_json vals = nlohmann::ordered_json::object();
  for (const auto& [name, v] : values) vals[name] = finite_or_null(v);
  return {{"roll_ratio", roll_ratio},
          {"roll_limit_deg", roll_limit * 180.0 / M_PI},
          {"feasible", feasible},
          {"J", finite_or_null(J)},
          {"peak_roll_deg", finite_or_null(peak_roll * 180.0 / M_PI)},
          {"values", vals},
          {"evaluations", evaluations},
          {"source", source},
          {"status", status}};
}

FrontPoint FrontPoint::from_json(const nlohmann::json& j) {
  FrontPoint p;
  p.roll_ratio = j.at("roll_ratio").get<double>();
  p.roll_limit = j.at("roll_limit_deg").get<double>() * M_PI / 180.0;
  p.feasible = j.at("feasible").get<bool>();
  p.J = number_or_inf(j.at("J"));
  p.peak_roll = number_or_inf(j.at("peak_roll_deg")) * M_PI / 180.0;
  for (const auto& [name, v] : j.at("values").items()) p.values[name] = number_or_inf(v);
  p.evaluations = j.at("evaluations").get<int>();
  p.source = j.at("source").get<std::string>();
  p.status = j.at("status").get<std::string>();
  return p;
}

const FrontPoint& ParetoFront::anchor() const {
  for (const FrontPoint& p : points) {
    if (p.roll_ratio == 1.0) return p;
  }
  throw runtime::ModelError("front of " + id + " has no point at the benchmark's roll");
}

nlohmann::ordered_json ParetoFront::to_json() const {
  nlohmann::ordered_json pts = nlohmann::ordered_json::array();
  for (const FrontPoint& p : points) pts.push_back(p.to_json());
  return {{"format", kParetoFrontFormat},
          {"id", id},
          {"role", role},
          {"network", network},
          {"points", pts},
          {"evaluations", evaluations},
          {"seconds", seconds},
          {"config_hash", config_hash}};
}

ParetoFront ParetoFront::from_json(const nlohmann::json& j) {
  if (j.at("format").get<std::string>() != kParetoFrontFormat) {
    throw OptionError("a Pareto front of format " + j.at("format").dump() + ", not " +
                      kParetoFrontFormat);
  }
  ParetoFront f;
  f.id = j.at("id").get<std::string>();
  f.role = j.at("role").get<std::string>();
  f.network = j.at("network").get<std::string>();
  for (const auto& p : j.at("points")) f.points.push_back(FrontPoint::from_json(p));
  f.evaluations = j.at("evaluations").get<int>();
  f.seconds = j.at("seconds").get<double>();
  f.config_hash = j.at("config_hash").get<std::string>();
  return f;
}

ParetoFront sweep_front(const runtime::NetworkModel& model, const CandidateResult& anchor,
                        const std::vector<Variable>& vars,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        const optimization::DesignEvaluator& evaluator, const ParetoReferences& ref,
                        const ParetoOptions& pareto, std::uint64_t seed) {
  const auto t0 = std::chrono::steady_clock::now();
  pareto.validate();
  const std::vector<double> ratios = pareto.roll_ratios();
  const std::size_t k0 =
      static_cast<std::size_t>(std::find(ratios.begin(), ratios.end(), 1.0) - ratios.begin());
  const int evaluations = pareto.point_evaluations > 0 ? pareto.point_evaluations
                                                       : default_point_evaluations(vars.size());
  ParetoFront front;
  front.id = anchor.id;
  front.role = anchor.role;
  front.network = anchor.network;
  front.points.resize(ratios.size());

  // r = 1: the study's certified optimum, as the study reports it.
  FrontPoint& a = front.points[k0];
  a.roll_ratio = 1.0;
  a.roll_limit = ref.theta;
  a.feasible = anchor.feasible;
  a.J = anchor.feasible ? anchor.J : kInf;
  a.peak_roll = anchor.peak_roll_deg * M_PI / 180.0;
  a.values = anchor.values;
  a.source = "design";
  a.status = anchor.status;
  const std::vector<double> anchor_x = start_of(anchor, vars);

  // Outward from r = 1, each point from its neighbour's optimum, then the study's.
  const auto sweep = [&](std::size_t k, std::size_t neighbour) {
    CandidateResult from;
    from.values = front.points[neighbour].values;
    std::vector<std::vector<double>> starts{start_of(from, vars)};
    if (starts.front() != anchor_x) starts.push_back(anchor_x);
    front.points[k] = optimise_point(model, vars, vehicle, options, evaluator, ref, ratios[k],
                                     evaluations, starts, point_seed(seed, k));
    front.evaluations += front.points[k].evaluations;
  };
  for (std::size_t k = k0 + 1; k < ratios.size(); ++k) sweep(k, k - 1);
  for (std::size_t k = k0; k-- > 0;) sweep(k, k + 1);
  // Back toward r = 1, each point from its outer neighbour's optimum: the peak cost is not
  // smooth (the instant of the peak jumps), and a point the outward pass left in a poorer
  // basin is often reached from the other side. The better of the two passes is kept.
  const auto revisit = [&](std::size_t k, std::size_t neighbour) {
    const FrontPoint first = front.points[k];
    sweep(k, neighbour);
    if (!(front.points[k].J < first.J)) {
      const int spent = front.points[k].evaluations;
      front.points[k] = first;
      front.points[k].evaluations += spent;
    } else {
      front.points[k].evaluations += first.evaluations;
    }
  };
  for (std::size_t k = ratios.size() - 1; k-- > k0 + 1;) revisit(k, k + 1);
  for (std::size_t k = 1; k < k0; ++k) revisit(k, k - 1);

  // A tighter limit's optimum satisfies every looser limit: a point keeps it when it is better
  // (so J never rises as the limit loosens). At r = 1 that would mean the sweep beat the study's
  // certified optimum: the better point is kept there too, marked "tighter_limit".
  for (std::size_t k = 1; k < ratios.size(); ++k) {
    const FrontPoint& tighter = front.points[k - 1];
    FrontPoint& p = front.points[k];
    if (!tighter.feasible || !(tighter.J < p.J)) continue;
    const int spent = p.evaluations;
    p.feasible = true;
    p.J = tighter.J;
    p.peak_roll = tighter.peak_roll;
    p.values = tighter.values;
    p.status = tighter.status;
    p.source = "tighter_limit";
    p.evaluations = spent;
  }
  front.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return front;
}

}  // namespace hisnet::study
