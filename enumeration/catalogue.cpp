#include "enumeration/catalogue.h"

#include <unordered_map>

#include "enumeration/network_count.h"
#include "enumeration/shape_generator.h"
#include "enumeration/species_space.h"

namespace hisnet {

using detail::PooledShape;
using detail::Root;
using detail::ShapeGenerator;
using detail::SpeciesSpace;

const char* to_string(EnumerationMode mode) {
  return mode == EnumerationMode::UpTo ? "up-to" : "exact";
}

std::string network_id(std::uint64_t index) { return "N" + std::to_string(index); }

OutputLimitError::OutputLimitError(std::uint64_t count, std::uint64_t limit,
                                   const std::string& what)
    : ValueError(what + " has " +
                 (count == kCountSaturated
                      ? std::string("more than 1.8e19 networks, more than the output limit of ") +
                            std::to_string(limit) +
                            "; no limit lists them all in a lifetime: ask for "
                            "fewer elements"
                      : std::to_string(count) + " networks, more than the output limit of " +
                            std::to_string(limit) + "; raise the limit (--limit " +
                            std::to_string(count) +
                            ", or --limit 0 for none; EnumerationOptions::limit in the API) or ask "
                            "for fewer elements")),
      count_(count),
      limit_(limit) {}

void check_output_limit(std::uint64_t count, std::uint64_t limit, const std::string& what) {
  if (limit != 0 && count > limit) throw OutputLimitError(count, limit, what);
}

std::uint64_t count_networks(const Complexity& content, EnumerationMode mode, bool labelled) {
  const SpeciesSpace space(content, labelled);
  const auto counts = detail::sp_counts_per_multiset(space);
  if (mode == EnumerationMode::Exact) return counts[space.full()];
  std::uint64_t total = 0;
  for (std::uint32_t m = 1; m < space.states(); ++m) total = detail::add_counts(total, counts[m]);
  return total;
}

namespace {

// Turns pooled shapes into named SpNetworks (catalogue naming, catalogue.h).
class Namer {
 public:
  Namer(const SpeciesSpace& space, const ShapeGenerator& gen) : space_(space), gen_(gen) {
    for (int s = 0; s < space.species_count(); ++s) {
      const auto& sp = space.species(s);
      std::vector<SpNetwork> names;
      if (space.labelled()) {
        names.push_back(SpNetwork::element(sp.name));
      } else {
        const std::string letter(1, kind_letter(sp.kind));
        names.push_back(SpNetwork::element(letter));
        for (int i = 1; i <= sp.count; ++i)
          names.push_back(SpNetwork::element(letter + std::to_string(i)));
      }
      cache_.push_back(std::move(names));
    }
    next_.assign(cache_.size(), 0);
  }

  SpNetwork network(Root root, const std::vector<std::uint32_t>& children, std::uint32_t m) {
    m_ = m;
    std::fill(next_.begin(), next_.end(), 0);
    return compose(root, children.data(), children.size());
  }
  SpNetwork network(std::uint32_t rank) {
    const PooledShape& s = gen_.shape(rank);
    m_ = s.multiset;
    std::fill(next_.begin(), next_.end(), 0);
    return build(rank);
  }

 private:
  SpNetwork compose(Root root, const std::uint32_t* children, size_t count) {
    std::vector<SpNetwork> parts;
    parts.reserve(count);
    for (size_t i = 0; i < count; ++i) parts.push_back(build(children[i]));
    return root == Root::Series ? SpNetwork::series(std::move(parts))
                                : SpNetwork::parallel(std::move(parts));
  }
  SpNetwork build(std::uint32_t rank) {
    const PooledShape& s = gen_.shape(rank);
    if (s.root == Root::Element) {
      const auto& names = cache_[s.species];
      if (space_.labelled() || space_.digit(m_, s.species) == 1) return names[0];
      return names[++next_[s.species]];
    }
    return compose(s.root, gen_.children(rank), s.child_count);
  }

  const SpeciesSpace& space_;
  const ShapeGenerator& gen_;
  std::vector<std::vector<SpNetwork>> cache_;
  std::vector<int> next_;
  std::uint32_t m_ = 0;
};

// The id of a family's simplest member. Unlabelled: the key is itself a catalogue network and
// is found in the pool by its shape. Labelled: the first network seen with the key (ids ascend).
class FamilyResolver {
 public:
  FamilyResolver(const SpeciesSpace& space, const ShapeGenerator& gen, FamilyContext context)
      : space_(space), gen_(gen), context_(context) {
    for (int s = 0; s < space.species_count(); ++s) {
      const ElementKind k = space.species(s).kind;
      if (k == ElementKind::Resistance && !resistance_) resistance_ = s;
      if (k == ElementKind::Compliance && !compliance_) compliance_ = s;
    }
  }

  void resolve(EnumeratedNetwork& out) {
    out.family_by_limit = false;
    const FamilyKey key = family_key(out.network, context_);
    // Every key's first (lowest-id) network: the representative when rule 3 (a Foster/Cauer
    // pair) relates networks of one size, whose normal form need not come first in id order.
    const auto [first, inserted] = first_.emplace(key.text(), out.index);
    if (!space_.labelled() && is_irreducible(out.network, context_)) {
      // Its own normal form; an earlier network may share it through rule 3.
      out.family_id = inserted ? out.id : network_id(first->second);
      return;
    }
    if (!key.network) {
      // A short: the R → 0 limit of R, or else the lone compliance (element ids are 1-based
      // species positions).
      out.family_by_limit = resistance_.has_value();
      const int s = resistance_ ? *resistance_ : *compliance_;
      out.family_id = network_id(static_cast<std::uint64_t>(s) + 1);
      return;
    }
    if (space_.labelled() || key.network->size() == out.network.size() || !inserted) {
      out.family_id = network_id(first->second);
      return;
    }
    // A smaller key not listed before (an exact-content listing): the id of its shape.
    const std::uint32_t rank = rank_of(*key.network);
    out.family_id = network_id(gen_.shape(rank).id);
  }

 private:
  std::uint32_t rank_of(const SpNetwork& n) const {
    if (n.is_element()) return gen_.element_rank(space_.species_of(n.kind(), 0));
    std::vector<std::uint32_t> children;
    for (const auto& p : n.parts()) children.push_back(rank_of(p));
    std::sort(children.begin(), children.end());
    const auto r =
        gen_.find(n.type() == SpNetwork::Type::Series ? Root::Series : Root::Parallel, children);
    HISNET_DEMAND(r.has_value());
    return *r;
  }

  const SpeciesSpace& space_;
  const ShapeGenerator& gen_;
  FamilyContext context_;
  std::optional<int> resistance_, compliance_;
  std::unordered_map<std::string, std::uint64_t> first_;
};

}  // namespace

void enumerate_networks(const Complexity& content, const EnumerationOptions& options,
                        const std::function<void(const EnumeratedNetwork&)>& sink) {
  const std::uint64_t count = count_networks(content, options.mode, options.labelled);
  check_output_limit(count, options.limit,
                     std::string("the ") + to_string(options.mode) + " catalogue of " +
                         content.to_string() + (options.labelled ? " (labelled)" : ""));
  const SpeciesSpace space(content, options.labelled);
  ShapeGenerator gen(space);
  Namer namer(space, gen);
  std::optional<FamilyResolver> families;
  if (options.families) families.emplace(space, gen, *options.families);
  const bool up_to = options.mode == EnumerationMode::UpTo;
  // Labelled families need every network seen in id order, emitted or not.
  const bool see_all = up_to || (families && space.labelled());
  const int n = space.size(space.full());

  auto deliver = [&](EnumeratedNetwork&& e, bool emit) {
    if (families) families->resolve(e);
    if (emit) sink(e);
  };

  gen.add_elements(1);
  std::uint64_t id = 0;
  for (int s = 0; s < space.species_count(); ++s) {
    ++id;
    const std::uint32_t m = space.unit(s);
    const bool emit = up_to || m == space.full();
    if (!emit && !see_all) continue;
    deliver({id, network_id(id), namer.network(static_cast<std::uint32_t>(s)), space.content(m), "",
             false},
            emit);
  }
  for (int size = 2; size <= n; ++size) {
    for (std::uint32_t m : space.of_size(size)) {
      const bool emit = up_to || m == space.full();
      const Complexity c = space.content(m);
      gen.for_each_in_bucket(m, [&](Root root, const std::vector<std::uint32_t>& children) {
        ++id;
        if (size < n) gen.stage(root, m, children, id);
        if (!emit && !see_all) return;
        deliver({id, network_id(id), namer.network(root, children, m), c, "", false}, emit);
      });
    }
    if (size < n) gen.commit();
  }
  HISNET_DEMAND(id == count_networks(content, EnumerationMode::UpTo, options.labelled));
}

std::vector<EnumeratedNetwork> list_networks(const Complexity& content,
                                             const EnumerationOptions& options) {
  std::vector<EnumeratedNetwork> out;
  enumerate_networks(content, options, [&](const EnumeratedNetwork& e) { out.push_back(e); });
  return out;
}

}  // namespace hisnet
