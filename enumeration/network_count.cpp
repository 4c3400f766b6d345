#include "enumeration/network_count.h"

namespace hisnet::detail {

std::uint64_t add_counts(std::uint64_t a, std::uint64_t b) {
  std::uint64_t r = 0;
  return __builtin_add_overflow(a, b, &r) ? kSaturated : r;
}

std::uint64_t mul_counts(std::uint64_t a, std::uint64_t b) {
  std::uint64_t r = 0;
  return __builtin_mul_overflow(a, b, &r) ? kSaturated : r;
}

namespace {

// C(a + j - 1, j): multisets of j drawn from a kinds; saturating.
std::uint64_t multichoose(std::uint64_t a, int j) {
  if (a == kSaturated) return j == 0 ? 1 : kSaturated;
  std::uint64_t c = 1;
  for (int t = 1; t <= j; ++t) {
    // c * (a + t - 1) is divisible by t; divide first where possible to delay overflow.
    const std::uint64_t f = a + static_cast<std::uint64_t>(t) - 1;
    std::uint64_t prod = 0;
    if (__builtin_mul_overflow(c, f, &prod)) return kSaturated;
    c = prod / static_cast<std::uint64_t>(t);
  }
  return c;
}

}  // namespace

std::vector<std::uint64_t> sp_counts_per_multiset(const SpeciesSpace& space) {
  const std::uint32_t n_states = space.states();
  // poly[q]: coefficient of x^q in the product of the factors multiplied in so far.
  std::vector<std::uint64_t> poly(n_states, 0), total(n_states, 0), atoms(n_states, 0);
  poly[0] = 1;
  const int max_size = space.size(space.full());
  for (int s = 1; s <= max_size; ++s) {
    const auto level = space.of_size(s);
    // The factors of every smaller size are in: read off S(m) before adding size s.
    for (std::uint32_t m : level) {
      atoms[m] = s == 1 ? 1 : poly[m];
      total[m] = s == 1 ? 1 : mul_counts(2, poly[m]);
    }
    for (std::uint32_t p : level) {
      const std::uint64_t a = atoms[p];
      if (a == 0) continue;
      std::vector<std::uint64_t> coef(static_cast<size_t>(max_size) + 1, 0);
      for (int j = 1; j <= max_size; ++j) coef[j] = multichoose(a, j);
      // Multiply by (1 - x^p)^(-a) in place: q descending so q - j p is still old.
      for (std::uint32_t q = n_states; q-- > 0;) {
        if (!space.contains(q, p)) continue;
        std::uint64_t acc = poly[q];
        std::uint32_t r = q - p;
        for (int j = 1;; ++j) {
          if (poly[r] != 0) acc = add_counts(acc, mul_counts(coef[j], poly[r]));
          if (!space.contains(r, p)) break;
          r -= p;
        }
        poly[q] = acc;
      }
    }
  }
  return total;
}

}  // namespace hisnet::detail
