#include <algorithm>
#include <new>

#include "runtime/optimization/optimizer_stage.h"
#include "runtime/optimization/optimizer_status.h"

namespace hisnet::optimization {

OptHandle make_opt(nlopt_algorithm a, unsigned n, bool unit_box) {
  OptHandle o(nlopt_create(a, n), &nlopt_destroy);
  if (!o) throw std::bad_alloc();
  if (unit_box) {
    const std::vector<double> lo(n, 0.0), hi(n, 1.0);
    nlopt_set_lower_bounds(o.get(), lo.data());
    nlopt_set_upper_bounds(o.get(), hi.data());
  }
  return o;
}

void add_constraints(nlopt_opt o, OptimizationRun& run) {
  const unsigned m = run.constraint_count() + run.epigraph_count();
  const std::vector<double> tol(m, run.options().feasibility_tolerance);
  nlopt_add_inequality_mconstraint(o, m, constraints_callback, &run, tol.data());
}

StageOutcome run_nlopt(OptimizationRun& run, nlopt_opt o, std::vector<double> x, int max_eval,
                       std::string algorithm) {
  StageOutcome out;
  out.algorithm = std::move(algorithm);
  nlopt_set_maxeval(o, std::max(1, max_eval));
  nlopt_set_maxtime(o, std::max(1e-3, run.remaining_seconds()));
  run.set_current(o);
  double f = 0.0;
  out.result = nlopt_optimize(o, x.data(), &f);
  run.set_current(nullptr);
  if (is_nlopt_failure(out.result)) {
    const char* m = nlopt_get_errmsg(o);
    out.errmsg = m ? m : "";
  }
  return out;
}

}  // namespace hisnet::optimization
