#pragma once
/// \file
/// Runs a validated `hisnet design` request: the network stage (the candidates, the study with
/// its resumable run log, a progress bar), its outputs (design_outputs.h), then the optional
/// stages. A failing optional stage leaves the network stage's report in place and says which
/// stage failed.

#include <functional>

#include <nlohmann/json.hpp>

#include "cli/design_request.h"
#include "cli/physical_stage.h"

namespace hisnet::cli {

/// The optional stages, replaceable (tests make one fail).
struct DesignStages {
  std::function<nlohmann::json(const PhysicalStageRequest&)> physical =
      run_physical_stage_for_design;
};

/// Validates `request` (DesignRequest::validate) and runs it holding the lock of the output
/// folder (support::FolderLock: a second run on the same folder is refused at once with a
/// UserError); prints the ranked table (or, with request.json, report.json) on stdout.
void run_design_request(const DesignRequest& request, const DesignStages& stages = {});

}  // namespace hisnet::cli
