/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE: fix wall/rognon, the contact law of pair
   granular/rognon against flat walls and region surfaces.  Runs on all
   ranks (ctest: 1, 2, 4).
------------------------------------------------------------------------- */

#include "lammps_test_util.h"

#include "contact_kernels.h"
#include "fix.h"
#include "modify.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

using GcTest::Lammps;
using GcTest::max_relative_difference;

namespace {

// one grain of diameter 1 (mass 1) with its centre at height z above a floor
// at z = 0, not integrated unless the caller adds a fix
std::string grain_above_floor(double z, const std::string &law, const std::string &options = "")
{
  return fmt::format("units lj\n"
                     "atom_style sphere\n"
                     "atom_modify map array\n"
                     "boundary p p f\n"
                     "comm_modify vel yes\n"
                     "region box block 0 4 0 4 0 6\n"
                     "create_box 1 box\n"
                     "create_atoms 1 single 2 2 {}\n"
                     "set type 1 diameter 1.0\n"
                     "set type 1 density 1.909859317102744\n"
                     "velocity all set 0 0 0\n"
                     "timestep 0.001\n"
                     "fix w all wall/rognon {} zplane 0 NULL {}\n",
                     z, law, options);
}

const char COHESIVE[] = "kn 1000 damp 50 cohesion 0.01 0.01";

// the test packing poured onto a floor under gravity; WALL: the fix's wall
// and options after the contact law
std::string packing_on_floor(const std::string &law, const std::string &wall = "zplane -1 9")
{
  return GcTest::packing() +
      "change_box all z final -1 9 boundary p p f\n"
      "region floor plane 0 0 -1 0 0 1\n"
      "pair_style granular/rognon\n"
      "pair_coeff * * kn 1000 damp 50 cohesion 0.01 0.01 tangential 285.7 0.5 0.5\n"
      "fix roll all friction/rolling 285.7 0.5 0.5\n"
      "fix twist all friction/twisting marshall\n"
      "fix w all wall/rognon " +
      law + " " + wall + "\n" +
      "fix g all gravity 1.0 vector 0 0 -1\n"
      "fix 1 all nve/sphere\n";
}

// one grain of diameter 1 (mass 1) at (x, y, z) in a non-periodic box
// -4 .. 4, against the surfaces of REGION (a region command)
std::string grain_in_region(double x, double y, double z, const std::string &region,
                            const std::string &law)
{
  return fmt::format("units lj\n"
                     "atom_style sphere\n"
                     "atom_modify map array\n"
                     "boundary f f f\n"
                     "comm_modify vel yes\n"
                     "region box block -4 4 -4 4 -4 4\n"
                     "create_box 1 box\n"
                     "create_atoms 1 single {} {} {}\n"
                     "set type 1 diameter 1.0\n"
                     "set type 1 density 1.909859317102744\n"
                     "{}\n"
                     "fix w all wall/rognon {} region R\n",
                     x, y, z, region, law);
}

// grains in a drum: a cylinder along z (periodic) turning at 0.5 rad per
// time unit, gravity along -y; pair and friction fixes as on the floor
std::string drum_commands()
{
  return "comm_modify vel yes\n"
         "variable theta equal 0.5*time\n"
         "region drum cylinder z 0 0 3.2 INF INF side in rotate v_theta 0 0 0 0 0 1\n"
         "pair_style granular/rognon\n"
         "pair_coeff * * kn 1000 damp 50 cohesion 0.01 0.01 tangential 285.7 0.5 0.5\n"
         "fix roll all friction/rolling 285.7 0.5 0.5\n"
         "fix twist all friction/twisting marshall\n"
         "fix w all wall/rognon kn 1000 damp 50 cohesion 0.01 0.01 tangential 285.7 0.5 0.5 "
         "region drum\n"
         "fix g all gravity 1.0 vector 0 -1 0\n"
         "fix 1 all nve/sphere\n";
}

// grains in two layers of a square grid inside the drum, created one by
// one so that their IDs do not depend on the ranks
std::string drum()
{
  std::string grains;
  int type = 1;
  for (double z : {-0.75, 0.75})
    for (int i = -2; i <= 2; i++)
      for (int j = -2; j <= 2; j++) {
        const double x = 1.2 * i + 0.3 * z, y = 1.2 * j;
        if (std::hypot(x, y) > 2.3) continue;
        grains += fmt::format("create_atoms {} single {} {} {}\n", type, x, y, z);
        type = 3 - type;
      }
  return "units lj\n"
         "atom_style sphere\n"
         "atom_modify map array\n"
         "boundary f f p\n"
         "region box block -4 4 -4 4 -1.5 1.5\n"
         "create_box 2 box\n" +
      grains +
      "set type 1 diameter 1.0\n"
      "set type 2 diameter 1.2\n"
      "set group all density 1.909859317102744\n"
      "timestep 0.001\n" +
      drum_commands();
}

const char FLOOR_LAW[] = "kn 1000 damp 50 cohesion 0.01 0.01 tangential 285.7 0.5 0.5";

}    // namespace

/* ----------------------------------------------------------------------
   the normal law against the wall: R_eff = R, m_eff = m
------------------------------------------------------------------------- */

TEST(WallContact, NormalForceFollowsTheRognonLawWithREffR)
{
  const double kn = 1000.0, fc = 0.01, range = 0.01, reff = 0.5;
  for (double delta : {-0.015, -0.01, -0.004, 0.0, 0.002, 0.01}) {
    Lammps lmp;
    lmp.commands(grain_above_floor(0.5 - delta, COHESIVE));
    lmp.commands("run 0 post no");
    double expected = 0.0;
    if (delta > 0.0)
      expected = kn * std::sqrt(reff * delta) * delta - fc;
    else if (delta > -range)
      expected = -fc * (1.0 + delta / range);
    EXPECT_NEAR(lmp.gather("f")[2], expected, 1e-14) << "delta " << delta;
    auto *wall = lmp->modify->get_fix_by_id("w");
    EXPECT_NEAR(wall->compute_vector(2), -expected, 1e-14) << "delta " << delta;
  }
}

TEST(WallContact, RestsAtTheZeroLoadOverlapAndPullsOffWithFc)
{
  const double delta_eq =
      LAMMPS_NS::GranularCohesive::rognon_equilibrium_overlap(1000.0, 0.5, 0.01);
  {
    Lammps lmp;
    lmp.commands(grain_above_floor(0.5 - delta_eq, COHESIVE));
    lmp.commands("run 0 post no");
    EXPECT_NEAR(lmp.gather("f")[2], 0.0, 1e-15);
  }
  double fmin = 0.0;
  for (int k = -40; k <= 40; k++) {
    Lammps lmp;
    lmp.commands(grain_above_floor(0.5 + 0.0004 * k, COHESIVE));
    lmp.commands("run 0 post no");
    fmin = std::min(fmin, lmp.gather("f")[2]);
  }
  EXPECT_NEAR(fmin, -0.01, 1e-15);
}

TEST(WallContact, RestitutionAgainstTheWallIsThatOfAGrainOfInfiniteMass)
{
  const double kn = 1000.0, v0 = 0.1, dt = 2e-5;
  for (double eta_n0 : {0.0, 50.0, 200.0}) {
    Lammps lmp;
    lmp.commands(grain_above_floor(0.5005, fmt::format("kn {} damp {}", kn, eta_n0)));
    lmp.commands(fmt::format("timestep {}\nset atom 1 vz {}\nfix 1 all nve/sphere\n"
                             "run 40000 post no",
                             dt, -v0));
    double tref, eref;
    GcTest::reference_collision(kn, eta_n0, v0, 0.5, 1.0, tref, eref);
    const double restitution = lmp.gather("v")[2] / v0;
    EXPECT_NEAR(restitution, eref, 2e-4) << "eta_n0 " << eta_n0;
    EXPECT_GT(lmp.gather("x")[2], 0.5);    // it has left the wall
  }
}

TEST(WallContact, SlidingSpringGrowsThenSaturatesWithTheArmOfThePair)
{
  const double kn = 1000.0, eta_n0 = 50.0, fc = 0.05, kt = 285.7, xgt = 0.5, mus = 0.5;
  const double delta = 0.01, reff = 0.5, meff = 1.0, vt = 0.2, dt = 0.001;
  // the wall's critical force follows the pair style's fncrit unless given:
  // {pair style's, wall's own (empty: none)} and the F_c multiple it adds
  const std::vector<std::tuple<std::string, std::string, double>> modes = {
      {"net", "", 0.0},        {"elastic", "", 1.0},     {"shifted", "", 2.0},
      {"net", "elastic", 1.0}, {"shifted", "net", 0.0},  {"elastic", "shifted", 2.0},
      {"shift 0.7", "", 0.7},  {"net", "shift 1.3", 1.3}};
  for (const auto &[pair_mode, wall_mode, s] : modes) {
    const std::string mode = pair_mode + "/" + wall_mode;
    Lammps lmp;
    lmp.commands(grain_above_floor(0.5 - delta,
                                   fmt::format("kn {} damp {} cohesion {} 0.01 tangential {} {} {}",
                                               kn, eta_n0, fc, kt, xgt, mus),
                                   wall_mode.empty() ? "" : "fncrit " + wall_mode));
    lmp.commands(fmt::format("pair_style granular/rognon fncrit {}\npair_coeff * * kn 1000 damp "
                             "5\nset atom 1 vy {}",
                             pair_mode, vt));
    const double a = std::sqrt(reff * delta);
    const double fne = kn * a * delta - fc;
    const double fn0 = std::fabs(fne + s * fc);
    const double eta_t = xgt * eta_n0 * meff * a;
    bool saturated = false;
    for (int nstep = 1; nstep <= 200; nstep++) {
      lmp.commands("run 1 post no");
      const double trial = (kt * nstep * dt + eta_t) * vt;
      const double expected = std::min(trial, mus * fn0);
      const auto f = lmp.gather("f");
      const auto t = lmp.gather("torque");
      ASSERT_NEAR(f[1], -expected, 1e-12) << mode << " step " << nstep;
      // T = -(R - delta/2) n x F_t with n = +z and F_t = -expected y
      ASSERT_NEAR(t[0], -(0.5 - 0.5 * delta) * expected, 1e-12) << mode << " step " << nstep;
      if (trial > mus * fn0) saturated = true;
    }
    EXPECT_TRUE(saturated) << mode;
  }
}

// gap_friction: across the gap to the wall the sliding spring acts without
// damping up to mu_s |A - 1| F_c (1 + delta/D); the wall follows the pair
// style's gap_friction and fncrit unless it has its own
TEST(WallContact, GapFrictionActsAcrossTheGapToTheWall)
{
  const double fc = 0.05, range = 0.02, gap = 0.008, kt = 285.7, mus = 0.5, vt = 0.2, dt = 0.001;
  const double acting = 1.0 - gap / range;
  // {pair style's settings, the wall's, whether the gap is a contact, A}
  const std::vector<std::tuple<std::string, std::string, bool, double>> cases = {
      {"gap_friction yes", "", true, 0.0},
      {"gap_friction yes fncrit shift 0.4", "", true, 0.4},
      {"", "gap_friction yes fncrit shifted", true, 2.0},
      {"gap_friction yes", "gap_friction no", false, 0.0},
      {"", "", false, 0.0}};
  for (const auto &[pair_settings, wall_settings, contact, s] : cases) {
    const std::string what = pair_settings + " / " + wall_settings;
    Lammps lmp;
    lmp.commands(grain_above_floor(
        0.5 + gap,
        fmt::format("kn 1000 damp 50 cohesion {} {} tangential {} 0.5 {}", fc, range, kt, mus),
        wall_settings));
    lmp.commands(fmt::format("pair_style granular/rognon {}\npair_coeff * * kn 1000 damp 5 "
                             "cohesion 0.01 0.01\nset atom 1 vy {}",
                             pair_settings, vt));
    const double flimit = contact ? mus * std::fabs(s - 1.0) * fc * acting : 0.0;
    for (int nstep = 1; nstep <= 100; nstep++) {
      lmp.commands("run 1 post no");
      const double expected = std::min(kt * nstep * dt * vt, flimit);
      const auto f = lmp.gather("f");
      ASSERT_NEAR(f[1], -expected, 1e-12) << what << " step " << nstep;
      ASSERT_NEAR(f[2], -fc * acting, 1e-14) << what;
      ASSERT_NEAR(lmp.gather("torque")[0], -(0.5 + 0.5 * gap) * expected, 1e-12) << what;
    }
    // beyond the range the spring is gone: back across the gap it starts anew
    lmp.commands(
        fmt::format("set atom 1 z 0.6\nrun 1 post no\nset atom 1 z {}\nrun 1 post no", 0.5 + gap));
    EXPECT_NEAR(lmp.gather("f")[1], -std::min(kt * dt * vt, flimit), 1e-12) << what;
  }
}

TEST(WallContact, FrictionFixesGiveTheWallTheirTermsUnlessItHasItsOwn)
{
  // a spinning grain on the floor: rolling and twisting torques
  auto torque_of = [](const std::string &wall, const std::string &fixes) {
    Lammps lmp;
    lmp.commands(grain_above_floor(0.49, wall));
    lmp.commands("pair_style granular/rognon\npair_coeff * * kn 1000 damp 5\n" + fixes +
                 "set atom 1 omega 0.3 0.0 0.4\nrun 10 post no");
    return lmp.gather("torque");
  };
  const std::string law = "kn 1000 damp 50 tangential 285.7 0.5 0.5";
  const auto from_fixes = torque_of(law,
                                    "fix r all friction/rolling 100 0.5 0.5\n"
                                    "fix t all friction/twisting sds 1.0 0.01 0.1\n");
  const auto own = torque_of(law + " rolling 100 0.5 0.5 twisting sds 1.0 0.01 0.1", "");
  const auto without = torque_of(law, "");
  EXPECT_EQ(max_relative_difference(own, from_fixes), 0.0);
  EXPECT_GT(max_relative_difference(without, own), 1e-3);
  const auto own_wins = torque_of(law + " rolling 100 0.5 0.5 twisting sds 1.0 0.01 0.1",
                                  "fix r all friction/rolling 5 0.1 0.1\n");
  EXPECT_EQ(max_relative_difference(own, own_wins), 0.0);
}

TEST(WallContact, WiggleMovesThePlaneAsACosine)
{
  // a grain resting on the floor rises with it: A (1 - cos(2 pi t / P))
  Lammps lmp;
  const double amplitude = 0.05, period = 2.0;
  lmp.commands(grain_above_floor(0.5, COHESIVE, fmt::format("wiggle {} {}", amplitude, period)));
  lmp.commands("fix 1 all nve/sphere\nfix g all gravity 1.0 vector 0 0 -1\nrun 500 post no");
  const double t = 0.5;    // 500 steps of 0.001
  const double floor = amplitude * (1.0 - std::cos(2.0 * M_PI * t / period));
  EXPECT_NEAR(lmp.gather("x")[2] - 0.5, floor, 0.01);
  EXPECT_GT(lmp.gather("x")[2] - 0.5, 0.5 * floor);
}

// fix_modify wiggle starts a tap on the floor that is there: for a grain
// without contact springs it moves as a floor defined with that wiggle
TEST(WallContact, FixModifyWiggleTapsLikeANewFloor)
{
  auto tapped = [](const std::string &start_tap) {
    Lammps lmp;
    lmp.commands(grain_above_floor(0.5, COHESIVE) +
                 "fix 1 all nve/sphere\nfix g all gravity 1.0 vector 0 0 -1\nrun 300 post no\n" +
                 start_tap + "\nrun 700 post no");
    return lmp.gather("x")[2];
  };
  const double modified = tapped("fix_modify w wiggle 0.05 2.0");
  const double redefined = tapped(
      fmt::format("unfix w\nfix w all wall/rognon {} zplane 0 NULL wiggle 0.05 2.0", COHESIVE));
  EXPECT_NEAR(modified, redefined, 1e-12);
  EXPECT_GT(modified - 0.5, 0.02);    // lifted: A (1 - cos(2 pi 0.7 / 2)) = 0.079
}

// with fix_modify the floor keeps its contact springs (a wiggle of 0 is no
// change at all); a floor defined anew loses them
TEST(WallContact, FixModifyWiggleKeepsTheContactSprings)
{
  auto run = [](const std::string &between) {
    Lammps lmp;
    lmp.commands(packing_on_floor(FLOOR_LAW) + "run 1000 post no\n" + between +
                 "\nrun 1000 post no");
    return lmp.gather("x");
  };
  const auto uninterrupted = run("");
  const auto modified = run("fix_modify w wiggle 0 1.5");
  const auto redefined =
      run("unfix w\nfix w all wall/rognon " + std::string(FLOOR_LAW) + " zplane -1 9");
  EXPECT_EQ(max_relative_difference(uninterrupted, modified), 0.0);
  EXPECT_GT(max_relative_difference(uninterrupted, redefined), 1e-8);
}

/* ----------------------------------------------------------------------
   a packing on a floor: ranks, restarts
------------------------------------------------------------------------- */

TEST(WallParallel, AllRanksAgreeWithOneRank)
{
  const auto runs = GcTest::on_one_and_all_ranks(packing_on_floor(FLOOR_LAW) + "run 2000 post no");
  EXPECT_LE(max_relative_difference(runs.one.x, runs.all.x), 1e-10);
  EXPECT_LE(max_relative_difference(runs.one.torque, runs.all.torque), 1e-6);
}

TEST(WallRestart, ContinuationKeepsTheWallSprings)
{
  const std::string wiggle = "wiggle 0.02 1.5";
  const auto runs = GcTest::restart_continuation(
      "wall", packing_on_floor(FLOOR_LAW, "zplane -1 9 " + wiggle) + "run 2000 post no",
      "comm_modify vel yes\npair_style granular/rognon\n"
      "pair_coeff * * kn 1000 damp 50 cohesion 0.01 0.01 tangential 285.7 0.5 0.5\n"
      "fix roll all friction/rolling 285.7 0.5 0.5\nfix twist all friction/twisting marshall\n"
      "fix w all wall/rognon " +
          std::string(FLOOR_LAW) + " zplane -1 9 " + wiggle +
          "\nfix g all gravity 1.0 vector 0 0 -1\nfix 1 all nve/sphere",
      "run 1000 post no");
  EXPECT_LE(max_relative_difference(runs.uninterrupted.x, runs.continued.x), 1e-13);
  EXPECT_LE(max_relative_difference(runs.uninterrupted.torque, runs.continued.torque), 1e-10);
}

// a wiggle set by fix_modify is in the restart file: the continuation
// defines the floor without one and goes on tapping
TEST(WallRestart, FixModifyWiggleIsRestored)
{
  const auto runs = GcTest::restart_continuation(
      "wall_modify",
      packing_on_floor(FLOOR_LAW) +
          "run 500 post no\nfix_modify w wiggle 0.02 1.5\nrun 700 post no",
      "comm_modify vel yes\npair_style granular/rognon\n"
      "pair_coeff * * kn 1000 damp 50 cohesion 0.01 0.01 tangential 285.7 0.5 0.5\n"
      "fix roll all friction/rolling 285.7 0.5 0.5\nfix twist all friction/twisting marshall\n"
      "fix w all wall/rognon " +
          std::string(FLOOR_LAW) +
          " zplane -1 9\nfix g all gravity 1.0 vector 0 0 -1\nfix 1 all nve/sphere",
      "run 800 post no");
  EXPECT_LE(max_relative_difference(runs.uninterrupted.x, runs.continued.x), 1e-13);
}

/* ----------------------------------------------------------------------
   region surfaces: R_eff with the surface's curvature, the stock wall on
   a region at F_c = 0, moving regions, restarts
------------------------------------------------------------------------- */

// a region plane at the floor's place is that floor
TEST(WallRegion, RegionPlaneIsThePlaneFloor)
{
  auto run = [](const std::string &wall) {
    Lammps lmp;
    lmp.commands(packing_on_floor(FLOOR_LAW, wall) + "run 2000 post no");
    return std::make_pair(lmp.gather("x"), lmp->modify->get_fix_by_id("w")->compute_vector(2));
  };
  const auto planes = run("zplane -1 9");
  const auto region = run("region floor");
  EXPECT_LE(max_relative_difference(planes.first, region.first), 1e-13);
  EXPECT_NEAR(planes.second, region.second, 1e-12 * std::fabs(planes.second));
  EXPECT_LT(planes.second, -1.0);    // the packing presses on the floor
}

// a block region is the three pairs of planes of its faces: grains piled in
// a corner touch two or three faces at once, each with its own springs
TEST(WallRegion, BlockRegionIsItsSixPlanes)
{
  auto run = [](const std::string &walls) {
    Lammps lmp;
    lmp.commands("units lj\natom_style sphere\natom_modify map array\nboundary f f f\n"
                 "comm_modify vel yes\nregion box block 0 6 0 6 0 6\ncreate_box 2 box\n"
                 "region inner block 0.8 5.2 0.8 5.2 0.8 5.2\n"
                 "create_atoms 1 random 30 3319 inner overlap 1.0 maxtry 500\n"
                 "create_atoms 2 random 15 5821 inner overlap 1.4 maxtry 500\n"
                 "set type 1 diameter 1.0\nset type 2 diameter 1.4\n"
                 "set group all density 1.909859317102744\n"
                 "region cage block 0 6 0 6 0 6 side in\n"
                 "pair_style granular/rognon\n"
                 "pair_coeff * * kn 1000 damp 50 cohesion 0.01 0.01 tangential 285.7 0.5 0.5\n"
                 "fix roll all friction/rolling 285.7 0.5 0.5\n"
                 "fix twist all friction/twisting marshall\n" +
                 walls +
                 "fix g all gravity 1.0 vector -1 -1 -1\nfix 1 all nve/sphere\n"
                 "timestep 0.001\nrun 3000 post no");
    return std::make_pair(lmp.gather("x"), lmp.gather("radius", 1));
  };
  const std::string law = std::string("fix w all wall/rognon ") + FLOOR_LAW;
  const auto region = run(law + " region cage\n");
  const auto planes = run(law + " xplane 0 6\n" + "fix wy all wall/rognon " + FLOOR_LAW +
                          " yplane 0 6\nfix wz all wall/rognon " + FLOOR_LAW + " zplane 0 6\n");
  EXPECT_LE(max_relative_difference(region.first, planes.first), 1e-9);
  int on_two_faces = 0;
  for (std::size_t i = 0; i < region.second.size(); i++) {
    const double *x = &region.first[3 * i];
    const double r = region.second[i];
    on_two_faces += ((x[0] < r) + (x[1] < r) + (x[2] < r) >= 2);
  }
  EXPECT_GE(on_two_faces, 1);
}

// R_eff = R R_w / (R + R_w): R_w = -R_s inside a sphere, +R_s outside it,
// -2 R_c inside a cylinder (LAMMPS' curvature of a cylinder surface)
TEST(WallRegion, CurvedSurfacesUseREffOfTheirCurvature)
{
  const double kn = 1000.0, fc = 0.01, range = 0.01, radius = 0.5;
  struct Case {
    const char *region;
    double rwall;
    // centre at distance dist from the surface, and the unit normal there
    std::function<std::array<double, 3>(double)> centre;
    std::array<double, 3> normal;
  };
  const std::vector<Case> cases = {
      {"region R sphere 0 0 0 3 side in",
       -3.0,
       [](double dist) {
         return std::array<double, 3>{0.0, 0.0, -(3.0 - dist)};
       },
       {0.0, 0.0, 1.0}},
      {"region R sphere 0 0 0 3 side out",
       3.0,
       [](double dist) {
         return std::array<double, 3>{0.0, 0.0, 3.0 + dist};
       },
       {0.0, 0.0, 1.0}},
      {"region R cylinder z 0 0 3 INF INF side in",
       -6.0,
       [](double dist) {
         return std::array<double, 3>{-(3.0 - dist), 0.0, 0.0};
       },
       {1.0, 0.0, 0.0}},
  };
  for (const Case &c : cases) {
    const double reff = radius * c.rwall / (radius + c.rwall);
    for (double delta : {-0.005, 0.002, 0.01}) {
      const auto x = c.centre(radius - delta);
      Lammps lmp;
      lmp.commands(grain_in_region(x[0], x[1], x[2], c.region, COHESIVE));
      lmp.commands("run 0 post no");
      const double expected = (delta > 0.0) ? kn * std::sqrt(reff * delta) * delta - fc
                                            : -fc * (1.0 + delta / range);
      const auto f = lmp.gather("f");
      for (int d = 0; d < 3; d++)
        EXPECT_NEAR(f[d], expected * c.normal[d], 1e-13) << c.region << " delta " << delta;
    }
  }
}

// at F_c = 0, grains with sliding friction between them dropped into a
// frictionless spherical bowl move as with LAMMPS' fix wall/gran/region
// (hertz, viscoelastic damping).  With sliding against the wall they would
// not: stock walls take R as the torque arm, pair granular and this fix R -
// delta/2 (the wall is a grain).
TEST(WallRegion, BowlAtZeroCohesionIsTheStockRegionWall)
{
  auto run = [](const std::string &wall) {
    Lammps lmp;
    lmp.commands("units lj\natom_style sphere\natom_modify map array\nboundary f f f\n"
                 "comm_modify vel yes\nregion box block -4 4 -4 4 -4 4\ncreate_box 1 box\n"
                 "region inner sphere 0 0 0 2.2\n"
                 "create_atoms 1 random 25 2213 inner overlap 1.0 maxtry 500\n"
                 "set type 1 diameter 1.0\nset type 1 density 1.909859317102744\n"
                 "region bowl sphere 0 0 0 3.5 side in\n"
                 "pair_style granular/rognon\n"
                 "pair_coeff * * kn 1000 damp 50 tangential 285.7 0.5 0.5\n"
                 "fix g all gravity 1.0 vector 0 0 -1\nfix 1 all nve/sphere\n"
                 "timestep 0.001\n" +
                 wall + "\nrun 4000 post no");
    return lmp.gather("x");
  };
  const auto ours = run("fix w all wall/rognon kn 1000 damp 50 region bowl");
  const auto stock = run("fix w all wall/gran/region granular hertz 1000 50 damping "
                         "viscoelastic tangential linear_nohistory 0 0 region bowl");
  EXPECT_LE(max_relative_difference(ours, stock), 1e-12);
  double lowest = 0.0;
  for (std::size_t i = 2; i < ours.size(); i += 3) lowest = std::min(lowest, ours[i]);
  EXPECT_LT(lowest, -2.5);    // grains have reached the bowl's bottom at z = -3.5 + 0.5
}

// the turning drum drags its grains: they go round with it (+z), and a
// grain is never outside the drum
TEST(WallRegion, TurningDrumDragsTheGrains)
{
  Lammps lmp;
  lmp.commands(drum() + "run 6000 post no");
  const auto x = lmp.gather("x");
  const auto v = lmp.gather("v");
  double lz = 0.0;
  for (std::size_t i = 0; i < x.size(); i += 3) {
    lz += x[i] * v[i + 1] - x[i + 1] * v[i];
    EXPECT_LT(std::hypot(x[i], x[i + 1]), 3.2);
  }
  EXPECT_GT(lz, 0.05);
}

TEST(WallRegion, AllRanksAgreeWithOneRank)
{
  const auto runs = GcTest::on_one_and_all_ranks(drum() + "run 3000 post no");
  EXPECT_LE(max_relative_difference(runs.one.x, runs.all.x), 1e-10);
  EXPECT_LE(max_relative_difference(runs.one.torque, runs.all.torque), 1e-6);
}

// records of the surfaces and the region's motion are in the restart file
TEST(WallRegion, ContinuationKeepsTheSpringsAndTheDrumsMotion)
{
  const auto runs = GcTest::restart_continuation("wall_region", drum() + "run 3000 post no",
                                                 drum_commands(), "run 1500 post no");
  EXPECT_LE(max_relative_difference(runs.uninterrupted.x, runs.continued.x), 1e-13);
  EXPECT_LE(max_relative_difference(runs.uninterrupted.torque, runs.continued.torque), 1e-10);
}

/* ---------------------------------------------------------------------- */

TEST(WallBadInput, ErrorsNameTheOffendingWord)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"fix w all wall/rognon damp 5 zplane 0 NULL", "requires keyword kn"},
      {"fix w all wall/rognon kn 1000 damp 5", "requires a wall"},
      {"fix w all wall/rognon kn 1000 damp 5 cplane 0 1", "cplane"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane 0", "zplane"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane NULL NULL", "at least one plane"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane 2 1", "LO < HI"},
      {"fix w all wall/rognon kn 1000 damp 5 xplane 0 1", "non-periodic x dimension"},
      {"fix w all wall/rognon kn 1000 damp -5 zplane 0 NULL", "damp"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane 0 NULL fncrit maybe", "maybe"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane 0 NULL fncrit shift -1", "got -1"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane 0 NULL fncrit shift", "fncrit shift"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane 0 NULL gap_friction yes",
       "gap_friction yes needs cohesion across a gap"},
      {"fix w all wall/rognon kn 1000 damp 5 cohesion 0.01 0 zplane 0 NULL gap_friction yes",
       "gap_friction yes needs cohesion across a gap"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane 0 NULL gap_friction often", "often"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane 0 NULL wiggle 0.1 0", "period"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane 0 NULL\nfix_modify w wiggle 0.1", "wiggle"},
      {"fix w all wall/rognon kn 1000 damp 5 zplane 0 NULL bogus 1", "bogus"},
      {"fix w all wall/rognon kn 1000 damp 5 region", "region"},
      {"fix w all wall/rognon kn 1000 damp 5 region nowhere", "region nowhere does not exist"},
      {"region R sphere 2 2 2 1.5\nfix w all wall/rognon kn 1000 damp 5 region R wiggle 0.1 1",
       "region R moves with its own move"},
      {"region R sphere 2 2 2 1.5\nfix w all wall/rognon kn 1000 damp 5 region R\n"
       "fix_modify w wiggle 0.1 1",
       "region R moves with its own move"},
      {"region R sphere 2 2 2 1.5\nfix w all wall/rognon kn 1000 damp 5 region R\n"
       "region R delete\nrun 0 post no",
       "region R does not exist"},
      {"fix w all wall/rognon kn 1000 damp 5 twisting marshall zplane 0 NULL",
       "give tangential as well"},
      {"fix t all friction/twisting marshall\nfix w all wall/rognon kn 1000 damp 5 zplane 0 "
       "NULL\npair_style granular/rognon\npair_coeff * * kn 1000 damp 5 tangential 1 0.5 "
       "0.5\nrun 0 post no",
       "needs the tangential term"},
  };
  for (const auto &[command, expected] : cases) {
    Lammps lmp;
    lmp.commands(grain_above_floor(3.0, COHESIVE));
    lmp.commands("unfix w");
    const std::string message = lmp.error_of(command);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "command: " << command << "\nmessage: " << message;
  }
  // a centre at or behind the plane
  Lammps lmp(GcTest::one_rank());
  lmp.commands(grain_above_floor(3.0, COHESIVE));
  lmp.commands("set atom 1 z 0.0");
  const std::string message = lmp.error_of("run 0 post no");
  EXPECT_NE(message.find("atom 1 has its centre at or beyond the wall"), std::string::npos)
      << message;
}
