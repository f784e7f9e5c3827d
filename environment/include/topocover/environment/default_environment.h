// The environments the commands run on when given none. `topocover sim`'s: 50 x 50 cells with a
// circle, a diagonal line and two walls, which give a vertical sweep three split
// and three merge events.
#pragma once

#include <string_view>

namespace topocover {

inline constexpr std::string_view kDefaultEnvironmentName = "embedded:default";
std::string_view DefaultEnvironmentText();

// The arena `topocover emulate` runs a Khepera in when given none: 600 x 600 mm with
// a box and a cylinder, centred on the overhead-arena camera's floor origin
// (datasets/arenas/khepera_box_cylinder.env).
inline constexpr std::string_view kDefaultKheperaArenaName = "embedded:arena";
std::string_view DefaultKheperaArenaText();

}  // namespace topocover
