// --footprint, --footprint-width-mm, --footprint-length-mm: what the robot sweeps,
// shared by `topocover metrics` and `topocover evaluate`.
#pragma once

#include "topocover/core/error.h"
#include "topocover/evaluation/real_metrics.h"

#include <CLI/CLI.hpp>

#include <string>

namespace topocover::cli {

struct FootprintFlags {
  std::string shape = "disc";
  double width_mm = 0, length_mm = 0;  // 0: the robot's diameter
};

inline void AddFootprintFlags(CLI::App* cmd, FootprintFlags* f) {
  cmd->add_option("--footprint", f->shape,
                  "What the robot sweeps along its path: disc (its diameter) or rect (a "
                  "rectangle along its direction of motion)")
      ->capture_default_str();
  cmd->add_option("--footprint-width-mm", f->width_mm,
                  "The rectangle's width across the motion (0: the diameter)");
  cmd->add_option("--footprint-length-mm", f->length_mm,
                  "The rectangle's length along the motion (0: the diameter)");
}

inline Result<Footprint> FootprintFrom(const FootprintFlags& f, double diameter_mm) {
  Footprint fp;
  fp.diameter_mm = diameter_mm;
  fp.width_mm = f.width_mm > 0 ? f.width_mm : diameter_mm;
  fp.length_mm = f.length_mm > 0 ? f.length_mm : diameter_mm;
  if (f.shape == "rect") {
    fp.shape = Footprint::Shape::kRectangle;
  } else if (f.shape != "disc") {
    return Error{"expected disc or rect, got '" + f.shape + "'", "--footprint"};
  }
  std::string why;
  if (f.width_mm < 0 || f.length_mm < 0 || !fp.IsValid(&why)) {
    return Error{why.empty() ? "sizes must not be negative" : why, "--footprint"};
  }
  return fp;
}

}  // namespace topocover::cli
