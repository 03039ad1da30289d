// Writes small table files (dense Q, sparse Q, V) as the seed corpus of fuzz_table_file.
#include <cstdio>
#include <filesystem>

#include "learning/table_file.h"

int main(int argc, char** argv) {
  using namespace pitch::learning;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_table_seeds DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  TableInfo info;
  info.alpha = 0.5;
  info.gamma = 0.9;
  info.epsilon = 0.1;
  info.world_hash = 0x1234;
  QTable dense(3, 2, -1.0f);
  dense(1, 1) = 2.5f;
  save_table(dir / "dense.qtable", dense, info);
  SparseQTable sparse(1000, 4, 0.0f);
  sparse(7, 3) = 1.0f;
  sparse(999, 0) = -2.0f;
  save_table(dir / "sparse.qtable", sparse, info);
  VTable v(5, 0.5f);
  save_table(dir / "v.vtable", v, info);
  return 0;
}
