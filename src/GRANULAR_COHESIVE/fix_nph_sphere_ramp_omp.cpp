/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   fix nph/sphere/ramp/omp: fix nph/sphere/ramp whose integration is that of
   fix nph/sphere/omp (the OPENMP package's threads)
------------------------------------------------------------------------- */

#include "fix_nph_sphere_ramp_omp.h"

#include "fix_nph_sphere_ramp_impl.h"

namespace LAMMPS_NS {
template class FixNPHSphereRampT<FixNPHSphereOMP>;
}    // namespace LAMMPS_NS
