#include "topocover/floorsim/infrared_model.h"

#include <algorithm>
#include <cmath>

namespace topocover::floorsim {
namespace {

constexpr double kAmbient = 80;  // the curve's reading with nothing in sight

}  // namespace

bool InfraredOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string why) {
    if (error) *error = "ir: " + why;
    return false;
  };
  if (!(noise >= 0 && noise <= 1)) return fail("the noise must be in [0, 1]");
  if (!(reflectivity > 0 && reflectivity <= 10))
    return fail("the reflectivity must be in (0, 10]");
  if (ambient_reading < 0 || ambient_reading > 1023)
    return fail("the ambient reading must be in [0, 1023]");
  if (!(half_width_deg > 0 && half_width_deg <= 90))
    return fail("the field's half width must be in (0, 90] degrees");
  if (!(range_mm > 0 && range_mm <= 1000))
    return fail("the range must be in (0, 1000] mm");
  return true;
}

InfraredModel::InfraredModel(const InfraredOptions& o)
    : options_(o), specs_(KheperaSpecs(o.half_width_deg, o.range_mm)) {}

const std::array<Pose2d, 8>& InfraredModel::SensorPoses() {
  static const std::array<Pose2d, 8> poses = {
      Pose2d{9.5, 23, DegToRad(90)},    Pose2d{18, 17.5, DegToRad(45)},
      Pose2d{24.5, 5.5, DegToRad(0)},   Pose2d{24.5, -5.5, DegToRad(0)},
      Pose2d{18, -17.5, DegToRad(-45)}, Pose2d{9.5, -23, DegToRad(-90)},
      Pose2d{-23, -9.5, DegToRad(180)}, Pose2d{-23, 9.5, DegToRad(180)}};
  return poses;
}

double InfraredModel::Response(double d) {
  // The published reading-versus-distance table (Khepera II), linear between its
  // points; closer than 8 mm saturates at 1023, beyond 100 mm the ambient 80.
  static constexpr double kD[] = {8, 10, 20, 30, 40, 50, 60, 80, 100};
  static constexpr double kV[] = {1023, 1000, 450, 275, 190, 150, 125, 100, 80};
  if (d <= kD[0]) return kV[0];
  for (int k = 1; k < 9; ++k) {
    if (d <= kD[k])
      return kV[k - 1] + (kV[k] - kV[k - 1]) * (d - kD[k - 1]) / (kD[k] - kD[k - 1]);
  }
  return kAmbient;
}

std::optional<double> InfraredModel::ReadingToDistance(int reading, int ambient) {
  if (reading <= ambient) return std::nullopt;
  // Invert the response curve (monotone): bisection on distance.
  double lo = 0, hi = 100;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (Response(mid) > reading ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::optional<double> InfraredModel::CentreDistance(int k, int reading, int ambient) {
  const std::optional<double> d = ReadingToDistance(reading, ambient);
  if (!d) return std::nullopt;
  const Pose2d& m = SensorPoses()[static_cast<std::size_t>(k)];
  // The sensor's own offset along its heading, plus what it measures.
  return m.x * std::cos(m.theta) + m.y * std::sin(m.theta) + *d;
}

std::vector<RangeSensorSpec> InfraredModel::KheperaSpecs(double half_width_deg,
                                                         double range_mm) {
  std::vector<RangeSensorSpec> specs;
  for (const Pose2d& m : SensorPoses()) {
    // Distances cross the interface from the robot's centre: the sensor's offset
    // along its heading plus its own range.
    const double along = m.x * std::cos(m.theta) + m.y * std::sin(m.theta);
    specs.push_back({m.theta, DegToRad(half_width_deg), along + range_mm, m.y});
  }
  return specs;
}

std::array<int, 8> InfraredModel::Raw(const FloorWorld& world, const Pose2d& pose,
                                      std::mt19937_64& rng) const {
  std::array<int, 8> out{};
  std::normal_distribution<double> noise(0.0, options_.noise);
  for (int k = 0; k < 8; ++k) {
    const Pose2d at = MountedPose(pose, SensorPoses()[static_cast<std::size_t>(k)]);
    // The sensor's cone, +/-20 degrees: the nearest of five rays 10 degrees apart.
    double d = 1e9;
    for (double a : {-0.349, -0.175, 0.0, 0.175, 0.349}) {
      if (const std::optional<RayHit> hit =
              CastRay(world, {at.x, at.y}, at.theta + a, 1e9))
        d = std::min(d, hit->distance);
    }
    // The light sent back scales with the surface's reflectivity; the ambient does not.
    const double rho = options_.reflectivity;
    const double v = (Response(d) * rho + kAmbient * (1.0 - rho)) * (1.0 + noise(rng));
    out[static_cast<std::size_t>(k)] =
        static_cast<int>(std::clamp(std::lround(v), 0L, 1023L));
  }
  return out;
}

void InfraredModel::Read(const FloorWorld& world, const Pose2d& pose,
                         std::mt19937_64& rng,
                         std::vector<RangeReading>* readings) const {
  const std::array<int, 8> raw = Raw(world, pose, rng);
  readings->resize(8);
  for (int k = 0; k < 8; ++k) {
    (*readings)[static_cast<std::size_t>(k)].distance =
        CentreDistance(k, raw[static_cast<std::size_t>(k)], options_.ambient_reading);
  }
}

}  // namespace topocover::floorsim
