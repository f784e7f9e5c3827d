// Carrying out one run of a batch by its kind (sim, trial, calibrate, evaluate), in its
// folder `dir` of the batch's `out_dir`: its summary, or its error.
#pragma once

#include "topocover/core/error.h"

#include "batch.h"
#include <nlohmann/json.hpp>

#include <filesystem>

namespace topocover::cli {

Result<nlohmann::json> RunOneOfBatch(const BatchRun& run,
                                     const std::filesystem::path& dir,
                                     const std::filesystem::path& out_dir);

}  // namespace topocover::cli
