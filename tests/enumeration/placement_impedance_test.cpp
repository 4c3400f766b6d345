// Placement checked against the symbolic layer: the host's Z(s) after placing a candidate is
// docs/MODEL.md §3.2 with Z_b = Z_N + 1/(C_A s), for every candidate of one each of R, I and C.
#include <gtest/gtest.h>

#include "enumeration/catalogue.h"
#include "enumeration/placement.h"
#include "symbolic/nodal_analysis.h"
#include "symbolic/sp_impedance.h"

namespace hisnet {
namespace {

using symbolic::RationalFunction;

TEST(PlacementImpedance, HostImpedanceIsTheBenchmarkWithZbReplaced) {
  const Netlist host = Netlist::read_file(HISNET_SOURCE_DIR "/specs/hosts/his_single_axle.net");
  for (const auto& e : list_networks({1, 1, 1})) {
    symbolic::SymbolTable t;
    const auto z = symbolic::nodal_impedance(place_candidate(host, {"R_Aa", "R_Ba"}, e.network), t);
    const RationalFunction zn = symbolic::sp_impedance(e.network, t);
    const GiNaC::ex zb = zn.to_ex() + 1 / (t.get("C_A") * t.s());
    const GiNaC::ex ru = t.get("R_u"), rl = t.get("R_l");
    const GiNaC::ex want[4][4] = {
        {ru + zb, zb, 0, 0}, {zb, rl + zb, 0, 0}, {0, 0, rl + zb, zb}, {0, 0, zb, ru + zb}};
    ASSERT_EQ(z.ports, (std::vector<std::string>{"A1", "A2", "B1", "B2"}));
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        EXPECT_TRUE(GiNaC::normal(z.Z[a][b].to_ex() - want[a][b]).is_zero())
            << e.id << " " << e.network.to_string() << " Z[" << a << "][" << b << "]";
      }
    }
  }
}

}  // namespace
}  // namespace hisnet
