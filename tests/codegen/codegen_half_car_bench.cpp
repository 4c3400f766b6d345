// Measures generated-source size and compile time for the fully symbolic half-car denominator
// det S(s) from symbolic/half_car.h (generic branch operators): GiNaC's C output of the expanded
// polynomial versus our lowering of its collected coefficients of s (plain, Horner) and of the
// unexpanded coefficients as symbolic/ returns them. Not a test; prints one JSON object.
// Usage: codegen_half_car_bench [branch_degree_p=1] [branch_degree_q=1]
// HISNET_BENCH_SKIP_GINAC=1 skips GiNaC's C output; HISNET_BENCH_DUMP=dir keeps the sources.
#include <ginac/ginac.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "codegen/emitter.h"
#include "codegen/ir_builder.h"
#include "runtime/jit/compiled_library.h"
#include "symbolic/half_car.h"
#include "tests/codegen/bench_timing.h"

namespace {

using Clock = hisnet::testing::BenchClock;
using hisnet::testing::child_cpu_seconds;
double since(Clock::time_point t) { return hisnet::testing::seconds_since(t); }

// Values of the last evaluator measured at the probe point (empty for GiNaC's output).
std::vector<double> g_values;

std::string measure(const char* name, const std::string& source, const std::string& cache,
                    double generate_seconds, int operations, int num_inputs = 0,
                    int num_outputs = 0) {
  if (const char* dump = std::getenv("HISNET_BENCH_DUMP")) {
    std::ofstream(std::string(dump) + "/" + name + ".cpp") << source;
  }
  hisnet::runtime::jit::JitOptions options;
  options.cache_dir = cache;
  const double cpu_before = child_cpu_seconds();
  const auto result = hisnet::runtime::jit::compile_and_load(source, options);
  g_values.assign(num_outputs, 0.0);
  if (result && num_outputs > 0) {
    std::vector<double> in;
    for (int i = 0; i < num_inputs; ++i) in.push_back(0.7 + 0.0371 * i);
    result.value().function("half_car_den").value()(in.data(), g_values.data());
  }
  std::ostringstream o;
  o << "\"" << name << "\": {\"kilobytes\": " << source.size() / 1024.0
    << ", \"generate_seconds\": " << generate_seconds
    << ", \"compile_seconds\": " << (result ? result.value().info().compile_seconds : -1.0)
    << ", \"compile_cpu_seconds\": " << child_cpu_seconds() - cpu_before
    << ", \"operations\": " << operations << ", \"status\": \""
    << (result ? std::string("ok") : result.message().substr(0, 200)) << "\"}";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  const int deg_p = argc > 1 ? std::atoi(argv[1]) : 1;
  const int deg_q = argc > 2 ? std::atoi(argv[2]) : 1;
  const bool skip_ginac = std::getenv("HISNET_BENCH_SKIP_GINAC") != nullptr;
  hisnet::symbolic::SymbolTable table;
  const auto a = hisnet::symbolic::generic_branch(table, "GA", deg_p, deg_q);
  const auto b = hisnet::symbolic::generic_branch(table, "GB", deg_p, deg_q);
  auto t = Clock::now();
  const auto tf = hisnet::symbolic::derive_half_car(table, a, b);
  const double derive_seconds = since(t);
  const GiNaC::symbol& s = table.s();
  std::vector<GiNaC::symbol> inputs;
  std::vector<std::string> names = table.names();
  for (const std::string& n : names) inputs.push_back(table.at(n));

  t = Clock::now();
  const GiNaC::ex expanded = tf.den.to_ex(s).expand();
  const double expand_seconds = since(t);
  const std::size_t terms = GiNaC::is_a<GiNaC::add>(expanded) ? expanded.nops() : 1;
  const std::string cache = (std::filesystem::temp_directory_path() /
                             ("hisnet-half-car-bench-" + std::to_string(::getpid())))
                                .string();
  std::vector<std::string> results;
  std::vector<std::vector<double>> values;  // coefficient values per variant at the probe point

  if (!skip_ginac) {
    t = Clock::now();
    std::ostringstream c;
    c << "#include <cmath>\nextern \"C\" void ginac_eval(const double* in, double* out) {\n";
    for (std::size_t i = 0; i < names.size(); ++i) {
      c << "  const double " << names[i] << " = in[" << i << "];\n";
    }
    c << "  const double s = in[" << names.size() << "];\n  out[0] = ";
    expanded.print(GiNaC::print_csrc_double(c));
    c << ";\n}\n";
    results.push_back(measure("ginac_csrc_expanded", c.str(), cache, since(t), -1));
  }

  hisnet::codegen::EmitOptions options;
  options.spec_path = "specs/bench/half_car.net";
  options.spec_text = "half car generic branches\n";
  options.symbol_prefix = "half_car_";
  auto ours = [&](const char* name, const hisnet::codegen::Program& p, double seconds) {
    std::vector<std::string> outputs;
    for (std::size_t k = 0; k < p.outputs.size(); ++k)
      outputs.push_back("den_s" + std::to_string(k));
    const std::string source = hisnet::codegen::emit_source(options, {{"den", p, names, outputs}});
    results.push_back(measure(name, source, cache, seconds, hisnet::codegen::stats(p).operations,
                              p.num_inputs, static_cast<int>(p.outputs.size())));
    values.push_back(g_values);
  };
  for (const bool horner : {false, true}) {
    t = Clock::now();
    hisnet::codegen::LowerOptions lo;
    lo.horner = horner;
    const auto pc = hisnet::codegen::lower_polynomial_coefficients(inputs, {expanded}, s, lo);
    ours(horner ? "coefficients_horner" : "coefficients_expanded", pc.program, since(t));
  }
  t = Clock::now();
  const hisnet::codegen::Program unexpanded = hisnet::codegen::lower(inputs, tf.den.coefficients());
  ours("coefficients_unexpanded", unexpanded, since(t));
  std::filesystem::remove_all(cache);
  double max_relative_difference = 0.0;
  for (const auto& v : values) {
    for (std::size_t k = 0; k < v.size() && k < values.front().size(); ++k) {
      const double ref = values.front()[k];
      max_relative_difference = std::max(max_relative_difference,
                                         std::fabs(v[k] - ref) / std::max(std::fabs(ref), 1e-300));
    }
  }

  std::printf(
      "{\"parameters\": %zu, \"terms\": %zu, \"degree_in_s\": %d, \"derive_seconds\": %g, "
      "\"expand_seconds\": %g",
      names.size(), terms, tf.den.degree(), derive_seconds, expand_seconds);
  std::printf(", \"max_relative_difference_between_variants\": %g", max_relative_difference);
  for (const std::string& r : results) std::printf(",\n %s", r.c_str());
  std::printf("}\n");
  return 0;
}
