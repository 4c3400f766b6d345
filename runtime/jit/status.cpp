#include "runtime/jit/status.h"

namespace hisnet::runtime::jit {

std::string_view status_name(Status status) noexcept {
  switch (status) {
    case Status::Ok:
      return "ok";
    case Status::CompilerNotFound:
      return "compiler_not_found";
    case Status::CompileFailed:
      return "compile_failed";
    case Status::CompileTimedOut:
      return "compile_timed_out";
    case Status::LoadFailed:
      return "load_failed";
    case Status::SymbolNotFound:
      return "symbol_not_found";
    case Status::AbiMismatch:
      return "abi_mismatch";
    case Status::SpecHashMismatch:
      return "spec_hash_mismatch";
    case Status::IoError:
      return "io_error";
    case Status::InternalError:
      return "internal_error";
  }
  return "invalid";
}

}  // namespace hisnet::runtime::jit
