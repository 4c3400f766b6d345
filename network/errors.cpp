#include "network/errors.h"

namespace hisnet {

ParseError::ParseError(std::string source, int line, int column, const std::string& what)
    : UserError(source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what),
      source_(std::move(source)),
      line_(line),
      column_(column) {}

}  // namespace hisnet
