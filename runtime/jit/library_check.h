#pragma once
/// \file
/// The check a cached library passes before it is dlopen'ed: the SHA-256 of its bytes, recorded
/// in <library>.sha256 when it was built (compile_and_load), read through one descriptor that
/// the loader then dlopens (/proc/self/fd/N), so what is loaded is what was hashed.

#include <string>

#include "runtime/jit/compiled_library.h"

namespace hisnet::runtime::jit {

/// Where the SHA-256 of info.library_path is recorded: "<library_path>.sha256".
std::string hash_path(const LoadInfo& info);

/// An open descriptor (O_RDONLY|O_NOFOLLOW|O_CLOEXEC) of info.library_path when it is a regular
/// file owned by this user whose SHA-256 is the recorded one; else -1, and `why` says which
/// (no recorded hash, a different hash: torn, truncated, altered or foreign). Nothing of the
/// library is trusted before this check; the caller closes the descriptor.
int verify_library(const LoadInfo& info, std::string& why);

}  // namespace hisnet::runtime::jit
