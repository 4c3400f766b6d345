#include "symbolic/half_car.h"

#include "network/errors.h"
#include "symbolic/half_car_derivation.h"

namespace hisnet::symbolic {

const std::vector<std::string>& half_car_inputs() {
  static const std::vector<std::string> v{"z_rL", "z_rR", "M_x"};
  return v;
}
const std::vector<std::string>& half_car_outputs() {
  static const std::vector<std::string> v{"z_s", "theta", "zdd_s", "Delta_L", "Delta_R",
                                          "F_L", "F_R",   "F_tL",  "F_tR"};
  return v;
}
const std::vector<std::string>& half_car_host_parameters() {
  static const std::vector<std::string> v{"m_s", "I_r", "m_uL", "m_uR", "l_L",  "l_R",
                                          "k_L", "k_R", "k_tL", "k_tR", "c_tL", "c_tR",
                                          "A_u", "A_l", "R_u",  "R_l"};
  return v;
}

BranchOperator benchmark_branch(SymbolTable& t) {
  const GiNaC::ex Ra = t.get("R_a"), CA = t.get("C_A");
  return {PolynomialInS({GiNaC::ex(1), CA * Ra}), PolynomialInS::constant(CA)};
}

BranchOperator candidate_branch(const RationalFunction& z, SymbolTable& t) {
  const GiNaC::ex CA = t.get("C_A");
  const GiNaC::symbol& s = t.s();
  // G = s n/d + 1/C_A = (C_A s n + d) / (C_A d).
  const RationalFunction g = make_rational(CA * s * z.num + z.den, CA * z.den);
  return {PolynomialInS::from_ex(g.num, s), PolynomialInS::from_ex(g.den, s)};
}

BranchOperator generic_branch(SymbolTable& t, const std::string& prefix, int deg_p, int deg_q) {
  std::vector<GiNaC::ex> p, q;
  for (int k = 0; k <= deg_p; ++k) p.push_back(t.get(prefix + "P" + std::to_string(k)));
  for (int k = 0; k <= deg_q; ++k) q.push_back(t.get(prefix + "Q" + std::to_string(k)));
  return {PolynomialInS(p), PolynomialInS(q)};
}

namespace {

// GiNaC expressions as a coefficient ring for derive_half_car_in.
struct GinacRing {
  using Value = GiNaC::ex;
  SymbolTable& table;
  Value zero() const { return 0; }
  Value one() const { return 1; }
  Value constant(int c) const { return c; }
  Value add(const Value& a, const Value& b) const { return a + b; }
  Value sub(const Value& a, const Value& b) const { return a - b; }
  Value mul(const Value& a, const Value& b) const { return a * b; }
  Value neg(const Value& a) const { return -a; }
  bool is_zero(const Value& a) const { return a.is_zero(); }
  Value symbol(const std::string& name) { return table.get(name); }
};

// The same ring, with every product expanded (sums of expanded polynomials stay expanded).
struct ExpandedGinacRing : GinacRing {
  Value mul(const Value& a, const Value& b) const { return (a * b).expand(); }
};

template <class Ring>
RingBranch<Ring> to_ring(Ring& r, const BranchOperator& b) {
  return {RingPolynomial<Ring>(r, b.P.coefficients()), RingPolynomial<Ring>(r, b.Q.coefficients())};
}

template <class Ring>
PolynomialInS from_ring(const RingPolynomial<Ring>& p) {
  return PolynomialInS(p.coefficients());
}

template <class Ring>
HalfCarTransferFunctions derive_with(Ring& ring, const BranchOperator& ba,
                                     const BranchOperator& bb) {
  const auto derived = derive_half_car_in(ring, to_ring(ring, ba), to_ring(ring, bb));
  HalfCarTransferFunctions out;
  out.den = from_ring(derived.den);
  if (out.den.is_zero()) {
    throw SingularNetworkError("the half-car system matrix is singular (det S(s) = 0)");
  }
  out.num.assign(derived.num.size(), {});
  for (size_t o = 0; o < derived.num.size(); ++o) {
    for (const auto& p : derived.num[o]) out.num[o].push_back(from_ring(p));
  }
  return out;
}

}  // namespace

HalfCarTransferFunctions derive_half_car(SymbolTable& t, const BranchOperator& ba,
                                         const BranchOperator& bb, CoefficientForm form) {
  if (form == CoefficientForm::Expanded) {
    ExpandedGinacRing ring{{t}};
    return derive_with(ring, ba, bb);
  }
  GinacRing ring{t};
  return derive_with(ring, ba, bb);
}

}  // namespace hisnet::symbolic
