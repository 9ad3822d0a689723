/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#include "contact_param.h"

#include "error.h"
#include "fix_friction_rolling.h"
#include "fix_friction_twisting.h"
#include "lammps.h"
#include "modify.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace GranularCohesive;

enum { RESTART_TWIST_NONE = 0, RESTART_TWIST_MARSHALL = 1, RESTART_TWIST_SDS = 2 };

// the symbol of a value: the last word of its name ("damping g_r" -> "g_r")
static std::string symbol(const CoeffValue &value)
{
  const char *space = strrchr(value.name, ' ');
  return space ? space + 1 : value.name;
}

int GranularCohesive::parse_term(LAMMPS *lmp, const std::string &label, const CoeffTerm &term,
                                 int narg, char **arg, int iarg, ContactParam &p)
{
  Error *error = lmp->error;
  std::string where = label;
  if (term.model) {
    if (iarg >= narg) utils::missing_cmd_args(FLERR, label, error);
    if (strcmp(arg[iarg], term.bare_model) == 0) {
      p.twist_marshall = 1;
      p.*term.flag = TERM_COEFF;
      return iarg + 1;
    }
    if (strcmp(arg[iarg], term.model) != 0)
      error->all(FLERR, "{} model {} is unknown: use {} or {}", label, arg[iarg], term.bare_model,
                 term.model);
    p.twist_marshall = 0;
    where += std::string(" ") + term.model;
    iarg++;
  }
  if (iarg + term.nvalues > narg) {
    std::vector<std::string> symbols;
    for (int k = 0; k < term.nvalues; k++) symbols.push_back(symbol(term.values[k]));
    error->all(FLERR, "{} needs {} value{}: {}, got {}", where, term.nvalues,
               (term.nvalues > 1) ? "s" : "", utils::join_words(symbols, " "), narg - iarg);
  }
  for (int k = 0; k < term.nvalues; k++) {
    const CoeffValue &value = term.values[k];
    const double number = utils::numeric(FLERR, arg[iarg + k], false, lmp);
    if (!std::isfinite(number) || (number < 0.0))
      error->all(FLERR, "{} {} must be >= 0, got {}", where, value.name, arg[iarg + k]);
    p.*value.member = number;
  }
  if (term.flag) p.*term.flag = TERM_COEFF;
  return iarg + term.nvalues;
}

int GranularCohesive::parse_contact_param(LAMMPS *lmp, const std::string &command, int narg,
                                          char **arg, int iarg, ContactParam &p)
{
  Error *error = lmp->error;
  p = ContactParam{};
  std::array<bool, COEFF_TERMS.size()> seen{};

  while (iarg < narg) {
    std::size_t t = 0;
    while ((t < COEFF_TERMS.size()) && (strcmp(arg[iarg], COEFF_TERMS[t].keyword) != 0)) t++;
    if (t == COEFF_TERMS.size()) break;
    const CoeffTerm &term = COEFF_TERMS[t];
    if (seen[t]) error->all(FLERR, "{} keyword {} given twice", command, term.keyword);
    seen[t] = true;
    iarg = parse_term(lmp, command + " " + term.keyword, term, narg, arg, iarg + 1, p);
  }
  for (std::size_t t = 0; t < COEFF_TERMS.size(); t++)
    if (!COEFF_TERMS[t].flag && !seen[t])
      error->all(FLERR, "{} requires keyword {}", command, COEFF_TERMS[t].keyword);
  if (p.kn == 0.0) error->all(FLERR, "{} kn must be > 0", command);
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

/* ----------------------------------------------------------------------
   unset I,J from I,I and J,J: every value by its mixing rule; an optional
   term given for only one of the two types is absent for the pair; a
   rolling or twisting term counts as the fixes' if either type has it
   from them
------------------------------------------------------------------------- */

ContactParam GranularCohesive::mix_contact_param(const ContactParam &pi, const ContactParam &pj,
                                                 std::string &error)
{
  ContactParam p{};
  error.clear();
  for (const CoeffTerm &term : COEFF_TERMS) {
    if (term.flag) {
      const int a = pi.*term.flag, b = pj.*term.flag;
      if (!a || !b) continue;
      p.*term.flag = (a == TERM_FIX || b == TERM_FIX) ? TERM_FIX : a;
    }
    if (term.model) {
      if (pi.twist_marshall != pj.twist_marshall)
        error = "cannot mix twisting marshall of one type with twisting sds of the other";
      p.twist_marshall = pi.twist_marshall;
    }
    for (int k = 0; k < term.nvalues; k++) {
      const CoeffValue &value = term.values[k];
      const double a = pi.*value.member, b = pj.*value.member;
      p.*value.member = (value.mixing == Mixing::GEOMETRIC) ? sqrt(a * b) : 0.5 * (a + b);
    }
  }
  return p;
}

bool GranularCohesive::same_law(const ContactParam &a, const ContactParam &b)
{
  for (const CoeffTerm &term : COEFF_TERMS) {
    if (term.flag && (a.*term.flag != b.*term.flag)) return false;
    for (int k = 0; k < term.nvalues; k++)
      if (a.*term.values[k].member != b.*term.values[k].member) return false;
  }
  return (a.twist_marshall == b.twist_marshall) && (a.fn0_shift == b.fn0_shift);
}

std::string GranularCohesive::coeff_text(const ContactParam &p)
{
  std::vector<std::string> words;
  for (const CoeffTerm &term : COEFF_TERMS) {
    if (term.flag && (p.*term.flag != TERM_COEFF)) continue;
    words.emplace_back(term.keyword);
    if (term.model && p.twist_marshall) {
      words.emplace_back(term.bare_model);
      continue;
    }
    if (term.model) words.emplace_back(term.model);
    for (int k = 0; k < term.nvalues; k++)
      words.push_back(fmt::format("{:.16g}", p.*term.values[k].member));
  }
  return utils::join_words(words, " ");
}

void GranularCohesive::pack_contact_param(const ContactParam &p, double *values, int *flags)
{
  for (const CoeffTerm &term : COEFF_TERMS) {
    for (int k = 0; k < term.nvalues; k++) *values++ = p.*term.values[k].member;
    if (!term.flag) continue;
    const bool given = (p.*term.flag == TERM_COEFF);
    if (term.model)
      *flags++ = !given ? RESTART_TWIST_NONE
                        : (p.twist_marshall ? RESTART_TWIST_MARSHALL : RESTART_TWIST_SDS);
    else
      *flags++ = given ? 1 : 0;
  }
}

ContactParam GranularCohesive::unpack_contact_param(const double *values, const int *flags)
{
  ContactParam p{};
  for (const CoeffTerm &term : COEFF_TERMS) {
    bool given = true;
    if (term.flag) {
      const int flag = *flags++;
      given = (flag != 0);
      if (given) p.*term.flag = TERM_COEFF;
      if (term.model) p.twist_marshall = (flag == RESTART_TWIST_MARSHALL) ? 1 : 0;
    }
    // an absent term keeps zeros (the file may hold the values of none)
    for (int k = 0; k < term.nvalues; k++, values++)
      if (given) p.*term.values[k].member = *values;
  }
  return p;
}

FrictionFixes GranularCohesive::find_friction_fixes(Modify *modify)
{
  auto rolling = modify->get_fix_by_style("^friction/rolling$");
  auto twisting = modify->get_fix_by_style("^friction/twisting$");
  return {rolling.empty() ? nullptr : dynamic_cast<FixFrictionRolling *>(rolling.front()),
          twisting.empty() ? nullptr : dynamic_cast<FixFrictionTwisting *>(twisting.front())};
}

// the values of term from source into p, or zeros and no term without a source
static void take_term(ContactParam &p, const CoeffTerm &term, const ContactParam *source)
{
  p.*term.flag = source ? TERM_FIX : TERM_NONE;
  for (int k = 0; k < term.nvalues; k++)
    p.*term.values[k].member = source ? source->*term.values[k].member : 0.0;
  if (term.model) p.twist_marshall = (source && source->twist_marshall) ? 1 : 0;
}

void GranularCohesive::apply_friction_fixes(ContactParam &p, const FrictionFixes &fixes)
{
  if (p.rolling != TERM_COEFF)
    take_term(p, ROLLING_TERM, fixes.rolling ? &fixes.rolling->term : nullptr);
  if (p.twisting != TERM_COEFF)
    take_term(p, TWISTING_TERM, fixes.twisting ? &fixes.twisting->term : nullptr);
}
