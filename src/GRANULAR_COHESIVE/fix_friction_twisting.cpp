/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   fix friction/twisting: twisting resistance on the contacts of pair
   granular/rognon, which evaluates it.
------------------------------------------------------------------------- */

#include "fix_friction_twisting.h"

#include "error.h"

#include <cstring>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   fix ID all friction/twisting marshall
   fix ID all friction/twisting sds k_tw g_tw mu_tw
------------------------------------------------------------------------- */

FixFrictionTwisting::FixFrictionTwisting(LAMMPS *lmp, int narg, char **arg) :
    FixFrictionContact(lmp, narg, arg), marshall(true), k_twist(0.0), gamma_twist(0.0),
    mu_twist(0.0)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix friction/twisting", error);
  if (strcmp(arg[3], "marshall") == 0) {
    if (narg != 4) error->all(FLERR, "Fix friction/twisting marshall takes no values");
  } else if (strcmp(arg[3], "sds") == 0) {
    if (narg != 7)
      error->all(FLERR, "Fix friction/twisting sds needs 3 values: k_tw g_tw mu_tw, got {}",
                 narg - 4);
    marshall = false;
    k_twist = parse_nonnegative(arg[4], "sds stiffness k_tw");
    gamma_twist = parse_nonnegative(arg[5], "sds damping g_tw");
    mu_twist = parse_nonnegative(arg[6], "sds friction coefficient mu_tw");
  } else
    error->all(FLERR, "Unknown fix friction/twisting model {}: use marshall or sds", arg[3]);
}
