#include "symbolic/half_car.h"

#include "network/errors.h"
#include "symbolic/ginac_ring.h"
#include "symbolic/half_car_derivation.h"
#include "symbolic/sparse_ring.h"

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

// The same ring, with every product expanded (sums of expanded polynomials stay expanded).
struct ExpandedGinacRing : GinacRing {
  Value mul(const Value& a, const Value& b) const { return (a * b).expand(); }
};

// Derives in `ring`; `in` maps a GiNaC coefficient of a branch operator into the ring, `out` maps
// a coefficient of the results back.
template <class Ring, class In, class Out>
HalfCarTransferFunctions derive_with(Ring& ring, const BranchOperator& ba, const BranchOperator& bb,
                                     In in, Out out_of) {
  auto to_ring = [&](const PolynomialInS& p) {
    std::vector<typename Ring::Value> c;
    for (const auto& x : p.coefficients()) c.push_back(in(x));
    return RingPolynomial<Ring>(ring, std::move(c));
  };
  auto from_ring = [&](const RingPolynomial<Ring>& p) {
    std::vector<GiNaC::ex> c;
    for (const auto& x : p.coefficients()) c.push_back(out_of(x));
    return PolynomialInS(std::move(c));
  };
  const RingBranch<Ring> ra{to_ring(ba.P), to_ring(ba.Q)}, rb{to_ring(bb.P), to_ring(bb.Q)};
  const auto derived = derive_half_car_in(ring, ra, rb);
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

template <class Ring>
HalfCarTransferFunctions derive_in_ginac(Ring& ring, const BranchOperator& ba,
                                         const BranchOperator& bb) {
  const auto same = [](const GiNaC::ex& x) { return x; };
  return derive_with(ring, ba, bb, same, same);
}

}  // namespace

HalfCarTransferFunctions derive_half_car(SymbolTable& t, const BranchOperator& ba,
                                         const BranchOperator& bb, CoefficientForm form) {
  if (form == CoefficientForm::Expanded) {
    try {
      SparseRing ring(t);
      return derive_with(
          ring, ba, bb, [&](const GiNaC::ex& x) { return ring.from_ex(x); },
          [&](const SparsePolynomial& x) { return ring.to_ex(x); });
    } catch (const SparseNotRepresentableError&) {
      // e.g. a rational coefficient in a branch operator: expand in GiNaC instead
    } catch (const SparseOverflowError&) {
      // an int64 coefficient or an exponent overflowed: GiNaC is arbitrary-precision
    }
    ExpandedGinacRing ring{{t}};
    return derive_in_ginac(ring, ba, bb);
  }
  GinacRing ring{t};
  return derive_in_ginac(ring, ba, bb);
}

}  // namespace hisnet::symbolic
