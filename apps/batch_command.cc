// topocover batch: a manifest's runs, each in its own folder, resumable and sharded;
// topocover batch merge: the folders as one table.
#include "topocover/core/json_text.h"
#include "topocover/core/text_file.h"

#include "batch.h"
#include "cli.h"
#include "progress.h"
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace topocover::cli {
namespace {

struct BatchArgs {
  std::string manifest;
  BatchOptions options;
  std::string shard = "1/1";
  bool list = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
};

int Fail(int code, const std::string& m) {
  std::cerr << "topocover batch: " << m << "\n";
  return code;
}

int RunBatchCommand(BatchArgs a) {
  int i = 0, n = 0;
  char end = 0;
  if (std::sscanf(a.shard.c_str(), "%d/%d%c", &i, &n, &end) != 2)
    return Fail(kExitBadInput,
                "--shard: expected i/N (such as 1/4), got '" + a.shard + "'");
  a.options.shard_index = i;
  a.options.shard_count = n;
  if (std::string why; !a.options.IsValid(&why)) return Fail(kExitBadInput, why);
  Result<BatchManifest> manifest = ReadBatchManifest(a.manifest);
  if (!manifest) return Fail(kExitBadInput, manifest.error().ToString());
  if (a.list) {
    std::cout << JsonText(ListRuns(*manifest), 2) << "\n";
    return kExitOk;
  }
  Result<BatchSummary> s = RunBatch(*manifest, a.options, [](const std::string& line) {
    std::cerr << line << std::endl;
  });
  if (!s) {
    const bool id = s.error().message.rfind("no run of id", 0) == 0;
    return Fail(id ? kExitBadInput : kExitFailure,
                (id ? "--run: " : "--out: ") + s.error().ToString());
  }
  std::cout << s->BriefReport();
  return s->failed > 0 ? kExitFailure : kExitOk;
}

int RunMergeCommand(const BatchArgs& a) {
  Result<BatchTable> t = MergeBatchFolders(a.merge_dirs);
  if (!t) return Fail(kExitBadInput, t.error().ToString());
  std::filesystem::path csv(a.merge_out);
  std::filesystem::path json = csv;
  json.replace_extension(".json");
  if (Status s = WriteTextFile(csv.string(), t->Csv()); !s)
    return Fail(kExitFailure, "--out: " + s.error().ToString());
  if (Status s = WriteTextFile(json.string(), JsonText(t->ToJson(), 2) + "\n"); !s)
    return Fail(kExitFailure, "--out: " + s.error().ToString());
  fmt::print("topocover batch merge: {} runs into {} and {}\n", t->rows.size(),
             csv.string(), json.string());
  return kExitOk;
}

}  // namespace

Runner AddBatchCommand(CLI::App& app) {
  auto a = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Run a manifest's runs (sim, evaluate), each in its own folder; a run found "
      "complete is skipped, so a batch stopped at any moment and started again "
      "finishes the rest (docs/batch.md)");
  cmd->add_option("manifest", a->manifest, "The manifest (YAML: runs:, matrix:)");
  cmd->add_option("--out", a->options.out_dir, "Folder for the runs' folders");
  cmd->add_option("--jobs", a->options.jobs, "Runs at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--shard", a->shard,
                  "Run shard i of N only (i/N): the runs at places k with k % N = i - 1")
      ->capture_default_str();
  cmd->add_option("--run", a->options.only_id,
                  "Run only the run of this id (a workflow engine's job; see --list)");
  cmd->add_flag("--list", a->list,
                "Print the manifest's runs as JSON (id, kind, the files each reads) and "
                "run nothing");
  CLI::App* merge = cmd->add_subcommand(
      "merge", "Join batch folders into one table: TABLE.csv and TABLE.json");
  merge->add_option("dirs", a->merge_dirs, "Batch folders")->required();
  merge->add_option("--out", a->merge_out, "The table's CSV (the JSON beside it)")
      ->required();
  return [a, cmd, merge]() {
    if (merge->parsed()) return RunMergeCommand(*a);
    if (a->list && !a->manifest.empty() && a->options.out_dir.empty())
      a->options.out_dir = ".";
    if (a->manifest.empty() || a->options.out_dir.empty())
      return Fail(
          kExitBadInput,
          "give the manifest and --out DIR (or: batch merge DIR... --out TABLE.csv)");
    return RunBatchCommand(*a);
  };
}

}  // namespace topocover::cli
