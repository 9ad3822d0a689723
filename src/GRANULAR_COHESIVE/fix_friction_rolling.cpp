/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   fix friction/rolling: rolling resistance (spring-dashpot-slider) on the
   contacts of pair granular/rognon, which evaluates it.
------------------------------------------------------------------------- */

#include "fix_friction_rolling.h"

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   fix ID all friction/rolling k_r g_r mu_r
------------------------------------------------------------------------- */

FixFrictionRolling::FixFrictionRolling(LAMMPS *lmp, int narg, char **arg) :
    FixFrictionContact(lmp, narg, arg, true)
{
  parse_values(narg, arg);
}
