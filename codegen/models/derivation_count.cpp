#include "codegen/models/derivation_count.h"

#include <atomic>

namespace hisnet::codegen {

namespace {
std::atomic<std::uint64_t> derivations{0};
}  // namespace

std::uint64_t symbolic_derivations() noexcept { return derivations.load(); }

void count_symbolic_derivation() noexcept { derivations.fetch_add(1); }

}  // namespace hisnet::codegen
