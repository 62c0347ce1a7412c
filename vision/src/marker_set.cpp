#include "vision/marker_set.h"

#include <set>
#include <stdexcept>

#include "capture/csv.h"

namespace speechface::vision {
namespace {

MarkerRole parse_role(const std::string& s) {
  if (s == "lip") return MarkerRole::kLip;
  if (s == "jaw") return MarkerRole::kJaw;
  if (s == "nose") return MarkerRole::kNose;
  if (s == "cheek") return MarkerRole::kCheek;
  if (s == "rigid") return MarkerRole::kRigid;
  return MarkerRole::kInvalid;
}

}  // namespace

MarkerSet MarkerSet::load(const std::filesystem::path& path) {
  const capture::CsvTable t = capture::read_csv(path);
  const int c_id = t.require_column("id"), c_fdp = t.require_column("fdp"),
            c_role = t.require_column("role"), c_prompt = t.require_column("prompt"),
            c_x = t.require_column("x_mm"), c_y = t.require_column("y_mm"),
            c_z = t.require_column("z_mm");
  MarkerSet set;
  std::set<std::string> fdps;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    Marker m;
    m.id = static_cast<int>(t.integer(r, c_id));
    if (m.id != static_cast<int>(r)) {
      throw std::runtime_error(t.where(r) + "marker ids must count 0, 1, 2, ... in order");
    }
    m.fdp = t.rows[r][static_cast<size_t>(c_fdp)];
    if (!fdps.insert(m.fdp).second) {
      throw std::runtime_error(t.where(r) + "feature point " + m.fdp + " appears twice");
    }
    m.role = parse_role(t.rows[r][static_cast<size_t>(c_role)]);
    if (m.role == MarkerRole::kInvalid) {
      throw std::runtime_error(t.where(r) + "role must be lip, jaw, nose, cheek or rigid");
    }
    m.prompt = t.rows[r][static_cast<size_t>(c_prompt)];
    m.neutral_in_head_mm = {t.number(r, c_x), t.number(r, c_y), t.number(r, c_z)};
    set.markers_.push_back(std::move(m));
  }
  if (set.with_role(MarkerRole::kRigid).size() < 3) {
    throw std::runtime_error(path.string() + ": at least 3 rigid markers are needed");
  }
  LipLandmarks::from(set);  // the lip parameters' feature points must be there
  return set;
}

int MarkerSet::index_of(const std::string& fdp) const {
  for (const auto& m : markers_) {
    if (m.fdp == fdp) return m.id;
  }
  throw std::runtime_error("the marker set has no feature point " + fdp);
}

std::vector<int> MarkerSet::with_role(MarkerRole role) const {
  std::vector<int> out;
  for (const auto& m : markers_) {
    if (m.role == role) out.push_back(m.id);
  }
  return out;
}

LipLandmarks LipLandmarks::from(const MarkerSet& s) {
  return {s.index_of("8.3"), s.index_of("8.4"), s.index_of("8.1"),
          s.index_of("8.2"), s.index_of("9.3"), s.index_of("2.10")};
}

}  // namespace speechface::vision
