#include "topocover/controller/planner_factory.h"

#include "topocover/controller/boustrophedon_oracle.h"
#include "topocover/controller/random_bounce.h"
#include "topocover/controller/topological_coverage.h"

#include <string>

namespace topocover {

Result<std::unique_ptr<CoveragePlanner>> MakePlanner(const PlannerChoice& choice) {
  if (choice.name == "topological") {
    return std::unique_ptr<CoveragePlanner>(std::make_unique<TopologicalCoverage>());
  }
  if (choice.name == "boustrophedon-oracle") {
    if (!choice.known_obstacles) {
      return Error{"the boustrophedon oracle needs the known grid", "planner"};
    }
    return std::unique_ptr<CoveragePlanner>(std::make_unique<BoustrophedonOracle>(
        *choice.known_obstacles, choice.start, choice.start_heading));
  }
  if (choice.name == "random-bounce") {
    RandomBounceOptions o;
    o.seed = choice.seed;
    return std::unique_ptr<CoveragePlanner>(std::make_unique<RandomBounce>(o));
  }
  return Error{"unknown planner '" + std::string(choice.name) +
                   "' (expected topological, boustrophedon-oracle or random-bounce)",
               "planner"};
}

}  // namespace topocover
