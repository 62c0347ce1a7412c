// MPEG-4 FAP files, ASCII (the format the Genova Facial Animation Engine and
// Xface read, §3.4):
//   2.1 <name> <fps> <frames>          header (lines starting with '#' are comments)
//   then per frame two lines:
//   <68 zeros and ones>                which FAPs the frame sets
//   <frame number> <values...>         the set FAPs' values in order, in FAP units;
//                                      FAP 1 (viseme) takes 4 numbers, FAP 2
//                                      (expression) 6, every other FAP one.
// A malformed file gets an error naming its line.
#pragma once

#include <array>
#include <bitset>
#include <filesystem>
#include <string>
#include <vector>

#include "render/mpeg4.h"

namespace speechface::render {

struct FapFrame {
  int number = 0;
  std::bitset<kFapCount> mask;         // bit i: FAP i+1 is set
  std::array<int, kFapCount> value{};  // FAPs 3..68 (index FAP−1), in FAP units
  std::array<int, 4> viseme{};         // select1, select2, blend, def
  std::array<int, 6> expression{};     // select1, intensity1, select2, intensity2, init_face, def
  bool has(int fap_number) const { return mask.test(static_cast<size_t>(fap_number - 1)); }
  void set(int fap_number, int v) {
    mask.set(static_cast<size_t>(fap_number - 1));
    value[static_cast<size_t>(fap_number - 1)] = v;
  }
  int get(int fap_number) const {
    return has(fap_number) ? value[static_cast<size_t>(fap_number - 1)] : 0;
  }
  bool operator==(const FapFrame&) const = default;
};

struct FapSequence {
  std::string name = "speechface";
  double fps = 25.0;
  std::vector<FapFrame> frames;
};

FapSequence read_fap_file(const std::filesystem::path& path);
void write_fap_file(const std::filesystem::path& path, const FapSequence& sequence);

}  // namespace speechface::render
