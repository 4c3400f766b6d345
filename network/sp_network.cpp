#include "network/sp_network.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <set>

#include "network/errors.h"
#include "network/printable_text.h"

namespace hisnet {

SpNetwork SpNetwork::element(std::string name) {
  if (!is_valid_element_name(name)) {
    kind_of_element_name(name);  // throws the specific message for an unknown kind letter
    throw ValueError("invalid element name '" + name +
                     "'; expected R, I or C followed by letters, digits or '_'");
  }
  auto node = std::make_shared<Node>();
  node->type = Type::Element;
  node->kind = kind_of_element_name(name);
  node->name = std::move(name);
  return SpNetwork(std::move(node));
}

SpNetwork SpNetwork::series(std::vector<SpNetwork> parts) {
  return compose(Type::Series, std::move(parts));
}
SpNetwork SpNetwork::parallel(std::vector<SpNetwork> parts) {
  return compose(Type::Parallel, std::move(parts));
}

SpNetwork SpNetwork::compose(Type type, std::vector<SpNetwork> parts) {
  HISNET_DEMAND(type != Type::Element);
  if (parts.empty()) throw ValueError("a series or parallel composition needs operands");
  if (parts.size() == 1) return parts.front();
  std::vector<SpNetwork> flat;
  for (auto& p : parts) {
    if (p.type() == type) {
      for (const auto& q : p.parts()) flat.push_back(q);
    } else {
      flat.push_back(std::move(p));
    }
  }
  std::sort(flat.begin(), flat.end(),
            [](const SpNetwork& a, const SpNetwork& b) { return compare(a, b) < 0; });
  auto node = std::make_shared<Node>();
  node->type = type;
  node->size = 0;
  for (const auto& p : flat) node->size += p.size();
  node->parts = std::move(flat);
  return SpNetwork(std::move(node));
}

SpNetwork::Type SpNetwork::type() const { return node_->type; }
const std::string& SpNetwork::name() const {
  HISNET_DEMAND(is_element());
  return node_->name;
}
ElementKind SpNetwork::kind() const {
  HISNET_DEMAND(is_element());
  return node_->kind;
}
const std::vector<SpNetwork>& SpNetwork::parts() const { return node_->parts; }
int SpNetwork::size() const { return node_->size; }

std::vector<std::string> SpNetwork::element_names() const {
  std::vector<std::string> out;
  if (is_element()) {
    out.push_back(name());
    return out;
  }
  for (const auto& p : parts()) {
    auto sub = p.element_names();
    out.insert(out.end(), sub.begin(), sub.end());
  }
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
    const int ka = kind_rank(kind_of_element_name(a)), kb = kind_rank(kind_of_element_name(b));
    if (ka != kb) return ka < kb;
    return natural_less(a, b);
  });
  return out;
}

std::array<int, 3> SpNetwork::kind_counts() const {
  std::array<int, 3> counts{0, 0, 0};
  if (is_element()) {
    counts[kind_rank(kind())] = 1;
    return counts;
  }
  for (const auto& p : parts()) {
    const auto c = p.kind_counts();
    for (int i = 0; i < 3; ++i) counts[i] += c[i];
  }
  return counts;
}

std::string SpNetwork::to_string() const {
  if (is_element()) return name();
  const char* sep = type() == Type::Series ? " + " : " | ";
  std::string out;
  bool first = true;
  for (const auto& p : parts()) {
    if (!first) out += sep;
    first = false;
    if (p.is_element()) {
      out += p.to_string();
    } else {
      out += "(" + p.to_string() + ")";
    }
  }
  return out;
}

int SpNetwork::compare(const SpNetwork& a, const SpNetwork& b) {
  if (a.node_ == b.node_) return 0;
  const bool ea = a.is_element(), eb = b.is_element();
  if (ea != eb) return ea ? -1 : 1;  // elements before compounds
  if (ea) {
    const int ka = kind_rank(a.kind()), kb = kind_rank(b.kind());
    if (ka != kb) return ka < kb ? -1 : 1;
    if (a.name() == b.name()) return 0;
    return natural_less(a.name(), b.name()) ? -1 : 1;
  }
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  if (a.type() != b.type()) return a.type() == Type::Series ? -1 : 1;
  const auto& pa = a.parts();
  const auto& pb = b.parts();
  if (pa.size() != pb.size()) return pa.size() > pb.size() ? -1 : 1;  // flatter first
  for (size_t i = 0; i < pa.size(); ++i) {
    const int c = compare(pa[i], pb[i]);
    if (c != 0) return c;
  }
  return 0;
}

LimitedNetwork limit(const SpNetwork& network, std::string_view name, ValueLimit to) {
  using K = LimitedNetwork::Kind;
  bool found = false;
  // Recursive worker.
  std::function<LimitedNetwork(const SpNetwork&)> go = [&](const SpNetwork& n) -> LimitedNetwork {
    if (n.is_element()) {
      if (n.name() != name) return {K::Network, n};
      found = true;
      const bool zero = to == ValueLimit::Zero;
      const bool compliance = n.kind() == ElementKind::Compliance;
      // Z = R, I s vanish at 0; Z = 1/(C s) vanishes at C → ∞.
      const bool shorted = compliance ? !zero : zero;
      return {shorted ? K::Short : K::Open, std::nullopt};
    }
    const bool series = n.type() == SpNetwork::Type::Series;
    std::vector<SpNetwork> kept;
    for (const auto& p : n.parts()) {
      LimitedNetwork r = go(p);
      if (r.kind == K::Network) {
        kept.push_back(*r.network);
      } else if (series && r.kind == K::Open) {
        return {K::Open, std::nullopt};  // an open in series opens the chain
      } else if (!series && r.kind == K::Short) {
        return {K::Short, std::nullopt};  // a short in parallel shorts the group
      }
      // A short in series or an open in parallel just disappears.
    }
    if (kept.empty()) return {series ? K::Short : K::Open, std::nullopt};
    if (kept.size() == 1) return {K::Network, kept.front()};
    return {K::Network,
            series ? SpNetwork::series(std::move(kept)) : SpNetwork::parallel(std::move(kept))};
  };
  LimitedNetwork out = go(network);
  if (!found) {
    throw ValueError("element '" + std::string(name) + "' is not in network " +
                     network.to_string());
  }
  return out;
}

namespace {

class SpParser {
 public:
  SpParser(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

  SpNetwork parse() {
    skip_space();
    if (pos_ >= text_.size()) fail("empty network expression; expected e.g. 'R + (I | C)'");
    SpNetwork n = expression();
    skip_space();
    if (pos_ < text_.size()) {
      if (text_[pos_] == ')') fail("unmatched ')'");
      fail("unexpected '" + std::string(character_at(text_, pos_)) +
           "'; expected '+', '|' or end of input");
    }
    return n;
  }

 private:
  enum class OpTok { None, Series, Parallel };

  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError(source_, 1, static_cast<int>(pos_) + 1, what);
  }
  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }
  // Reads '+', '|', '||' or U+2016 '‖'; returns None (without consuming) otherwise.
  OpTok peek_operator(size_t* length) const {
    if (pos_ >= text_.size()) return OpTok::None;
    if (text_[pos_] == '+') {
      *length = 1;
      return OpTok::Series;
    }
    if (text_[pos_] == '|') {
      *length = (pos_ + 1 < text_.size() && text_[pos_ + 1] == '|') ? 2 : 1;
      return OpTok::Parallel;
    }
    if (text_.substr(pos_, 3) == "\xE2\x80\x96") {
      *length = 3;
      return OpTok::Parallel;
    }
    return OpTok::None;
  }

  SpNetwork expression() {
    std::vector<SpNetwork> parts;
    parts.push_back(term());
    OpTok level = OpTok::None;
    for (;;) {
      skip_space();
      size_t len = 0;
      const size_t at = pos_;
      const OpTok op = peek_operator(&len);
      if (op == OpTok::None) break;
      if (level != OpTok::None && op != level) {
        fail(
            "'+' and '|' mixed without parentheses is ambiguous; write e.g. 'R + (I | C)' or "
            "'(R + I) | C'");
      }
      level = op;
      pos_ = at + len;
      parts.push_back(term());
    }
    if (parts.size() == 1) return parts.front();
    return level == OpTok::Series ? SpNetwork::series(std::move(parts))
                                  : SpNetwork::parallel(std::move(parts));
  }

  SpNetwork term() {
    skip_space();
    if (pos_ >= text_.size()) fail("expression ends early; expected an element name or '('");
    const char c = text_[pos_];
    if (c == '(') {
      if (depth_ == kMaxSpNestingDepth) {
        fail("parentheses nested deeper than " + std::to_string(kMaxSpNestingDepth) +
             " levels; a network this deep is not supported");
      }
      ++pos_;
      ++depth_;
      SpNetwork inner = expression();
      --depth_;
      skip_space();
      if (pos_ >= text_.size() || text_[pos_] != ')') fail("missing ')'");
      ++pos_;
      return inner;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      const size_t start = pos_;
      while (pos_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) {
        ++pos_;
      }
      std::string name(text_.substr(start, pos_ - start));
      if (c != 'R' && c != 'I' && c != 'C') {
        pos_ = start;
        fail("unknown element kind '" + std::string(1, c) + "' in '" + name +
             "'; an element name starts with R (resistance), I (inertance) or C (compliance)");
      }
      if (!seen_.insert(name).second) {
        pos_ = start;
        fail("duplicate element name '" + name + "'; each element needs its own name (R1, R2)");
      }
      return SpNetwork::element(std::move(name));
    }
    fail("unexpected '" + std::string(character_at(text_, pos_)) +
         "'; expected an element name or '('");
  }

  std::string_view text_;
  std::string source_;
  size_t pos_ = 0;
  int depth_ = 0;  // open parentheses around the current position
  std::set<std::string> seen_;
};

}  // namespace

SpNetwork parse_sp_network(std::string_view text, const std::string& source) {
  if (text.size() > kMaxSpExpressionBytes) {
    throw ParseError(source, 1, 1,
                     "expression of " + std::to_string(text.size()) + " bytes is longer than the " +
                         std::to_string(kMaxSpExpressionBytes) + "-byte cap");
  }
  return SpParser(text, source).parse();
}

}  // namespace hisnet
