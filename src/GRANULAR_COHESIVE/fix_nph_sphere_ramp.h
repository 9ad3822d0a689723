/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(nph/sphere/ramp,FixNPHSphereRamp);
// clang-format on
#else

#ifndef LMP_FIX_NPH_SPHERE_RAMP_H
#define LMP_FIX_NPH_SPHERE_RAMP_H

#include "fix_nph_sphere.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// the ramp on top of a Nose-Hoover barostat for spheres: FixNPHSphere, or
// FixNPHSphereOMP for fix nph/sphere/ramp/omp (fix_nph_sphere_ramp_impl.h)
template <class Barostat> class FixNPHSphereRampT : public Barostat {
 public:
  FixNPHSphereRampT(class LAMMPS *, int, char **);
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  double compute_vector(int) override;
  void restart(char *) override;

 protected:
  // the arguments of fix nph/sphere, with the ramp keywords taken out
  struct RampArgs {
    RampArgs(class LAMMPS *, int, char **);
    std::vector<char *> rest;
    double tau_ramp;
    double origin;            // simulation time the ramp starts, NaN: when the fix is defined
    std::string target;       // internal variable that reports the target pressure, or empty
    double pdamp_unloaded;    // barostat damping time of unloaded grains, NaN: Pdamp throughout
  };
  FixNPHSphereRampT(class LAMMPS *, RampArgs &&);

  double tau_ramp;                       // duration of the ramp
  double ramp_origin;                    // simulation time at which the ramp starts
  double ramp_start[6], ramp_stop[6];    // P_start, P_stop of each component
  int base_size_vector;                  // length of the fix nph/sphere vector
  std::string target_name;               // internal variable set to the target, or empty
  int target_var;                        // its index in Variable
  double pdamp_unloaded;                 // keyword pdamp_unloaded, NaN when not given
  double load_carried;    // largest fraction of the final pressure the grains carried so far

  void find_target_variable();
  void report_target();
  double final_pressure() const;
  void follow_load();
  void set_barostat_masses(bool keep_momentum);
  void set_ramp_target();
  // restart layout marker (the first layout had the ramp time, always > 0, there)
  static constexpr double RESTART_LAYOUT_LOAD = -2.0;
  int size_restart_global() override;
  int pack_restart_data(double *) override;
};

class FixNPHSphereRamp : public FixNPHSphereRampT<FixNPHSphere> {
 public:
  using FixNPHSphereRampT<FixNPHSphere>::FixNPHSphereRampT;
};

}    // namespace LAMMPS_NS

#endif
#endif
