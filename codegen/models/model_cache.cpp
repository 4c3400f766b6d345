#include "codegen/models/model_cache.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "codegen/version.h"
#include "runtime/jit/sha256.h"
#include "support/safe_file.h"

namespace hisnet::codegen {

namespace fs = std::filesystem;

namespace {

fs::path record_path(const runtime::jit::JitOptions& jit, const std::string& key) {
  const fs::path dir = jit.cache_dir.empty() ? runtime::jit::default_cache_dir() : jit.cache_dir;
  const std::string hash = runtime::jit::sha256_hex(std::string(kGeneratorVersion) + "\nabi " +
                                                    std::to_string(kAbiVersion) + "\n" + key);
  return dir / "models" / (hash + ".json");
}

std::optional<std::string> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

}  // namespace

std::optional<CachedEvaluator> find_cached_evaluator(const runtime::jit::JitOptions& jit,
                                                     const std::string& key) {
  const fs::path path = record_path(jit, key);
  // Records in a folder others can write to are not believed (their source would be compiled).
  if (!support::private_directory_problem(path.parent_path()).empty()) return std::nullopt;
  const auto text = read_file(path);
  if (!text) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(*text);
    if (j.at("key").get<std::string>() != key) return std::nullopt;  // a hash collision
    CachedEvaluator e;
    e.symbol_prefix = j.at("symbol_prefix").get<std::string>();
    e.inputs = j.at("inputs").get<std::vector<std::string>>();
    e.deg_p = j.at("deg_p").get<int>();
    e.deg_q = j.at("deg_q").get<int>();
    e.has_jacobian = j.at("has_jacobian").get<bool>();
    const auto source =
        read_file(path.parent_path().parent_path() / j.at("source_file").get<std::string>());
    if (!source) return std::nullopt;  // the library cache was cleared
    e.source = *source;
    return e;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

void record_cached_evaluator(const runtime::jit::JitOptions& jit, const std::string& key,
                             const CachedEvaluator& e,
                             const runtime::jit::CompiledLibrary& library) {
  const fs::path path = record_path(jit, key);
  const nlohmann::json j{{"key", key},
                         {"source_file", fs::path(library.info().source_path).filename().string()},
                         {"symbol_prefix", e.symbol_prefix},
                         {"inputs", e.inputs},
                         {"deg_p", e.deg_p},
                         {"deg_q", e.deg_q},
                         {"has_jacobian", e.has_jacobian}};
  // A private folder, and a unique temporary file renamed over the record: a planted symlink is
  // never written through, concurrent processes never read a partial record.
  std::string error;
  if (!support::ensure_private_directory(path.parent_path(), error)) return;
  (void)support::write_file_atomically(path, j.dump(1) + "\n", error, 0600, false);
}

}  // namespace hisnet::codegen
