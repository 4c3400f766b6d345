#include "runtime/optimization/design.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "runtime/errors.h"

namespace hisnet::optimization {

using runtime::ModelError;
using runtime::OptionError;

namespace {

constexpr const char* kResultFormat = "hisnet-design-result-1";
constexpr double kRadToDeg = 180.0 / M_PI;

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t splitmix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void check_bounds(const std::string& name, const ValueBounds& b) {
  if (!(std::isfinite(b.lower) && std::isfinite(b.upper) && b.lower > 0 && b.upper > b.lower)) {
    throw OptionError("bounds of " + name + " = [" + number(b.lower) + ", " + number(b.upper) +
                      "] are invalid; they must satisfy 0 < lower < upper < inf");
  }
}

nlohmann::ordered_json cost_json(const runtime::CostOptions& c) {
  const auto& b = c.bump;
  const auto& f = c.fishhook;
  const auto& v = f.vehicle;
  return {{"bump",
           {{"height", b.height},
            {"length", b.length},
            {"speed", b.speed},
            {"wheel", b.wheel == runtime::Wheel::kRight ? "right" : "left"},
            {"start_time", b.start_time},
            {"duration", b.duration}}},
          {"fishhook",
           {{"mass", v.mass},
            {"yaw_inertia", v.yaw_inertia},
            {"front_axle_distance", v.front_axle_distance},
            {"rear_axle_distance", v.rear_axle_distance},
            {"front_cornering_stiffness", v.front_cornering_stiffness},
            {"rear_cornering_stiffness", v.rear_cornering_stiffness},
            {"speed", v.speed},
            {"steering_scalar", f.steering_scalar},
            {"reference_acceleration_g", f.reference_acceleration_g},
            {"steering_rate", f.steering_rate},
            {"dwell", f.dwell},
            {"hold", f.hold},
            {"return_rate", f.return_rate},
            {"steering_ratio", f.steering_ratio},
            {"start_time", f.start_time},
            {"acceleration_limit_g", f.acceleration_limit_g},
            {"duration", f.duration},
            {"gravity", f.gravity}}},
          {"step", c.step},
          {"hold", static_cast<int>(c.hold)},
          {"norm", c.norm == runtime::CostNorm::kPeak ? "peak" : "rms"}};
}

nlohmann::ordered_json optimizer_json(const OptimizerOptions& o) {
  return {{"max_seconds", o.max_seconds},
          {"global", static_cast<int>(o.global)},
          {"local", static_cast<int>(o.local)},
          {"global_fraction", o.global_fraction},
          {"local_starts", o.local_starts},
          {"use_full_budget", o.use_full_budget},
          {"start_separation", o.start_separation},
          {"local_initial_step", o.local_initial_step},
          {"xtol_abs", o.xtol_abs},
          {"ftol_rel", o.ftol_rel},
          {"feasibility_tolerance", o.feasibility_tolerance},
          {"penalty_weight", o.penalty_weight},
          {"failure_objective", o.failure_objective},
          {"failure_constraint", o.failure_constraint},
          {"bound_tolerance", o.bound_tolerance},
          {"isres_population", o.isres_population}};
}

// JSON has no infinity: non-finite numbers are written as null and read back as +inf.
nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
double read_number(const nlohmann::json& j, const char* key) {
  const auto& v = j.at(key);
  return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
}

bool usable_status(const std::string& s) {
  return s == "converged" || s == "budget_exhausted" || s == "time_limit" ||
         s == "roundoff_limited" || s == "evaluated";
}

}  // namespace

OptimizerOptions design_optimizer_defaults() {
  OptimizerOptions o;
  o.global = GlobalAlgorithm::kLatinHypercube;
  o.global_fraction = 0.2;
  o.local = LocalAlgorithm::kCobyla;
  o.local_starts = 10;
  o.local_initial_step = 0.1;
  o.xtol_abs = 1e-5;
  o.ftol_rel = 1e-7;
  return o;
}

// ----- bounds and options --------------------------------------------------------------------

ValueBounds DesignBounds::for_parameter(const std::string& name) const {
  if (auto it = overrides.find(name); it != overrides.end()) return it->second;
  if (name == "C_A") return C_A;
  if (!name.empty()) {
    switch (name[0]) {
      case 'R':
        return R;
      case 'I':
        return I;
      case 'C':
        return C;
      default:
        break;
    }
  }
  throw OptionError("parameter '" + name +
                    "' has no design bounds: element names start with R, I or C, or are C_A");
}

void DesignBounds::set(const std::string& name, ValueBounds bounds) {
  check_bounds(name, bounds);
  if (name == "R") {
    R = bounds;
  } else if (name == "I") {
    I = bounds;
  } else if (name == "C") {
    C = bounds;
  } else if (name == "C_A") {
    C_A = bounds;
  } else {
    if (name.empty() || (name[0] != 'R' && name[0] != 'I' && name[0] != 'C')) {
      throw OptionError("bounds for '" + name +
                        "': not a parameter name (R, I, C, C_A, or an element name such as R1)");
    }
    overrides[name] = bounds;
  }
}

void DesignBounds::validate() const {
  check_bounds("R", R);
  check_bounds("I", I);
  check_bounds("C", C);
  check_bounds("C_A", C_A);
  for (const auto& [name, b] : overrides) check_bounds(name, b);
}

std::string parameter_unit(const std::string& name) {
  if (name == "C_A" || (!name.empty() && name[0] == 'C')) return "m^3/Pa";
  if (!name.empty() && name[0] == 'R') return "Pa s/m^3";
  if (!name.empty() && name[0] == 'I') return "kg/m^4";
  return "";
}

void DesignOptions::validate() const {
  cost.bump.validate();
  cost.fishhook.validate();
  if (!(std::isfinite(cost.step) && cost.step > 0 && cost.step <= 0.1)) {
    throw OptionError("simulation step = " + number(cost.step) + " s is out of range (0, 0.1]");
  }
  bounds.validate();
  if (budget < 10 || budget > 100000000) {
    throw OptionError("budget = " + std::to_string(budget) +
                      " evaluations per candidate is out of range [10, 1e8]");
  }
  if (!(max_pole_magnitude > 0)) {
    throw OptionError("max_pole_magnitude = " + number(max_pole_magnitude) +
                      " rad/s is out of range (> 0)");
  }
  if (threads < 0 || threads > 1024) {
    throw OptionError("threads = " + std::to_string(threads) +
                      " is out of range [0, 1024] (0 = every core)");
  }
  OptimizerOptions o = optimizer;
  o.max_evaluations = budget;
  o.validate();
}

// ----- results -------------------------------------------------------------------------------

double improvement_pct(double J_ref, double J) {
  if (!(std::isfinite(J_ref) && J_ref > 0 && std::isfinite(J))) return 0.0;
  return 100.0 * (J_ref - J) / J_ref;
}

double roll_mode_area(const runtime::VehicleParameters& v) {
  return v.upper_area() + v.lower_area();
}

std::map<std::string, double> mechanical_equivalents(const runtime::VehicleParameters& vehicle,
                                                     const std::map<std::string, double>& values) {
  const double A = roll_mode_area(vehicle), A2 = A * A;
  std::map<std::string, double> out;
  for (const auto& [name, v] : values) {
    if (name.empty()) continue;
    if (name[0] == 'R') {
      out[name] = A2 * v;
    } else if (name[0] == 'I') {
      out[name] = A2 * v;
    } else if (name[0] == 'C') {
      out[name] = A2 / v;
    }
  }
  return out;
}

nlohmann::ordered_json CandidateResult::to_json() const {
  nlohmann::ordered_json j;
  j["format"] = kResultFormat;
  j["id"] = id;
  j["expr"] = expr;
  j["role"] = role;
  if (!family.empty()) j["family"] = family;
  j["J"] = finite_or_null(J);
  j["peak_roll_deg"] = finite_or_null(peak_roll_deg);
  j["feasible"] = feasible;
  j["constraint_margin_deg"] = finite_or_null(constraint_margin_deg);
  j["constraint_margin_pct"] = finite_or_null(constraint_margin_pct);
  j["improvement_vs_benchmark_pct"] = improvement_vs_benchmark_pct;
  j["improvement_vs_optimised_benchmark_pct"] = improvement_vs_optimised_benchmark_pct;
  j["parameters"] = parameters;
  nlohmann::ordered_json vals = nlohmann::ordered_json::object();
  nlohmann::ordered_json mech = nlohmann::ordered_json::object();
  nlohmann::ordered_json bound = nlohmann::ordered_json::object();
  for (const auto& p : parameters) {
    if (auto it = values.find(p); it != values.end()) vals[p] = it->second;
    if (auto it = mechanical.find(p); it != mechanical.end()) mech[p] = it->second;
    if (auto it = on_bound.find(p); it != on_bound.end()) bound[p] = it->second;
  }
  j["values"] = vals;
  j["mechanical"] = mech;
  j["on_bound"] = bound;
  j["evaluations"] = evaluations;
  j["status"] = status;
  j["message"] = message;
  j["seconds"] = seconds;
  j["seed"] = seed;
  j["config_hash"] = config_hash;
  return j;
}

CandidateResult CandidateResult::from_json(const nlohmann::json& j) {
  if (j.at("format").get<std::string>() != kResultFormat) {
    throw OptionError("unknown result format '" + j.at("format").get<std::string>() + "'");
  }
  CandidateResult r;
  r.id = j.at("id").get<std::string>();
  r.expr = j.at("expr").get<std::string>();
  r.role = j.at("role").get<std::string>();
  r.family = j.value("family", std::string());
  r.J = read_number(j, "J");
  r.peak_roll_deg = read_number(j, "peak_roll_deg");
  r.feasible = j.at("feasible").get<bool>();
  r.constraint_margin_deg = read_number(j, "constraint_margin_deg");
  r.constraint_margin_pct = read_number(j, "constraint_margin_pct");
  r.parameters = j.at("parameters").get<std::vector<std::string>>();
  r.values = j.at("values").get<std::map<std::string, double>>();
  r.mechanical = j.at("mechanical").get<std::map<std::string, double>>();
  r.on_bound = j.at("on_bound").get<std::map<std::string, std::string>>();
  r.evaluations = j.at("evaluations").get<int>();
  r.status = j.at("status").get<std::string>();
  r.message = j.at("message").get<std::string>();
  r.seconds = j.at("seconds").get<double>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.config_hash = j.at("config_hash").get<std::string>();
  return r;
}

std::vector<double> bound_values(const runtime::NetworkModel& model, const CandidateResult& r) {
  std::vector<double> out;
  for (const auto& p : model.parameters()) {
    auto it = r.values.find(p);
    if (it == r.values.end()) {
      throw ModelError("result of " + r.id + " has no value for parameter " + p);
    }
    out.push_back(it->second);
  }
  return out;
}

// ----- evaluation ----------------------------------------------------------------------------

PointCost evaluate_point(const runtime::NetworkModel& model,
                         const runtime::VehicleParameters& vehicle,
                         const DesignEvaluator& evaluator, const std::vector<double>& bound,
                         runtime::ChannelWorkspace& workspace, double max_pole_magnitude) {
  PointCost out;
  runtime::StateSpace ss;
  try {
    ss = model.state_space(vehicle, bound);
  } catch (const ModelError& e) {
    out.message = std::string("invalid model: ") + e.what();
    return out;
  }
  const Eigen::VectorXcd p = runtime::poles(ss);  // once: pole check and stability test
  if (std::isfinite(max_pole_magnitude) && ss.num_states() > 0) {
    const double fastest = p.cwiseAbs().maxCoeff();
    if (!(fastest <= max_pole_magnitude)) {
      out.message = "numerically unreliable: fastest pole |p| = " + number(fastest) +
                    " rad/s exceeds max_pole_magnitude = " + number(max_pole_magnitude) + " rad/s";
      return out;
    }
  }
  const DesignCost r = evaluator.evaluate(ss, p, workspace);
  if (!r.ok) {
    out.message = r.message.empty() ? "not evaluable" : r.message;
    return out;
  }
  out.ok = true;
  out.J = r.J;
  out.roll_max = r.roll_max;
  out.roll_min = r.roll_min;
  out.peak_roll = r.peak_roll();
  return out;
}

std::uint64_t candidate_seed(std::uint64_t global_seed, const std::string& id,
                             const std::string& expr) {
  return splitmix(global_seed ^ splitmix(fnv1a(id + "\n" + expr)));
}

std::string config_hash(const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        const runtime::NetworkModel& model, const std::string& role,
                        const std::string& id) {
  nlohmann::ordered_json bounds = nlohmann::ordered_json::object();
  for (const auto& p : model.parameters()) {
    const ValueBounds b = options.bounds.for_parameter(p);
    bounds[p] = {b.lower, b.upper};
  }
  const nlohmann::ordered_json config{
      {"format", kResultFormat},
      {"vehicle", vehicle.to_json()},
      {"cost", cost_json(options.cost)},
      {"bounds", bounds},
      {"budget", options.budget},
      {"seed", options.seed},
      {"optimizer", optimizer_json(options.optimizer)},
      {"max_pole_magnitude", finite_or_null(options.max_pole_magnitude)},
      {"role", role},
      {"id", id.empty() ? model.id() : id},
      {"expr", model.signature()},
      {"parameters", model.parameters()}};
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(config.dump())));
  return buf;
}

// ----- run log -------------------------------------------------------------------------------

struct RunLog::Impl {
  std::mutex mutex;
};

RunLog::RunLog(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
  bool needs_newline = false;
  {
    std::ifstream in(path);
    std::string line;
    std::string last;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      try {
        CandidateResult r = CandidateResult::from_json(nlohmann::json::parse(line));
        stored_[r.config_hash] = std::move(r);
      } catch (const std::exception&) {
        ++skipped_;
      }
    }
    std::ifstream tail(path, std::ios::binary | std::ios::ate);
    if (tail && tail.tellg() > 0) {
      tail.seekg(-1, std::ios::end);
      needs_newline = tail.get() != '\n';
    }
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw OptionError("cannot open '" + path + "' for appending: " + std::strerror(errno));
  }
  if (needs_newline && ::write(fd_, "\n", 1) != 1) {
    throw OptionError("cannot write to '" + path + "': " + std::strerror(errno));
  }
}

RunLog::~RunLog() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<CandidateResult> RunLog::find(const std::string& hash) const {
  auto it = stored_.find(hash);
  if (it == stored_.end()) return std::nullopt;
  return it->second;
}

void RunLog::append(const CandidateResult& result) {
  const std::string line = result.to_json().dump() + "\n";
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const char* p = line.data();
  std::size_t left = line.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot append to '" + path_ + "': " + std::strerror(errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) {
    throw std::runtime_error("cannot fsync '" + path_ + "': " + std::strerror(errno));
  }
}

// ----- the study -----------------------------------------------------------------------------

namespace {

struct Job {
  const runtime::NetworkModel* model;
  std::string role;
  std::string id;
  std::string family;
  CandidateResult* out;
};

struct References {
  double J = 0.0;
  double theta = 0.0;  // rad
};

void fill_point(CandidateResult& r, const PointCost& c, const References& ref) {
  r.J = c.ok ? c.J : std::numeric_limits<double>::infinity();
  r.peak_roll_deg = c.ok ? c.peak_roll * kRadToDeg : std::numeric_limits<double>::infinity();
  r.constraint_margin_deg =
      c.ok ? (ref.theta - c.peak_roll) * kRadToDeg : -std::numeric_limits<double>::infinity();
  r.constraint_margin_pct = c.ok ? 100.0 * (ref.theta - c.peak_roll) / ref.theta
                                 : -std::numeric_limits<double>::infinity();
}

CandidateResult optimise_job(const Job& job, const runtime::VehicleParameters& vehicle,
                             const DesignOptions& options, const DesignEvaluator& evaluator,
                             const References& ref, const std::string& hash) {
  const runtime::NetworkModel& model = *job.model;
  std::vector<Variable> vars;
  for (const auto& p : model.parameters()) {
    const ValueBounds b = options.bounds.for_parameter(p);
    Variable v{p, b.lower, b.upper, 0.0};
    const double start = p == "C_A" ? vehicle.C_A : p[0] == 'R' ? vehicle.R_a : 0.0;
    if (start > 0) v.initial = std::clamp(start, b.lower, b.upper);
    vars.push_back(v);
  }
  runtime::ChannelWorkspace workspace;
  std::vector<double> bound(vars.size());
  const EvaluationFunction f = [&](std::span<const double> x) {
    bound.assign(x.begin(), x.end());
    const PointCost c =
        evaluate_point(model, vehicle, evaluator, bound, workspace, options.max_pole_magnitude);
    if (!c.ok) return Evaluation{0.0, 0.0, false, c.message};
    // Scaled to O(1); the signs are exact (no rounding of a ratio near 1). peak |theta| <=
    // theta_ref is split into its two smooth parts, max theta and -min theta.
    return Evaluation{c.J / ref.J,
                      (c.roll_max - ref.theta) / ref.theta,
                      true,
                      "",
                      {(-c.roll_min - ref.theta) / ref.theta}};
  };
  OptimizerOptions oo = options.optimizer;
  oo.max_evaluations = options.budget;
  oo.extra_constraints = 1;
  oo.seed = candidate_seed(options.seed, job.id, model.expr());
  const OptimizeResult res = optimize(vars, f, oo);

  CandidateResult r;
  r.id = job.id;
  r.expr = model.expr();
  r.role = job.role;
  r.family = job.family;
  r.parameters = model.parameters();
  for (std::size_t i = 0; i < vars.size(); ++i) {
    r.values[vars[i].name] = res.x[i];
    if (res.on_bound[i] != BoundHit::kNone) r.on_bound[vars[i].name] = to_string(res.on_bound[i]);
  }
  r.mechanical = mechanical_equivalents(vehicle, r.values);
  // The reported numbers come from one more evaluation of the returned point, in SI units.
  const PointCost c =
      evaluate_point(model, vehicle, evaluator, res.x, workspace, options.max_pole_magnitude);
  fill_point(r, c, ref);
  r.feasible = res.usable() && c.ok && c.peak_roll <= ref.theta;
  r.evaluations = res.evaluations;
  r.status = to_string(res.status);
  r.message = res.message;
  r.seconds = res.seconds;
  r.seed = oo.seed;
  r.config_hash = hash;
  return r;
}

}  // namespace

DesignReport run_design(const runtime::NetworkModel& benchmark,
                        const std::vector<DesignCandidate>& candidates,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        RunLog* log, const ProgressFunction& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  vehicle.validate();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const std::string& id = candidates[i].report_id();
    for (const auto& p : candidates[i].model.parameters()) (void)options.bounds.for_parameter(p);
    for (std::size_t k = 0; k < i; ++k) {
      if (candidates[k].report_id() == id) {
        throw OptionError("candidate id " + id + " appears twice");
      }
    }
    if (id == "benchmark" || id == "optimised_benchmark") {
      throw OptionError("candidate id '" + id + "' is reserved");
    }
  }
  for (const auto& p : benchmark.parameters()) (void)options.bounds.for_parameter(p);

  DesignReport report;
  report.vehicle = vehicle;
  report.options = options;
  const DesignEvaluator evaluator(vehicle, options.cost);

  // The benchmark as is: the references of the cost and of the constraint.
  runtime::ChannelWorkspace workspace;
  const std::vector<double> bench_bound = benchmark.bind(vehicle, {});
  const PointCost bc = evaluate_point(benchmark, vehicle, evaluator, bench_bound, workspace,
                                      options.max_pole_magnitude);
  if (!bc.ok || !(bc.J > 0) || !(bc.peak_roll > 0)) {
    throw ModelError("the benchmark (R_a = " + number(vehicle.R_a) + " Pa s/m^3, C_A = " +
                     number(vehicle.C_A) + " m^3/Pa) cannot be the reference: " +
                     (bc.ok ? "J = " + number(bc.J) + " N, peak roll = " + number(bc.peak_roll) +
                                  " rad (both must be > 0)"
                            : bc.message));
  }
  const References ref{bc.J, bc.peak_roll};
  report.theta_ref_deg = ref.theta * kRadToDeg;
  {
    CandidateResult& b = report.benchmark;
    b.id = "benchmark";
    b.expr = benchmark.expr();
    b.role = "benchmark";
    b.parameters = benchmark.parameters();
    for (std::size_t i = 0; i < bench_bound.size(); ++i) b.values[b.parameters[i]] = bench_bound[i];
    b.mechanical = mechanical_equivalents(vehicle, b.values);
    fill_point(b, bc, ref);
    b.feasible = true;
    b.evaluations = 1;
    b.status = "evaluated";
    b.message = "the benchmark as is (vehicle R_a and C_A)";
  }

  // Jobs: the optimised benchmark, then every candidate.
  report.candidates.resize(candidates.size());
  std::vector<Job> jobs;
  jobs.push_back(
      {&benchmark, "optimised_benchmark", "optimised_benchmark", "", &report.optimised_benchmark});
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    jobs.push_back({&candidates[i].model, "candidate", candidates[i].report_id(),
                    candidates[i].family, &report.candidates[i]});
  }

  std::vector<Job> to_run;
  int done = 0;
  const int total = static_cast<int>(jobs.size());
  std::mutex mutex;
  for (const Job& job : jobs) {
    const std::string hash = config_hash(vehicle, options, *job.model, job.role, job.id);
    std::optional<CandidateResult> stored = log ? log->find(hash) : std::nullopt;
    if (stored && stored->id == job.id) {
      *job.out = std::move(*stored);
      job.out->reused = true;
      job.out->family = job.family;
      ++report.reused;
      ++done;
      if (progress) progress({done, total, job.out});
    } else {
      to_run.push_back(job);
    }
  }

  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, static_cast<int>(to_run.size())));
  report.threads = threads;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  auto worker = [&]() {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= to_run.size()) return;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (failure) return;
      }
      const Job& job = to_run[k];
      try {
        const std::string hash = config_hash(vehicle, options, *job.model, job.role, job.id);
        CandidateResult r = optimise_job(job, vehicle, options, evaluator, ref, hash);
        if (log) log->append(r);
        std::lock_guard<std::mutex> lock(mutex);
        *job.out = std::move(r);
        ++done;
        if (progress) progress({done, total, job.out});
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);

  // References and ranking.
  const double J_opt_bench =
      report.optimised_benchmark.feasible ? report.optimised_benchmark.J : ref.J;
  auto set_improvements = [&](CandidateResult& r) {
    r.improvement_vs_benchmark_pct = improvement_pct(ref.J, r.J);
    r.improvement_vs_optimised_benchmark_pct = improvement_pct(J_opt_bench, r.J);
  };
  set_improvements(report.benchmark);
  set_improvements(report.optimised_benchmark);
  for (auto& c : report.candidates) set_improvements(c);
  report.ranking.resize(report.candidates.size());
  for (std::size_t i = 0; i < report.ranking.size(); ++i) report.ranking[i] = i;
  auto good = [&](std::size_t i) {
    const CandidateResult& c = report.candidates[i];
    return c.feasible && usable_status(c.status) && std::isfinite(c.J);
  };
  std::stable_sort(report.ranking.begin(), report.ranking.end(), [&](std::size_t a, std::size_t b) {
    const bool ga = good(a), gb = good(b);
    if (ga != gb) return ga;
    const double Ja = report.candidates[a].J, Jb = report.candidates[b].J;
    if (Ja != Jb) return Ja < Jb;
    return a < b;
  });
  if (!report.ranking.empty() && good(report.ranking.front())) report.best = report.ranking[0];
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

DesignReport run_design(const runtime::NetworkModel& benchmark,
                        const std::vector<runtime::NetworkModel>& candidates,
                        const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        RunLog* log, const ProgressFunction& progress,
                        const std::vector<std::string>& families) {
  if (!families.empty() && families.size() != candidates.size()) {
    throw OptionError("run_design: " + std::to_string(families.size()) + " family marks for " +
                      std::to_string(candidates.size()) + " candidates");
  }
  std::vector<DesignCandidate> list;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    list.push_back({candidates[i], "", families.empty() ? "" : families[i]});
  }
  return run_design(benchmark, list, vehicle, options, log, progress);
}

}  // namespace hisnet::optimization
