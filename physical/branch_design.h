#pragma once
/// \file
/// The accumulator branch of one pipeline as physical parts laid out in the topology of a
/// series-parallel network (docs/MODEL.md §3.2, §9; the paper's "physical device realisation"):
/// each element of the network expression is realised by one part,
///   R → orifice (components/orifice.h), I → straight pipe (components/pipe.h, with its own
///   friction), C → dual-spring device (components/dual_spring_device.h),
/// connected exactly as the expression says (`+` series: common flow, a junction volume between
/// consecutive parts; `|` parallel: common end nodes). The branch runs from the pipeline node N
/// (where both pipe legs meet) to the accumulator port M; both pipelines use the same design.
/// The physical benchmark is the single orifice `R` (the accumulator-inlet orifice d_a).

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "network/sp_network.h"
#include "physical/components/dual_spring_device.h"
#include "physical/components/orifice.h"
#include "physical/components/pipe.h"

namespace hisnet::physical {

enum class PartKind { kOrifice, kPipe, kDualSpringDevice };
const char* to_string(PartKind kind);
/// The part that realises an element kind: R → orifice, I → pipe, C → dual-spring device.
PartKind part_kind_for(ElementKind kind);

struct BranchPart {
  PartKind kind = PartKind::kOrifice;
  OrificeParameters orifice;          ///< when kind == kOrifice
  PipeParameters pipe;                ///< when kind == kPipe
  DualSpringDeviceParameters device;  ///< when kind == kDualSpringDevice
};

struct BranchDesign {
  SpNetwork network = SpNetwork::element("R");
  std::map<std::string, BranchPart> parts;  ///< element name → part

  /// Throws runtime::ParameterError when an element has no part, a part has the wrong kind
  /// for its element (R must be an orifice, ...), or a part's parameters are out of range
  /// (named "<element>.<parameter>").
  void validate() const;
};

/// Two-terminal circuit of the parts: node 0 = N, node 1 = M, nodes 2.. internal junctions.
struct BranchCircuit {
  struct Edge {
    std::string element;
    int a;  ///< from node (positive flow a → b)
    int b;
  };
  int num_nodes = 2;
  std::vector<Edge> edges;  ///< in network element order
};
BranchCircuit layout_circuit(const SpNetwork& network);

/// Named physical parameters of a branch design as {"R.orifice_diameter": {"value", "unit"}}.
nlohmann::json branch_parameters_json(const BranchDesign& design);

}  // namespace hisnet::physical
