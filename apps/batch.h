// Many runs as one batch (`topocover batch`, docs/batch.md): a manifest lists the runs
// (simulator runs and video evaluations, each with its command's options, or a
// matrix of them), each run writes its own folder, a run found complete is skipped,
// so a batch killed at any moment and started again finishes the rest; a failed run
// is recorded with its error and the others go on. The folders merge into one table.
#pragma once

#include "topocover/core/error.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace topocover::cli {

// The kinds of run a manifest may hold.
inline constexpr const char* kBatchKinds[] = {"sim", "floor", "trial", "calibrate",
                                              "evaluate"};

struct BatchRun {
  std::string id;          // the run's folder: KIND-HASH of its options
  std::string kind;        // sim, trial, calibrate, evaluate
  nlohmann::json options;  // the manifest's keys but `kind`, paths made absolute
  // The runs whose outputs it reads (an evaluation's `floor: calibrate:NAME`), by id.
  std::vector<std::string> needs;
};

struct BatchManifest {
  std::string source;  // the file
  std::vector<BatchRun> runs;
};

// YAML: `runs:` a list of runs, `matrix:` (also a list of) maps whose list values
// are crossed, each combination a run; both may appear. Each run has `kind:` and its
// command's options by name (docs/batch.md): unknown keys, values of the wrong type,
// a run without its required keys are errors naming the run (its place in the file)
// and the key. Relative paths are taken from the manifest's folder.
Result<BatchManifest> ReadBatchManifest(const std::string& path);

struct BatchOptions {
  std::string out_dir;
  int jobs = 1;  // runs at once
  // Run only the runs whose place k (0-based) in the manifest has k % count ==
  // index - 1: shard `index` of `count` (for array jobs on a cluster).
  int shard_index = 1, shard_count = 1;
  // Non-empty: run only the run of this id (a workflow engine's job; an error if the
  // manifest has none).
  std::string only_id;

  bool IsValid(std::string* error) const;
};

// The runs as a workflow engine needs them: [{"id", "kind", "inputs": [the files its
// options name], "needs": [the ids of the runs whose outputs it reads]}], in the
// manifest's order.
nlohmann::json ListRuns(const BatchManifest& manifest);

struct BatchSummary {
  int runs = 0;     // in this shard
  int skipped = 0;  // found complete
  int done = 0;
  int failed = 0;
  double seconds = 0;

  nlohmann::json ToJson() const;
  std::string BriefReport() const;
};

// Runs the manifest's runs of this shard into options.out_dir/ID/, `progress` given a
// line per run as it ends; first the calibrations its evaluations need (in any shard:
// each made in a folder of its own and renamed into place, so that two shards making
// one calibration leave one whole), then the rest. A run is complete once its folder has
// run.done.json (written last, by rename): its options, the suite's version, its seconds
// and its summary (sim's JSON, or evaluate's metrics.json). A run that fails leaves
// run.failed.json with its error; it and a run cut short (a folder without
// run.done.json) are run again the next time. Errors only for the options or the
// output folder.
Result<BatchSummary> RunBatch(const BatchManifest& manifest, const BatchOptions& options,
                              const std::function<void(const std::string&)>& progress);

// One row per run of the batch folders (complete or failed): id, kind, status,
// seconds, error, every option, and every number, string and bool at the top of its
// summary. Columns are the union over the rows, the fixed ones first, then options
// (`option.KEY`) and the summary's keys, each sorted; rows in id order.
struct BatchTable {
  std::vector<std::string> columns;
  std::vector<std::vector<nlohmann::json>> rows;  // null where a run has no value

  std::string Csv() const;
  nlohmann::json ToJson() const;  // an array of objects, one per row
};
Result<BatchTable> MergeBatchFolders(const std::vector<std::string>& dirs);

}  // namespace topocover::cli
