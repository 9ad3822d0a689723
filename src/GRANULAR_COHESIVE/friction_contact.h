/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   Common base of the friction fixes (friction/rolling, friction/twisting):
   they hold the parameters of a resistance term that pair granular/rognon
   evaluates inside its own contact loop, and report how many contacts carry
   the term and how many of those sit at its Coulomb limit.
------------------------------------------------------------------------- */

#ifndef LMP_FRICTION_CONTACT_H
#define LMP_FRICTION_CONTACT_H

#include "fix.h"

namespace LAMMPS_NS {

class FixFrictionContact : public Fix {
 public:
  FixFrictionContact(class LAMMPS *, int, char **);
  int setmask() override { return 0; }
  void init() override;
  double compute_vector(int) override;

  // the pair style's count for the contacts of this rank in each force call
  void set_tally(double ncontact, double nlimit)
  {
    ncontact_local = ncontact;
    nlimit_local = nlimit;
  }

 protected:
  double ncontact_local, nlimit_local;

  // the value at ARG for parameter NAME: a finite number >= 0
  double parse_nonnegative(const char *arg, const char *name);
};

}    // namespace LAMMPS_NS

#endif
