#include "topocover/environment/random_environment.h"

#include "split_mix.h"

#include <cmath>
#include <numbers>
#include <string>

namespace topocover {
namespace {

using Rng = SplitMix;

// Coordinates rounded to a quarter cell keep the written files short and exact.
double Quarter(double v) { return std::round(v * 4.0) / 4.0; }

}  // namespace

RandomEnvironmentOptions RandomEnvironmentOptions::Scaled(int side) {
  const double area = (side / 50.0) * (side / 50.0);
  RandomEnvironmentOptions o;
  o.width = o.height = side;
  o.min_lines = static_cast<int>(o.min_lines * area);
  o.max_lines = static_cast<int>(o.max_lines * area);
  o.min_circles = static_cast<int>(o.min_circles * area);
  o.max_circles = static_cast<int>(o.max_circles * area);
  return o;
}

Environment RandomEnvironment(std::uint64_t seed, const RandomEnvironmentOptions& o) {
  Rng rng(seed);
  Environment env;
  env.width = o.width;
  env.height = o.height;
  env.source = "random:" + std::to_string(seed);
  const int lines = rng.Int(o.min_lines, o.max_lines);
  const int circles = rng.Int(o.min_circles, o.max_circles);
  for (int k = 0; k < lines; ++k) {
    const double x0 = rng.Uniform(1.0, o.width - 1.0),
                 y0 = rng.Uniform(1.0, o.height - 1.0);
    const double len = rng.Uniform(o.min_line_length, o.max_line_length);
    const double angle = rng.Uniform(0.0, std::numbers::pi);
    env.shapes.push_back(LineShape{Quarter(x0), Quarter(y0),
                                   Quarter(x0 + len * std::cos(angle)),
                                   Quarter(y0 + len * std::sin(angle))});
  }
  for (int k = 0; k < circles; ++k) {
    env.shapes.push_back(CircleShape{Quarter(rng.Uniform(1.0, o.width - 1.0)),
                                     Quarter(rng.Uniform(1.0, o.height - 1.0)),
                                     Quarter(rng.Uniform(o.min_radius, o.max_radius))});
  }
  return env;
}

}  // namespace topocover
