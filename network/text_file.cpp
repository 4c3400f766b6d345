#include "network/text_file.h"

#include <fstream>

#include "network/errors.h"

namespace hisnet {

std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError("cannot read " + what + " file '" + path + "'");
  std::string text;
  char block[65536];
  while (in) {
    in.read(block, sizeof block);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (text.size() + got > max_bytes) {
      throw UserError(what + " file '" + path + "' is larger than the " +
                      std::to_string(max_bytes) +
                      "-byte cap on input files; is it the right file?");
    }
    text.append(block, got);
  }
  if (in.bad()) throw UserError("cannot read " + what + " file '" + path + "'");
  return text;
}

}  // namespace hisnet
