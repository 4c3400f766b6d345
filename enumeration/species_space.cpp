#include "enumeration/species_space.h"

#include "network/errors.h"

namespace hisnet::detail {

SpeciesSpace::SpeciesSpace(const Complexity& complexity, bool labelled) : labelled_(labelled) {
  for (ElementKind kind :
       {ElementKind::Resistance, ElementKind::Inertance, ElementKind::Compliance}) {
    const int n = complexity.count(kind);
    if (n < 0) throw ValueError("negative element count in " + complexity.to_string());
    if (n == 0) continue;
    if (!labelled) {
      species_.push_back({kind, 0, "", n});
      continue;
    }
    for (int i = 1; i <= n; ++i) {
      const std::string name =
          std::string(1, kind_letter(kind)) + (n == 1 ? "" : std::to_string(i));
      species_.push_back({kind, n == 1 ? 0 : i, name, 1});
    }
  }
  if (species_.empty()) throw ValueError("the element content is empty; give e.g. R=1");
  // Strides: species 0 most significant.
  strides_.assign(species_.size(), 1);
  std::uint64_t states = 1;
  for (size_t k = species_.size(); k-- > 0;) {
    strides_[k] = static_cast<std::uint32_t>(states);
    states *= static_cast<std::uint64_t>(species_[k].count + 1);
    if (states > kMaxStates) {
      throw ValueError("element content " + complexity.to_string() +
                       (labelled ? " (labelled)" : "") + " is too large: more than " +
                       std::to_string(kMaxStates) + " sub-multisets; use fewer elements");
    }
  }
  states_ = static_cast<std::uint32_t>(states);
  const size_t ns = species_.size();
  digits_.assign(states_ * ns, 0);
  sizes_.assign(states_, 0);
  for (std::uint32_t m = 0; m < states_; ++m) {
    std::uint32_t rest = m;
    for (size_t k = 0; k < ns; ++k) {
      const std::uint32_t d = rest / strides_[k];
      rest %= strides_[k];
      digits_[m * ns + k] = static_cast<std::uint16_t>(d);
      sizes_[m] += static_cast<int>(d);
    }
  }
}

int SpeciesSpace::species_of(ElementKind kind, int index) const {
  for (int s = 0; s < species_count(); ++s) {
    if (species_[s].kind != kind) continue;
    if (!labelled_ || species_[s].index == index) return s;
  }
  throw InternalError("no species for kind " + std::string(1, kind_letter(kind)) + " index " +
                      std::to_string(index) + " (this is a bug in hisnet)");
}

bool SpeciesSpace::contains(std::uint32_t big, std::uint32_t small) const {
  if (small > big) return false;
  const size_t ns = species_.size();
  const std::uint16_t* a = &digits_[big * ns];
  const std::uint16_t* b = &digits_[small * ns];
  for (size_t k = 0; k < ns; ++k) {
    if (b[k] > a[k]) return false;
  }
  return true;
}

std::vector<std::uint32_t> SpeciesSpace::of_size(int n) const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t m = states_; m-- > 0;) {
    if (sizes_[m] == n) out.push_back(m);
  }
  return out;
}

Complexity SpeciesSpace::content(std::uint32_t m) const {
  Complexity c;
  for (int s = 0; s < species_count(); ++s) {
    const int d = digit(m, s);
    switch (species_[s].kind) {
      case ElementKind::Resistance:
        c.R += d;
        break;
      case ElementKind::Inertance:
        c.I += d;
        break;
      case ElementKind::Compliance:
        c.C += d;
        break;
    }
  }
  return c;
}

}  // namespace hisnet::detail
