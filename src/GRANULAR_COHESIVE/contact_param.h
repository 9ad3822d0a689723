/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   The contact-law keywords shared by pair_coeff of pair granular/rognon
   and fix wall/rognon: kn, damp, cohesion, tangential, rolling, twisting,
   and the fncrit convention of their settings.
------------------------------------------------------------------------- */

#ifndef LMP_GRANULAR_COHESIVE_CONTACT_PARAM_H
#define LMP_GRANULAR_COHESIVE_CONTACT_PARAM_H

#include "contact_law.h"

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
class FixFrictionRolling;
class FixFrictionTwisting;
namespace GranularCohesive {

  // reads the keywords from arg[iarg] up to the first word that is none of
  // them and returns its index; kn and damp are required.  command names the
  // command in error messages ("Pair_coeff granular/rognon").
  int parse_contact_param(LAMMPS *lmp, const std::string &command, int narg, char **arg, int iarg,
                          ContactParam &p);

  // the shift A of keyword fncrit of command from its arguments arg[iarg]...:
  // net, elastic, shifted (0, 1, 2) or "shift A" with a number A >= 0 (an
  // error names anything else); returns the number of arguments read
  int parse_fncrit(LAMMPS *lmp, const std::string &command, int narg, char **arg, int iarg,
                   double &shift);

  // the fixes' rolling and twisting terms (nullptr: no such fix) for a
  // parameter set without terms of its own
  void apply_friction_fixes(ContactParam &p, const FixFrictionRolling *rolling,
                            const FixFrictionTwisting *twisting);

}    // namespace GranularCohesive
}    // namespace LAMMPS_NS

#endif
