/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   fix nph/sphere/ramp: fix nph/sphere whose target stress follows
     P(t) = P_start + (P_stop - P_start) min(1, (t - t0) / tau_ramp)
   in simulation time t, independent of how the work is split into runs, of
   timestep changes and of restarts; held at P_stop after the ramp.
   With keyword pdamp_unloaded the barostat mass follows the load: light
   while the grains carry no pressure, that of Pdamp once they carry P_stop.
------------------------------------------------------------------------- */

#include "fix_nph_sphere_ramp_impl.h"

namespace LAMMPS_NS {
template class FixNPHSphereRampT<FixNPHSphere>;
}    // namespace LAMMPS_NS
