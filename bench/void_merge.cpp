/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE benchmark: compute voids/subcell on P ranks, time per
   evaluation and the bytes its merge across ranks moves.

     mpirun -np P bench_void_merge (DATAFILE | dilute:N) EVALS [time-only]

   DATAFILE: a packing written by write_data (atom style sphere); dilute:N: N
   bidisperse grains (d = 1.0, 1.4, half each) at random at packing fraction
   0.05.  Prints one line: ranks, subcells, evaluations, ms per evaluation
   (slowest rank, mean over EVALS), and unless time-only (which runs against
   any build of the plugin) the merge's propagation rounds and bytes sent and
   received per rank (largest over ranks), next to what the allgather merge
   of December 2026 received on every rank: 24 bytes per void subcell on a
   shared brick face and per (rank, void) part, over all ranks.
------------------------------------------------------------------------- */

#include "compute_voids_subcell.h"
#include "domain.h"
#include "grid3d.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

using namespace LAMMPS_NS;

static void commands(LAMMPS *lmp, const std::string &text)
{
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lmp->input->one(text.substr(start, end - start));
    start = (end == std::string::npos) ? text.size() : end + 1;
  }
}

// what the allgather merge gathered on every rank, in bytes: my void subcells
// on brick faces shared with other ranks and my distinct void labels
static double allgather_bytes(ComputeVoidsSubcell *compute, const int *n)
{
  auto *grid = static_cast<Grid3d *>(compute->get_grid_by_index(0));
  int ncol;
  auto ***label = static_cast<double ***>(
      compute->get_griddata_by_index(compute->get_griddata_by_name(0, "label", ncol)));
  int lo[3], hi[3];
  grid->get_bounds_owned(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
  double entries = 0.0;
  std::set<double> labels;
  for (int k = lo[2]; k <= hi[2]; k++)
    for (int j = lo[1]; j <= hi[1]; j++)
      for (int i = lo[0]; i <= hi[0]; i++) {
        if (label[k][j][i] < 0) continue;
        labels.insert(label[k][j][i]);
        const int ijk[3] = {i, j, k};
        for (int d = 0; d < 3; d++)
          if ((hi[d] - lo[d] + 1 < n[d]) && (ijk[d] == lo[d] || ijk[d] == hi[d])) {
            entries += 1.0;
            break;
          }
      }
  entries += labels.size();
  double total = 0.0;
  MPI_Allreduce(&entries, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return 24.0 * total;
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_void_merge (DATAFILE | dilute:N) EVALS [time-only]\n");
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  const std::string source = argv[1];
  const int evals = std::atoi(argv[2]);
  const bool time_only = (argc > 3) && (std::strcmp(argv[3], "time-only") == 0);
  int me, nprocs;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);

  LAMMPS::argv args = {"bench", "-log", "none", "-echo", "none", "-screen", "none", "-nocite"};
  auto *lmp = new LAMMPS(args, MPI_COMM_WORLD);
  std::string setup = "units lj\natom_style sphere\natom_modify map array\n";
  if (source.rfind("dilute:", 0) == 0) {
    const int n = std::atoi(source.c_str() + 7);
    const double side = std::cbrt(39.0 * M_PI * n / (125.0 * 0.05));
    setup += fmt::format("region box block 0 {0} 0 {0} 0 {0}\ncreate_box 2 box\n"
                         "create_atoms 1 random {1} 4401 NULL\ncreate_atoms 2 random {2} 4402 NULL\n"
                         "set type 1 diameter 1.0\nset type 2 diameter 1.4\n",
                         side, n / 2, n - n / 2);
  } else {
    setup += "read_data " + source + " nocoeff\n";
  }
  commands(lmp, setup +
               "pair_style zero 1.0\npair_coeff * *\nneighbor 0.3 bin\n"
               "compute v all voids/subcell\nrun 0 post no");
  auto *compute = static_cast<ComputeVoidsSubcell *>(lmp->modify->get_compute_by_id("v"));

  double seconds = 0.0;
  for (int e = 0; e < evals; e++) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double start = MPI_Wtime();
    compute->compute_vector();
    double mine = MPI_Wtime() - start, slowest = 0.0;
    MPI_Allreduce(&mine, &slowest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    seconds += slowest;
  }
  int n[3];
  for (int d = 0; d < 3; d++) n[d] = static_cast<int>(std::floor(lmp->domain->prd[d]));
  std::string line = fmt::format("{:>5} {:>10} {:>5} {:>10.3f}", nprocs,
                                 static_cast<long>(n[0]) * n[1] * n[2], evals,
                                 1e3 * seconds / evals);
  if (!time_only) {
    compute->compute_pergrid();    // the labels of the last evaluation, for the old volume
    const auto &traffic = compute->merge_traffic();
    double mine[3] = {static_cast<double>(traffic.rounds),
                      static_cast<double>(traffic.bytes_sent),
                      static_cast<double>(traffic.bytes_received)};
    double largest[3];
    MPI_Allreduce(mine, largest, 3, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    const double old_bytes = allgather_bytes(compute, n);
    line += fmt::format(" {:>6.0f} {:>12.0f} {:>12.0f} {:>12.0f}", largest[0], largest[1],
                        largest[2], old_bytes);
  }
  if (me == 0) std::printf("%s\n", line.c_str());
  delete lmp;
  MPI_Finalize();
  return 0;
}
