/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   fix friction/rolling: rolling resistance (spring-dashpot-slider) on the
   contacts of pair granular/rognon, which evaluates it.
------------------------------------------------------------------------- */

#include "fix_friction_rolling.h"

#include "error.h"

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   fix ID all friction/rolling k_r g_r mu_r
------------------------------------------------------------------------- */

FixFrictionRolling::FixFrictionRolling(LAMMPS *lmp, int narg, char **arg) :
    FixFrictionContact(lmp, narg, arg)
{
  if (narg != 6)
    error->all(FLERR, "Fix friction/rolling needs 3 values: k_r g_r mu_r, got {}", narg - 3);
  k_roll = parse_nonnegative(arg[3], "stiffness k_r");
  gamma_roll = parse_nonnegative(arg[4], "damping g_r");
  mu_roll = parse_nonnegative(arg[5], "friction coefficient mu_r");
}
