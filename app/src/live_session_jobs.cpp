// LiveSession's long jobs: the model's (the demo model, tracking takes,
// training, evaluating) on the model's job thread, and the session's
// (recording, calibrating, chessboard pairs, looking for devices) on its own.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "assets.h"
#include "audio/corpus.h"
#include "audio/evaluation.h"
#include "corpus_evaluation.h"
#include "image_file.h"
#include "live_session.h"
#include "model_building.h"
#include "vision/marker_init.h"
#include "vision/take_tracking.h"

namespace speechface::app {

using namespace std::chrono_literals;

void LiveSession::make_demo_model(std::stop_token stop) {
  log("making the simulated speaker's corpus (25 takes) and training...");
  const auto dir = ensure_demo_corpus(cache_dir() / "demo" / "corpus", stop);
  const LipSyncModels m = train_lip_sync_models(dir, cache_dir() / "demo" / "models", {}, stop);
  set_models(m.paper, m.causal, "demo " + m.summary);
  log("the demo model is live: the face follows the simulated speaker");
}

std::filesystem::path LiveSession::next_take_dir(int sentence, int repetition) {
  std::string speaker;
  {
    std::lock_guard lock(mutex_);
    speaker = speaker_;
  }
  for (char& c : speaker) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  const std::string base =
      speaker + "_r" + std::to_string(repetition) + "_s" + std::to_string(sentence + 1);
  auto dir = options_.session_dir / "takes" / base;
  for (int n = 2; std::filesystem::exists(dir); ++n)
    dir = options_.session_dir / "takes" / (base + "_" + std::to_string(n));
  return dir;
}

// The first frame pair's marker positions, for tracking the take: where the
// live tracker had the operator's markers on it (init.csv), and on the
// simulated rig also where they really were (sim_init.csv). False when no
// marker was placed then.
bool LiveSession::write_take_init(const std::filesystem::path& take) {
  std::optional<vision::MarkerInit> live;
  {
    std::lock_guard lock(mutex_);
    live = take_start_.result();
    take_start_.reset();
  }
  bool placed = false;
  if (live) {
    for (const auto& view : live->positions)
      for (const auto& p : view) placed = placed || p.has_value();
    if (placed) vision::write_marker_init(take / "init.csv", markers_, *live);
  }
  capture::TakeReader reader(take);
  if (reader.frames().empty()) return placed;
  vision::MarkerInit init;
  if (devices_.rig) {
    for (int c = 0; c < 2; ++c) {
      for (const auto& p : simulated_marker_pixels(c, reader.frames().front().device_t_ns))
        init.positions[c].push_back(p);
    }
    vision::write_marker_init(take / "sim_init.csv", markers_, init);
  }
  return placed;
}

// Devices do not change while it runs: StartRecording set scripted_recording_,
// which holds every change off until the take is over.
void LiveSession::record_take() {
  int sentence = 0, repetition = 0;
  std::string speaker;
  std::optional<vision::StereoCalibration> calibration;  // the take's: the cameras' as it began
  const auto capture = this->capture();
  {
    std::lock_guard lock(mutex_);
    if (calibrated_) calibration = calibration_;
    if (!scripted_recording_) {  // stopped while it waited in the queue
      message_ = "take cancelled";
      return;
    }
    std::tie(sentence, repetition) = schedule_[static_cast<size_t>(schedule_position_)];
    speaker = speaker_;
  }
  const auto dir = next_take_dir(sentence, repetition);
  capture::TakeInfo info;
  info.speaker = speaker;
  info.sentence = script_[static_cast<size_t>(sentence)];
  info.repetition = repetition;
  info.calibration_file = calibration ? "calibration.yml" : "";
  int64_t max_slots = -1;
  if (devices_.rig) {
    // The simulated speaker says the script round and round, each time a little
    // differently: wait for the next saying of this sentence not recorded yet
    // (any, once all are), with half a second of neutral face before it.
    const audio::SpeakerTimeline& t = *devices_.speaker;
    const int64_t now = simulated_sample_now(*devices_.sim_epoch, t);
    const int64_t lead = 8000, tail = 4800;
    const audio::TimelineSentence* chosen = nullptr;
    int64_t start = 0;
    for (const bool fresh_only : {true, false}) {
      for (size_t i = 0; i < t.sentences().size(); ++i) {
        const auto& e = t.sentences()[i];
        if (e.sentence != sentence || (fresh_only && sim_cycles_used_[sentence].count(e.cycle)))
          continue;
        const int64_t s0 = t.next_lead_in(i, lead, now + 1600);
        if (!chosen || s0 < start) chosen = &e, start = s0;
      }
      if (chosen) break;
    }
    sim_cycles_used_[sentence].insert(chosen->cycle);  // the session's job thread's alone
    const auto& s = *chosen;
    {
      std::lock_guard lock(mutex_);
      message_ = "waiting for the speaker to start \"" + info.sentence + "\"";
    }
    while (running_ && simulated_sample_now(*devices_.sim_epoch, t) < start) {
      std::this_thread::sleep_for(5ms);
      std::lock_guard lock(mutex_);
      if (!scripted_recording_) {  // stopped before it began: nothing recorded
        message_ = "take cancelled";
        return;
      }
    }
    const double frame_rate = capture->camera_descriptions().front().fps;
    max_slots = static_cast<int64_t>(
        std::ceil(static_cast<double>(lead + static_cast<int64_t>(s.take.audio.size()) + tail) *
                  frame_rate / 16000.0));
  }
  {
    std::lock_guard lock(mutex_);
    take_start_.arm(capture->ring().written());  // the vision worker follows every slot from here
  }
  int64_t first = -1;
  try {
    first = capture->start_recording(dir, info, max_slots);
  } catch (...) {
    std::lock_guard lock(mutex_);
    take_start_.reset();
    throw;
  }
  {
    std::lock_guard lock(mutex_);
    take_start_.began_at(first);
    recording_started_ = std::chrono::steady_clock::now();
    message_ = "recording " + dir.filename().string();
  }
  while (running_) {
    std::this_thread::sleep_for(20ms);
    const SessionStatus st = capture->status();
    std::lock_guard lock(mutex_);
    if (!scripted_recording_ || !st.recording) break;
    if (max_slots > 0 && st.recorded_slots >= max_slots) break;
    if (max_slots < 0 && std::chrono::steady_clock::now() - recording_started_ > 120s) break;
  }
  const std::string status = capture->stop_recording();
  if (calibration) calibration->save(dir / "calibration.yml");
  const bool placed = write_take_init(dir);
  refresh_takes();
  std::lock_guard lock(mutex_);
  scripted_recording_ = false;
  message_ = dir.filename().string() + ": " + status;
  if (!placed && !devices_.rig)
    message_ +=
        "; no markers were placed as it began, so it cannot be tracked: place them "
        "(Cameras) before the next take";
  if (!calibration)
    message_ +=
        "; recorded before calibrating: Track takes uses the session's calibration "
        "once it is made (Calibration tab)";
  if (status != "complete") {  // the prompt stays, to be recorded again
    message_ += "; Record to take it again, or > to go on";
    return;
  }
  const int n = static_cast<int>(schedule_.size());
  schedule_position_ = next_unrecorded((schedule_position_ + 1) % n);
  if (recorded_[static_cast<size_t>(schedule_position_)])
    message_ += "; all " + std::to_string(n) + " takes of the script are recorded";
}

void LiveSession::mark_recorded() {
  recorded_.assign(schedule_.size(), false);
  for (size_t i = 0; i < schedule_.size(); ++i) {
    const auto& [sentence, repetition] = schedule_[i];
    recorded_[i] = std::any_of(takes_.begin(), takes_.end(), [&](const ui::TakeLine& t) {
      return t.status == "complete" && t.speaker == speaker_ && t.repetition == repetition &&
             t.sentence == script_[static_cast<size_t>(sentence)];
    });
  }
}

int LiveSession::next_unrecorded(int from) const {
  const int n = static_cast<int>(schedule_.size());
  for (int k = 0; k < n; ++k)
    if (!recorded_[static_cast<size_t>((from + k) % n)]) return (from + k) % n;
  return from;
}

void LiveSession::scan_devices() {
  FoundDevices found;
  try {
    found = discover_devices();
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    message_ = std::string("looking for devices: ") + e.what();
  }
  std::lock_guard lock(mutex_);
  found_ = std::move(found);
  scanning_ = false;
}

void LiveSession::refresh_takes() {
  std::lock_guard reading(refresh_mutex_);
  std::vector<ui::TakeLine> lines;
  const auto root = options_.session_dir / "takes";
  if (std::filesystem::exists(root)) {
    for (const auto& e : std::filesystem::directory_iterator(root)) {
      if (!std::filesystem::exists(e.path() / "take.json")) continue;
      ui::TakeLine l;
      l.id = e.path().filename().string();
      l.dir = e.path().string();
      try {
        const capture::TakeSummary s = capture::TakeReader(e.path()).summarize();
        l.speaker = s.info.speaker;
        l.sentence = s.info.sentence;
        l.repetition = s.info.repetition;
        l.status = s.info.status;
        for (size_t c = 0; c < s.cameras.size() && c < 2; ++c) {
          l.frames[c] = s.cameras[c].frames;
          l.missing += s.cameras[c].missing;
        }
        l.audio_gaps = s.audio_gaps;
      } catch (const std::exception& ex) {
        l.status = std::string("unreadable: ") + ex.what();
      }
      l.tracked = std::filesystem::exists(options_.session_dir / "corpus" / (l.id + ".csv"));
      lines.push_back(l);
    }
  }
  std::sort(lines.begin(), lines.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  std::lock_guard lock(mutex_);
  takes_ = lines;
  mark_recorded();
}

void LiveSession::load_left_out() {
  std::ifstream in(options_.session_dir / "left_out_takes.txt");
  std::set<std::string> ids;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') ids.insert(line);
  std::lock_guard lock(mutex_);
  left_out_ = ids;
}

void LiveSession::save_left_out() const {
  const auto path = options_.session_dir / "left_out_takes.txt";
  std::ofstream out(path);
  out << "# takes the Model tab leaves out of tracking, training and evaluating\n";
  for (const auto& id : left_out_) out << id << '\n';
  if (!out) throw std::runtime_error(path.string() + ": cannot save the takes left out");
}

void LiveSession::track_takes(std::stop_token stop) {
  refresh_takes();
  std::vector<ui::TakeLine> todo;
  {
    std::lock_guard lock(mutex_);
    for (const auto& t : takes_) {
      if (!t.tracked && t.status == "complete" && !left_out_.count(t.id)) todo.push_back(t);
    }
  }
  const auto corpus = options_.session_dir / "corpus";
  vision::TakeTrackingOptions tracking;
  tracking.stop = stop;
  std::vector<std::string> no_markers, no_calibration;  // the takes that cannot be tracked yet
  int n = 0;
  try {
    for (const auto& t : todo) {
      log("tracking " + t.id + " (" + std::to_string(++n) + " of " + std::to_string(todo.size()) +
          ")");
      capture::TakeReader take(t.dir);
      const std::filesystem::path dir = t.dir;
      const auto init_path =
          std::filesystem::exists(dir / "init.csv") ? dir / "init.csv" : dir / "sim_init.csv";
      // The cameras' calibration as the take began, or, for a take recorded
      // before calibrating, the session's made since.
      auto calibration = dir / "calibration.yml";
      if (!std::filesystem::exists(calibration))
        calibration = options_.session_dir / "calibration.yml";
      if (!std::filesystem::exists(init_path)) {
        no_markers.push_back(t.id);
        continue;
      }
      if (!std::filesystem::exists(calibration)) {
        no_calibration.push_back(t.id);
        continue;
      }
      const vision::TakeTrackingSummary s =
          vision::track_take(take, markers_, vision::StereoCalibration::load(calibration),
                             vision::read_marker_init(init_path, markers_), tracking, corpus, t.id);
      audio::add_take_to_corpus(
          corpus, {t.id, take.info().sentence, take.info().repetition, {}, {}}, dir / "audio.wav");
      if (!s.lost.empty()) log(t.id + ": " + s.lost.front());
    }
  } catch (...) {  // stopped, or a take that cannot be tracked: the list shows those that were
    refresh_takes();
    throw;
  }
  refresh_takes();
  const size_t tracked = todo.size() - no_markers.size() - no_calibration.size();
  std::string done = todo.empty()
                         ? "no new complete takes to track (of those chosen)"
                         : "tracked " + std::to_string(tracked) + " takes into " + corpus.string();
  const auto not_these = [&](const std::vector<std::string>& ids, const char* why) {
    if (ids.empty()) return;
    done += "; not " + ids.front() +
            (ids.size() > 1 ? " and " + std::to_string(ids.size() - 1) + " more" : "") + ": " + why;
  };
  not_these(no_markers,
            "no markers were placed when recorded (write each one's init.csv: "
            "marker,camera,x_px,y_px, or record it again after placing them)");
  not_these(no_calibration,
            "recorded before calibrating: calibrate (Calibration tab), then Track takes");
  log(done);
}

void LiveSession::train(std::stop_token stop) {
  const auto corpus = options_.session_dir / "corpus";
  if (!std::filesystem::exists(corpus / "takes.csv"))
    throw std::runtime_error("no corpus yet: record and track takes first");
  std::set<std::string> left_out;
  {
    std::lock_guard lock(mutex_);
    left_out = left_out_;
  }
  const LipSyncModels m =
      train_lip_sync_models(corpus, options_.session_dir / "models", left_out, stop);
  set_models(m.paper, m.causal, m.summary);
  log("trained on the session's takes; the live lip-sync uses the new model");
}

void LiveSession::evaluate(std::stop_token stop) {
  std::filesystem::path corpus = options_.session_dir / "corpus";
  std::set<std::string> left_out;  // the session's own takes left out, if it has a corpus
  if (!std::filesystem::exists(corpus / "takes.csv")) {
    corpus = cache_dir() / "demo" / "corpus";
  } else {
    std::lock_guard lock(mutex_);
    left_out = left_out_;
  }
  // The paper's mode and the causal one, each with its own features: what
  // going without look-ahead costs.
  const audio::Corpus c = open_chosen_corpus(corpus, left_out);
  const audio::ModelSettings paper;
  log("evaluating the paper's mode on " + corpus.string());
  const audio::Evaluation ev = evaluate_corpus(c, paper, false, stop).front().evaluation;
  log("evaluating the causal mode on " + corpus.string());
  const audio::Evaluation causal =
      evaluate_corpus(c, audio::causal_settings(paper), false, stop).front().evaluation;
  std::lock_guard lock(mutex_);
  scores_.clear();
  for (size_t p = 0; p < ev.params.size() && p < causal.params.size(); ++p) {
    scores_.push_back({ev.params[p].name, ev.params[p].eps, ev.params[p].rho, causal.params[p].eps,
                       causal.params[p].rho});
  }
  scores_.push_back({"mean", ev.mean_eps, ev.mean_rho, causal.mean_eps, causal.mean_rho});
  for (int p = 0; p < 4; ++p) {
    plot_true_[p].clear();
    plot_pred_[p].clear();
    if (ev.takes.empty() || static_cast<size_t>(p) >= ev.param_names.size()) continue;
    plot_true_[p] = ev.takes.front().truth.column(static_cast<size_t>(p));
    plot_pred_[p] = ev.takes.front().predicted.column(static_cast<size_t>(p));
  }
  job_log_ = "evaluated " + corpus.string() + ": " + std::to_string(ev.frames) +
             " held-out frames in " + std::to_string(ev.folds) + " folds";
}

void LiveSession::save_chessboard_pair(const std::array<capture::Image, 2>& pair, int inner_cols,
                                       int inner_rows) {
  vision::ChessboardOptions board;
  board.inner_cols = inner_cols;
  board.inner_rows = inner_rows;
  for (int c = 0; c < 2; ++c) {
    if (!vision::chessboard_visible(pair[static_cast<size_t>(c)], board)) {
      std::lock_guard lock(mutex_);
      message_ = std::string("pair not kept: the ") + (c == 0 ? "left" : "right") +
                 " camera does not see the whole " + std::to_string(inner_cols) + "x" +
                 std::to_string(inner_rows) + " board";
      return;
    }
  }
  const auto dir = options_.session_dir / "calibration";
  std::filesystem::create_directories(dir);
  int n = 0;
  {
    std::lock_guard lock(mutex_);
    n = chessboard_pairs_ + 1;
  }
  char name[32];
  for (int c = 0; c < 2; ++c) {
    std::snprintf(name, sizeof name, "%s%02d.png", c == 0 ? "left" : "right", n);
    write_image_png(dir / name, pair[static_cast<size_t>(c)]);
  }
  std::lock_guard lock(mutex_);
  chessboard_pairs_ = n;
  message_ = "chessboard pair " + std::to_string(n) + " kept";
}

void LiveSession::calibrate(const ui::RunCalibration& board) {
  const auto dir = options_.session_dir / "calibration";
  std::vector<std::filesystem::path> left, right;
  if (std::filesystem::exists(dir)) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("left", 0) == 0) left.push_back(e.path());
      if (n.rfind("right", 0) == 0) right.push_back(e.path());
    }
  }
  std::sort(left.begin(), left.end());
  std::sort(right.begin(), right.end());
  vision::ChessboardOptions o;
  o.inner_cols = board.inner_cols;
  o.inner_rows = board.inner_rows;
  o.square_mm = board.square_mm;
  const vision::ChessboardReport r = vision::calibrate_from_chessboards(left, right, o);
  r.calibration.save(options_.session_dir / "calibration.yml");
  char summary[256];
  std::snprintf(summary, sizeof summary, "%d pairs: RMS %.3f px, epipolar %.3f px (%zu skipped)",
                r.calibration.pairs_used, r.calibration.rms_px, r.calibration.epipolar_px,
                r.rejected.size());
  std::lock_guard lock(mutex_);
  calibration_ = r.calibration;
  calibrated_ = true;
  pending_calibration_ = calibration_;
  calibration_summary_ = summary;
}

}  // namespace speechface::app
