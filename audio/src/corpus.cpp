#include "audio/corpus.h"

#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>

#include "audio/sound_file.h"
#include "audio/trajectory.h"
#include "capture/csv.h"
#include "capture/stop.h"

namespace speechface::audio {

Corpus open_corpus(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error(dir.string() + ": not a corpus directory (it should hold takes.csv)");
  }
  const auto index = dir / "takes.csv";
  if (!std::filesystem::exists(index)) {
    throw std::runtime_error(index.string() +
                             ": missing; a corpus lists its takes there (header "
                             "take,sentence,repetition)");
  }
  const capture::CsvTable csv = capture::read_csv(index);
  const int c_take = csv.require_column("take");
  const int c_sentence = csv.require_column("sentence");
  const int c_rep = csv.require_column("repetition");
  Corpus corpus;
  corpus.dir = dir;
  std::set<std::string> seen;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    CorpusTake t;
    t.id = csv.rows[r][static_cast<size_t>(c_take)];
    if (t.id.empty() || t.id.find_first_of("/\\") != std::string::npos || t.id == "." ||
        t.id == "..") {
      throw std::runtime_error(csv.where(r) + "take id '" + t.id +
                               "' must be a plain file name without '/'");
    }
    if (!seen.insert(t.id).second) {
      throw std::runtime_error(csv.where(r) + "take '" + t.id + "' is listed twice");
    }
    t.sentence = csv.rows[r][static_cast<size_t>(c_sentence)];
    t.repetition = static_cast<int>(csv.integer(r, c_rep));
    t.audio_path = dir / (t.id + ".wav");
    t.trajectory_path = dir / (t.id + ".csv");
    for (const auto& p : {t.audio_path, t.trajectory_path}) {
      if (!std::filesystem::exists(p)) {
        throw std::runtime_error(csv.where(r) + "take '" + t.id + "': missing file " + p.string());
      }
    }
    corpus.takes.push_back(std::move(t));
  }
  if (corpus.takes.empty()) throw std::runtime_error(index.string() + ": lists no takes");
  return corpus;
}

TakeData load_take(const CorpusTake& take, FeatureExtractor& extractor) {
  const FeatureOptions& opt = extractor.options();
  const Waveform wave = read_speech(take.audio_path, opt.sample_rate_hz);
  const Trajectory traj = read_trajectory_csv(take.trajectory_path);
  const double block_s = 1.0 / opt.blocks_per_s;
  const double audio_end = wave.duration_s();
  const double traj_end = traj.t_s.back();
  const double traj_begin = traj.t_s.front();
  const double tolerance = kMaxLengthMismatchBlocks * block_s + 1e-9;
  if (std::abs(traj_end - audio_end) > tolerance || traj_begin > tolerance) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "take '%s': the trajectory spans %.3f..%.3f s but the audio 0..%.3f s "
                  "(more than %g blocks apart); check that they belong together",
                  take.id.c_str(), traj_begin, traj_end, audio_end, kMaxLengthMismatchBlocks);
    throw std::runtime_error(take.trajectory_path.string() + ": " + msg);
  }
  TakeData d;
  d.id = take.id;
  d.sentence = take.sentence;
  d.repetition = take.repetition;
  d.features = extractor.compute(wave.samples).values;
  d.feature_names = extractor.names();
  d.param_names = traj.names;
  d.t_s.resize(d.features.rows);
  for (size_t k = 0; k < d.t_s.size(); ++k) {
    d.t_s[k] = extractor.grid().center_s(static_cast<int64_t>(k));
  }
  d.targets = sample_trajectory(traj, d.t_s);
  return d;
}

std::vector<TakeData> load_corpus(const Corpus& corpus, const FeatureOptions& options,
                                  std::stop_token stop) {
  FeatureExtractor extractor(options);
  std::vector<TakeData> takes;
  for (const CorpusTake& t : corpus.takes) {
    capture::stop_if_asked(stop, "before the features of take ", t.id);
    takes.push_back(load_take(t, extractor));
    if (takes.back().param_names != takes.front().param_names) {
      throw std::runtime_error(t.trajectory_path.string() +
                               ": its parameters differ from the corpus's first take (" +
                               corpus.takes.front().trajectory_path.string() + ")");
    }
  }
  return takes;
}

void write_takes_csv(const std::filesystem::path& dir, const std::vector<CorpusTake>& takes) {
  std::ofstream out(dir / "takes.csv", std::ios::trunc);
  if (!out) throw std::runtime_error((dir / "takes.csv").string() + ": cannot create");
  out << "take,sentence,repetition\n";
  for (const auto& t : takes) {
    out << capture::csv_field(t.id) << ',' << capture::csv_field(t.sentence) << ',' << t.repetition
        << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error((dir / "takes.csv").string() + ": writing failed");
}

void add_take_to_corpus(const std::filesystem::path& dir, const CorpusTake& take,
                        const std::filesystem::path& wav) {
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(wav, dir / (take.id + ".wav"),
                             std::filesystem::copy_options::overwrite_existing);
  std::vector<CorpusTake> takes;
  if (std::filesystem::exists(dir / "takes.csv")) {
    const capture::CsvTable t = capture::read_csv(dir / "takes.csv");
    const int c_t = t.require_column("take"), c_s = t.require_column("sentence"),
              c_r = t.require_column("repetition");
    for (size_t r = 0; r < t.rows.size(); ++r) {
      if (t.rows[r][static_cast<size_t>(c_t)] == take.id) continue;
      takes.push_back({t.rows[r][static_cast<size_t>(c_t)],
                       t.rows[r][static_cast<size_t>(c_s)],
                       static_cast<int>(t.integer(r, c_r)),
                       {},
                       {}});
    }
  }
  takes.push_back(take);
  write_takes_csv(dir, takes);
}

}  // namespace speechface::audio
