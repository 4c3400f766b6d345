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
#include "runtime/optimization/dependency_pool.h"

namespace hisnet::optimization {

using runtime::ModelError;
using runtime::OptionError;

namespace {

constexpr const char* kResultFormat = "hisnet-design-result-3";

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

}  // namespace

bool usable_status(const std::string& s) {
  return s == "converged" || s == "budget_exhausted" || s == "time_limit" ||
         s == "roundoff_limited" || s == "evaluated" || s == "family_optimum";
}

OptimizerOptions design_optimizer_defaults() {
  OptimizerOptions o;
  o.global = GlobalAlgorithm::kLatinHypercube;
  o.global_fraction = 0.5;
  // SLSQP on the exact gradients (docs/DESIGN.md "Exact gradients": the lowest and most
  // reproducible optima); a model without a branch Jacobian falls back to COBYLA.
  o.local = LocalAlgorithm::kSlsqp;
  o.local_starts = 6;
  o.start_separation = 0.15;
  o.local_initial_step = 0.1;
  o.xtol_abs = 1e-5;
  o.ftol_rel = 1e-7;
  return o;
}

int default_set_evaluations(std::size_t n) { return 500 + 500 * static_cast<int>(n); }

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

namespace {

// The certificate's settings are DesignOptions fields under the certificate's names
// (certified_search.h); its errors are re-named to the fields they came from.
void validate_certificate(const CertifiedSearchOptions& c) {
  try {
    c.validate();
  } catch (const OptionError& e) {
    const std::string& n = e.name();
    const char* field = n == "start sets"                  ? "start_sets"
                        : n == "certificate tolerance"     ? "tolerance"
                        : n == "max sets"                  ? "max_sets"
                        : n == "evaluations per start set" ? "set_evaluations"
                        : n == "evaluation cap (budget)"   ? "budget"
                                                           : nullptr;
    if (field == nullptr) throw;
    throw OptionError(field, e.detail());
  }
}

}  // namespace

void DesignOptions::validate() const {
  cost.validate();
  bounds.validate();
  if (budget < 10 || budget > 100000000) {
    throw OptionError(
        "budget", std::to_string(budget) + " evaluations per candidate is out of range [10, 1e8]");
  }
  if (set_evaluations != 0 && (set_evaluations < 10 || set_evaluations > budget)) {
    throw OptionError("set_evaluations", std::to_string(set_evaluations) +
                                             " is out of range: 0 (automatic) or [10, budget = " +
                                             std::to_string(budget) + "]");
  }
  if (gradient_polish < 0 || gradient_polish > 10000) {
    throw OptionError(
        "gradient_polish",
        std::to_string(gradient_polish) + " evaluations is out of range [0, 10000] (0: no polish)");
  }
  CertifiedSearchOptions c;
  c.start_sets = start_sets;
  c.tolerance = tolerance;
  c.max_sets = max_sets;
  c.set_evaluations = std::min(budget, set_evaluations > 0 ? set_evaluations : 10);
  c.max_evaluations = budget;
  c.set = optimizer;
  validate_certificate(c);
  if (!(max_pole_magnitude > 0)) {
    throw OptionError("max_pole_magnitude",
                      number(max_pole_magnitude) + " rad/s is out of range (> 0)");
  }
  if (threads < 0 || threads > 1024) {
    throw OptionError("threads",
                      std::to_string(threads) + " is out of range [0, 1024] (0 = every core)");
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
    if (auto it = values.find(p); it != values.end()) vals[p] = finite_or_null(it->second);
    if (auto it = mechanical.find(p); it != mechanical.end()) mech[p] = finite_or_null(it->second);
    if (auto it = on_bound.find(p); it != on_bound.end()) bound[p] = it->second;
  }
  j["values"] = vals;
  j["mechanical"] = mech;
  j["on_bound"] = bound;
  j["evaluations"] = evaluations;
  j["certified"] = certified;
  j["spread_pct"] = finite_or_null(spread_pct);
  j["starts"] = starts;
  {
    nlohmann::ordered_json sets = nlohmann::ordered_json::array();
    for (double v : start_set_J) sets.push_back(finite_or_null(v));
    j["start_set_J"] = sets;
  }
  j["warm_set"] = warm_set;
  j["limits"] = limits;
  j["reduces_to"] = reduces_to;
  j["at_limit"] = at_limit;
  j["family_optimum"] = family_optimum;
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
  for (const auto& [k, v] : j.at("values").items()) {
    r.values[k] = v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
  }
  for (const auto& [k, v] : j.at("mechanical").items()) {
    r.mechanical[k] = v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
  }
  r.on_bound = j.at("on_bound").get<std::map<std::string, std::string>>();
  r.evaluations = j.at("evaluations").get<int>();
  r.certified = j.at("certified").get<bool>();
  r.spread_pct = read_number(j, "spread_pct");
  r.starts = j.at("starts").get<int>();
  for (const auto& v : j.at("start_set_J")) {
    r.start_set_J.push_back(v.is_null() ? std::numeric_limits<double>::infinity()
                                        : v.get<double>());
  }
  r.warm_set = j.at("warm_set").get<bool>();
  r.limits = j.at("limits").get<std::vector<std::string>>();
  r.reduces_to = j.at("reduces_to").get<std::string>();
  r.at_limit = j.at("at_limit").get<bool>();
  r.family_optimum = j.at("family_optimum").get<bool>();
  r.status = j.at("status").get<std::string>();
  r.message = j.at("message").get<std::string>();
  r.seconds = j.at("seconds").get<double>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.config_hash = j.at("config_hash").get<std::string>();
  return r;
}

std::size_t realising_candidate(const DesignReport& report, std::size_t i) {
  for (std::size_t hops = 0; hops <= report.candidates.size(); ++hops) {
    const CandidateResult& c = report.candidates.at(i);
    if (!c.at_limit) return i;
    std::size_t next = report.candidates.size();
    for (std::size_t k = 0; k < report.candidates.size(); ++k) {
      if (report.candidates[k].id == c.reduces_to) next = k;
    }
    if (next == report.candidates.size()) {
      throw ModelError("result of " + c.id + " reduces to " + c.reduces_to +
                       ", which is not a candidate of the study");
    }
    i = next;
  }
  throw ModelError("results reduce to each other in a cycle");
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

std::uint64_t candidate_seed(std::uint64_t global_seed, const std::string& id,
                             const std::string& expr) {
  return splitmix(global_seed ^ splitmix(fnv1a(id + "\n" + expr)));
}

std::string config_hash(const runtime::VehicleParameters& vehicle, const DesignOptions& options,
                        const runtime::NetworkModel& model, const std::string& role,
                        const std::string& id, const std::vector<std::string>& limit_hashes) {
  nlohmann::ordered_json bounds = nlohmann::ordered_json::object();
  const DesignBounds used =
      role == "optimised_benchmark" && !options.bound_benchmark ? DesignBounds{} : options.bounds;
  for (const auto& p : model.parameters()) {
    const ValueBounds b = used.for_parameter(p);
    bounds[p] = {b.lower, b.upper};
  }
  const nlohmann::ordered_json config{
      {"format", kResultFormat},
      {"vehicle", vehicle.to_json()},
      {"cost", cost_json(options.cost)},
      {"bounds", bounds},
      {"budget", options.budget},
      {"search",
       {{"start_sets", options.start_sets},
        {"tolerance", options.tolerance},
        {"max_sets", options.max_sets},
        {"set_evaluations", options.set_evaluations},
        {"gradient_polish", options.gradient_polish}}},
      {"limits", limit_hashes},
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
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(line);
      } catch (const std::exception&) {
        ++skipped_;  // torn by an interruption
        continue;
      }
      try {
        CandidateResult r = CandidateResult::from_json(j);
        stored_[r.config_hash] = std::move(r);
      } catch (const std::exception&) {
        // A whole line of another result format (an older hisnet) or shape: not reused.
        ++(j.is_object() && j.contains("format") && j["format"] != kResultFormat ? older_
                                                                                 : skipped_);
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
    list.push_back({candidates[i], "", families.empty() ? "" : families[i], {}});
  }
  return run_design(benchmark, list, vehicle, options, log, progress);
}

}  // namespace hisnet::optimization
