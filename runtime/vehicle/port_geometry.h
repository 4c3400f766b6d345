#pragma once
/// \file
/// How a pipeline's ports attach to the struts (docs/MODEL.md §3.1, §3.7): the area map A_e,X
/// (strut x port) and the check that every chamber is the port of exactly one pipeline.
/// Internal to runtime/vehicle (half_car_port_model.cpp, half_car_port_frequency_response.cpp).

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "runtime/vehicle/his_geometry.h"
#include "runtime/vehicle/port_operator.h"

namespace hisnet::runtime {

/// "pipeline A" for index 0, "pipeline B" for 1, ...
std::string pipeline_label(std::size_t index);

/// A_e,X (2 x k): port j's flow out of its chamber is A_e,X(:, j)^T v, i.e. -A_u v_L
/// (LeftUpper), +A_l v_L (LeftLower), -A_u v_R (RightUpper), +A_l v_R (RightLower); the strut
/// force from its pressures is A_e,X P.
Eigen::MatrixXd port_area_map(const PortOperator& h, const HisGeometry& g);

/// Throws ModelError naming the chamber unless each of the four chambers is the port of
/// exactly one pipeline (a sealed chamber locks its strut under incompressible fluid).
void check_chamber_coverage(const std::vector<PortOperator>& pipelines);

}  // namespace hisnet::runtime
