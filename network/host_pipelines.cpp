#include "network/host_pipelines.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>

#include "network/errors.h"
#include "network/node_union.h"

namespace hisnet {

namespace {

std::string lower_case(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string where(const Netlist& host, int line) {
  return host.source() + ":" + std::to_string(line);
}

std::string accepted_names(bool full_car) {
  if (full_car) {
    return "front_left_upper, front_left_lower, front_right_upper, front_right_lower, "
           "rear_left_upper, rear_left_lower, rear_right_upper, rear_right_lower";
  }
  return "left_upper, left_lower, right_upper, right_lower (or A1 = left_upper, "
         "A2 = right_lower, B1 = left_lower, B2 = right_upper)";
}

std::string any_accepted_names() {
  return accepted_names(false) + " on a half-car host, " + accepted_names(true) +
         " on a full-car host";
}

// Checks every port: a chamber name, all of one car, each chamber once, grounded at a
// non-reference node; then that every chamber of that car is a port.
void check_chamber_ports(const Netlist& host) {
  std::array<const NetlistPort*, 12> by_chamber{};
  const NetlistPort* first = nullptr;  // the port that decides the car
  for (const auto& p : host.ports()) {
    const auto chamber = chamber_of_port_name(p.name);
    if (!chamber) {
      throw ValueError(where(host, p.line) + ": port " + p.name +
                       " is not a cylinder chamber; a host port is named after its chamber: " +
                       any_accepted_names());
    }
    if (first == nullptr) {
      first = &p;
    } else if (is_corner_chamber(*chamber) !=
               is_corner_chamber(*chamber_of_port_name(first->name))) {
      const bool full = is_corner_chamber(*chamber);
      throw ValueError(where(host, p.line) + ": port " + p.name + " is a " +
                       (full ? "full-car" : "half-car") + " chamber, but port " + first->name +
                       " (line " + std::to_string(first->line) + ") is a " +
                       (full ? "half-car" : "full-car") +
                       " one; a host is a half car's or a full car's");
    }
    if (p.node_pos == kReferenceNode || p.node_neg != kReferenceNode) {
      throw ValueError(where(host, p.line) + ": port " + p.name +
                       " must join its chamber's node to the reference node 0 ('port " + p.name +
                       " NODE'); a chamber pressure is relative to the reference");
    }
    const NetlistPort*& slot = by_chamber[static_cast<std::size_t>(*chamber)];
    if (slot != nullptr) {
      throw ValueError(where(host, p.line) + ": port " + p.name + " is the " +
                       chamber_name(*chamber) + " chamber, which port " + slot->name + " (line " +
                       std::to_string(slot->line) + ") already is");
    }
    slot = &p;
  }
  const bool full_car = first != nullptr && is_corner_chamber(*chamber_of_port_name(first->name));
  const std::size_t begin = full_car ? 4 : 0, end = full_car ? 12 : 4;
  for (std::size_t c = begin; c < end; ++c) {
    if (by_chamber[c] == nullptr) {
      throw ValueError(host.source() + ": the host has no port for the " +
                       chamber_name(static_cast<HostChamber>(c)) +
                       " chamber; every chamber is a port of one pipeline (" +
                       accepted_names(full_car) + ")");
    }
  }
}

}  // namespace

const char* chamber_name(HostChamber chamber) {
  switch (chamber) {
    case HostChamber::LeftUpper:
      return "left_upper";
    case HostChamber::LeftLower:
      return "left_lower";
    case HostChamber::RightUpper:
      return "right_upper";
    case HostChamber::RightLower:
      return "right_lower";
    case HostChamber::FrontLeftUpper:
      return "front_left_upper";
    case HostChamber::FrontLeftLower:
      return "front_left_lower";
    case HostChamber::FrontRightUpper:
      return "front_right_upper";
    case HostChamber::FrontRightLower:
      return "front_right_lower";
    case HostChamber::RearLeftUpper:
      return "rear_left_upper";
    case HostChamber::RearLeftLower:
      return "rear_left_lower";
    case HostChamber::RearRightUpper:
      return "rear_right_upper";
    case HostChamber::RearRightLower:
      return "rear_right_lower";
  }
  return "?";
}

std::optional<HostChamber> chamber_of_port_name(std::string_view name) {
  static const std::map<std::string, HostChamber> names{
      {"left_upper", HostChamber::LeftUpper},   {"left_lower", HostChamber::LeftLower},
      {"right_upper", HostChamber::RightUpper}, {"right_lower", HostChamber::RightLower},
      {"a1", HostChamber::LeftUpper},           {"a2", HostChamber::RightLower},
      {"b1", HostChamber::LeftLower},           {"b2", HostChamber::RightUpper}};
  static const std::map<std::string, HostChamber> corner_names = [] {
    std::map<std::string, HostChamber> out;
    for (int c = 4; c < 12; ++c) out[chamber_name(static_cast<HostChamber>(c))] = HostChamber(c);
    return out;
  }();
  if (const auto it = corner_names.find(lower_case(name)); it != corner_names.end()) {
    return it->second;
  }
  const auto it = names.find(lower_case(name));
  if (it == names.end()) return std::nullopt;
  return it->second;
}

std::string pipeline_label(const HostPipeline& pipeline, std::size_t index) {
  std::string ports;
  for (const auto& p : pipeline.netlist.ports()) ports += (ports.empty() ? "" : ", ") + p.name;
  return "pipeline " + std::to_string(index + 1) + " (ports " + ports + ")";
}

bool is_full_car_host(const std::vector<HostPipeline>& pipelines) {
  return !pipelines.empty() && !pipelines.front().chambers.empty() &&
         is_corner_chamber(pipelines.front().chambers.front());
}

std::vector<HostPipeline> host_pipelines(const Netlist& host) {
  check_chamber_ports(host);
  // Parts of the element graph without node 0: an element joins its two nodes unless one is 0.
  NodeUnion parts;
  for (const auto& e : host.elements()) {
    if (e.node_a != kReferenceNode && e.node_b != kReferenceNode) parts.join(e.node_a, e.node_b);
  }
  const auto part_of = [&](const NetlistElement& e) {
    return parts.find(e.node_a == kReferenceNode ? e.node_b : e.node_a);
  };
  std::map<std::string, std::size_t> index;  // part representative -> pipeline
  std::vector<HostPipeline> out;
  for (const auto& e : host.elements()) {  // line order: pipelines by their first element
    const auto [it, fresh] = index.emplace(part_of(e), out.size());
    if (fresh) out.emplace_back();
    out[it->second].netlist.add_element(e);
  }
  for (const auto& p : host.ports()) {
    const auto it = index.find(parts.find(p.node_pos));
    if (it == index.end()) {  // Netlist::validate: every port node is used by an element
      throw InternalError(where(host, p.line) + ": port " + p.name + " touches no element");
    }
    out[it->second].netlist.add_port(p);
    out[it->second].chambers.push_back(*chamber_of_port_name(p.name));
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Netlist& n = out[k].netlist;
    if (n.ports().empty()) {
      const NetlistElement& first = n.elements().front();
      throw ValueError(where(host, first.line) + ": the pipeline of element " + first.name +
                       " has no port; every pipeline connects cylinder chambers (remove it, or "
                       "add its chamber ports)");
    }
    const bool grounded = std::any_of(n.elements().begin(), n.elements().end(), [](const auto& e) {
      return e.node_a == kReferenceNode || e.node_b == kReferenceNode;
    });
    if (!grounded) {
      throw SingularNetworkError(
          where(host, n.ports().front().line) + ": " + pipeline_label(out[k], k) +
          " has no impedance: no element joins it to the reference node 0, so its pressures are "
          "undetermined (the nodal matrix is singular); connect it to 0, e.g. through an "
          "accumulator compliance");
    }
  }
  return out;
}

}  // namespace hisnet
