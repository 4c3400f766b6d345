#include "codegen/models/model_generator.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "codegen/ir_builder.h"
#include "codegen/models/derivation_count.h"
#include "codegen/spec_hash.h"
#include "codegen/version.h"
#include "network/errors.h"
#include "symbolic/full_car_state_space_derivation.h"
#include "symbolic/half_car.h"
#include "symbolic/half_car_derivation.h"
#include "symbolic/half_car_state_space_derivation.h"
#include "symbolic/sp_impedance.h"

namespace hisnet::codegen {

std::vector<int> JacobianSpec::columns(const std::vector<std::string>& input_names,
                                       const std::string& what) const {
  std::vector<int> out;
  if (all_inputs) {
    for (size_t k = 0; k < input_names.size(); ++k) out.push_back(static_cast<int>(k));
    return out;
  }
  for (const auto& name : inputs) {
    const auto it = std::find(input_names.begin(), input_names.end(), name);
    if (it == input_names.end()) {
      std::string list;
      for (const auto& n : input_names) list += (list.empty() ? "" : ", ") + n;
      throw ValueError(what + ": Jacobian input '" + name + "' is not an input; the inputs are " +
                       list);
    }
    const int index = static_cast<int>(it - input_names.begin());
    if (std::find(out.begin(), out.end(), index) != out.end()) {
      throw ValueError(what + ": Jacobian input '" + name + "' appears twice");
    }
    out.push_back(index);
  }
  return out;
}

namespace {

// "jacobian": {"inputs": "all"} or {"inputs": [names]}.
JacobianSpec parse_jacobian(const nlohmann::json& j, const std::string& where) {
  const auto& inputs = j.at("inputs");
  if (inputs.is_string()) {
    if (inputs.get<std::string>() != "all") {
      throw UserError(where +
                      ": \"jacobian\": {\"inputs\"} must be \"all\" or a list of input names");
    }
    return JacobianSpec::all();
  }
  JacobianSpec spec;
  spec.inputs = inputs.get<std::vector<std::string>>();
  return spec;
}

}  // namespace

GenerationSpec read_generation_spec(const std::string& repo_root, const std::string& spec_path) {
  GenerationSpec spec;
  spec.path = spec_path;
  std::ifstream in(repo_root + "/" + spec_path, std::ios::binary);
  if (!in) throw UserError("cannot read generation spec '" + repo_root + "/" + spec_path + "'");
  std::stringstream buf;
  buf << in.rdbuf();
  spec.text = buf.str();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(spec.text);
    spec.host_name = j.at("host").at("name").get<std::string>();
    spec.deg_p = j.at("host").at("deg_p").get<int>();
    spec.deg_q = j.at("host").at("deg_q").get<int>();
    if (j.contains("state_space")) {
      spec.state_space_name = j.at("state_space").at("name").get<std::string>();
      if (j.at("state_space").contains("jacobian")) {
        spec.state_space_jacobian =
            parse_jacobian(j.at("state_space").at("jacobian"), spec_path + ": state_space");
      }
    }
    if (j.contains("full_car_state_space")) {
      spec.full_car_state_space_name = j.at("full_car_state_space").at("name").get<std::string>();
    }
    for (const auto& set : j.at("candidate_sets")) {
      CandidateSetSpec s;
      s.name = set.at("name").get<std::string>();
      s.elements = set.at("elements").get<std::string>();
      for (const auto& c : set.at("candidates")) {
        s.candidates.push_back({c.at("id").get<std::string>(), c.at("expr").get<std::string>()});
      }
      if (set.contains("jacobian")) {
        s.jacobian = parse_jacobian(set.at("jacobian"), spec_path + ": candidate set " + s.name);
      }
      spec.candidate_sets.push_back(std::move(s));
    }
  } catch (const nlohmann::json::exception& e) {
    throw UserError(spec_path + ": " + e.what());
  }
  return spec;
}

namespace {

std::vector<GiNaC::symbol> symbols_for(symbolic::SymbolTable& t,
                                       const std::vector<std::string>& names) {
  std::vector<GiNaC::symbol> out;
  for (const auto& n : names) out.push_back(t.get(n));
  return out;
}

std::vector<std::string> branch_coefficient_names(const std::string& prefix, int p, int q) {
  std::vector<std::string> out;
  for (int k = 0; k <= p; ++k) out.push_back(prefix + "P" + std::to_string(k));
  for (int k = 0; k <= q; ++k) out.push_back(prefix + "Q" + std::to_string(k));
  return out;
}

}  // namespace

namespace {

// Straight-line program nodes as a coefficient ring for derive_half_car_in: the host evaluator
// is built from the derivation's own operation sequence (deterministic), with hash-consing
// (each shared minor computed once) and the trivial identities 0 + x, 1 * x, 0 * x folded.
class ProgramRing {
 public:
  using Value = int;
  explicit ProgramRing(const std::vector<std::string>& inputs)
      : builder_(static_cast<int>(inputs.size())) {
    for (size_t i = 0; i < inputs.size(); ++i) index_[inputs[i]] = static_cast<int>(i);
    zero_ = builder_.constant(0.0);
    one_ = builder_.constant(1.0);
    minus_one_ = builder_.constant(-1.0);
  }
  Value zero() const { return zero_; }
  Value one() const { return one_; }
  Value constant(int c) { return builder_.constant(static_cast<double>(c)); }
  bool is_zero(Value v) const { return v == zero_; }
  Value symbol(const std::string& name) {
    auto it = index_.find(name);
    if (it == index_.end()) throw InternalError("host evaluator has no input '" + name + "'");
    return builder_.input(it->second);
  }
  // Signs are folded exactly (IEEE negation, a + (-b) == a - b and (-a) b == -(a b) bit for
  // bit), so the folding changes the operation count, never a result.
  Value add(Value a, Value b) {
    if (a == zero_) return b;
    if (b == zero_) return a;
    if (is_neg(b)) return sub(a, arg(b));
    if (is_neg(a)) return sub(b, arg(a));
    return builder_.binary(Op::Add, a, b);
  }
  Value sub(Value a, Value b) {
    if (b == zero_) return a;
    if (a == zero_) return neg(b);
    if (is_neg(b)) return add(a, arg(b));
    if (is_neg(a)) return neg(add(arg(a), b));
    return builder_.binary(Op::Sub, a, b);
  }
  Value mul(Value a, Value b) {
    if (a == zero_ || b == zero_) return zero_;
    if (a == one_) return b;
    if (b == one_) return a;
    if (a == minus_one_) return neg(b);
    if (b == minus_one_) return neg(a);
    if (is_neg(a)) return neg(mul(arg(a), b));
    if (is_neg(b)) return neg(mul(a, arg(b)));
    return builder_.binary(Op::Mul, a, b);
  }
  Value div(Value a, Value b) {
    if (b == one_) return a;
    if (a == zero_) return zero_;
    if (is_neg(a)) return neg(div(arg(a), b));
    if (is_neg(b)) return neg(div(a, arg(b)));
    return builder_.binary(Op::Div, a, b);
  }
  Value neg(Value a) {
    if (a == zero_) return zero_;
    if (is_neg(a)) return arg(a);
    return builder_.unary(Op::Neg, a);
  }
  ProgramBuilder& builder() { return builder_; }

 private:
  bool is_neg(Value v) const {
    return builder_.program().nodes[static_cast<size_t>(v)].op == Op::Neg;
  }
  Value arg(Value v) const { return builder_.program().nodes[static_cast<size_t>(v)].args[0]; }

  ProgramBuilder builder_;
  std::map<std::string, int> index_;
  int zero_ = 0, one_ = 0, minus_one_ = 0;
};

// Forward-mode differentiation over ProgramRing: every value carries its derivatives with
// respect to the inputs `wrt`, each a node of the same program. Each operation of a derivation
// applies the chain rule exactly (no truncation), so running a derivation over this ring gives
// the exact Jacobian of the closed form it builds, sharing the values' subexpressions; zero
// derivatives are the ring's literal 0 and fold away.
class TangentRing {
 public:
  struct Value {
    int v = 0;
    std::vector<int> d;  // d[j] = d v / d wrt[j]
  };
  TangentRing(ProgramRing& base, std::vector<std::string> wrt)
      : base_(base), wrt_(std::move(wrt)) {}
  Value zero() const { return lift(base_.zero()); }
  Value one() const { return lift(base_.one()); }
  Value constant(int c) { return lift(base_.constant(c)); }
  // Zero only when its derivatives are too: the derivations skip terms whose weight is zero.
  bool is_zero(const Value& a) const {
    if (!base_.is_zero(a.v)) return false;
    return std::all_of(a.d.begin(), a.d.end(), [this](int x) { return base_.is_zero(x); });
  }
  Value symbol(const std::string& name) {
    Value r = lift(base_.symbol(name));
    for (size_t j = 0; j < wrt_.size(); ++j) {
      if (wrt_[j] == name) r.d[j] = base_.one();
    }
    return r;
  }
  Value add(const Value& a, const Value& b) {
    Value r = lift(base_.add(a.v, b.v));
    for (size_t j = 0; j < r.d.size(); ++j) r.d[j] = base_.add(a.d[j], b.d[j]);
    return r;
  }
  Value sub(const Value& a, const Value& b) {
    Value r = lift(base_.sub(a.v, b.v));
    for (size_t j = 0; j < r.d.size(); ++j) r.d[j] = base_.sub(a.d[j], b.d[j]);
    return r;
  }
  Value mul(const Value& a, const Value& b) {  // (ab)' = a' b + a b'
    Value r = lift(base_.mul(a.v, b.v));
    for (size_t j = 0; j < r.d.size(); ++j) {
      r.d[j] = base_.add(base_.mul(a.d[j], b.v), base_.mul(a.v, b.d[j]));
    }
    return r;
  }
  Value div(const Value& a, const Value& b) {  // (a/b)' = (a' - (a/b) b') / b
    Value r = lift(base_.div(a.v, b.v));
    for (size_t j = 0; j < r.d.size(); ++j) {
      r.d[j] = base_.div(base_.sub(a.d[j], base_.mul(r.v, b.d[j])), b.v);
    }
    return r;
  }
  Value neg(const Value& a) {
    Value r = lift(base_.neg(a.v));
    for (size_t j = 0; j < r.d.size(); ++j) r.d[j] = base_.neg(a.d[j]);
    return r;
  }

 private:
  Value lift(int v) const { return {v, std::vector<int>(wrt_.size(), base_.zero())}; }

  ProgramRing& base_;
  std::vector<std::string> wrt_;
};

}  // namespace

std::vector<EvaluatorFunction> host_functions(const std::string& name, int deg_p, int deg_q) {
  count_symbolic_derivation();
  using symbolic::RingBranch;
  using symbolic::RingPolynomial;
  std::vector<std::string> input_names = symbolic::half_car_host_parameters();
  for (const char* x : {"A_", "B_"}) {
    for (const auto& n : branch_coefficient_names(x, deg_p, deg_q)) input_names.push_back(n);
  }
  ProgramRing ring(input_names);
  auto branch = [&](const std::string& prefix) {
    std::vector<int> p, q;
    for (int k = 0; k <= deg_p; ++k) p.push_back(ring.symbol(prefix + "P" + std::to_string(k)));
    for (int k = 0; k <= deg_q; ++k) q.push_back(ring.symbol(prefix + "Q" + std::to_string(k)));
    return RingBranch<ProgramRing>{RingPolynomial<ProgramRing>(ring, p),
                                   RingPolynomial<ProgramRing>(ring, q)};
  };
  const auto tf = symbolic::derive_half_car_in(ring, branch("A_"), branch("B_"));
  const int dd = tf.den.degree();
  std::vector<std::string> output_names;
  auto& b = ring.builder();
  auto coefficient = [&](const RingPolynomial<ProgramRing>& p, int k) {
    return k <= p.degree() ? p.coefficients()[static_cast<size_t>(k)] : ring.zero();
  };
  for (int k = 0; k <= dd; ++k) {
    b.add_output(coefficient(tf.den, k));
    output_names.push_back("den[" + std::to_string(k) + "]");
  }
  const auto& outs = symbolic::half_car_outputs();
  const auto& ins = symbolic::half_car_inputs();
  for (size_t o = 0; o < outs.size(); ++o) {
    for (size_t u = 0; u < ins.size(); ++u) {
      const auto& n = tf.num[o][u];
      if (n.degree() > dd + 1) throw InternalError("numerator degree above den + 1 (a bug)");
      for (int k = 0; k <= dd + 1; ++k) {
        b.add_output(coefficient(n, k));
        output_names.push_back(outs[o] + "/" + ins[u] + "[" + std::to_string(k) + "]");
      }
    }
  }
  EvaluatorFunction host{name, std::move(ring.builder()).take(), input_names, output_names};
  EvaluatorFunction layout{"layout",
                           lower({}, {GiNaC::ex(deg_p), GiNaC::ex(deg_q), GiNaC::ex(dd)}),
                           {},
                           {"deg_p", "deg_q", "deg_den"}};
  return {host, layout};
}

namespace {

// A derived state space's blocks flattened in the evaluators' output order: A, B, C, D, D1, xi,
// coupling, output (row-major), with their names "A[i][j]" ... when `names` is given. Shared by
// the half car's and the full car's evaluators.
template <class StateSpace, class Value>
void flatten_state_space(const StateSpace& ss, std::vector<Value>& out,
                         std::vector<std::string>* names) {
  auto emit = [&](const std::string& block, const auto& m) {
    for (size_t i = 0; i < m.size(); ++i) {
      for (size_t j = 0; j < m[i].size(); ++j) {
        out.push_back(m[i][j]);
        if (names)
          names->push_back(block + "[" + std::to_string(i) + "][" + std::to_string(j) + "]");
      }
    }
  };
  emit("A", ss.A);
  emit("B", ss.B);
  emit("C", ss.C);
  emit("D", ss.D);
  emit("D1", ss.D1);
  emit("xi", ss.xi);
  emit("coupling", ss.coupling);
  emit("output", ss.output);
}

// The state space of derive_mechanical_state_space_in over `f`, the matrices flattened in the
// evaluator's output order: A, B, C, D, D1, xi, coupling, output (row-major), with their names.
template <class Field>
std::vector<typename Field::Value> state_space_entries(Field& f, bool without_inertance,
                                                       std::vector<std::string>* names) {
  std::array<std::array<typename Field::Value, 3>, 2> g;
  for (size_t X = 0; X < 2; ++X) {
    for (size_t k = 0; k < 3; ++k) {
      // Without inertance g2 is the literal 0: the mass matrix stays diagonal and folds away.
      g[X][k] = without_inertance && k == 2
                    ? f.zero()
                    : f.symbol(symbolic::mechanical_state_space_branch_inputs()[3 * X + k]);
    }
  }
  std::vector<typename Field::Value> out;
  flatten_state_space(symbolic::derive_mechanical_state_space_in(f, g), out, names);
  return out;
}

}  // namespace

EvaluatorFunction state_space_function(const std::string& name, bool without_inertance,
                                       const JacobianSpec& jacobian) {
  std::vector<std::string> input_names = symbolic::half_car_host_parameters();
  for (const auto& n : symbolic::mechanical_state_space_branch_inputs()) input_names.push_back(n);
  ProgramRing ring(input_names);
  std::vector<std::string> output_names;
  for (int v : state_space_entries(ring, without_inertance, &output_names)) {
    ring.builder().add_output(v);
  }
  EvaluatorFunction fn{name, std::move(ring.builder()).take(), input_names, output_names};
  if (jacobian.enabled()) {
    // A program of its own (the value evaluator stays exactly as without a Jacobian).
    const std::vector<int> columns = jacobian.columns(input_names, "state space " + name);
    std::vector<std::string> wrt;
    for (int j : columns) wrt.push_back(input_names[static_cast<size_t>(j)]);
    ProgramRing base(input_names);
    TangentRing tangent(base, wrt);
    for (const auto& v : state_space_entries(tangent, without_inertance, nullptr)) {
      for (int d : v.d) base.builder().add_output(d);
    }
    fn.jacobian = JacobianFunction{std::move(base.builder()).take(), columns};
  }
  return fn;
}

EvaluatorFunction full_car_state_space_function(const std::string& name, bool per_axle,
                                                bool without_inertance) {
  const auto layout =
      per_axle ? symbolic::per_axle_star_layout() : symbolic::cross_axle_star_layout();
  const std::vector<std::string> branch_inputs = symbolic::full_car_branch_inputs(layout.size());
  std::vector<std::string> input_names = symbolic::full_car_host_parameters();
  input_names.insert(input_names.end(), branch_inputs.begin(), branch_inputs.end());
  ProgramRing ring(input_names);
  std::vector<std::array<int, 3>> g(layout.size());
  for (size_t X = 0; X < layout.size(); ++X) {
    for (size_t k = 0; k < 3; ++k) {
      // Without inertance g2 is the literal 0: the mass matrix stays diagonal and folds away.
      g[X][k] = without_inertance && k == 2 ? ring.zero() : ring.symbol(branch_inputs[3 * X + k]);
    }
  }
  std::vector<int> outputs;
  std::vector<std::string> output_names;
  flatten_state_space(symbolic::derive_full_car_state_space_in(ring, layout, g), outputs,
                      &output_names);
  for (const int v : outputs) ring.builder().add_output(v);
  return {name, std::move(ring.builder()).take(), input_names, output_names};
}

BranchDerivation derive_branch(const SpNetwork& network) {
  count_symbolic_derivation();
  BranchDerivation d;
  d.symbols = std::make_shared<symbolic::SymbolTable>();
  d.input_names = network.element_names();
  d.input_names.push_back("C_A");
  (void)symbols_for(*d.symbols, d.input_names);
  d.g = symbolic::candidate_branch(symbolic::sp_impedance(network, *d.symbols), *d.symbols);
  return d;
}

EvaluatorFunction branch_function(const std::string& name, const BranchDerivation& d, int deg_p,
                                  int deg_q, const JacobianSpec& jacobian,
                                  const std::string& what) {
  if (d.g.P.degree() > deg_p || d.g.Q.degree() > deg_q) {
    throw InternalError(what + ": branch operator of degree " + std::to_string(d.g.P.degree()) +
                        "/" + std::to_string(d.g.Q.degree()) + " lowered for a host of " +
                        std::to_string(deg_p) + "/" + std::to_string(deg_q));
  }
  const auto inputs = symbols_for(*d.symbols, d.input_names);
  std::vector<GiNaC::ex> outputs;
  for (int k = 0; k <= deg_p; ++k) outputs.push_back(d.g.P.coefficient(k));
  for (int k = 0; k <= deg_q; ++k) outputs.push_back(d.g.Q.coefficient(k));
  EvaluatorFunction fn{name, lower(inputs, outputs, {.horner = true}), d.input_names,
                       branch_coefficient_names("", deg_p, deg_q)};
  if (jacobian.enabled()) {
    const std::vector<int> columns = jacobian.columns(d.input_names, what);
    fn.jacobian =
        JacobianFunction{lower_jacobian(inputs, outputs, columns, {.horner = true}), columns};
  }
  return fn;
}

EvaluatorFunction branch_function(const std::string& name, const SpNetwork& network, int deg_p,
                                  int deg_q, const JacobianSpec& jacobian) {
  const BranchDerivation d = derive_branch(network);
  if (d.g.P.degree() > deg_p || d.g.Q.degree() > deg_q) {
    throw ValueError("network " + network.to_string() + " has a branch operator of degree " +
                     std::to_string(d.g.P.degree()) + "/" + std::to_string(d.g.Q.degree()) +
                     "; the host provides at most " + std::to_string(deg_p) + "/" +
                     std::to_string(deg_q));
  }
  return branch_function(name, d, deg_p, deg_q, jacobian, "network " + network.to_string());
}

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

// generated/catalogue.cpp: the table the runtime reads to list and bind the checked-in models.
GeneratedFile catalogue_file(const GenerationSpec& spec) {
  const std::string hash = spec_hash(spec.text, kGeneratorVersion);
  std::string out;
  out += "// GENERATED FILE — DO NOT EDIT.\n";
  out += "// Spec: " + spec.path + "\n";
  out += std::string("// Generator: ") + kGeneratorVersion + "\n";
  out += "// Spec hash: " + hash + "\n";
  out += "// Regenerate: make regenerate\n\n";
  out += "#include \"generated/catalogue.h\"\n\n";
  out += "#include \"generated/" + spec.host_name + ".h\"\n";
  for (const auto& set : spec.candidate_sets) {
    out += "#include \"generated/branches_" + set.name + ".h\"\n";
  }
  out += "\nnamespace hisnet::generated {\n\n";
  out += "const HostEntry& host() noexcept {\n";
  out += "  static const HostEntry entry{" + quoted(spec.host_name) + ", &hisnet_" +
         spec.host_name + "_tf, &hisnet_" + spec.host_name + "_layout, " +
         std::to_string(spec.deg_p) + ", " + std::to_string(spec.deg_q) + ", " + quoted(hash) +
         "};\n";
  out += "  return entry;\n}\n\n";
  out += "const std::vector<BranchEntry>& branches() {\n";
  out += "  static const std::vector<BranchEntry> entries{\n";
  for (const auto& set : spec.candidate_sets) {
    for (const auto& cand : set.candidates) {
      const SpNetwork n = parse_sp_network(cand.expr, spec.path);
      std::string params;
      for (const auto& p : n.element_names()) params += quoted(p) + ", ";
      params += quoted("C_A");
      const std::string symbol = "&hisnet_branches_" + set.name + "_" + cand.id;
      out += "      {" + quoted(set.name) + ", " + quoted(cand.id) + ", " + quoted(n.to_string()) +
             ", {" + params + "}, " + symbol + ", " +
             (set.jacobian.enabled() ? symbol + "_jacobian" : std::string("nullptr")) + "},\n";
    }
  }
  out += "  };\n  return entries;\n}\n\n}  // namespace hisnet::generated\n";
  return {"generated/catalogue.cpp", out};
}

}  // namespace

std::vector<GeneratedFile> generate_all(const GenerationSpec& spec) {
  std::vector<GeneratedFile> files;
  EmitOptions opts;
  opts.spec_path = spec.path;
  opts.spec_text = spec.text;
  opts.regenerate_command = "make regenerate";
  // One symbol prefix per file, so that several generated libraries link (or load) together.
  opts.symbol_prefix = "hisnet_" + spec.host_name + "_";
  opts.cpp_namespace = "hisnet::generated::" + spec.host_name;
  const auto host = host_functions("tf", spec.deg_p, spec.deg_q);
  for (auto& f : emit_files("generated", spec.host_name, opts, host)) files.push_back(f);
  if (!spec.state_space_name.empty()) {
    opts.symbol_prefix = "hisnet_" + spec.state_space_name + "_";
    opts.cpp_namespace = "hisnet::generated::" + spec.state_space_name;
    for (auto& f : emit_files("generated", spec.state_space_name, opts,
                              {state_space_function("mechanical", false, spec.state_space_jacobian),
                               state_space_function("mechanical_without_inertance", true,
                                                    spec.state_space_jacobian)})) {
      files.push_back(f);
    }
  }
  if (!spec.full_car_state_space_name.empty()) {
    opts.symbol_prefix = "hisnet_" + spec.full_car_state_space_name + "_";
    opts.cpp_namespace = "hisnet::generated::" + spec.full_car_state_space_name;
    std::vector<EvaluatorFunction> fns;
    for (const bool per_axle : {false, true}) {
      const std::string layout = per_axle ? "per_axle" : "cross_axle";
      fns.push_back(full_car_state_space_function(layout, per_axle, false));
      fns.push_back(full_car_state_space_function(layout + "_without_inertance", per_axle, true));
    }
    for (auto& f : emit_files("generated", spec.full_car_state_space_name, opts, fns)) {
      files.push_back(f);
    }
  }
  for (const auto& set : spec.candidate_sets) {
    std::vector<EvaluatorFunction> fns;
    opts.symbol_prefix = "hisnet_branches_" + set.name + "_";
    opts.cpp_namespace = "hisnet::generated::branches_" + set.name;
    for (const auto& c : set.candidates) {
      fns.push_back(branch_function(c.id, parse_sp_network(c.expr, spec.path), spec.deg_p,
                                    spec.deg_q, set.jacobian));
    }
    for (auto& f : emit_files("generated", "branches_" + set.name, opts, fns)) files.push_back(f);
  }
  files.push_back(catalogue_file(spec));
  return files;
}

}  // namespace hisnet::codegen
