#include "symbolic/pipeline_operator.h"

#include <algorithm>

#include "network/errors.h"
#include "symbolic/polynomial_form.h"

namespace hisnet::symbolic {

namespace {

// The exact quotient a / b of polynomials (b divides a by construction).
GiNaC::ex exact_quotient(const GiNaC::ex& a, const GiNaC::ex& b) {
  GiNaC::ex q;
  if (!GiNaC::divide(a, b, q)) {
    throw InternalError("pipeline operator: a denominator does not divide the common one (a bug)");
  }
  return q.expand();
}

// The factor that makes every coefficient of `polynomials` an integer, their contents coprime,
// and the first term of polynomials[0] positive.
GiNaC::numeric canonical_scale(const std::vector<GiNaC::ex>& polynomials) {
  GiNaC::numeric lcm_den(1), gcd_num(0);
  std::vector<PolynomialForm> forms;
  for (const auto& p : polynomials) forms.push_back(PolynomialForm::from_ex(p));
  for (const auto& f : forms) {
    for (const auto& t : f.terms()) lcm_den = GiNaC::lcm(lcm_den, t.coefficient.denom());
  }
  for (const auto& f : forms) {
    for (const auto& t : f.terms())
      gcd_num = GiNaC::gcd(gcd_num, (t.coefficient * lcm_den).numer());
  }
  GiNaC::numeric scale = gcd_num.is_zero() ? GiNaC::numeric(1) : lcm_den / gcd_num;
  if (!forms[0].terms().empty() && forms[0].terms().front().coefficient.is_negative()) {
    scale = -scale;
  }
  return scale;
}

}  // namespace

int PipelineOperator::deg_num() const {
  int d = 0;
  for (const auto& row : num) {
    for (const auto& n : row) d = std::max(d, n.degree());
  }
  return d;
}

PipelineOperator pipeline_operator(const ImpedanceMatrix& z, const GiNaC::symbol& s) {
  const std::size_t k = z.ports.size();
  GiNaC::ex den = 1;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) den = GiNaC::lcm(den, z.Z[i][j].den.expand()).expand();
  }
  std::vector<std::vector<GiNaC::ex>> num(k, std::vector<GiNaC::ex>(k));
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      num[i][j] = (z.Z[i][j].num * exact_quotient(den, z.Z[i][j].den)).expand();
    }
  }
  // H = s Z: s cancels when it divides den (then it divides no numerator: lowest terms).
  if (den.subs(s == 0).expand().is_zero()) {
    den = exact_quotient(den, s);
  } else {
    for (auto& row : num) {
      for (auto& n : row) n = (n * s).expand();
    }
  }
  std::vector<GiNaC::ex> all{den};
  for (const auto& row : num) all.insert(all.end(), row.begin(), row.end());
  const GiNaC::numeric scale = canonical_scale(all);
  PipelineOperator out;
  out.ports = z.ports;
  out.den = PolynomialInS::from_ex(den * scale, s);
  out.num.assign(k, std::vector<PolynomialInS>(k));
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j)
      out.num[i][j] = PolynomialInS::from_ex(num[i][j] * scale, s);
  }
  return out;
}

PipelineOperator pipeline_operator(const Netlist& pipeline, SymbolTable& symbols,
                                   const NodalOptions& options) {
  return pipeline_operator(nodal_impedance(pipeline, symbols, options), symbols.s());
}

}  // namespace hisnet::symbolic
