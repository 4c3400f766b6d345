#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/jit/status.h"

namespace hisnet::runtime::jit {

/// ABI version of generated evaluators this loader understands; equal to
/// codegen::kAbiVersion (checked by a test, since runtime/ must not include codegen/).
inline constexpr int kGeneratedAbiVersion = 1;

/// Signature of every generated evaluator: reads in[0..n), writes out[0..m).
using EvaluatorFn = void (*)(const double* in, double* out) noexcept;

/// How compile_and_load() compiles and where it caches.
struct JitOptions {
  /// Compiler command; empty means $CXX, or "c++" when CXX is unset. Split at spaces into a
  /// program and leading arguments (so "ccache g++" works); no shell is involved.
  std::string compiler;
  /// Compiler flags, part of the cache key.
  std::vector<std::string> flags = {"-O2", "-fPIC", "-shared", "-std=c++17"};
  /// Cache directory; empty means default_cache_dir().
  std::string cache_dir;
  /// When non-empty, the library must export <symbol_prefix>abi_version() returning
  /// kGeneratedAbiVersion (else AbiMismatch), and metadata() becomes available.
  std::string symbol_prefix;
  /// When non-empty (needs symbol_prefix), <symbol_prefix>spec_hash() must return exactly this.
  std::string expected_spec_hash;
  /// The compiler is killed after this long (CompileTimedOut).
  double timeout_seconds = 600.0;
};

/// Where and how a library was obtained.
struct LoadInfo {
  std::string key;           ///< SHA-256 over ABI version, compiler, its --version, flags, source
  std::string library_path;  ///< the cached shared library
  std::string source_path;   ///< the cached source it was built from
  std::string log_path;      ///< compiler output of the build
  bool cache_hit = false;    ///< true: loaded from the cache without compiling
  /// Another process or thread held this key's lock (it was compiling it): this call waited for
  /// it, then loaded its library (cache_hit) or, when that failed, compiled itself.
  bool waited_for_lock = false;
  /// Why a cached library was rebuilt instead of loaded ("" when it was not): no recorded hash,
  /// a hash mismatch (torn, altered, foreign), or a failed dlopen.
  std::string rebuild_reason;
  double compile_seconds = 0.0;  ///< time spent in the compiler (0 on a cache hit)
  double total_seconds = 0.0;    ///< whole compile_and_load() call
};

/// A loaded shared library. Copies share the handle; the library is unloaded (dlclose) when
/// the last copy goes away, after which function pointers obtained from it must not be used.
class CompiledLibrary {
 public:
  CompiledLibrary(const CompiledLibrary&) = default;
  CompiledLibrary& operator=(const CompiledLibrary&) = default;
  CompiledLibrary(CompiledLibrary&&) noexcept = default;
  CompiledLibrary& operator=(CompiledLibrary&&) noexcept = default;
  ~CompiledLibrary() = default;

  /// The evaluator exported under `symbol` (the full name, prefix included).
  Result<EvaluatorFn> function(const std::string& symbol) const;
  /// Any exported symbol.
  Result<void*> symbol(const std::string& name) const;
  /// <symbol_prefix>metadata() of the library, if JitOptions::symbol_prefix was given.
  std::optional<std::string> metadata() const;

  const LoadInfo& info() const noexcept { return info_; }

 private:
  friend struct CompiledLibraryAccess;  // the loader in compiled_library.cpp
  CompiledLibrary(std::shared_ptr<void> handle, LoadInfo info, std::string prefix)
      : handle_(std::move(handle)), info_(std::move(info)), prefix_(std::move(prefix)) {}

  std::shared_ptr<void> handle_;
  LoadInfo info_;
  std::string prefix_;
};

/// Compiles `source` (a self-contained C++17 translation unit) into a shared library, caches it
/// under a content-hash key and loads it.
///
/// The key hashes the ABI version, the compiler command, the compiler's `--version` output
/// (run once per compiler binary and remembered in the cache directory, so a cache hit in a
/// fresh process spawns nothing), the flags and the source. On a cache hit nothing is
/// compiled. Otherwise the source is written to <cache>/<key>.cpp, compiled by running the
/// compiler directly (posix_spawn, no shell) into a unique temporary file (created first with an
/// unpredictable name, O_EXCL|O_NOFOLLOW), its SHA-256 is written to <cache>/<key>.so.sha256,
/// and it is renamed to <cache>/<key>.so, so concurrent processes compiling the same source
/// never see a partial library. The compiler's output goes to <cache>/<key>.log. Everything
/// but loading a verified library happens holding an exclusive lock on <cache>/<key>.lock
/// (cache_lock.h): of two processes (e.g. two MPI ranks on one node) or threads that ask for the
/// same uncached source at once, one compiles and the other waits, then loads that library.
///
/// Nothing in the cache is trusted: the cache directory is created 0700 and refused (IoError,
/// saying why) when another user owns it or others can write to it; a cached library is
/// loaded only when it is a regular file of this user whose SHA-256 equals the recorded one,
/// and it is loaded through the descriptor that was hashed. A library without a recorded hash,
/// with another hash (torn, truncated, altered, foreign) or that dlopen refuses is deleted and
/// rebuilt (LoadInfo::rebuild_reason says why), so no code of it runs and no run crashes on it.
///
/// Never throws and never crashes on bad input: a missing compiler, a compile error (the message
/// quotes the first lines of the compiler output), dlopen/dlsym failures and ABI or spec-hash
/// mismatches all come back as a failed Result with a message.
Result<CompiledLibrary> compile_and_load(const std::string& source, const JitOptions& options = {});

/// The cache directory used when JitOptions::cache_dir is empty: $HISNET_JIT_CACHE, else
/// $XDG_CACHE_HOME/hisnet/jit, else $HOME/.cache/hisnet/jit, else /tmp/hisnet-jit-<uid>.
/// The same privacy check applies to each (a /tmp/hisnet-jit-<uid> created by another user, or
/// left world-writable, is refused).
std::string default_cache_dir();

}  // namespace hisnet::runtime::jit
