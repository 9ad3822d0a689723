/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(structure/factor,ComputeStructureFactor);
// clang-format on
#else

#ifndef LMP_COMPUTE_STRUCTURE_FACTOR_H
#define LMP_COMPUTE_STRUCTURE_FACTOR_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeStructureFactor : public Compute {
 public:
  ComputeStructureFactor(class LAMMPS *, int, char **);
  ~ComputeStructureFactor() override;
  void init() override;
  void compute_array() override;
  double memory_usage() override;

 private:
  int ngrid;           // density grid points per dimension
  double qmax_user;    // largest |q| binned, <= 0: half the grid's Nyquist wave number
  int nbins;
  std::vector<double> density;    // ngrid^3, x slowest, z fastest

  void spread(std::vector<double> &);
  void transform_and_bin(double);
};

}    // namespace LAMMPS_NS

#endif
#endif
