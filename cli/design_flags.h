#pragma once
/// \file
/// The flags `hisnet design` shares with the commands built on a design study (`hisnet pareto`):
/// the candidates and their placement, the vehicle, the search bounds, the load cases and the
/// search settings, parsed into a DesignRequest (design_request.h).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/design_request.h"
#include "cli/load_case_flags.h"

namespace hisnet::cli {

/// The flags that are text to be parsed into the request; every other flag is bound to its
/// field of the request directly.
struct DesignFlags {
  std::string vehicle;
  std::vector<std::string> set;
  std::vector<std::string> bound;
  LoadCaseFlags load;
  std::string local = "slsqp";
  std::string out = "hisnet-out";
  bool no_plots = false;
};

struct DesignCommand {
  DesignFlags flags;
  DesignRequest request;
};

/// The parsed flags into the request (the directly bound ones are there already).
DesignRequest request_from_flags(const DesignCommand& c);
/// --network, --elements, --host, --replace, --no-mirror, --values-per-site, --port-model,
/// --vehicle, --set, --bound.
void add_candidate_options(CLI::App* cmd, DesignCommand& c);
/// --threads, --seed, --budget, --bound-benchmark, the certificate's and the local solver's.
void add_search_options(CLI::App* cmd, DesignCommand& c);

}  // namespace hisnet::cli
