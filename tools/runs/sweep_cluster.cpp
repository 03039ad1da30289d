#include "tools/runs/sweep_cluster.h"

#include <cstdlib>

#ifdef PITCH_HAVE_MPI
#include <mpi.h>
#endif

namespace pitch::runs {
namespace {

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

}  // namespace

Cluster cluster_start(std::string& note) {
  Cluster c;
  const int launched = env_int("OMPI_COMM_WORLD_SIZE", 0);
  if (launched <= 0) return c;
#ifdef PITCH_HAVE_MPI
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size);
  c.mpi = true;
  (void)note;
#else
  c.rank = env_int("OMPI_COMM_WORLD_RANK", 0);
  c.size = 1;
  note = "pitch was built without MPI: running the whole sweep locally in rank 0 (" +
         std::to_string(launched) + " processes launched; the others exit)";
#endif
  return c;
}

void cluster_stop(Cluster& c) {
#ifdef PITCH_HAVE_MPI
  if (c.mpi) MPI_Finalize();
#endif
  c.mpi = false;
}

bool cluster_broadcast(const Cluster& c, bool ok, std::string& message) {
#ifdef PITCH_HAVE_MPI
  if (c.mpi) {
    int flag = ok ? 1 : 0;
    int len = static_cast<int>(message.size());
    MPI_Bcast(&flag, 1, MPI_INT, 0, MPI_COMM_WORLD);
    MPI_Bcast(&len, 1, MPI_INT, 0, MPI_COMM_WORLD);
    message.resize(static_cast<std::size_t>(len));
    if (len > 0) MPI_Bcast(message.data(), len, MPI_CHAR, 0, MPI_COMM_WORLD);
    return flag != 0;
  }
#endif
  (void)c;
  return ok;
}

std::vector<std::string> cluster_gather(const Cluster& c, const std::string& mine) {
#ifdef PITCH_HAVE_MPI
  if (c.mpi) {
    int len = static_cast<int>(mine.size());
    std::vector<int> lens(static_cast<std::size_t>(c.size), 0);
    MPI_Gather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> offsets(static_cast<std::size_t>(c.size), 0);
    int total = 0;
    for (int r = 0; r < c.size; ++r) {
      offsets[static_cast<std::size_t>(r)] = total;
      total += lens[static_cast<std::size_t>(r)];
    }
    std::string all(static_cast<std::size_t>(c.rank == 0 ? total : 0), '\0');
    MPI_Gatherv(mine.data(), len, MPI_CHAR, all.data(), lens.data(), offsets.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);
    std::vector<std::string> out;
    if (c.rank == 0)
      for (int r = 0; r < c.size; ++r)
        out.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                                 static_cast<std::size_t>(lens[static_cast<std::size_t>(r)])));
    return out;
  }
#endif
  (void)c;
  return {mine};
}

void cluster_barrier(const Cluster& c) {
#ifdef PITCH_HAVE_MPI
  if (c.mpi) MPI_Barrier(MPI_COMM_WORLD);
#endif
  (void)c;
}

}  // namespace pitch::runs
