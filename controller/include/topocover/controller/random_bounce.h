// A random-bounce planner: forward until a bump, then turn a seeded random number
// of right angles (left, right, or around) and go on. It never finishes by itself;
// the runner's step budget ends it. A baseline and an exerciser of the interface.
#pragma once

#include "topocover/controller/planner.h"

#include <cstdint>
#include <random>
#include <string>

namespace topocover {

struct RandomBounceOptions {
  // Seed of the turn choices; the same seed on the same world gives the same run.
  std::uint64_t seed = 1;
  // Length of one forward command, in robot length units.
  double step_length = 1.0;
};

class RandomBounce final : public CoveragePlanner {
 public:
  explicit RandomBounce(const RandomBounceOptions& options = {});

  std::string_view Name() const override { return "random-bounce"; }
  PlannerStatus Step(Robot& robot) override;
  std::string_view State() const override { return "bounce"; }
  std::string_view Behaviour() const override;
  bool EndsByItself() const override { return false; }

 private:
  RandomBounceOptions options_;
  std::mt19937_64 rng_;
  int pending_turns_ = 0;  // quarter turns still to make; sign: + left, - right
};

}  // namespace topocover
