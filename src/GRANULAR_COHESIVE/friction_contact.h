/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   Common base of the friction fixes (friction/rolling, friction/twisting):
   they hold the parameters of a resistance term that pair granular/rognon
   evaluates inside its own contact loop, and report how many contacts carry
   the term and how many of those sit at its Coulomb limit (counted by the
   pair, asked for when the output is computed).
------------------------------------------------------------------------- */

#ifndef LMP_FRICTION_CONTACT_H
#define LMP_FRICTION_CONTACT_H

#include "contact_param.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixFrictionContact : public Fix {
 public:
  // rolling: the term is rolling resistance (else twisting)
  FixFrictionContact(class LAMMPS *, int, char **, bool rolling);
  int setmask() override { return 0; }
  void init() override;
  double compute_vector(int) override;

  // its values (those of its term; the rest zero), as pair_coeff would set them
  GranularCohesive::ContactParam term;

 protected:
  bool rolling;
  // the values of the term from arg[3] on, and nothing after them
  void parse_values(int narg, char **arg);
};

}    // namespace LAMMPS_NS

#endif
