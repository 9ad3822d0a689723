/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE: compute voids/subcell against constructed cases and an
   all-subcells, all-particles reference.  Runs on all ranks (1, 2, 4, 8, 16).
------------------------------------------------------------------------- */

#include "lammps_test_util.h"

#include "comm.h"
#include "compute.h"
#include "compute_voids_subcell.h"
#include "domain.h"
#include "grid3d.h"
#include "modify.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using GcTest::Lammps;

namespace {

enum { FV, NVC, NC, NDV, NSTRUCT, LARGEST, STRUCT_FRACTION, NPERCOLATING };

std::vector<double> voids_vector(Lammps &lmp, const char *id)
{
  auto *compute = lmp->modify->get_compute_by_id(id);
  compute->compute_vector();
  return {compute->vector, compute->vector + compute->size_vector};
}

// a periodic box of side L with no atoms yet
std::string empty_box(double lx, double ly, double lz)
{
  return fmt::format("units lj\natom_style sphere\natom_modify map array\nboundary p p p\n"
                     "region box block 0 {} 0 {} 0 {}\ncreate_box 1 box\n",
                     lx, ly, lz);
}

// side of a cube holding n grains (half of diameter 1.0, half of 1.4) at
// packing fraction phi, and the commands that place them at random
double bidisperse_side(int n, double phi)
{
  return std::cbrt(n * 39.0 * 3.14159265358979 / (125.0 * phi));
}
std::string bidisperse_grains(int n, int seed_small, int seed_big)
{
  return fmt::format("create_atoms 1 random {} {} NULL\nset group all diameter 1.0\n"
                     "group small type 1\ncreate_atoms 1 random {} {} NULL\n"
                     "group big subtract all small\nset group big diameter 1.4\n",
                     n / 2, seed_small, n - n / 2, seed_big);
}

// grains of radius r at the centres of all unit subcells of an L^3 box,
// except those listed; returns the create_atoms commands
std::string filled_but(int L, double r, const std::vector<std::array<int, 3>> &holes)
{
  std::string commands;
  for (int k = 0; k < L; k++)
    for (int j = 0; j < L; j++)
      for (int i = 0; i < L; i++) {
        if (std::find(holes.begin(), holes.end(), std::array<int, 3>{i, j, k}) != holes.end())
          continue;
        commands += fmt::format("create_atoms 1 single {} {} {}\n", i + 0.5, j + 0.5, k + 0.5);
      }
  return commands + fmt::format("set group all diameter {}\n", 2 * r);
}

// the vector of "compute v all voids/subcell KEYWORDS" for an 8^3 box full of
// small cores, one per unit subcell, with the listed subcells left empty
std::vector<double> lattice_voids(const std::vector<std::array<int, 3>> &holes,
                                  const std::string &keywords = "")
{
  Lammps lmp;
  lmp.commands(empty_box(8, 8, 8) + filled_but(8, 0.2, holes) + "compute v all voids/subcell " +
               keywords + "\nrun 0 post no");
  return voids_vector(lmp, "v");
}

/* ----------------------------------------------------------------------
   reference: every subcell against every particle image, then a flood fill
   in unwrapped coordinates: a void percolates when the fill reaches one of
   its subcells again at another position (a periodic image)
------------------------------------------------------------------------- */

struct Reference {
  long ncells = 0;
  long nvoid_cells = 0;
  std::vector<long> sizes;    // sorted, largest first
  long percolating = 0;
};

// periodic: per dimension; only subcells with centre z in [zmin, zmax] count
Reference reference_voids(const std::vector<double> &x, const std::vector<double> &radius,
                          const double *boxlo, const double *prd, double size, int connectivity,
                          const int *periodic = nullptr, double zmin = -1e300, double zmax = 1e300)
{
  const int all_periodic[3] = {1, 1, 1};
  if (!periodic) periodic = all_periodic;
  int n[3];
  double h[3];
  for (int d = 0; d < 3; d++) {
    n[d] = std::max(1, static_cast<int>(std::floor(prd[d] / size)));
    h[d] = prd[d] / n[d];
  }
  const long ncells = static_cast<long>(n[0]) * n[1] * n[2];
  std::vector<char> filled(ncells, 0);
  for (long c = 0; c < ncells; c++) {
    const int ijk[3] = {static_cast<int>(c % n[0]), static_cast<int>((c / n[0]) % n[1]),
                        static_cast<int>(c / (static_cast<long>(n[0]) * n[1]))};
    const double zc = boxlo[2] + (ijk[2] + 0.5) * h[2];
    if ((zc < zmin) || (zc > zmax)) {
      filled[c] = 2;    // outside the region: neither void nor counted
      continue;
    }
    for (std::size_t p = 0; p < radius.size() && !filled[c]; p++) {
      // nearest periodic image: distance from the centre to the subcell
      double dsq = 0.0;
      for (int d = 0; d < 3; d++) {
        const double lo = boxlo[d] + ijk[d] * h[d], hi = lo + h[d];
        double best = 1e300;
        for (int image = -periodic[d]; image <= periodic[d]; image++) {
          const double xc = x[3 * p + d] + image * prd[d];
          const double g = (xc < lo) ? lo - xc : (xc > hi ? xc - hi : 0.0);
          best = std::min(best, g);
        }
        dsq += best * best;
      }
      if (dsq < radius[p] * radius[p]) filled[c] = 1;
    }
  }
  Reference ref;
  ref.ncells =
      std::count(filled.begin(), filled.end(), 0) + std::count(filled.begin(), filled.end(), 1);
  std::vector<char> seen(ncells, 0);
  std::vector<std::array<long, 3>> unwrapped(ncells);
  for (long c = 0; c < ncells; c++) {
    if (filled[c]) continue;
    ref.nvoid_cells++;
    if (seen[c]) continue;
    long count = 0;
    bool percolates = false;
    std::vector<long> stack = {c};
    seen[c] = 1;
    unwrapped[c] = {c % n[0], (c / n[0]) % n[1], c / (static_cast<long>(n[0]) * n[1])};
    while (!stack.empty()) {
      const long a = stack.back();
      stack.pop_back();
      count++;
      const auto u = unwrapped[a];
      for (int dk = -1; dk <= 1; dk++)
        for (int dj = -1; dj <= 1; dj++)
          for (int di = -1; di <= 1; di++) {
            const int nz = (di != 0) + (dj != 0) + (dk != 0);
            if (nz == 0 || (connectivity == 6 && nz > 1)) continue;
            const std::array<long, 3> ub = {u[0] + di, u[1] + dj, u[2] + dk};
            bool outside = false;
            for (int d = 0; d < 3; d++)
              outside = outside || (!periodic[d] && (ub[d] < 0 || ub[d] >= n[d]));
            if (outside) continue;
            auto wrap = [&](int d) {
              return ((ub[d] % n[d]) + n[d]) % n[d];
            };
            const long b = (wrap(2) * n[1] + wrap(1)) * n[0] + wrap(0);
            if (filled[b]) continue;
            if (!seen[b]) {
              seen[b] = 1;
              unwrapped[b] = ub;
              stack.push_back(b);
            } else if (unwrapped[b] != ub) {
              percolates = true;
            }
          }
    }
    ref.sizes.push_back(count);
    ref.percolating += percolates;
  }
  std::sort(ref.sizes.rbegin(), ref.sizes.rend());
  return ref;
}

}    // namespace

/* ----------------------------------------------------------------------
   constructed cases
------------------------------------------------------------------------- */

TEST(VoidsConstructed, EmptyBoxIsOneVoid)
{
  Lammps lmp;
  lmp.commands(empty_box(5.5, 5.5, 5.5) + "compute v all voids/subcell\nrun 0 post no");
  auto v = voids_vector(lmp, "v");
  EXPECT_DOUBLE_EQ(v[NC], 125.0);    // floor(5.5) = 5 subcells per side
  EXPECT_DOUBLE_EQ(v[NVC], 125.0);
  EXPECT_DOUBLE_EQ(v[FV], 1.0);
  EXPECT_DOUBLE_EQ(v[NDV], 1.0);
  EXPECT_DOUBLE_EQ(v[LARGEST], 125.0);
  EXPECT_DOUBLE_EQ(v[NSTRUCT], 1.0);
  EXPECT_DOUBLE_EQ(v[STRUCT_FRACTION], 1.0);
  EXPECT_DOUBLE_EQ(v[NPERCOLATING], 1.0);
}

TEST(VoidsConstructed, FullBoxHasNoVoid)
{
  Lammps lmp;
  lmp.commands(empty_box(6, 6, 6) + filled_but(6, 0.2, {}) +
               "compute v all voids/subcell\nrun 0 post no");
  auto v = voids_vector(lmp, "v");
  EXPECT_DOUBLE_EQ(v[NVC], 0.0);
  EXPECT_DOUBLE_EQ(v[FV], 0.0);
  EXPECT_DOUBLE_EQ(v[NDV], 0.0);
  EXPECT_DOUBLE_EQ(v[LARGEST], 0.0);
  EXPECT_DOUBLE_EQ(v[STRUCT_FRACTION], 0.0);
}

TEST(VoidsConstructed, OneCavityOfKnownSize)
{
  std::vector<std::array<int, 3>> holes;
  for (int k = 2; k < 5; k++)
    for (int j = 2; j < 5; j++)
      for (int i = 2; i < 5; i++) holes.push_back({i, j, k});
  auto v = lattice_voids(holes);
  EXPECT_DOUBLE_EQ(v[NVC], 27.0);
  EXPECT_DOUBLE_EQ(v[NDV], 1.0);
  EXPECT_DOUBLE_EQ(v[LARGEST], 27.0);
  EXPECT_DOUBLE_EQ(v[NSTRUCT], 1.0);
}

TEST(VoidsConstructed, DumpGridWritesTheVoidLabelOfEverySubcell)
{
  std::vector<std::array<int, 3>> holes = {{5, 5, 5}, {5, 5, 6}};
  for (int k = 2; k < 4; k++)
    for (int j = 2; j < 4; j++)
      for (int i = 2; i < 4; i++) holes.push_back({i, j, k});
  const GcTest::ScratchFile grid("voids", "grid");
  const std::string &file = grid.path;
  {
    Lammps lmp;
    lmp.commands(empty_box(8, 8, 8) + filled_but(8, 0.2, holes) +
                 "compute v all voids/subcell\n"
                 "dump d all grid 1 " +
                 file +
                 " c_v:grid:label\n"
                 "dump_modify d sort id\nrun 0 post no");
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (GcTest::comm_rank() == 0) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line) && line.rfind("ITEM: GRID CELLS", 0) != 0) continue;
    std::map<long, int> cells_of_label;
    int filled = 0, ncells = 0;
    long label;
    while (in >> label) {
      ncells++;
      if (label < 0)
        filled++;
      else
        cells_of_label[label]++;
    }
    EXPECT_EQ(ncells, 512);
    EXPECT_EQ(filled, 512 - 10);
    ASSERT_EQ(cells_of_label.size(), 2u);
    // labels: the smallest global subcell index (x fastest) of each void
    EXPECT_EQ(cells_of_label[(2 * 8 + 2) * 8 + 2], 8);
    EXPECT_EQ(cells_of_label[(5 * 8 + 5) * 8 + 5], 2);
  }
}

TEST(VoidsConstructed, CavitiesJoinedThroughThePeriodicBoundaryAreOneVoid)
{
  // three holes on one side of the x boundary, two on the other, same y and z
  auto v = lattice_voids({{0, 3, 3}, {1, 3, 3}, {2, 3, 3}, {7, 3, 3}, {6, 3, 3}}, "threshold 5");
  EXPECT_DOUBLE_EQ(v[NVC], 5.0);
  EXPECT_DOUBLE_EQ(v[NDV], 1.0);
  EXPECT_DOUBLE_EQ(v[LARGEST], 5.0);
  EXPECT_DOUBLE_EQ(v[NSTRUCT], 1.0);
  EXPECT_DOUBLE_EQ(v[NPERCOLATING], 0.0);
}

TEST(VoidsConstructed, ChannelsThroughTheBoxPercolate)
{
  // along x at (y, z) = (3, 3); a staircase in x and y at z = 6 that meets
  // itself across both boundaries; a diagonal line of subcells (i, i, i)
  std::vector<std::array<int, 3>> straight, staircase, diagonal;
  for (int i = 0; i < 8; i++) {
    straight.push_back({i, 3, 3});
    staircase.push_back({i, i, 6});
    staircase.push_back({(i + 1) % 8, i, 6});
    diagonal.push_back({i, i, i});
  }
  auto joined = [](std::vector<std::array<int, 3>> a, const std::vector<std::array<int, 3>> &b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  EXPECT_DOUBLE_EQ(lattice_voids(straight)[NPERCOLATING], 1.0);
  const auto both = lattice_voids(joined(straight, staircase));
  EXPECT_DOUBLE_EQ(both[NPERCOLATING], 2.0);
  EXPECT_DOUBLE_EQ(both[NDV], 2.0);
  // one subcell less and the straight channel is a closed void of 7 subcells
  auto blocked = straight;
  blocked.pop_back();
  const auto closed = lattice_voids(blocked);
  EXPECT_DOUBLE_EQ(closed[NPERCOLATING], 0.0);
  EXPECT_DOUBLE_EQ(closed[LARGEST], 7.0);
  EXPECT_DOUBLE_EQ(lattice_voids(diagonal)[NPERCOLATING], 0.0);
  EXPECT_DOUBLE_EQ(lattice_voids(diagonal, "connectivity 26")[NPERCOLATING], 1.0);
}

TEST(VoidsConstructed, DiagonalChainIsConnectedOnlyWith26Neighbors)
{
  const std::vector<std::array<int, 3>> chain = {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  EXPECT_DOUBLE_EQ(lattice_voids(chain)[NDV], 3.0);
  const auto v26 = lattice_voids(chain, "connectivity 26");
  EXPECT_DOUBLE_EQ(v26[NDV], 1.0);
  EXPECT_DOUBLE_EQ(v26[LARGEST], 3.0);
}

TEST(VoidsConstructed, NonIntegerBoxAndSubcellSize)
{
  Lammps lmp;
  lmp.commands(empty_box(7.5, 6.2, 5.9) +
               "create_atoms 1 single 1.0 1.0 1.0\n"
               "set group all diameter 1.0\n"
               "compute v all voids/subcell size 0.7\nrun 0 post no");
  auto v = voids_vector(lmp, "v");
  EXPECT_DOUBLE_EQ(v[NC], 10.0 * 8.0 * 8.0);    // floor(7.5/0.7) x floor(6.2/0.7) x ...
  // subcell sides 0.75, 0.775, 0.7375; the core of radius 0.5 at (1,1,1) lies
  // closer than 0.5 to 2 x 2 x 2 subcells of the first two layers and to the
  // one subcell (1,1,2) of the third z layer (distance 0.475): 9 subcells
  EXPECT_DOUBLE_EQ(v[NVC], 640.0 - 9.0);
  EXPECT_DOUBLE_EQ(v[NDV], 1.0);
}

/* ----------------------------------------------------------------------
   random bidisperse packings against the reference, several processor grids
------------------------------------------------------------------------- */

class VoidsRandom : public ::testing::TestWithParam<double> {};

TEST_P(VoidsRandom, MatchTheAllPairsReference)
{
  const double phi = GetParam();
  const int nprocs = GcTest::comm_size();
  std::vector<std::string> grids = {""};
  if (nprocs == 2) grids = {"processors 2 1 1", "processors 1 1 2"};
  if (nprocs == 4) grids = {"processors 4 1 1", "processors 2 2 1", "processors 1 2 2"};
  if (nprocs == 8) grids = {"processors 2 2 2", "processors 8 1 1", "processors 1 4 2"};
  // 16 slots along x: more than the 7 - 15 subcells, so some bricks are empty
  if (nprocs == 16) grids = {"processors 4 2 2", "processors 16 1 1", "processors 2 2 4"};
  for (const auto &grid : grids) {
    // 300 grains, half of diameter 1.4; nominal packing fraction phi
    const double L = bidisperse_side(300, phi);
    Lammps lmp;
    lmp.commands(grid + "\n" + empty_box(L, L, L) + bidisperse_grains(300, 8317, 9421));
    lmp.commands("compute v6 all voids/subcell threshold 10\n"
                 "compute v26 all voids/subcell connectivity 26 threshold 3\n"
                 "compute half all voids/subcell size 0.5 threshold 20\n"
                 "run 0 post no");
    auto x = lmp.gather("x");
    auto radius = lmp.gather("radius", 1);
    struct Case {
      const char *id;
      double size;
      int connectivity;
      long threshold;
    };
    for (const Case &c :
         {Case{"v6", 1.0, 6, 10}, Case{"v26", 1.0, 26, 3}, Case{"half", 0.5, 6, 20}}) {
      const auto ref =
          reference_voids(x, radius, lmp->domain->boxlo, lmp->domain->prd, c.size, c.connectivity);
      auto v = voids_vector(lmp, c.id);
      long structural = 0, structural_cells = 0;
      for (long s : ref.sizes)
        if (s >= c.threshold) {
          structural++;
          structural_cells += s;
        }
      SCOPED_TRACE(fmt::format("phi {} {} {}", phi, c.id, grid));
      EXPECT_DOUBLE_EQ(v[NVC], ref.nvoid_cells);
      EXPECT_DOUBLE_EQ(v[NDV], ref.sizes.size());
      EXPECT_DOUBLE_EQ(v[LARGEST], ref.sizes.empty() ? 0 : ref.sizes.front());
      EXPECT_DOUBLE_EQ(v[NSTRUCT], structural);
      EXPECT_DOUBLE_EQ(v[NPERCOLATING], ref.percolating);
      if (ref.nvoid_cells > 0)
        EXPECT_DOUBLE_EQ(v[STRUCT_FRACTION], double(structural_cells) / ref.nvoid_cells);
    }

    // the whole size histogram (6-connectivity, unit subcells): the number of
    // voids of at least t subcells, for t = every size that occurs and one more
    const auto ref = reference_voids(x, radius, lmp->domain->boxlo, lmp->domain->prd, 1.0, 6);
    std::vector<long> thresholds;
    for (long s : ref.sizes) {
      thresholds.push_back(s);
      thresholds.push_back(s + 1);
    }
    std::sort(thresholds.begin(), thresholds.end());
    thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
    for (long t : thresholds) {
      const std::string id = fmt::format("h{}", t);
      lmp.commands(fmt::format("compute {} all voids/subcell threshold {}", id, t));
      const long expected = std::count_if(ref.sizes.begin(), ref.sizes.end(), [t](long s) {
        return s >= t;
      });
      EXPECT_DOUBLE_EQ(voids_vector(lmp, id.c_str())[NSTRUCT], expected)
          << "threshold " << t << ", phi " << phi << " " << grid;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PackingFraction, VoidsRandom,
                         ::testing::Values(0.05, 0.2, 0.35, 0.5, 0.64));

/* ----------------------------------------------------------------------
   a bounded dimension and a region: a bed on a floor
------------------------------------------------------------------------- */

TEST(VoidsBounded, NoWrapAcrossABoundedDimension)
{
  // a column of holes through z, and one through x, in a box bounded in z
  std::vector<std::array<int, 3>> holes;
  for (int i = 0; i < 8; i++) {
    holes.push_back({2, 2, i});
    holes.push_back({i, 5, 5});
  }
  Lammps lmp;
  lmp.commands(fmt::format("units lj\natom_style sphere\natom_modify map array\nboundary p p f\n"
                           "region box block 0 8 0 8 0 8\ncreate_box 1 box\n") +
               filled_but(8, 0.2, holes) + "compute v all voids/subcell\nrun 0 post no");
  auto v = voids_vector(lmp, "v");
  EXPECT_DOUBLE_EQ(v[NVC], 16.0);
  EXPECT_DOUBLE_EQ(v[NDV], 2.0);
  EXPECT_DOUBLE_EQ(v[NPERCOLATING], 1.0);    // the x column only
}

class VoidsBed : public ::testing::TestWithParam<double> {};

// random grains in a box bounded in z, analysed in a slab: the reference
// counts the subcells whose centre is in the slab, without wrapping in z
TEST_P(VoidsBed, MatchTheReferenceInARegion)
{
  const double phi = GetParam();
  const int nprocs = GcTest::comm_size();
  std::vector<std::string> grids = {""};
  if (nprocs == 2) grids = {"processors 1 1 2", "processors 2 1 1"};
  if (nprocs == 4) grids = {"processors 1 1 4", "processors 2 2 1"};
  if (nprocs == 8) grids = {"processors 2 2 2", "processors 1 1 8"};
  if (nprocs == 16) grids = {"processors 2 2 4", "processors 1 1 16"};
  for (const auto &grid : grids) {
    const double L = bidisperse_side(300, phi);
    Lammps lmp;
    lmp.commands(grid + "\nunits lj\natom_style sphere\natom_modify map array\nboundary p p f\n" +
                 fmt::format("region box block 0 {0} 0 {0} 0 {0}\ncreate_box 1 box\n", L) +
                 bidisperse_grains(300, 8317, 9421) +
                 fmt::format("region slab block INF INF INF INF {} {}\n", 0.23 * L, 0.81 * L) +
                 "compute all6 all voids/subcell\n"
                 "compute slab6 all voids/subcell region slab\n"
                 "compute slab26 all voids/subcell region slab connectivity 26\n"
                 "run 0 post no");
    auto x = lmp.gather("x");
    auto radius = lmp.gather("radius", 1);
    const int *periodic = lmp->domain->periodicity;
    struct Case {
      const char *id;
      int connectivity;
      double zmin, zmax;
    };
    for (const Case &c : {Case{"all6", 6, -1e300, 1e300}, Case{"slab6", 6, 0.23 * L, 0.81 * L},
                          Case{"slab26", 26, 0.23 * L, 0.81 * L}}) {
      const auto ref = reference_voids(x, radius, lmp->domain->boxlo, lmp->domain->prd, 1.0,
                                       c.connectivity, periodic, c.zmin, c.zmax);
      auto v = voids_vector(lmp, c.id);
      SCOPED_TRACE(fmt::format("phi {} {} {}", phi, c.id, grid));
      EXPECT_DOUBLE_EQ(v[NC], ref.ncells);
      EXPECT_DOUBLE_EQ(v[NVC], ref.nvoid_cells);
      EXPECT_DOUBLE_EQ(v[NDV], ref.sizes.size());
      EXPECT_DOUBLE_EQ(v[LARGEST], ref.sizes.empty() ? 0 : ref.sizes.front());
      EXPECT_DOUBLE_EQ(v[NPERCOLATING], ref.percolating);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PackingFraction, VoidsBed, ::testing::Values(0.05, 0.3, 0.55));

/* ----------------------------------------------------------------------
   the merge: every subcell's label the same on any rank count; the labels
   travel one brick per round, so a dilute box (one void through all
   bricks) needs about the processor grid's diameter in rounds
------------------------------------------------------------------------- */

namespace {

// 600 bidisperse grains at packing fraction phi, labels of every subcell in
// global order (on every rank) and the merge traffic of this rank
std::vector<double> random_labels(MPI_Comm comm, double phi,
                                  LAMMPS_NS::GranularCohesive::VoidGrid::Traffic &traffic)
{
  const double L = bidisperse_side(600, phi);
  Lammps lmp(comm);
  lmp.commands(empty_box(L, L, L) + bidisperse_grains(600, 311, 733) +
               "compute v all voids/subcell\nrun 0 post no");
  // the style is in the plugin, which this test does not link: no dynamic_cast
  auto *compute =
      static_cast<LAMMPS_NS::ComputeVoidsSubcell *>(lmp->modify->get_compute_by_id("v"));
  compute->compute_pergrid();
  traffic = compute->merge_traffic();
  int n[3];
  for (int d = 0; d < 3; d++) n[d] = static_cast<int>(std::floor(lmp->domain->prd[d]));
  std::vector<double> labels(static_cast<std::size_t>(n[0]) * n[1] * n[2], 0.0);
  double ***label3d = nullptr;
  int ncol = 0;
  const int data = compute->get_griddata_by_name(0, "label", ncol);
  label3d = static_cast<double ***>(compute->get_griddata_by_index(data));
  auto *grid = static_cast<LAMMPS_NS::Grid3d *>(compute->get_grid_by_index(0));
  int lo[3], hi[3];
  grid->get_bounds_owned(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
  for (int k = lo[2]; k <= hi[2]; k++)
    for (int j = lo[1]; j <= hi[1]; j++)
      for (int i = lo[0]; i <= hi[0]; i++)
        labels[(static_cast<std::size_t>(k) * n[1] + j) * n[0] + i] = label3d[k][j][i];
  std::vector<double> all(labels.size());
  MPI_Allreduce(labels.data(), all.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM, comm);
  return all;
}

}    // namespace

TEST(VoidsMerge, LabelsAreTheSameOnEveryRankCount)
{
  for (double phi : {0.05, 0.35, 0.55}) {
    LAMMPS_NS::GranularCohesive::VoidGrid::Traffic traffic;
    const auto serial = random_labels(GcTest::one_rank(), phi, traffic);
    // alone, a rank sends nothing but the count of its own void parts
    EXPECT_EQ(traffic.bytes_sent, static_cast<int64_t>(sizeof(int)));
    const auto all = random_labels(MPI_COMM_WORLD, phi, traffic);
    ASSERT_EQ(all.size(), serial.size());
    long different = 0;
    for (std::size_t c = 0; c < all.size(); c++) different += (all[c] != serial[c]);
    EXPECT_EQ(different, 0) << "phi " << phi << ": subcells labeled differently";
  }
}

TEST(VoidsMerge, RoundsFollowTheProcessorGrid)
{
  LAMMPS_NS::GranularCohesive::VoidGrid::Traffic traffic;
  int grid[3];
  {    // one instance at a time: LAMMPS 2025 gives a second one no plugin styles
    Lammps probe;
    probe.commands(empty_box(4, 4, 4));
    std::copy(probe->comm->procgrid, probe->comm->procgrid + 3, grid);
  }
  const int diameter = grid[0] / 2 + grid[1] / 2 + grid[2] / 2;
  random_labels(MPI_COMM_WORLD, 0.05, traffic);
  int rounds = 0;
  MPI_Allreduce(&traffic.rounds, &rounds, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (GcTest::comm_size() == 1) {
    EXPECT_EQ(rounds, 1);    // one exchange with nobody, nothing changes
  } else {
    EXPECT_GE(rounds, 2);
    EXPECT_LE(rounds, diameter + 3)
        << "processor grid " << grid[0] << "x" << grid[1] << "x" << grid[2];
  }
  if (GcTest::comm_rank() == 0)
    fmt::print("dilute box on {}x{}x{} ranks: {} propagation rounds\n", grid[0], grid[1], grid[2],
               rounds);
}

/* ----------------------------------------------------------------------
   bad input
------------------------------------------------------------------------- */

TEST(VoidsBadInput, ErrorsNameTheProblem)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"compute v all voids/subcell bogus 1", "bogus"},
      {"compute v all voids/subcell size", "size"},
      {"compute v all voids/subcell size 0", "size must be > 0"},
      {"compute v all voids/subcell size -1", "size must be > 0"},
      {"compute v all voids/subcell threshold 0", "threshold must be >= 1"},
      {"compute v all voids/subcell connectivity 8", "connectivity must be 6 or 26"},
      {"compute v all voids/subcell region nowhere", "region nowhere does not exist"},
      {"compute v all voids/subcell size 1e-4\nthermo_style custom step c_v[1]\nrun 0 post no",
       "use a larger size"},
      {"change_box all triclinic\ncompute v all voids/subcell\nthermo_style custom c_v[1]\n"
       "run 0 post no",
       "orthogonal box"},
  };
  for (const auto &[command, expected] : cases) {
    Lammps lmp;
    lmp.commands(empty_box(6, 6, 6) + "create_atoms 1 single 1 1 1\n");
    const std::string message = lmp.error_of(command);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "command: " << command << "\nmessage: " << message;
  }
}
