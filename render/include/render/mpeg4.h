// MPEG-4 facial animation (ISO/IEC 14496-2): feature points, FAP units and
// the 68 facial animation parameters.
//
// FAP units are fractions of distances on the neutral face (14496-2 Annex C):
//   IRISD  iris diameter (upper to lower eyelid) / 1024
//   ES     eye separation (pupil to pupil) / 1024
//   ENS    eye-nose separation (eyes' height to the nose bottom) / 1024
//   MNS    mouth-nose separation (nose bottom to mouth middle) / 1024
//   MW     mouth width (corner to corner) / 1024
//   AU     angle unit, 1e-5 rad
// Each FAP moves one feature point along one axis of the face (x towards the
// face's left, y up, z out of the face), in its unit; `sign` is the axis
// direction of a positive value ("open_jaw" positive moves 2.1 down: y, −1).
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace speechface::render {

enum class Fapu : int { kNone = 0, kIrisd, kEs, kEns, kMns, kMw, kAu };
const char* to_string(Fapu u);

enum class Axis : int { kNone = 0, kX, kY, kZ, kRotX, kRotY, kRotZ };

struct FapDefinition {
  int number;        // 1..68
  const char* name;  // "open_jaw"
  Fapu unit;
  const char* fp;  // feature point moved ("2.1"), or "" (visemes, expressions, rotations)
  Axis axis;
  int sign;  // +1 or −1: direction of a positive value along `axis`
  bool bidirectional;
};

inline constexpr int kFapCount = 68;
const std::array<FapDefinition, kFapCount>& fap_table();
const FapDefinition& fap(int number);  // 1-based; throws outside 1..68

struct FapUnits {
  double irisd = 0, es = 0, ens = 0, mns = 0, mw = 0;  // already divided by 1024
  double of(Fapu u) const;                             // AU is 1e-5
};

}  // namespace speechface::render
