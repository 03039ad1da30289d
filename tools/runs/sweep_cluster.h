// pitch sweep ranks: the processes a sweep is split over. With MPI (PITCH_HAVE_MPI) under
// mpirun, one per rank; otherwise a single local process. Only the calling thread uses MPI.
#pragma once

#include <string>
#include <vector>

namespace pitch::runs {

/// This process's place in the sweep.
struct Cluster {
  int rank = 0;
  int size = 1;
  bool mpi = false;  ///< MPI was initialised (and must be finalised)
};

/// Starts MPI when built with it and launched by mpirun (OMPI_COMM_WORLD_SIZE set); else a
/// single process. `note` receives a line to print when run under mpirun without MPI support.
Cluster cluster_start(std::string& note);
/// Finalises MPI if it was started.
void cluster_stop(Cluster& cluster);
/// Rank 0's verdict to every rank: returns rank 0's `ok` and sets `message` to rank 0's.
bool cluster_broadcast(const Cluster& cluster, bool ok, std::string& message);
/// Gathers one string per rank at rank 0 (in rank order); other ranks get an empty list.
std::vector<std::string> cluster_gather(const Cluster& cluster, const std::string& mine);
/// Waits for every rank.
void cluster_barrier(const Cluster& cluster);

}  // namespace pitch::runs
