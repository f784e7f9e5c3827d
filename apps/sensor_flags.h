// The sensor models' flags (--laser-*, --sonar-*, --ir-*, --grid-range-mm), shared by
// `topocover sim --arena` and `topocover landmarks`; docs/sensors.md gives each model.
#pragma once

#include "floor_sim.h"
#include <CLI/CLI.hpp>

#include <functional>

namespace topocover::cli {

// `tag` is applied to every option added (`needs(--arena)`, say).
inline void AddSensorModelFlags(CLI::App* cmd, FloorSensorOptions* s,
                                const std::function<void(CLI::Option*)>& tag) {
  tag(cmd->add_option("--laser-fov-deg", s->laser.fov_deg, "Laser field of view")
          ->capture_default_str()
          ->check(CLI::Range(1.0, 360.0)));
  tag(cmd->add_option("--laser-resolution-deg", s->laser.resolution_deg,
                      "Laser angle between beams")
          ->capture_default_str()
          ->check(CLI::Range(0.01, 90.0)));
  tag(cmd->add_option("--laser-range-mm", s->laser.max_range_mm, "Laser maximum range")
          ->capture_default_str()
          ->check(CLI::Range(1.0, 80000.0)));
  tag(cmd->add_option("--laser-sigma-mm", s->laser.sigma_mm,
                      "Laser range noise, one standard deviation")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 1000.0)));
  tag(cmd->add_option("--laser-quantum-mm", s->laser.quantum_mm,
                      "Laser range resolution (0: none)")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 1000.0)));
  tag(cmd->add_option("--sonar-count", s->sonar.count, "Sonar transducers")
          ->capture_default_str()
          ->check(CLI::Range(1, 64)));
  tag(cmd->add_option("--sonar-ring-mm", s->sonar.ring_radius_mm,
                      "Sonar transducers' distance from the robot's centre")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 1000.0)));
  tag(cmd->add_option("--sonar-cone-deg", s->sonar.cone_deg, "Sonar beam's full width")
          ->capture_default_str()
          ->check(CLI::Range(0.1, 120.0)));
  tag(cmd->add_option("--sonar-critical-deg", s->sonar.critical_angle_deg,
                      "Sonar critical incidence angle (beyond: a specular miss)")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 90.0)));
  tag(cmd->add_option("--sonar-min-range-mm", s->sonar.min_range_mm,
                      "Sonar blanking range: nearer echoes read as this")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 15000.0)));
  tag(cmd->add_option("--sonar-max-range-mm", s->sonar.max_range_mm,
                      "Sonar maximum range")
          ->capture_default_str()
          ->check(CLI::Range(1.0, 15000.0)));
  tag(cmd->add_option("--sonar-noise", s->sonar.noise_fraction,
                      "Sonar range noise per mm read")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 1.0)));
  tag(cmd->add_flag("--sonar-multipath", s->sonar.multipath,
                    "Sonar echoes off two surfaces"));
  tag(cmd->add_option("--ir-reflectivity", s->ir.reflectivity,
                      "Infra-red: the surfaces' reflectivity (1: the curve's white)")
          ->capture_default_str()
          ->check(CLI::Range(0.01, 10.0)));
  tag(cmd->add_option("--ir-noise", s->ir.noise, "Infra-red multiplicative reading noise")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 1.0)));
  tag(cmd->add_option("--grid-range-mm", s->grid.range_mm, "The ideal sectors' range")
          ->capture_default_str()
          ->check(CLI::Range(1.0, 20000.0)));
}

}  // namespace topocover::cli
