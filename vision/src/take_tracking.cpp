#include "vision/take_tracking.h"

#include <stdexcept>

#include "capture/line_file.h"
#include "capture/stop.h"
#include "vision/face_reconstruction.h"

namespace speechface::vision {

TakeTrackingSummary track_take(capture::TakeReader& take, const MarkerSet& set,
                               const StereoCalibration& calibration, const MarkerInit& init,
                               const TakeTrackingOptions& options,
                               const std::filesystem::path& out_dir, const std::string& id) {
  const auto& cams = take.info().cameras;
  if (cams.size() != 2)
    throw std::runtime_error("tracking needs a take from two cameras; this one has " +
                             std::to_string(cams.size()));
  for (const auto& c : cams) calibration.check_image_size(c.width, c.height);
  std::filesystem::create_directories(out_dir);
  MarkerTracker trackers[2] = {MarkerTracker(set.size(), options.tracker),
                               MarkerTracker(set.size(), options.tracker)};
  FaceReconstructor recon(set, calibration);
  const int rate = take.info().microphone.sample_rate_hz;
  const int64_t wav_first =
      take.audio_chunks().empty() ? 0 : take.audio_chunks().front().first_sample;

  // Each file whole or not at all: a take stopped or failed leaves none of its files.
  using capture::LineFile;
  LineFile f2d(out_dir / (id + "_markers2d.csv"),
               "frame,t_s,camera,marker,x_px,y_px,confidence,state", LineFile::Mode::kWhole);
  LineFile f3d(out_dir / (id + "_markers3d.csv"),
               "frame,t_s,marker,x_mm,y_mm,z_mm,residual_px,view", LineFile::Mode::kWhole);
  std::vector<std::pair<double, LipParameters>> lips;
  TakeTrackingSummary summary;
  capture::FrameRecord rec[2];
  capture::Image img[2];
  bool have[2] = {take.next_frame(0, rec[0], img[0]), take.next_frame(1, rec[1], img[1])};
  bool placed = false;
  std::vector<MarkerState> prev_state[2];
  for (const capture::SlotRecord& slot : take.slots()) {
    capture::stop_if_asked(options.stop, "while tracking take ", id);
    bool in_slot[2] = {false, false};
    for (int c = 0; c < 2; ++c) {
      // Advance this camera's frames to the slot's sequence (skipping frames whose pixels were not
      // kept).
      while (have[c] && slot.sequence[c] >= 0 &&
             static_cast<int64_t>(rec[c].sequence) < slot.sequence[c]) {
        have[c] = take.next_frame(c, rec[c], img[c]);
      }
      in_slot[c] = have[c] && slot.sequence[c] >= 0 &&
                   static_cast<int64_t>(rec[c].sequence) == slot.sequence[c];
    }
    if (!placed) {
      if (!in_slot[0] || !in_slot[1]) continue;  // the first frame pair places the markers
      for (int c = 0; c < 2; ++c) {
        for (size_t m = 0; m < set.size(); ++m) {
          if (init.positions[c][m]) trackers[c].place(m, *init.positions[c][m], img[c]);
        }
        prev_state[c].assign(set.size(), MarkerState::kTracking);
      }
      placed = true;
    } else {
      for (int c = 0; c < 2; ++c) {
        if (in_slot[c]) trackers[c].track(img[c]);
      }
    }
    const double t_s = static_cast<double>(slot.audio_first - wav_first) / rate;
    const int64_t frame = summary.frames++;
    for (int c = 0; c < 2; ++c) {
      const auto& obs = trackers[c].observations();
      for (size_t m = 0; m < set.size(); ++m) {
        f2d.line("%lld,%.6f,%d,%s,%.3f,%.3f,%.4f,%s", static_cast<long long>(frame), t_s, c,
                 set[m].fdp.c_str(), obs[m].px.x, obs[m].px.y, obs[m].confidence,
                 to_string(obs[m].state));
        if (obs[m].state == MarkerState::kLost && prev_state[c][m] == MarkerState::kTracking) {
          summary.lost.push_back(set[m].fdp + " (" + set[m].prompt + ") lost in camera " +
                                 std::to_string(c) + " at frame " + std::to_string(frame));
        }
        prev_state[c][m] = obs[m].state;
      }
    }
    // A camera without a frame in this slot gives no 3D for it.
    std::vector<MarkerObservation> views[2] = {trackers[0].observations(),
                                               trackers[1].observations()};
    for (int c = 0; c < 2; ++c) {
      if (!in_slot[c]) {
        for (auto& o : views[c]) o.state = MarkerState::kLost;
      }
    }
    const ReconstructedFrame r = recon.add(views[0], views[1]);
    for (size_t m = 0; m < set.size(); ++m) {
      if (r.view[m] != MarkerView::kBoth) continue;
      const Vec3& p = r.markers_in_cam[m];
      f3d.line("%lld,%.6f,%s,%.3f,%.3f,%.3f,%.3f,%s", static_cast<long long>(frame), t_s,
               set[m].fdp.c_str(), p.x, p.y, p.z, r.residual_px[m], to_string(r.view[m]));
    }
    if (r.lips_mm) lips.emplace_back(t_s, *r.lips_mm);
    if (options.keep_markers_in_head) {
      auto& in_head = summary.markers_in_head.emplace_back(set.size());
      for (size_t m = 0; m < set.size(); ++m) {
        if (r.head_found && r.view[m] == MarkerView::kBoth) in_head[m] = r.markers_in_head[m];
      }
    }
  }
  if (!placed) throw std::runtime_error("the take has no frame pair to place the markers on");
  std::vector<std::optional<LipParameters>> raw;
  for (const auto& [t, l] : lips) raw.emplace_back(l);
  const auto neutral = neutral_lips(raw, options.neutral_frames);
  if (!neutral)
    throw std::runtime_error(
        "no frame of the take shows the lip, nose and chin markers in both cameras");
  f2d.close();
  f3d.close();
  LineFile traj(out_dir / (id + ".csv"), "t_s,v1,v2,v3,v4", LineFile::Mode::kWhole);
  for (const auto& [t, l] : lips) {
    traj.line("%.6f,%.4f,%.4f,%.4f,%.4f", t, l[0] - (*neutral)[0], l[1] - (*neutral)[1],
              l[2] - (*neutral)[2], l[3] - (*neutral)[3]);
  }
  traj.close();  // last: a take with its <id>.csv is tracked
  summary.frames_with_lips = lips.size();
  return summary;
}

}  // namespace speechface::vision
