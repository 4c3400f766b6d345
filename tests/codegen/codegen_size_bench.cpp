// Measures generated-source size and compile time for a large expanded polynomial: GiNaC's own
// C output versus our lowering without and with Horner. Not a test; prints one JSON object.
// Usage: codegen_size_bench [terms=8000] [symbols=20] [max_degree=8] [seed=1]
//                           [max_operations_per_part=default] [max_inline_operations=default]
// HISNET_BENCH_SKIP_GINAC=1 skips GiNaC's C output; HISNET_BENCH_DUMP=dir keeps the sources.
#include <ginac/ginac.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "codegen/emitter.h"
#include "codegen/ir_builder.h"
#include "runtime/jit/compiled_library.h"
#include "tests/codegen/bench_timing.h"

namespace {

using Clock = hisnet::testing::BenchClock;
using hisnet::testing::child_cpu_seconds;
double since(Clock::time_point t) { return hisnet::testing::seconds_since(t); }

struct Measurement {
  std::size_t bytes = 0;
  double generate_seconds = 0.0;
  double compile_seconds = 0.0;      // wall clock
  double compile_cpu_seconds = 0.0;  // user + system time of the compiler processes
  int operations = -1;
  std::string status = "ok";
};

Measurement compile(const std::string& source, const std::string& cache, double generate_seconds,
                    int operations, const char* name) {
  if (const char* dump = std::getenv("HISNET_BENCH_DUMP")) {
    std::ofstream(std::string(dump) + "/" + name + ".cpp") << source;
  }
  hisnet::runtime::jit::JitOptions options;
  options.cache_dir = cache;
  const double cpu_before = child_cpu_seconds();
  const auto result = hisnet::runtime::jit::compile_and_load(source, options);
  Measurement m;
  m.compile_cpu_seconds = child_cpu_seconds() - cpu_before;
  m.bytes = source.size();
  m.generate_seconds = generate_seconds;
  m.operations = operations;
  if (result) {
    m.compile_seconds = result.value().info().compile_seconds;
  } else {
    m.status = result.message().substr(0, 200);
  }
  return m;
}

std::string json(const char* name, const Measurement& m) {
  std::ostringstream o;
  o << "\"" << name << "\": {\"kilobytes\": " << m.bytes / 1024.0
    << ", \"generate_seconds\": " << m.generate_seconds
    << ", \"compile_seconds\": " << m.compile_seconds
    << ", \"compile_cpu_seconds\": " << m.compile_cpu_seconds
    << ", \"operations\": " << m.operations << ", \"status\": \"" << m.status << "\"}";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  const int terms = argc > 1 ? std::atoi(argv[1]) : 8000;
  const int num_symbols = argc > 2 ? std::atoi(argv[2]) : 20;
  const int max_degree = argc > 3 ? std::atoi(argv[3]) : 8;
  const unsigned seed = argc > 4 ? static_cast<unsigned>(std::atoi(argv[4])) : 1u;
  hisnet::codegen::PrintOptions print;
  if (argc > 5) print.max_operations_per_part = std::atoi(argv[5]);
  if (argc > 6) print.max_inline_operations = std::atoi(argv[6]);
  const bool skip_ginac = std::getenv("HISNET_BENCH_SKIP_GINAC") != nullptr;

  std::vector<GiNaC::symbol> x;
  std::vector<std::string> names;
  for (int i = 0; i < num_symbols; ++i) {
    names.push_back("p" + std::to_string(i));
    x.emplace_back(names.back());
  }
  // `terms` distinct monomials (so none merge), each with a random rational coefficient.
  std::mt19937 rng(seed);
  std::set<std::vector<int>> monomials;
  GiNaC::ex poly = 0;
  while (static_cast<int>(monomials.size()) < terms) {
    std::vector<int> factors;
    for (int d = static_cast<int>(rng() % (max_degree + 1)); d > 0; --d) {
      factors.push_back(static_cast<int>(rng() % x.size()));
    }
    std::sort(factors.begin(), factors.end());
    if (!monomials.insert(factors).second) continue;
    GiNaC::ex term = GiNaC::numeric(static_cast<int>(rng() % 2000) - 1000, 1 + rng() % 7);
    for (int f : factors) term *= x[f];
    poly += term;
  }
  const std::size_t actual_terms = GiNaC::is_a<GiNaC::add>(poly) ? poly.nops() : 1;

  const std::string cache = (std::filesystem::temp_directory_path() /
                             ("hisnet-codegen-bench-" + std::to_string(::getpid())))
                                .string();

  // GiNaC's plain C output of the same polynomial.
  auto t0 = Clock::now();
  std::ostringstream ginac;
  ginac << "extern \"C\" void ginac_eval(const double* in, double* out) {\n";
  for (int i = 0; i < num_symbols; ++i) {
    ginac << "  const double " << names[i] << " = in[" << i << "];\n";
  }
  ginac << "  out[0] = ";
  poly.print(GiNaC::print_csrc_double(ginac));
  ginac << ";\n}\n";
  Measurement ginac_m;
  ginac_m.status = "skipped";
  if (!skip_ginac) {
    ginac_m = compile("#include <cmath>\n" + ginac.str(), cache, since(t0), -1, "ginac_csrc");
  }

  hisnet::codegen::EmitOptions options;
  options.spec_path = "specs/bench/random_polynomial.net";
  options.spec_text = "bench\n";
  options.symbol_prefix = "bench_";
  options.print = print;
  auto ours = [&](bool horner) {
    const auto start = Clock::now();
    hisnet::codegen::LowerOptions lo;
    lo.horner = horner;
    const hisnet::codegen::Program p = hisnet::codegen::lower(x, {poly}, lo);
    const std::string source =
        hisnet::codegen::emit_source(options, {{"eval", p, names, {"value"}}});
    return compile(source, cache, since(start), hisnet::codegen::stats(p).operations,
                   horner ? "cse_horner" : "cse");
  };
  const Measurement plain = ours(false);
  const Measurement horner = ours(true);
  std::filesystem::remove_all(cache);

  std::printf(
      "{\"terms\": %zu, \"symbols\": %d, \"max_degree\": %d, \"seed\": %u, "
      "\"max_operations_per_part\": %d, \"max_inline_operations\": %d,\n %s,\n %s,\n %s}\n",
      actual_terms, num_symbols, max_degree, seed, print.max_operations_per_part,
      print.max_inline_operations, json("ginac_csrc", ginac_m).c_str(), json("cse", plain).c_str(),
      json("cse_horner", horner).c_str());
  return 0;
}
