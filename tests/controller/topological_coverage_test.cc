// The topological controller on the grid simulator. The controller sees only the
// Robot interface; these tests hold the simulator's ground truth against it.
#include "topocover/controller/topological_coverage.h"

#include "topocover/controller/boustrophedon_oracle.h"
#include "topocover/environment/default_environment.h"
#include "topocover/environment/environment_format.h"
#include "topocover/gridworld/occupancy_image.h"
#include "topocover/gridworld/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace topocover {
namespace {

namespace fs = std::filesystem;

GridWorld Load(const fs::path& file) {
  Result<Environment> env = LoadEnvironmentFile(file.string());
  EXPECT_TRUE(env.ok()) << env.error().ToString();
  Result<GridWorld> w = GridWorld::Create(*Rasterize(*env));
  EXPECT_TRUE(w.ok());
  return std::move(*w);
}

GridWorld FromText(std::string_view text) {
  Result<Environment> env = ParseEnvironment(text, "test.env");
  EXPECT_TRUE(env.ok()) << env.error().ToString();
  Result<GridWorld> w = GridWorld::Create(*Rasterize(*env));
  EXPECT_TRUE(w.ok());
  return std::move(*w);
}

std::vector<fs::path> Environments() {
  std::vector<fs::path> files;
  for (const auto& e :
       fs::directory_iterator(fs::path(TOPOCOVER_DATASETS_DIR) / "environments")) {
    if (e.path().extension() == ".env") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

struct CoverRun {
  SimulationResult result;
  TopologicalCoverageSummary summary;
  std::size_t nodes = 0;
  std::vector<ControllerLogEntry> log;
};

CoverRun Cover(const GridWorld& world, double range = 10.0) {
  SimRobotOptions ro;
  ro.sensor_range_cells = range;
  SimRobot robot(world, ro);
  TopologicalCoverage controller;
  CoverRun run;
  run.result = RunSimulation(world, controller, robot);
  run.summary = controller.summary();
  run.nodes = controller.map().NodeCount();
  run.log = controller.log();
  return run;
}

void ExpectComplete(const CoverRun& run, const std::string& name) {
  const CoverageStats& s = run.result.stats;
  EXPECT_EQ(s.never, 0) << name << ": " << s.never << " of " << s.cells_reachable
                        << " missed";
  EXPECT_EQ(s.bumps, 0) << name;
  EXPECT_TRUE(run.result.finished) << name << ": " << run.result.failure;
  EXPECT_FALSE(run.result.failed) << name << ": " << run.result.failure;
}

// Range 10 is the thesis's default; range 3 the shortest at which a robot still
// sees every cell that decides whether its next move keeps clearance.
class AtSensorRange : public ::testing::TestWithParam<double> {};

TEST_P(AtSensorRange, CoversEveryDatasetEnvironmentCompletelyWithoutBumps) {
  std::vector<double> ls;
  for (const fs::path& f : Environments()) {
    const CoverRun run = Cover(Load(f), GetParam());
    ExpectComplete(run, f.filename().string());
    ls.push_back(*run.result.stats.metrics.l);
  }
  std::sort(ls.begin(), ls.end());
  const double median = 0.5 * (ls[ls.size() / 2] + ls[(ls.size() - 1) / 2]);
  // Measured 1.059 at range 10, 1.093 at range 3 (docs/results.md).
  EXPECT_LE(median, 1.10);
}

TEST_P(AtSensorRange, CoversTheFloorPlansAtThirtyCentimetreCells) {
  OccupancyImageOptions o;
  o.cell_size_m = 0.3;
  for (const char* name : {"lab_ipa.png", "Freiburg52_scan.png", "lab_c_scan.png",
                           "office_a_furnitures.png"}) {
    Result<WorldMap> map = LoadOccupancyImage(
        (fs::path(TOPOCOVER_DATASETS_DIR) / "floorplans" / name).string(), o);
    ASSERT_TRUE(map.ok());
    Result<GridWorld> world = GridWorld::Create(std::move(*map));
    ASSERT_TRUE(world.ok());
    ExpectComplete(Cover(*world, GetParam()), name);
  }
}

INSTANTIATE_TEST_SUITE_P(TenAndThreeCells, AtSensorRange, ::testing::Values(10.0, 3.0));

TEST(TopologicalCoverage, AnEmptyRoomIsOnePerfectZigzag) {
  const CoverRun run = Cover(FromText("size 20 12\n"));
  ExpectComplete(run, "empty");
  EXPECT_DOUBLE_EQ(*run.result.stats.metrics.l, 1.0);
  EXPECT_EQ(run.summary.travels, 1);  // only the final search that finds nothing
  EXPECT_EQ(run.summary.splits + run.summary.merges, 0);
}

TEST(TopologicalCoverage, StartsInBoundaryThenSweepsInNormal) {
  const CoverRun run = Cover(FromText("size 20 12\n"));
  ASSERT_GE(run.log.size(), 2u);
  EXPECT_EQ(run.log.front().state, ControllerState::kBoundary);
  EXPECT_EQ(run.log.front().note, "start");
  const auto normal = std::find_if(
      run.log.begin(), run.log.end(),
      [](const ControllerLogEntry& e) { return e.state == ControllerState::kNormal; });
  ASSERT_NE(normal, run.log.end());
  EXPECT_EQ(normal->note, "cell boundary explored");
  EXPECT_EQ(run.log.back().state, ControllerState::kDone);
  EXPECT_EQ(run.log.back().note, "no uncovered node left");
  // Every step of the zigzag is forward or next strip.
  for (const ControllerLogEntry& e : run.log) {
    if (e.state == ControllerState::kNormal) {
      EXPECT_TRUE(e.behaviour == ControllerBehaviour::kForward ||
                  e.behaviour == ControllerBehaviour::kNextStrip ||
                  e.behaviour == ControllerBehaviour::kWallFollow ||
                  e.behaviour == ControllerBehaviour::kTurnAround)
          << ToString(e.behaviour);
    }
  }
}

TEST(TopologicalCoverage, AnObstacleInTheMiddleGivesASplitAMergeAndATravel) {
  // A free-standing wall in the middle of a room: the sweep splits at its west
  // end, covers one side, and travels back for the other.
  const CoverRun run = Cover(FromText("size 30 20\nline 10 10 20 10\n"));
  ExpectComplete(run, "wall");
  EXPECT_GE(run.summary.splits, 1);
  EXPECT_GE(run.summary.merges, 1);
  EXPECT_GE(run.summary.cells, 3);
  const bool travelled =
      std::any_of(run.log.begin(), run.log.end(), [](const ControllerLogEntry& e) {
        return e.state == ControllerState::kTravel &&
               e.behaviour == ControllerBehaviour::kFaceDirection;
      });
  EXPECT_TRUE(travelled);
  const bool arrived =
      std::any_of(run.log.begin(), run.log.end(), [](const ControllerLogEntry& e) {
        return e.note.rfind("arrived at uncovered node", 0) == 0;
      });
  EXPECT_TRUE(arrived);
  EXPECT_GT(run.nodes, 4u);
}

// The path by part, against zigzags worked out by hand. A 10 x 7 grid with its
// border and one cell of clearance leaves the cells (2..7, 2..4) to stand on: 6
// along x, 3 along y.
void ExpectParts(const CoverRun& run, const std::map<PathPart, double>& expected,
                 const std::string& name) {
  const PathBreakdown& path = run.summary.path;
  for (int k = 0; k < kPathPartCount; ++k) {
    const PathPart part = static_cast<PathPart>(k);
    const auto it = expected.find(part);
    EXPECT_DOUBLE_EQ(path[part], it == expected.end() ? 0.0 : it->second)
        << name << ": " << ToString(part);
  }
  EXPECT_DOUBLE_EQ(path.Total(), run.result.stats.metrics.path_length) << name;
}

TEST(TopologicalCoverage, ThePathOfAZigzagFromACornerIsItsStripsAndTheStepsAcross) {
  // Strips along the start heading: 3 strips of 6 cells (5 moves each) and 2 steps
  // across; facing north, 6 strips of 3 cells and 5 steps across.
  ExpectParts(Cover(FromText("size 10 7\nstart 2 2 E\n")),
              {{PathPart::kStrip, 15.0}, {PathPart::kNextStrip, 2.0}}, "east");
  ExpectParts(Cover(FromText("size 10 7\nstart 2 2 N\n")),
              {{PathPart::kStrip, 12.0}, {PathPart::kNextStrip, 5.0}}, "north");
}

TEST(TopologicalCoverage, ThePathFromTheMiddleCountsTheSideDrivenBackAndTheTravel) {
  // From (4, 3) facing east: the shorter side first (west, 2 cells), back over it
  // (2 cells visited before) and on east (3); a step across to row 2 (the sweep
  // turns right of the start heading) and along it (5); then travel back up to row
  // 4 (2 cells) and along it (5).
  ExpectParts(Cover(FromText("size 10 7\nstart 4 3 E\n")),
              {{PathPart::kStrip, 15.0},
               {PathPart::kStripAgain, 2.0},
               {PathPart::kNextStrip, 1.0},
               {PathPart::kTravel, 2.0}},
              "middle");
}

// The same grid robot, seen through millimetres: every length times 55. The
// controller must not care.
class MillimetreRobot final : public Robot {
 public:
  explicit MillimetreRobot(SimRobot* inner) : inner_(inner) {
    d_ = inner->Description();
    d_.length_unit = "mm";
    d_.body_diameter *= kMm;
    for (RangeSensorSpec& s : d_.sensors) s.max_range *= kMm;
  }
  const RobotDescription& Description() const override { return d_; }
  void Sense(std::vector<RangeReading>* r) override {
    inner_->Sense(r);
    for (RangeReading& x : *r) {
      if (x.distance) *x.distance *= kMm;
    }
  }
  Pose2d Odometry() const override {
    Pose2d p = inner_->Odometry();
    return {p.x * kMm, p.y * kMm, p.theta};
  }
  MotionOutcome Forward(double d) override {
    MotionOutcome m = inner_->Forward(d / kMm);
    m.achieved *= kMm;
    return m;
  }
  MotionOutcome TurnLeft() override { return inner_->TurnLeft(); }
  MotionOutcome TurnRight() override { return inner_->TurnRight(); }
  bool LastMoveBumped() const override { return inner_->LastMoveBumped(); }

 private:
  static constexpr double kMm = 55.0;
  SimRobot* inner_;
  RobotDescription d_;
};

TEST(TopologicalCoverage, IsUnitAgnostic) {
  const GridWorld world =
      Load(fs::path(TOPOCOVER_DATASETS_DIR) / "environments/split_merge.env");
  const CoverRun cells = Cover(world);
  SimRobot sim(world);
  MillimetreRobot mm(&sim);
  TopologicalCoverage controller;
  while (true) {
    const PlannerStatus s = controller.Step(mm);
    if (s != PlannerStatus::kRunning) {
      ASSERT_EQ(s, PlannerStatus::kFinished) << controller.FailureReason();
      break;
    }
    ASSERT_LT(sim.counters().commands, 100000);
  }
  EXPECT_EQ(sim.counters().forward_moves,
            static_cast<long long>(cells.result.stats.metrics.path_length));
  EXPECT_EQ(sim.counters().bumps, 0);
}

TEST(TopologicalCoverage, TheDefaultEnvironmentIsCoveredAndSaysSo) {
  Result<Environment> env =
      ParseEnvironment(DefaultEnvironmentText(), "embedded:default");
  Result<GridWorld> w = GridWorld::Create(*Rasterize(*env));
  ASSERT_TRUE(w.ok());
  const CoverRun run = Cover(*w);
  ExpectComplete(run, "default");
  EXPECT_GE(run.summary.splits, 2);
  EXPECT_GE(run.summary.merges, 2);
}

TEST(BoustrophedonOracle, CoversEveryDatasetEnvironment) {
  for (const fs::path& f : Environments()) {
    const GridWorld world = Load(f);
    SimRobot robot(world);
    BoustrophedonOracle oracle(world.obstacles(), world.start().cell,
                               world.start().heading);
    const SimulationResult r = RunSimulation(world, oracle, robot);
    EXPECT_EQ(r.stats.never, 0) << f;
    EXPECT_EQ(r.stats.bumps, 0) << f;
    EXPECT_TRUE(r.finished) << f;
  }
}

}  // namespace
}  // namespace topocover
