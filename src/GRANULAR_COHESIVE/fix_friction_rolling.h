/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(friction/rolling,FixFrictionRolling);
// clang-format on
#else

#ifndef LMP_FIX_FRICTION_ROLLING_H
#define LMP_FIX_FRICTION_ROLLING_H

#include "friction_contact.h"

namespace LAMMPS_NS {

class FixFrictionRolling : public FixFrictionContact {
 public:
  FixFrictionRolling(class LAMMPS *, int, char **);
};

}    // namespace LAMMPS_NS

#endif
#endif
