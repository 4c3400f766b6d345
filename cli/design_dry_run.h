#pragma once
/// \file
/// `hisnet design --dry-run`: sizes a study before it is run (e.g. before a cluster job is
/// submitted) and writes nothing: the candidates and their families, how many models would be
/// compiled (neither built in nor in the cache), and an estimate of the study's CPU time from
/// a few candidates actually optimised with the request's settings. docs/DESIGN.md, "Dry run",
/// gives the model of the estimate.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/design_request.h"

namespace hisnet::cli {

/// One candidate optimised to time it.
struct DryRunSample {
  std::string id;
  std::size_t variables = 0;
  double cpu_seconds = 0.0;
};

/// What a dry run found.
struct DryRunEstimate {
  std::string elements;  ///< the content, or "--network"
  std::size_t candidates = 0;
  std::size_t families = 0;  ///< distinct family marks (0 for --network candidates)
  std::size_t members = 0;   ///< candidates that are not their family's representative
  std::size_t models_to_compile = 0;
  /// Candidates (and the optimised benchmark) with a verified result in OUT/runs.jsonl: left out
  /// of the weights and the samples below, which cover what is left to optimise.
  std::size_t stored = 0;
  bool benchmark_stored = false;
  std::vector<DryRunSample> samples;
  /// CPU seconds per unit of a candidate's weight 300 + 250 n (n variables): the mean over the
  /// samples, and their smallest and largest.
  double rate = 0.0, rate_low = 0.0, rate_high = 0.0;
  /// Sum of the job weights of what is left: every job (a family member optimised on its own, as it
  /// is when it cannot realise its representative's optimum), and without the family members (each
  /// realising its representative's optimum for about one evaluation).
  double weight = 0.0, weight_without_members = 0.0;
  /// CPU seconds: rate x weight (the estimate, members optimised), from rate_low x
  /// weight_without_members to rate_high x weight.
  double cpu_seconds = 0.0, cpu_low = 0.0, cpu_high = 0.0;
  int threads = 1;  ///< the request's threads (0 resolved to the cores)

  nlohmann::ordered_json to_json() const;
  std::string to_text() const;
};

/// The weight of a job of n variables: the evaluations its start sets cost at most by default
/// (the study's own scheduling weight, study/design_study.cpp).
double job_weight(std::size_t variables);

/// The candidates whose time stands for the others: up to `count` family representatives
/// spread over the variable counts (the fewest, the middle, the most, ...), as indices.
std::vector<std::size_t> sample_indices(const std::vector<std::size_t>& variables,
                                        const std::vector<char>& representative, std::size_t count);

/// Runs the dry run of a validated request (on rank 0 only under mpirun) and returns it;
/// nothing is written anywhere (no OUT folder, no lock, no runs.jsonl).
DryRunEstimate dry_run_design(const DesignRequest& request, std::size_t samples = 3);

}  // namespace hisnet::cli
