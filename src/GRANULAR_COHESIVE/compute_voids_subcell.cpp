/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   compute voids/subcell: void fraction and distinct voids of a packing on
   a grid of subcells (see void_grid.h for the distributed labeling)
------------------------------------------------------------------------- */

#include "compute_voids_subcell.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "neighbor.h"
#include "update.h"
#include "void_grid.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace GranularCohesive;

// subcells one rank may hold (9 bytes each)
static constexpr double MAX_LOCAL_SUBCELLS = 5.0e8;

enum { FV, NVC, NC, NDV, NSTRUCT, LARGEST, STRUCT_FRACTION, NVALUES };

/* ----------------------------------------------------------------------
   compute ID group voids/subcell [size s] [threshold n] [connectivity 6|26]
------------------------------------------------------------------------- */

ComputeVoidsSubcell::ComputeVoidsSubcell(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), subcell(1.0), threshold(10), connectivity(6), reach(0.0)
{
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("compute voids/subcell {}", arg[iarg]), error);
    if (strcmp(arg[iarg], "size") == 0) {
      subcell = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(subcell > 0.0) || !std::isfinite(subcell))
        error->all(FLERR, "Compute voids/subcell size must be > 0, got {}", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "threshold") == 0) {
      threshold = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (threshold < 1)
        error->all(FLERR, "Compute voids/subcell threshold must be >= 1, got {}", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "connectivity") == 0) {
      connectivity = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if ((connectivity != 6) && (connectivity != 26))
        error->all(FLERR, "Compute voids/subcell connectivity must be 6 or 26, got {}",
                   arg[iarg + 1]);
    } else
      error->all(FLERR, "Unknown compute voids/subcell keyword {}", arg[iarg]);
    iarg += 2;
  }

  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  vector = new double[NVALUES];
}

ComputeVoidsSubcell::~ComputeVoidsSubcell()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeVoidsSubcell::init()
{
  if (!atom->radius_flag) error->all(FLERR, "Compute voids/subcell requires atom attribute radius");
  if (domain->triclinic) error->all(FLERR, "Compute voids/subcell requires an orthogonal box");
  if (!domain->xperiodic || !domain->yperiodic || !domain->zperiodic)
    error->all(FLERR, "Compute voids/subcell requires a periodic box");
  if (comm->layout == Comm::LAYOUT_TILED)
    error->all(FLERR, "Compute voids/subcell does not support comm_style tiled");

  // a core touching one of my subcells lies within its radius of my brick
  // (less below, one subcell more above, where my last subcell overhangs)
  double maxrad = 0.0;
  for (int i = 0; i < atom->nlocal; i++) maxrad = std::max(maxrad, atom->radius[i]);
  double maxrad_all;
  MPI_Allreduce(&maxrad, &maxrad_all, 1, MPI_DOUBLE, MPI_MAX, world);
  double side = 0.0;
  for (int d = 0; d < 3; d++)
    side = std::max(side, domain->prd[d] / std::max(1.0, std::floor(domain->prd[d] / subcell)));
  // subcells grow by less than a factor 2 while the box shrinks
  reach = maxrad_all + 2.0 * side + neighbor->skin;
  if (comm->cutghostuser < reach) {
    comm->cutghostuser = reach;
    if (comm->me == 0)
      utils::logmesg(lmp, "Compute voids/subcell: ghost cutoff raised to {:.6g}\n", reach);
  }
}

/* ---------------------------------------------------------------------- */

void ComputeVoidsSubcell::compute_vector()
{
  invoked_vector = update->ntimestep;

  int n[3], lo[3], hi[3];
  const double *split[3] = {comm->xsplit, comm->ysplit, comm->zsplit};
  double ncells = 1.0;
  for (int d = 0; d < 3; d++) {
    n[d] = std::max(1.0, std::min(1.0e9, std::floor(domain->prd[d] / subcell)));
    const int loc = comm->myloc[d];
    lo[d] = static_cast<int>(std::ceil(split[d][loc] * n[d]));
    hi[d] = static_cast<int>(std::ceil(split[d][loc + 1] * n[d])) - 1;
    ncells *= n[d];
  }
  // the same test on every rank: an even share of the grid
  if (ncells / comm->nprocs > MAX_LOCAL_SUBCELLS)
    error->all(FLERR,
               "Compute voids/subcell: {:.4g} subcells, {:.4g} per rank, exceed {:.4g} per rank: "
               "use a larger size",
               ncells, ncells / comm->nprocs, MAX_LOCAL_SUBCELLS);

  VoidGrid grid(world, n, lo, hi, domain->boxlo, domain->prd);
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    if (atom->mask[i] & groupbit) grid.mark_sphere(atom->x[i], atom->radius[i]);
  const VoidGrid::Summary s = grid.label(connectivity, threshold);

  vector[FV] = static_cast<double>(s.nvoid_cells) / static_cast<double>(s.ncells);
  vector[NVC] = static_cast<double>(s.nvoid_cells);
  vector[NC] = static_cast<double>(s.ncells);
  vector[NDV] = static_cast<double>(s.nvoids);
  vector[NSTRUCT] = static_cast<double>(s.nstructural);
  vector[LARGEST] = static_cast<double>(s.largest);
  vector[STRUCT_FRACTION] =
      (s.nvoid_cells > 0) ? static_cast<double>(s.structural_cells) / s.nvoid_cells : 0.0;
}
