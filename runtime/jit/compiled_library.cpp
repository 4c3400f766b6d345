#include "runtime/jit/compiled_library.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "runtime/jit/cache_lock.h"
#include "runtime/jit/library_check.h"
#include "runtime/jit/process.h"
#include "runtime/jit/sha256.h"
#include "support/safe_file.h"

namespace hisnet::runtime::jit {

struct CompiledLibraryAccess {
  static CompiledLibrary make(std::shared_ptr<void> handle, LoadInfo info, std::string prefix) {
    return CompiledLibrary(std::move(handle), std::move(info), std::move(prefix));
  }
};

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::string(value) : std::string();
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  std::string word;
  while (in >> word) words.push_back(word);
  return words;
}

// The first `max_lines` lines of `text`, for error messages.
std::string head(const std::string& text, int max_lines) {
  std::size_t pos = 0;
  for (int i = 0; i < max_lines && pos < text.size(); ++i) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) return text;
    pos = nl + 1;
  }
  return pos < text.size() ? text.substr(0, pos) + "[...]\n" : text;
}

// Writes `contents` to `path` atomically (support/safe_file.h: an unpredictable temporary
// name opened O_EXCL|O_NOFOLLOW in the same directory, then a rename).
bool write_atomically(const std::string& path, const std::string& contents, std::string* error) {
  return support::write_file_atomically(path, contents, *error, 0600, false);
}

struct Compiler {
  std::vector<std::string> argv;  // resolved program, then leading arguments
  std::string version;            // output of `<argv> --version`
};

bool is_regular_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

// Resolves the compiler and finds its `--version` output. Running the compiler driver costs
// ~10 ms, too much for a cache hit, so the output is remembered per process and on disk in
// <cache>/compiler-<hash>.version, keyed by the command and the identity of the resolved
// binary (canonical path, device, inode, size, mtime, ctime): replacing or re-pointing the
// compiler changes the key.
Result<Compiler> resolve_compiler(const JitOptions& options, const std::string& cache_dir) {
  std::string origin = "JitOptions::compiler";
  std::string command = options.compiler;
  if (command.empty()) {
    command = env("CXX");
    origin = "$CXX";
  }
  if (command.empty()) {
    command = "c++";
    origin = "the default";
  }
  std::vector<std::string> words = split_words(command);
  if (words.empty()) {
    return Result<Compiler>::failure(Status::CompilerNotFound,
                                     "jit: the compiler command (from " + origin + ") is blank");
  }
  const std::string program = find_executable(words[0]);
  if (program.empty()) {
    return Result<Compiler>::failure(
        Status::CompilerNotFound,
        "jit: C++ compiler '" + words[0] + "' (from " + origin +
            ") not found or not executable; set CXX or JitOptions::compiler to a C++ compiler");
  }
  words[0] = program;

  std::error_code ec;
  const std::string canonical = std::filesystem::canonical(program, ec).string();
  struct stat st {};
  ::stat(program.c_str(), &st);
  std::string memo_key;
  for (const std::string& w : words) memo_key += w + '\x1f';
  memo_key += canonical + '\x1f' + std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino) +
              ":" + std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
              std::to_string(st.st_mtim.tv_nsec) + ":" + std::to_string(st.st_ctim.tv_sec) + "." +
              std::to_string(st.st_ctim.tv_nsec);
  static std::mutex mutex;
  static std::map<std::string, std::string> versions;  // lookup only
  const std::string memo_path = cache_dir + "/compiler-" + sha256_hex(memo_key) + ".version";
  std::string ignored;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = versions.find(memo_key); it != versions.end()) {
      if (!is_regular_file(memo_path)) write_atomically(memo_path, it->second, &ignored);
      return Result<Compiler>::success({words, it->second});
    }
  }
  if (std::optional<std::string> remembered = read_file(memo_path); remembered) {
    std::lock_guard<std::mutex> lock(mutex);
    versions.emplace(memo_key, *remembered);
    return Result<Compiler>::success({words, *remembered});
  }
  std::vector<std::string> argv = words;
  argv.push_back("--version");
  const ProcessResult run = run_process(argv, 60.0);
  if (!run.succeeded()) {
    std::string why = !run.started ? std::string("cannot start: ") + std::strerror(run.spawn_error)
                      : run.timed_out ? std::string("timed out")
                                      : "exit code " + std::to_string(run.exit_code);
    return Result<Compiler>::failure(Status::CompilerNotFound,
                                     "jit: '" + command + " --version' failed (" + why + ")" +
                                         (run.output.empty() ? "" : ":\n" + head(run.output, 5)));
  }
  write_atomically(memo_path, run.output, &ignored);  // best effort: only saves time
  std::lock_guard<std::mutex> lock(mutex);
  versions.emplace(memo_key, run.output);
  return Result<Compiler>::success({words, run.output});
}

std::string cache_key(const Compiler& compiler, const JitOptions& options,
                      const std::string& source) {
  Sha256 hash;
  auto field = [&hash](std::string_view name, std::string_view value) {
    hash.update(name);
    hash.update(std::to_string(value.size()));
    hash.update(":");
    hash.update(value);
    hash.update("\n");
  };
  field("format", "hisnet-jit-cache-1");
  field("abi", std::to_string(kGeneratedAbiVersion));
  for (const std::string& w : compiler.argv) field("compiler", w);
  field("version", compiler.version);
  for (const std::string& f : options.flags) field("flag", f);
  field("source", source);
  return hash.hex_digest();
}

std::string dl_error() {
  const char* e = ::dlerror();
  return e ? e : "unknown error";
}

Result<CompiledLibrary> failure(Status status, std::string message) {
  return Result<CompiledLibrary>::failure(status, std::move(message));
}

// Compiles info.source_path into info.library_path; fills info.compile_seconds.
Result<bool> compile(const Compiler& compiler, const JitOptions& options, LoadInfo& info) {
  // The output name is created here (unpredictable, O_EXCL|O_NOFOLLOW) before the compiler
  // writes it, so nothing planted under a guessed name is written through.
  std::string error;
  const std::filesystem::path so = info.library_path;
  const support::TempFile temp =
      support::create_temp_file(so.parent_path(), so.filename().string(), 0700, error);
  if (temp.fd < 0) return Result<bool>::failure(Status::IoError, "jit: " + error);
  ::close(temp.fd);
  const std::string temp_library = temp.path.string();
  std::vector<std::string> argv = compiler.argv;
  argv.insert(argv.end(), options.flags.begin(), options.flags.end());
  argv.insert(argv.end(), {"-o", temp_library, info.source_path});
  const auto start = Clock::now();
  const ProcessResult run = run_process(argv, options.timeout_seconds);
  info.compile_seconds = seconds_since(start);
  std::string ignored;
  write_atomically(info.log_path, run.output, &ignored);  // best effort: the log is a courtesy
  if (!run.started) {
    return Result<bool>::failure(
        Status::CompilerNotFound,
        "jit: cannot start compiler '" + compiler.argv[0] + "': " + std::strerror(run.spawn_error));
  }
  if (run.timed_out) {
    ::unlink(temp_library.c_str());
    return Result<bool>::failure(Status::CompileTimedOut,
                                 "jit: compiler killed after " +
                                     std::to_string(options.timeout_seconds) + " s compiling '" +
                                     info.source_path + "'");
  }
  if (!run.succeeded()) {
    ::unlink(temp_library.c_str());
    const std::string how = run.exited ? "exit code " + std::to_string(run.exit_code)
                                       : "signal " + std::to_string(run.signal);
    return Result<bool>::failure(Status::CompileFailed,
                                 "jit: compiling '" + info.source_path + "' failed (" + how +
                                     "); full log in '" + info.log_path + "'; compiler said:\n" +
                                     head(run.output, 20));
  }
  // The library's SHA-256, checked before every later dlopen (verify_library()).
  const std::optional<std::string> built = read_file(temp_library);
  if (!built || !write_atomically(hash_path(info), sha256_hex(*built) + "\n", &error)) {
    ::unlink(temp_library.c_str());
    return Result<bool>::failure(Status::IoError,
                                 "jit: cannot record the hash of '" + info.library_path + "'");
  }
  if (::rename(temp_library.c_str(), info.library_path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temp_library.c_str());
    return Result<bool>::failure(Status::IoError, "jit: cannot move the compiled library to '" +
                                                      info.library_path + "': " + why);
  }
  return Result<bool>::success(true);
}

Result<CompiledLibrary> load(LoadInfo info, const JitOptions& options, Clock::time_point start,
                             int fd);

Result<CompiledLibrary> compile_and_load_impl(const std::string& source,
                                              const JitOptions& options) {
  const auto start = Clock::now();
  if (!options.expected_spec_hash.empty() && options.symbol_prefix.empty()) {
    return failure(Status::SpecHashMismatch,
                   "jit: JitOptions::expected_spec_hash needs JitOptions::symbol_prefix");
  }
  const std::string dir = options.cache_dir.empty() ? default_cache_dir() : options.cache_dir;
  // Created 0700 and refused when another user owns it or can write to it: whoever can write
  // there chooses the code that is loaded.
  std::string problem;
  if (!support::ensure_private_directory(dir, problem)) {
    return failure(Status::IoError, "jit: cache directory: " + problem);
  }
  Result<Compiler> compiler = resolve_compiler(options, dir);
  if (!compiler) return failure(compiler.status(), compiler.message());
  LoadInfo info;
  info.key = cache_key(compiler.value(), options, source);
  const std::string base = dir + "/hisnet-" + info.key;
  info.library_path = base + ".so";
  info.source_path = base + ".cpp";
  info.log_path = base + ".log";

  // A verified library loads without the lock; anything else is decided holding the key's lock
  // (cache_lock.h), where a library another process installed meanwhile is found and loaded,
  // and only there is a bad one deleted.
  std::string why;
  auto cached = [&](bool may_delete) -> std::optional<Result<CompiledLibrary>> {
    struct stat st {};
    if (::lstat(info.library_path.c_str(), &st) != 0) return std::nullopt;
    if (const int fd = verify_library(info, why); fd >= 0) {
      info.cache_hit = true;
      Result<CompiledLibrary> hit = load(info, options, start, fd);
      // ABI and spec-hash mismatches are real answers; a library that does not load is rebuilt.
      if (hit || hit.status() != Status::LoadFailed) return hit;
      why = hit.message();
    }
    info.cache_hit = false;
    if (!may_delete) return std::nullopt;
    ::unlink(info.library_path.c_str());
    ::unlink(hash_path(info).c_str());
    info.rebuild_reason = why;
    return std::nullopt;
  };
  if (auto hit = cached(false)) return std::move(*hit);
  std::string error;
  const CacheKeyLock lock(base + ".lock", error);
  if (!lock.locked()) return failure(Status::IoError, "jit: " + error);
  info.waited_for_lock = lock.waited();
  if (auto hit = cached(true)) return std::move(*hit);
  if (!write_atomically(info.source_path, source, &error)) {
    return failure(Status::IoError, "jit: " + error);
  }
  Result<bool> built = compile(compiler.value(), options, info);
  if (!built) return failure(built.status(), built.message());
  const int fd = verify_library(info, why);
  if (fd < 0) {
    return failure(Status::LoadFailed,
                   "jit: the library just built, '" + info.library_path + "', " + why);
  }
  return load(info, options, start, fd);
}

// Loads the library verified through `fd` (closed here) by its own path. Not through
// /proc/self/fd/N: the dynamic loader recognises a library already loaded by its name, and
// descriptor numbers are reused, so a second library opened as the same /proc/self/fd/N would
// be answered with the first one. The name cannot be swapped between the check and the load
// either: the cache folder is private (0700, this user's), checked above.
Result<CompiledLibrary> load(LoadInfo info, const JitOptions& options, Clock::time_point start,
                             int fd) {
  void* raw = ::dlopen(info.library_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  ::close(fd);
  if (!raw) {
    return failure(Status::LoadFailed,
                   "jit: dlopen('" + info.library_path + "') failed: " + dl_error());
  }
  std::shared_ptr<void> handle(raw, [](void* h) { ::dlclose(h); });
  const std::string& prefix = options.symbol_prefix;
  if (!prefix.empty()) {
    ::dlerror();
    void* abi = ::dlsym(raw, (prefix + "abi_version").c_str());
    if (!abi) {
      return failure(Status::AbiMismatch, "jit: '" + info.library_path + "' exports no " + prefix +
                                              "abi_version(); not a hisnet evaluator library");
    }
    const int version = reinterpret_cast<int (*)() noexcept>(abi)();
    if (version != kGeneratedAbiVersion) {
      return failure(Status::AbiMismatch,
                     "jit: '" + info.library_path + "' has evaluator ABI version " +
                         std::to_string(version) + ", this loader needs " +
                         std::to_string(kGeneratedAbiVersion) + "; regenerate the evaluator");
    }
    if (!options.expected_spec_hash.empty()) {
      void* hash = ::dlsym(raw, (prefix + "spec_hash").c_str());
      const std::string actual =
          hash ? std::string(reinterpret_cast<const char* (*)() noexcept>(hash)()) : "(none)";
      if (actual != options.expected_spec_hash) {
        return failure(Status::SpecHashMismatch, "jit: '" + info.library_path +
                                                     "' was generated for spec hash " + actual +
                                                     ", expected " + options.expected_spec_hash);
      }
    }
  }
  info.total_seconds = seconds_since(start);
  return Result<CompiledLibrary>::success(
      CompiledLibraryAccess::make(std::move(handle), std::move(info), prefix));
}

}  // namespace

Result<void*> CompiledLibrary::symbol(const std::string& name) const {
  ::dlerror();
  void* address = ::dlsym(handle_.get(), name.c_str());
  if (!address) {
    return Result<void*>::failure(
        Status::SymbolNotFound,
        "jit: symbol '" + name + "' not found in '" + info_.library_path + "': " + dl_error());
  }
  return Result<void*>::success(address);
}

Result<EvaluatorFn> CompiledLibrary::function(const std::string& symbol_name) const {
  Result<void*> address = symbol(symbol_name);
  if (!address) return Result<EvaluatorFn>::failure(address.status(), address.message());
  return Result<EvaluatorFn>::success(reinterpret_cast<EvaluatorFn>(address.value()));
}

std::optional<std::string> CompiledLibrary::metadata() const {
  if (prefix_.empty()) return std::nullopt;
  Result<void*> address = symbol(prefix_ + "metadata");
  if (!address) return std::nullopt;
  const char* text = reinterpret_cast<const char* (*)() noexcept>(address.value())();
  return text ? std::optional<std::string>(text) : std::nullopt;
}

Result<CompiledLibrary> compile_and_load(const std::string& source, const JitOptions& options) {
  try {
    return compile_and_load_impl(source, options);
  } catch (const std::exception& e) {
    return failure(Status::InternalError, std::string("jit: unexpected exception: ") + e.what());
  } catch (...) {
    return failure(Status::InternalError, "jit: unexpected non-standard exception");
  }
}

std::string default_cache_dir() {
  if (std::string dir = env("HISNET_JIT_CACHE"); !dir.empty()) return dir;
  if (std::string dir = env("XDG_CACHE_HOME"); !dir.empty()) return dir + "/hisnet/jit";
  if (std::string dir = env("HOME"); !dir.empty()) return dir + "/.cache/hisnet/jit";
  return "/tmp/hisnet-jit-" + std::to_string(::getuid());
}

}  // namespace hisnet::runtime::jit
