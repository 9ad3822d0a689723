/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   fix nph/sphere/ramp: the ramp of fix_nph_sphere_ramp_impl.h on the
   integration of fix nph/sphere
------------------------------------------------------------------------- */

#include "fix_nph_sphere_ramp_impl.h"

namespace LAMMPS_NS {
template class FixNPHSphereRampT<FixNPHSphere>;
}    // namespace LAMMPS_NS
