#include "symbolic/half_car_state_space.h"

#include "symbolic/ginac_ring.h"
#include "symbolic/half_car_state_space_derivation.h"

namespace hisnet::symbolic {
namespace {

template <size_t R, size_t C>
void fill(GiNaC::matrix& m, const std::array<std::array<GiNaC::ex, C>, R>& v) {
  for (size_t i = 0; i < R; ++i) {
    for (size_t j = 0; j < C; ++j) m(static_cast<unsigned>(i), static_cast<unsigned>(j)) = v[i][j];
  }
}

}  // namespace

HalfCarStateSpaceClosedForm derive_half_car_state_space(SymbolTable& symbols) {
  GinacRing field{symbols};
  std::array<std::array<GiNaC::ex, 3>, 2> g;
  for (size_t X = 0; X < 2; ++X) {
    for (size_t k = 0; k < 3; ++k)
      g[X][k] = symbols.get(mechanical_state_space_branch_inputs()[3 * X + k]);
  }
  const auto ss = derive_mechanical_state_space_in(field, g);
  HalfCarStateSpaceClosedForm out;
  fill(out.A, ss.A);
  fill(out.B, ss.B);
  fill(out.C, ss.C);
  fill(out.D, ss.D);
  fill(out.D1, ss.D1);
  fill(out.xi, ss.xi);
  fill(out.coupling, ss.coupling);
  fill(out.output, ss.output);
  return out;
}

}  // namespace hisnet::symbolic
