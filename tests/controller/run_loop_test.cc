// The run loop: it ends as the planner, the budget, the call limit or the observer
// says, and tells which.
#include "topocover/controller/run_loop.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

// A robot that does nothing; the planner below never moves it.
class StillRobot final : public Robot {
 public:
  const RobotDescription& Description() const override { return d_; }
  void Sense(std::vector<RangeReading>* r) override { r->clear(); }
  Pose2d Odometry() const override { return {}; }
  MotionOutcome Forward(double) override { return {}; }
  MotionOutcome TurnLeft() override { return {}; }
  MotionOutcome TurnRight() override { return {}; }
  bool LastMoveBumped() const override { return false; }

 private:
  RobotDescription d_;
};

// Returns `ending` at its `last`-th step, kRunning before.
class CountingPlanner final : public CoveragePlanner {
 public:
  CountingPlanner(int last, PlannerStatus ending) : last_(last), ending_(ending) {}
  std::string_view Name() const override { return "counting"; }
  PlannerStatus Step(Robot&) override {
    return ++steps_ == last_ ? ending_ : PlannerStatus::kRunning;
  }
  std::string FailureReason() const override { return "gave up"; }
  int steps() const { return steps_; }

 private:
  int last_, steps_ = 0;
  PlannerStatus ending_;
};

class Counter final : public RunObserver {
 public:
  int after = 0;
  int stop_after = -1;  // stop once this many steps are taken
  void AfterStep(PlannerStatus) override { ++after; }
  std::string StopReason() const override {
    return after == stop_after ? "stopped by the test" : "";
  }
};

TEST(RunLoop, EndsWhenThePlannerFinishes) {
  CountingPlanner p(5, PlannerStatus::kFinished);
  StillRobot robot;
  Counter c;
  const RunLoopResult r = RunPlanner(p, robot, {}, c);
  EXPECT_EQ(r.end, RunEnd::kFinished);
  EXPECT_EQ(r.calls, 5);
  EXPECT_EQ(c.after, 5);
}

TEST(RunLoop, AFailureCarriesThePlannersReason) {
  CountingPlanner p(3, PlannerStatus::kFailed);
  StillRobot robot;
  Counter c;
  const RunLoopResult r = RunPlanner(p, robot, {}, c);
  EXPECT_EQ(r.end, RunEnd::kFailed);
  EXPECT_EQ(r.reason, "gave up");
}

TEST(RunLoop, TheBudgetEndsTheRunAfterThatManySteps) {
  CountingPlanner p(100, PlannerStatus::kFinished);
  StillRobot robot;
  Counter c;
  RunLoopOptions o;
  o.max_steps = 7;
  const RunLoopResult r = RunPlanner(p, robot, o, c);
  EXPECT_EQ(r.end, RunEnd::kBudget);
  EXPECT_EQ(p.steps(), 7);
}

TEST(RunLoop, TheBudgetCountsWhatTheObserverCounts) {
  // Two units a step (say, two motion commands): a budget of 10 is 5 steps.
  class Double final : public RunObserver {
    long long StepsTaken(long long calls) const override { return 2 * calls; }
  } d;
  CountingPlanner p(100, PlannerStatus::kFinished);
  StillRobot robot;
  RunLoopOptions o;
  o.max_steps = 10;
  EXPECT_EQ(RunPlanner(p, robot, o, d).end, RunEnd::kBudget);
  EXPECT_EQ(p.steps(), 5);
}

TEST(RunLoop, TheCallLimitStopsAPlannerThatNeverMoves) {
  class Never final : public RunObserver {
    long long StepsTaken(long long) const override { return 0; }
  } n;
  CountingPlanner p(1000, PlannerStatus::kFinished);
  StillRobot robot;
  RunLoopOptions o;
  o.max_steps = 10;
  o.max_calls = 40;
  EXPECT_EQ(RunPlanner(p, robot, o, n).end, RunEnd::kCallLimit);
  EXPECT_EQ(p.steps(), 40);
}

TEST(RunLoop, TheObserverStopsItBeforeTheNextStep) {
  CountingPlanner p(100, PlannerStatus::kFinished);
  StillRobot robot;
  Counter c;
  c.stop_after = 4;
  const RunLoopResult r = RunPlanner(p, robot, {}, c);
  EXPECT_EQ(r.end, RunEnd::kStopped);
  EXPECT_EQ(r.reason, "stopped by the test");
  EXPECT_EQ(p.steps(), 4);
}

TEST(RunLoop, NegativeLimitsAreRefused) {
  RunLoopOptions o;
  o.max_steps = -1;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
}  // namespace topocover
