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
  if (has_same_kind_siblings(candidate)) return false;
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

FamilyKey family_key(const SpNetwork& candidate, FamilyContext context) {
  SpNetwork reduced = merge_same_kind_siblings(candidate);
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
