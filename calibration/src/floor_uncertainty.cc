// The floor calibration's uncertainty: how a pixel's floor position moves with the
// fitted parameters, their covariance propagated to a floor point, and draws from it.
#include "topocover/calibration/floor.h"

#include "floor_params.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace topocover {

using floor_params::FromParams;
using floor_params::ToParams;

std::vector<double> FloorJacobian(const FloorCalibration& f, const Point2d& pixel,
                                  double height_mm) {
  const std::vector<double> p = ToParams(f);
  const std::size_t m = p.size();
  if (f.covariance.size() != m * m) return {};
  std::vector<double> j(2 * m);
  for (std::size_t k = 0; k < m; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(p[k]));
    std::vector<double> a = p, b = p;
    a[k] += h;
    b[k] -= h;
    const auto fa =
        ImageToFloor(FromParams(f.model, f.camera, a.data()), pixel, height_mm);
    const auto fb =
        ImageToFloor(FromParams(f.model, f.camera, b.data()), pixel, height_mm);
    if (!fa || !fb) return {};
    j[k] = (fa->x - fb->x) / (2 * h);
    j[m + k] = (fa->y - fb->y) / (2 * h);
  }
  return j;
}

std::array<double, 4> FloorPointCovariance(const FloorCalibration& f,
                                           const Point2d& pixel) {
  std::array<double, 4> out{0, 0, 0, 0};
  const std::vector<double> j = FloorJacobian(f, pixel, 0.0);
  if (j.empty()) return out;
  const std::size_t m = j.size() / 2;
  const double* jx = j.data();
  const double* jy = j.data() + m;
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = 0; b < m; ++b) {
      const double c = f.covariance[a * m + b];
      out[0] += jx[a] * c * jx[b];
      out[1] += jx[a] * c * jy[b];
      out[3] += jy[a] * c * jy[b];
    }
  }
  out[2] = out[1];
  return out;
}

namespace {

// Whether a calibration is a camera above the floor whose radial distortion keeps
// increasing out to the image's corners (and a little beyond), so that no two
// pixels of the image see the same ray.
bool IsCamera(const FloorCalibration& f) {
  const CameraIntrinsics& c = f.camera;
  if (!(c.fx > 0 && c.fy > 0) || !(f.translation[2] > 0)) return false;
  double r_max = 0;
  for (double u : {0.0, static_cast<double>(c.width)}) {
    for (double v : {0.0, static_cast<double>(c.height)}) {
      r_max = std::max(r_max, std::hypot((u - c.cx) / c.fx, (v - c.cy) / c.fy));
    }
  }
  const double k1 = c.distortion[0], k2 = c.distortion[1], k3 = c.distortion[4];
  // r_d = r (1 + k1 r^2 + k2 r^4 + k3 r^6): its derivative stays positive. The
  // distorted radius reaches r_max somewhere below 1.5 r_max for a lens that keeps
  // the image on its sensor.
  for (int i = 1; i <= 100; ++i) {
    const double r = 1.5 * r_max * i / 100, r2 = r * r;
    if (1 + 3 * k1 * r2 + 5 * k2 * r2 * r2 + 7 * k3 * r2 * r2 * r2 <= 0) return false;
    const double rd = r * (1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2);
    if (rd >= r_max) break;
  }
  return true;
}

}  // namespace

namespace {

// The lower Cholesky factor of an m x m covariance (row-major; parameters held fixed
// have zero rows and are left at zero).
std::vector<double> CholeskyOf(const std::vector<double>& covariance, std::size_t m) {
  std::vector<double> l(m * m, 0.0);
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      double sum = covariance[i * m + j];
      for (std::size_t k = 0; k < j; ++k) sum -= l[i * m + k] * l[j * m + k];
      if (i == j) {
        l[i * m + i] = sum > 1e-300 ? std::sqrt(sum) : 0.0;
      } else {
        l[i * m + j] = l[j * m + j] > 0 ? sum / l[j * m + j] : 0.0;
      }
    }
  }
  return l;
}

// L z for z drawn from a standard normal.
std::vector<double> Draw(const std::vector<double>& l, std::size_t m,
                         std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> z(m), out(m, 0.0);
  for (double& v : z) v = n(*rng);
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t k = 0; k <= i; ++k) out[i] += l[i * m + k] * z[k];
  }
  return out;
}

}  // namespace

std::vector<double> SampleParameterOffsets(const FloorCalibration& f,
                                           std::uint64_t seed) {
  const std::size_t m = ToParams(f).size();
  if (f.covariance.size() != m * m) return {};
  std::mt19937_64 rng(seed);
  return Draw(CholeskyOf(f.covariance, m), m, &rng);
}

FloorCalibration SampleFloorCalibration(const FloorCalibration& f, std::uint64_t seed) {
  const std::vector<double> p = ToParams(f);
  const std::size_t m = p.size();
  if (f.covariance.size() != m * m) return f;
  const std::vector<double> l = CholeskyOf(f.covariance, m);
  std::mt19937_64 rng(seed);
  // Draws whose lens folds over within the image, or whose camera is not above the
  // floor, are not cameras: drawn again (the distribution is truncated to cameras).
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::vector<double> q = Draw(l, m, &rng);
    for (std::size_t i = 0; i < m; ++i) q[i] += p[i];
    FloorCalibration out = FromParams(f.model, f.camera, q.data());
    out.covariance = f.covariance;
    out.parameter_names = f.parameter_names;
    if (IsCamera(out)) return out;
  }
  return f;
}

}  // namespace topocover
