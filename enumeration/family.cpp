#include "enumeration/family.h"

#include <vector>

#include "enumeration/canonical.h"

namespace hisnet {

SpNetwork merge_same_kind_siblings(const SpNetwork& network) {
  if (network.is_element()) return network;
  std::vector<SpNetwork> parts;
  bool changed = false;
  for (const auto& p : network.parts()) {
    parts.push_back(merge_same_kind_siblings(p));
    changed = changed || parts.back() != p;
  }
  // Recompose first: a part that became the other type's element flattens into this level.
  const bool series = network.type() == SpNetwork::Type::Series;
  SpNetwork joined = !changed ? network
                     : series ? SpNetwork::series(parts)
                              : SpNetwork::parallel(parts);
  if (joined.is_element() || joined.type() != network.type()) return joined;
  std::vector<SpNetwork> kept;
  bool seen[3] = {false, false, false};
  for (const auto& p : joined.parts()) {
    if (p.is_element()) {
      // Operands are sorted, so the first element of a kind has the first name.
      const int k = kind_rank(p.kind());
      if (seen[k]) continue;
      seen[k] = true;
    }
    kept.push_back(p);
  }
  if (kept.size() == joined.parts().size()) return joined;
  if (kept.size() == 1) return kept.front();
  return series ? SpNetwork::series(std::move(kept)) : SpNetwork::parallel(std::move(kept));
}

namespace {

// The parallel pair A | (B + X) of rule 3: element A, and a two-element series B + X with B of
// A's kind and X of another kind. Returns the index of the series part in n.parts(), or -1.
int foster_cauer_pair(const SpNetwork& n, std::size_t a) {
  const SpNetwork& A = n.parts()[a];
  if (!A.is_element()) return -1;
  for (std::size_t i = 0; i < n.parts().size(); ++i) {
    const SpNetwork& S = n.parts()[i];
    if (S.is_element() || S.type() != SpNetwork::Type::Series || S.parts().size() != 2) continue;
    const SpNetwork &p = S.parts()[0], &q = S.parts()[1];
    if (!p.is_element() || !q.is_element()) continue;
    if ((p.kind() == A.kind()) != (q.kind() == A.kind())) return static_cast<int>(i);
  }
  return -1;
}

bool has_foster_cauer_parallel(const SpNetwork& n) {
  if (n.is_element()) return false;
  if (n.type() == SpNetwork::Type::Parallel) {
    for (std::size_t a = 0; a < n.parts().size(); ++a) {
      if (foster_cauer_pair(n, a) >= 0) return true;
    }
  }
  for (const auto& p : n.parts()) {
    if (has_foster_cauer_parallel(p)) return true;
  }
  return false;
}

// Rule 3 once, bottom-up: every A | (B + X) becomes A + (B | X).
SpNetwork series_orientation(const SpNetwork& n) {
  if (n.is_element()) return n;
  std::vector<SpNetwork> parts;
  for (const auto& p : n.parts()) parts.push_back(series_orientation(p));
  SpNetwork joined =
      n.type() == SpNetwork::Type::Series ? SpNetwork::series(parts) : SpNetwork::parallel(parts);
  if (joined.is_element() || joined.type() != SpNetwork::Type::Parallel) return joined;
  for (std::size_t a = 0; a < joined.parts().size(); ++a) {
    const int i = foster_cauer_pair(joined, a);
    if (i < 0) continue;
    const SpNetwork& S = joined.parts()[static_cast<std::size_t>(i)];
    const SpNetwork& A = joined.parts()[a];
    const bool p_is_b = S.parts()[0].kind() == A.kind();
    const SpNetwork& B = S.parts()[p_is_b ? 0 : 1];
    const SpNetwork& X = S.parts()[p_is_b ? 1 : 0];
    std::vector<SpNetwork> rest;
    for (std::size_t k = 0; k < joined.parts().size(); ++k) {
      if (k != a && k != static_cast<std::size_t>(i)) rest.push_back(joined.parts()[k]);
    }
    rest.push_back(SpNetwork::series({A, SpNetwork::parallel({B, X})}));
    return rest.size() == 1 ? rest.front() : SpNetwork::parallel(std::move(rest));
  }
  return joined;
}

bool has_same_kind_siblings(const SpNetwork& n) {
  if (n.is_element()) return false;
  bool seen[3] = {false, false, false};
  for (const auto& p : n.parts()) {
    if (p.is_element()) {
      const int k = kind_rank(p.kind());
      if (seen[k]) return true;
      seen[k] = true;
    } else if (has_same_kind_siblings(p)) {
      return true;
    }
  }
  return false;
}

}  // namespace

bool is_irreducible(const SpNetwork& candidate, FamilyContext context) {
  if (has_same_kind_siblings(candidate) || has_foster_cauer_parallel(candidate)) return false;
  if (context == FamilyContext::SeriesCompliance) {
    if (candidate.is_element()) return candidate.kind() != ElementKind::Compliance;
    if (candidate.type() == SpNetwork::Type::Series) {
      for (const auto& p : candidate.parts()) {
        if (p.is_element() && p.kind() == ElementKind::Compliance) return false;
      }
    }
  }
  return true;
}

SpNetwork foster_cauer_normal_form(const SpNetwork& network) {
  SpNetwork n = merge_same_kind_siblings(network);
  for (int round = 0; round <= network.size(); ++round) {  // each round removes a pair
    if (!has_foster_cauer_parallel(n)) break;
    n = merge_same_kind_siblings(series_orientation(n));
  }
  return n;
}

FamilyKey family_key(const SpNetwork& candidate, FamilyContext context) {
  SpNetwork reduced = foster_cauer_normal_form(candidate);
  if (context == FamilyContext::SeriesCompliance) {
    if (reduced.is_element()) {
      if (reduced.kind() == ElementKind::Compliance) return FamilyKey{std::nullopt};
    } else if (reduced.type() == SpNetwork::Type::Series) {
      std::vector<SpNetwork> kept;
      for (const auto& p : reduced.parts()) {
        if (!(p.is_element() && p.kind() == ElementKind::Compliance)) kept.push_back(p);
      }
      // Rule 1 left at most one compliance among at least two operands: kept is not empty.
      reduced = kept.size() == 1 ? kept.front() : SpNetwork::series(std::move(kept));
    }
  }
  return FamilyKey{canonical_network(reduced)};
}

const char* to_string(FamilyContext context) {
  switch (context) {
    case FamilyContext::Standalone:
      return "standalone";
    case FamilyContext::SeriesCompliance:
      return "series-compliance";
  }
  return "?";
}

}  // namespace hisnet
