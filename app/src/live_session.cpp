#include "live_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include <opencv2/imgproc.hpp>

#include "assets.h"
#include "background_thread.h"
#include "capture/alsa_playback.h"
#include "capture/sentence_script.h"
#include "capture/stop.h"
#include "model_building.h"
#include "overloaded.h"
#include "playback_delay.h"
#include "thread_name.h"
#include "vision/marker_snap.h"
#include "vision/marker_tracker.h"

namespace speechface::app {

using namespace std::chrono_literals;

namespace {

// The panel's picture in a layout that uploads as a texture without a
// conversion: grey as it is (one channel; the texture shows it as grey), and
// colour as RGBA (on Mesa's software renderer an RGB upload converts every
// pixel on the UI thread). Returns the channels: 1 or 4.
int to_texture_layout(const capture::Image& img, std::vector<uint8_t>& out) {
  if (img.format != capture::PixelFormat::kRgb8) {
    out.assign(img.pixels.begin(), img.pixels.end());
    return 1;
  }
  out.resize(static_cast<size_t>(img.width) * img.height * 4);
  const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.pixels.data()));
  cv::Mat rgba(img.height, img.width, CV_8UC4, out.data());
  cv::cvtColor(rgb, rgba, cv::COLOR_RGB2RGBA);  // SIMD: 0.05 ms a picture, a loop took 0.8
  return 4;
}

// Where a click places its marker on `image`: on the centre of the marker
// nearby, or exactly where clicked (Shift).
vision::Vec2 clicked_at(const ui::PlaceMarker& click, const capture::Image& image) {
  const vision::Vec2 at{click.x, click.y};
  return click.exact ? at : vision::snap_to_marker(image, at).value_or(at);
}

}  // namespace

LiveSession::LiveSession(const LiveOptions& options)
    : options_(options),
      markers_(vision::MarkerSet::load(asset_path("markers/mpeg4_27.csv"))),
      model_jobs_(
          "sf-model",
          [this](const std::string& job, const std::string& why) { log(job + " failed: " + why); },
          JobQueue::Priority::kBackground),
      jobs_("sf-jobs",
            [this](const std::string& job, const std::string& why) {
              std::lock_guard lock(mutex_);
              message_ = job + " failed: " + why;
            }),
      device_jobs_("sf-devices", [this](const std::string& job, const std::string& why) {
        std::lock_guard lock(mutex_);
        message_ = job + " failed: " + why;
        devices_changing_ = false;
      }) {
  std::filesystem::create_directories(options_.session_dir);
  causal_ = options_.causal;
  // Chessboard pairs captured in an earlier run of this session count.
  if (const auto dir = options_.session_dir / "calibration"; std::filesystem::exists(dir)) {
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().filename().string().rfind("left", 0) == 0) ++chessboard_pairs_;
  }
  script_ = capture::read_sentence_script(
      options_.script.empty() ? asset_path("scripts/paper_timit5.txt") : options_.script);
  if (options_.repetitions < 1 || options_.repetitions > 100)
    throw std::invalid_argument("repetitions must be 1 to 100, not " +
                                std::to_string(options_.repetitions));
  // §4: the sentences repeated five times, in a new random order each time
  // (the same order in every run, so that a session goes on where it stopped).
  std::mt19937 rng(7);
  for (int r = 1; r <= options_.repetitions; ++r) {
    std::vector<int> order(script_.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    for (int i : order) schedule_.emplace_back(i, r);
  }
  speaker_ = options_.speaker;
  load_left_out();
  open_capture({options_.cameras, options_.microphone, options_.frame_rate});
  try {
    message_ = devices_.rig ? "The simulated rig: two virtual cameras and the simulated speaker."
                            : "Devices started.";
    refresh_takes();
    {
      std::lock_guard lock(mutex_);
      schedule_position_ = next_unrecorded(0);  // a session goes on where it stopped
    }
    playback_thread_ = std::thread([this] { playback_loop(); });
  } catch (...) {  // the workers run already: they stop before the members go
    close_capture();
    throw;
  }
  handle(ui::RescanDevices{});  // a second or two, beside the demo model on its own thread
  if (devices_.rig) post_demo_model();
}

LiveSession::~LiveSession() {
  {
    std::lock_guard lock(mutex_);
    running_ = false;
    model_stop_.request_stop();  // a model job starting later asks its own (post_model_job)
  }
  model_jobs_.stop();
  jobs_.stop();
  device_jobs_.stop();
  if (playback_thread_.joinable()) playback_thread_.join();
  close_capture();
}

void LiveSession::log(const std::string& line) {
  std::lock_guard lock(mutex_);
  job_log_ = line;
}

void LiveSession::post_job(const std::string& name, std::function<void()> job) {
  jobs_.post(name, std::move(job));
}

void LiveSession::post_model_job(const std::string& name, const std::string& kept,
                                 std::function<void(std::stop_token)> job) {
  model_jobs_.post(name, [this, name, kept, job = std::move(job)] {
    std::stop_token stop;
    {  // the panel shows the job once Stop reaches it
      std::lock_guard lock(mutex_);
      model_stop_ = std::stop_source();
      if (!running_) model_stop_.request_stop();  // closing already
      stop = model_stop_.get_token();
      model_job_ = name;
    }
    const auto finished = [this] {
      std::lock_guard lock(mutex_);
      model_job_.clear();
    };
    try {
      job(stop);
    } catch (const capture::Stopped& e) {
      log(name + ": " + e.what() + "; " + kept);
    } catch (...) {
      finished();
      throw;
    }
    finished();
  });
}

void LiveSession::post_demo_model() {
  post_model_job("building the demo model", "Use the built-in demo model builds it again",
                 [this](std::stop_token stop) { make_demo_model(stop); });
}

std::vector<vision::Vec2> LiveSession::simulated_marker_pixels(int camera,
                                                               int64_t device_t_ns) const {
  const double t = static_cast<double>(device_t_ns) / 1e9;
  return devices_.rig->marker_pixels(camera,
                                     simulated_state(*devices_.speaker, t, devices_.sim_sway));
}

void LiveSession::vision_loop(std::shared_ptr<CaptureSession> capture) {
  name_this_thread("sf-vision");
  // The live tracker yields to the panel's frame on a loaded machine: it
  // reads the ring, which keeps two seconds for it to catch up.
  run_this_thread_in_background();
  capture::AvSlot slot = capture->slot_prototype();
  std::vector<uint8_t> copied[2];  // the next pictures, before they go to pictures_
  int channels[2] = {1, 1};
  // Clicks that came with a slot that had no picture from their camera (an
  // unpaired slot, on a loaded machine), and the time of that slot.
  std::deque<std::pair<ui::PlaceMarker, int64_t>> waiting;
  const size_t cameras = capture->camera_descriptions().size();
  const auto complete = [&] {
    for (size_t c = 0; c < cameras && c < 2; ++c)
      if (!slot.has_frame[c]) return false;
    return true;
  };
  int64_t last = -1;
  int64_t held = -1;        // the slot the pictures are held on (H), or -1
  int64_t board_slot = -1;  // the slot the last chessboard pair was taken from
  while (workers_running_) {
    bool hold = false;
    {
      std::lock_guard lock(mutex_);
      hold = hold_pictures_;
    }
    if (hold && held < 0 && last >= 0 && complete()) {  // this slot's pictures, shown now
      held = last;
      std::lock_guard lock(mutex_);
      pictures_held_ = true;
      held_since_ = std::chrono::steady_clock::now();
    } else if (!hold && held >= 0) {
      catch_up(*capture, held, slot, last);
      held = -1;
      std::lock_guard lock(mutex_);
      pictures_held_ = false;
    }
    const bool fresh = held < 0;  // a new slot: tracked and shown
    if (fresh) {
      int64_t wanted = -1;  // a take starting: every slot in order, to its first pair
      {
        std::lock_guard lock(mutex_);
        wanted = take_start_.next_wanted();
      }
      capture::AvRing::Reader at{wanted, 0};
      const bool got =
          wanted >= 0 ? capture->ring().read(at, slot) : capture->ring().read_latest(slot);
      if (!got || slot.index == last) {
        std::this_thread::sleep_for(2ms);
        continue;
      }
      last = slot.index;
    }
    std::deque<ui::PanelCommand> commands;
    bool calibrated = false;  // the cameras' own calibration: a guide for the clicks
    {
      std::lock_guard lock(mutex_);
      calibrated = calibrated_;
      commands.swap(vision_commands_);
      if (pending_calibration_) {
        tracker_->set_calibration(*pending_calibration_);
        pending_calibration_.reset();
      }
    }
    if (!fresh && commands.empty() && waiting.empty()) {  // held, and nothing clicked
      std::this_thread::sleep_for(2ms);
      continue;
    }
    // Places a clicked marker on this slot's picture; false when the slot has none
    // from its camera.
    const auto place = [&](const ui::PlaceMarker& p) {
      if (p.camera < 0 || p.camera > 1) return true;
      if (!slot.has_frame[p.camera]) return false;
      try {
        const capture::Image& img = slot.frames[p.camera].image;
        std::optional<vision::Vec2> at;
        if (p.slot >= 0 && p.slot < slot.index) at = follow_click(*capture, p, slot);
        // Clicked on this picture, or that one is gone: placed on this one.
        tracker_->place(p.camera, p.marker, at ? *at : clicked_at(p, img), img);
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        message_ = e.what();
      }
      return true;
    };
    // A click waits for its camera's next picture, up to half a second; then the
    // operator is told, never left wondering where the click went.
    for (auto it = waiting.begin(); it != waiting.end();) {
      if (place(it->first)) {
        it = waiting.erase(it);
      } else if (slot.t_ns - it->second > 500'000'000) {
        std::lock_guard lock(mutex_);
        message_ = "camera " + std::to_string(it->first.camera) +
                   " sent no picture for half a second: the click was not placed; check the "
                   "camera (Devices tab) and click again";
        it = waiting.erase(it);
      } else {
        ++it;
      }
    }
    for (const auto& command : commands) {
      std::visit(
          Overloaded{[&](const ui::PlaceMarker& p) {
                       if (!place(p)) waiting.push_back({p, slot.t_ns});
                     },
                     [&](const ui::PlaceAllFromSimulation& p) {
                       if (!devices_.rig) return;
                       if (!slot.has_frame[0] || !slot.has_frame[1]) {  // try again on a full pair
                         std::lock_guard lock(mutex_);
                         vision_commands_.push_back(p);
                         return;
                       }
                       for (int c = 0; c < 2; ++c) {
                         const auto px =
                             simulated_marker_pixels(c, slot.frames[c].info.device_t_ns);
                         for (size_t m = 0; m < px.size(); ++m)
                           tracker_->place(c, static_cast<int>(m), px[m], slot.frames[c].image);
                       }
                     },
                     [&](const ui::CaptureChessboardPair& p) {
                       if (!slot.has_frame[0] || !slot.has_frame[1]) {
                         std::lock_guard lock(mutex_);
                         message_ = "a chessboard pair needs a picture from both cameras";
                         return;
                       }
                       if (slot.index == board_slot) {  // the same pictures again
                         std::lock_guard lock(mutex_);
                         message_ = held >= 0 ? "this pair was captured already: the pictures "
                                                "are held (H); let them go, move the board, "
                                                "then capture again"
                                              : "this pair was captured already: move the board "
                                                "and capture again";
                         return;
                       }
                       board_slot = slot.index;
                       auto pair = std::make_shared<std::array<capture::Image, 2>>(
                           std::array{slot.frames[0].image, slot.frames[1].image});
                       post_job("saving a chessboard pair", [this, pair, p] {
                         save_chessboard_pair(*pair, p.inner_cols, p.inner_rows);
                       });
                     },
                     [&](const ui::MarkNotVisible& n) {
                       std::string said;
                       try {
                         tracker_->set_not_visible(n.camera, n.marker);
                         const vision::Marker& m = markers_[static_cast<size_t>(n.marker)];
                         said = m.fdp + " " + m.prompt + ": left out of the " +
                                (n.camera == 0 ? "left" : "right") +
                                " view, which cannot see it (Ask again brings it back)";
                       } catch (const std::exception& e) {
                         said = e.what();
                       }
                       std::lock_guard lock(mutex_);
                       message_ = said;
                     },
                     [&](const ui::AskAgainNotVisible&) { tracker_->ask_again_not_visible(); },
                     [&](const ui::ClearMarkers&) { tracker_->clear(); },
                     [&](const ui::CaptureNeutral&) { tracker_->capture_neutral(); },
                     [&](const auto&) {}},  // the rest are not the vision worker's
          command);
    }
    std::vector<vision::Vec2> truth[2];
    if (fresh) {
      track(slot);
      if (devices_.rig) {  // where the simulated markers really are in these pictures
        for (int c = 0; c < 2; ++c)
          if (slot.has_frame[c])
            truth[c] = simulated_marker_pixels(c, slot.frames[c].info.device_t_ns);
      }
      for (int c = 0; c < 2; ++c)  // outside the lock: the panel thread waits for none of it
        if (slot.has_frame[c]) channels[c] = to_texture_layout(slot.frames[c].image, copied[c]);
    }
    std::vector<vision::Vec2> guide[2];
    std::optional<vision::Vec2> suggestion[2];
    if (int m = 0, c = 0; calibrated && tracker_->next_to_place(m, c)) {
      guide[c] = tracker_->guide(c, m);
      if (slot.has_frame[c] && !guide[c].empty())
        suggestion[c] = tracker_->suggestion(c, m, slot.frames[c].image);
    }
    std::lock_guard lock(mutex_);
    for (int c = 0; c < 2; ++c) {
      guide_[c] = std::move(guide[c]);
      suggestion_[c] = suggestion[c];
    }
    for (int c = 0; c < 2; ++c) {
      if (!slot.has_frame[c]) continue;
      if (fresh) {  // held, the panel keeps the pictures it has
        truth_[c] = std::move(truth[c]);
        std::swap(pictures_[c], copied[c]);
        img_channels_[c] = channels[c];
        img_w_[c] = slot.frames[c].image.width;
        img_h_[c] = slot.frames[c].image.height;
        ++img_version_[c];
        img_slot_[c] = slot.index;
      }
      observations_[c] = tracker_->observations(c);
    }
    measured_ = tracker_->lips();
    markers_ready_ = !tracker_->next_to_place(next_marker_, next_camera_);
    neutral_captured_ = tracker_->neutral_captured();
  }
  std::lock_guard lock(mutex_);
  pictures_held_ = false;  // these devices' pictures, held or not, are gone
}

void LiveSession::track(const capture::AvSlot& slot) {
  tracker_->track(slot.has_frame[0] ? &slot.frames[0].image : nullptr,
                  slot.has_frame[1] ? &slot.frames[1].image : nullptr);
  std::lock_guard lock(mutex_);
  take_start_.tracked(slot.index, tracker_->observations(0), tracker_->observations(1),
                      slot.has_frame[0] && slot.has_frame[1]);
}

void LiveSession::catch_up(const CaptureSession& capture, int64_t held, capture::AvSlot& slot,
                           int64_t& last) {
  // Every slot the ring still has after the held one, in order, until the
  // newest: the markers follow the face frame by frame, as if never held.
  // Tracking a pair takes a few ms, a frame period 17: it overtakes the ring.
  capture::AvRing::Reader reader{held + 1, 0};
  while (workers_running_ && reader.next < capture.ring().written() &&
         capture.ring().read(reader, slot)) {
    track(slot);
    last = slot.index;
  }
  if (reader.dropped > 0) {
    std::lock_guard lock(mutex_);
    message_ = "the pictures were held longer than the video kept: the tracker jumped " +
               std::to_string(reader.dropped) +
               " frames; check the markers and place any lost one again";
  }
}

std::optional<vision::Vec2> LiveSession::follow_click(const CaptureSession& capture,
                                                      const ui::PlaceMarker& click,
                                                      const capture::AvSlot& now) const {
  const int c = click.camera;
  capture::AvRing::Reader reader{click.slot, 0};
  capture::AvSlot read = capture.slot_prototype();
  if (!capture.ring().read(reader, read) || read.index != click.slot || !read.has_frame[c])
    return std::nullopt;  // lapped: the ring keeps two seconds
  const vision::Vec2 at = clicked_at(click, read.frames[c].image);
  // Tracked as the live tracker tracks, picture by picture, none kept.
  vision::MarkerTracker one(1);
  try {
    one.place(0, at, read.frames[c].image);
  } catch (const std::exception&) {
    return std::nullopt;  // too near the picture's edge for a template
  }
  const auto followed = [&](const capture::Image& image) {
    one.track(image);
    return one.observations()[0].state == vision::MarkerState::kTracking;
  };
  while (reader.next < now.index && capture.ring().read(reader, read))
    if (read.index < now.index && read.has_frame[c] && !followed(read.frames[c].image))
      return std::nullopt;  // lost on the way
  if (!followed(now.frames[c].image)) return std::nullopt;
  return one.observations()[0].px;
}

void LiveSession::audio_loop(std::shared_ptr<CaptureSession> capture) {
  name_this_thread("sf-lip-sync");
  capture::AvRing::Reader reader{capture->ring().written(), 0};
  capture::AvSlot slot = capture->slot_prototype();
  std::unique_ptr<audio::StreamingLipSync> stream;
  const audio::Predictor* in_use = nullptr;
  int64_t stream_first = -1;
  std::vector<audio::LivePrediction> preds;
  const int rate = capture->microphone_description().sample_rate_hz;
  int param_col[4] = {-1, -1, -1, -1};
  while (workers_running_) {
    if (!capture->ring().read(reader, slot)) {
      std::this_thread::sleep_for(1ms);
      continue;
    }
    {
      std::lock_guard lock(mutex_);
      const auto& want = causal_ ? causal_model_ : paper_model_;
      if (!live_ || !want) {
        stream.reset();
        in_use = nullptr;
      } else if (want.get() != in_use || reset_stream_) {
        stream = std::make_unique<audio::StreamingLipSync>(want);
        in_use = want.get();
        stream_first = -1;
        reset_stream_ = false;
        const auto& names = want->model().param_names;
        for (int p = 0; p < 4; ++p) {
          param_col[p] = -1;
          for (size_t c = 0; c < names.size(); ++c) {
            if (names[c] == "v" + std::to_string(p + 1)) param_col[p] = static_cast<int>(c);
          }
        }
      }
      if (audio_out_) {
        playback_.insert(playback_.end(), slot.audio.begin(), slot.audio.end());
        if (playback_.size() > 16000 * 2)
          playback_.erase(playback_.begin(), playback_.end() - 16000);
      }
    }
    if (!stream || slot.audio.empty()) continue;
    if (stream_first < 0) stream_first = slot.audio_first;
    preds.clear();
    stream->push(slot.audio.data(), slot.audio.size(), preds);
    if (preds.empty()) continue;
    std::lock_guard lock(mutex_);
    for (const auto& p : preds) {
      for (int k = 0; k < 4; ++k) {
        lips_[static_cast<size_t>(k)] =
            param_col[k] >= 0 ? p.params[static_cast<size_t>(param_col[k])] : 0.0;
        history_[k].push_back(static_cast<float>(lips_[static_cast<size_t>(k)]));
        if (history_[k].size() > 300) history_[k].erase(history_[k].begin());
      }
      // When the block's last sound was made: its place on this slot's timeline.
      const double offset_s =
          static_cast<double>(p.block_end_sample + stream_first - slot.audio_first) / rate;
      lips_audio_ns_ = slot.t_ns + static_cast<int64_t>(offset_s * 1e9);
    }
    ++lips_made_;
    lips_made_at_ = std::chrono::steady_clock::now();
    lips_arrived_.notify_all();
  }
}

void LiveSession::playback_loop() {
  name_this_thread("sf-playback");
  std::unique_ptr<capture::AlsaPlayback> out;
  std::vector<int16_t> chunk;
  const audio::Predictor* opened_for = nullptr;  // the model whose delay the output has
  int64_t output_delay = 0;                      // and that delay, in samples
  while (running_) {
    bool want = false;
    int64_t delay_samples = 0;
    const audio::Predictor* model = nullptr;
    {
      std::lock_guard lock(mutex_);
      want = audio_out_;
      model = (causal_ ? causal_model_ : paper_model_).get();
      if (!out || model != opened_for) delay_samples = playback_delay_samples();
    }
    if (!want) {
      out.reset();
      std::this_thread::sleep_for(20ms);
      continue;
    }
    if (out && model != opened_for) out.reset();  // another mode: another delay to match
    if (!out) {
      try {
        out = std::make_unique<capture::AlsaPlayback>(options_.audio_out, 16000);
        opened_for = model;
        output_delay = delay_samples;
        // Start behind by as much as the face lags the voice, so sound and face meet.
        std::vector<int16_t> silence(static_cast<size_t>(delay_samples), 0);
        out->write(silence.data(), silence.size());
        std::lock_guard lock(mutex_);
        audio_out_status_ = "audio out: delayed " + std::to_string(delay_samples * 1000 / 16000) +
                            " ms on alsa:" + options_.audio_out;
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        audio_out_status_ =
            std::string(e.what()) +
            "; speechface panel --audio-out DEVICE plays on another (aplay -L lists them)";
        audio_out_ = false;
        continue;
      }
    }
    {
      std::lock_guard lock(mutex_);
      chunk.assign(playback_.begin(), playback_.end());
      playback_.clear();
    }
    if (chunk.empty()) {
      std::this_thread::sleep_for(5ms);
      continue;
    }
    const uint64_t underruns = out->underruns();
    if (!out->write(chunk.data(), chunk.size())) {
      std::lock_guard lock(mutex_);
      audio_out_status_ = "audio out stopped";
      audio_out_ = false;
      continue;
    }
    if (out->underruns() != underruns) {
      // The device ran dry (this thread was held up): the delay it held is
      // gone. What is queued again, here and in the device, is made up to the
      // delay with silence, or cut to it, so that sound and face meet again.
      std::lock_guard lock(mutex_);
      restore_playback_delay(playback_, out->queued(), output_delay);
      audio_out_status_ = "audio out: ran dry " + std::to_string(out->underruns()) +
                          " times, delayed " + std::to_string(output_delay * 1000 / 16000) +
                          " ms again on alsa:" + options_.audio_out;
    }
  }
}

int64_t LiveSession::playback_delay_samples() const {
  // Until the face's own lag has been measured (a second of frames), the look-ahead alone.
  if (latencies_.size() < 60) return lookahead_samples();
  return std::max(lookahead_samples(),
                  static_cast<int64_t>(std::lround(latency_median_p95().first * 16.0)));
}

int64_t LiveSession::lookahead_samples() const {
  return causal_ ? causal_lookahead_samples_ : paper_lookahead_samples_;
}

std::pair<double, double> LiveSession::latency_median_p95() const {
  if (latencies_.empty()) return {0, 0};
  std::vector<double> l(latencies_.begin(), latencies_.end());
  std::sort(l.begin(), l.end());
  return {l[l.size() / 2], l[std::min(l.size() - 1, l.size() * 95 / 100)]};
}

bool LiveSession::simulated() const {
  std::lock_guard lock(mutex_);
  return static_cast<bool>(devices_.rig);
}

bool LiveSession::wait_for_model(double timeout_s) {
  std::unique_lock lock(mutex_);
  // Only the simulated rig builds a model by itself (the demo model): on real
  // devices there is none until one is trained, and nothing to wait for.
  return model_ready_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    return paper_model_ != nullptr || !devices_.rig;
  }) && paper_model_ != nullptr;
}

void LiveSession::set_models(std::shared_ptr<const audio::Predictor> paper,
                             std::shared_ptr<const audio::Predictor> causal,
                             const std::string& summary) {
  // How far each model looks ahead: once here, not each frame (it builds a feature extractor).
  const auto lookahead = [](const std::shared_ptr<const audio::Predictor>& m) {
    return m ? audio::StreamingLipSync(m).latency_samples() : int64_t{0};
  };
  const int64_t paper_lookahead = lookahead(paper), causal_lookahead = lookahead(causal);
  {
    std::lock_guard lock(mutex_);
    paper_lookahead_samples_ = paper_lookahead;
    causal_lookahead_samples_ = causal_lookahead;
    paper_model_ = std::move(paper);
    causal_model_ = std::move(causal);
    model_summary_ = summary;
    reset_stream_ = true;
    if (options_.live_on_start) live_ = true;
  }
  model_ready_.notify_all();
}

std::array<double, 4> LiveSession::face_lips(int64_t* audio_time_ns) {
  std::lock_guard lock(mutex_);
  lips_read_ = lips_made_;  // shown or not, none of them is news any more
  if (live_ && paper_model_) {
    *audio_time_ns = lips_audio_ns_;
    return lips_;
  }
  *audio_time_ns = 0;
  return measured_ ? *measured_ : std::array<double, 4>{};
}

void LiveSession::wait_for_new_lips(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  lips_arrived_.wait_until(lock, deadline, [&] { return lips_made_ != lips_read_; });
}

bool LiveSession::lips_coming() const {
  std::lock_guard lock(mutex_);
  return live_ && std::chrono::steady_clock::now() - lips_made_at_ < 100ms;
}

void LiveSession::face_shown(int64_t audio_time_ns, int64_t now_ns) {
  static thread_local int64_t last = 0;
  if (audio_time_ns == 0 || audio_time_ns == last) return;
  last = audio_time_ns;
  std::lock_guard lock(mutex_);
  latencies_.push_back(static_cast<double>(now_ns - audio_time_ns) / 1e6);
  if (latencies_.size() > 240) latencies_.pop_front();
}

}  // namespace speechface::app
