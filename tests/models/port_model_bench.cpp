// Measures the general path's generation cost for one placement (not a test; prints JSON):
//   port_model_bench [HOST.net [SITES [CANDIDATE]]]
// default: specs/hosts/his_single_axle.net, R_Au,R_Al, "C | (R + I)" (mirrored: four sites).
// Symbolic derivation time, lowering and emission time, source size, operation count, and the
// compile time and library size of a cold JIT cache (a fresh temporary cache directory).
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "codegen/ir.h"
#include "codegen/models/port_generator.h"
#include "enumeration/placement.h"
#include "runtime/jit/compiled_library.h"

int main(int argc, char** argv) {
  using namespace hisnet;
  using clock = std::chrono::steady_clock;
  const std::string host_path =
      argc > 1 ? argv[1] : std::string(HISNET_SOURCE_DIR) + "/specs/hosts/his_single_axle.net";
  const auto sites = parse_element_list(argc > 2 ? argv[2] : "R_Au,R_Al");
  const SpNetwork candidate = parse_sp_network(argc > 3 ? argv[3] : "C | (R + I)");
  const SitePlacement p = place_at_sites(Netlist::read_file(host_path), sites, candidate);
  const std::string key = codegen::port_structure_key(p.netlist);

  const auto t0 = clock::now();
  const auto d = codegen::derive_port_model(p.netlist);
  const auto t1 = clock::now();
  const auto functions = codegen::port_functions(d);
  const std::string source = codegen::port_model_source(d, key);
  const auto t2 = clock::now();
  int operations = 0, jacobian_operations = 0;
  for (const auto& f : functions) {
    operations += codegen::stats(f.program).operations;
    if (f.jacobian) jacobian_operations += codegen::stats(f.jacobian->program).operations;
  }
  runtime::jit::JitOptions jit;
  jit.cache_dir =
      std::filesystem::temp_directory_path() / ("hisnet-port-bench-" + std::to_string(::getpid()));
  jit.symbol_prefix = codegen::port_symbol_prefix(key);
  const auto lib = runtime::jit::compile_and_load(source, jit);
  if (!lib.ok()) {
    std::cerr << lib.message() << "\n";
    return 1;
  }
  const auto& info = lib.value().info();
  const auto library_bytes = std::filesystem::file_size(info.library_path);
  std::filesystem::remove_all(jit.cache_dir);
  const auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  std::cout << "{\"sites\":" << p.sites.size() << ",\"pipelines\":" << d.operators.size()
            << ",\"deg_den\":" << d.operators[0].deg_den()
            << ",\"deg_num\":" << d.operators[0].deg_num()
            << ",\"derive_seconds\":" << seconds(t0, t1)
            << ",\"lower_emit_seconds\":" << seconds(t1, t2)
            << ",\"source_bytes\":" << source.size() << ",\"operations\":" << operations
            << ",\"jacobian_operations\":" << jacobian_operations
            << ",\"compile_seconds\":" << info.compile_seconds
            << ",\"library_bytes\":" << library_bytes << "}\n";
  return 0;
}
