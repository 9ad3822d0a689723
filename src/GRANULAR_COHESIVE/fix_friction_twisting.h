/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(friction/twisting,FixFrictionTwisting);
// clang-format on
#else

#ifndef LMP_FIX_FRICTION_TWISTING_H
#define LMP_FIX_FRICTION_TWISTING_H

#include "friction_contact.h"

namespace LAMMPS_NS {

class FixFrictionTwisting : public FixFrictionContact {
 public:
  FixFrictionTwisting(class LAMMPS *, int, char **);

  // marshall: coefficients from the sliding terms and the contact radius;
  // sds: the user's k_tw, g_tw, mu_tw
};

}    // namespace LAMMPS_NS

#endif
#endif
