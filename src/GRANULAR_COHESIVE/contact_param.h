/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   The coefficients of the contact law as pair_coeff of pair
   granular/rognon, fix wall/rognon and the friction fixes take them: one
   table (COEFF_TERMS) of the keywords and the values that follow each,
   which drives parsing, the mixing of unset type pairs, the values of
   restart files, the data-file text and the comparison of two laws.  A new
   coefficient is one entry of the table (and a new restart layout version
   of the pair).
------------------------------------------------------------------------- */

#ifndef LMP_GRANULAR_COHESIVE_CONTACT_PARAM_H
#define LMP_GRANULAR_COHESIVE_CONTACT_PARAM_H

#include "contact_law.h"

#include <array>
#include <string>

namespace LAMMPS_NS {
class LAMMPS;
class Modify;
class FixFrictionRolling;
class FixFrictionTwisting;
namespace GranularCohesive {

  // how the value of an unset type pair I,J follows from those of I,I and J,J
  enum class Mixing { GEOMETRIC, ARITHMETIC };

  struct CoeffValue {
    double ContactParam::*member;
    const char *name;    // in messages: "stiffness k_r"
    Mixing mixing;
  };

  // a keyword and its values; a term with a flag is optional and sets its
  // flag (TermSource for rolling and twisting) when given
  struct CoeffTerm {
    const char *keyword;
    int ContactParam::*flag;    // nullptr: required (kn, damp)
    const char *model;          // the word before the values (twisting sds), or nullptr
    const char *bare_model;     // the other model, without values (twisting marshall)
    int nvalues;
    std::array<CoeffValue, 3> values;
  };

  // in the order of the values of a restart file (layout 3 and later: all of
  // them, 13 numbers; layout 2 has the first 7)
  inline constexpr std::array<CoeffTerm, 6> COEFF_TERMS = {{
      {"kn", nullptr, nullptr, nullptr, 1, {{{&ContactParam::kn, "stiffness", Mixing::GEOMETRIC}}}},
      {"damp",
       nullptr,
       nullptr,
       nullptr,
       1,
       {{{&ContactParam::eta_n0, "coefficient", Mixing::GEOMETRIC}}}},
      {"cohesion",
       &ContactParam::cohesion,
       nullptr,
       nullptr,
       2,
       {{{&ContactParam::fc, "force F_c", Mixing::GEOMETRIC},
         {&ContactParam::range, "range D", Mixing::ARITHMETIC}}}},
      {"tangential",
       &ContactParam::tangential,
       nullptr,
       nullptr,
       3,
       {{{&ContactParam::kt, "stiffness k_t", Mixing::GEOMETRIC},
         {&ContactParam::x_gt, "damping ratio x_gt", Mixing::GEOMETRIC},
         {&ContactParam::mu_s, "friction coefficient mu_s", Mixing::GEOMETRIC}}}},
      {"rolling",
       &ContactParam::rolling,
       nullptr,
       nullptr,
       3,
       {{{&ContactParam::k_roll, "stiffness k_r", Mixing::GEOMETRIC},
         {&ContactParam::gamma_roll, "damping g_r", Mixing::GEOMETRIC},
         {&ContactParam::mu_roll, "friction coefficient mu_r", Mixing::GEOMETRIC}}}},
      // twisting marshall: k_tw, g_tw and the limit from the sliding terms and a
      {"twisting",
       &ContactParam::twisting,
       "sds",
       "marshall",
       3,
       {{{&ContactParam::k_twist, "stiffness k_tw", Mixing::GEOMETRIC},
         {&ContactParam::gamma_twist, "damping g_tw", Mixing::GEOMETRIC},
         {&ContactParam::mu_twist, "friction coefficient mu_tw", Mixing::GEOMETRIC}}}},
  }};
  inline constexpr const CoeffTerm &ROLLING_TERM = COEFF_TERMS[4];
  inline constexpr const CoeffTerm &TWISTING_TERM = COEFF_TERMS[5];

  constexpr int coeff_value_count()
  {
    int n = 0;
    for (const CoeffTerm &term : COEFF_TERMS) n += term.nvalues;
    return n;
  }
  // values of the optional terms with a flag: the flags of a restart file
  constexpr int coeff_flag_count()
  {
    int n = 0;
    for (const CoeffTerm &term : COEFF_TERMS) n += term.flag ? 1 : 0;
    return n;
  }

  // reads the keywords from arg[iarg] up to the first word that is none of
  // them and returns its index; kn and damp are required.  command names the
  // command in error messages ("Pair_coeff granular/rognon").
  int parse_contact_param(LAMMPS *lmp, const std::string &command, int narg, char **arg, int iarg,
                          ContactParam &p);

  // the values of one term from arg[iarg]... (after its keyword): for
  // twisting the model word (marshall or sds) first; sets the term's flag to
  // TERM_COEFF.  label begins every error message ("Fix friction/rolling").
  // Returns the index after the last word read.
  int parse_term(LAMMPS *lmp, const std::string &label, const CoeffTerm &term, int narg, char **arg,
                 int iarg, ContactParam &p);

  // the shift A of keyword fncrit of command from its arguments arg[iarg]...:
  // net, elastic, shifted (0, 1, 2) or "shift A" with a number A >= 0 (an
  // error names anything else); returns the number of arguments read
  int parse_fncrit(LAMMPS *lmp, const std::string &command, int narg, char **arg, int iarg,
                   double &shift);

  // the law of an unset type pair from the laws of its two types (error: the
  // message of a clash, empty when they mix)
  ContactParam mix_contact_param(const ContactParam &pi, const ContactParam &pj,
                                 std::string &error);

  // every value and flag equal: one law
  bool same_law(const ContactParam &a, const ContactParam &b);

  // the coefficients given in pair_coeff syntax (not the fixes' terms)
  std::string coeff_text(const ContactParam &p);

  // the values of a restart file (coeff_value_count() of them, in table
  // order) and its flags (cohesion, tangential, rolling from pair_coeff,
  // twisting none 0 / marshall 1 / sds 2)
  void pack_contact_param(const ContactParam &p, double *values, int *flags);
  ContactParam unpack_contact_param(const double *values, const int *flags);

  // the friction fixes of the run (nullptr: not defined)
  struct FrictionFixes {
    const FixFrictionRolling *rolling;
    const FixFrictionTwisting *twisting;
  };
  FrictionFixes find_friction_fixes(Modify *modify);

  // the fixes' rolling and twisting terms for a law without terms of its own
  void apply_friction_fixes(ContactParam &p, const FrictionFixes &fixes);

}    // namespace GranularCohesive
}    // namespace LAMMPS_NS

#endif
