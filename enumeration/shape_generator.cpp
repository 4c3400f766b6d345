#include "enumeration/shape_generator.h"

#include "network/errors.h"

namespace hisnet::detail {

void ShapeGenerator::make_candidate(std::uint32_t rank) {
  const PooledShape& s = pool_[rank];
  for (int t = 0; t < 2; ++t) {
    const Root excluded = t == 0 ? Root::Series : Root::Parallel;
    if (s.root == excluded) continue;
    candidates_[t].push_back(rank);
    by_multiset_[t][s.multiset].push_back(rank);
  }
}

void ShapeGenerator::add_elements(std::uint64_t first_id) {
  HISNET_DEMAND(pool_.empty());
  for (int s = 0; s < space_.species_count(); ++s) {
    PooledShape e;
    e.root = Root::Element;
    e.species = static_cast<std::uint16_t>(s);
    e.size = 1;
    e.multiset = space_.unit(s);
    e.id = first_id + static_cast<std::uint64_t>(s);
    pool_.push_back(e);
    make_candidate(static_cast<std::uint32_t>(s));
  }
}

void ShapeGenerator::stage(Root root, std::uint32_t m, const std::vector<std::uint32_t>& children,
                           std::uint64_t id) {
  staged_.push_back({root, m, static_cast<std::uint32_t>(staged_children_.size()),
                     static_cast<std::uint32_t>(children.size()), id});
  staged_children_.insert(staged_children_.end(), children.begin(), children.end());
}

void ShapeGenerator::commit() {
  // Shape order within one size: series first, more operands first, operands by rank.
  std::sort(staged_.begin(), staged_.end(), [this](const Staged& a, const Staged& b) {
    if (a.root != b.root) return a.root == Root::Series;
    if (a.count != b.count) return a.count > b.count;
    return std::lexicographical_compare(
        staged_children_.begin() + a.first, staged_children_.begin() + a.first + a.count,
        staged_children_.begin() + b.first, staged_children_.begin() + b.first + b.count);
  });
  for (const Staged& st : staged_) {
    PooledShape s;
    s.root = st.root;
    s.size = static_cast<std::uint16_t>(space_.size(st.multiset));
    s.multiset = st.multiset;
    s.first_child = static_cast<std::uint32_t>(child_ranks_.size());
    s.child_count = st.count;
    s.id = st.id;
    child_ranks_.insert(child_ranks_.end(), staged_children_.begin() + st.first,
                        staged_children_.begin() + st.first + st.count);
    pool_.push_back(s);
    make_candidate(static_cast<std::uint32_t>(pool_.size() - 1));
  }
  staged_.clear();
  staged_children_.clear();
}

std::optional<std::uint32_t> ShapeGenerator::find(
    Root root, const std::vector<std::uint32_t>& children) const {
  HISNET_DEMAND(root != Root::Element && children.size() >= 2);
  int size = 0;
  for (std::uint32_t c : children) size += pool_[c].size;
  // Pool order: size, then series first, then more operands first, then operand ranks.
  auto less = [&](const PooledShape& s) {
    if (s.size != size) return s.size < size;
    if (s.root == Root::Element) return true;
    if (s.root != root) return s.root == Root::Series;
    if (s.child_count != children.size()) return s.child_count > children.size();
    const std::uint32_t* c = child_ranks_.data() + s.first_child;
    return std::lexicographical_compare(c, c + s.child_count, children.begin(), children.end());
  };
  std::uint32_t lo = 0, hi = pool_size();
  while (lo < hi) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    if (less(pool_[mid])) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  if (lo == pool_size()) return std::nullopt;
  const PooledShape& s = pool_[lo];
  if (s.root != root || s.size != size || s.child_count != children.size() ||
      !std::equal(children.begin(), children.end(), child_ranks_.data() + s.first_child)) {
    return std::nullopt;
  }
  return lo;
}

}  // namespace hisnet::detail
