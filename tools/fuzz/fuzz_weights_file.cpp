// libFuzzer target: the weights-file reader (learning::load_weights) on arbitrary bytes, into a
// learner of the seeds' tile coding and of another. Only TableFileError may come out, and a
// refused file leaves the learner's weights as they were; accepted weights are finite.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "learning/table_errors.h"
#include "learning/weights_file.h"
#include "tools/fuzz/fuzz_common.h"
#include "tools/fuzz/fuzz_weights.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pitch::learning;
  const auto path = pitch::fuzz::scratch_dir() / "input.lweights";
  pitch::fuzz::put_file(path, std::string_view(reinterpret_cast<const char*>(data), size));
  for (const std::uint32_t table : {64u, 128u}) {
    LinearSarsaLambda learner(pitch::fuzz::weights_coding(table), {});
    learner.weights().setConstant(0.5);
    try {
      (void)load_weights(path, learner);
      for (Eigen::Index i = 0; i < learner.weights().size(); ++i)
        if (!std::isfinite(learner.weights()[i])) std::abort();  // a non-finite weight accepted
    } catch (const TableFileError&) {
      if (!(learner.weights().array() == 0.5).all()) std::abort();  // changed by a refusal
    }
  }
  return 0;
}
