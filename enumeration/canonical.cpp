#include "enumeration/canonical.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace hisnet {

namespace {

// A network with names dropped and operands in shape order.
struct Shape {
  SpNetwork::Type type;
  ElementKind kind{};  // elements only
  int size = 1;
  std::vector<Shape> parts;
};

int compare(const Shape& a, const Shape& b) {
  const bool ea = a.type == SpNetwork::Type::Element, eb = b.type == SpNetwork::Type::Element;
  if (ea != eb) return ea ? -1 : 1;
  if (ea) {
    const int ka = kind_rank(a.kind), kb = kind_rank(b.kind);
    return ka == kb ? 0 : (ka < kb ? -1 : 1);
  }
  if (a.size != b.size) return a.size < b.size ? -1 : 1;
  if (a.type != b.type) return a.type == SpNetwork::Type::Series ? -1 : 1;
  if (a.parts.size() != b.parts.size()) return a.parts.size() > b.parts.size() ? -1 : 1;
  for (size_t i = 0; i < a.parts.size(); ++i) {
    const int c = compare(a.parts[i], b.parts[i]);
    if (c != 0) return c;
  }
  return 0;
}

Shape shape_of(const SpNetwork& n) {
  Shape s{n.type(), {}, n.size(), {}};
  if (n.is_element()) {
    s.kind = n.kind();
    return s;
  }
  for (const auto& p : n.parts()) s.parts.push_back(shape_of(p));
  std::stable_sort(s.parts.begin(), s.parts.end(),
                   [](const Shape& a, const Shape& b) { return compare(a, b) < 0; });
  return s;
}

void count_kinds(const Shape& s, std::array<int, 3>& counts) {
  if (s.type == SpNetwork::Type::Element) {
    ++counts[kind_rank(s.kind)];
    return;
  }
  for (const auto& p : s.parts) count_kinds(p, counts);
}

SpNetwork name_in_print_order(const Shape& s, const std::array<int, 3>& totals,
                              std::array<int, 3>& next) {
  if (s.type == SpNetwork::Type::Element) {
    const int k = kind_rank(s.kind);
    std::string name(1, kind_letter(s.kind));
    if (totals[k] > 1) name += std::to_string(++next[k]);
    return SpNetwork::element(std::move(name));
  }
  std::vector<SpNetwork> parts;
  parts.reserve(s.parts.size());
  for (const auto& p : s.parts) parts.push_back(name_in_print_order(p, totals, next));
  return s.type == SpNetwork::Type::Series ? SpNetwork::series(std::move(parts))
                                           : SpNetwork::parallel(std::move(parts));
}

}  // namespace

int compare_shapes(const SpNetwork& a, const SpNetwork& b) {
  return compare(shape_of(a), shape_of(b));
}

SpNetwork canonical_network(const SpNetwork& network) {
  const Shape s = shape_of(network);
  std::array<int, 3> totals{0, 0, 0}, next{0, 0, 0};
  count_kinds(s, totals);
  return name_in_print_order(s, totals, next);
}

}  // namespace hisnet
