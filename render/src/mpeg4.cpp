#include "render/mpeg4.h"

#include <stdexcept>
#include <string>

namespace speechface::render {

const char* to_string(Fapu u) {
  switch (u) {
    case Fapu::kIrisd:
      return "IRISD";
    case Fapu::kEs:
      return "ES";
    case Fapu::kEns:
      return "ENS";
    case Fapu::kMns:
      return "MNS";
    case Fapu::kMw:
      return "MW";
    case Fapu::kAu:
      return "AU";
    default:
      return "-";
  }
}

double FapUnits::of(Fapu u) const {
  switch (u) {
    case Fapu::kIrisd:
      return irisd;
    case Fapu::kEs:
      return es;
    case Fapu::kEns:
      return ens;
    case Fapu::kMns:
      return mns;
    case Fapu::kMw:
      return mw;
    case Fapu::kAu:
      return 1e-5;
    default:
      return 0;
  }
}

namespace {
using A = Axis;
using U = Fapu;
// ISO/IEC 14496-2 Table C-1 (FAP number, name, unit, feature point, direction).
constexpr std::array<FapDefinition, kFapCount> kTable{{
    {1, "viseme", U::kNone, "", A::kNone, 0, false},
    {2, "expression", U::kNone, "", A::kNone, 0, false},
    {3, "open_jaw", U::kMns, "2.1", A::kY, -1, false},
    {4, "lower_t_midlip", U::kMns, "2.2", A::kY, -1, true},
    {5, "raise_b_midlip", U::kMns, "2.3", A::kY, 1, true},
    {6, "stretch_l_cornerlip", U::kMw, "2.4", A::kX, 1, true},
    {7, "stretch_r_cornerlip", U::kMw, "2.5", A::kX, -1, true},
    {8, "lower_t_lip_lm", U::kMns, "2.6", A::kY, -1, true},
    {9, "lower_t_lip_rm", U::kMns, "2.7", A::kY, -1, true},
    {10, "raise_b_lip_lm", U::kMns, "2.8", A::kY, 1, true},
    {11, "raise_b_lip_rm", U::kMns, "2.9", A::kY, 1, true},
    {12, "raise_l_cornerlip", U::kMns, "2.4", A::kY, 1, true},
    {13, "raise_r_cornerlip", U::kMns, "2.5", A::kY, 1, true},
    {14, "thrust_jaw", U::kMns, "2.1", A::kZ, 1, false},
    {15, "shift_jaw", U::kMw, "2.1", A::kX, 1, true},
    {16, "push_b_lip", U::kMns, "2.3", A::kZ, 1, true},
    {17, "push_t_lip", U::kMns, "2.2", A::kZ, 1, true},
    {18, "depress_chin", U::kMns, "2.10", A::kY, 1, false},
    {19, "close_t_l_eyelid", U::kIrisd, "3.1", A::kY, -1, true},
    {20, "close_t_r_eyelid", U::kIrisd, "3.2", A::kY, -1, true},
    {21, "close_b_l_eyelid", U::kIrisd, "3.3", A::kY, 1, true},
    {22, "close_b_r_eyelid", U::kIrisd, "3.4", A::kY, 1, true},
    {23, "yaw_l_eyeball", U::kAu, "3.5", A::kRotY, 1, true},
    {24, "yaw_r_eyeball", U::kAu, "3.6", A::kRotY, 1, true},
    {25, "pitch_l_eyeball", U::kAu, "3.5", A::kRotX, 1, true},
    {26, "pitch_r_eyeball", U::kAu, "3.6", A::kRotX, 1, true},
    {27, "thrust_l_eyeball", U::kEs, "3.5", A::kZ, 1, true},
    {28, "thrust_r_eyeball", U::kEs, "3.6", A::kZ, 1, true},
    {29, "dilate_l_pupil", U::kIrisd, "3.5", A::kNone, 1, true},
    {30, "dilate_r_pupil", U::kIrisd, "3.6", A::kNone, 1, true},
    {31, "raise_l_i_eyebrow", U::kEns, "4.1", A::kY, 1, true},
    {32, "raise_r_i_eyebrow", U::kEns, "4.2", A::kY, 1, true},
    {33, "raise_l_m_eyebrow", U::kEns, "4.3", A::kY, 1, true},
    {34, "raise_r_m_eyebrow", U::kEns, "4.4", A::kY, 1, true},
    {35, "raise_l_o_eyebrow", U::kEns, "4.5", A::kY, 1, true},
    {36, "raise_r_o_eyebrow", U::kEns, "4.6", A::kY, 1, true},
    {37, "squeeze_l_eyebrow", U::kEs, "4.1", A::kX, -1, true},
    {38, "squeeze_r_eyebrow", U::kEs, "4.2", A::kX, 1, true},
    {39, "puff_l_cheek", U::kEs, "5.1", A::kX, 1, true},
    {40, "puff_r_cheek", U::kEs, "5.2", A::kX, -1, true},
    {41, "lift_l_cheek", U::kEns, "5.1", A::kY, 1, false},
    {42, "lift_r_cheek", U::kEns, "5.2", A::kY, 1, false},
    {43, "shift_tongue_tip", U::kMw, "6.1", A::kX, 1, true},
    {44, "raise_tongue_tip", U::kMns, "6.1", A::kY, 1, true},
    {45, "thrust_tongue_tip", U::kMw, "6.1", A::kZ, 1, true},
    {46, "raise_tongue", U::kMns, "6.2", A::kY, 1, true},
    {47, "tongue_roll", U::kAu, "6.3", A::kRotZ, 1, true},
    {48, "head_pitch", U::kAu, "", A::kRotX, 1, true},
    {49, "head_yaw", U::kAu, "", A::kRotY, 1, true},
    {50, "head_roll", U::kAu, "", A::kRotZ, 1, true},
    {51, "lower_t_midlip_o", U::kMns, "8.1", A::kY, -1, true},
    {52, "raise_b_midlip_o", U::kMns, "8.2", A::kY, 1, true},
    {53, "stretch_l_cornerlip_o", U::kMw, "8.3", A::kX, 1, true},
    {54, "stretch_r_cornerlip_o", U::kMw, "8.4", A::kX, -1, true},
    {55, "lower_t_lip_lm_o", U::kMns, "8.5", A::kY, -1, true},
    {56, "lower_t_lip_rm_o", U::kMns, "8.6", A::kY, -1, true},
    {57, "raise_b_lip_lm_o", U::kMns, "8.7", A::kY, 1, true},
    {58, "raise_b_lip_rm_o", U::kMns, "8.8", A::kY, 1, true},
    {59, "raise_l_cornerlip_o", U::kMns, "8.3", A::kY, 1, true},
    {60, "raise_r_cornerlip_o", U::kMns, "8.4", A::kY, 1, true},
    {61, "stretch_l_nose", U::kEns, "9.1", A::kX, 1, true},
    {62, "stretch_r_nose", U::kEns, "9.2", A::kX, -1, true},
    {63, "raise_nose", U::kEns, "9.3", A::kY, 1, true},
    {64, "bend_nose", U::kEns, "9.3", A::kX, 1, true},
    {65, "raise_l_ear", U::kEns, "10.1", A::kY, 1, true},
    {66, "raise_r_ear", U::kEns, "10.2", A::kY, 1, true},
    {67, "pull_l_ear", U::kEns, "10.3", A::kX, 1, true},
    {68, "pull_r_ear", U::kEns, "10.4", A::kX, -1, true},
}};
}  // namespace

const std::array<FapDefinition, kFapCount>& fap_table() {
  return kTable;
}

const FapDefinition& fap(int number) {
  if (number < 1 || number > kFapCount) {
    throw std::out_of_range("FAP numbers run 1..68, not " + std::to_string(number));
  }
  return kTable[static_cast<size_t>(number - 1)];
}

}  // namespace speechface::render
