// Writes real checkpoints (after 3 episodes of each checkpoint_world) in the input format of
// fuzz_checkpoint as its seed corpus: with and without the hash fix-up bit.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "learning/trainer.h"
#include "tools/fuzz/fuzz_checkpoint.h"
#include "tools/fuzz/fuzz_common.h"
#include "tools/runs/checkpoint.h"
#include "tools/runs/experiment.h"
#include "worlds/learner_config.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_checkpoint_seeds DIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  fs::create_directories(out);
  for (int which = 0; which < 3; ++which) {
    const pitch::worlds::World& world = pitch::fuzz::checkpoint_world(which);
    const auto experiment = pitch::runs::make_experiment(world);
    const auto config = pitch::worlds::to_learner_config(world.learning);
    pitch::learning::Trainer trainer(config, experiment->factory(), world.seed);
    trainer.train(3);
    const fs::path dir = fs::temp_directory_path() / ("pitch_ckseed_" + std::to_string(which));
    fs::remove_all(dir);
    fs::create_directories(dir);
    pitch::runs::CheckpointMeta meta;
    meta.episodes = 5;
    meta.world_hash = world.content_hash;
    meta.checkpoint_every = 1;
    meta.options = nlohmann::json::object();
    meta.experiment = experiment->save_state(trainer);
    pitch::learning::TableInfo info;
    info.world_hash = world.content_hash;
    pitch::runs::write_checkpoint(dir, trainer, info, meta,
                                  "episode,steps,return,success,epsilon\n1,5,-5,1,0.1\n");
    std::string text = pitch::fuzz::get_file(dir / pitch::runs::kCheckpointFile);
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name == pitch::runs::kCheckpointFile) continue;
      text += pitch::fuzz::kFileSeparator + name + "\n" + pitch::fuzz::get_file(e.path());
    }
    for (const int fix : {0, 4}) {
      std::ofstream f(out / ("checkpoint_" + std::to_string(which) + "_" + std::to_string(fix)),
                      std::ios::binary);
      f.put(static_cast<char>(which | fix));
      f << text;
    }
    fs::remove_all(dir);
  }
  return 0;
}
