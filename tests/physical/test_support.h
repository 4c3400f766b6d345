#pragma once
/// \file
/// Shared set-ups of the physical tests: sized benchmark and a realised N17 design.

#include "physical/orifice_fit.h"
#include "physical/realisation.h"

namespace hisnet::physical::testing {

/// The physical benchmark with orifices of the given diameters (no sizing run).
inline BranchDesign benchmark(const PhysicalParameters& p, double d_a = 0.013) {
  return benchmark_branch_design(d_a, p);
}

/// N17 = C | (R + I) as a dual-spring device in parallel with orifice + pipe.
inline BranchDesign n17(const PhysicalParameters& p, double d_o = 0.006, double pipe_d = 0.02,
                        double pipe_L = 2.0, double area = 2e-3, double k = 2e4) {
  BranchDesign b;
  b.network = parse_sp_network("C | (R + I)");
  BranchPart o;
  o.kind = PartKind::kOrifice;
  o.orifice = p.orifice(d_o);
  BranchPart pipe;
  pipe.kind = PartKind::kPipe;
  pipe.pipe = PipeParameters{pipe_d, pipe_L, 0.0};
  BranchPart dev;
  dev.kind = PartKind::kDualSpringDevice;
  dev.device.piston_area = area;
  dev.device.spring_rate_1 = dev.device.spring_rate_2 = k / 2;
  dev.device.travel_limit = 0.05;
  b.parts = {{"R", o}, {"I", pipe}, {"C", dev}};
  return b;
}

}  // namespace hisnet::physical::testing
