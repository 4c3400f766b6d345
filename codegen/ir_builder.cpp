#include "codegen/ir_builder.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

#include "codegen/errors.h"
#include "codegen/horner_scheme.h"

namespace hisnet::codegen {
namespace {

// ---------------------------------------------------------------------------------------------
// Stage A: GiNaC expression -> canonical term DAG.
//
// Every distinct subexpression becomes one Term (hash-consed by content). Terms are magnitudes:
// signs are pulled out of products and odd powers and carried next to each summand, and a sum
// whose leading summand (in canonical order) is negative is stored negated. That removes the
// sign choices GiNaC makes from its serial-dependent term order, e.g. (a - b)^2 versus
// (b - a)^2. All of this is exact in IEEE arithmetic, whose rounding is symmetric in sign.
//
// Operands of sums and products are sorted by compare(), a total order that looks only at
// structure, numeric values and input names. Term ids reflect the order in which GiNaC happened
// to hand us the subexpressions, so they serve identity only, never ordering.
// ---------------------------------------------------------------------------------------------

enum class Kind { Symbol, Sqrt, Exp, Log, Neg, Pow, Mul, Add, Number };

struct Term {
  Kind kind = Kind::Number;
  double value = 0.0;         // Number: always >= 0 (the sign lives with the user)
  int input = -1;             // Symbol: index into the inputs
  long exponent = 0;          // Pow: integer exponent, never 0 or 1
  std::vector<int> children;  // Pow/Sqrt/Exp/Log/Neg: {operand}; Mul: factors; Add: summands
  std::vector<char> minus;    // Add: per summand, whether it is subtracted (never the first)
};

// A term id with a sign: the value is -term when negative.
struct Signed {
  int id = -1;
  bool negative = false;
};

std::string abbreviate(const GiNaC::ex& e) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << e;
  std::string text = os.str();
  constexpr std::size_t kMax = 160;
  if (text.size() > kMax) text = text.substr(0, kMax) + "...";
  return text;
}

class TermDag {
 public:
  explicit TermDag(const std::vector<GiNaC::symbol>& inputs) {
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      names_.push_back(inputs[i].get_name());
      auto [it, inserted] = input_index_.emplace(inputs[i], static_cast<int>(i));
      if (!inserted) {
        throw CodegenError("codegen::lower(): input symbol '" + inputs[i].get_name() +
                           "' is listed twice (positions " + std::to_string(it->second) + " and " +
                           std::to_string(i) + ")");
      }
    }
  }

  const Term& term(int id) const { return terms_[id]; }
  int size() const { return static_cast<int>(terms_.size()); }

  // Converts one output; `output` is only used in error messages.
  Signed convert_output(const GiNaC::ex& e, int output) {
    output_ = output;
    return convert(e);
  }

  // Converts one output through the Horner scheme over `inputs`, building terms directly (GiNaC
  // would pull the content out of every partial sum, costing a multiplication per level).
  Signed convert_output_horner(const GiNaC::ex& e, int output,
                               const std::vector<GiNaC::symbol>& inputs) {
    output_ = output;
    struct Builder {
      TermDag& dag;
      Signed zero() { return dag.number(0.0); }
      Signed power(int variable, int exponent) {
        return dag.make_power(dag.symbol_term(variable), exponent);
      }
      Signed monomial(const internal::Monomial& m) {
        std::vector<Signed> factors = {dag.convert(m.coefficient)};
        for (std::size_t v = 0; v < m.exponents.size(); ++v) {
          if (m.exponents[v] > 0) factors.push_back(power(static_cast<int>(v), m.exponents[v]));
        }
        return dag.make_product(factors);
      }
      Signed product(Signed a, Signed b) { return dag.make_product({a, b}); }
      Signed sum(std::vector<Signed> summands) { return dag.make_sum(std::move(summands)); }
    };
    Builder builder{*this};
    return internal::horner_scheme(internal::split_monomials(e.expand(), inputs), inputs.size(),
                                   builder);
  }

  // Total order over terms: <0, 0 or >0. Equal ids (identical structure) compare equal.
  int compare(int a, int b) const {
    if (a == b) return 0;
    const auto [base_a, exp_a] = power_key(a);
    const auto [base_b, exp_b] = power_key(b);
    if (base_a != base_b) return compare_core(base_a, base_b);
    return three_way(exp_a, exp_b);
  }

 private:
  template <class T>
  static int three_way(const T& x, const T& y) {
    return x < y ? -1 : (y < x ? 1 : 0);
  }

  // Factors sort by their base first, so x, y^2 and z stay in name order inside products.
  std::pair<int, long> power_key(int id) const {
    const Term& t = terms_[id];
    if (t.kind == Kind::Pow) return {t.children[0], t.exponent};
    return {id, 1};
  }

  int compare_core(int a, int b) const {
    if (a == b) return 0;
    const Term& x = terms_[a];
    const Term& y = terms_[b];
    if (x.kind != y.kind) return three_way(static_cast<int>(x.kind), static_cast<int>(y.kind));
    switch (x.kind) {
      case Kind::Symbol:
        if (int c = names_[x.input].compare(names_[y.input]); c != 0) return c < 0 ? -1 : 1;
        return three_way(x.input, y.input);
      case Kind::Number:
        return three_way(x.value, y.value);  // never -0.0 or NaN: magnitudes of finite numbers
      case Kind::Pow:
        if (int c = compare(x.children[0], y.children[0]); c != 0) return c;
        return three_way(x.exponent, y.exponent);
      case Kind::Sqrt:
      case Kind::Exp:
      case Kind::Log:
      case Kind::Neg:
      case Kind::Mul:
      case Kind::Add: {
        const std::size_t n = std::min(x.children.size(), y.children.size());
        for (std::size_t i = 0; i < n; ++i) {
          if (int c = compare(x.children[i], y.children[i]); c != 0) return c;
          if (x.kind == Kind::Add && x.minus[i] != y.minus[i]) return x.minus[i] ? 1 : -1;
        }
        return three_way(x.children.size(), y.children.size());
      }
    }
    throw CodegenBug("TermDag::compare_core(): invalid term kind");
  }

  [[noreturn]] void unsupported(const std::string& kind, const GiNaC::ex& e,
                                const std::string& detail = "") const {
    throw UnsupportedExpressionError(
        kind, "codegen::lower(): output " + std::to_string(output_) + ": unsupported " + kind +
                  (detail.empty() ? "" : " (" + detail + ")") + "; got " + abbreviate(e));
  }

  int intern(Term t) {
    Key key{static_cast<int>(t.kind),
            std::bit_cast<std::uint64_t>(t.value),
            t.input,
            t.exponent,
            t.children,
            t.minus};
    auto [it, inserted] = index_.try_emplace(std::move(key), static_cast<int>(terms_.size()));
    if (inserted) terms_.push_back(std::move(t));
    return it->second;
  }

  Signed symbol_term(int input) {
    Term t;
    t.kind = Kind::Symbol;
    t.input = input;
    return {intern(std::move(t)), false};
  }

  Signed number(double v) {
    Term t;
    t.kind = Kind::Number;
    t.value = std::fabs(v);
    return {intern(std::move(t)), std::signbit(v)};
  }

  int unary(Kind kind, int child) {
    Term t;
    t.kind = kind;
    t.children = {child};
    return intern(std::move(t));
  }

  // The signed operand as one term (for operands of sqrt, exp and log, which keep the sign).
  int fold_sign(Signed s) { return s.negative ? unary(Kind::Neg, s.id) : s.id; }

  Signed make_power(Signed base, long exponent) {
    const bool negative = base.negative && (exponent % 2 != 0);
    if (exponent == 1) return {base.id, negative};
    Term t;
    t.kind = Kind::Pow;
    t.exponent = exponent;
    t.children = {base.id};
    return {intern(std::move(t)), negative};
  }

  Signed make_sum(std::vector<Signed> operands) {
    // Nested sums (from the Horner scheme) are spliced in, their signs adjusted.
    std::vector<Signed> summands;
    for (const Signed& s : operands) {
      const Term& t = terms_[s.id];
      if (t.kind != Kind::Add) {
        summands.push_back(s);
        continue;
      }
      for (std::size_t i = 0; i < t.children.size(); ++i) {
        summands.push_back({t.children[i], (t.minus[i] != 0) != s.negative});
      }
    }
    if (summands.size() == 1) return summands.front();
    std::stable_sort(summands.begin(), summands.end(), [this](Signed a, Signed b) {
      const int c = compare(a.id, b.id);
      return c != 0 ? c < 0 : (!a.negative && b.negative);
    });
    const bool flip = summands.front().negative;
    Term t;
    t.kind = Kind::Add;
    for (const Signed& s : summands) {
      t.children.push_back(s.id);
      t.minus.push_back(static_cast<char>(s.negative != flip));
    }
    return {intern(std::move(t)), flip};
  }

  Signed make_product(const std::vector<Signed>& factors) {
    bool negative = false;
    std::vector<int> magnitudes;
    for (const Signed& f : factors) {
      negative = negative != f.negative;
      const Term& t = terms_[f.id];
      if (t.kind == Kind::Number && t.value == 1.0) continue;
      if (t.kind == Kind::Mul) {  // nested products (from the Horner scheme) are spliced in
        magnitudes.insert(magnitudes.end(), t.children.begin(), t.children.end());
      } else {
        magnitudes.push_back(f.id);
      }
    }
    if (magnitudes.empty()) return number(negative ? -1.0 : 1.0);
    if (magnitudes.size() == 1) return {magnitudes.front(), negative};
    std::stable_sort(magnitudes.begin(), magnitudes.end(),
                     [this](int a, int b) { return compare(a, b) < 0; });
    Term t;
    t.kind = Kind::Mul;
    t.children = std::move(magnitudes);
    return {intern(std::move(t)), negative};
  }

  double to_double(const GiNaC::numeric& n, const GiNaC::ex& e) const {
    if (!n.is_real()) unsupported("complex number", e);
    double v = 0.0;
    if (n.is_rational()) {
      // Both paths round correctly: p and q convert exactly when they are at most 2^53, and the
      // quotient of two exact doubles is the correctly rounded value of p/q; CLN's
      // double_approx of a rational is correctly rounded as well.
      const GiNaC::numeric p = n.numer();
      const GiNaC::numeric q = n.denom();
      const GiNaC::numeric limit("9007199254740992");  // 2^53
      if (GiNaC::abs(p) <= limit && q <= limit) {
        v = p.to_double() / q.to_double();
      } else {
        v = n.to_double();
      }
    } else {
      v = n.to_double();
    }
    if (!std::isfinite(v)) unsupported("number outside the double range", e);
    if (v == 0.0 && !n.is_zero()) unsupported("number that underflows to zero", e);
    return v;
  }

  Signed convert(const GiNaC::ex& e) {
    if (auto it = memo_.find(e); it != memo_.end()) return it->second;
    const Signed s = convert_uncached(e);
    memo_.emplace(e, s);
    return s;
  }

  Signed convert_uncached(const GiNaC::ex& e) {
    using namespace GiNaC;
    if (is_a<numeric>(e)) return number(to_double(ex_to<numeric>(e), e));
    if (is_a<symbol>(e)) {
      auto it = input_index_.find(e);
      if (it == input_index_.end()) {
        unsupported("symbol", e, "'" + ex_to<symbol>(e).get_name() + "' is not an input");
      }
      return symbol_term(it->second);
    }
    if (is_a<constant>(e)) {
      const ex value = e.evalf();
      if (!is_a<numeric>(value)) unsupported("constant", e, "evalf() gave no number");
      return number(to_double(ex_to<numeric>(value), e));
    }
    if (is_a<add>(e) || is_a<mul>(e)) {
      std::vector<Signed> operands;
      operands.reserve(e.nops());
      for (std::size_t i = 0; i < e.nops(); ++i) operands.push_back(convert(e.op(i)));
      return is_a<add>(e) ? make_sum(std::move(operands)) : make_product(operands);
    }
    if (is_a<power>(e)) {
      const ex exponent = e.op(1);
      if (!is_a<numeric>(exponent)) unsupported("power with a symbolic exponent", e);
      const numeric n = ex_to<numeric>(exponent);
      const numeric twice = n * 2;
      constexpr long kMaxExponent = 1L << 30;
      if (!twice.is_integer() || abs(twice) > kMaxExponent) {
        unsupported("power with exponent " + abbreviate(exponent), e);
      }
      const Signed base = convert(e.op(0));
      if (n.is_integer()) return make_power(base, n.to_long());
      return make_power({unary(Kind::Sqrt, fold_sign(base)), false}, twice.to_long());
    }
    if (is_a<function>(e)) {
      if (is_ex_the_function(e, exp)) return {unary(Kind::Exp, fold_sign(convert(e.op(0)))), false};
      if (is_ex_the_function(e, log)) return {unary(Kind::Log, fold_sign(convert(e.op(0)))), false};
      unsupported("function " + ex_to<function>(e).get_name(), e);
    }
    unsupported("expression of class " + std::string(ex_to<basic>(e).class_name()), e);
  }

  using Key = std::tuple<int, std::uint64_t, int, long, std::vector<int>, std::vector<char>>;
  std::vector<std::string> names_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> input_index_;  // lookup only
  std::map<GiNaC::ex, Signed, GiNaC::ex_is_less> memo_;      // lookup only
  std::map<Key, int> index_;                                 // lookup only
  std::vector<Term> terms_;
  int output_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Stage B: term DAG -> IR, in depth-first order over the sorted operands, so node numbers
// follow emission order. The ProgramBuilder shares repeated operations (x*x in x^2 and x^4,
// common prefixes of products).
// ---------------------------------------------------------------------------------------------

class Emitter {
 public:
  Emitter(const TermDag& dag, int num_inputs, const std::vector<Signed>& roots)
      : dag_(dag), builder_(num_inputs), memo_(dag.size(), -1), references_(dag.size(), 0) {
    for (int id = 0; id < dag.size(); ++id) {
      for (int child : dag.term(id).children) ++references_[child];
    }
    for (const Signed& root : roots) ++references_[root.id];
  }

  void output(Signed root) {
    const Term& t = dag_.term(root.id);
    int node = -1;
    if (!root.negative) {
      node = emit(root.id);
    } else if (t.kind == Kind::Add && references_[root.id] == 1 &&
               std::find(t.minus.begin(), t.minus.end(), 1) != t.minus.end()) {
      // A negated sum used only here: print -(a - b) as b - a, starting with the first summand
      // that is positive after negation, instead of spending a negation.
      node = negated_sum(t);
    } else {
      node = builder_.unary(Op::Neg, emit(root.id));
    }
    builder_.add_output(node);
  }
  Program take() && { return std::move(builder_).take(); }

 private:
  int emit(int id) {
    if (memo_[id] >= 0) return memo_[id];
    const Term& t = dag_.term(id);
    int node = -1;
    switch (t.kind) {
      case Kind::Number:
        node = builder_.constant(t.value);
        break;
      case Kind::Symbol:
        node = builder_.input(t.input);
        break;
      case Kind::Sqrt:
        node = builder_.unary(Op::Sqrt, emit(t.children[0]));
        break;
      case Kind::Exp:
        node = builder_.unary(Op::Exp, emit(t.children[0]));
        break;
      case Kind::Log:
        node = builder_.unary(Op::Log, emit(t.children[0]));
        break;
      case Kind::Neg:
        node = builder_.unary(Op::Neg, emit(t.children[0]));
        break;
      case Kind::Pow:
        if (t.exponent > 0) {
          node = power_chain(emit(t.children[0]), t.exponent);
        } else {
          node = builder_.binary(Op::Div, builder_.constant(1.0),
                                 power_chain(emit(t.children[0]), -t.exponent));
        }
        break;
      case Kind::Mul:
        node = product(t);
        break;
      case Kind::Add:
        node = emit(t.children[0]);
        for (std::size_t i = 1; i < t.children.size(); ++i) {
          node = builder_.binary(t.minus[i] ? Op::Sub : Op::Add, node, emit(t.children[i]));
        }
        break;
    }
    memo_[id] = node;
    return node;
  }

  int negated_sum(const Term& t) {
    const std::size_t first =
        static_cast<std::size_t>(std::find(t.minus.begin(), t.minus.end(), 1) - t.minus.begin());
    int node = emit(t.children[first]);
    for (std::size_t i = 0; i < t.children.size(); ++i) {
      if (i == first) continue;
      node = builder_.binary(t.minus[i] ? Op::Add : Op::Sub, node, emit(t.children[i]));
    }
    return node;
  }

  // x^n by repeated squaring: x^2 = x*x, x^4 = x^2*x^2, x^5 = x*x^4, ...
  int power_chain(int base, long n) {
    int result = -1;
    int square = base;
    while (n > 0) {
      if (n & 1) result = result < 0 ? square : builder_.binary(Op::Mul, result, square);
      n >>= 1;
      if (n > 0) square = builder_.binary(Op::Mul, square, square);
    }
    return result;
  }

  // Numerator factors left to right (the coefficient sorts last), then one division by the
  // product of the factors with negative exponents.
  int product(const Term& t) {
    int numerator = -1;
    int denominator = -1;
    auto times = [this](int acc, int factor) {
      return acc < 0 ? factor : builder_.binary(Op::Mul, acc, factor);
    };
    for (int child : t.children) {
      const Term& f = dag_.term(child);
      if (f.kind == Kind::Pow && f.exponent < 0) {
        denominator = times(denominator, power_chain(emit(f.children[0]), -f.exponent));
      } else {
        numerator = times(numerator, emit(child));
      }
    }
    if (numerator < 0) numerator = builder_.constant(1.0);
    return denominator < 0 ? numerator : builder_.binary(Op::Div, numerator, denominator);
  }

  const TermDag& dag_;
  ProgramBuilder builder_;
  std::vector<int> memo_;        // term id -> node, -1 if not yet emitted
  std::vector<int> references_;  // term id -> number of users (terms and outputs)
};

}  // namespace

Program lower(const std::vector<GiNaC::symbol>& inputs, const std::vector<GiNaC::ex>& outputs,
              const LowerOptions& options) {
  TermDag dag(inputs);
  std::vector<Signed> roots;
  roots.reserve(outputs.size());
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const int output = static_cast<int>(k);
    roots.push_back(options.horner ? dag.convert_output_horner(outputs[k], output, inputs)
                                   : dag.convert_output(outputs[k], output));
  }
  Emitter emitter(dag, static_cast<int>(inputs.size()), roots);
  for (const Signed& root : roots) emitter.output(root);
  Program program = std::move(emitter).take();
  validate(program);
  return program;
}

Program lower_jacobian(const std::vector<GiNaC::symbol>& inputs,
                       const std::vector<GiNaC::ex>& outputs, const std::vector<int>& columns,
                       const LowerOptions& options) {
  std::vector<GiNaC::ex> derivatives;
  derivatives.reserve(outputs.size() * columns.size());
  for (const GiNaC::ex& e : outputs) {
    for (int j : columns) {
      if (j < 0 || static_cast<std::size_t>(j) >= inputs.size()) {
        throw CodegenError("codegen::lower_jacobian(): column " + std::to_string(j) +
                           " is not an input index (" + std::to_string(inputs.size()) + " inputs)");
      }
      derivatives.push_back(e.diff(inputs[static_cast<std::size_t>(j)]));
    }
  }
  return lower(inputs, derivatives, options);
}

PolynomialCoefficients lower_polynomial_coefficients(const std::vector<GiNaC::symbol>& inputs,
                                                     const std::vector<GiNaC::ex>& polynomials,
                                                     const GiNaC::symbol& s,
                                                     const LowerOptions& options) {
  for (const GiNaC::symbol& x : inputs) {
    if (x.is_equal(s)) {
      throw CodegenError("codegen::lower_polynomial_coefficients(): the polynomial variable '" +
                         s.get_name() + "' must not be an input");
    }
  }
  PolynomialCoefficients result;
  std::vector<GiNaC::ex> coefficients;
  for (std::size_t k = 0; k < polynomials.size(); ++k) {
    const GiNaC::ex p = polynomials[k].expand();
    if (p.ldegree(s) < 0) {
      throw UnsupportedExpressionError("negative power of " + s.get_name(),
                                       "codegen::lower_polynomial_coefficients(): polynomial " +
                                           std::to_string(k) + " has negative powers of " +
                                           s.get_name() + "; got " + abbreviate(p));
    }
    const int degree = p.degree(s);
    result.offsets.push_back(static_cast<int>(coefficients.size()));
    result.degrees.push_back(degree);
    for (int j = 0; j <= degree; ++j) {
      GiNaC::ex c = p.coeff(s, j);
      if (c.has(s)) {
        throw UnsupportedExpressionError("non-polynomial dependence on " + s.get_name(),
                                         "codegen::lower_polynomial_coefficients(): polynomial " +
                                             std::to_string(k) + " is not a polynomial in " +
                                             s.get_name() + "; got " + abbreviate(p));
      }
      coefficients.push_back(c);
    }
  }
  result.program = lower(inputs, coefficients, options);
  return result;
}

}  // namespace hisnet::codegen
