// Crash-safe outputs: each writer run once to the end, then 20 times killed with
// SIGKILL at a seeded moment within its run; every file it writes is, after each
// kill, absent, the previous complete file or the new one: JSON that parses, PNG that
// decodes, CSV whose every line is whole, YAML that reads, HTML that ends. Never torn.
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

namespace {

namespace fs = std::filesystem;
using topocover::testing::Topocover;

const fs::path kDatasets = TOPOCOVER_DATASETS_DIR;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Why the file is not a whole file of its kind (empty: it is whole).
std::string WhatIsWrong(const fs::path& p) {
  const std::string ext = p.extension().string(), text = Read(p);
  if (text.empty()) return "empty";
  if (ext == ".json") {
    return nlohmann::json::accept(text) ? "" : "JSON that does not parse";
  }
  if (ext == ".png")
    return cv::imread(p.string()).empty() ? "PNG that does not decode" : "";
  if (ext == ".csv" || ext == ".tum") {
    if (text.back() != '\n') return "a last line cut short";
    if (ext == ".csv") {
      std::istringstream lines(text);
      std::string header, line;
      std::getline(lines, header);
      const auto commas = std::count(header.begin(), header.end(), ',');
      while (std::getline(lines, line)) {
        if (std::count(line.begin(), line.end(), ',') != commas) return "a row cut short";
      }
    }
    return "";
  }
  if (ext == ".yml") {
    cv::FileStorage fs(p.string(), cv::FileStorage::READ);
    return fs.isOpened() && !fs["model"].empty() ? "" : "YAML that does not read";
  }
  if (ext == ".html") {
    return text.find("</html>") != std::string::npos ? "" : "HTML cut short";
  }
  return "";
}

// Starts `args` on the binary and returns its process id.
pid_t Start(const std::string& args) {
  const std::string command =
      "exec " + std::string(TOPOCOVER_BINARY) + " " + args + " >/dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// The writer once to the end (its files and its time), then killed 20 times at
// seeded moments within that time; after each kill every file is checked.
void KillRepeatedly(const std::string& name, const std::string& args,
                    const std::vector<fs::path>& files) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto full = Topocover(args);
  ASSERT_EQ(full.exit_code, 0) << full.out;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const fs::path& f : files) {
    ASSERT_TRUE(fs::exists(f)) << f;
    ASSERT_EQ(WhatIsWrong(f), "") << f;
  }
  std::mt19937 rng(std::hash<std::string>{}(name)&0xffff);
  std::uniform_real_distribution<double> when(0.0, seconds);
  int killed_running = 0;
  for (int k = 0; k < 20; ++k) {
    const double at = when(rng);
    const pid_t pid = Start(args);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    killed_running += WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL ? 1 : 0;
    for (const fs::path& f : files) {
      if (!fs::exists(f)) continue;
      EXPECT_EQ(WhatIsWrong(f), "") << name << ": " << f << " after a kill at " << at
                                    << " s of " << seconds << " s (try " << k << ")";
    }
  }
  std::printf("%s: %.2f s a run, %d of 20 kills while running\n", name.c_str(), seconds,
              killed_running);
}

class CrashSafe : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("topocover_crash_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path dir_;
};

TEST_F(CrashSafe, TheSimulatorsRunFolder) {
  const fs::path out = dir_ / "run";
  KillRepeatedly(
      "sim", "sim --out " + out.string(),
      {out / "run.json", out / "world.png", out / "map.png", out / "report.html"});
}

TEST_F(CrashSafe, TheFloorCalibration) {
  const fs::path out = dir_ / "floor.yml";
  KillRepeatedly("calibrate floor",
                 "calibrate floor --points " +
                     (kDatasets / "overhead-arena" / "calibrationPoints.xml").string() +
                     " --out " + out.string(),
                 {out});
}

TEST_F(CrashSafe, TheMetricsOfATruthAndTheEvaluationOfAVideo) {
  const fs::path metrics = dir_ / "metrics";
  const std::string arena = (kDatasets / "arenas" / "khepera_box_cylinder.env").string();
  KillRepeatedly("metrics",
                 "metrics --truth " +
                     (kDatasets / "trials" / "box_cylinder" / "truth.csv").string() +
                     " --arena " + arena + " --out " + metrics.string(),
                 {metrics / "path_composite.png", metrics / "heat_map.png"});
  // A short trial's video (the first 20 s of the regression trial's truth).
  const fs::path floor = dir_ / "floor.yml", truth = dir_ / "truth.csv";
  ASSERT_EQ(Topocover("calibrate floor --points " +
                      (kDatasets / "overhead-arena" / "calibrationPoints.xml").string() +
                      " --out " + floor.string())
                .exit_code,
            0);
  {
    std::ifstream in(kDatasets / "trials" / "box_cylinder" / "truth.csv");
    std::ofstream out(truth);
    std::string line;
    std::getline(in, line);
    out << line << '\n';
    while (std::getline(in, line) && std::stod(line.substr(0, line.find(','))) <= 20)
      out << line << '\n';
  }
  const fs::path video = dir_ / "trial.avi";
  ASSERT_EQ(Topocover("render --truth " + truth.string() + " --floor " + floor.string() +
                      " --background " +
                      (kDatasets / "overhead-arena" / "background.png").string() +
                      " --arena " + arena + " --fps 10 --out " + video.string())
                .exit_code,
            0);
  const fs::path track = dir_ / "track";
  KillRepeatedly("track",
                 "track " + video.string() + " --floor " + floor.string() + " --out " +
                     track.string(),
                 {track / "path.csv", track / "path.tum"});
  const fs::path eval = dir_ / "eval";
  KillRepeatedly("evaluate",
                 "evaluate " + video.string() + " --floor " + floor.string() +
                     " --arena " + arena + " --visible-only --resamples 10 --out " +
                     eval.string(),
                 {eval / "metrics.json", eval / "path.csv", eval / "path_composite.png",
                  eval / "appearance_composite.png", eval / "disagreement.png",
                  eval / "heat_map.png", eval / "report.html"});
}

}  // namespace
