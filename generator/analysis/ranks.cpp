// One process, or MPI's ranks when eomc was built with MPI and launched by mpirun.
#include "analysis/ranks.hpp"

#include <climits>
#include <cstdlib>

#ifdef EOMC_WITH_MPI
#include <mpi.h>
#endif

namespace eomc {

namespace {

// Launched by an MPI launcher: OpenMPI's mpirun, or a PMI/PMIx one (srun, hydra).
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

Ranks& Ranks::world() {
  static Ranks w;
  return w;
}

void Ranks::start(int* argc, char*** argv) {
#ifdef EOMC_WITH_MPI
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);  // threads compute, the main thread talks
  Ranks& w = world();
  w.mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &w.size_);
#else
  (void)argc;
  (void)argv;
  (void)launched_by_mpi;
#endif
}

void Ranks::finish() {
#ifdef EOMC_WITH_MPI
  if (world().mpi_) MPI_Finalize();
#endif
}

void Ranks::gather_rows(std::vector<std::vector<double>>& rows) const {
#ifdef EOMC_WITH_MPI
  if (!mpi_ || rows.empty()) return;
  const size_t width = rows.front().size();
  std::vector<double> flat, sum(rows.size() * width);
  for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.end());
  MPI_Reduce(flat.data(), sum.data(), static_cast<int>(flat.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  if (rank_ == 0)
    for (size_t k = 0; k < rows.size(); ++k) rows[k].assign(sum.begin() + static_cast<long>(k * width), sum.begin() + static_cast<long>((k + 1) * width));
#else
  (void)rows;
#endif
}

int Ranks::lowest(int point) const {
#ifdef EOMC_WITH_MPI
  if (mpi_) {
    int out = INT_MAX;
    MPI_Allreduce(&point, &out, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return out;
  }
#endif
  return point;
}

int Ranks::broadcast(int value, int from) const {
#ifdef EOMC_WITH_MPI
  if (mpi_) MPI_Bcast(&value, 1, MPI_INT, from, MPI_COMM_WORLD);
#else
  (void)from;
#endif
  return value;
}

}  // namespace eomc
