// topocover batch: a matrix of simulator runs, each run's summary the same as
// `topocover sim --json` of its options; a second start skips what is complete; a
// batch killed (SIGKILL) and started again ends with the table of an uninterrupted
// one; shards 1/2 and 2/2 together are the whole; a failed run is recorded and the
// others go on; a bad manifest is named.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

namespace topocover::testing {
namespace {

namespace fs = std::filesystem;

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("topocover_batch_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Dataset(const std::string& rel) {
  return (fs::path(TOPOCOVER_DATASETS_DIR) / rel).string();
}

void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

nlohmann::json Read(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// The merged table as JSON, without the runs' times (which differ from run to run).
nlohmann::json Merged(const std::vector<fs::path>& dirs, const fs::path& table) {
  std::string args = "batch merge";
  for (const fs::path& d : dirs) args += " " + d.string();
  const CliRun r = Topocover(args + " --out " + table.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  fs::path json = table;
  json.replace_extension(".json");
  nlohmann::json rows = Read(json);
  for (nlohmann::json& row : rows) row.erase("seconds");
  return rows;
}

// Two environments by two planners, and one run given alone.
std::string SmallManifest() {
  return "matrix:\n  kind: sim\n  env: [" + Dataset("environments/corridor_3.env") +
         ", " + Dataset("environments/wide_room_mm.env") +
         "]\n  planner: [topological, boustrophedon-oracle]\n"
         "runs:\n  - kind: sim\n    env: " +
         Dataset("environments/maze.env") + "\n    sensor_range: 3\n";
}

TEST(BatchCli, RunsTheMatrixAndEachRunIsSimsOwn) {
  const fs::path dir = Fresh("small");
  Write(dir / "m.yml", SmallManifest());
  const CliRun r = Topocover("batch " + (dir / "m.yml").string() + " --out " +
                             (dir / "out").string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("5 runs: 5 done now"), std::string::npos) << r.out;
  const nlohmann::json rows = Merged({dir / "out"}, dir / "table.csv");
  ASSERT_EQ(rows.size(), 5u);
  for (const nlohmann::json& row : rows) {
    EXPECT_EQ(row["status"], "done");
    // The same run by `topocover sim`: the same numbers.
    std::string args = "sim --json --env " + row["option.env"].get<std::string>();
    if (row["option.planner"].is_string())
      args += " --planner " + row["option.planner"].get<std::string>();
    if (row["option.sensor_range"].is_number())
      args += " --sensor-range " + row["option.sensor_range"].dump();
    const CliRun sim = Topocover(args, false);
    ASSERT_EQ(sim.exit_code, 0);
    const nlohmann::json j = nlohmann::json::parse(sim.out);
    for (const char* key : {"C", "L", "path_length", "turns", "strips", "planner"})
      EXPECT_EQ(row[key], j[key]) << key << " of " << row["id"];
  }
  // The CSV has a header and a line per run.
  std::ifstream csv(dir / "table.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("id,kind,status,seconds,error,option.env", 0), 0u) << header;
  // Started again: everything is found complete.
  const CliRun again =
      Topocover("batch " + (dir / "m.yml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("0 done now, 5 found complete"), std::string::npos)
      << again.out;
}

TEST(BatchCli, KilledAndStartedAgainItEndsAsAnUninterruptedBatch) {
  const fs::path dir = Fresh("kill");
  // Twelve runs of a tenth of a second or so each.
  Write(dir / "m.yml",
        "matrix:\n  kind: sim\n  map: " + Dataset("floorplans/office_a_furnitures.png") +
            "\n  cell_size: 0.3\n  planner: random-bounce\n"
            "  max_steps: 60000\n  seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]\n");
  const fs::path killed = dir / "killed";
  const pid_t pid = fork();
  if (pid == 0) {
    execl(TOPOCOVER_BINARY, TOPOCOVER_BINARY, "batch", (dir / "m.yml").c_str(), "--out",
          killed.c_str(), "--jobs", "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once a few runs are complete, in the middle of another.
  auto done = [&] {
    int n = 0;
    std::error_code ec;
    if (!fs::exists(killed)) return 0;
    for (const auto& e : fs::directory_iterator(killed, ec))
      n += fs::exists(e.path() / "run.done.json");
    return n;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (done() < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch ended before it was killed";
  const int before = done();
  ASSERT_GE(before, 3);
  ASSERT_LT(before, 12);
  const CliRun resumed =
      Topocover("batch " + (dir / "m.yml").string() + " --out " + killed.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find(std::to_string(before) + " found complete"),
            std::string::npos)
      << resumed.out;
  const CliRun whole = Topocover("batch " + (dir / "m.yml").string() + " --out " +
                                 (dir / "whole").string() + " --jobs 2");
  ASSERT_EQ(whole.exit_code, 0) << whole.out;
  EXPECT_EQ(Merged({killed}, dir / "killed.csv"),
            Merged({dir / "whole"}, dir / "whole.csv"));
}

TEST(BatchCli, TwoShardsMakeTheWhole) {
  const fs::path dir = Fresh("shards");
  Write(dir / "m.yml", SmallManifest());
  const std::string m = (dir / "m.yml").string();
  for (const char* shard : {"1/2", "2/2"}) {
    const CliRun r = Topocover("batch " + m + " --out " + (dir / "sharded").string() +
                               " --shard " + shard);
    ASSERT_EQ(r.exit_code, 0) << r.out;
  }
  ASSERT_EQ(Topocover("batch " + m + " --out " + (dir / "whole").string()).exit_code, 0);
  EXPECT_EQ(Merged({dir / "sharded"}, dir / "s.csv"),
            Merged({dir / "whole"}, dir / "w.csv"));
  // Shard 1 of 2 alone: the runs at places 0, 2 and 4.
  const CliRun one =
      Topocover("batch " + m + " --out " + (dir / "one").string() + " --shard 1/2");
  EXPECT_NE(one.out.find("3 runs"), std::string::npos) << one.out;
  EXPECT_EQ(Topocover("batch " + m + " --out x --shard 3/2").exit_code, 2);
  EXPECT_EQ(Topocover("batch " + m + " --out x --shard half").exit_code, 2);
}

TEST(BatchCli, AFailedRunIsRecordedAndTheOthersGoOn) {
  const fs::path dir = Fresh("failed");
  Write(dir / "m.yml",
        "runs:\n  - kind: sim\n    env: no_such.env\n  - kind: sim\n    env: " +
            Dataset("environments/corridor_3.env") + "\n");
  const CliRun r =
      Topocover("batch " + (dir / "m.yml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("1 done now, 0 found complete, 1 failed"), std::string::npos)
      << r.out;
  const nlohmann::json rows = Merged({dir / "out"}, dir / "t.csv");
  ASSERT_EQ(rows.size(), 2u);
  int failed = 0;
  for (const nlohmann::json& row : rows) {
    if (row["status"] == "failed") {
      ++failed;
      EXPECT_NE(row["error"].get<std::string>().find("no_such.env"), std::string::npos);
    }
  }
  EXPECT_EQ(failed, 1);
}

TEST(BatchCli, AnEvaluateRunIsTheEvaluateCommandsOwn) {
  const fs::path dir = Fresh("evaluate");
  const std::string arena = Dataset("arenas/khepera_box_cylinder.env");
  ASSERT_EQ(Topocover("calibrate floor --points " +
                      Dataset("overhead-arena/calibrationPoints.xml") + " --out " +
                      (dir / "floor.yml").string())
                .exit_code,
            0);
  ASSERT_EQ(Topocover("render --truth " + Dataset("trials/box_cylinder/truth.csv") +
                      " --floor " + (dir / "floor.yml").string() + " --background " +
                      Dataset("overhead-arena/background.png") + " --arena " + arena +
                      " --fps 5 --out " + (dir / "trial.avi").string())
                .exit_code,
            0);
  // Paths relative to the manifest's folder; the floor made by a calibrate run of the
  // same points, which the evaluation waits for.
  Write(dir / "m.yml",
        "runs:\n  - kind: evaluate\n    video: trial.avi\n    floor: calibrate:overhead\n"
        "    arena: " +
            arena +
            "\n    resamples: 10\n  - kind: calibrate\n    name: overhead\n"
            "    points: " +
            Dataset("overhead-arena/calibrationPoints.xml") + "\n");
  const CliRun r =
      Topocover("batch " + (dir / "m.yml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  nlohmann::json rows = Merged({dir / "out"}, dir / "t.csv");
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0]["kind"], "calibrate");  // ids sort the calibration first
  rows.erase(rows.begin());
  const CliRun e =
      Topocover("evaluate " + (dir / "trial.avi").string() + " --floor " +
                    (dir / "floor.yml").string() + " --arena " + arena +
                    " --resamples 10 --json --out " + (dir / "direct").string(),
                false);
  ASSERT_EQ(e.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(e.out);
  for (const char* key : {"C", "L", "path_length_mm", "turns", "tracked"})
    EXPECT_EQ(rows[0][key], j[key]) << key;
  EXPECT_TRUE(fs::exists(dir / "out" / rows[0]["id"].get<std::string>() / "report.html"));
}

TEST(BatchCli, ATrialRunIsAnEmulatedTrialWithItsTruth) {
  const fs::path dir = Fresh("trial");
  const std::string arena = Dataset("arenas/khepera_box_cylinder.env");
  Write(dir / "m.yml", "runs:\n  - kind: trial\n    arena: " + arena + "\n    seed: 1\n");
  const CliRun r =
      Topocover("batch " + (dir / "m.yml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json rows = Merged({dir / "out"}, dir / "t.csv");
  ASSERT_EQ(rows.size(), 1u);
  const nlohmann::json& row = rows[0];
  EXPECT_EQ(row["reason"], "coverage complete");
  EXPECT_EQ(row["metrics_source"], "odometry");
  // The truth's C and L as `topocover metrics --truth` measures them, and as the
  // recorded trial of seed 1 (apps/khepera_cli) has them.
  const fs::path truth = dir / "out" / row["id"].get<std::string>() / "truth.csv";
  const CliRun m = Topocover(
      "metrics --truth " + truth.string() + " --arena " + arena + " --json", false);
  ASSERT_EQ(m.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(m.out);
  EXPECT_EQ(row["truth_C"], j["C"]);
  EXPECT_EQ(row["truth_L"], j["L"]);
  EXPECT_NEAR(row["truth_C"].get<double>(), 0.9149, 1e-4);
  EXPECT_NEAR(row["C"].get<double>(), row["truth_C"].get<double>(), 0.003);
}

TEST(BatchCli, ABadManifestIsNamed) {
  const fs::path dir = Fresh("bad");
  auto refused = [&](const std::string& text, const std::string& named) {
    Write(dir / "m.yml", text);
    const CliRun r = Topocover("batch " + (dir / "m.yml").string() + " --out " +
                               (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_NE(r.out.find(named), std::string::npos) << r.out;
  };
  refused("runs:\n  - kind: sim\n    planer: topological\n", "'planer' is not an option");
  refused("runs:\n  - kind: sim\n    seed: two\n", "'seed': expected a whole number");
  refused("runs:\n  - kind: flight\n", "kind 'flight'");
  refused("runs:\n  - env: a.env\n", "no 'kind'");
  refused("runs:\n  - kind: evaluate\n    video: a.avi\n", "needs 'floor'");
  refused("matrix:\n  kind: sim\n  seed: []\n", "lists no values");
  refused("runz: []\n", "'runz' is not a manifest's key");
  refused(
      "runs:\n  - kind: evaluate\n    video: a.avi\n    floor: calibrate:nope\n"
      "    arena: a.env\n",
      "no calibrate run of that name");
  refused("runs: [\n", "not YAML");
  EXPECT_EQ(Topocover("batch /nonexistent.yml --out x").exit_code, 2);
}

}  // namespace
}  // namespace topocover::testing
