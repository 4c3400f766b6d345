#include "codegen/spec_hash.h"

#include <fmt/format.h>

namespace hisnet::codegen {

std::uint64_t fnv1a64(std::string_view bytes) noexcept {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string canonical_spec_text(std::string_view text) {
  std::string result;
  result.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r') {
      result += '\n';
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
    } else {
      result += text[i];
    }
  }
  return result;
}

std::string spec_hash(std::string_view spec_text, std::string_view generator_version) {
  std::string input = canonical_spec_text(spec_text);
  input += '\0';
  input.append(generator_version);
  return fmt::format("fnv1a64:{:016x}", fnv1a64(input));
}

}  // namespace hisnet::codegen
