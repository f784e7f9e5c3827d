#include "topocover/environment/default_environment.h"

namespace topocover {

std::string_view DefaultEnvironmentText() {
  return R"(# topocover's embedded default environment (50 x 50 cells).
# For a sweep line moving east, each free-standing obstacle splits the free
# segment where it begins and merges it where it ends.
size 50 50
# a disc in the west half: split at x ~ 9, merge at x ~ 19
circle 14 33 5
# a diagonal line: split at x = 22, merge at x = 34
line 22 8 34 22
# a wall hanging from the north edge (a boundary change, not an event)
line 28 49 28 36
# a free-standing wall in the east: split at x = 38, merge at x = 45
line 38 31 45 31
start 2 2 N
)";
}

std::string_view DefaultKheperaArenaText() {
  return R"(# topocover's embedded Khepera arena (mm)
units mm
size 600 600
origin -300 -300
line 150 380 260 380
line 260 380 260 450
line 260 450 150 450
line 150 450 150 380
circle 420 200 40
start 60 60 N
)";
}

}  // namespace topocover
