/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(voids/subcell,ComputeVoidsSubcell);
// clang-format on
#else

#ifndef LMP_COMPUTE_VOIDS_SUBCELL_H
#define LMP_COMPUTE_VOIDS_SUBCELL_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeVoidsSubcell : public Compute {
 public:
  ComputeVoidsSubcell(class LAMMPS *, int, char **);
  ~ComputeVoidsSubcell() override;
  void init() override;
  void compute_vector() override;

 private:
  double subcell;      // requested subcell side
  int threshold;       // subcells of a structural void
  int connectivity;    // 6 or 26
  double reach;        // ghost cutoff needed to see every core touching my subcells
};

}    // namespace LAMMPS_NS

#endif
#endif
