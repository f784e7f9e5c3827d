#include "topocover/environment/random_environment.h"

#include <cmath>
#include <numbers>
#include <string>

namespace topocover {
namespace {

// SplitMix64: small, fast, and identical everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(Next() >> 11) * 0x1.0p-53;
  }
  int Int(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(Next() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::uint64_t state_;
};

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
