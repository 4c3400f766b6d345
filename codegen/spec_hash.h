#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace hisnet::codegen {

/// 64-bit FNV-1a of `bytes` (offset basis 0xcbf29ce484222325, prime 0x100000001b3). A staleness
/// check, not a security measure. Never change it silently: generated files record its output.
std::uint64_t fnv1a64(std::string_view bytes) noexcept;

/// `text` with every CR LF and lone CR turned into LF, so a spec checked out with Windows line
/// endings hashes like the original.
std::string canonical_spec_text(std::string_view text);

/// Content hash recorded in generated files: "fnv1a64:" followed by 16 lower-case hex digits of
/// fnv1a64(canonical_spec_text(spec_text) + '\0' + generator_version). Changing either the spec
/// or the generator version changes the hash, so the up-to-date check catches both.
std::string spec_hash(std::string_view spec_text, std::string_view generator_version);

}  // namespace hisnet::codegen
