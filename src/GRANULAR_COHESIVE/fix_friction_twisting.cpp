/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   fix friction/twisting: twisting resistance on the contacts of pair
   granular/rognon, which evaluates it.
------------------------------------------------------------------------- */

#include "fix_friction_twisting.h"

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   fix ID all friction/twisting marshall
   fix ID all friction/twisting sds k_tw g_tw mu_tw
------------------------------------------------------------------------- */

FixFrictionTwisting::FixFrictionTwisting(LAMMPS *lmp, int narg, char **arg) :
    FixFrictionContact(lmp, narg, arg, false)
{
  parse_values(narg, arg);
}
