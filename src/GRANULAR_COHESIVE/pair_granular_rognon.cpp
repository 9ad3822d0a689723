/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   pair_style granular/rognon: Hertzian contacts with Rognon-type finite-range
   cohesion, viscoelastic (Brilliantov) damping and linear-history sliding
   friction.  The physics is in contact_law.h; this file owns the LAMMPS
   side: coefficients, neighbor lists, contact history and restarts.
------------------------------------------------------------------------- */

#include "pair_granular_rognon.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "contact_block.h"
#include "contact_law.h"
#include "contact_param.h"
#include "error.h"
#include "fix.h"
#include "fix_dummy.h"
#include "fix_friction_rolling.h"
#include "fix_friction_twisting.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;
using namespace GranularCohesive;
using MathConst::MY_PI;

static const char cite_granular_cohesive[] =
    "pair granular/rognon command: doi:10.48550/arXiv.2212.05022\n\n"
    "@Article{NanHoy2022,\n"
    " author = {K. Nan and R. S. Hoy},\n"
    " title = {Ultraslow settling kinetics of frictional cohesive powders},\n"
    " journal = {arXiv:2212.05022},\n"
    " year = 2022\n"
    "}\n\n"
    "@Article{Rognon2006,\n"
    " author = {P. G. Rognon and J.-N. Roux and D. Wolf and M. Naaim and F. Chevoir},\n"
    " title = {Rheophysics of cohesive granular materials},\n"
    " journal = {Europhys.\\ Lett.},\n"
    " year = 2006,\n"
    " volume = 74,\n"
    " pages = {644--650}\n"
    "}\n\n";

// fixed IDs, so that a restart finds the contact history again (an ID with an
// instance number would differ after "clear" and the history would be lost)
static const char ID_DUMMY[] = "NEIGH_HISTORY_ROGNON_DUMMY";
static const char ID_HISTORY[] = "NEIGH_HISTORY_ROGNON";

// a contact should last this many steps at least
static constexpr double STEPS_PER_CONTACT = 10.0;
// a head-on collision should not overlap deeper than this fraction of a radius
static constexpr double MAX_OVERLAP_RATIO = 0.5;
static constexpr double BIG = std::numeric_limits<double>::max();

// touching pairs in SIMD blocks unless the build is for a baseline CPU (GC_SIMD=scalar)
#if defined(GC_SCALAR_CONTACTS)
static constexpr int DEFAULT_CONTACT_BLOCKS = 0;
#else
static constexpr int DEFAULT_CONTACT_BLOCKS = 1;
#endif
// interacting pairs queued for a block at most (a block flushes when full)
static constexpr int BLOCK_QUEUE = 4 * ContactBlock::SIZE;

/* ---------------------------------------------------------------------- */

PairGranularRognon::PairGranularRognon(LAMMPS *lmp) :
    Pair(lmp), param(nullptr), fix_rolling(nullptr), fix_twisting(nullptr), fix_dummy(nullptr),
    fix_history(nullptr), maxrad(nullptr), radius_growth(1.0), check_radius_every_step(0)
{
  if (lmp->citeme) lmp->citeme->add(cite_granular_cohesive);

  single_enable = 1;
  restartinfo = 1;
  writedata = 1;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;

  single_extra = 10;
  svector = new double[single_extra];
  neighprev = 0;

  fncrit_shift = FNCRIT_NET;
  gap_contact = 0;
  contact_blocks = DEFAULT_CONTACT_BLOCKS;
  dt = update->dt;
  freeze_group_bit = 0;
  any_cohesion = any_range = any_tangential = 0;
  history_terms = 0;
  restart_history_terms = -1;
  restart_layout = {0, 0};
  use_history = 0;
  size_history = 0;
  layout = HistoryLayout{0, 0};
  any_rolling = any_twisting = 0;
  beyond_contact = 0;
  nondefault_history_transfer = 0;

  // placeholder for the history fix, so that its place in the fix list
  // follows the input script; it is replaced in init_style()

  if (modify->get_fix_by_id(ID_DUMMY) || modify->get_fix_by_id(ID_HISTORY))
    error->all(FLERR, "Pair style granular/rognon can be defined only once");
  fix_dummy = dynamic_cast<FixDummy *>(modify->add_fix(fmt::format("{} all DUMMY", ID_DUMMY)));
}

/* ---------------------------------------------------------------------- */

PairGranularRognon::~PairGranularRognon()
{
  if (copymode) return;

  delete[] svector;
  if (fix_history)
    modify->delete_fix(ID_HISTORY);
  else
    modify->delete_fix(ID_DUMMY);

  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(param);
    delete[] maxrad;
  }
}

/* ---------------------------------------------------------------------- */

void PairGranularRognon::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;

  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;

  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(param, n + 1, n + 1, "pair:param");
  maxrad = new double[n + 1];
  for (int i = 0; i <= n; i++) maxrad[i] = 0.0;
}

/* ----------------------------------------------------------------------
   pair_style granular/rognon [fncrit net|elastic|shifted|shift A]
       [gap_friction yes|no] [grow G] [simd yes|no]
------------------------------------------------------------------------- */

void PairGranularRognon::settings(int narg, char **arg)
{
  fncrit_shift = FNCRIT_NET;
  gap_contact = 0;
  radius_growth = 1.0;
  contact_blocks = DEFAULT_CONTACT_BLOCKS;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "fncrit") == 0) {
      iarg +=
          1 + parse_fncrit(lmp, "Pair_style granular/rognon", narg, arg, iarg + 1, fncrit_shift);
    } else if (strcmp(arg[iarg], "gap_friction") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style granular/rognon gap_friction", error);
      gap_contact = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "grow") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style granular/rognon grow", error);
      radius_growth = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(radius_growth >= 1.0) || !std::isfinite(radius_growth))
        error->all(FLERR, "Pair_style granular/rognon grow must be a finite factor >= 1, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "simd") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style granular/rognon simd", error);
      contact_blocks = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown pair_style granular/rognon keyword {}", arg[iarg]);
  }
  if (comm->me == 0) {
    if (contact_blocks)
      utils::logmesg(
          lmp, "Pair granular/rognon: touching pairs with friction in SIMD blocks of {} ({})\n",
          ContactBlock::SIZE, contact_block_isa());
    else
      utils::logmesg(lmp, "Pair granular/rognon: touching pairs one at a time (simd no)\n");
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn K damp ETA [cohesion FC D] [tangential KT XGT MU]
                [rolling KR GR MUR] [twisting marshall | twisting sds KTW GTW MUTW]
------------------------------------------------------------------------- */

void PairGranularRognon::coeff(int narg, char **arg)
{
  if (narg < 2) error->all(FLERR, "Incorrect args for pair coefficients" + utils::errorurl(21));
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  Param p;
  const int next = parse_contact_param(lmp, "Pair_coeff granular/rognon", narg, arg, 2, p);
  if (next < narg) error->all(FLERR, "Unknown pair_coeff granular/rognon keyword {}", arg[next]);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      param[i][j] = p;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients" + utils::errorurl(21));
}

/* ----------------------------------------------------------------------
   unset I,J from I,I and J,J: geometric mean of stiffnesses, damping,
   cohesive force and friction, arithmetic mean of the range; a term given
   for only one of the two types is absent for the pair.  Rolling and
   twisting mix from I,I and J,J as the run uses them (their own or the
   fixes' values); the result counts as the fixes' if either one does.
------------------------------------------------------------------------- */

void PairGranularRognon::mix_param(int i, int j)
{
  const Param &pi = param[i][i];
  const Param &pj = param[j][j];
  Param &p = param[i][j];
  p = Param{};
  p.kn = sqrt(pi.kn * pj.kn);
  p.eta_n0 = sqrt(pi.eta_n0 * pj.eta_n0);
  if (pi.cohesion && pj.cohesion) {
    p.cohesion = 1;
    p.fc = sqrt(pi.fc * pj.fc);
    p.range = 0.5 * (pi.range + pj.range);
  }
  if (pi.tangential && pj.tangential) {
    p.tangential = 1;
    p.kt = sqrt(pi.kt * pj.kt);
    p.x_gt = sqrt(pi.x_gt * pj.x_gt);
    p.mu_s = sqrt(pi.mu_s * pj.mu_s);
  }
  auto mixed_source = [](int a, int b) {
    return (a == TERM_FIX || b == TERM_FIX) ? TERM_FIX : a;
  };
  if (pi.rolling && pj.rolling) {
    p.rolling = mixed_source(pi.rolling, pj.rolling);
    p.k_roll = sqrt(pi.k_roll * pj.k_roll);
    p.gamma_roll = sqrt(pi.gamma_roll * pj.gamma_roll);
    p.mu_roll = sqrt(pi.mu_roll * pj.mu_roll);
  }
  if (pi.twisting && pj.twisting) {
    if (pi.twist_marshall != pj.twist_marshall)
      error->all(FLERR,
                 "Pair granular/rognon cannot mix twisting marshall of one type with twisting "
                 "sds of the other for types {} {}: give pair_coeff {} {} explicitly",
                 i, j, i, j);
    p.twisting = mixed_source(pi.twisting, pj.twisting);
    p.twist_marshall = pi.twist_marshall;
    p.k_twist = sqrt(pi.k_twist * pj.k_twist);
    p.gamma_twist = sqrt(pi.gamma_twist * pj.gamma_twist);
    p.mu_twist = sqrt(pi.mu_twist * pj.mu_twist);
  }
}

/* ----------------------------------------------------------------------
   which terms the scene uses, from all explicitly set type pairs
   (a mixed pair has a term only if both of its diagonal pairs have it)
------------------------------------------------------------------------- */

void PairGranularRognon::update_pair_flags()
{
  any_cohesion = any_range = any_tangential = any_rolling = any_twisting = 0;
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++) {
    for (int j = i; j <= n; j++) {
      if (!setflag[i][j]) continue;
      Param &p = param[i][j];
      if (p.attracts()) any_cohesion = 1;
      if (p.attracts_across_gap()) any_range = 1;
      if (p.tangential) any_tangential = 1;
      if (p.rolling == TERM_COEFF) any_rolling = 1;
      if (p.twisting == TERM_COEFF) any_twisting = 1;
    }
  }
}

/* ----------------------------------------------------------------------
   fix friction/rolling and fix friction/twisting give their term to every
   explicitly set type pair that has none of its own (mixed pairs get it
   from their diagonal pairs in init_one)
------------------------------------------------------------------------- */

void PairGranularRognon::apply_friction_fixes()
{
  auto rolling = modify->get_fix_by_style("^friction/rolling$");
  auto twisting = modify->get_fix_by_style("^friction/twisting$");
  fix_rolling = rolling.empty() ? nullptr : dynamic_cast<FixFrictionRolling *>(rolling.front());
  fix_twisting = twisting.empty() ? nullptr : dynamic_cast<FixFrictionTwisting *>(twisting.front());
  if (fix_twisting && fix_twisting->marshall && !any_tangential)
    error->all(FLERR,
               "Fix friction/twisting marshall takes its coefficients from the tangential terms "
               "of pair granular/rognon: give tangential coefficients or use twisting sds");

  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++) {
    for (int j = i; j <= n; j++) {
      if (!setflag[i][j]) continue;
      GranularCohesive::apply_friction_fixes(param[i][j], fix_rolling, fix_twisting);
    }
  }
  if (fix_rolling) any_rolling = 1;
  if (fix_twisting) any_twisting = 1;
}

/* ---------------------------------------------------------------------- */

void PairGranularRognon::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR, "Pair style granular/rognon requires atom_style sphere");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair style granular/rognon requires comm_modify vel yes");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Pair style granular/rognon does not support run_style respa");
  // the pass-1 list of the contact loop: no neighbor list is longer than neigh_modify one
  scratch.reserve(neighbor->oneatom);
  // filled by init_one()
  shared_law.assign((atom->ntypes + 1) * (atom->ntypes + 1), 0);
  for (int m = 1; m < 4; m++) {
    const double factor = force->special_lj[m];
    if ((factor != 0.0) && (factor != 1.0))
      error->all(FLERR,
                 "Pair style granular/rognon supports special_bonds lj factors of 0 or 1 only");
  }

  update_pair_flags();
  if (gap_contact && !any_range)
    error->all(FLERR,
               "Pair_style granular/rognon gap_friction yes needs cohesion across a gap: no "
               "pair_coeff has cohesion FC D with FC > 0 and D > 0");
  apply_friction_fixes();
  dt = update->dt;

  setup_history();

  // a cohesion range reaches beyond contact: type-based cutoffs (init_one),
  // and the history fix must keep the record of every listed pair

  int request = NeighConst::REQ_DEFAULT;
  if (!any_range) request |= NeighConst::REQ_SIZE;
  if (use_history) request |= NeighConst::REQ_HISTORY;
  neighbor->add_request(this, request);
  beyond_contact = any_range;

  // fix freeze: a frozen grain acts as infinitely heavy

  auto freeze = modify->get_fix_by_style("^freeze");
  if (freeze.size() > 1) error->all(FLERR, "Only one fix freeze command at a time allowed");
  freeze_group_bit = freeze.empty() ? 0 : freeze.front()->groupbit;

  // largest radius of each type, for the cutoffs: of the grains there are and
  // of those fix pour and fix deposit will insert during the run

  const int ntypes = atom->ntypes;
  std::vector<double> onerad(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    onerad[atom->type[i]] = MAX(onerad[atom->type[i]], atom->radius[i]);
  for (const char *style : {"^pour", "^deposit"}) {
    for (auto *inserter : modify->get_fix_by_style(style)) {
      for (int itype = 1; itype <= ntypes; itype++) {
        int type = itype;
        const auto *inserted = static_cast<double *>(inserter->extract("radius", type));
        if (inserted) onerad[itype] = MAX(onerad[itype], *inserted);
      }
    }
  }
  MPI_Allreduce(onerad.data(), maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  for (int itype = 1; itype <= ntypes; itype++) maxrad[itype] *= radius_growth;
  // fix adapt changes radii at any step, not only where the list is rebuilt
  check_radius_every_step = modify->get_fix_by_style("^adapt").empty() ? 0 : 1;
}

/* ----------------------------------------------------------------------
   the friction terms of the scene and the layout of the contact record
------------------------------------------------------------------------- */

static std::string history_description(int terms, int sliding, int rolling, int twisting)
{
  std::vector<std::string> names;
  if (terms & sliding) names.emplace_back("sliding (pair_coeff tangential)");
  if (terms & rolling) names.emplace_back("rolling (fix friction/rolling)");
  if (terms & twisting) names.emplace_back("twisting (fix friction/twisting)");
  return names.empty() ? std::string("no friction terms") : utils::join_words(names, " + ");
}

void PairGranularRognon::setup_history()
{
  int terms = 0;
  if (any_tangential) terms |= HISTORY_SLIDING;
  if (any_rolling) terms |= HISTORY_ROLLING;
  if (any_twisting) terms |= HISTORY_TWISTING;

  auto describe = [&](int bits) {
    return history_description(bits, HISTORY_SLIDING, HISTORY_ROLLING, HISTORY_TWISTING);
  };
  if ((restart_history_terms > 0) && (restart_history_terms != terms))
    error->all(FLERR,
               "The restart file holds contact history of pair granular/rognon for {}, the input "
               "defines {}: define the same friction terms before the first run after "
               "read_restart",
               describe(restart_history_terms), describe(terms));
  restart_history_terms = -1;
  if (fix_history && (terms != history_terms))
    error->all(FLERR,
               "The contact history of pair granular/rognon was set up for {}, the input now "
               "defines {}: define all friction terms before the first run and keep them",
               describe(history_terms), describe(terms));

  history_terms = terms;
  const bool sliding = terms & HISTORY_SLIDING, rolling = terms & HISTORY_ROLLING;
  layout = history_layout(sliding, rolling);
  size_history = history_size(sliding, rolling, terms & HISTORY_TWISTING);
  use_history = (size_history > 0) ? 1 : 0;

  // rolling and twisting springs are the same seen from either grain
  nondefault_history_transfer = (terms & (HISTORY_ROLLING | HISTORY_TWISTING)) ? 1 : 0;

  // never NEIGH_HISTORY/omp (-sf omp): its pre_exchange() with newton on leaves
  // the partner lists of ghosts outside the master thread's share unallocated
  // and crashes (LAMMPS 4 Jul 2026, also with gran/hertz/history/omp)
  if (use_history && !fix_history) {
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
        ID_DUMMY, fmt::format("{} all NEIGH_HISTORY {}", ID_HISTORY, size_history), 0));
    fix_history->pair = this;
    fix_dummy = nullptr;
  }
}

/* ----------------------------------------------------------------------
   the record of contact J-I from that of I-J: the sliding spring changes
   sign with the normal, rolling and twisting springs do not (their rates
   R_eff (w_i - w_j) x n and (w_i - w_j) . n are unchanged by the swap)
------------------------------------------------------------------------- */

void PairGranularRognon::transfer_history(double *source, double *target, int, int)
{
  for (int k = 0; k < layout.rolling; k++) target[k] = -source[k];
  for (int k = layout.rolling; k < size_history; k++) target[k] = source[k];
}

/* ---------------------------------------------------------------------- */

double PairGranularRognon::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    if (!setflag[i][i] || !setflag[j][j])
      error->all(FLERR, "Pair granular/rognon coefficients for types {} {} are not set", i, j);
    mix_param(i, j);
  }
  Param &p = param[i][j];
  p.fn0_shift = fncrit_shift * p.fc;
  param[j][i] = p;
  const int n = atom->ntypes + 1;
  shared_law[i * n + j] = shared_law[j * n + i] = first_with_law(i, j);

  double reach = p.attracts() ? p.range : 0.0;
  double cut = maxrad[i] + maxrad[j];
  if ((maxrad[i] == 0.0) || (maxrad[j] == 0.0)) {
    // a type without atoms: any finite cutoff will do, use the largest diameter
    for (int k = 1; k <= atom->ntypes; k++) cut = MAX(cut, 2.0 * maxrad[k]);
  }
  return cut + reach;
}

/* ----------------------------------------------------------------------
   the index in param[0] of the first type pair with the law of I,J among
   those init_one() has finished (Pair::init() goes through I <= J row by
   row): a block whose pairs share one law reads it once
------------------------------------------------------------------------- */

int PairGranularRognon::first_with_law(int i, int j) const
{
  const int n = atom->ntypes + 1;
  for (int a = 1; a <= i; a++)
    for (int b = a; b < ((a == i) ? j : n); b++)
      if (param[a][b].same_as(param[i][j])) return a * n + b;
  return i * n + j;
}

/* ----------------------------------------------------------------------
   warn when the time step is large against the shortest contact time
------------------------------------------------------------------------- */

void PairGranularRognon::setup()
{
  check_timestep();
}

void PairGranularRognon::check_timestep()
{
  const int ntypes = atom->ntypes;
  const int nlocal = atom->nlocal;
  double vmax = 0.0;
  std::vector<double> onemass(ntypes + 1, BIG), minmass(ntypes + 1);
  for (int i = 0; i < nlocal; i++) {
    const double *v = atom->v[i];
    const double *w = atom->omega[i];
    const double speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
        atom->radius[i] * sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    vmax = MAX(vmax, speed);
    onemass[atom->type[i]] = MIN(onemass[atom->type[i]], atom->rmass[i]);
  }
  double vmax_all;
  MPI_Allreduce(&vmax, &vmax_all, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(onemass.data(), minmass.data(), ntypes + 1, MPI_DOUBLE, MPI_MIN, world);

  // shortest half period among Hertz contacts (linearised at the overlap of a
  // head-on collision at twice the fastest grain speed, or at the zero-load
  // overlap), the cohesive spring F_c/D across the gap, and the damping time
  double tmin = BIG, overlap_ratio = 0.0;
  int imin = 0, jmin = 0;
  for (int i = 1; i <= ntypes; i++) {
    for (int j = i; j <= ntypes; j++) {
      if ((maxrad[i] == 0.0) || (maxrad[j] == 0.0)) continue;
      const Param &p = param[i][j];
      const double meff = minmass[i] * minmass[j] / (minmass[i] + minmass[j]);
      const double reff = maxrad[i] * maxrad[j] / (maxrad[i] + maxrad[j]);
      const double vrel = 2.0 * vmax_all;
      double overlap = pow(1.25 * meff * vrel * vrel / (p.kn * sqrt(reff)), 0.4);
      overlap_ratio = MAX(overlap_ratio, overlap / MIN(maxrad[i], maxrad[j]));
      if (p.attracts()) {
        // grains at rest overlapping by most of a radius: Hertz' law no longer
        // describes them, and their clusters collapse (neighbor lists overflow)
        const double rest = rognon_equilibrium_overlap(p.kn, reff, p.fc);
        if (rest > MAX_OVERLAP_RATIO * MIN(maxrad[i], maxrad[j]))
          error->all(FLERR,
                     "Pair granular/rognon: cohesion {} of types {} {} holds grains at rest at "
                     "an overlap of {:.3g}, more than half the smaller radius {}: lower F_c or "
                     "raise kn",
                     p.fc, i, j, rest, MIN(maxrad[i], maxrad[j]));
        overlap = MAX(overlap, rest);
      }
      double t = BIG;
      if (overlap > 0.0) {
        const double a = sqrt(reff * overlap);
        t = MY_PI * sqrt(meff / (1.5 * p.kn * a));
        if (p.eta_n0 > 0.0) t = MIN(t, STEPS_PER_CONTACT / (p.eta_n0 * a));
      }
      if (p.attracts_across_gap()) t = MIN(t, MY_PI * sqrt(meff * p.range / p.fc));
      if (t < tmin) {
        tmin = t;
        imin = i;
        jmin = j;
      }
    }
  }
  if ((comm->me == 0) && (overlap_ratio > MAX_OVERLAP_RATIO))
    error->warning(FLERR,
                   "Pair granular/rognon: grain speeds up to {:.6g} let colliding grains overlap "
                   "by {:.3g} of their radius",
                   vmax_all, overlap_ratio);
  if ((comm->me == 0) && (tmin < BIG) && (update->dt > tmin / STEPS_PER_CONTACT))
    error->warning(FLERR,
                   "Pair granular/rognon: timestep {:.6g} is large against the contact time "
                   "estimate {:.6g} of types {} {}: use a timestep below {:.6g}",
                   update->dt, tmin, imin, jmin, tmin / STEPS_PER_CONTACT);
}

/* ---------------------------------------------------------------------- */

void PairGranularRognon::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  check_radii();

  LoopScope scope = whole_list_scope();
  (this->*contact_loop())(scope);
  if (eflag_global) eng_vdwl += scope.energy;
  if (vflag_global)
    for (int k = 0; k < 6; k++) virial[k] += scope.virial[k];
  report_friction_tallies(scope);
}

/* ---------------------------------------------------------------------- */

PairGranularRognon *PairGranularRognon::in_use(Force *force)
{
  for (const char *style : {"granular/rognon", "granular/rognon/omp"})
    if (auto *pair = dynamic_cast<PairGranularRognon *>(force->pair_match(style, 1, 0)))
      return pair;
  return nullptr;
}

/* ----------------------------------------------------------------------
   a radius grown past the one used for the type-based cutoff would let
   cohesive partners slip through the neighbor list
------------------------------------------------------------------------- */

void PairGranularRognon::check_radii()
{
  if (!any_range || ((neighbor->ago != 0) && !check_radius_every_step)) return;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const int itype = atom->type[i];
    if (atom->radius[i] > maxrad[itype])
      error->one(FLERR,
                 "Pair granular/rognon: radius {} of atom {} exceeds {}, the largest radius of "
                 "type {} at the start of the run times grow {}: for radii that grow during a "
                 "run (fix adapt) set pair_style granular/rognon grow {:.4g} or more",
                 atom->radius[i], atom->tag[i], maxrad[itype], itype, radius_growth,
                 radius_growth * atom->radius[i] / maxrad[itype]);
  }
}

/* ---------------------------------------------------------------------- */

PairGranularRognon::ContactLoop PairGranularRognon::contact_loop() const
{
  static constexpr auto loops = make_contact_loops(std::make_index_sequence<48>());
  int cohesion = any_cohesion ? COHESION_GAP_FORCE : COHESION_NONE;
  if (any_cohesion && gap_contact) cohesion = COHESION_GAP_CONTACT;
  const int index = (cohesion << 4) | (any_tangential << 3) | (any_rolling << 2) |
      (any_twisting << 1) | (evflag ? 1 : 0);
  return loops[index];
}

PairGranularRognon::LoopScope PairGranularRognon::whole_list_scope()
{
  LoopScope scope{};
  scope.ifrom = 0;
  scope.ito = list->inum;
  scope.f = atom->f ? atom->f[0] : nullptr;
  scope.torque = atom->torque ? atom->torque[0] : nullptr;
  scope.scratch = &scratch;
  return scope;
}

void PairGranularRognon::report_friction_tallies(const LoopScope &scope)
{
  if (fix_rolling) fix_rolling->set_tally(scope.nroll, scope.nroll_limit);
  if (fix_twisting) fix_twisting->set_tally(scope.ntwist, scope.ntwist_limit);
}

void PairGranularRognon::tally_pair(int i, int j, int nlocal, int newton_pair, double evdwl,
                                    double fx, double fy, double fz, const double *del, ThrData *)
{
  ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, del[0], del[1], del[2]);
}

/* ----------------------------------------------------------------------
   scratch space of one contact loop
------------------------------------------------------------------------- */

PairGranularRognon::LoopScratch::LoopScratch() :
    block(std::make_unique<ContactBlock>()), queue(BLOCK_QUEUE)
{
}

PairGranularRognon::LoopScratch::LoopScratch(LoopScratch &&) noexcept = default;
PairGranularRognon::LoopScratch &
PairGranularRognon::LoopScratch::operator=(LoopScratch &&) noexcept = default;
PairGranularRognon::LoopScratch::~LoopScratch() = default;

void PairGranularRognon::LoopScratch::reserve(int neighbors)
{
  if (static_cast<int>(interacting.size()) < neighbors) interacting.resize(neighbors);
}

double PairGranularRognon::LoopScratch::memory_usage() const
{
  return (double) interacting.capacity() * sizeof(int) +
      (double) interacting_geometry.capacity() * sizeof(double) + sizeof(ContactBlock) +
      (double) queue.capacity() * sizeof(BlockEntry);
}

/* ----------------------------------------------------------------------
   force on I, its reaction on J unless J is a ghost whose owner adds it
------------------------------------------------------------------------- */

static GC_INLINE void add_pair_force(double *f, int i, int j, double fx, double fy, double fz,
                                     bool to_j)
{
  f[3 * i] += fx;
  f[3 * i + 1] += fy;
  f[3 * i + 2] += fz;
  if (to_j) {
    f[3 * j] -= fx;
    f[3 * j + 1] -= fy;
    f[3 * j + 2] -= fz;
  }
}

/* ----------------------------------------------------------------------
   a touching pair (delta > 0) of atoms I and J: normal, overlap, contact
   radius, reduced mass, relative velocity and the normal force F_ne + F_damp
------------------------------------------------------------------------- */

template <int COHESION>
GC_INLINE void PairGranularRognon::touching_contact(int i, int j, const Param &p, const double *del,
                                                    double rsq, double radi, double radj,
                                                    double meff, const double *vi, const double *vj,
                                                    Contact &c) const
{
  const double r = sqrt(rsq);
  if (r == 0.0) coincident_centres(i, j);
  const double vr[3] = {vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]};
  touching_geometry(del, r, radi, radj, meff, vr, c);
  normal_force<COHESION>(p, c);
}

void PairGranularRognon::coincident_centres(int i, int j) const
{
  error->one(FLERR, "Pair granular/rognon: atoms {} and {} have coincident centres", atom->tag[i],
             atom->tag[j]);
}

/* ----------------------------------------------------------------------
   the contact loop, specialised on the terms present.

   Two passes over the neighbors of each atom: the first, without branches,
   lists those that touch it or are within cohesion range and clears the
   springs of contacts that have opened; the second evaluates the listed
   pairs.  In a packing touching and non-touching neighbors alternate at
   random, so a single pass mispredicts the touching test about once per
   neighbor.  With contact blocks (the default build, with friction) the
   second pass gathers touching pairs into a ContactBlock, evaluated in SIMD
   when it is full or the loop ends; forces, torques and springs are then applied in
   neighbor-list order, so every sum is formed in the same order as one
   contact at a time.  Everything the loop reads of the pair style and of
   atom I is copied to locals first: members and atom->... would be
   reloaded after every store, since the compiler must assume they alias
   the force arrays.
------------------------------------------------------------------------- */

template <int COHESION, int SLIDING, int ROLLING, int TWISTING, int EVFLAG>
void PairGranularRognon::eval(LoopScope &scope)
{
  constexpr bool HISTORY = SLIDING || ROLLING || TWISTING;
  constexpr int RECORD = history_size(SLIDING, ROLLING, TWISTING);

  // per-atom vectors as flat arrays: one load less per access than x[j][d]
  auto flat = [](double **array) {
    return array ? array[0] : nullptr;
  };
  const double *_noalias const x = flat(atom->x);
  const double *_noalias const v = flat(atom->v);
  const double *_noalias const omega = flat(atom->omega);
  double *_noalias const f = scope.f;
  double *_noalias const torque = scope.torque;
  const double *_noalias const radius = atom->radius;
  const double *_noalias const rmass = atom->rmass;
  const int *_noalias const type = atom->type;
  const int *_noalias const mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int freeze_bit = freeze_group_bit;
  const double *special_lj = force->special_lj;
  const bool history_update = (update->setupflag == 0);
  const HistoryLayout springs = layout;
  const double timestep = dt;
  LoopScratch &work = *scope.scratch;
  int *_noalias const listed = work.interacting.data();
  double *_noalias geometry = work.interacting_geometry.data();
  const Param *const laws = param[0];
  const int *const shared_laws = shared_law.data();
  // without friction a contact is too cheap for the gather and scatter of a block
  const bool blocks = HISTORY && contact_blocks;

  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = HISTORY ? fix_history->firstflag : nullptr;
  double **firsthistory = HISTORY ? fix_history->firstvalue : nullptr;

  double nroll = 0.0, nroll_limit = 0.0, ntwist = 0.0, ntwist_limit = 0.0;
  ThrData *const thr = scope.thr;

  double evdwl = 0.0;

  // the global energy and virial are summed here as ev_tally_xyz() sums them
  // (the same operations in the same order), without a call per pair that
  // makes the loop spill its registers (a barostat asks for the virial at
  // every step); only per-atom tallies call tally_pair().  The plain style
  // lets ev_tally_xyz() sum the globals of such steps too, /omp sums them here
  // for every step, so that threads add them in a fixed order
  const bool per_atom = EVFLAG && (eflag_atom || vflag_atom || cvflag_atom);
  const bool sum_globals = EVFLAG && (!per_atom || thr);
  double energy_sum = 0.0;
  double virial_sum[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  auto tally = [&](int i, int j, double fx, double fy, double fz, const double *del) {
    if (per_atom) tally_pair(i, j, nlocal, newton_pair, evdwl, fx, fy, fz, del, thr);
    if (!sum_globals) return;
    if (eflag_global) {
      if (newton_pair) {
        energy_sum += evdwl;
      } else {
        const double half = 0.5 * evdwl;
        if (i < nlocal) energy_sum += half;
        if (j < nlocal) energy_sum += half;
      }
    }
    if (!vflag_global) return;
    const double w[6] = {del[0] * fx, del[1] * fy, del[2] * fz,
                         del[0] * fy, del[0] * fz, del[1] * fz};
    if (newton_pair) {
      for (int k = 0; k < 6; k++) virial_sum[k] += w[k];
      return;
    }
    if (i < nlocal)
      for (int k = 0; k < 6; k++) virial_sum[k] += 0.5 * w[k];
    if (j < nlocal)
      for (int k = 0; k < 6; k++) virial_sum[k] += 0.5 * w[k];
  };

  // cohesion across the gap of I and J
  auto add_gap_pair = [&](int i, int j, const Param &p, const double *del, double rsq) {
    const bool to_j = newton_pair || (j < nlocal);
    const double r = sqrt(rsq);
    const double delta = radius[i] + radius[j] - r;
    const double fscale = rognon_gap_force(p.fc, p.range, delta) / r;
    const double fx = del[0] * fscale, fy = del[1] * fscale, fz = del[2] * fscale;
    add_pair_force(f, i, j, fx, fy, fz, to_j);
    if (EVFLAG) {
      if (eflag_either) evdwl = rognon_gap_energy(p.fc, p.range, delta);
      tally(i, j, fx, fy, fz, del);
    }
  };

  // forces and torques of a contact with contact radius a and overlap delta
  auto add_touching_pair = [&](int i, int j, const Param &p, const double *del,
                               const ContactForces &out, double a, double delta) {
    const bool to_j = newton_pair || (j < nlocal);
    const double fx = out.force[0], fy = out.force[1], fz = out.force[2];
    if (HISTORY) {
      for (int d = 0; d < 3; d++) torque[3 * i + d] += out.torque_i[d];
      if (to_j)
        for (int d = 0; d < 3; d++) torque[3 * j + d] += out.torque_j[d];
      // a contact with a ghost is seen by both owners: each counts half
      const double weight = to_j ? 1.0 : 0.5;
      if (ROLLING && p.rolling) {
        nroll += weight;
        if (out.rolling_limit) nroll_limit += weight;
      }
      if (TWISTING && p.twisting) {
        ntwist += weight;
        if (out.twisting_limit) ntwist_limit += weight;
      }
    }

    add_pair_force(f, i, j, fx, fy, fz, to_j);

    if (EVFLAG) {
      if (eflag_either) {
        if (!COHESION)
          evdwl = 0.4 * p.kn * a * delta * delta;
        else if ((COHESION == COHESION_GAP_CONTACT) && (delta < 0.0))
          evdwl = rognon_gap_energy(p.fc, p.range, delta);
        else
          evdwl = rognon_contact_energy(p.kn, a, delta, p.fc, p.range);
      }
      tally(i, j, fx, fy, fz, del);
    }
  };

  // the queued pairs: the block's touching ones in SIMD, then every pair in list order
  ContactBlock &block = *work.block;
  BlockEntry *const queue = work.queue.data();
  const int queue_capacity = static_cast<int>(work.queue.size());
  int nlanes = 0, nqueued = 0;
  bool mixed_laws = false;
  auto flush_block = [&]() {
    if constexpr (HISTORY) {
      if (nlanes > 0) {
        const Param &law = laws[block.law[0]];
        if (!mixed_laws && history_update && fits_one_law<SLIDING, ROLLING, TWISTING>(law))
          evaluate_block<COHESION, SLIDING, ROLLING, TWISTING, true>(block, nlanes, &law, timestep,
                                                                     true);
        else
          evaluate_block<COHESION, SLIDING, ROLLING, TWISTING, false>(block, nlanes, laws, timestep,
                                                                      history_update);
      }
    }
    for (int q = 0; q < nqueued; q++) {
      const BlockEntry &entry = queue[q];
      const int l = entry.lane;
      if (l < 0) {
        add_gap_pair(entry.i, entry.j, laws[entry.law], entry.del, entry.rsq);
        continue;
      }
      for (int k = 0; k < RECORD; k++) entry.history[k] = block.history[k][l];
      ContactForces out;
      double del[3];
      for (int d = 0; d < 3; d++) {
        del[d] = block.del[d][l];
        out.force[d] = block.force[d][l];
        out.torque_i[d] = block.torque_i[d][l];
        out.torque_j[d] = block.torque_j[d][l];
      }
      out.rolling_limit = block.rolling_limit[l];
      out.twisting_limit = block.twisting_limit[l];
      add_touching_pair(entry.i, entry.j, laws[block.law[l]], del, out, block.a[l], block.delta[l]);
    }
    nlanes = nqueued = 0;
    mixed_laws = false;
  };

  for (int ii = scope.ifrom; ii < scope.ito; ii++) {
    const int i = ilist[ii];
    const double xi[3] = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
    const double vi[3] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    const double *wi = &omega[3 * i];
    const double radi = radius[i], mi = rmass[i];
    const int maski = mask[i];
    const Param *parami = param[type[i]];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *touch = HISTORY ? firsttouch[i] : nullptr;
    double *allhistory = HISTORY ? firsthistory[i] : nullptr;
    if (4 * jnum > static_cast<int>(work.interacting_geometry.size())) {
      work.interacting_geometry.resize(4 * jnum);
      geometry = work.interacting_geometry.data();
    }

    // pass 1: which neighbors interact, and where they are
    int nlisted = 0;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *_noalias const g = &geometry[4 * nlisted];
      g[0] = xi[0] - x[3 * j];
      g[1] = xi[1] - x[3 * j + 1];
      g[2] = xi[2] - x[3 * j + 2];
      const double rsq = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
      g[3] = rsq;
      const double radsum = radi + radius[j];
      const bool touching = rsq < radsum * radsum;
      bool interacts = touching;
      if (COHESION) {
        const double reach = radsum + parami[type[j]].range;
        interacts = rsq < reach * reach;
      }
      listed[nlisted] = jj;
      nlisted += interacts ? 1 : 0;
      // friction springs are gone when a contact opens (rare: worth a branch)
      const bool in_contact = (COHESION == COHESION_GAP_CONTACT) ? interacts : touching;
      if (HISTORY && (touch[jj] & !in_contact)) {
        touch[jj] = 0;
        double *history = &allhistory[RECORD * jj];
        for (int k = 0; k < RECORD; k++) history[k] = 0.0;
      }
    }

    // pass 2: forces of the interacting pairs; the choice of path is made
    // per atom, so that each loop keeps its own values in registers
    auto pass2 = [&](auto to_blocks) {
      for (int kk = 0; kk < nlisted; kk++) {
        const int jj = listed[kk];
        int j = jlist[jj];
        // special bits are rare in granular systems: test them before the table
        if (sbmask(j) && (special_lj[sbmask(j)] == 0.0)) continue;
        j &= NEIGHMASK;

        const double *g = &geometry[4 * kk];
        const double del[3] = {g[0], g[1], g[2]};
        const double rsq = g[3];
        const double radj = radius[j];
        const double radsum = radi + radj;
        const Param &p = parami[type[j]];
        // across the gap: the cohesive force alone, or a contact (gap_friction)
        const bool gap = (COHESION == COHESION_GAP_FORCE) && (rsq >= radsum * radsum);
        double *history = HISTORY ? &allhistory[RECORD * jj] : nullptr;
        if (HISTORY && !gap) touch[jj] = 1;

        if constexpr (!decltype(to_blocks)::value) {
          if (gap) {
            add_gap_pair(i, j, p, del, rsq);
            continue;
          }
          Contact c;
          touching_contact<COHESION>(
              i, j, p, del, rsq, radi, radj,
              reduced_mass(mi, rmass[j], maski & freeze_bit, mask[j] & freeze_bit), vi, &v[3 * j],
              c);
          ContactForces out;
          contact_forces<SLIDING, ROLLING, TWISTING, COHESION == COHESION_GAP_CONTACT>(
              p, c, radi, radj, wi, &omega[3 * j], history, springs, timestep, history_update, out);
          add_touching_pair(i, j, p, del, out, c.a, c.delta);
          continue;
        }

        BlockEntry &entry = queue[nqueued++];
        entry.i = i;
        entry.j = j;
        if (gap) {
          entry.lane = -1;
          entry.law = static_cast<int>(&p - laws);
          for (int d = 0; d < 3; d++) entry.del[d] = del[d];
          entry.rsq = rsq;
        } else {
          if (rsq == 0.0) coincident_centres(i, j);
          const int l = nlanes++;
          entry.lane = l;
          entry.history = history;
          block.law[l] = shared_laws[&p - laws];
          mixed_laws |= (block.law[l] != block.law[0]);
          block.rsq[l] = rsq;
          block.radi[l] = radi;
          block.radj[l] = radj;
          block.mi[l] = mi;
          block.mj[l] = rmass[j];
          block.fixed_i[l] = maski & freeze_bit;
          block.fixed_j[l] = mask[j] & freeze_bit;
          for (int d = 0; d < 3; d++) {
            block.del[d][l] = del[d];
            block.vr[d][l] = vi[d] - v[3 * j + d];
            block.wi[d][l] = wi[d];
            block.wj[d][l] = omega[3 * j + d];
          }
          for (int k = 0; k < RECORD; k++) block.history[k][l] = history[k];
        }
        if ((nlanes == ContactBlock::SIZE) || (nqueued == queue_capacity)) flush_block();
      }
    };
    if (blocks)
      pass2(std::true_type());
    else
      pass2(std::false_type());
  }
  if (nqueued) flush_block();
  scope.energy = energy_sum;
  for (int k = 0; k < 6; k++) scope.virial[k] = virial_sum[k];
  scope.nroll = nroll;
  scope.nroll_limit = nroll_limit;
  scope.ntwist = ntwist;
  scope.ntwist_limit = ntwist_limit;
}

/* ----------------------------------------------------------------------
   restart: a header (minus the layout version, values and flags per
   coefficient set), the global settings, then the coefficients of every set
   I <= J.  Layout 6 stores the fncrit shift A as a number (layouts 1 - 5: a
   mode, shifted 0, net 1, elastic 2) and adds gap_friction after the growth
   factor; layout 5 is layout 4 with fncrit elastic allowed, so that older
   readers refuse it; layout 4 adds the radius growth factor (grow) to the
   settings; layout 3 has the rolling and twisting terms given in pair_coeff
   (the fixes' values are not stored: the fixes are defined again); layout 2
   has 7 values and 2 flags; files of layout 1 had no header and start with
   the mode >= 0.
------------------------------------------------------------------------- */

static constexpr int RESTART_VERSION = 6;
static constexpr int RESTART_VALUES = 13, RESTART_FLAGS = 4;
static constexpr int RESTART_VALUES_V2 = 7, RESTART_FLAGS_V2 = 2;
enum { RESTART_TWIST_NONE = 0, RESTART_TWIST_MARSHALL = 1, RESTART_TWIST_SDS = 2 };

void PairGranularRognon::write_restart_settings(FILE *fp)
{
  const int header[3] = {-RESTART_VERSION, RESTART_VALUES, RESTART_FLAGS};
  fwrite(header, sizeof(int), 3, fp);
  fwrite(&fncrit_shift, sizeof(double), 1, fp);
  fwrite(&history_terms, sizeof(int), 1, fp);
  fwrite(&radius_growth, sizeof(double), 1, fp);
  fwrite(&gap_contact, sizeof(int), 1, fp);
}

void PairGranularRognon::read_restart_settings(FILE *fp)
{
  restart_layout = {RESTART_VALUES_V2, RESTART_FLAGS_V2};
  if (comm->me == 0) {
    int first;
    utils::sfread(FLERR, &first, sizeof(int), 1, fp, nullptr, error);
    const int version = (first < 0) ? -first : 1;
    if (first < 0) {
      int counts[2];
      utils::sfread(FLERR, counts, sizeof(int), 2, fp, nullptr, error);
      const bool known = ((version >= 3 && version <= RESTART_VERSION) &&
                          counts[0] == RESTART_VALUES && counts[1] == RESTART_FLAGS) ||
          (version == 2 && counts[0] == RESTART_VALUES_V2 && counts[1] == RESTART_FLAGS_V2);
      if (!known)
        error->one(FLERR,
                   "Pair granular/rognon: the restart file has coefficient layout version {} with "
                   "{} values and {} flags per set; this version reads layouts 1 to {} ({} and {})",
                   version, counts[0], counts[1], RESTART_VERSION, RESTART_VALUES, RESTART_FLAGS);
      restart_layout = {counts[0], counts[1]};
    }
    if (version >= 6) {
      utils::sfread(FLERR, &fncrit_shift, sizeof(double), 1, fp, nullptr, error);
      if (!std::isfinite(fncrit_shift) || (fncrit_shift < 0.0))
        error->one(FLERR, "Pair granular/rognon: the restart file has an invalid fncrit shift {}",
                   fncrit_shift);
    } else {
      // the modes of layouts 1 - 5; elastic exists from layout 5 on
      int mode = first;
      if (first < 0) utils::sfread(FLERR, &mode, sizeof(int), 1, fp, nullptr, error);
      constexpr double mode_shift[3] = {FNCRIT_SHIFTED, FNCRIT_NET, FNCRIT_ELASTIC};
      if ((mode < 0) || (mode > 2) || ((mode == 2) && (version < 5)))
        error->one(FLERR, "Pair granular/rognon: the restart file has an unknown fncrit value {}",
                   mode);
      fncrit_shift = mode_shift[mode];
    }
    utils::sfread(FLERR, &restart_history_terms, sizeof(int), 1, fp, nullptr, error);
    radius_growth = 1.0;
    if (version >= 4) utils::sfread(FLERR, &radius_growth, sizeof(double), 1, fp, nullptr, error);
    gap_contact = 0;
    if (version >= 6) utils::sfread(FLERR, &gap_contact, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&fncrit_shift, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&radius_growth, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&gap_contact, 1, MPI_INT, 0, world);
  MPI_Bcast(restart_layout.data(), 2, MPI_INT, 0, world);
  // the history fix is created anew by init_style(), which checks that the
  // friction terms match the record layout of the restart file
  MPI_Bcast(&restart_history_terms, 1, MPI_INT, 0, world);
}

void PairGranularRognon::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const Param &p = param[i][j];
        const double values[RESTART_VALUES] = {
            p.kn,     p.eta_n0,     p.fc,      p.range,   p.kt,          p.x_gt,    p.mu_s,
            p.k_roll, p.gamma_roll, p.mu_roll, p.k_twist, p.gamma_twist, p.mu_twist};
        int twist = RESTART_TWIST_NONE;
        if (p.twisting == TERM_COEFF)
          twist = p.twist_marshall ? RESTART_TWIST_MARSHALL : RESTART_TWIST_SDS;
        const int flags[RESTART_FLAGS] = {p.cohesion, p.tangential,
                                          (p.rolling == TERM_COEFF) ? 1 : 0, twist};
        fwrite(values, sizeof(double), RESTART_VALUES, fp);
        fwrite(flags, sizeof(int), RESTART_FLAGS, fp);
      }
    }
  }
}

void PairGranularRognon::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();

  const int me = comm->me;
  const int nvalues = restart_layout[0], nflags = restart_layout[1];
  for (int i = 1; i <= atom->ntypes; i++) {
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      // an older layout leaves the rolling and twisting entries zero
      double values[RESTART_VALUES] = {};
      int flags[RESTART_FLAGS] = {};
      if (me == 0) {
        utils::sfread(FLERR, values, sizeof(double), nvalues, fp, nullptr, error);
        utils::sfread(FLERR, flags, sizeof(int), nflags, fp, nullptr, error);
      }
      MPI_Bcast(values, RESTART_VALUES, MPI_DOUBLE, 0, world);
      MPI_Bcast(flags, RESTART_FLAGS, MPI_INT, 0, world);
      Param &p = param[i][j];
      p = Param{};
      p.kn = values[0];
      p.eta_n0 = values[1];
      p.fc = values[2];
      p.range = values[3];
      p.kt = values[4];
      p.x_gt = values[5];
      p.mu_s = values[6];
      p.cohesion = flags[0];
      p.tangential = flags[1];
      if (flags[2]) {
        p.rolling = TERM_COEFF;
        p.k_roll = values[7];
        p.gamma_roll = values[8];
        p.mu_roll = values[9];
      }
      if (flags[3] != RESTART_TWIST_NONE) {
        p.twisting = TERM_COEFF;
        p.twist_marshall = (flags[3] == RESTART_TWIST_MARSHALL) ? 1 : 0;
        p.k_twist = values[10];
        p.gamma_twist = values[11];
        p.mu_twist = values[12];
      }
    }
  }
}

/* ----------------------------------------------------------------------
   data file: the coefficients in pair_coeff syntax (rolling and twisting
   where pair_coeff gave them; the fixes' terms belong to the input)
------------------------------------------------------------------------- */

static std::string coeff_text(const PairGranularRognon::Param &p)
{
  std::string text = fmt::format("kn {:.16g} damp {:.16g}", p.kn, p.eta_n0);
  if (p.cohesion) text += fmt::format(" cohesion {:.16g} {:.16g}", p.fc, p.range);
  if (p.tangential)
    text += fmt::format(" tangential {:.16g} {:.16g} {:.16g}", p.kt, p.x_gt, p.mu_s);
  if (p.rolling == TERM_COEFF)
    text += fmt::format(" rolling {:.16g} {:.16g} {:.16g}", p.k_roll, p.gamma_roll, p.mu_roll);
  if (p.twisting == TERM_COEFF) {
    if (p.twist_marshall)
      text += " twisting marshall";
    else
      text += fmt::format(" twisting sds {:.16g} {:.16g} {:.16g}", p.k_twist, p.gamma_twist,
                          p.mu_twist);
  }
  return text;
}

void PairGranularRognon::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) fmt::print(fp, "{} {}\n", i, coeff_text(param[i][i]));
}

void PairGranularRognon::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      fmt::print(fp, "{} {} {}\n", i, j, coeff_text(param[i][j]));
}

/* ---------------------------------------------------------------------- */

void PairGranularRognon::reset_dt()
{
  dt = update->dt;
}

/* ----------------------------------------------------------------------
   position of J in the neighbor list of I, or -1
------------------------------------------------------------------------- */

int PairGranularRognon::find_neighbor_index(int i, int j)
{
  if (!list || (i >= list->inum + list->gnum)) return -1;
  const int jnum = list->numneigh[i];
  const int *jlist = list->firstneigh[i];
  for (int k = 0; k < jnum; k++) {
    neighprev++;
    if (neighprev >= jnum) neighprev = 0;
    if ((jlist[neighprev] & NEIGHMASK) == j) return neighprev;
  }
  return -1;
}

/* ----------------------------------------------------------------------
   force and energy of one pair, reading but never changing the history:
   the contact law of the loop with every friction term the scene has
   svector: 0-2 sliding force on I, 3 its magnitude, 4 overlap, 5 F_n0,
   6-8 rolling resistance force on I, 9 twisting moment on I about n
------------------------------------------------------------------------- */

template <int SLIDING, int ROLLING, int TWISTING>
static void single_contact_forces(const PairGranularRognon::Param &p, const Contact &c, double radi,
                                  double radj, const double *wi, const double *wj, double *history,
                                  const HistoryLayout &layout, double dt, ContactForces &out)
{
  contact_forces<SLIDING, ROLLING, TWISTING>(p, c, radi, radj, wi, wj, history, layout, dt, false,
                                             out);
}

double PairGranularRognon::single(int i, int j, int itype, int jtype, double rsq,
                                  double /*factor_coul*/, double factor_lj, double &fforce)
{
  fforce = 0.0;
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  if (factor_lj == 0.0) return 0.0;

  const double radi = atom->radius[i], radj = atom->radius[j];
  const double radsum = radi + radj;
  const double r = sqrt(rsq);
  const double delta = radsum - r;
  const Param &p = param[itype][jtype];
  svector[4] = delta;

  if (delta <= 0.0) {
    if (!p.attracts() || (delta <= -p.range)) return 0.0;
    if (!gap_contact) {
      fforce = rognon_gap_force(p.fc, p.range, delta) / r;
      return rognon_gap_energy(p.fc, p.range, delta);
    }
  }
  double **x = atom->x;
  double **omega = atom->omega;
  const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  const double meff = reduced_mass(atom->rmass[i], atom->rmass[j], atom->mask[i] & freeze_group_bit,
                                   atom->mask[j] & freeze_group_bit);
  Contact c;
  if (gap_contact)
    touching_contact<COHESION_GAP_CONTACT>(i, j, p, del, rsq, radi, radj, meff, atom->v[i],
                                           atom->v[j], c);
  else
    touching_contact<COHESION_GAP_FORCE>(i, j, p, del, rsq, radi, radj, meff, atom->v[i],
                                         atom->v[j], c);
  fforce = c.fntot / r;
  svector[5] = c.fn0;

  // a copy of the contact record (zero if the pair is not listed as touching)
  double history[7] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const int jj = use_history ? find_neighbor_index(i, j) : -1;
  if ((jj >= 0) && fix_history->firstvalue)
    for (int k = 0; k < size_history; k++)
      history[k] = fix_history->firstvalue[i][size_history * jj + k];

  using Evaluate =
      void (*)(const Param &, const Contact &, double, double, const double *, const double *,
               double *, const HistoryLayout &, double, ContactForces &);
  static constexpr Evaluate evaluate[8] = {
      single_contact_forces<0, 0, 0>, single_contact_forces<0, 0, 1>,
      single_contact_forces<0, 1, 0>, single_contact_forces<0, 1, 1>,
      single_contact_forces<1, 0, 0>, single_contact_forces<1, 0, 1>,
      single_contact_forces<1, 1, 0>, single_contact_forces<1, 1, 1>};
  const int terms = ((history_terms & HISTORY_SLIDING) ? 4 : 0) |
      ((history_terms & HISTORY_ROLLING) ? 2 : 0) | ((history_terms & HISTORY_TWISTING) ? 1 : 0);
  ContactForces out;
  evaluate[terms](p, c, radi, radj, omega[i], omega[j], history, layout, dt, out);
  for (int d = 0; d < 3; d++) {
    svector[d] = out.sliding[d];
    svector[6 + d] = out.rolling[d];
  }
  svector[3] = sqrt(dot3(out.sliding, out.sliding));
  svector[9] = out.twisting;

  if (delta < 0.0) return rognon_gap_energy(p.fc, p.range, delta);
  return rognon_contact_energy(p.kn, c.a, delta, p.fc, p.range);
}

/* ---------------------------------------------------------------------- */

double PairGranularRognon::memory_usage()
{
  const int n = atom->ntypes + 1;
  return (double) n * n * (sizeof(Param) + sizeof(int) + sizeof(double)) +
      (double) shared_law.capacity() * sizeof(int) + scratch.memory_usage();
}
