// The environment `topocover sim` runs on when given none: 50 x 50 cells with a
// circle, a diagonal line and two walls, which give a vertical sweep three split
// and three merge events.
#pragma once

#include <string_view>

namespace topocover {

inline constexpr std::string_view kDefaultEnvironmentName = "embedded:default";
std::string_view DefaultEnvironmentText();

}  // namespace topocover
