#include "cli/compile_command.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/model_provider.h"
#include "enumeration/catalogue.h"
#include "enumeration/complexity.h"
#include "network/errors.h"
#include "runtime/jit/compiled_library.h"

namespace hisnet::cli {

namespace {

struct CompileOptions {
  std::string elements;
  bool accumulator = false;
  std::size_t per_library = 0;  // 0: the default
  int threads = 0;
  std::size_t limit = 0;  // 0: every network
  bool json = false;
};

void run_compile(const CompileOptions& o) {
  const Complexity content = parse_complexity(o.elements, "--elements");
  EnumerationOptions eo;
  // The networks are those of `hisnet design --elements` (the family context changes only
  // how they are grouped, not which there are).
  eo.families = FamilyContext::SeriesCompliance;
  eo.limit = 0;
  std::vector<SpNetwork> networks;
  for (const EnumeratedNetwork& e : list_networks(content, eo)) {
    if (o.limit > 0 && networks.size() == o.limit) break;
    networks.push_back(e.network);
  }
  const PrecompileSummary s = precompile_models(
      networks, o.per_library, o.threads, [&](std::size_t done, std::size_t total) {
        if (!o.json) std::cerr << "compiled " << done << " of " << total << " models\n";
      });
  const double per_network =
      s.compiled > 0 ? (s.derive_seconds + s.compile_seconds) / static_cast<double>(s.compiled)
                     : 0.0;
  if (o.json) {
    std::cout << nlohmann::ordered_json{{"elements", content.to_string()},
                                        {"networks", s.networks},
                                        {"not_needed", s.not_needed},
                                        {"compiled", s.compiled},
                                        {"libraries", s.libraries},
                                        {"derive_seconds", s.derive_seconds},
                                        {"compile_seconds", s.compile_seconds},
                                        {"seconds_per_network", per_network},
                                        {"cache", runtime::jit::default_cache_dir()}}
                     .dump(2)
              << "\n";
    return;
  }
  std::cout << fmt::format(
      "{}: {} networks; {} built in or already cached; {} compiled in {} librar{} ({:.1f} s "
      "deriving, {:.1f} s compiling; {:.3f} s per network) into {}\n",
      content.to_string(), s.networks, s.not_needed, s.compiled, s.libraries,
      s.libraries == 1 ? "y" : "ies", s.derive_seconds, s.compile_seconds, per_network,
      runtime::jit::default_cache_dir());
}

}  // namespace

void add_compile_command(CLI::App& app) {
  auto opts = std::make_shared<CompileOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compile",
      "Precompile the models of every candidate of an element content into the JIT cache "
      "($HISNET_JIT_CACHE), in batch libraries, before a large `hisnet design` sweep");
  cmd->add_option("--elements", opts->elements, "element content, e.g. R=2,I=2,C=2")->required();
  cmd->add_flag("--accumulator", opts->accumulator,
                "the candidates of `hisnet design`, in series with the accumulator (the only "
                "placement models are compiled for; accepted as in `hisnet enumerate`)");
  cmd->add_option("--per-library", opts->per_library,
                  "networks per shared library (default 64; 1: one compiler run per network)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}));
  cmd->add_option("--threads", opts->threads, "compiler runs at once (default: every core)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--limit", opts->limit,
                  "only the first N networks of the content (0, the default: all), e.g. to time "
                  "a sample")
      ->check(CLI::Range(std::size_t{0}, std::size_t{100000000}));
  cmd->add_flag("--json", opts->json, "write the summary as JSON");
  cmd->callback([opts]() { run_compile(*opts); });
}

}  // namespace hisnet::cli
