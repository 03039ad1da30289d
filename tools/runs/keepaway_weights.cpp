#include "tools/runs/keepaway_weights.h"

#include "agents/keepaway.h"
#include "learning/table_errors.h"
#include "learning/weights_file.h"
#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"

namespace pitch::runs {

learning::LinearSarsaLambda load_keepaway_weights(const RunFiles& run) {
  learning::LinearSarsaLambda learner(agents::keepaway_tile_coding(run.world.keepaway), {});
  const auto path = run.dir / "weights.lweights";
  std::uint64_t hash = 0;
  try {
    hash = learning::load_weights(path, learner);
  } catch (const learning::TableFileError& e) {
    throw InputError(e.what());
  }
  if (hash != run.world.content_hash)
    throw InputError(path.string() + ": the weights were trained on another world (hash " +
                     hex64(hash) + ", config.yaml has " + hex64(run.world.content_hash) + ")");
  return learner;
}

}  // namespace pitch::runs
