#include "cli/report/design_mat.h"

#include <cmath>
#include <limits>
#include <string>

#include "cli/report/design_report.h"
#include "network/errors.h"
#include "runtime/numerics/state_space.h"

namespace hisnet::cli::report {

namespace {

using study::CandidateResult;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One design with its optimised state space; `rank` is NaN for the two references. The matrices
// are those of `realised` with `model`: r itself, or for an optimum at a limit (r.at_limit: an
// element at 0 or inf, which no finite state space has) the simpler candidate it reduces to.
MatStruct design_struct(const CandidateResult& r, const CandidateResult& realised,
                        const runtime::NetworkModel& model, const StateSpaceOf& state_space,
                        bool full_car, double rank) {
  MatStruct s;
  s.text("id", r.id).text("network", r.network).text("role", r.role);
  s.scalar("J", r.J).scalar("peak_roll_deg", r.peak_roll_deg);
  s.scalar("feasible", r.feasible ? 1.0 : 0.0).scalar("certified", r.certified ? 1.0 : 0.0);
  s.scalar("spread_pct", std::isfinite(r.spread_pct) ? r.spread_pct : kNaN);
  s.scalar("improvement_vs_benchmark_pct", r.improvement_vs_benchmark_pct);
  s.scalar("improvement_vs_optimised_benchmark_pct", r.improvement_vs_optimised_benchmark_pct);
  if (full_car) {
    s.scalar("peak_pitch_deg", r.full_car ? r.full_car->peak_pitch_deg : kNaN);
    s.scalar("warp_stiffness_N_per_m", r.full_car ? r.full_car->warp : kNaN);
  }
  s.text("status", r.status).text("message", r.message);
  s.scalar("evaluations", r.evaluations).scalar("rank", rank);
  s.texts("parameters", r.parameters);
  std::vector<double> vector;
  MatStruct values;
  std::vector<std::string> used;
  for (const auto& p : r.parameters) {
    const auto it = r.values.find(p);
    const double v = it == r.values.end() ? kNaN : it->second;
    vector.push_back(v);
    values.scalar(MatStruct::unique_identifier(p, used), v);
  }
  s.vector("value_vector", vector).structure("values", std::move(values));

  runtime::StateSpace ss;
  Eigen::VectorXcd poles;
  std::string why;
  bool stable = false;
  if (!model.is_available()) {
    why = "no model: " + model.unavailable_reason();
  } else {
    try {
      ss = state_space(model, study::bound_values(model, realised));
      poles = runtime::poles(ss);
      stable = runtime::stability(poles) == runtime::Stability::kStable;
    } catch (const UserError& e) {
      // A failed candidate has no values: its record stays, its matrices are empty. (An
      // InternalError is a bug and ends the command.)
      ss = runtime::StateSpace{};
      poles.resize(0);
      why = e.what();
    }
  }
  write_state_space_fields(s, ss);
  s.matrix("poles_re", poles.real()).matrix("poles_im", poles.imag());
  s.scalar("stable", stable ? 1.0 : 0.0).text("ss_message", why);
  s.text("state_space_of", realised.id);
  return s;
}

// The ranked table as a struct of equally long columns.
MatStruct table_struct(const std::vector<const CandidateResult*>& rows,
                       const std::vector<double>& ranks, bool full_car) {
  const auto column = [&](auto value) {
    std::vector<double> c;
    for (const CandidateResult* r : rows) c.push_back(value(*r));
    return c;
  };
  const auto text_column = [&](auto value) {
    std::vector<std::string> c;
    for (const CandidateResult* r : rows) c.push_back(value(*r));
    return c;
  };
  MatStruct t;
  t.texts("id", text_column([](const CandidateResult& r) { return r.id; }));
  t.texts("network", text_column([](const CandidateResult& r) { return r.network; }));
  t.texts("role", text_column([](const CandidateResult& r) { return r.role; }));
  t.vector("J", column([](const CandidateResult& r) { return r.J; }));
  t.vector("peak_roll_deg", column([](const CandidateResult& r) { return r.peak_roll_deg; }));
  t.vector("feasible", column([](const CandidateResult& r) { return r.feasible ? 1.0 : 0.0; }));
  t.vector("certified", column([](const CandidateResult& r) { return r.certified ? 1.0 : 0.0; }));
  t.vector("spread_pct", column([](const CandidateResult& r) {
             return std::isfinite(r.spread_pct) ? r.spread_pct : kNaN;
           }));
  t.vector("improvement_vs_benchmark_pct",
           column([](const CandidateResult& r) { return r.improvement_vs_benchmark_pct; }));
  t.vector("improvement_vs_optimised_benchmark_pct", column([](const CandidateResult& r) {
             return r.improvement_vs_optimised_benchmark_pct;
           }));
  if (full_car) {
    t.vector("peak_pitch_deg", column([](const CandidateResult& r) {
               return r.full_car ? r.full_car->peak_pitch_deg : kNaN;
             }));
    t.vector("warp_stiffness_N_per_m",
             column([](const CandidateResult& r) { return r.full_car ? r.full_car->warp : kNaN; }));
  }
  t.texts("status", text_column([](const CandidateResult& r) { return r.status; }));
  t.vector("evaluations",
           column([](const CandidateResult& r) { return static_cast<double>(r.evaluations); }));
  t.vector("rank", ranks);
  return t;
}

}  // namespace

void write_state_space_fields(MatStruct& s, const runtime::StateSpace& ss) {
  s.matrix("A", ss.A).matrix("B", ss.B).matrix("C", ss.C).matrix("D", ss.D).matrix("D1", ss.D1);
  s.texts("state_names", ss.state_names)
      .texts("input_names", ss.input_names)
      .texts("output_names", ss.output_names);
}

void write_design_mat(MatFileWriter& mat, const study::DesignReport& r,
                      const runtime::NetworkModel& benchmark,
                      const std::vector<study::DesignCandidate>& candidates,
                      const StateSpaceOf& state_space) {
  const bool full_car = r.options.full_car.has_value();
  std::vector<const CandidateResult*> rows{&r.benchmark, &r.optimised_benchmark};
  std::vector<double> ranks{kNaN, kNaN};
  std::vector<MatStruct> ranked;
  for (std::size_t k = 0; k < r.ranking.size(); ++k) {
    const std::size_t i = r.ranking[k];
    rows.push_back(&r.candidates[i]);
    ranks.push_back(static_cast<double>(k + 1));
    const std::size_t real = study::realising_candidate(r, i);
    ranked.push_back(design_struct(r.candidates[i], r.candidates[real], candidates[real].model,
                                   state_space, full_car, static_cast<double>(k + 1)));
  }
  mat.structure("table", table_struct(rows, ranks, full_car));
  mat.structure("benchmark",
                design_struct(r.benchmark, r.benchmark, benchmark, state_space, full_car, kNaN));
  mat.structure("optimised_benchmark", design_struct(r.optimised_benchmark, r.optimised_benchmark,
                                                     benchmark, state_space, full_car, kNaN));
  mat.structures("candidates", ranked);
  mat.text("best", r.best ? r.candidates[*r.best].id : std::string());
  mat.scalar("theta_ref_deg", r.theta_ref_deg);
  mat.text("vehicle_model", full_car ? "full-car" : "half-car");
  mat.text("J_unit", objective_unit(r));
  if (full_car && r.benchmark.full_car) {  // the references are the benchmark's
    mat.scalar("pitch_ref_deg", r.benchmark.full_car->peak_pitch_deg);
    mat.scalar("warp_limit_N_per_m", r.benchmark.full_car->warp * r.options.full_car->warp_limit);
  }
}

}  // namespace hisnet::cli::report
