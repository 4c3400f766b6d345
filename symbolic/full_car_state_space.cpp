#include "symbolic/full_car_state_space.h"

#include "symbolic/ginac_ring.h"

namespace hisnet::symbolic {
namespace {

GiNaC::matrix to_matrix(const std::vector<std::vector<GiNaC::ex>>& v) {
  const auto rows = static_cast<unsigned>(v.size());
  const auto cols = rows == 0 ? 0U : static_cast<unsigned>(v[0].size());
  GiNaC::matrix m(rows, cols);
  for (unsigned i = 0; i < rows; ++i) {
    for (unsigned j = 0; j < cols; ++j) m(i, j) = v[i][j];
  }
  return m;
}

}  // namespace

FullCarStateSpaceClosedForm derive_full_car_state_space(
    SymbolTable& symbols, const std::vector<FullCarStarPipeline>& layout) {
  GinacRing field{symbols};
  const std::vector<std::string> names = full_car_branch_inputs(layout.size());
  std::vector<std::array<GiNaC::ex, 3>> g(layout.size());
  for (std::size_t X = 0; X < layout.size(); ++X) {
    for (std::size_t k = 0; k < 3; ++k) g[X][k] = symbols.get(names[3 * X + k]);
  }
  const auto ss = derive_full_car_state_space_in(field, layout, g);
  FullCarStateSpaceClosedForm out;
  out.A = to_matrix(ss.A);
  out.B = to_matrix(ss.B);
  out.C = to_matrix(ss.C);
  out.D = to_matrix(ss.D);
  out.D1 = to_matrix(ss.D1);
  out.xi = to_matrix(ss.xi);
  out.coupling = to_matrix(ss.coupling);
  out.output = to_matrix(ss.output);
  return out;
}

}  // namespace hisnet::symbolic
