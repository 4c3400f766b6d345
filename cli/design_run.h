#pragma once
/// \file
/// Runs a validated `hisnet design` request: the network stage (the candidates, the study with
/// its resumable run log, a progress bar), its outputs (design_outputs.h), then the optional
/// stages. A failing optional stage leaves the network stage's report in place and says which
/// stage failed.

#include <functional>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/design_request.h"
#include "cli/physical_stage.h"
#include "runtime/models/network_model.h"
#include "study/design_study.h"
#include "support/folder_lock.h"

namespace hisnet::cli {

/// The optional stages, replaceable (tests make one fail).
struct DesignStages {
  std::function<nlohmann::json(const PhysicalStageRequest&)> physical =
      run_physical_stage_for_design;
};

/// The network stage alone: the study over `candidates` against `benchmark`, resuming from (and
/// appending to) request.out/runs.jsonl (deleted first with request.fresh), with a progress
/// bar on stderr (none with request.json). The caller holds the folder's lock.
study::DesignReport run_network_stage(const DesignRequest& request,
                                      const runtime::NetworkModel& benchmark,
                                      const std::vector<study::DesignCandidate>& candidates);

/// A network stage run in its output folder, for the commands built on a study (pareto, bound):
/// the candidates with their limit links, the benchmark, the study's report, and the folder's
/// lock, held while the caller writes its own outputs.
struct FolderStudy {
  std::vector<study::DesignCandidate> candidates;
  runtime::NetworkModel benchmark;
  study::DesignReport report;
  support::FolderLock lock;
};

/// The candidates and the benchmark of `request`, then, on the coordinator, the writable and
/// locked output folder (a UserError naming --out otherwise) and run_network_stage. On an MPI
/// worker rank: its share of the study, and nothing (the caller stops).
std::optional<FolderStudy> run_study_in_folder(const DesignRequest& request);

/// Validates `request` (DesignRequest::validate) and runs it holding the lock of the output
/// folder (support::FolderLock: a second run on the same folder is refused at once with a
/// UserError); prints the ranked table (or, with request.json, report.json) on stdout.
void run_design_request(const DesignRequest& request, const DesignStages& stages = {});

}  // namespace hisnet::cli
