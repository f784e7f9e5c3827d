#include "batch.h"

#include "topocover/core/json_text.h"
#include "topocover/core/text_file.h"
#include "topocover/core/version.h"

#include "batch_kinds.h"
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>

namespace topocover::cli {
namespace {

namespace fs = std::filesystem;

Status WriteAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  if (Status s = WriteTextFile(tmp.string(), text); !s) return s;
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) return Error{"cannot rename into place: " + ec.message(), path.string()};
  return OkStatus();
}

}  // namespace

bool BatchOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (out_dir.empty()) return fail("the output folder must be named");
  if (jobs < 1 || jobs > 256) return fail("jobs must be 1 to 256");
  if (shard_count < 1 || shard_index < 1 || shard_index > shard_count)
    return fail(fmt::format("shard {}/{}: expected i/N with 1 <= i <= N", shard_index,
                            shard_count));
  return true;
}

nlohmann::json BatchSummary::ToJson() const {
  return {{"runs", runs},
          {"skipped", skipped},
          {"done", done},
          {"failed", failed},
          {"seconds", seconds}};
}

std::string BatchSummary::BriefReport() const {
  return fmt::format(
      "topocover batch: {} runs: {} done now, {} found complete, {} failed ({:.1f} s)\n",
      runs, done, skipped, failed, seconds);
}

Result<BatchSummary> RunBatch(const BatchManifest& manifest, const BatchOptions& options,
                              const std::function<void(const std::string&)>& progress) {
  if (std::string why; !options.IsValid(&why)) return Error{why, ""};
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) return Error{"cannot create the folder: " + ec.message(), options.out_dir};
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<const BatchRun*> mine;
  for (std::size_t k = 0; k < manifest.runs.size(); ++k) {
    const bool in_shard =
        static_cast<int>(k % static_cast<std::size_t>(options.shard_count)) ==
        options.shard_index - 1;
    const bool wanted =
        options.only_id.empty() ? in_shard : manifest.runs[k].id == options.only_id;
    if (wanted) mine.push_back(&manifest.runs[k]);
  }
  if (!options.only_id.empty() && mine.empty())
    return Error{"no run of id " + options.only_id + " in the manifest", manifest.source};
  // First the calibrations: this shard's, and those its evaluations need.
  std::set<std::string> needed;
  for (const BatchRun* r : mine) needed.insert(r->needs.begin(), r->needs.end());
  std::vector<const BatchRun*> first, then;
  for (const BatchRun* r : mine) (r->kind == "calibrate" ? first : then).push_back(r);
  for (const BatchRun& r : manifest.runs) {
    if (needed.count(r.id) && std::find(first.begin(), first.end(), &r) == first.end())
      first.push_back(&r);
  }
  // With --run, the calibration an evaluation needs must be complete already (the
  // workflow engine ran it as its own job).
  if (!options.only_id.empty()) {
    for (const std::string& id : needed) {
      if (!fs::exists(fs::path(options.out_dir) / id / "run.done.json"))
        return Error{"its calibration " + id + " is not complete", options.only_id};
    }
    first.erase(
        std::remove_if(first.begin(), first.end(),
                       [&](const BatchRun* r) { return needed.count(r->id) > 0; }),
        first.end());
  }
  BatchSummary summary;
  summary.runs = static_cast<int>(first.size() + then.size());
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  int ended = 0;
  auto note = [&](const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex);
    ++ended;
    if (progress) progress(fmt::format("[{}/{}] {}", ended, summary.runs, line));
  };
  const std::vector<const BatchRun*>* queue = &first;
  auto work = [&] {
    for (std::size_t k = next++; k < queue->size(); k = next++) {
      const BatchRun& run = *(*queue)[k];
      const fs::path final_dir = fs::path(options.out_dir) / run.id;
      // A calibration is made in a folder of its own and renamed into place: two
      // shards may make the same one at once.
      const fs::path dir =
          run.kind == "calibrate"
              ? fs::path(options.out_dir) /
                    fmt::format(".{}.{}.{}", run.id, getpid(),
                                std::hash<std::thread::id>{}(std::this_thread::get_id()))
              : final_dir;
      if (fs::exists(final_dir / "run.done.json")) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          ++summary.skipped;
        }
        note(run.id + " found complete");
        continue;
      }
      // A folder cut short (killed) or failed before is made again from nothing.
      std::error_code rm;
      fs::remove_all(dir, rm);
      fs::create_directories(dir, rm);
      const auto start = std::chrono::steady_clock::now();
      Result<nlohmann::json> result =
          rm ? Result<nlohmann::json>(
                   Error{"cannot create the folder: " + rm.message(), dir.string()})
             : RunOneOfBatch(run, dir, options.out_dir);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      nlohmann::json record = {{"id", run.id},
                               {"kind", run.kind},
                               {"options", run.options},
                               {"suite_version", std::string(kSuiteVersion)},
                               {"seconds", seconds}};
      if (result) {
        record["status"] = "done";
        record["summary"] = std::move(*result);
        if (Status s = WriteAtomically(dir / "run.done.json", JsonText(record, 2) + "\n");
            !s) {
          result = s.error();
        }
        if (result && dir != final_dir) {
          std::error_code mv;
          fs::remove_all(final_dir, mv);  // a failed or cut-short one before
          fs::rename(dir, final_dir, mv);
          if (mv) fs::remove_all(dir, mv);  // another shard's is in place: it is the same
        }
      }
      if (!result) {
        record["status"] = "failed";
        record["error"] = result.error().ToString();
        if (dir != final_dir) {
          std::error_code mv;
          fs::remove_all(dir, mv);
          fs::create_directories(final_dir, mv);
        }
        (void)WriteAtomically(final_dir / "run.failed.json", JsonText(record, 2) + "\n");
      }
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++(result ? summary.done : summary.failed);
      }
      note(result ? fmt::format("{} done ({:.1f} s)", run.id, seconds)
                  : fmt::format("{} FAILED: {}", run.id, result.error().ToString()));
    }
  };
  for (const auto* phase : {&first, &then}) {
    queue = phase;
    next = 0;
    std::vector<std::thread> pool;
    const int threads = std::min<int>(options.jobs, static_cast<int>(phase->size()));
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
  }
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace topocover::cli
