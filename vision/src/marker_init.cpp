#include "vision/marker_init.h"

#include <cstdio>
#include <stdexcept>

#include "capture/csv.h"

namespace speechface::vision {

MarkerInit read_marker_init(const std::filesystem::path& path, const MarkerSet& set) {
  const capture::CsvTable t = capture::read_csv(path);
  const int c_m = t.require_column("marker"), c_c = t.require_column("camera");
  const int c_x = t.require_column("x_px"), c_y = t.require_column("y_px");
  MarkerInit init;
  for (auto& p : init.positions) p.assign(set.size(), std::nullopt);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& m = t.rows[r][static_cast<size_t>(c_m)];
    int index = -1;
    try {
      index =
          m.find('.') != std::string::npos ? set.index_of(m) : static_cast<int>(t.integer(r, c_m));
    } catch (const std::exception&) {
      index = -1;
    }
    if (index < 0 || static_cast<size_t>(index) >= set.size()) {
      throw std::runtime_error(t.where(r) + "marker '" + m + "' is not in the marker set");
    }
    const long long camera = t.integer(r, c_c);
    if (camera != 0 && camera != 1)
      throw std::runtime_error(t.where(r) + "camera must be 0 (left) or 1 (right)");
    init.positions[camera][static_cast<size_t>(index)] = Vec2{t.number(r, c_x), t.number(r, c_y)};
  }
  return init;
}

void write_marker_init(const std::filesystem::path& path, const MarkerSet& set,
                       const MarkerInit& init) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path.string() + ": cannot create");
  std::fprintf(f, "marker,camera,x_px,y_px\n");
  for (int c = 0; c < 2; ++c) {
    for (size_t i = 0; i < init.positions[c].size(); ++i) {
      if (init.positions[c][i]) {
        std::fprintf(f, "%s,%d,%.3f,%.3f\n", set[i].fdp.c_str(), c, init.positions[c][i]->x,
                     init.positions[c][i]->y);
      }
    }
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path.string() + ": writing failed");
}

}  // namespace speechface::vision
