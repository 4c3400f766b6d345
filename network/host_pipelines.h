#pragma once
/// \file
/// The pipelines of an HIS host netlist (issue 13, docs/DESIGN.md "Any location: hosts,
/// pipelines, placements"). The reference node 0 is the common (gauge) pressure every pipeline
/// may touch, so a pipeline is a connected part of the element graph with node 0 removed: two
/// elements are in one pipeline when they share a node other than 0. Each pipeline is a k-port
/// network whose ports are cylinder chambers, every port between a chamber node and node 0.
///
/// A port is named after its chamber, case-insensitively. A half-car host's are left_upper,
/// left_lower, right_upper, right_lower, or the legacy names of specs/hosts/his_single_axle.net
/// (docs/MODEL.md §3.1): A1 = left_upper, A2 = right_lower, B1 = left_lower, B2 = right_upper.
/// A full-car host's (issue 17, docs/MODEL.md §3.9) are the eight corner chambers
/// front_left_upper, front_left_lower, front_right_upper, ..., rear_right_lower. A host is one or
/// the other, and every one of its four (eight) chambers is a port of exactly one pipeline.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "network/netlist.h"

namespace hisnet {

/// A cylinder chamber: the half-car's four, in the order of runtime::Chamber
/// (runtime/vehicle/port_operator.h), then the full car's eight, corner by corner in the order
/// of runtime::full_car::Corner (FL, FR, RL, RR), upper before lower. The network layer names
/// them without depending on runtime/; the numbers are the layout codes of generated pipeline
/// evaluators (codegen/models/port_generator.h).
enum class HostChamber {
  LeftUpper = 0,
  LeftLower = 1,
  RightUpper = 2,
  RightLower = 3,
  FrontLeftUpper = 4,
  FrontLeftLower = 5,
  FrontRightUpper = 6,
  FrontRightLower = 7,
  RearLeftUpper = 8,
  RearLeftLower = 9,
  RearRightUpper = 10,
  RearRightLower = 11,
};

/// "left_upper", ..., "front_left_upper", ..., "rear_right_lower".
const char* chamber_name(HostChamber chamber);

/// True for the full car's eight corner chambers.
constexpr bool is_corner_chamber(HostChamber c) { return static_cast<int>(c) >= 4; }
/// A corner chamber's corner, 0..3 = FL, FR, RL, RR (runtime::full_car::Corner).
constexpr int chamber_corner(HostChamber c) { return (static_cast<int>(c) - 4) / 2; }
/// True for an upper (annulus) chamber, of either car.
constexpr bool chamber_is_upper(HostChamber c) {
  return is_corner_chamber(c) ? (static_cast<int>(c) - 4) % 2 == 0
                              : c == HostChamber::LeftUpper || c == HostChamber::RightUpper;
}

/// The chamber a port name stands for (see the file comment), or std::nullopt.
std::optional<HostChamber> chamber_of_port_name(std::string_view name);

/// One pipeline: its part of the host as a netlist of its own (elements and ports keep the
/// host's line numbers) and the chamber of each of its ports, in netlist port order.
struct HostPipeline {
  Netlist netlist;
  std::vector<HostChamber> chambers;
};

/// The pipelines of `host`, ordered by their first element in the host's line order. Throws
/// ValueError (file:line of the offending statement where there is one) for: a port whose name
/// is no chamber, half-car and full-car chambers in one host, a chamber given twice, a chamber
/// that is no port, a port on the reference node
/// or between two non-reference nodes, a pipeline without ports; SingularNetworkError naming the
/// pipeline (its ports) when no element of it touches the reference (its nodal matrix is
/// singular: no impedance exists).
std::vector<HostPipeline> host_pipelines(const Netlist& host);

/// True when the pipelines' chambers are the full car's (a full-car host).
bool is_full_car_host(const std::vector<HostPipeline>& pipelines);

/// "pipeline 1 (ports A1, A2)": how errors and reports name pipeline `index` (0-based).
std::string pipeline_label(const HostPipeline& pipeline, std::size_t index);

}  // namespace hisnet
