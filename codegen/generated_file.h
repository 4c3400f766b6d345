#pragma once

#include <string>

namespace hisnet::codegen {

/// One output file of the generator: `path` is relative to the repository (or output) root,
/// `contents` is the complete text (LF line endings, one final newline).
struct GeneratedFile {
  std::string path;
  std::string contents;

  friend bool operator==(const GeneratedFile&, const GeneratedFile&) = default;
};

}  // namespace hisnet::codegen
