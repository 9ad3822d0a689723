/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE: compute structure/factor against the direct sum
   |sum_j exp(i q.x_j)|^2 / N on the same shells.  Runs on 1, 2, 4, 8 ranks.
------------------------------------------------------------------------- */

#include "lammps_test_util.h"

#include "atom.h"
#include "compute.h"
#include "domain.h"
#include "modify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

using GcTest::Lammps;

namespace {

const double TWO_PI = 6.283185307179586476925286766559;

struct Shells {
  std::vector<double> q, s, count;
};

Shells fft_shells(Lammps &lmp, const char *id)
{
  auto *compute = lmp->modify->get_compute_by_id(id);
  compute->compute_array();
  Shells out;
  for (int b = 0; b < compute->size_array_rows; b++) {
    out.q.push_back(compute->array[b][0]);
    out.s.push_back(compute->array[b][1]);
    out.count.push_back(compute->array[b][2]);
  }
  return out;
}

// every reciprocal lattice vector of the shells, summed over the atoms
Shells direct_shells(const std::vector<double> &x, const double *prd, int nbins)
{
  const double lmax = std::max(prd[0], std::max(prd[1], prd[2]));
  const double dq = TWO_PI / lmax;
  const int mmax = static_cast<int>((nbins + 1) * dq / (TWO_PI / lmax)) + 1;
  const std::size_t natoms = x.size() / 3;
  Shells out;
  out.q.assign(nbins, 0.0);
  out.s.assign(nbins, 0.0);
  out.count.assign(nbins, 0.0);
  for (int mx = -mmax; mx <= mmax; mx++)
    for (int my = -mmax; my <= mmax; my++)
      for (int mz = -mmax; mz <= mmax; mz++) {
        const double qv[3] = {TWO_PI * mx / prd[0], TWO_PI * my / prd[1], TWO_PI * mz / prd[2]};
        const double q = std::sqrt(qv[0] * qv[0] + qv[1] * qv[1] + qv[2] * qv[2]);
        const int bin = static_cast<int>(std::lround(q / dq)) - 1;
        if (bin < 0 || bin >= nbins) continue;
        std::complex<double> rho = 0.0;
        for (std::size_t j = 0; j < natoms; j++)
          rho += std::polar(1.0, qv[0] * x[3 * j] + qv[1] * x[3 * j + 1] + qv[2] * x[3 * j + 2]);
        out.q[bin] += q;
        out.s[bin] += std::norm(rho) / natoms;
        out.count[bin] += 1.0;
      }
  for (int b = 0; b < nbins; b++)
    if (out.count[b] > 0) {
      out.q[b] /= out.count[b];
      out.s[b] /= out.count[b];
    }
  return out;
}

// the shells of compute "sq" of a LAMMPS set up by `input`, and the direct sum
struct Comparison {
  Shells fft, direct;
};
Comparison against_direct_sum(Lammps &lmp, const std::string &input)
{
  lmp.commands(input + "\nrun 0 post no");
  Comparison c;
  c.fft = fft_shells(lmp, "sq");
  c.direct = direct_shells(lmp.gather("x"), lmp->domain->prd, c.fft.q.size());
  return c;
}

std::string box(double lx, double ly, double lz)
{
  return fmt::format("units lj\natom_style sphere\natom_modify map array\n"
                     "region box block 0 {} 0 {} 0 {}\ncreate_box 1 box\n",
                     lx, ly, lz);
}

std::string box(double L)
{
  return box(L, L, L);
}

double largest_relative_difference(const Shells &fft, const Shells &direct)
{
  double worst = 0.0;
  for (std::size_t b = 0; b < fft.q.size(); b++)
    worst = std::max(worst, std::fabs(fft.s[b] / direct.s[b] - 1.0));
  return worst;
}

}    // namespace

TEST(StructureFactor, LatticeHasBraggPeaksAtTheRightWaveNumber)
{
  Lammps lmp;
  const auto [fft, direct] = against_direct_sum(lmp,
                                                box(8) +
                                                    "lattice sc 1.0\ncreate_atoms 1 box\n"
                                                    "compute sq all structure/factor grid 64");
  ASSERT_EQ(fft.q.size(), 8u);    // shells of 2 pi / 8 up to a quarter of the Nyquist of 64
  double worst = 0.0;
  for (std::size_t b = 0; b < fft.q.size(); b++) {
    worst = std::max(worst, std::fabs(fft.s[b] - direct.s[b]) / std::max(1.0, direct.s[b]));
    EXPECT_DOUBLE_EQ(fft.count[b], direct.count[b]);
    EXPECT_NEAR(fft.q[b], direct.q[b], 1e-12);
    EXPECT_NEAR(fft.s[b], direct.s[b], 0.005 * std::max(1.0, direct.s[b])) << "shell " << b;
  }
  if (GcTest::comm_rank() == 0)
    fmt::print(
        "lattice: FFT against direct sum, largest difference {:.3g} (relative to max(1, S))\n",
        worst);
  // the first Bragg peak, q = 2 pi: 6 of the vectors of shell 8 carry S = N
  EXPECT_NEAR(direct.s[7], 512.0 * 6.0 / direct.count[7], 1e-9);
  EXPECT_NEAR(fft.q[7], TWO_PI, 0.05);
  EXPECT_LT(fft.s[3], 1e-6);
}

TEST(StructureFactor, IdealGasMatchesTheDirectSum)
{
  Lammps lmp;
  const auto [fft, direct] = against_direct_sum(lmp,
                                                box(12) +
                                                    "create_atoms 1 random 3000 41 NULL\n"
                                                    "compute sq all structure/factor grid 64");
  double mean = 0.0, worst = 0.0;
  for (std::size_t b = 0; b < fft.q.size(); b++) {
    EXPECT_NEAR(fft.s[b], direct.s[b], 0.02 * direct.s[b]) << "shell " << b;
    worst = std::max(worst, std::fabs(fft.s[b] / direct.s[b] - 1.0));
    mean += fft.s[b] / fft.q.size();
  }
  if (GcTest::comm_rank() == 0)
    fmt::print("ideal gas: FFT against direct sum, largest relative difference {:.3g} over {} "
               "shells, mean S {:.4f}\n",
               worst, fft.q.size(), mean);
  EXPECT_NEAR(mean, 1.0, 0.1);
}

// a 12 x 8 x 6 box: 48 x 32 x 24 grid points, the shells of 2 pi / 12
TEST(StructureFactor, NonCubicBoxMatchesTheDirectSum)
{
  Lammps lmp;
  const auto [fft, direct] = against_direct_sum(lmp,
                                                box(12, 8, 6) +
                                                    "create_atoms 1 random 1500 5 NULL\n"
                                                    "compute sq all structure/factor grid 48");
  ASSERT_EQ(fft.q.size(), 6u);    // pi 48 / 12 / 4 = pi over 2 pi / 12
  for (std::size_t b = 0; b < fft.q.size(); b++) {
    EXPECT_DOUBLE_EQ(fft.count[b], direct.count[b]) << "shell " << b;
    EXPECT_NEAR(fft.q[b], direct.q[b], 1e-12);
    EXPECT_NEAR(fft.s[b], direct.s[b], 0.02 * direct.s[b]) << "shell " << b;
  }
  if (GcTest::comm_rank() == 0)
    fmt::print("non-cubic box: largest relative difference {:.3g}\n",
               largest_relative_difference(fft, direct));
}

// between reneighborings atoms leave their subdomain (here by up to 2.5, far
// beyond a skin) and the box changes: the bricks follow them
TEST(StructureFactor, AtomsOutsideTheirSubdomainAndAChangedBox)
{
  Lammps lmp;
  lmp.commands(box(10) +
               "create_atoms 1 random 1000 17 NULL\n"
               "compute sq all structure/factor grid 32\nrun 0 post no");
  auto before = fft_shells(lmp, "sq");
  double **x = lmp->atom->x;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    for (int d = 0; d < 3; d++) x[i][d] += 2.5 * std::sin(1.7 * lmp->atom->tag[i] + d);
  auto moved = fft_shells(lmp, "sq");
  auto direct = direct_shells(lmp.gather("x"), lmp->domain->prd, moved.q.size());
  EXPECT_LT(largest_relative_difference(moved, direct), 0.02);
  EXPECT_GT(largest_relative_difference(moved, before), 0.02);    // the move changed S(q)

  lmp.commands("change_box all x final 0 9 y final 0 9 z final 0 9 remap units box");
  auto shrunk = fft_shells(lmp, "sq");
  direct = direct_shells(lmp.gather("x"), lmp->domain->prd, shrunk.q.size());
  EXPECT_LT(largest_relative_difference(shrunk, direct), 0.02);
}

TEST(StructureFactor, EmptyGroupGivesEmptyShells)
{
  Lammps lmp;
  lmp.commands(box(6) +
               "create_atoms 1 random 100 3 NULL\ngroup none empty\n"
               "compute sq none structure/factor grid 16\nrun 0 post no");
  auto fft = fft_shells(lmp, "sq");
  for (std::size_t b = 0; b < fft.q.size(); b++) {
    EXPECT_EQ(fft.s[b], 0.0);
    EXPECT_EQ(fft.count[b], 0.0);
  }
}

// memory per rank falls with the rank count (the grid is distributed);
// ghost planes and message buffers add to 1/P of the one-rank memory
TEST(StructureFactor, MemoryPerRankShrinksWithRanks)
{
  auto largest_memory = [](MPI_Comm comm) {
    Lammps lmp(comm);
    lmp.commands(box(16) +
                 "create_atoms 1 random 4000 9 NULL\n"
                 "compute sq all structure/factor grid 64\nrun 0 post no");
    auto *compute = lmp->modify->get_compute_by_id("sq");
    compute->compute_array();
    double mine = compute->memory_usage(), largest = 0.0;
    MPI_Allreduce(&mine, &largest, 1, MPI_DOUBLE, MPI_MAX, comm);
    return largest;
  };
  const double serial = largest_memory(GcTest::one_rank());
  const double parallel = largest_memory(MPI_COMM_WORLD);
  const int nprocs = GcTest::comm_size();
  EXPECT_GT(serial, 3.0 * 8 * 64 * 64 * 64);    // brick, slab and its spectrum
  EXPECT_LE(parallel, serial * (1.0 / nprocs + 0.3));
  if (GcTest::comm_rank() == 0)
    fmt::print("memory per rank: {:.2f} MiB on 1 rank, {:.2f} MiB on {} ranks\n",
               serial / 1048576.0, parallel / 1048576.0, nprocs);
}

TEST(StructureFactor, SameOnEveryRankCount)
{
  std::vector<double> serial;
  {
    Lammps one(GcTest::one_rank());
    one.commands(box(10) +
                 "create_atoms 1 random 2000 7 NULL\n"
                 "compute sq all structure/factor grid 32\nrun 0 post no");
    serial = fft_shells(one, "sq").s;
  }
  Lammps lmp;
  lmp.commands(box(10) +
               "create_atoms 1 random 2000 7 NULL\n"
               "compute sq all structure/factor grid 32\nrun 0 post no");
  auto all = fft_shells(lmp, "sq").s;
  ASSERT_EQ(serial.size(), all.size());
  for (std::size_t b = 0; b < all.size(); b++) EXPECT_NEAR(all[b], serial[b], 1e-10 * serial[b]);
}

TEST(StructureFactor, BadInputIsNamed)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"compute sq all structure/factor grid 7", "grid must be even"},
      {"compute sq all structure/factor grid 2", "grid must be even"},
      {"compute sq all structure/factor qmax -1", "qmax must be > 0"},
      {"compute sq all structure/factor grid 8 qmax 5", "qmax 5 exceeds the grid's Nyquist"},
      {"compute sq all structure/factor wavy 3", "wavy"},
      {"compute sq all structure/factor grid", "grid"},
  };
  for (const auto &[command, expected] : cases) {
    Lammps lmp;
    lmp.commands(box(6));
    const std::string message = lmp.error_of(command);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "command: " << command << "\nmessage: " << message;
  }
}
