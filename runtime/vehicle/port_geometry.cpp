#include "runtime/vehicle/port_geometry.h"

#include <array>
#include <cstddef>

#include "runtime/errors.h"
#include "runtime/vehicle/port_split.h"

namespace hisnet::runtime {

std::string pipeline_label(std::size_t index) {
  return index < 26 ? std::string("pipeline ") + static_cast<char>('A' + index)
                    : "pipeline " + std::to_string(index + 1);
}

Eigen::MatrixXd port_area_map(const PortOperator& h, const HisGeometry& g) {
  Eigen::MatrixXd Ae = Eigen::MatrixXd::Zero(2, h.ports());
  for (int j = 0; j < h.ports(); ++j) {
    switch (h.chambers[static_cast<std::size_t>(j)]) {
      case Chamber::LeftUpper:
        Ae(0, j) = -g.A_u;
        break;
      case Chamber::LeftLower:
        Ae(0, j) = g.A_l;
        break;
      case Chamber::RightUpper:
        Ae(1, j) = -g.A_u;
        break;
      case Chamber::RightLower:
        Ae(1, j) = g.A_l;
        break;
    }
  }
  return Ae;
}

void check_chamber_coverage(const std::vector<PortOperator>& pipelines) {
  constexpr std::array<Chamber, 4> all{Chamber::LeftUpper, Chamber::LeftLower, Chamber::RightUpper,
                                       Chamber::RightLower};
  for (const Chamber c : all) {
    std::size_t owner = pipelines.size();
    for (std::size_t X = 0; X < pipelines.size(); ++X) {
      for (const Chamber port : pipelines[X].chambers) {
        if (port != c) continue;
        if (owner != pipelines.size()) {
          const std::string where =
              owner == X ? "twice in " + pipeline_label(X)
                         : "in both " + pipeline_label(owner) + " and " + pipeline_label(X);
          throw ModelError("half-car: chamber " + std::string(chamber_name(c)) + " is a port " +
                           where + " (each chamber is the port of one pipeline)");
        }
        owner = X;
      }
    }
    if (owner == pipelines.size()) {
      throw ModelError("half-car: chamber " + std::string(chamber_name(c)) +
                       " is the port of no pipeline (a sealed chamber locks its strut under "
                       "incompressible fluid)");
    }
  }
}

}  // namespace hisnet::runtime
