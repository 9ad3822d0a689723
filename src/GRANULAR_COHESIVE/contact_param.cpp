/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#include "contact_param.h"

#include "error.h"
#include "fix_friction_rolling.h"
#include "fix_friction_twisting.h"
#include "lammps.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

int GranularCohesive::parse_contact_param(LAMMPS *lmp, const std::string &command, int narg,
                                          char **arg, int iarg, ContactParam &p)
{
  Error *error = lmp->error;
  p = ContactParam{};
  bool have_kn = false, have_damp = false;

  // one non-negative value of keyword KEY
  auto value = [&](int i, const char *key, const char *name) {
    const double val = utils::numeric(FLERR, arg[i], false, lmp);
    if (!std::isfinite(val) || (val < 0.0))
      error->all(FLERR, "{} {} {} must be >= 0, got {}", command, key, name, arg[i]);
    return val;
  };
  auto require = [&](int i, int nvalues, const char *key, bool seen) {
    if (seen) error->all(FLERR, "{} keyword {} given twice", command, key);
    if (i + nvalues >= narg) utils::missing_cmd_args(FLERR, command + " " + key, error);
  };

  while (iarg < narg) {
    if (strcmp(arg[iarg], "kn") == 0) {
      require(iarg, 1, "kn", have_kn);
      p.kn = value(iarg + 1, "kn", "stiffness");
      if (p.kn == 0.0) error->all(FLERR, "{} kn must be > 0", command);
      have_kn = true;
      iarg += 2;
    } else if (strcmp(arg[iarg], "damp") == 0) {
      require(iarg, 1, "damp", have_damp);
      p.eta_n0 = value(iarg + 1, "damp", "coefficient");
      have_damp = true;
      iarg += 2;
    } else if (strcmp(arg[iarg], "cohesion") == 0) {
      require(iarg, 2, "cohesion", p.cohesion);
      p.fc = value(iarg + 1, "cohesion", "force F_c");
      p.range = value(iarg + 2, "cohesion", "range D");
      p.cohesion = 1;
      iarg += 3;
    } else if (strcmp(arg[iarg], "tangential") == 0) {
      require(iarg, 3, "tangential", p.tangential);
      p.kt = value(iarg + 1, "tangential", "stiffness k_t");
      p.x_gt = value(iarg + 2, "tangential", "damping ratio x_gt");
      p.mu_s = value(iarg + 3, "tangential", "friction coefficient mu_s");
      p.tangential = 1;
      iarg += 4;
    } else if (strcmp(arg[iarg], "rolling") == 0) {
      require(iarg, 3, "rolling", p.rolling);
      p.k_roll = value(iarg + 1, "rolling", "stiffness k_r");
      p.gamma_roll = value(iarg + 2, "rolling", "damping g_r");
      p.mu_roll = value(iarg + 3, "rolling", "friction coefficient mu_r");
      p.rolling = TERM_COEFF;
      iarg += 4;
    } else if (strcmp(arg[iarg], "twisting") == 0) {
      require(iarg, 1, "twisting", p.twisting);
      if (strcmp(arg[iarg + 1], "marshall") == 0) {
        p.twist_marshall = 1;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "sds") == 0) {
        require(iarg, 4, "twisting sds", false);
        p.k_twist = value(iarg + 2, "twisting sds", "stiffness k_tw");
        p.gamma_twist = value(iarg + 3, "twisting sds", "damping g_tw");
        p.mu_twist = value(iarg + 4, "twisting sds", "friction coefficient mu_tw");
        iarg += 5;
      } else
        error->all(FLERR, "Unknown {} twisting model {}: use marshall or sds", command,
                   arg[iarg + 1]);
      p.twisting = TERM_COEFF;
    } else
      break;
  }
  if (!have_kn) error->all(FLERR, "{} requires keyword kn", command);
  if (!have_damp) error->all(FLERR, "{} requires keyword damp", command);
  if (p.twisting && p.twist_marshall && !p.tangential)
    error->all(FLERR,
               "{} twisting marshall takes its coefficients from the tangential term: give "
               "tangential as well, or use twisting sds",
               command);
  return iarg;
}

int GranularCohesive::parse_fncrit(LAMMPS *lmp, const std::string &command, int narg, char **arg,
                                   int iarg, double &shift)
{
  if (iarg >= narg) utils::missing_cmd_args(FLERR, command + " fncrit", lmp->error);
  const char *word = arg[iarg];
  if (strcmp(word, "net") == 0) {
    shift = FNCRIT_NET;
  } else if (strcmp(word, "elastic") == 0) {
    shift = FNCRIT_ELASTIC;
  } else if (strcmp(word, "shifted") == 0) {
    shift = FNCRIT_SHIFTED;
  } else if (strcmp(word, "shift") == 0) {
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, command + " fncrit shift", lmp->error);
    shift = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (!std::isfinite(shift) || (shift < 0.0))
      lmp->error->all(FLERR, "{} fncrit shift must be a finite number >= 0, got {}", command,
                      arg[iarg + 1]);
    return 2;
  } else {
    lmp->error->all(FLERR, "{} fncrit must be net, elastic, shifted or shift A, got {}", command,
                    word);
  }
  return 1;
}

void GranularCohesive::apply_friction_fixes(ContactParam &p, const FixFrictionRolling *rolling,
                                            const FixFrictionTwisting *twisting)
{
  if (p.rolling != TERM_COEFF) {
    p.rolling = rolling ? TERM_FIX : TERM_NONE;
    p.k_roll = rolling ? rolling->k_roll : 0.0;
    p.gamma_roll = rolling ? rolling->gamma_roll : 0.0;
    p.mu_roll = rolling ? rolling->mu_roll : 0.0;
  }
  if (p.twisting != TERM_COEFF) {
    p.twisting = twisting ? TERM_FIX : TERM_NONE;
    p.twist_marshall = (twisting && twisting->marshall) ? 1 : 0;
    p.k_twist = twisting ? twisting->k_twist : 0.0;
    p.gamma_twist = twisting ? twisting->gamma_twist : 0.0;
    p.mu_twist = twisting ? twisting->mu_twist : 0.0;
  }
}
