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
#include "grid3d.h"
#include "memory.h"
#include "neighbor.h"
#include "region.h"
#include "update.h"
#include "void_grid.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace GranularCohesive;

// subcells one rank may hold (about 70 bytes each while labeling)
static constexpr double MAX_LOCAL_SUBCELLS = 1.0e8;

enum { FV, NVC, NC, NDV, NSTRUCT, LARGEST, STRUCT_FRACTION, NPERCOLATING, NVALUES };

/* ----------------------------------------------------------------------
   compute ID group voids/subcell [size s] [threshold n] [connectivity 6|26]
                                  [region ID]
------------------------------------------------------------------------- */

ComputeVoidsSubcell::ComputeVoidsSubcell(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), subcell(1.0), threshold(10), connectivity(6), grid3d(nullptr),
    label3d(nullptr), labels_step(-1), void_grid(nullptr)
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
    } else if (strcmp(arg[iarg], "region") == 0) {
      if (!domain->get_region_by_id(arg[iarg + 1]))
        error->all(FLERR, "Compute voids/subcell region {} does not exist", arg[iarg + 1]);
      idregion = arg[iarg + 1];
    } else
      error->all(FLERR, "Unknown compute voids/subcell keyword {}", arg[iarg]);
    iarg += 2;
  }

  if (domain->triclinic) error->all(FLERR, "Compute voids/subcell requires an orthogonal box");

  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  vector = new double[NVALUES];
  pergrid_flag = 1;
  setup_label_grid();
  void_grid = new VoidGrid(world);
}

ComputeVoidsSubcell::~ComputeVoidsSubcell()
{
  delete[] vector;
  delete_label_grid();
  delete void_grid;
}

/* ----------------------------------------------------------------------
   subcells per dimension for the current box
------------------------------------------------------------------------- */

void ComputeVoidsSubcell::subcell_counts(int *n) const
{
  double ncells = 1.0;
  for (int d = 0; d < 3; d++) {
    const double count = std::max(1.0, std::floor(domain->prd[d] / subcell));
    ncells *= count;
    n[d] = static_cast<int>(std::min(1.0e9, count));
  }
  // the same test on every rank: an even share of the grid
  if (ncells / comm->nprocs > MAX_LOCAL_SUBCELLS)
    error->all(FLERR,
               "Compute voids/subcell: {:.4g} subcells, {:.4g} per rank, exceed {:.4g} per rank: "
               "use a larger size",
               ncells, ncells / comm->nprocs, MAX_LOCAL_SUBCELLS);
}

/* ----------------------------------------------------------------------
   the distributed grid of labels; its bricks are also the ones labeled
------------------------------------------------------------------------- */

void ComputeVoidsSubcell::setup_label_grid()
{
  delete_label_grid();
  subcell_counts(ngrid);
  grid3d = new Grid3d(lmp, world, ngrid[0], ngrid[1], ngrid[2]);
  grid3d->set_shift_grid(0.0);    // a subcell belongs to the rank of its lower corner
  grid3d->setup_grid(lo_in[0], hi_in[0], lo_in[1], hi_in[1], lo_in[2], hi_in[2], lo_out[0],
                     hi_out[0], lo_out[1], hi_out[1], lo_out[2], hi_out[2]);
  memory->create3d_offset(label3d, lo_out[2], hi_out[2], lo_out[1], hi_out[1], lo_out[0], hi_out[0],
                          "voids/subcell:label3d");
  labels_step = -1;
}

void ComputeVoidsSubcell::delete_label_grid()
{
  delete grid3d;
  grid3d = nullptr;
  if (label3d) memory->destroy3d_offset(label3d, lo_out[2], lo_out[1], lo_out[0]);
  label3d = nullptr;
}

/* ---------------------------------------------------------------------- */

void ComputeVoidsSubcell::init()
{
  if (!atom->radius_flag) error->all(FLERR, "Compute voids/subcell requires atom attribute radius");
  if (!idregion.empty() && !domain->get_region_by_id(idregion))
    error->all(FLERR, "Compute voids/subcell region {} does not exist", idregion);
  if (comm->layout == Comm::LAYOUT_TILED)
    error->all(FLERR, "Compute voids/subcell does not support comm_style tiled");

  // a core touching one of my subcells lies within its radius of my brick
  // (less below, one subcell more above, where my last subcell overhangs);
  // along dimensions not split over ranks, periodic images are folded back
  // without ghosts, so a single rank needs no ghost atoms at all
  double maxrad = 0.0;
  for (int i = 0; i < atom->nlocal; i++) maxrad = std::max(maxrad, atom->radius[i]);
  double maxrad_all;
  MPI_Allreduce(&maxrad, &maxrad_all, 1, MPI_DOUBLE, MPI_MAX, world);
  int n[3];
  subcell_counts(n);
  if ((n[0] != ngrid[0]) || (n[1] != ngrid[1]) || (n[2] != ngrid[2])) setup_label_grid();
  double side = 0.0;
  for (int d = 0; d < 3; d++) side = std::max(side, domain->prd[d] / n[d]);
  // subcells grow by less than a factor 2 while the box shrinks
  const double reach = maxrad_all + 2.0 * side + neighbor->skin;

  const bool split = (comm->procgrid[0] > 1) || (comm->procgrid[1] > 1) || (comm->procgrid[2] > 1);
  if (split && (comm->cutghostuser < reach)) {
    comm->cutghostuser = reach;
    if (comm->me == 0)
      utils::logmesg(lmp, "Compute voids/subcell: ghost cutoff raised to {:.6g}\n", reach);
  }
}

/* ----------------------------------------------------------------------
   the subcells of processor-grid slot loc along dimension d: those whose
   lower corner lies in the slot's fraction of the box (as Grid3d with grid
   points at cell corners assigns them), first and last index
------------------------------------------------------------------------- */

static void slot_range(const Comm *comm, int d, int loc, int n, int &lo, int &hi)
{
  const double *split = (d == 0) ? comm->xsplit : ((d == 1) ? comm->ysplit : comm->zsplit);
  lo = static_cast<int>(std::ceil(split[loc] * n));
  hi = static_cast<int>(std::ceil(split[loc + 1] * n)) - 1;
}

/* ----------------------------------------------------------------------
   my brick of an n[0] x n[1] x n[2] grid and those of the ranks whose
   bricks touch it or its periodic images (found from the processor grid,
   without communication)
------------------------------------------------------------------------- */

Brick ComputeVoidsSubcell::bricks(const int *n, std::vector<Brick> &neighbors) const
{
  Brick mine{comm->me, {0, 0, 0}, {0, 0, 0}};
  for (int d = 0; d < 3; d++) slot_range(comm, d, comm->myloc[d], n[d], mine.lo[d], mine.hi[d]);
  neighbors.clear();
  for (int d = 0; d < 3; d++)
    if (mine.lo[d] > mine.hi[d]) return mine;    // an empty brick has no neighbors

  // per dimension: the non-empty slots within one subcell of mine, across
  // the periodic boundary too
  std::vector<int> touching[3];
  for (int d = 0; d < 3; d++)
    for (int loc = 0; loc < comm->procgrid[d]; loc++) {
      int lo, hi;
      slot_range(comm, d, loc, n[d], lo, hi);
      if (lo > hi) continue;
      const int images = domain->periodicity[d] ? 1 : 0;
      for (int image = -images; image <= images; image++)
        if ((lo + image * n[d] <= mine.hi[d] + 1) && (hi + image * n[d] >= mine.lo[d] - 1)) {
          touching[d].push_back(loc);
          break;
        }
    }
  for (int lx : touching[0])
    for (int ly : touching[1])
      for (int lz : touching[2]) {
        const int rank = comm->grid2proc[lx][ly][lz];
        if (rank == comm->me) continue;
        Brick brick{rank, {0, 0, 0}, {0, 0, 0}};
        const int loc[3] = {lx, ly, lz};
        for (int d = 0; d < 3; d++) slot_range(comm, d, loc[d], n[d], brick.lo[d], brick.hi[d]);
        neighbors.push_back(brick);
      }
  return mine;
}

/* ---------------------------------------------------------------------- */

void ComputeVoidsSubcell::compute_vector()
{
  invoked_vector = update->ntimestep;

  int n[3];
  subcell_counts(n);
  const bool on_label_grid = (n[0] == ngrid[0]) && (n[1] == ngrid[1]) && (n[2] == ngrid[2]);
  std::vector<Brick> neighbors;
  const Brick mine = bricks(n, neighbors);
  VoidGrid &grid = *void_grid;
  const bool periodic[3] = {domain->xperiodic != 0, domain->yperiodic != 0, domain->zperiodic != 0};
  grid.reset(n, periodic, mine, neighbors, domain->boxlo, domain->prd);
  if (!idregion.empty()) {
    // only the subcells whose centre lies in the region
    auto *region = domain->get_region_by_id(idregion);
    region->prematch();
    grid.exclude_outside([region](const double *centre) {
      return region->match(centre[0], centre[1], centre[2]) != 0;
    });
  }
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    if ((atom->mask[i] & groupbit) && ((i < nlocal) || !grid.folded_image(atom->x[i])))
      grid.mark_sphere(atom->x[i], atom->radius[i]);
  const VoidGrid::Summary s = grid.label(connectivity, threshold);

  if (on_label_grid) {
    const auto &labels = grid.labels();
    for (int k = mine.lo[2]; k <= mine.hi[2]; k++)
      for (int j = mine.lo[1]; j <= mine.hi[1]; j++)
        for (int i = mine.lo[0]; i <= mine.hi[0]; i++)
          label3d[k][j][i] = static_cast<double>(labels[grid.local_index(i, j, k)]);
    labels_step = update->ntimestep;
  }

  vector[FV] = (s.ncells > 0) ? static_cast<double>(s.nvoid_cells) / s.ncells : 0.0;
  vector[NVC] = static_cast<double>(s.nvoid_cells);
  vector[NC] = static_cast<double>(s.ncells);
  vector[NDV] = static_cast<double>(s.nvoids);
  vector[NSTRUCT] = static_cast<double>(s.nstructural);
  vector[LARGEST] = static_cast<double>(s.largest);
  vector[STRUCT_FRACTION] =
      (s.nvoid_cells > 0) ? static_cast<double>(s.structural_cells) / s.nvoid_cells : 0.0;
  vector[NPERCOLATING] = static_cast<double>(s.npercolating);
}

/* ----------------------------------------------------------------------
   per-subcell output: the void label (smallest global index of the
   subcells of the void, x fastest), -1 for subcells that touch a core
------------------------------------------------------------------------- */

void ComputeVoidsSubcell::compute_pergrid()
{
  invoked_pergrid = update->ntimestep;
  if (invoked_vector != update->ntimestep) compute_vector();
  if (labels_step != update->ntimestep)
    error->all(FLERR,
               "Compute voids/subcell: the box changed the subcell grid from {}x{}x{} during the "
               "run; write void labels (dump grid) in a run of its own, e.g. run 0",
               ngrid[0], ngrid[1], ngrid[2]);
}

int ComputeVoidsSubcell::get_grid_by_name(const std::string &name, int &dim)
{
  if (name == "grid") {
    dim = 3;
    return 0;
  }
  return -1;
}

void *ComputeVoidsSubcell::get_grid_by_index(int index)
{
  return (index == 0) ? grid3d : nullptr;
}

int ComputeVoidsSubcell::get_griddata_by_name(int igrid, const std::string &name, int &ncol)
{
  if ((igrid == 0) && (name == "label")) {
    ncol = 0;
    return 0;
  }
  return -1;
}

void *ComputeVoidsSubcell::get_griddata_by_index(int index)
{
  return (index == 0) ? label3d : nullptr;
}

double ComputeVoidsSubcell::memory_usage()
{
  double cells = 1.0;
  for (int d = 0; d < 3; d++) cells *= (hi_out[d] - lo_out[d] + 1);
  return cells * sizeof(double) + void_grid->memory_usage();
}
