/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   The members of FixNPHSphereRampT, for fix nph/sphere/ramp and
   fix nph/sphere/ramp/omp.

   fix nph/sphere/ramp: fix nph/sphere whose target stress follows
     P(t) = P_start + (P_stop - P_start) min(1, (t - t0) / tau_ramp)
   in simulation time t, independent of how the work is split into runs, of
   timestep changes and of restarts; held at P_stop after the ramp.
   With keyword pdamp_unloaded the barostat mass follows the load: light
   while the grains carry no pressure, that of Pdamp once they carry P_stop.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_NPH_SPHERE_RAMP_IMPL_H
#define LMP_FIX_NPH_SPHERE_RAMP_IMPL_H

#include "fix_nph_sphere_ramp.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "simulation_time.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace LAMMPS_NS {

/* ----------------------------------------------------------------------
   fix ID all nph/sphere/ramp <fix nph/sphere arguments> ramp TAU [origin T0]
     [target NAME] [pdamp_unloaded TAU_U]
------------------------------------------------------------------------- */

template <class Barostat>
FixNPHSphereRampT<Barostat>::RampArgs::RampArgs(LAMMPS *lmp, int narg, char **arg) :
    tau_ramp(-1.0), origin(std::numeric_limits<double>::quiet_NaN()),
    pdamp_unloaded(std::numeric_limits<double>::quiet_NaN())
{
  bool have_ramp = false;
  for (int iarg = 0; iarg < narg; iarg++) {
    if (iarg >= 3 && strcmp(arg[iarg], "ramp") == 0) {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix nph/sphere/ramp ramp", lmp->error);
      tau_ramp = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(tau_ramp > 0.0) || !std::isfinite(tau_ramp))
        lmp->error->all(FLERR, "Fix nph/sphere/ramp ramp time must be > 0, got {}", arg[iarg + 1]);
      have_ramp = true;
      iarg++;
    } else if (iarg >= 3 && strcmp(arg[iarg], "origin") == 0) {
      if (iarg + 1 >= narg)
        utils::missing_cmd_args(FLERR, "fix nph/sphere/ramp origin", lmp->error);
      origin = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg++;
    } else if (iarg >= 3 && strcmp(arg[iarg], "target") == 0) {
      if (iarg + 1 >= narg)
        utils::missing_cmd_args(FLERR, "fix nph/sphere/ramp target", lmp->error);
      target = arg[iarg + 1];
      if (!utils::is_id(target))
        lmp->error->all(FLERR, "Fix nph/sphere/ramp target must be a variable name, got {}",
                        target);
      iarg++;
    } else if (iarg >= 3 && strcmp(arg[iarg], "pdamp_unloaded") == 0) {
      if (iarg + 1 >= narg)
        utils::missing_cmd_args(FLERR, "fix nph/sphere/ramp pdamp_unloaded", lmp->error);
      pdamp_unloaded = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(pdamp_unloaded > 0.0) || !std::isfinite(pdamp_unloaded))
        lmp->error->all(FLERR, "Fix nph/sphere/ramp pdamp_unloaded must be > 0, got {}",
                        arg[iarg + 1]);
      iarg++;
    } else
      rest.push_back(arg[iarg]);
  }
  if (!have_ramp) lmp->error->all(FLERR, "Fix nph/sphere/ramp requires keyword ramp TAU_RAMP");
}

template <class Barostat>
FixNPHSphereRampT<Barostat>::FixNPHSphereRampT(LAMMPS *lmp, int narg, char **arg) :
    FixNPHSphereRampT(lmp, RampArgs(lmp, narg, arg))
{
}

template <class Barostat>
FixNPHSphereRampT<Barostat>::FixNPHSphereRampT(LAMMPS *lmp, RampArgs &&ramp) :
    Barostat(lmp, static_cast<int>(ramp.rest.size()), ramp.rest.data()), tau_ramp(ramp.tau_ramp),
    target_name(ramp.target), target_var(-1), pdamp_unloaded(ramp.pdamp_unloaded), load_carried(0.0)
{
  if (this->igroup != 0) this->error->all(FLERR, "Fix nph/sphere/ramp must use group all");

  ramp_origin = std::isnan(ramp.origin) ? GranularCohesive::simulation_time(this->update)
                                        : ramp.origin;
  for (int i = 0; i < 6; i++) {
    ramp_start[i] = this->p_start[i];
    ramp_stop[i] = this->p_stop[i];
  }

  if (!std::isnan(pdamp_unloaded)) {
    if (!(final_pressure() > 0.0))
      this->error->all(FLERR, "Fix nph/sphere/ramp pdamp_unloaded needs a positive final pressure");
    for (int i = 0; i < 6; i++)
      if (this->p_flag[i] && pdamp_unloaded > 1.0 / this->p_freq[i])
        this->error->all(FLERR, "Fix nph/sphere/ramp pdamp_unloaded {} exceeds Pdamp {}",
                         pdamp_unloaded, 1.0 / this->p_freq[i]);
  }

  // two more vector elements: the hydrostatic target pressure and the load carried
  base_size_vector = this->size_vector;
  this->size_vector += 2;
  find_target_variable();
}

/* ---------------------------------------------------------------------- */

template <class Barostat> void FixNPHSphereRampT<Barostat>::init()
{
  Barostat::init();
  // looked up every run: variables may be deleted and defined again between runs
  find_target_variable();
  if (this->comm->me == 0) {
    utils::logmesg(this->lmp, "Fix {} (nph/sphere/ramp): target pressure is f_{}[{}]{}\n", this->id,
                   this->id, base_size_vector + 1,
                   target_name.empty() ? "" : " and v_" + target_name);
    if (!std::isnan(pdamp_unloaded))
      utils::logmesg(this->lmp,
                     "Fix {} (nph/sphere/ramp): barostat damping time {} without load, {} once "
                     "the grains carry the final pressure; load carried is f_{}[{}]\n",
                     this->id, pdamp_unloaded, 1.0 / this->p_freq_max, this->id,
                     base_size_vector + 2);
  }
}

/* ----------------------------------------------------------------------
   the internal variable of keyword target, created when it does not exist
   (already by the constructor, so that a thermo_style after it finds it)
------------------------------------------------------------------------- */

template <class Barostat> void FixNPHSphereRampT<Barostat>::find_target_variable()
{
  if (target_name.empty()) return;
  auto *variable = this->input->variable;
  target_var = variable->find(target_name.c_str());
  if (target_var < 0) {
    // the variable command's own path: Variable::internal_create is newer than LAMMPS 2025
    variable->set(target_name + " internal 0.0");
    target_var = variable->find(target_name.c_str());
  }
  if (!variable->internalstyle(target_var))
    this->error->all(FLERR,
                     "Fix nph/sphere/ramp target variable {} exists and is not internal-style",
                     target_name);
}

/* ----------------------------------------------------------------------
   the target pressure of this step (fix nh's p_hydro) into the variable
------------------------------------------------------------------------- */

template <class Barostat> void FixNPHSphereRampT<Barostat>::report_target()
{
  if (target_var >= 0) this->input->variable->internal_set(target_var, this->p_hydro);
}

/* ----------------------------------------------------------------------
   fix nh interpolates between p_start and p_stop over one run: setting
   both to the ramp value makes its target the ramp value at this step
------------------------------------------------------------------------- */

template <class Barostat> void FixNPHSphereRampT<Barostat>::set_ramp_target()
{
  const double progress = std::min(
      1.0,
      std::max(0.0, (GranularCohesive::simulation_time(this->update) - ramp_origin) / tau_ramp));
  for (int i = 0; i < 6; i++)
    this->p_start[i] = this->p_stop[i] = ramp_start[i] + progress * (ramp_stop[i] - ramp_start[i]);
}

/* ----------------------------------------------------------------------
   the sum of P_stop over the barostatted diagonal components
------------------------------------------------------------------------- */

template <class Barostat> double FixNPHSphereRampT<Barostat>::final_pressure() const
{
  double sum = 0.0;
  for (int i = 0; i < 3; i++)
    if (this->p_flag[i]) sum += ramp_stop[i];
  return sum;
}

/* ----------------------------------------------------------------------
   the load: the largest fraction of the final hydrostatic pressure that the
   measured pressure (fix nh's p_current, of the last step) has reached
------------------------------------------------------------------------- */

template <class Barostat> void FixNPHSphereRampT<Barostat>::follow_load()
{
  const double final_sum = final_pressure();
  if (!(final_sum > 0.0)) return;
  double carried = 0.0;
  for (int i = 0; i < 3; i++)
    if (this->p_flag[i]) carried += this->p_current[i];
  load_carried = std::max(load_carried, std::min(1.0, carried / final_sum));
}

/* ----------------------------------------------------------------------
   pdamp_unloaded: the barostat's damping time goes linearly with the load
   from TAU_U to Pdamp, its mass W = (N+1) kT tau^2 as in fix nh.  Only ever
   heavier: a packing that carried its load stays on the stable mass.  The
   barostat momentum W d(omega)/dt is kept across a change of mass.
------------------------------------------------------------------------- */

template <class Barostat> void FixNPHSphereRampT<Barostat>::set_barostat_masses(bool keep_momentum)
{
  if (std::isnan(pdamp_unloaded)) return;
  const double nkt = (this->atom->natoms + 1) * this->force->boltz * this->t_target;
  for (int i = 0; i < 6; i++)
    if (this->p_flag[i]) {
      const double pdamp = pdamp_unloaded + load_carried * (1.0 / this->p_freq[i] - pdamp_unloaded);
      const double mass = nkt * pdamp * pdamp;
      if (keep_momentum) this->omega_dot[i] *= this->omega_mass[i] / mass;
      this->omega_mass[i] = mass;
    }
}

template <class Barostat> void FixNPHSphereRampT<Barostat>::setup(int vflag)
{
  set_ramp_target();
  Barostat::setup(vflag);        // sets the masses of Pdamp
  set_barostat_masses(false);    // back to those of the load carried
  report_target();
}

template <class Barostat> void FixNPHSphereRampT<Barostat>::initial_integrate(int vflag)
{
  set_ramp_target();
  follow_load();
  set_barostat_masses(true);
  Barostat::initial_integrate(vflag);
  report_target();
}

/* ----------------------------------------------------------------------
   the vector of fix nph/sphere, then the hydrostatic target pressure and
   the load carried
------------------------------------------------------------------------- */

template <class Barostat> double FixNPHSphereRampT<Barostat>::compute_vector(int n)
{
  if (n < base_size_vector) return Barostat::compute_vector(n);
  if (n == base_size_vector) return this->p_hydro;
  return load_carried;
}

/* ----------------------------------------------------------------------
   restart: the state of fix nph/sphere, then the ramp origin, the layout
   (negative: the first layout had the ramp time, always > 0, here), the ramp
   time and the load carried.  Files of the first layout end at the ramp time.
------------------------------------------------------------------------- */

template <class Barostat> int FixNPHSphereRampT<Barostat>::size_restart_global()
{
  return Barostat::size_restart_global() + 4;
}

template <class Barostat> int FixNPHSphereRampT<Barostat>::pack_restart_data(double *list)
{
  int n = Barostat::pack_restart_data(list);
  list[n++] = ramp_origin;
  list[n++] = RESTART_LAYOUT_LOAD;
  list[n++] = tau_ramp;
  list[n++] = load_carried;
  return n;
}

template <class Barostat> void FixNPHSphereRampT<Barostat>::restart(char *buf)
{
  Barostat::restart(buf);
  const auto *list = reinterpret_cast<const double *>(buf);
  int n = Barostat::size_restart_global();
  ramp_origin = list[n++];
  const bool has_load = list[n] == RESTART_LAYOUT_LOAD;
  if (has_load) n++;
  const double tau_file = list[n++];
  // a file without it: the load is found again from the pressure of the first step
  load_carried = has_load ? list[n] : 0.0;
  if (tau_file != tau_ramp)
    this->error->warning(
        FLERR,
        "Fix nph/sphere/ramp: ramp time {} differs from {} in the restart file; the "
        "ramp continues from time {} with the new ramp time",
        tau_ramp, tau_file, ramp_origin);
}

}    // namespace LAMMPS_NS

#endif
