#include "take_json.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "capture/whole_file.h"

namespace speechface::capture::detail {

void write_take_json(const std::filesystem::path& path, const TakeInfo& info) {
  nlohmann::json j;
  j["format"] = "speechface-take-1";
  j["speaker"] = info.speaker;
  j["sentence"] = info.sentence;
  j["repetition"] = info.repetition;
  j["neutral"] = info.neutral;
  j["calibration"] = info.calibration_file;
  j["start_time_utc"] = info.start_time_utc;
  j["status"] = info.status;
  j["cameras"] = nlohmann::json::array();
  for (const auto& c : info.cameras) {
    j["cameras"].push_back({{"id", c.id},
                            {"width", c.width},
                            {"height", c.height},
                            {"format", std::string(to_string(c.format))},
                            {"fps", c.fps}});
  }
  j["microphone"] = {{"id", info.microphone.id},
                     {"sample_rate_hz", info.microphone.sample_rate_hz}};
  j["video_codec"] = info.video_codec;
  write_file_whole(path, {j.dump(2), "\n"});
}

TakeInfo read_take_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": missing; is this a take directory?");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": malformed JSON (" + e.what() + ")");
  }
  try {
    if (j.at("format") != "speechface-take-1") {
      throw std::runtime_error("format is not speechface-take-1");
    }
    TakeInfo t;
    t.speaker = j.value("speaker", "");
    t.sentence = j.value("sentence", "");
    t.repetition = j.value("repetition", 0);
    t.neutral = j.value("neutral", false);
    t.calibration_file = j.value("calibration", "");
    t.start_time_utc = j.value("start_time_utc", "");
    t.status = j.value("status", "");
    for (const auto& c : j.at("cameras")) {
      CameraDescription d;
      d.id = c.at("id");
      d.width = c.at("width");
      d.height = c.at("height");
      const std::string f = c.at("format");
      d.format = f == "mono8"  ? PixelFormat::kMono8
                 : f == "rgb8" ? PixelFormat::kRgb8
                               : PixelFormat::kInvalid;
      if (d.format == PixelFormat::kInvalid) throw std::runtime_error("camera format '" + f + "'");
      d.fps = c.at("fps");
      t.cameras.push_back(d);
    }
    t.microphone.id = j.at("microphone").at("id");
    t.microphone.sample_rate_hz = j.at("microphone").at("sample_rate_hz");
    t.video_codec = j.value("video_codec", "ffvhuff");
    return t;
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": not a speechface take description (" + e.what() +
                             ")");
  }
}

}  // namespace speechface::capture::detail
