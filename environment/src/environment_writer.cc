#include "topocover/environment/environment_format.h"

#include <array>
#include <charconv>
#include <string>

namespace topocover {
namespace {

// Shortest decimal that reads back to exactly `v`.
std::string Num(double v) {
  std::array<char, 64> buf;
  auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), ptr);
}

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
// The deduction guide C++17 needed (clang 14 does not deduce aggregates without it).
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

std::string WriteEnvironment(const Environment& env) {
  std::string out = "# topocover environment (docs/environment-format.md)\n";
  if (env.unit == LengthUnit::kMillimetres) out += "units mm\n";
  out += "size " + Num(env.width) + " " + Num(env.height) + "\n";
  if (env.origin) out += "origin " + Num(env.origin->x) + " " + Num(env.origin->y) + "\n";
  if (env.wall) out += "wall " + Num(*env.wall) + "\n";
  for (const Shape& shape : env.shapes) {
    std::visit(Overloaded{
                   [&](const LineShape& l) {
                     out += "line " + Num(l.x0) + " " + Num(l.y0) + " " + Num(l.x1) +
                            " " + Num(l.y1) + "\n";
                   },
                   [&](const CircleShape& c) {
                     out +=
                         "circle " + Num(c.cx) + " " + Num(c.cy) + " " + Num(c.r) + "\n";
                   },
               },
               shape);
  }
  if (env.start) {
    out += "start " + Num(env.start->x) + " " + Num(env.start->y) + " " +
           std::string(ToString(env.start->heading)) + "\n";
  }
  return out;
}

nlohmann::json EnvironmentJson(const Environment& env) {
  nlohmann::json shapes = nlohmann::json::array();
  for (const Shape& s : env.shapes) {
    if (const auto* l = std::get_if<LineShape>(&s)) {
      shapes.push_back(
          {{"type", "line"}, {"x0", l->x0}, {"y0", l->y0}, {"x1", l->x1}, {"y1", l->y1}});
    } else {
      const auto& c = std::get<CircleShape>(s);
      shapes.push_back({{"type", "circle"}, {"cx", c.cx}, {"cy", c.cy}, {"r", c.r}});
    }
  }
  return {{"units", env.unit == LengthUnit::kMillimetres ? "mm" : "cells"},
          {"width", env.width},
          {"height", env.height},
          {"shapes", std::move(shapes)},
          {"canonical", WriteEnvironment(env)}};
}

}  // namespace topocover
