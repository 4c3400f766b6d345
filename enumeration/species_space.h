#pragma once
/// \file
/// Internal: the "species" of interchangeable elements and the lattice of their sub-multisets.
///
/// Unlabelled enumeration has one species per kind present (R, I, C); `--labelled` has one
/// species per element (R1, R2, I, C, ...), so every element is distinct. Species are ordered
/// by kind (R < I < C), then index. A multiset of species is a mixed-radix integer whose most
/// significant digit is species 0, so a larger index means "more of the earlier species".

#include <cstdint>
#include <string>
#include <vector>

#include "enumeration/complexity.h"
#include "network/element.h"

namespace hisnet::detail {

struct Species {
  ElementKind kind{};
  int index = 0;     ///< 1-based within its kind (labelled only; 0 when unlabelled)
  std::string name;  ///< labelled element name (R1, R, ...); empty when unlabelled
  int count = 0;     ///< how many of this species the complexity holds
};

class SpeciesSpace {
 public:
  /// Throws ValueError when the lattice would exceed kMaxStates sub-multisets.
  SpeciesSpace(const Complexity& complexity, bool labelled);

  static constexpr std::uint32_t kMaxStates = 8192;

  bool labelled() const { return labelled_; }
  int species_count() const { return static_cast<int>(species_.size()); }
  const Species& species(int s) const { return species_[s]; }
  /// The species of element kind `kind` with 1-based index `index` (labelled), or of `kind`.
  int species_of(ElementKind kind, int index) const;

  std::uint32_t states() const { return states_; }
  std::uint32_t full() const { return states_ - 1; }
  int digit(std::uint32_t m, int s) const { return digits_[m * species_.size() + s]; }
  int size(std::uint32_t m) const { return sizes_[m]; }
  /// True when `small` ⊆ `big`; then `big - small` is the difference multiset.
  bool contains(std::uint32_t big, std::uint32_t small) const;
  /// The multiset holding one element of species s.
  std::uint32_t unit(int s) const { return strides_[s]; }
  /// Sub-multisets with `n` elements in content order: sorted species lists compared
  /// lexicographically (R < I < C), i.e. descending index.
  std::vector<std::uint32_t> of_size(int n) const;
  /// Element counts per kind {R, I, C} of a multiset.
  Complexity content(std::uint32_t m) const;

 private:
  bool labelled_;
  std::vector<Species> species_;
  std::vector<std::uint32_t> strides_;
  std::uint32_t states_ = 1;
  std::vector<std::uint16_t> digits_;
  std::vector<int> sizes_;
};

}  // namespace hisnet::detail
