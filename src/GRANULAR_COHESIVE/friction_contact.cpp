/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#include "friction_contact.h"

#include "error.h"
#include "force.h"
#include "modify.h"
#include "pair_granular_rognon.h"

#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixFrictionContact::FixFrictionContact(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), ncontact_local(0.0), nlimit_local(0.0)
{
  // the term acts on contacts, which belong to no single grain
  if (igroup != 0) error->all(FLERR, "Fix {} must use group all", style);

  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;
}

/* ---------------------------------------------------------------------- */

void FixFrictionContact::init()
{
  if (!PairGranularRognon::in_use(force))
    error->all(FLERR, "Fix {} requires pair_style granular/rognon or granular/rognon/omp", style);
  if (modify->get_fix_by_style(fmt::format("^{}$", style)).size() > 1)
    error->all(FLERR, "Fix {} may be defined only once", style);
}

/* ----------------------------------------------------------------------
   1 contacts carrying the term, 2 of those at the Coulomb limit,
   3 the fraction at the limit (0 without contacts)
------------------------------------------------------------------------- */

double FixFrictionContact::compute_vector(int n)
{
  double local[2] = {ncontact_local, nlimit_local}, total[2];
  MPI_Allreduce(local, total, 2, MPI_DOUBLE, MPI_SUM, world);
  if (n == 0) return total[0];
  if (n == 1) return total[1];
  return (total[0] > 0.0) ? total[1] / total[0] : 0.0;
}

/* ---------------------------------------------------------------------- */

double FixFrictionContact::parse_nonnegative(const char *arg, const char *name)
{
  const double value = utils::numeric(FLERR, arg, false, lmp);
  if (!std::isfinite(value) || (value < 0.0))
    error->all(FLERR, "Fix {} {} must be >= 0, got {}", style, name, arg);
  return value;
}
