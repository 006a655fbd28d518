// The processes a study's points are spread over: this one alone, or the ranks of an MPI job
// (`mpirun -n 4 eomc ...`, when eomc was built with MPI). Point k belongs to rank k mod size;
// rank 0 gathers the results in point order and writes the files, so that the bytes do not
// depend on the number of ranks.
#pragma once

#include <string>
#include <vector>

namespace eomc {

class Ranks {
 public:
  // The world of this process: MPI's when eomc runs under an MPI launcher, else a single rank.
  static Ranks& world();
  // Called once by main around the command (MPI_Init / MPI_Finalize when launched by mpirun).
  static void start(int* argc, char*** argv);
  static void finish();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool mine(int point) const { return point % size_ == rank_; }
  bool root() const { return rank_ == 0; }

  // Rank 0 receives the element-wise sum of every rank's table (each point's row is filled by
  // its owner alone and zero elsewhere, so the sum is the owner's row, bit for bit).
  void gather_rows(std::vector<std::vector<double>>& rows) const;
  // The lowest failing point over all ranks (INT_MAX: none) and the exit code its owner reports.
  int lowest(int point) const;
  int broadcast(int value, int from) const;

 private:
  int rank_ = 0, size_ = 1;
  bool mpi_ = false;
};

// Thrown by a study or sweep on the MPI ranks that do not own the failing point (that rank
// reports it): exit with the owner's code.
struct ExitQuietly {
  int code;
};

}  // namespace eomc
