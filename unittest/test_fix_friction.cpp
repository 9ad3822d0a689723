/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE: fix friction/rolling and fix friction/twisting on the
   contacts of pair granular/rognon.  Runs on all ranks (ctest: 1, 2, 4).
------------------------------------------------------------------------- */

#include "lammps_test_util.h"

#include "fix.h"
#include "modify.h"
#include "neighbor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using GcTest::Lammps;
using GcTest::max_relative_difference;
using GcTest::packing;
using GcTest::two_grains;

namespace {

const char STOCK_SLIDING[] = "pair_style granular\n"
                             "pair_coeff * * hertz 1000 50 damping viscoelastic "
                             "tangential linear_history 285.7 0.5 0.5 rolling sds 285.7 0.5 0.5 ";
const char OURS_SLIDING[] = "pair_style granular/rognon\n"
                            "pair_coeff * * kn 1000 damp 50 tangential 285.7 0.5 0.5\n"
                            "fix roll all friction/rolling 285.7 0.5 0.5\n";

// the model 4 contact law: cohesion, sliding, rolling and twisting friction
const char FULL_MODEL[] =
    "pair_style granular/rognon\n"
    "pair_coeff * * kn 1000 damp 200 cohesion 0.01 0.01 tangential 285.7 0.5 0.5\n"
    "fix roll all friction/rolling 285.7 0.5 0.5\n"
    "fix twist all friction/twisting marshall\n"
    "fix 1 all nve/sphere\n";

// the test packing in a closed box on one rank: no periodic images, no atom
// sorting, no migration, so that no contact ever changes its orientation in
// the neighbor list (see the Rebuilds test for why that matters)
std::string closed_packing()
{
  return "units lj\n"
         "atom_style sphere\n"
         "atom_modify map array sort 0 0\n"
         "comm_modify vel yes\n"
         "newton off\n"
         "read_data " GC_TEST_INPUTS "/data.granular\n"
         "change_box all x final -3 10 y final -3 10 z final -3 10 boundary f f f\n"
         "neighbor 0.1 bin\n"
         "neigh_modify every 1 delay 0 check yes\n"
         "timestep 0.001\n";
}

struct Snapshot {
  std::vector<double> f0, t0, f1, t1;
  LAMMPS_NS::bigint rebuilds;
};

Snapshot run_closed(const std::string &model)
{
  Lammps lmp(GcTest::one_rank());
  lmp.commands(closed_packing());
  lmp.commands(model);
  lmp.commands("fix 1 all nve/sphere\nrun 0 post no");
  Snapshot s;
  s.f0 = lmp.gather("f");
  s.t0 = lmp.gather("torque");
  lmp.commands("run 1000 post no");
  s.f1 = lmp.gather("f");
  s.t1 = lmp.gather("torque");
  s.rebuilds = lmp->neighbor->ncalls;
  return s;
}

// forces and torques of ours against stock pair granular at step 0 and 1000
void expect_matches_stock(const Snapshot &stock, const Snapshot &ours, const std::string &label)
{
  const double df0 = max_relative_difference(stock.f0, ours.f0);
  const double dt0 = max_relative_difference(stock.t0, ours.t0);
  const double df1 = max_relative_difference(stock.f1, ours.f1);
  const double dt1 = max_relative_difference(stock.t1, ours.t1);
  if (GcTest::comm_rank() == 0)
    fmt::print("{}: step 0 force {:.3g} torque {:.3g}; step 1000 force {:.3g} torque {:.3g}; {} "
               "neighbor list builds\n",
               label, df0, dt0, df1, dt1, ours.rebuilds);
  EXPECT_LE(df0, 1e-12) << label;
  EXPECT_LE(dt0, 1e-12) << label;
  EXPECT_LE(df1, 1e-6) << label;
  EXPECT_LE(dt1, 1e-6) << label;
}

}    // namespace

/* ----------------------------------------------------------------------
   stock pair granular with rolling sds and twisting marshall / sds
------------------------------------------------------------------------- */

class FrictionOracle : public ::testing::TestWithParam<std::pair<const char *, const char *>> {};

TEST_P(FrictionOracle, MatchesPairGranularWithRollingAndTwisting)
{
  const auto [stock_twist, our_twist] = GetParam();
  auto stock = run_closed(std::string(STOCK_SLIDING) + "twisting " + stock_twist);
  auto ours =
      run_closed(std::string(OURS_SLIDING) + "fix twist all friction/twisting " + our_twist);
  EXPECT_GE(ours.rebuilds, 5);
  expect_matches_stock(stock, ours, fmt::format("friction oracle (twisting {})", our_twist));
}

INSTANTIATE_TEST_SUITE_P(Twisting, FrictionOracle,
                         ::testing::Values(std::make_pair("marshall", "marshall"),
                                           std::make_pair("sds 2.0 0.01 0.1", "sds 2.0 0.01 0.1")));

/* ----------------------------------------------------------------------
   per type pair: rolling and twisting coefficients in pair_coeff
------------------------------------------------------------------------- */

namespace {

// stock pair_coeff of one type pair with rolling sds and twisting sds
std::string stock_pair(const char *types, const char *rolling, const char *twisting)
{
  return fmt::format("pair_coeff {} hertz 1000 50 damping viscoelastic tangential linear_history "
                     "285.7 0.5 0.5 rolling sds {} twisting sds {}\n",
                     types, rolling, twisting);
}

std::string our_pair(const char *types, const std::string &extra)
{
  return fmt::format("pair_coeff {} kn 1000 damp 50 tangential 285.7 0.5 0.5 {}\n", types, extra);
}

// the three coefficient sets of the bidisperse test packing
const char *ROLL11 = "285.7 0.5 0.5", *ROLL22 = "100 0.3 0.2", *ROLL12 = "150 0.4 0.3";
const char *TWIST11 = "2.0 0.01 0.1", *TWIST22 = "1.0 0.02 0.05", *TWIST12 = "1.5 0.015 0.07";

// geometric mean of two coefficient triples, printed exactly
std::string mixed(const char *a, const char *b)
{
  double x[3], y[3];
  std::sscanf(a, "%lf %lf %lf", &x[0], &x[1], &x[2]);
  std::sscanf(b, "%lf %lf %lf", &y[0], &y[1], &y[2]);
  return fmt::format("{:.17g} {:.17g} {:.17g}", std::sqrt(x[0] * y[0]), std::sqrt(x[1] * y[1]),
                     std::sqrt(x[2] * y[2]));
}

}    // namespace

TEST(PerTypePair, MatchesPairGranularWithDifferentCoefficientsPerPair)
{
  auto stock = run_closed("pair_style granular\n" + stock_pair("1 1", ROLL11, TWIST11) +
                          stock_pair("2 2", ROLL22, TWIST22) + stock_pair("1 2", ROLL12, TWIST12));
  auto ours =
      run_closed("pair_style granular/rognon\n" +
                 our_pair("1 1", fmt::format("rolling {} twisting sds {}", ROLL11, TWIST11)) +
                 our_pair("2 2", fmt::format("rolling {} twisting sds {}", ROLL22, TWIST22)) +
                 our_pair("1 2", fmt::format("rolling {} twisting sds {}", ROLL12, TWIST12)));
  expect_matches_stock(stock, ours, "per-type-pair oracle");
  // the coefficients matter: one set for all pairs gives other torques
  auto uniform =
      run_closed("pair_style granular/rognon\n" +
                 our_pair("* *", fmt::format("rolling {} twisting sds {}", ROLL11, TWIST11)));
  EXPECT_GT(max_relative_difference(uniform.t1, ours.t1), 1e-3);
}

TEST(PerTypePair, UnsetPairsMixAndTheFixesFillWhatPairCoeffLeaves)
{
  // 1-2 not given: geometric means of 1-1 and 2-2
  const std::string explicit12 = "pair_style granular/rognon\n" +
      our_pair("1 1", fmt::format("rolling {} twisting sds {}", ROLL11, TWIST11)) +
      our_pair("2 2", fmt::format("rolling {} twisting sds {}", ROLL22, TWIST22)) +
      our_pair("1 2",
               fmt::format("rolling {} twisting sds {}", mixed(ROLL11, ROLL22),
                           mixed(TWIST11, TWIST22)));
  auto reference = run_closed(explicit12);
  auto mixing =
      run_closed("pair_style granular/rognon\n" +
                 our_pair("1 1", fmt::format("rolling {} twisting sds {}", ROLL11, TWIST11)) +
                 our_pair("2 2", fmt::format("rolling {} twisting sds {}", ROLL22, TWIST22)));
  EXPECT_EQ(max_relative_difference(reference.f1, mixing.f1), 0.0);
  EXPECT_EQ(max_relative_difference(reference.t1, mixing.t1), 0.0);
  // the fixes give 1-1 its terms; 1-2 mixes the fixes' 1-1 with 2-2's own
  auto filled = run_closed(
      "pair_style granular/rognon\n" + our_pair("1 1", "") +
      our_pair("2 2", fmt::format("rolling {} twisting sds {}", ROLL22, TWIST22)) +
      fmt::format("fix roll all friction/rolling {}\nfix twist all friction/twisting sds {}\n",
                  ROLL11, TWIST11));
  EXPECT_EQ(max_relative_difference(reference.f1, filled.f1), 0.0);
  EXPECT_EQ(max_relative_difference(reference.t1, filled.t1), 0.0);
}

TEST(PerTypePair, CoefficientsSurviveDataFilesAndRestarts)
{
  const GcTest::ScratchFile data("per_type", "data");
  const std::string model = "pair_style granular/rognon\n" +
      our_pair("1 1", fmt::format("rolling {} twisting marshall", ROLL11)) +
      our_pair("2 2", fmt::format("rolling {} twisting marshall", ROLL22)) +
      "fix 1 all nve/sphere\n";
  // the data file holds every pair's coefficients: no pair_coeff needed.  Runs
  // are compared with runs split the same way: in LAMMPS a run boundary and a
  // write_restart between runs change the contact history's last digits
  // (stock pair granular too), which the packing amplifies
  const auto plain = GcTest::run_state(MPI_COMM_WORLD,
                                       packing() + model + "write_data " + data.path +
                                           " pair ij\nrun 300 post no\nrun 300 post no");
  const auto from_data = GcTest::run_state(
      MPI_COMM_WORLD,
      "units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
      "pair_style granular/rognon\nread_data " +
          data.path +
          "\n"
          "timestep 0.001\nfix 1 all nve/sphere\nrun 300 post no\nrun 300 post no");
  EXPECT_LE(max_relative_difference(plain.x, from_data.x), 1e-14);
  EXPECT_LE(max_relative_difference(plain.torque, from_data.torque), 1e-12);
  const auto runs =
      GcTest::restart_continuation("per_type", packing() + model + "run 300 post no",
                                   "comm_modify vel yes\nfix 1 all nve/sphere", "run 300 post no");
  EXPECT_LE(max_relative_difference(runs.uninterrupted.x, runs.continued.x), 1e-14);
  EXPECT_LE(max_relative_difference(runs.uninterrupted.torque, runs.continued.torque), 1e-12);
}

/* ----------------------------------------------------------------------
   re-neighboring changes nothing: a run that rebuilds its lists every step
   equals one that never rebuilds them.  A contact may change orientation in
   a rebuilt list; its rolling and twisting springs must then be carried over
   unchanged (they are the same seen from either grain).
------------------------------------------------------------------------- */

class Rebuilds : public ::testing::TestWithParam<const char *> {};

TEST_P(Rebuilds, ChangeNothingWithRollingAndTwisting)
{
  auto run = [&](const char *neighbor) {
    Lammps lmp;
    lmp.commands(packing(GetParam()));
    lmp.commands("atom_modify sort 0 0\n");
    lmp.commands(neighbor);
    lmp.commands(FULL_MODEL);
    lmp.commands("run 1000 post no");
    return std::make_pair(lmp.gather("torque"), lmp->neighbor->ncalls);
  };
  // skin 1.0 exceeds twice the largest displacement of the run: one list is enough
  auto [t_once, builds_once] = run("neighbor 1.0 bin\nneigh_modify every 100000 check no");
  auto [t_often, builds_often] = run("neighbor 0.3 bin\nneigh_modify every 1 delay 0 check no");
  EXPECT_LE(builds_once, 1);
  EXPECT_GE(builds_often, 5);
  EXPECT_LE(max_relative_difference(t_once, t_often), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Newton, Rebuilds, ::testing::Values("on", "off"));

/* ----------------------------------------------------------------------
   analytic: grains held in place, relative rotation imposed
------------------------------------------------------------------------- */

// rolling: v_roll = R_eff (w_1 - w_2) x n; torque -R_eff min((k_r n dt + g_r) R_eff w, mu_r F_n0)
TEST(RollingContact, TorqueFollowsTheSpringThenSaturates)
{
  const double kn = 1000.0, fc = 0.05, kr = 285.7, gr = 0.5, mur = 0.5, delta = 0.01, reff = 0.25,
               w = 0.4, dt = 0.001;
  Lammps lmp;
  lmp.commands(two_grains(1.0, 1.0, 1.0 - delta));
  lmp.commands(fmt::format("pair_style granular/rognon fncrit shifted\n"
                           "pair_coeff * * kn {} damp 200 cohesion {} 0.01\n"
                           "fix roll all friction/rolling {} {} {}\n"
                           "set atom 1 omega 0 0 {}",
                           kn, fc, kr, gr, mur, w));
  const double fne = kn * sqrt(reff * delta) * delta - fc;
  const double limit = mur * fabs(fne + 2.0 * fc);
  bool saturated = false;
  for (int nstep = 1; nstep <= 300; nstep++) {
    lmp.commands("run 1 post no");
    const double trial = (kr * nstep * dt + gr) * reff * w;
    const double expected = reff * std::min(trial, limit);
    auto t = lmp.gather("torque");
    ASSERT_NEAR(t[2], -expected, 1e-12) << "step " << nstep;
    ASSERT_NEAR(t[5], expected, 1e-12) << "step " << nstep;
    ASSERT_NEAR(t[0], 0.0, 1e-15);
    auto f = lmp.gather("f");
    ASSERT_NEAR(f[1], 0.0, 1e-15);    // rolling resistance exerts no force
    auto *fix = lmp->modify->get_fix_by_id("roll");
    ASSERT_DOUBLE_EQ(fix->compute_vector(0), 1.0);
    ASSERT_DOUBLE_EQ(fix->compute_vector(1), trial > limit ? 1.0 : 0.0);
    if (trial > limit) saturated = true;
  }
  EXPECT_TRUE(saturated);
}

// twisting about the normal n = -x with rate Omega = (w_1 - w_2) . n = -w
class TwistingContact : public ::testing::TestWithParam<bool> {};

TEST_P(TwistingContact, MomentFollowsTheSpringThenSaturates)
{
  const bool marshall = GetParam();
  const double kn = 1000.0, eta_n0 = 200.0, fc = 0.05, kt = 285.7, xgt = 0.5, mus = 0.5;
  const double delta = 0.01, reff = 0.25, meff = 0.5, w = 0.6, dt = 0.001;
  const double a = sqrt(reff * delta);
  const double fn0 = fabs(kn * a * delta - fc + 2.0 * fc);
  double ktw = 3.0, gtw = 0.05, mc = 0.02 * fn0;
  std::string fix = "fix twist all friction/twisting sds 3.0 0.05 0.02";
  if (marshall) {
    ktw = 0.5 * kt * a * a;
    gtw = 0.5 * xgt * eta_n0 * meff * a * a * a;
    mc = 2.0 / 3.0 * a * mus * fn0;
    fix = "fix twist all friction/twisting marshall";
  }
  Lammps lmp;
  lmp.commands(two_grains(1.0, 1.0, 1.0 - delta));
  lmp.commands(fmt::format("pair_style granular/rognon fncrit shifted\n"
                           "pair_coeff * * kn {} damp {} cohesion {} 0.01 tangential {} {} {}\n"
                           "{}\n"
                           "set atom 1 omega {} 0 0",
                           kn, eta_n0, fc, kt, xgt, mus, fix, w));
  bool saturated = false;
  for (int nstep = 1; nstep <= 400; nstep++) {
    lmp.commands("run 1 post no");
    const double trial = (ktw * nstep * dt + gtw) * w;
    const double expected = std::min(trial, mc);
    auto t = lmp.gather("torque");
    // moment M = +expected along n = -x on grain 1, opposite on grain 2
    ASSERT_NEAR(t[0], -expected, 1e-13) << "step " << nstep;
    ASSERT_NEAR(t[3], expected, 1e-13) << "step " << nstep;
    ASSERT_NEAR(t[1], 0.0, 1e-15);
    ASSERT_NEAR(t[2], 0.0, 1e-15);
    if (trial > mc) saturated = true;
  }
  EXPECT_TRUE(saturated);
}

INSTANTIATE_TEST_SUITE_P(Model, TwistingContact, ::testing::Values(true, false));

// a spinning grain stuck to another by cohesion: the resistance brings the
// relative rotation to rest; the elastic springs ring while they are damped,
// so the envelope (largest value over windows of 1000 steps) is followed
class SpinDecay : public ::testing::TestWithParam<const char *> {};

TEST_P(SpinDecay, RelativeRotationDecays)
{
  const double delta_eq = std::cbrt(0.5 * 0.5 / (1000.0 * 1000.0 * 0.25));
  Lammps lmp;
  lmp.commands(two_grains(1.0, 1.0, 1.0 - delta_eq));
  lmp.commands("pair_style granular/rognon fncrit shifted\n"
               "pair_coeff * * kn 1000 damp 200 cohesion 0.5 0.01 tangential 285.7 0.5 0.5\n"
               "fix roll all friction/rolling 285.7 0.5 0.5\n"
               "fix twist all friction/twisting marshall\n"
               "fix 1 all nve/sphere\n"
               "timestep 0.002\n");
  lmp.commands(GetParam());
  lmp.commands("run 0 post no");
  auto relative_spin = [&]() {
    auto w = lmp.gather("omega");
    return std::hypot(w[0] - w[3], w[1] - w[4], w[2] - w[5]);
  };
  const double rel0 = relative_spin();
  std::vector<double> envelope;
  for (int window = 0; window < 50; window++) {
    double largest = 0.0;
    for (int chunk = 0; chunk < 20; chunk++) {
      lmp.commands("run 50 post no");
      largest = std::max(largest, relative_spin());
    }
    envelope.push_back(largest);
  }
  for (std::size_t k = 1; k < envelope.size(); k++)
    EXPECT_LE(envelope[k], 1.05 * envelope[k - 1] + 1e-6) << "window " << k;
  EXPECT_LT(envelope.back(), 0.05 * rel0);
  // still in contact: cohesion holds the pair together
  auto x = lmp.gather("x");
  EXPECT_LT(std::hypot(x[3] - x[0], x[4] - x[1], x[5] - x[2]), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Axis, SpinDecay,
                         ::testing::Values("set atom 1 omega 0.5 0 0", "set atom 1 omega 0 0 0.5",
                                           "set atom 1 omega 0.3 0.4 0.2"));

/* ----------------------------------------------------------------------
   outputs, parallel runs, restarts
------------------------------------------------------------------------- */

TEST(FrictionOutput, CountsTheTouchingContacts)
{
  Lammps lmp;
  lmp.commands(packing());
  lmp.commands(FULL_MODEL);
  lmp.commands("run 200 post no");
  // brute force: touching pairs with minimum image
  auto x = lmp.gather("x");
  auto rad = lmp.gather("radius", 1);
  const int n = static_cast<int>(rad.size());
  int touching = 0;
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++) {
      double rsq = 0.0;
      for (int d = 0; d < 3; d++) {
        double del = x[3 * i + d] - x[3 * j + d];
        del -= 7.0 * std::round(del / 7.0);
        rsq += del * del;
      }
      if (rsq < (rad[i] + rad[j]) * (rad[i] + rad[j])) touching++;
    }
  for (const char *id : {"roll", "twist"}) {
    auto *fix = lmp->modify->get_fix_by_id(id);
    EXPECT_DOUBLE_EQ(fix->compute_vector(0), touching) << id;
    EXPECT_LE(fix->compute_vector(1), fix->compute_vector(0)) << id;
    EXPECT_GT(fix->compute_vector(1), 0.0) << id;
    EXPECT_DOUBLE_EQ(fix->compute_vector(2), fix->compute_vector(1) / fix->compute_vector(0));
  }
  EXPECT_GT(touching, 20);
}

TEST(FrictionParallel, AllRanksAgreeWithOneRank)
{
  const auto runs = GcTest::on_one_and_all_ranks(packing() + FULL_MODEL + "run 1000 post no");
  EXPECT_LE(max_relative_difference(runs.one.x, runs.all.x), 1e-12);
  EXPECT_LE(max_relative_difference(runs.one.torque, runs.all.torque), 1e-9);
}

TEST(FrictionRestart, ContinuationMatchesTheUninterruptedRun)
{
  const std::string fixes = "comm_modify vel yes\n"
                            "fix roll all friction/rolling 285.7 0.5 0.5\n"
                            "fix twist all friction/twisting marshall\n"
                            "fix 1 all nve/sphere";
  const auto runs = GcTest::restart_continuation(
      "friction", packing() + FULL_MODEL + "run 500 post no", fixes, "run 500 post no");
  EXPECT_LE(max_relative_difference(runs.uninterrupted.x, runs.continued.x), 1e-13);
  EXPECT_LE(max_relative_difference(runs.uninterrupted.torque, runs.continued.torque), 1e-10);
}

TEST(FrictionRestart, MissingFixIsAnError)
{
  const GcTest::ScratchFile file("friction_missing", "restart");
  {
    Lammps lmp;
    lmp.commands(packing() + FULL_MODEL + "run 50 post no\nwrite_restart " + file.path);
  }
  Lammps lmp;
  lmp.commands("read_restart " + file.path +
               "\ncomm_modify vel yes\nfix roll all friction/rolling 285.7 0.5 0.5\n"
               "fix 1 all nve/sphere");
  const std::string message = lmp.error_of("run 10 post no");
  EXPECT_NE(message.find("restart file holds contact history"), std::string::npos) << message;
  EXPECT_NE(message.find("twisting"), std::string::npos) << message;
}

/* ----------------------------------------------------------------------
   bad input
------------------------------------------------------------------------- */

TEST(FrictionBadInput, ErrorsNameTheOffendingWord)
{
  const std::string pair =
      "pair_style granular/rognon\npair_coeff * * kn 1000 damp 10 tangential 285.7 0.5 0.5\n";
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      // setup, failing command, expected text
      {pair, "fix r all friction/rolling 1 2", "k_r g_r mu_r"},
      {pair, "fix r all friction/rolling 1 -2 3", "damping g_r"},
      {pair, "fix r all friction/rolling 1 2 abc", "abc"},
      {pair + "group one id 1", "fix r one friction/rolling 1 2 3", "group all"},
      {pair, "fix t all friction/twisting", "friction/twisting"},
      {pair, "fix t all friction/twisting twirl", "twirl"},
      {pair, "fix t all friction/twisting marshall 1", "marshall takes no values"},
      {pair, "fix t all friction/twisting sds 1 2", "k_tw g_tw mu_tw"},
      {pair, "fix t all friction/twisting sds 1 2 -3", "mu_tw"},
      {pair + "fix r all friction/rolling 1 2 3\nfix r2 all friction/rolling 1 2 3",
       "run 0 post no", "defined only once"},
      {"pair_style zero 2.0\npair_coeff * *\nfix r all friction/rolling 1 2 3", "run 0 post no",
       "requires pair_style granular/rognon"},
      {"pair_style granular/rognon\npair_coeff * * kn 1000 damp 10\n"
       "fix t all friction/twisting marshall",
       "run 0 post no", "tangential"},
      {pair + "run 0 post no\nfix r all friction/rolling 1 2 3", "run 0 post no",
       "before the first run"},
      // the message says where each term comes from
      {"pair_style granular/rognon\npair_coeff * * kn 1000 damp 10 tangential 285.7 0.5 0.5 "
       "rolling 1 2 3\nrun 0 post no\nfix t all friction/twisting marshall",
       "run 0 post no", "rolling (pair_coeff rolling) + twisting (fix friction/twisting)"},
  };
  for (const auto &[setup, command, expected] : cases) {
    Lammps lmp;
    lmp.commands(packing());
    lmp.commands(setup);
    const std::string message = lmp.error_of(command);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "command: " << command << "\nmessage: " << message;
  }
}

/* ----------------------------------------------------------------------
   model 4 contact law over a long run: finite, friction active
------------------------------------------------------------------------- */

TEST(FrictionLongRun, Model4StaysFinite)
{
  Lammps lmp;
  lmp.commands(packing());
  lmp.commands(FULL_MODEL);
  lmp.commands("timestep 0.005\nrun 20000 post no");
  for (const char *name : {"x", "v", "omega", "f", "torque"})
    for (double value : lmp.gather(name)) ASSERT_TRUE(std::isfinite(value)) << name;
  EXPECT_GT(lmp->modify->get_fix_by_id("roll")->compute_vector(0), 0.0);
}
