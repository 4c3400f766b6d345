// GENERATED FILE — DO NOT EDIT.
// Spec: specs/generated.json
// Generator: hisnet-codegen 0.2.0
// Spec hash: fnv1a64:6c3a30951325dc47
// Regenerate: make regenerate

#include "generated/catalogue.h"

#include "generated/half_car_p3q2.h"
#include "generated/branches_r1i1c1.h"

namespace hisnet::generated {

const HostEntry& host() noexcept {
  static const HostEntry entry{"half_car_p3q2", &hisnet_half_car_p3q2_tf, &hisnet_half_car_p3q2_layout, 3, 2, "fnv1a64:6c3a30951325dc47"};
  return entry;
}

const std::vector<BranchEntry>& branches() {
  static const std::vector<BranchEntry> entries{
      {"r1i1c1", "N1", "R", {"R", "C_A"}, &hisnet_branches_r1i1c1_N1, &hisnet_branches_r1i1c1_N1_jacobian},
      {"r1i1c1", "N2", "I", {"I", "C_A"}, &hisnet_branches_r1i1c1_N2, &hisnet_branches_r1i1c1_N2_jacobian},
      {"r1i1c1", "N3", "C", {"C", "C_A"}, &hisnet_branches_r1i1c1_N3, &hisnet_branches_r1i1c1_N3_jacobian},
      {"r1i1c1", "N4", "R + I", {"R", "I", "C_A"}, &hisnet_branches_r1i1c1_N4, &hisnet_branches_r1i1c1_N4_jacobian},
      {"r1i1c1", "N5", "R | I", {"R", "I", "C_A"}, &hisnet_branches_r1i1c1_N5, &hisnet_branches_r1i1c1_N5_jacobian},
      {"r1i1c1", "N6", "R + C", {"R", "C", "C_A"}, &hisnet_branches_r1i1c1_N6, &hisnet_branches_r1i1c1_N6_jacobian},
      {"r1i1c1", "N7", "R | C", {"R", "C", "C_A"}, &hisnet_branches_r1i1c1_N7, &hisnet_branches_r1i1c1_N7_jacobian},
      {"r1i1c1", "N8", "I + C", {"I", "C", "C_A"}, &hisnet_branches_r1i1c1_N8, &hisnet_branches_r1i1c1_N8_jacobian},
      {"r1i1c1", "N9", "I | C", {"I", "C", "C_A"}, &hisnet_branches_r1i1c1_N9, &hisnet_branches_r1i1c1_N9_jacobian},
      {"r1i1c1", "N10", "R + I + C", {"R", "I", "C", "C_A"}, &hisnet_branches_r1i1c1_N10, &hisnet_branches_r1i1c1_N10_jacobian},
      {"r1i1c1", "N11", "R | I | C", {"R", "I", "C", "C_A"}, &hisnet_branches_r1i1c1_N11, &hisnet_branches_r1i1c1_N11_jacobian},
      {"r1i1c1", "N12", "R + (I | C)", {"R", "I", "C", "C_A"}, &hisnet_branches_r1i1c1_N12, &hisnet_branches_r1i1c1_N12_jacobian},
      {"r1i1c1", "N13", "I + (R | C)", {"R", "I", "C", "C_A"}, &hisnet_branches_r1i1c1_N13, &hisnet_branches_r1i1c1_N13_jacobian},
      {"r1i1c1", "N14", "C + (R | I)", {"R", "I", "C", "C_A"}, &hisnet_branches_r1i1c1_N14, &hisnet_branches_r1i1c1_N14_jacobian},
      {"r1i1c1", "N15", "R | (I + C)", {"R", "I", "C", "C_A"}, &hisnet_branches_r1i1c1_N15, &hisnet_branches_r1i1c1_N15_jacobian},
      {"r1i1c1", "N16", "I | (R + C)", {"R", "I", "C", "C_A"}, &hisnet_branches_r1i1c1_N16, &hisnet_branches_r1i1c1_N16_jacobian},
      {"r1i1c1", "N17", "C | (R + I)", {"R", "I", "C", "C_A"}, &hisnet_branches_r1i1c1_N17, &hisnet_branches_r1i1c1_N17_jacobian},
  };
  return entries;
}

}  // namespace hisnet::generated
