/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   fix wall/rognon: flat walls whose contact with a grain is the contact law
   of pair granular/rognon (contact_law.h) with the wall as a grain of
   infinite radius and mass: R_eff = R_i, m_eff = m_i, no spin.  The planes
   may oscillate along their normal (tapping).
------------------------------------------------------------------------- */

#include "fix_wall_rognon.h"

#include "atom.h"
#include "comm.h"
#include "contact_param.h"
#include "domain.h"
#include "error.h"
#include "fix_friction_rolling.h"
#include "fix_friction_twisting.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "pair_granular_rognon.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace GranularCohesive;
using namespace FixConst;
using MathConst::MY_2PI;

static constexpr double INF = std::numeric_limits<double>::infinity();

/* ----------------------------------------------------------------------
   fix ID group wall/rognon kn K damp ETA [cohesion ...] [tangential ...]
       [rolling ...] [twisting ...] xplane|yplane|zplane LO HI
       [fncrit net|shifted] [wiggle A PERIOD]
------------------------------------------------------------------------- */

FixWallRognon::FixWallRognon(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), axis(0), lo(-INF), hi(INF), shifted(-1), wiggle(0), amplitude(0.0),
    period(0.0), wiggle_origin(0.0), history(nullptr), force_flag(0)
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR, "Fix wall/rognon requires atom_style sphere");
  int iarg = parse_contact_param(lmp, "Fix wall/rognon", narg, arg, 3, own);

  if (iarg >= narg)
    error->all(FLERR,
               "Fix wall/rognon requires a wall after the contact law: xplane, yplane or "
               "zplane LO HI");
  if (strcmp(arg[iarg], "xplane") == 0)
    axis = 0;
  else if (strcmp(arg[iarg], "yplane") == 0)
    axis = 1;
  else if (strcmp(arg[iarg], "zplane") == 0)
    axis = 2;
  else
    error->all(FLERR, "Unknown fix wall/rognon keyword or wall style {}", arg[iarg]);
  if (iarg + 2 >= narg)
    utils::missing_cmd_args(FLERR, "fix wall/rognon " + std::string(arg[iarg]), error);
  auto plane = [&](const char *word, double none) {
    return (strcmp(word, "NULL") == 0) ? none : utils::numeric(FLERR, word, false, lmp);
  };
  lo = plane(arg[iarg + 1], -INF);
  hi = plane(arg[iarg + 2], INF);
  if (std::isinf(lo) && std::isinf(hi))
    error->all(FLERR, "Fix wall/rognon {} needs at least one plane, got NULL NULL", arg[iarg]);
  if (!(lo < hi))
    error->all(FLERR, "Fix wall/rognon {} needs LO < HI, got {} {}", arg[iarg], arg[iarg + 1],
               arg[iarg + 2]);
  if (domain->periodicity[axis])
    error->all(FLERR, "Fix wall/rognon {} needs a non-periodic {} dimension", arg[iarg],
               "xyz"[axis]);
  iarg += 3;

  while (iarg < narg) {
    if (strcmp(arg[iarg], "fncrit") == 0) {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix wall/rognon fncrit", error);
      if (strcmp(arg[iarg + 1], "shifted") == 0)
        shifted = 1;
      else if (strcmp(arg[iarg + 1], "net") == 0)
        shifted = 0;
      else
        error->all(FLERR, "Fix wall/rognon fncrit must be net or shifted, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "wiggle") == 0) {
      iarg += set_wiggle(narg - iarg, &arg[iarg]);
    } else
      error->all(FLERR, "Unknown fix wall/rognon keyword {}", arg[iarg]);
  }

  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;

  dt = update->dt;
  param = own;
  wall_force[0] = wall_force[1] = wall_force[2] = 0.0;

  FixWallRognon::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixWallRognon::set_arrays(i);
}

FixWallRognon::~FixWallRognon()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(history);
}

int FixWallRognon::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixWallRognon::init()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR, "Fix wall/rognon requires atom_style sphere");
  dt = update->dt;
  apply_friction_fixes();
}

/* ----------------------------------------------------------------------
   the wall's own rolling and twisting terms, or else those of fix
   friction/rolling and fix friction/twisting, as for the pair's type pairs
------------------------------------------------------------------------- */

void FixWallRognon::apply_friction_fixes()
{
  // without the keyword, the critical force rule of the pair style (net without it)
  bool shift = (shifted == 1);
  if (shifted < 0) {
    const auto *pair =
        dynamic_cast<PairGranularRognon *>(force->pair_match("granular/rognon", 1, 0));
    shift = pair && pair->fncrit_shifted();
  }
  param = own;
  param.fn0_shift = shift ? 2.0 * param.fc : 0.0;
  auto rolling = modify->get_fix_by_style("^friction/rolling$");
  auto twisting = modify->get_fix_by_style("^friction/twisting$");
  const auto *fix_rolling = rolling.empty() ? nullptr
                                            : dynamic_cast<FixFrictionRolling *>(rolling.front());
  const auto *fix_twisting =
      twisting.empty() ? nullptr : dynamic_cast<FixFrictionTwisting *>(twisting.front());
  if (fix_twisting && fix_twisting->marshall && !own.twisting && !own.tangential)
    error->all(FLERR,
               "Fix wall/rognon {} takes fix friction/twisting marshall, which needs the "
               "tangential term: give the wall tangential coefficients or its own twisting",
               id);
  GranularCohesive::apply_friction_fixes(param, fix_rolling, fix_twisting);
}

/* ---------------------------------------------------------------------- */

void FixWallRognon::setup(int vflag)
{
  post_force(vflag);
}

void FixWallRognon::reset_dt()
{
  dt = update->dt;
}

double FixWallRognon::current_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

/* ----------------------------------------------------------------------
   each grain of the group against the nearer of the two planes
------------------------------------------------------------------------- */

void FixWallRognon::post_force(int /*vflag*/)
{
  const bool history_update = (update->setupflag == 0);

  // the planes move by A (1 - cos(2 pi t / period)): at rest at the start
  double wlo = lo, whi = hi, vwall = 0.0;
  if (wiggle) {
    const double omega_w = MY_2PI / period;
    const double phase = omega_w * (current_time() - wiggle_origin);
    const double shift = amplitude * (1.0 - cos(phase));
    wlo += shift;
    whi += shift;
    vwall = amplitude * omega_w * sin(phase);
  }

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double no_spin[3] = {0.0, 0.0, 0.0};
  const HistoryLayout layout{3, 6};

  force_flag = 0;
  wall_force[0] = wall_force[1] = wall_force[2] = 0.0;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double below = x[i][axis] - wlo, above = whi - x[i][axis];
    const double dist = (below < above) ? below : above;
    const double side = (below < above) ? 1.0 : -1.0;    // the normal points into the box
    const double radi = radius[i];
    double *record = history[i];

    if (dist >= radi) {
      for (int k = 0; k < HISTORY_SIZE; k++) record[k] = 0.0;
      if (param.attracts_across_gap() && (dist < radi + param.range)) {
        const double fn = side * rognon_gap_force(param.fc, param.range, radi - dist);
        f[i][axis] += fn;
        wall_force[axis] -= fn;
      }
      continue;
    }
    if (dist <= 0.0)
      error->one(FLERR, "Fix wall/rognon: atom {} has its centre at or beyond the wall at {}",
                 atom->tag[i], (side > 0.0) ? wlo : whi);

    Contact c;
    c.n[0] = c.n[1] = c.n[2] = 0.0;
    c.n[axis] = side;
    c.delta = radi - dist;
    c.reff = radi;
    c.meff = rmass[i];
    for (int d = 0; d < 3; d++) c.vr[d] = v[i][d];
    c.vr[axis] -= vwall;
    normal_force<1>(param, c);
    ContactForces out;
    contact_forces<1, 1, 1>(param, c, radi, 0.0, omega[i], no_spin, record, layout, dt,
                            history_update, out);
    for (int d = 0; d < 3; d++) {
      f[i][d] += out.force[d];
      torque[i][d] += out.torque_i[d];
      wall_force[d] -= out.force[d];
    }
  }
}

/* ----------------------------------------------------------------------
   force of the grains on the walls (x, y, z), summed over all ranks
------------------------------------------------------------------------- */

double FixWallRognon::compute_vector(int n)
{
  if (force_flag == 0) {
    MPI_Allreduce(wall_force, wall_force_all, 3, MPI_DOUBLE, MPI_SUM, world);
    force_flag = 1;
  }
  return wall_force_all[n];
}

double FixWallRognon::memory_usage()
{
  return (double) atom->nmax * HISTORY_SIZE * sizeof(double);
}

/* ----------------------------------------------------------------------
   wiggle A PERIOD (the fix command or fix_modify): the planes oscillate
   from rest at the current time; A = 0 stops them.  Returns the arguments
   used.
------------------------------------------------------------------------- */

int FixWallRognon::set_wiggle(int narg, char **arg)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "fix wall/rognon wiggle", error);
  const double a = utils::numeric(FLERR, arg[1], false, lmp);
  const double p = utils::numeric(FLERR, arg[2], false, lmp);
  if (!std::isfinite(a))
    error->all(FLERR, "Fix wall/rognon wiggle amplitude must be finite, got {}", arg[1]);
  if (!(p > 0.0) || !std::isfinite(p))
    error->all(FLERR, "Fix wall/rognon wiggle period must be > 0, got {}", arg[2]);
  amplitude = a;
  period = p;
  wiggle = (a != 0.0) ? 1 : 0;
  wiggle_origin = current_time();
  return 3;
}

/* ----------------------------------------------------------------------
   fix_modify ID wiggle A PERIOD: a new oscillation, from rest now, with the
   contact records kept (taps of one floor)
------------------------------------------------------------------------- */

int FixWallRognon::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "wiggle") == 0) return set_wiggle(narg, arg);
  return 0;
}

/* ----------------------------------------------------------------------
   global restart: the wiggle (a negative count, then time origin,
   amplitude, period); files before fix_modify wiggle hold the origin only
------------------------------------------------------------------------- */

void FixWallRognon::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double values[4] = {-3.0, wiggle_origin, amplitude, period};
    const int size = sizeof(values);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(values, sizeof(double), 4, fp);
  }
}

void FixWallRognon::restart(char *buf)
{
  const auto *values = reinterpret_cast<double *>(buf);
  if (values[0] == -3.0) {
    wiggle_origin = values[1];
    amplitude = values[2];
    period = values[3];
    wiggle = (amplitude != 0.0) ? 1 : 0;
  } else
    wiggle_origin = values[0];
}

/* ----------------------------------------------------------------------
   per-atom contact records: they move with the grains and into restarts
------------------------------------------------------------------------- */

void FixWallRognon::grow_arrays(int nmax)
{
  memory->grow(history, nmax, HISTORY_SIZE, "wall/rognon:history");
}

void FixWallRognon::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < HISTORY_SIZE; k++) history[j][k] = history[i][k];
}

void FixWallRognon::set_arrays(int i)
{
  for (int k = 0; k < HISTORY_SIZE; k++) history[i][k] = 0.0;
}

int FixWallRognon::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < HISTORY_SIZE; k++) buf[k] = history[i][k];
  return HISTORY_SIZE;
}

int FixWallRognon::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < HISTORY_SIZE; k++) history[nlocal][k] = buf[k];
  return HISTORY_SIZE;
}

int FixWallRognon::pack_restart(int i, double *buf)
{
  // the first value is the length of this fix's block, as every fix writes it
  buf[0] = HISTORY_SIZE + 1;
  for (int k = 0; k < HISTORY_SIZE; k++) buf[k + 1] = history[i][k];
  return HISTORY_SIZE + 1;
}

void FixWallRognon::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < HISTORY_SIZE; k++) history[nlocal][k] = extra[nlocal][m++];
}

int FixWallRognon::size_restart(int /*nlocal*/)
{
  return HISTORY_SIZE + 1;
}

int FixWallRognon::maxsize_restart()
{
  return HISTORY_SIZE + 1;
}
