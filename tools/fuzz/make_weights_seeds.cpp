// Writes small weights files (zero, learned) as the seed corpus of fuzz_weights_file.
#include <cstdio>
#include <filesystem>

#include "learning/weights_file.h"
#include "tools/fuzz/fuzz_weights.h"

int main(int argc, char** argv) {
  using namespace pitch::learning;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_weights_seeds DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  LinearSarsaLambda zero(pitch::fuzz::weights_coding(), {});
  save_weights(dir / "zero.lweights", zero, 0x1234);
  LinearSarsaLambda learned(pitch::fuzz::weights_coding(), {.alpha = 0.2, .lambda = 0.9});
  const double a[2] = {0.3, 1.1}, b[2] = {2.0, -0.7};
  learned.update(a, 1, 1.0, b, 2, false);
  learned.update(b, 2, -3.0, a, 0, true);
  save_weights(dir / "learned.lweights", learned, 0xfeed);
  return 0;
}
