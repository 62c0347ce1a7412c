// Where the operator placed each marker on the first frame (§3.2: "The initial
// position of each marker was manually entered by means of a graphical user
// interface"), as a file for headless use: header `marker,camera,x_px,y_px`,
// marker by feature point ("8.3") or index, camera 0 (left) or 1 (right).
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "vision/geometry.h"
#include "vision/marker_set.h"

namespace speechface::vision {

struct MarkerInit {
  // positions[camera][marker]; empty where the marker was not placed.
  std::vector<std::optional<Vec2>> positions[2];
};

MarkerInit read_marker_init(const std::filesystem::path& csv, const MarkerSet& set);
void write_marker_init(const std::filesystem::path& csv, const MarkerSet& set,
                       const MarkerInit& init);

}  // namespace speechface::vision
