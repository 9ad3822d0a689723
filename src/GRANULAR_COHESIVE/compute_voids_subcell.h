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
#include "void_grid.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeVoidsSubcell : public Compute {
 public:
  ComputeVoidsSubcell(class LAMMPS *, int, char **);
  ~ComputeVoidsSubcell() override;
  void init() override;
  void compute_vector() override;
  void compute_pergrid() override;

  int get_grid_by_name(const std::string &, int &) override;
  void *get_grid_by_index(int) override;
  int get_griddata_by_name(int, const std::string &, int &) override;
  void *get_griddata_by_index(int) override;
  double memory_usage() override;

  // what the last evaluation's merge across ranks sent and received here
  const GranularCohesive::VoidGrid::Traffic &merge_traffic() const { return void_grid->traffic(); }

 private:
  double subcell;          // requested subcell side
  int threshold;           // subcells of a structural void
  int connectivity;        // 6 or 26
  std::string idregion;    // only subcells whose centre is in it, "" = all

  // the grid of the per-subcell void labels, set up for the box at the start
  // of a run (dump grid needs one grid size for the whole run)
  class Grid3d *grid3d;
  int ngrid[3];
  int lo_in[3], hi_in[3], lo_out[3], hi_out[3];
  double ***label3d;
  bigint labels_step;    // step of the labels in label3d, -1 if none

  // marks and labels the subcells; keeps its buffers between evaluations
  GranularCohesive::VoidGrid *void_grid;

  void subcell_counts(int *) const;
  GranularCohesive::Brick bricks(const int *, std::vector<GranularCohesive::Brick> &) const;
  void setup_label_grid();
  void delete_label_grid();
};

}    // namespace LAMMPS_NS

#endif
#endif
