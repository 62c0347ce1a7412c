#include "model_building.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "assets.h"
#include "audio/corpus.h"
#include "audio/model_file.h"
#include "audio/simulated_speaker.h"
#include "capture/sentence_script.h"

namespace speechface::app {
namespace {

// Newer than every file of the corpus?
bool up_to_date(const std::filesystem::path& model, const std::filesystem::path& corpus) {
  if (!std::filesystem::exists(model)) return false;
  const auto t = std::filesystem::last_write_time(model);
  for (const auto& e : std::filesystem::directory_iterator(corpus)) {
    if (e.last_write_time() > t) return false;
  }
  return true;
}

// Takes the corpus without those left out (see open_chosen_corpus).
void leave_out(audio::Corpus& corpus, const std::filesystem::path& dir,
               const std::set<std::string>& left_out, bool named) {
  for (const auto& id : left_out) {
    if (named && std::none_of(corpus.takes.begin(), corpus.takes.end(),
                              [&](const audio::CorpusTake& t) { return t.id == id; }))
      throw std::invalid_argument("--leave-out " + id + ": " + dir.string() +
                                  " has no such take (its takes.csv lists them)");
  }
  std::erase_if(corpus.takes, [&](const audio::CorpusTake& t) { return left_out.count(t.id) > 0; });
  if (corpus.takes.empty())
    throw std::runtime_error("every take of " + dir.string() +
                             " is left out: keep at least one (Model tab, or fewer --leave-out)");
}

}  // namespace

audio::Corpus open_chosen_corpus(const std::filesystem::path& dir,
                                 const std::set<std::string>& left_out, bool named) {
  audio::Corpus corpus = audio::open_corpus(dir);
  leave_out(corpus, dir, left_out, named);
  return corpus;
}

LipSyncModels train_lip_sync_models(const std::filesystem::path& corpus_dir,
                                    const std::filesystem::path& model_dir,
                                    const std::set<std::string>& left_out, std::stop_token stop) {
  std::filesystem::create_directories(model_dir);
  audio::Corpus corpus = audio::open_corpus(corpus_dir);
  const size_t all = corpus.takes.size();
  leave_out(corpus, corpus_dir, left_out, false);
  // The takes the saved models were trained on: they are used again only for the same takes.
  std::string ids;
  for (const auto& t : corpus.takes) ids += t.id + "\n";
  const auto ids_path = model_dir / "takes.txt";
  std::string saved_ids;
  if (std::ifstream in(ids_path); in) saved_ids.assign(std::istreambuf_iterator<char>(in), {});
  LipSyncModels out;
  for (bool causal : {false, true}) {
    const auto path = model_dir / (causal ? "causal.model" : "paper.model");
    const audio::ModelSettings s =  // the paper's defaults, or their causal twin
        causal ? audio::causal_settings(audio::ModelSettings{}) : audio::ModelSettings{};
    audio::Model model;
    bool current = false;  // a model file newer than the corpus, with these settings
    if (saved_ids == ids && up_to_date(path, corpus_dir)) {
      model = audio::load_model(path);
      current = model.settings.describe() == s.describe();
    }
    if (!current) {
      // Each model its own features: the causal one's F0 window is another.
      const std::vector<audio::TakeData> takes = audio::load_corpus(corpus, s.features, stop);
      std::vector<audio::TrainingTake> train;
      for (const auto& t : takes) train.push_back({t.features, t.targets});
      model = audio::train_model(train, s, takes.front().feature_names, takes.front().param_names);
      audio::save_model(model, path);
    }
    auto p = std::make_shared<const audio::Predictor>(std::move(model));
    (causal ? out.causal : out.paper) = p;
  }
  if (saved_ids != ids) std::ofstream(ids_path) << ids;
  const std::string left = corpus.takes.size() < all
                               ? " (" + std::to_string(all - corpus.takes.size()) + " left out)"
                               : "";
  char buf[320];
  std::snprintf(buf, sizeof buf, "model: %zu takes%s, %zu table rows, %s and a causal twin (%s)",
                corpus.takes.size(), left.c_str(), out.paper->model().inputs.rows,
                out.paper->model().settings.describe().c_str(), model_dir.c_str());
  out.summary = buf;
  return out;
}

std::filesystem::path ensure_demo_corpus(const std::filesystem::path& dir, std::stop_token stop) {
  const auto stamp = dir / "made_by.txt";
  const std::string made_by = "speechface demo corpus " + std::to_string(kDemoCorpusVersion);
  std::string found;
  if (std::ifstream in(stamp); in) std::getline(in, found);
  if (!std::filesystem::exists(dir / "takes.csv") || found != made_by) {
    std::filesystem::remove_all(dir);  // an older speaker's takes: none of them stay
    audio::DemoCorpusOptions o;
    o.sentences = capture::read_sentence_script(asset_path("scripts/paper_timit5.txt"));
    o.stop = stop;
    audio::write_demo_corpus(dir, o);
    std::ofstream(stamp) << made_by << '\n';
  }
  return dir;
}

}  // namespace speechface::app
