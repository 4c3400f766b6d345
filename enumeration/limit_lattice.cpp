#include "enumeration/limit_lattice.h"

#include <algorithm>

#include "enumeration/canonical.h"

namespace hisnet {

namespace {

// The network with every operand list in shape order (canonical.h), names kept: two networks
// of one shape then list their elements in corresponding order.
struct Ordered {
  const SpNetwork* net;
  std::vector<Ordered> parts;
};

Ordered ordered(const SpNetwork& n) {
  Ordered o{&n, {}};
  for (const auto& p : n.parts()) o.parts.push_back(ordered(p));
  std::stable_sort(o.parts.begin(), o.parts.end(), [](const Ordered& a, const Ordered& b) {
    return compare_shapes(*a.net, *b.net) < 0;
  });
  return o;
}

void element_order(const Ordered& o, std::vector<std::string>& out) {
  if (o.net->is_element()) {
    out.push_back(o.net->name());
    return;
  }
  for (const auto& p : o.parts) element_order(p, out);
}

}  // namespace

std::optional<std::map<std::string, std::string>> shape_isomorphism(const SpNetwork& a,
                                                                    const SpNetwork& b) {
  if (compare_shapes(a, b) != 0) return std::nullopt;
  std::vector<std::string> na, nb;
  element_order(ordered(a), na);
  element_order(ordered(b), nb);
  std::map<std::string, std::string> out;
  for (std::size_t i = 0; i < na.size(); ++i) out[na[i]] = nb[i];
  return out;
}

std::vector<std::vector<LimitEdge>> limit_lattice(const std::vector<SpNetwork>& networks) {
  std::vector<std::vector<LimitEdge>> out(networks.size());
  for (std::size_t i = 0; i < networks.size(); ++i) {
    for (const auto& e : networks[i].element_names()) {
      for (const ValueLimit to : {ValueLimit::Zero, ValueLimit::Infinity}) {
        const LimitedNetwork l = limit(networks[i], e, to);
        if (l.kind != LimitedNetwork::Kind::Network) continue;
        for (std::size_t j = 0; j < networks.size(); ++j) {
          if (j == i || networks[j].size() >= networks[i].size()) continue;
          auto names = shape_isomorphism(*l.network, networks[j]);
          if (!names) continue;
          out[i].push_back({j, e, to, std::move(*names)});
          break;
        }
      }
    }
  }
  return out;
}

}  // namespace hisnet
