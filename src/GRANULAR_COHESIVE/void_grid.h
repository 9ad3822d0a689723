/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   VoidGrid: a grid of subcells, periodic or bounded along each dimension,
   distributed over MPI ranks in bricks.  Each rank marks the subcells of its brick that intersect a
   particle core, labels the connected components of the remaining (void)
   subcells, and the ranks merge the labels across brick faces by label
   propagation: in rounds, every rank sends the labels of its face
   subcells to the ranks whose bricks touch them (its neighbors only) and
   each component takes the smallest label it sees, until no label
   changes anywhere.  Then each void that spans ranks has its size summed
   on one rank chosen by its label.  Labels are the smallest global subcell
   index of a void, so every result is the same on any number of ranks.
   A void percolates when it connects a subcell to one of its own periodic
   images (it wraps around the box): the union-find keeps, for each
   subcell, the box image of its copy relative to its root's copy, and the
   propagation carries each face subcell's image relative to its label's.
   Knows nothing of LAMMPS.
------------------------------------------------------------------------- */

#ifndef LMP_GRANULAR_COHESIVE_VOID_GRID_H
#define LMP_GRANULAR_COHESIVE_VOID_GRID_H

#include <mpi.h>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace LAMMPS_NS {
namespace GranularCohesive {

  // element of the union-find of void_grid.cpp: its parent, the box image of
  // its copy relative to the parent's copy, whether its set percolates
  struct WindingNode {
    int64_t parent;
    std::array<int32_t, 3> up;
    bool percolates;
  };

  // a rank's brick of subcells, inclusive bounds (empty where lo > hi)
  struct Brick {
    int rank;
    int lo[3], hi[3];
  };

  class VoidGrid {
   public:
    struct Summary {
      int64_t ncells;              // subcells in the grid, excluded ones not counted
      int64_t nvoid_cells;         // void subcells
      int64_t nvoids;              // distinct voids (connected components)
      int64_t nstructural;         // voids of at least `threshold` subcells
      int64_t largest;             // subcells in the largest void
      int64_t structural_cells;    // void subcells in structural voids
      int64_t npercolating;        // voids that wrap around the periodic box
    };

    // what the last label() sent and received on this rank
    struct Traffic {
      int64_t bytes_sent;
      int64_t bytes_received;
      int rounds;    // label propagation rounds
    };

    explicit VoidGrid(MPI_Comm comm) : comm_(comm), traffic_{0, 0, 0} {}

    // start an evaluation on an empty grid: n subcells per dimension; periodic:
    // whether the grid wraps around along each dimension; mine: my brick;
    // neighbors: the other ranks' bricks that touch mine or its periodic
    // images (faces, edges or corners; a rank once, an empty brick never);
    // boxlo, prd: the box.  The buffers keep their memory from one evaluation
    // to the next.
    void reset(const int n[3], const bool periodic[3], const Brick &mine,
               const std::vector<Brick> &neighbors, const double boxlo[3], const double prd[3]);

    // leave the subcells of my brick whose centre is not inside() out of the
    // analysis: neither void nor counted (outside a region)
    void exclude_outside(const std::function<bool(const double *centre)> &inside);

    // mark the subcells of my brick that a sphere of radius r at x intersects;
    // x may lie outside the box.  Along a periodic dimension my brick spans
    // entirely the sphere's periodic images are marked with it; along the
    // others they must be passed as spheres of their own (ghost atoms).
    void mark_sphere(const double *x, double r);

    // true for a periodic image (outside the box) along a periodic dimension
    // my brick spans: mark_sphere() of the original marks its subcells already
    bool folded_image(const double *x) const;

    // collective: label the voids; connectivity 6 or 26
    Summary label(int connectivity, int64_t threshold);

    // after label(): the void label of each subcell of my brick, -1 if filled,
    // x fastest, then y, then z
    const std::vector<int64_t> &labels() const { return label_; }
    const Traffic &traffic() const { return traffic_; }
    // bytes held by the buffers
    double memory_usage() const;

    int64_t local_index(int i, int j, int k) const
    {
      return (static_cast<int64_t>(k - lo_[2]) * size_[1] + (j - lo_[1])) * size_[0] + (i - lo_[0]);
    }

   private:
    MPI_Comm comm_;
    int n_[3], lo_[3], hi_[3], size_[3];
    double boxlo_[3], h_[3], hinv_[3];
    bool periodic_[3];
    bool folds_[3];    // periodic, and my brick holds every subcell along it
    enum : unsigned char { FILLED = 1, EXCLUDED = 2 };
    std::vector<unsigned char> filled_;    // FILLED and EXCLUDED bits, 0 = void
    int64_t nexcluded_ = 0;
    // mark_sphere's per-dimension tables: squared distances, brick indices
    std::vector<double> gapsq_[3];
    std::vector<int> offset_[3];
    // label()'s per-subcell work arrays
    std::vector<WindingNode> cell_nodes_;
    std::vector<int64_t> root_label_, component_size_;
    std::vector<std::array<int32_t, 3>> label_winding_;
    std::vector<int64_t> label_;
    // the merge: neighbor bricks; the ghost layer around my brick: label of
    // each ghost subcell and the image of its label's copy next to mine
    std::vector<Brick> neighbors_;
    std::vector<int64_t> ghost_label_, ghost_image_;
    Traffic traffic_;

    int64_t global_index(int i, int j, int k) const
    {
      return (static_cast<int64_t>(k) * n_[1] + j) * n_[0] + i;
    }
    bool mine(int i, int j, int k) const
    {
      return i >= lo_[0] && i <= hi_[0] && j >= lo_[1] && j <= hi_[1] && k >= lo_[2] && k <= hi_[2];
    }
  };

}    // namespace GranularCohesive
}    // namespace LAMMPS_NS

#endif
