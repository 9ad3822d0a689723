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

#include <fftw3.h>

#include <cstddef>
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
  int ngrid[3];        // density grid points per dimension (x, y, z)
  double qmax_user;    // largest |q| binned, <= 0: a quarter of the grid's Nyquist wave number
  int nbins;

  // this rank's FFT slab: z planes slab_lo .. slab_lo + slab_n - 1, all y and x,
  // rows of nxpad = 2 (nx/2 + 1) reals as FFTW's real-to-complex transform wants
  std::ptrdiff_t slab_lo, slab_n;
  std::ptrdiff_t nxpad;
  std::vector<int> slab_owner;    // rank holding each z plane
  double *slab;
  fftw_complex *spectrum;
  std::size_t spectrum_size;
  fftw_plan plan;

  // this rank's atoms spread on the grid points they reach (a Grid3d brick with ghosts)
  int brick_lo[3], brick_hi[3];
  std::vector<double> brick;
  std::vector<double> sendbuf, recvbuf;
  std::vector<int> sendcounts, recvcounts, senddispls, recvdispls;

  void setup_fft();
  void spread_on_brick();
  void add_brick_to_slabs();
  void add_plane(const double *, const double *);
  void bin_spectrum(double);
};

}    // namespace LAMMPS_NS

#endif
#endif
