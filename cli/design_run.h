#pragma once
/// \file
/// Runs a validated `hisnet design` request: the network stage (the candidates, the study with
/// its resumable run log, a progress bar), its outputs (design_outputs.h), then the optional
/// stages. A failing optional stage leaves the network stage's report in place and says which
/// stage failed.

#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/design_request.h"
#include "cli/physical_stage.h"
#include "runtime/models/network_model.h"
#include "study/design_study.h"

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

/// Validates `request` (DesignRequest::validate) and runs it holding the lock of the output
/// folder (support::FolderLock: a second run on the same folder is refused at once with a
/// UserError); prints the ranked table (or, with request.json, report.json) on stdout.
void run_design_request(const DesignRequest& request, const DesignStages& stages = {});

}  // namespace hisnet::cli
