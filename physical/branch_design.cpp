#include "physical/branch_design.h"

#include <algorithm>
#include <functional>

#include "physical/components/pipe.h"
#include "runtime/errors.h"

namespace hisnet::physical {

const char* to_string(PartKind kind) {
  switch (kind) {
    case PartKind::kOrifice:
      return "orifice";
    case PartKind::kPipe:
      return "straight pipe";
    case PartKind::kDualSpringDevice:
      return "dual-spring device";
  }
  return "?";
}

PartKind part_kind_for(ElementKind kind) {
  switch (kind) {
    case ElementKind::Resistance:
      return PartKind::kOrifice;
    case ElementKind::Inertance:
      return PartKind::kPipe;
    case ElementKind::Compliance:
      return PartKind::kDualSpringDevice;
  }
  return PartKind::kOrifice;
}

void BranchDesign::validate() const {
  for (const auto& name : network.element_names()) {
    const auto it = parts.find(name);
    if (it == parts.end())
      throw runtime::ParameterError("accumulator branch element '" + name + "' of '" +
                                    network.to_string() + "' has no physical part");
    const PartKind want = part_kind_for(kind_of_element_name(name));
    if (it->second.kind != want)
      throw runtime::ParameterError("element '" + name + "' must be realised by a " +
                                    to_string(want) + ", not a " + to_string(it->second.kind));
    switch (want) {
      case PartKind::kOrifice:
        it->second.orifice.validate(name);
        break;
      case PartKind::kPipe:
        it->second.pipe.validate(name);
        break;
      case PartKind::kDualSpringDevice:
        it->second.device.validate(name);
        break;
    }
  }
  for (const auto& [name, part] : parts) {
    const auto names = network.element_names();
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw runtime::ParameterError("physical part '" + name + "' is not an element of '" +
                                    network.to_string() + "'");
  }
}

BranchCircuit layout_circuit(const SpNetwork& network) {
  BranchCircuit c;
  std::function<void(const SpNetwork&, int, int)> place = [&](const SpNetwork& n, int a, int b) {
    switch (n.type()) {
      case SpNetwork::Type::Element:
        c.edges.push_back({n.name(), a, b});
        return;
      case SpNetwork::Type::Parallel:
        for (const auto& p : n.parts()) place(p, a, b);
        return;
      case SpNetwork::Type::Series: {
        int from = a;
        const auto& parts = n.parts();
        for (std::size_t i = 0; i < parts.size(); ++i) {
          const int to = i + 1 == parts.size() ? b : c.num_nodes++;
          place(parts[i], from, to);
          from = to;
        }
        return;
      }
    }
  };
  place(network, 0, 1);
  return c;
}

nlohmann::json branch_parameters_json(const BranchDesign& design) {
  nlohmann::json j = nlohmann::json::object();
  auto put = [&j](const std::string& name, double value, const char* unit) {
    j[name] = {{"value", value}, {"unit", unit}};
  };
  for (const auto& name : design.network.element_names()) {
    const BranchPart& p = design.parts.at(name);
    switch (p.kind) {
      case PartKind::kOrifice:
        put(name + ".orifice_diameter", p.orifice.diameter, "m");
        break;
      case PartKind::kPipe: {
        put(name + ".pipe_diameter", p.pipe.diameter, "m");
        put(name + ".pipe_length", p.pipe.length, "m");
        // The realisation's size (a coil: its axial length and outer diameter).
        const Pipe pipe(p.pipe, FluidProperties{}, name);
        put(name + ".coil_diameter", p.pipe.coil_diameter, "m");
        put(name + ".device_length", pipe.coil_length(), "m");
        put(name + ".device_outer_diameter", pipe.coil_outer_diameter(), "m");
        put(name + ".fluid_volume", pipe.volume(), "m^3");
        break;
      }
      case PartKind::kDualSpringDevice:
        put(name + ".piston_area", p.device.piston_area, "m^2");
        put(name + ".spring_rate_1", p.device.spring_rate_1, "N/m");
        put(name + ".spring_rate_2", p.device.spring_rate_2, "N/m");
        put(name + ".piston_mass", p.device.piston_mass, "kg");
        put(name + ".travel_limit", p.device.travel_limit, "m");
        break;
    }
  }
  return j;
}

}  // namespace hisnet::physical
