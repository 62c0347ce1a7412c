#include "marker_fap_file.h"

#include "render/marker_faps.h"

namespace speechface::app {

render::FapSequence marker_fap_sequence(
    const vision::MarkerSet& set,
    const std::vector<std::vector<std::optional<vision::Vec3>>>& frames, size_t neutral_frames,
    double fps, const std::string& name) {
  std::vector<vision::Vec3> sum(set.size());
  std::vector<size_t> count(set.size(), 0);
  for (const auto& f : frames) {
    for (size_t m = 0; m < set.size() && m < f.size(); ++m) {
      if (f[m] && count[m] < neutral_frames) {
        sum[m] = sum[m] + *f[m];
        ++count[m];
      }
    }
  }
  render::MarkerDisplacements neutral;
  for (size_t m = 0; m < set.size(); ++m) {
    if (count[m] == 0) continue;
    const vision::Vec3 p = sum[m] * (1.0 / static_cast<double>(count[m]));
    neutral[set[m].fdp] = {p.x, p.y, p.z};
  }
  const render::FapUnits units = render::fapu_from_markers(neutral);
  render::FapSequence seq;
  seq.name = name;
  seq.fps = fps;
  for (size_t k = 0; k < frames.size(); ++k) {
    render::MarkerDisplacements d;
    for (size_t m = 0; m < set.size() && m < frames[k].size(); ++m) {
      const auto it = neutral.find(set[m].fdp);
      if (!frames[k][m] || it == neutral.end()) continue;
      const vision::Vec3& p = *frames[k][m];
      d[set[m].fdp] = {p.x - it->second[0], p.y - it->second[1], p.z - it->second[2]};
    }
    // The lower lip rides the jaw one to one: the convention for any player.
    seq.frames.push_back(render::markers_to_faps(d, units, static_cast<int>(k)));
  }
  return seq;
}

}  // namespace speechface::app
