/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(nph/sphere/ramp/omp,FixNPHSphereRampOMP);
// clang-format on
#else

#ifndef LMP_FIX_NPH_SPHERE_RAMP_OMP_H
#define LMP_FIX_NPH_SPHERE_RAMP_OMP_H

#include "fix_nph_sphere_omp.h"
#include "fix_nph_sphere_ramp.h"

namespace LAMMPS_NS {

// the ramp of fix nph/sphere/ramp on the threaded integration of fix nph/sphere/omp
class FixNPHSphereRampOMP : public FixNPHSphereRampT<FixNPHSphereOMP> {
 public:
  using FixNPHSphereRampT<FixNPHSphereOMP>::FixNPHSphereRampT;
};

}    // namespace LAMMPS_NS

#endif
#endif
