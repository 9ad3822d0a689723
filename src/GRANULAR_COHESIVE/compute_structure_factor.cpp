/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   compute structure/factor: S(q) = |sum_j exp(i q.x_j)|^2 / N of the
   particle centres on the reciprocal lattice of the box, averaged over
   spherical shells.  The centres are spread on a periodic density grid
   with the triangular-shaped-cloud window, the grid is transformed with
   FFTW, and the window's transform is divided out.

   Distributed: each rank spreads its atoms on the brick of grid points
   they reach (its Grid3d brick with ghost points), the bricks are summed
   into the z slabs of FFTW's MPI decomposition in one all-to-all (ghost
   points go straight to their owner, so no separate ghost exchange), the
   slabs are transformed in parallel with a plan made once, and each rank
   bins its part of the spectrum.  Memory per rank is O(grid / ranks).
------------------------------------------------------------------------- */

#include "compute_structure_factor.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "grid3d.h"
#include "memory.h"
#include "update.h"

#ifdef GC_FFTW_MPI
#include <fftw3-mpi.h>
#endif

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static constexpr double TWO_PI = 6.283185307179586476925286766559;
// a plane of brick values travels with its z index and its x and y extents
enum { PLANE_Z, PLANE_XLO, PLANE_NX, PLANE_YLO, PLANE_NY, PLANE_HEADER };

enum { QCOLUMN, SCOLUMN, COUNTCOLUMN, NCOLUMNS };

static double largest_side(const Domain *domain)
{
  return std::max(domain->prd[0], std::max(domain->prd[1], domain->prd[2]));
}

static int wrap(int m, int n)
{
  return ((m % n) + n) % n;
}

/* ----------------------------------------------------------------------
   compute ID group structure/factor grid N [qmax Q]
------------------------------------------------------------------------- */

ComputeStructureFactor::ComputeStructureFactor(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), ngrid{32, 32, 32}, qmax_user(0.0), nbins(0), slab_lo(0), slab_n(0),
    nxpad(0), slab(nullptr), spectrum(nullptr), spectrum_size(0),
    plan(nullptr), brick_lo{0, 0, 0}, brick_hi{-1, -1, -1}
{
  int nlongest = 32;
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("compute structure/factor {}", arg[iarg]), error);
    if (strcmp(arg[iarg], "grid") == 0) {
      nlongest = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if ((nlongest < 4) || (nlongest > 1024) || (nlongest % 2))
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

  // N points along the longest side; the others get the even count that keeps
  // their spacing at most that one's, so no side has a lower Nyquist wave number
  const double lmax = largest_side(domain);
  for (int d = 0; d < 3; d++) {
    int n = static_cast<int>(std::ceil(nlongest * domain->prd[d] / lmax * (1.0 - 1.0e-12)));
    n += n % 2;
    ngrid[d] = std::max(4, n);
  }

  // shells of the fundamental wave number up to qmax: fixed at definition
  const double dq = TWO_PI / lmax;
  const double qnyquist = M_PI * nlongest / lmax;
  if (qmax_user > qnyquist)
    error->all(FLERR,
               "Compute structure/factor qmax {} exceeds the grid's Nyquist wave number {:.6g} "
               "(shells beyond it are incomplete)",
               qmax_user, qnyquist);
  // the window correction is exact to 0.3% (lattice) up to a quarter of the grid's Nyquist
  const double qmax = (qmax_user > 0.0) ? qmax_user : 0.25 * qnyquist;
  nbins = std::max(1, static_cast<int>(qmax / dq));

  array_flag = 1;
  size_array_rows = nbins;
  size_array_cols = NCOLUMNS;
  extarray = 0;
  memory->create(array, nbins, NCOLUMNS, "structure/factor:array");

  setup_fft();
}

ComputeStructureFactor::~ComputeStructureFactor()
{
  memory->destroy(array);
  if (plan) fftw_destroy_plan(plan);
  fftw_free(slab);
  fftw_free(spectrum);
}

/* ----------------------------------------------------------------------
   the slab decomposition of the grid and the plan, once: the grid size
   never changes, and a plan does not depend on the box
------------------------------------------------------------------------- */

void ComputeStructureFactor::setup_fft()
{
  const std::ptrdiff_t nz = ngrid[2], ny = ngrid[1], nx = ngrid[0], nxc = nx / 2 + 1;
  nxpad = 2 * nxc;
#ifdef GC_FFTW_MPI
  fftw_mpi_init();
  spectrum_size = fftw_mpi_local_size_3d(nz, ny, nxc, world, &slab_n, &slab_lo);
#else
  slab_lo = 0;
  slab_n = nz;
  spectrum_size = nz * ny * nxc;
#endif
  // a rank without planes still hands FFTW valid (one-element) arrays
  spectrum_size = std::max<std::size_t>(1, spectrum_size);
  slab = fftw_alloc_real(2 * spectrum_size);
  spectrum = fftw_alloc_complex(spectrum_size);
  if (!slab || !spectrum)
    error->one(FLERR, "Compute structure/factor could not allocate {} bytes for its grid slab",
               3 * sizeof(double) * spectrum_size);
#ifdef GC_FFTW_MPI
  plan = fftw_mpi_plan_dft_r2c_3d(nz, ny, nx, slab, spectrum, world, FFTW_ESTIMATE);
#else
  const int n[3] = {ngrid[2], ngrid[1], ngrid[0]};
  const int padded[3] = {ngrid[2], ngrid[1], static_cast<int>(nxpad)};
  plan =
      fftw_plan_many_dft_r2c(3, n, 1, slab, padded, 1, 0, spectrum, nullptr, 1, 0, FFTW_ESTIMATE);
#endif
  if (!plan) error->all(FLERR, "Compute structure/factor: FFTW could not plan the transform");

  // the rank of every z plane, for sending brick planes to their slab
  int mine[2] = {static_cast<int>(slab_lo), static_cast<int>(slab_n)};
  std::vector<int> all(2 * comm->nprocs);
  MPI_Allgather(mine, 2, MPI_INT, all.data(), 2, MPI_INT, world);
  slab_owner.assign(ngrid[2], 0);
  for (int p = 0; p < comm->nprocs; p++)
    for (int k = 0; k < all[2 * p + 1]; k++) slab_owner[all[2 * p] + k] = p;
}

/* ---------------------------------------------------------------------- */

void ComputeStructureFactor::init()
{
  if (!domain->xperiodic || !domain->yperiodic || !domain->zperiodic)
    error->all(FLERR, "Compute structure/factor requires a periodic box");
}

/* ----------------------------------------------------------------------
   triangular-shaped-cloud assignment of my atoms to the grid points they
   reach: the brick Grid3d gives my subdomain, extended by how far my atoms
   are outside it now (between reneighborings) and by the window's reach
------------------------------------------------------------------------- */

void ComputeStructureFactor::spread_on_brick()
{
  double **x = atom->x;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double outside = 0.0;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit)
      for (int d = 0; d < 3; d++)
        outside = std::max({outside, domain->sublo[d] - x[i][d], x[i][d] - domain->subhi[d]});

  Grid3d grid(lmp, world, ngrid[0], ngrid[1], ngrid[2]);
  grid.set_distance(outside);
  grid.set_shift_grid(0.0);         // grid point k sits at boxlo + k h
  grid.set_shift_atom(0.5, 0.5);    // an atom belongs to its nearest grid point
  grid.set_stencil_atom(1, 1);      // and reaches one point either side
  int owned[6];
  grid.setup_grid(owned[0], owned[1], owned[2], owned[3], owned[4], owned[5], brick_lo[0],
                  brick_hi[0], brick_lo[1], brick_hi[1], brick_lo[2], brick_hi[2]);

  int extent[3];
  for (int d = 0; d < 3; d++) extent[d] = brick_hi[d] - brick_lo[d] + 1;
  brick.assign(static_cast<std::size_t>(extent[0]) * extent[1] * extent[2], 0.0);

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    int node[3];
    double w[3][3];
    for (int d = 0; d < 3; d++) {
      const double u = (x[i][d] - domain->boxlo[d]) / domain->prd[d] * ngrid[d];
      const double nearest = std::floor(u + 0.5);
      const double f = u - nearest;
      node[d] = static_cast<int>(nearest) - brick_lo[d];
      if ((node[d] < 1) || (node[d] > extent[d] - 2))
        error->one(FLERR, "Compute structure/factor: atom {} at {} is outside the grid brick",
                   atom->tag[i], x[i][d]);
      w[d][0] = 0.5 * (0.5 - f) * (0.5 - f);
      w[d][1] = 0.75 - f * f;
      w[d][2] = 0.5 * (0.5 + f) * (0.5 + f);
    }
    for (int c = 0; c < 3; c++) {
      const std::size_t iz = node[2] + c - 1;
      for (int b = 0; b < 3; b++) {
        const std::size_t iy = node[1] + b - 1;
        const double wbc = w[2][c] * w[1][b];
        double *row = &brick[(iz * extent[1] + iy) * extent[0] + node[0] - 1];
        for (int a = 0; a < 3; a++) row[a] += wbc * w[0][a];
      }
    }
  }
}

/* ----------------------------------------------------------------------
   sum every rank's brick into the slabs: each brick plane goes to the rank
   of its (periodically wrapped) z plane, with its extents in front
------------------------------------------------------------------------- */

void ComputeStructureFactor::add_brick_to_slabs()
{
  const int nprocs = comm->nprocs;
  const int extent_x = brick_hi[0] - brick_lo[0] + 1;
  const int extent_y = brick_hi[1] - brick_lo[1] + 1;
  const std::size_t plane_size = PLANE_HEADER + static_cast<std::size_t>(extent_x) * extent_y;

  std::memset(slab, 0, sizeof(double) * 2 * spectrum_size);
  std::vector<bigint> count(nprocs, 0);
  for (int z = brick_lo[2]; z <= brick_hi[2]; z++) count[slab_owner[wrap(z, ngrid[2])]]++;

  sendcounts.assign(nprocs, 0);
  senddispls.assign(nprocs, 0);
  bigint total = 0;
  for (int p = 0; p < nprocs; p++) {
    const bigint values = count[p] * static_cast<bigint>(plane_size);
    if ((p != comm->me) && (values > INT_MAX))
      error->one(FLERR,
                 "Compute structure/factor: {} grid values for one rank exceed an MPI "
                 "message; use more ranks or a smaller grid",
                 values);
    sendcounts[p] = (p == comm->me) ? 0 : static_cast<int>(values);
    senddispls[p] = static_cast<int>(total);
    total += sendcounts[p];
  }
  sendbuf.resize(total);

  std::vector<int> fill(senddispls);
  for (int z = brick_lo[2]; z <= brick_hi[2]; z++) {
    const int zw = wrap(z, ngrid[2]);
    const int owner = slab_owner[zw];
    const double *values = &brick[static_cast<std::size_t>(z - brick_lo[2]) * extent_y * extent_x];
    double header[PLANE_HEADER];
    header[PLANE_Z] = zw;
    header[PLANE_XLO] = brick_lo[0];
    header[PLANE_NX] = extent_x;
    header[PLANE_YLO] = brick_lo[1];
    header[PLANE_NY] = extent_y;
    if (owner == comm->me) {
      add_plane(header, values);
    } else {
      double *out = &sendbuf[fill[owner]];
      std::copy(header, header + PLANE_HEADER, out);
      std::copy(values, values + plane_size - PLANE_HEADER, out + PLANE_HEADER);
      fill[owner] += static_cast<int>(plane_size);
    }
  }

  recvcounts.assign(nprocs, 0);
  MPI_Alltoall(sendcounts.data(), 1, MPI_INT, recvcounts.data(), 1, MPI_INT, world);
  recvdispls.assign(nprocs, 0);
  bigint received = 0;
  for (int p = 0; p < nprocs; p++) {
    recvdispls[p] = static_cast<int>(received);
    received += recvcounts[p];
  }
  if (received > INT_MAX)
    error->one(FLERR,
               "Compute structure/factor: {} grid values received by one rank exceed an "
               "MPI message; use more ranks or a smaller grid",
               received);
  recvbuf.resize(received);
  MPI_Alltoallv(sendbuf.data(), sendcounts.data(), senddispls.data(), MPI_DOUBLE, recvbuf.data(),
                recvcounts.data(), recvdispls.data(), MPI_DOUBLE, world);
  for (std::size_t at = 0; at < recvbuf.size();) {
    const double *header = &recvbuf[at];
    add_plane(header, header + PLANE_HEADER);
    at += PLANE_HEADER + static_cast<std::size_t>(header[PLANE_NX] * header[PLANE_NY]);
  }
}

/* ----------------------------------------------------------------------
   add one brick plane to my slab, wrapping x and y periodically
------------------------------------------------------------------------- */

void ComputeStructureFactor::add_plane(const double *header, const double *values)
{
  const auto z = static_cast<std::ptrdiff_t>(header[PLANE_Z]) - slab_lo;
  const int xlo = static_cast<int>(header[PLANE_XLO]);
  const int nx = static_cast<int>(header[PLANE_NX]);
  const int ylo = static_cast<int>(header[PLANE_YLO]);
  const int ny = static_cast<int>(header[PLANE_NY]);
  for (int j = 0; j < ny; j++) {
    double *row = slab + (z * ngrid[1] + wrap(ylo + j, ngrid[1])) * nxpad;
    for (int i = 0; i < nx; i++) row[wrap(xlo + i, ngrid[0])] += values[j * nx + i];
  }
}

/* ----------------------------------------------------------------------
   divide out the window and average my part of the spectrum over shells;
   the half spectrum in x: every x wave number but 0 and Nyquist stands for +/-
------------------------------------------------------------------------- */

void ComputeStructureFactor::bin_spectrum(double natoms)
{
  const double dq = TWO_PI / largest_side(domain);
  const int nxc = ngrid[0] / 2 + 1;
  std::vector<double> sums(3 * static_cast<std::size_t>(nbins), 0.0);
  double *qsum = sums.data(), *ssum = qsum + nbins, *count = ssum + nbins;

  auto signed_index = [](int m, int n) {
    return (m <= n / 2) ? m : m - n;
  };
  // transform of the TSC window along one dimension: sinc^3
  auto window = [](int m, int n) {
    if (m == 0) return 1.0;
    const double arg = M_PI * m / n;
    const double sinc = std::sin(arg) / arg;
    return sinc * sinc * sinc;
  };
  for (std::ptrdiff_t k = 0; k < slab_n; k++) {
    const int mz = signed_index(static_cast<int>(slab_lo + k), ngrid[2]);
    const double qz = mz / domain->prd[2], wz = window(mz, ngrid[2]);
    for (int j = 0; j < ngrid[1]; j++) {
      const int my = signed_index(j, ngrid[1]);
      const double qy = my / domain->prd[1], wzy = wz * window(my, ngrid[1]);
      const fftw_complex *row = spectrum + (k * ngrid[1] + j) * nxc;
      for (int mx = 0; mx < nxc; mx++) {
        const double qx = mx / domain->prd[0];
        const double q = TWO_PI * std::sqrt(qx * qx + qy * qy + qz * qz);
        const int bin = static_cast<int>(std::lround(q / dq)) - 1;
        if ((bin < 0) || (bin >= nbins)) continue;
        const double w = wzy * window(mx, ngrid[0]);
        const double s = (row[mx][0] * row[mx][0] + row[mx][1] * row[mx][1]) / (w * w * natoms);
        const double weight = (mx == 0 || mx == ngrid[0] / 2) ? 1.0 : 2.0;
        qsum[bin] += weight * q;
        ssum[bin] += weight * s;
        count[bin] += weight;
      }
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM,
                world);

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

  double nmine = 0.0, natoms = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) nmine += 1.0;
  MPI_Allreduce(&nmine, &natoms, 1, MPI_DOUBLE, MPI_SUM, world);
  if (natoms == 0.0) {
    for (int b = 0; b < nbins; b++) array[b][SCOLUMN] = array[b][COUNTCOLUMN] = 0.0;
    return;
  }

  spread_on_brick();
  add_brick_to_slabs();
  fftw_execute(plan);
  bin_spectrum(natoms);
}

/* ----------------------------------------------------------------------
   slab and its spectrum (fixed), brick and message buffers (as last used)
------------------------------------------------------------------------- */

double ComputeStructureFactor::memory_usage()
{
  const double fixed = sizeof(double) * 2.0 * spectrum_size + sizeof(fftw_complex) * spectrum_size +
      sizeof(int) * slab_owner.size() + sizeof(double) * nbins * NCOLUMNS;
  const double buffers =
      sizeof(double) * (brick.capacity() + sendbuf.capacity() + recvbuf.capacity());
  return fixed + buffers;
}
