// The facial marker set: 27 markers at MPEG-4 feature points (§3.2), loaded
// from assets/markers/mpeg4_27.csv with each marker's feature point, role, the
// prompt the operator sees when placing it, and a typical neutral position.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vision/geometry.h"

namespace speechface::vision {

enum class MarkerRole : int { kInvalid = 0, kLip, kJaw, kNose, kCheek, kRigid };

struct Marker {
  int id = 0;
  std::string fdp;  // MPEG-4 feature point, e.g. "8.3"
  MarkerRole role = MarkerRole::kInvalid;
  std::string prompt;  // "left lip corner"
  Vec3 neutral_in_head_mm;
};

class MarkerSet {
 public:
  // Throws naming the file and line on a malformed set.
  static MarkerSet load(const std::filesystem::path& csv);

  const std::vector<Marker>& markers() const { return markers_; }
  size_t size() const { return markers_.size(); }
  const Marker& operator[](size_t i) const { return markers_[i]; }
  // Index of the marker at a feature point; throws when the set lacks it.
  int index_of(const std::string& fdp) const;
  std::vector<int> with_role(MarkerRole role) const;

 private:
  std::vector<Marker> markers_;
};

// The feature points the lip parameters are measured between (§3.2).
struct LipLandmarks {
  int left_corner, right_corner;  // v1: 8.3, 8.4
  int upper_lip, lower_lip;       // v2: 8.1, 8.2
  int nose, chin;                 // v3: 9.3, 2.10; v4: nose to 8.2
  static LipLandmarks from(const MarkerSet& set);
};

}  // namespace speechface::vision
