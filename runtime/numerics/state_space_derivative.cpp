#include "runtime/numerics/state_space_derivative.h"

#include <cstddef>
#include <string>

#include "runtime/errors.h"

namespace hisnet::runtime {

void validate_state_space_derivatives(const StateSpace& ss,
                                      const std::vector<StateSpaceDerivative>& derivatives) {
  for (std::size_t i = 0; i < derivatives.size(); ++i) {
    const StateSpaceDerivative& d = derivatives[i];
    auto check = [&](const Eigen::MatrixXd& dm, const Eigen::MatrixXd& m, const char* name) {
      const std::string what = "state space derivative " + std::to_string(i) + ": d" + name;
      if (dm.rows() != m.rows() || dm.cols() != m.cols()) {
        throw ModelError(what + " is " + std::to_string(dm.rows()) + "x" +
                         std::to_string(dm.cols()) + ", the state space's " + name + " is " +
                         std::to_string(m.rows()) + "x" + std::to_string(m.cols()));
      }
      if (!dm.allFinite()) throw ModelError(what + " has a non-finite entry");
    };
    check(d.A, ss.A, "A");
    check(d.B, ss.B, "B");
    check(d.C, ss.C, "C");
    check(d.D, ss.D, "D");
    check(d.D1, ss.D1, "D1");
  }
}

}  // namespace hisnet::runtime
