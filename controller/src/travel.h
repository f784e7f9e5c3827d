// The travel state's planning (the source thesis, section 4.4): the way over the
// topological map to the nearest uncovered node, and when none is left, to a safe
// cell never stood on or a place to look closer at a cell that may be safe; then
// leg by leg, each a route of map cells over known free space.
#pragma once

#include "topocover/controller/free_space_belief.h"
#include "topocover/controller/topological_coverage.h"

#include "coverage_map.h"

#include <set>
#include <utility>
#include <vector>

namespace topocover {

class Travel {
 public:
  Travel(const TopologicalCoverageOptions& options, CoverageMap& map)
      : options_(options), map_(map) {}

  // Chooses the goal from `here`; false when nothing is left to cover.
  bool Plan(const FreeSpaceBelief& belief, CellIndex here,
            TopologicalCoverageSummary& summary);

  struct Leg {
    enum class Kind {
      kArrived,      // at the goal
      kChooseAgain,  // the goal was covered on the way, or the leg has no route
      kDrive,        // drive `route`
      kStuck,        // no route anywhere, after many tries
    };
    Kind kind = Kind::kDrive;
    std::vector<CellIndex> route;
    // Per cell of the route: it runs along an obstacle (wall follow) or across open
    // floor (forward).
    std::vector<bool> along_obstacle;

    static Leg Of(Kind kind) {
      Leg leg;
      leg.kind = kind;
      return leg;
    }
  };
  // The next leg from `pose`.
  Leg NextLeg(const FreeSpaceBelief& belief, const MapPose& pose,
              TopologicalCoverageSummary& summary);

  NodeId goal() const { return path_.back(); }

 private:
  // Over the safe cells the robot can reach from `from`, nearest first: a safe cell
  // never stood on (`*probe` false), or a place to look from at a cell that may be
  // safe (`*probe` true).
  std::optional<CellIndex> NextFrontierOrViewpoint(const FreeSpaceBelief& belief,
                                                   CellIndex from, bool* probe);

  // The uncovered region nearest `from` by a route over known free space: a node
  // of it at the cell where the route first reaches it (made and joined to the
  // region's node if none stands there); nullopt when no region is reachable.
  std::optional<NodeId> NearestUncoveredByRoute(const FreeSpaceBelief& belief,
                                                CellIndex from);

  const TopologicalCoverageOptions& options_;
  CoverageMap& map_;
  std::vector<NodeId> path_;  // the node path to the goal
  std::size_t index_ = 0;     // ... and the node being driven to
  int replans_ = 0;
  bool probe_ = false;  // the goal is a viewpoint, not an uncovered cell
  // (cell that may be safe, viewpoint) pairs already looked from.
  std::set<std::pair<std::pair<int, int>, std::pair<int, int>>> tried_viewpoints_;
};

}  // namespace topocover
