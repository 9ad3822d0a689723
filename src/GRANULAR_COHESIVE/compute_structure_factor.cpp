/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   compute structure/factor: S(q) = |sum_j exp(i q.x_j)|^2 / N of the
   particle centres on the reciprocal lattice of the box, averaged over
   spherical shells.  The centres are spread on a periodic density grid
   with the triangular-shaped-cloud window, the grid is transformed with
   FFTW, and the window's transform is divided out.
------------------------------------------------------------------------- */

#include "compute_structure_factor.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static constexpr double TWO_PI = 6.283185307179586476925286766559;

enum { QCOLUMN, SCOLUMN, COUNTCOLUMN, NCOLUMNS };

static double largest_side(const Domain *domain)
{
  return std::max(domain->prd[0], std::max(domain->prd[1], domain->prd[2]));
}

/* ----------------------------------------------------------------------
   compute ID group structure/factor grid N [qmax Q]
------------------------------------------------------------------------- */

ComputeStructureFactor::ComputeStructureFactor(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), ngrid(32), qmax_user(0.0), nbins(0)
{
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("compute structure/factor {}", arg[iarg]), error);
    if (strcmp(arg[iarg], "grid") == 0) {
      ngrid = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if ((ngrid < 4) || (ngrid > 1024) || (ngrid % 2))
        error->all(FLERR, "Compute structure/factor grid must be even and in 4..1024, got {}",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "qmax") == 0) {
      qmax_user = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(qmax_user > 0.0))
        error->all(FLERR, "Compute structure/factor qmax must be > 0, got {}", arg[iarg + 1]);
    } else
      error->all(FLERR, "Unknown compute structure/factor keyword {}", arg[iarg]);
    iarg += 2;
  }
  if (domain->triclinic) error->all(FLERR, "Compute structure/factor requires an orthogonal box");

  // shells of the fundamental wave number up to qmax: fixed at definition
  const double dq = TWO_PI / largest_side(domain);
  const double qnyquist = M_PI * ngrid / largest_side(domain);
  // the window correction is exact to 0.3% (lattice) up to a quarter of the grid's Nyquist
  const double qmax = (qmax_user > 0.0) ? qmax_user : 0.25 * qnyquist;
  nbins = std::max(1, static_cast<int>(qmax / dq));

  array_flag = 1;
  size_array_rows = nbins;
  size_array_cols = NCOLUMNS;
  extarray = 0;
  memory->create(array, nbins, NCOLUMNS, "structure/factor:array");
}

ComputeStructureFactor::~ComputeStructureFactor()
{
  memory->destroy(array);
}

void ComputeStructureFactor::init()
{
  if (!domain->xperiodic || !domain->yperiodic || !domain->zperiodic)
    error->all(FLERR, "Compute structure/factor requires a periodic box");
}

/* ----------------------------------------------------------------------
   triangular-shaped-cloud assignment of my atoms to the periodic grid
------------------------------------------------------------------------- */

void ComputeStructureFactor::spread(std::vector<double> &grid)
{
  grid.assign(static_cast<std::size_t>(ngrid) * ngrid * ngrid, 0.0);
  double **x = atom->x;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    int node[3];
    double w[3][3];
    for (int d = 0; d < 3; d++) {
      const double u = (x[i][d] - domain->boxlo[d]) / domain->prd[d] * ngrid;
      const double nearest = std::floor(u + 0.5);
      const double f = u - nearest;
      node[d] = static_cast<int>(nearest);
      w[d][0] = 0.5 * (0.5 - f) * (0.5 - f);
      w[d][1] = 0.75 - f * f;
      w[d][2] = 0.5 * (0.5 + f) * (0.5 + f);
    }
    auto wrap = [&](int m) {
      return ((m % ngrid) + ngrid) % ngrid;
    };
    for (int a = 0; a < 3; a++) {
      const std::size_t ix = wrap(node[0] + a - 1);
      for (int b = 0; b < 3; b++) {
        const std::size_t iy = wrap(node[1] + b - 1);
        const double wab = w[0][a] * w[1][b];
        for (int c = 0; c < 3; c++) {
          const std::size_t iz = wrap(node[2] + c - 1);
          grid[(ix * ngrid + iy) * ngrid + iz] += wab * w[2][c];
        }
      }
    }
  }
}

/* ----------------------------------------------------------------------
   on rank 0: transform, divide out the window, average over shells
------------------------------------------------------------------------- */

void ComputeStructureFactor::transform_and_bin(double natoms)
{
  const int nzc = ngrid / 2 + 1;
  auto *spectrum = static_cast<fftw_complex *>(
      fftw_malloc(sizeof(fftw_complex) * static_cast<std::size_t>(ngrid) * ngrid * nzc));
  fftw_plan plan =
      fftw_plan_dft_r2c_3d(ngrid, ngrid, ngrid, density.data(), spectrum, FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);

  const double dq = TWO_PI / largest_side(domain);
  std::vector<double> qsum(nbins, 0.0), ssum(nbins, 0.0), count(nbins, 0.0);
  auto signed_index = [&](int m) {
    return (m <= ngrid / 2) ? m : m - ngrid;
  };
  // window transform along one dimension: sinc^3 for the TSC window
  auto window = [&](int m) {
    if (m == 0) return 1.0;
    const double arg = M_PI * m / ngrid;
    const double sinc = std::sin(arg) / arg;
    return sinc * sinc * sinc;
  };
  for (int ix = 0; ix < ngrid; ix++) {
    const int mx = signed_index(ix);
    for (int iy = 0; iy < ngrid; iy++) {
      const int my = signed_index(iy);
      for (int iz = 0; iz < nzc; iz++) {
        const int mz = iz;
        const double q = TWO_PI *
            std::sqrt(std::pow(mx / domain->prd[0], 2) + std::pow(my / domain->prd[1], 2) +
                      std::pow(mz / domain->prd[2], 2));
        const int bin = static_cast<int>(std::lround(q / dq)) - 1;
        if ((bin < 0) || (bin >= nbins)) continue;
        const fftw_complex &r = spectrum[(static_cast<std::size_t>(ix) * ngrid + iy) * nzc + iz];
        const double w = window(mx) * window(my) * window(mz);
        const double s = (r[0] * r[0] + r[1] * r[1]) / (w * w * natoms);
        // the half spectrum: every z wave number but 0 and Nyquist stands for +/-
        const double weight = (iz == 0 || iz == ngrid / 2) ? 1.0 : 2.0;
        qsum[bin] += weight * q;
        ssum[bin] += weight * s;
        count[bin] += weight;
      }
    }
  }
  fftw_free(spectrum);

  for (int b = 0; b < nbins; b++) {
    array[b][QCOLUMN] = (count[b] > 0.0) ? qsum[b] / count[b] : (b + 1) * dq;
    array[b][SCOLUMN] = (count[b] > 0.0) ? ssum[b] / count[b] : 0.0;
    array[b][COUNTCOLUMN] = count[b];
  }
}

/* ---------------------------------------------------------------------- */

void ComputeStructureFactor::compute_array()
{
  invoked_array = update->ntimestep;

  std::vector<double> mine;
  spread(mine);
  density.resize(mine.size());
  MPI_Reduce(mine.data(), density.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_SUM, 0,
             world);

  double nmine = 0.0, natoms = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) nmine += 1.0;
  MPI_Allreduce(&nmine, &natoms, 1, MPI_DOUBLE, MPI_SUM, world);

  if (comm->me == 0) {
    if (natoms > 0.0)
      transform_and_bin(natoms);
    else
      for (int b = 0; b < nbins; b++) array[b][SCOLUMN] = array[b][COUNTCOLUMN] = 0.0;
  }
  MPI_Bcast(&array[0][0], nbins * NCOLUMNS, MPI_DOUBLE, 0, world);
}

/* ---------------------------------------------------------------------- */

double ComputeStructureFactor::memory_usage()
{
  return 2.0 * sizeof(double) * ngrid * ngrid * ngrid + sizeof(double) * nbins * NCOLUMNS;
}
