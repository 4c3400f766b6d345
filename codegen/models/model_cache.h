#pragma once
/// \file
/// The on-disk index of compiled models by structure: for a structure key (a network's or
/// netlist's runtime::structure_key, or a host's degrees) the emitted evaluator source and what
/// loading it needs. Consulted before any GiNaC work, so a model compiled once (in any process)
/// is later a file read plus runtime/jit's content-hash cache hit: no derivation, no compiler.
///
/// Records live beside the libraries, <jit cache>/models/<sha256>.json, the hash over the
/// generator version, the ABI version and the key; a generator change bumps kGeneratorVersion
/// (codegen/version.h) and so misses every old record. Unreadable or stale records are misses,
/// and so is every record when the models folder is not private (owned by this user, writable
/// by no one else; it is created 0700). Records are written atomically (support/safe_file.h).

#include <optional>
#include <string>
#include <vector>

#include "runtime/jit/compiled_library.h"

namespace hisnet::codegen {

struct CachedEvaluator {
  std::string source;         ///< the emitted translation unit (not stored in the record itself)
  std::string symbol_prefix;  ///< of the library's symbols
  std::vector<std::string> inputs;  ///< branch: the model's parameters; host: empty
  int deg_p = 0, deg_q = 0;         ///< branch: of the host it is lowered for; host: its own
  bool has_jacobian = false;        ///< branch: <prefix>branch_jacobian is exported
};

/// The record for `key` in the cache of `jit` (JitOptions::cache_dir or default_cache_dir()), or
/// std::nullopt. Never throws: a damaged record is a miss.
std::optional<CachedEvaluator> find_cached_evaluator(const runtime::jit::JitOptions& jit,
                                                     const std::string& key);

/// Records `evaluator` for `key`, its source being the one `library` was built from
/// (LoadInfo::source_path). Best effort: a cache that cannot be written only costs a later
/// derivation.
void record_cached_evaluator(const runtime::jit::JitOptions& jit, const std::string& key,
                             const CachedEvaluator& evaluator,
                             const runtime::jit::CompiledLibrary& library);

}  // namespace hisnet::codegen
