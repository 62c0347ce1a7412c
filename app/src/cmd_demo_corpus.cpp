// speechface demo-corpus --out DIR [--script FILE] [--repetitions N] [--seed S]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "assets.h"
#include "audio/simulated_speaker.h"
#include "capture/sentence_script.h"
#include "commands.h"

namespace speechface::app {
namespace {

struct DemoCorpusArgs {
  std::string out;
  std::string script;
  int repetitions = 5;  // §4
  unsigned seed = 1;
};

void run_demo_corpus(const DemoCorpusArgs& a) {
  audio::DemoCorpusOptions o;
  const auto script =
      a.script.empty() ? asset_path("scripts/paper_timit5.txt") : std::filesystem::path(a.script);
  o.sentences = capture::read_sentence_script(script);
  o.repetitions = a.repetitions;
  o.seed = a.seed;
  audio::write_demo_corpus(a.out, o);
  std::printf("wrote %zu takes (%zu sentences x %d repetitions, simulated speaker) to %s\n",
              o.sentences.size() * static_cast<size_t>(o.repetitions), o.sentences.size(),
              o.repetitions, a.out.c_str());
}

}  // namespace

void register_demo_corpus(CLI::App& app) {
  auto args = std::make_shared<DemoCorpusArgs>();
  CLI::App* c = app.add_subcommand(
      "demo-corpus",
      "Make a corpus from the simulated speaker: espeak-ng speech and coarticulated v1..v4.\n"
      "Example: speechface demo-corpus --out demo/ --repetitions 5");
  c->add_option("--out", args->out, "Corpus directory to write")->required();
  c->add_option("--script", args->script,
                "Sentence script, one per line (default: the paper's Table 1)")
      ->check(CLI::ExistingFile);
  c->add_option("--repetitions", args->repetitions, "Repetitions of the script (§4: 5)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  c->add_option("--seed", args->seed, "Random seed for order and speaking style")
      ->capture_default_str();
  c->callback([args] { run_demo_corpus(*args); });
}

}  // namespace speechface::app
