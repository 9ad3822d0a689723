/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE: fix nph/sphere/ramp.  Runs on all ranks (ctest: 1, 2, 4).
------------------------------------------------------------------------- */

#include "lammps_test_util.h"

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "fix_nh.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using GcTest::Lammps;
using GcTest::max_relative_difference;
using GcTest::packing;

namespace {

const char FRICTIONAL[] = "pair_style granular/rognon\n"
                          "pair_coeff * * kn 1000 damp 200 tangential 285.7 0.5 0.5\n"
                          "velocity all set 0 0 0\n"
                          "timestep 0.005\n";

// the target pressure and the load carried: the last two elements of the fix vector
double target_of(Lammps &lmp, const char *id)
{
  auto *fix = lmp->modify->get_fix_by_id(id);
  return fix->compute_vector(fix->size_vector - 2);
}

double load_of(Lammps &lmp, const char *id)
{
  auto *fix = lmp->modify->get_fix_by_id(id);
  return fix->compute_vector(fix->size_vector - 1);
}

// the barostat mass of an iso fix without thermostat, from fix nh's vector:
// omega_dot is element 1, its kinetic energy 3/2 W omega_dot^2 element 9
double barostat_mass_of(Lammps &lmp, const char *id)
{
  auto *fix = lmp->modify->get_fix_by_id(id);
  const double omega_dot = fix->compute_vector(1);
  return fix->compute_vector(9) / (1.5 * omega_dot * omega_dot);
}

double simulation_time(Lammps &lmp)
{
  auto *update = lmp->update;
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

}    // namespace

TEST(PressureRamp, TargetFollowsSimulationTimeAcrossRunsAndTimesteps)
{
  Lammps lmp;
  lmp.commands(packing());
  lmp.commands(FRICTIONAL);
  lmp.commands("run 0 post no\n"    // the ramp starts at the time the fix is defined
               "fix baro all nph/sphere/ramp iso 0.002 0.05 5.0 ptemp 1e-4 ramp 20.0\n"
               "fix damp all viscous 0.5");
  const double t0 = simulation_time(lmp);
  auto expected = [&](double t) {
    return 0.002 + (0.05 - 0.002) * std::min(1.0, (t - t0) / 20.0);
  };
  const std::vector<std::pair<double, int>> schedule = {{0.005, 37}, {0.005, 500}, {0.0025, 211},
                                                        {0.01, 300}, {0.005, 999}, {0.005, 2500}};
  double tprev = t0;
  for (const auto &[dt, nsteps] : schedule) {
    lmp.commands(fmt::format("timestep {}\nrun {} post no", dt, nsteps));
    const double t = simulation_time(lmp);
    EXPECT_NEAR(t, tprev + dt * nsteps, 1e-9);
    tprev = t;
    EXPECT_NEAR(target_of(lmp, "baro"), expected(t), 1e-14) << "time " << t;
  }
  EXPECT_GT(tprev - t0, 20.0);    // the hold has been reached
  EXPECT_DOUBLE_EQ(target_of(lmp, "baro"), 0.05);
}

TEST(PressureRamp, OriginKeywordDelaysTheRamp)
{
  Lammps lmp;
  lmp.commands(packing());
  lmp.commands(FRICTIONAL);
  lmp.commands("fix baro all nph/sphere/ramp iso 0.0 0.01 5.0 ptemp 1e-4 ramp 10.0 origin 2.0\n"
               "fix damp all viscous 0.5\nrun 200 post no");
  EXPECT_DOUBLE_EQ(target_of(lmp, "baro"), 0.0);    // t = 1
  lmp.commands("run 800 post no");                  // t = 5
  EXPECT_NEAR(target_of(lmp, "baro"), 0.01 * 0.3, 1e-15);
}

TEST(PressureRamp, RestartInTheMiddleOfTheRampMatchesTheUninterruptedRun)
{
  const GcTest::ScratchFile restart("ramp", "restart");
  const std::string &file = restart.path;
  const std::string model = std::string(FRICTIONAL) +
      "fix baro all nph/sphere/ramp iso 0.0 0.02 5.0 ptemp 1e-4 ramp 20.0\n"
      "fix damp all viscous 0.5\n";
  std::vector<double> x_ref;
  double box_ref, target_ref;
  {
    Lammps lmp;
    lmp.commands(packing() + model);
    lmp.commands("run 1000 post no\nwrite_restart " + file + "\nrun 1000 post no");
    x_ref = lmp.gather("x");
    box_ref = lmp->domain->prd[0];
    target_ref = target_of(lmp, "baro");
  }
  Lammps lmp;
  lmp.commands("read_restart " + file +
               "\ncomm_modify vel yes\n"
               "fix baro all nph/sphere/ramp iso 0.0 0.02 5.0 ptemp 1e-4 ramp 20.0\n"
               "fix damp all viscous 0.5\nrun 1000 post no");
  EXPECT_DOUBLE_EQ(target_of(lmp, "baro"), target_ref);
  EXPECT_NEAR(target_ref, 0.02 * 10.0 / 20.0, 1e-15);
  EXPECT_NEAR(lmp->domain->prd[0], box_ref, 1e-12 * box_ref);
  EXPECT_LE(max_relative_difference(x_ref, lmp.gather("x")), 1e-12);
}

TEST(PressureRamp, ConstantTargetIsFixNphSphere)
{
  auto run = [&](const std::string &fix) {
    Lammps lmp;
    lmp.commands(packing() + FRICTIONAL + fix + "\nfix damp all viscous 0.5\nrun 2000 post no");
    return std::make_pair(lmp.gather("x"), lmp->domain->prd[0]);
  };
  auto [x_stock, box_stock] = run("fix baro all nph/sphere iso 0.01 0.01 5.0 ptemp 1e-4");
  auto [x_ramp, box_ramp] = run("fix baro all nph/sphere/ramp iso 0.01 0.01 5.0 ptemp 1e-4 ramp 7");
  EXPECT_DOUBLE_EQ(box_stock, box_ramp);
  EXPECT_LE(max_relative_difference(x_stock, x_ramp), 1e-15);
}

// a frictional packing under the ramp settles at the held stress
class PressureHold : public ::testing::TestWithParam<const char *> {};

TEST_P(PressureHold, MeasuredStressReachesTheTarget)
{
  const std::string coupling = GetParam();
  Lammps lmp;
  lmp.commands(packing());
  lmp.commands(FRICTIONAL);
  if (coupling == "tri") lmp.commands("change_box all triclinic");
  lmp.commands(fmt::format("fix baro all nph/sphere/ramp {} 0.0 0.02 5.0 ptemp 1e-4 ramp 20.0\n"
                           "fix damp all viscous 0.5\n"
                           "compute p all pressure thermo_temp\n"
                           "variable pxx equal c_p[1]\nvariable pyy equal c_p[2]\n"
                           "variable pzz equal c_p[3]\nvariable pxy equal c_p[4]\n"
                           "variable pxz equal c_p[5]\nvariable pyz equal c_p[6]\n"
                           "fix avg all ave/time 10 200 4000 v_pxx v_pyy v_pzz v_pxy v_pxz v_pyz\n"
                           "thermo_style custom step press f_avg[1]\n"
                           "run 12000 post no",
                           coupling));
  auto *avg = lmp->modify->get_fix_by_id("avg");
  const double target = 0.02;
  for (int k = 0; k < 3; k++) {
    const double diagonal = avg->compute_vector(k);
    if (coupling == "iso")
      EXPECT_NEAR(diagonal, target, 0.2 * target) << "component " << k;
    else
      EXPECT_NEAR(diagonal, target, 0.05 * target) << "component " << k;
  }
  const double mean =
      (avg->compute_vector(0) + avg->compute_vector(1) + avg->compute_vector(2)) / 3;
  EXPECT_NEAR(mean, target, 0.03 * target);
  if (coupling == "tri")
    for (int k = 3; k < 6; k++) EXPECT_NEAR(avg->compute_vector(k), 0.0, 0.05 * target);
}

INSTANTIATE_TEST_SUITE_P(Coupling, PressureHold, ::testing::Values("iso", "aniso", "tri"));

TEST(PressureRamp, TargetVariableReportsTheTargetWhateverTheCoupling)
{
  for (const char *coupling : {"iso", "aniso"}) {
    Lammps lmp;
    lmp.commands(packing());
    lmp.commands(FRICTIONAL);
    lmp.commands(fmt::format("fix baro all nph/sphere/ramp {} 0.0 0.02 5.0 ptemp 1e-4 ramp 10.0 "
                             "target ptarget\nfix damp all viscous 0.5",
                             coupling));
    for (int part = 1; part <= 3; part++) {
      lmp.commands("run 700 post no");    // to t = 3.5, 7, 10.5: in the ramp and after it
      const double reported = lmp->input->variable->compute_equal("v_ptarget");
      EXPECT_DOUBLE_EQ(reported, target_of(lmp, "baro")) << coupling << " run " << part;
      EXPECT_NEAR(reported, 0.02 * std::min(1.0, simulation_time(lmp) / 10.0), 1e-15);
    }
  }
  // an internal variable defined by the input is used; one of another style is an error
  {    // one instance at a time: LAMMPS 2025 gives a second one no plugin styles
    Lammps lmp;
    lmp.commands(packing());
    lmp.commands(FRICTIONAL);
    lmp.commands("variable mine internal -1\n"
                 "fix baro all nph/sphere/ramp iso 0.0 0.02 5.0 ptemp 1e-4 ramp 10.0 target mine\n"
                 "run 200 post no");
    EXPECT_NEAR(lmp->input->variable->compute_equal("v_mine"), 0.002, 1e-15);
  }
  Lammps other;
  other.commands(packing());
  other.commands(FRICTIONAL);
  const std::string message = other.error_of(
      "variable other equal 1\nfix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10 target "
      "other\nrun 0 post no");
  EXPECT_NE(message.find("target variable other exists and is not internal-style"),
            std::string::npos)
      << message;
}

TEST(PressureRamp, AllRanksAgreeWithOneRank)
{
  const std::string input = packing() + FRICTIONAL +
      "fix baro all nph/sphere/ramp iso 0.0 0.02 5.0 ptemp 1e-4 ramp 10.0\n"
      "fix damp all viscous 0.5\nrun 1500 post no";
  const auto runs = GcTest::on_one_and_all_ranks(input);
  EXPECT_LE(max_relative_difference(runs.one.x, runs.all.x), 1e-11);
}

// the packing of packing() in a box 8x larger: a dilute start that carries no pressure
const char DILUTE[] = "change_box all x scale 2 y scale 2 z scale 2 remap\n";

TEST(PressureRampLoadMass, MassGoesWithTheLoadCarriedAndOnlyGrows)
{
  Lammps lmp;
  lmp.commands(packing() + DILUTE + FRICTIONAL +
               "fix baro all nph/sphere/ramp iso 0.0 0.02 5.0 ptemp 1e-4 ramp 20.0 "
               "pdamp_unloaded 0.5\n"
               "fix damp all viscous 0.5");
  const double nkt = (lmp->atom->natoms + 1) * 1e-4;
  double previous = 0.0;
  for (int part = 0; part < 12; part++) {
    lmp.commands("run 500 post no");
    const double load = load_of(lmp, "baro");
    EXPECT_GE(load, previous) << "part " << part;
    EXPECT_LE(load, 1.0);
    previous = load;
    const double pdamp = 0.5 + load * (5.0 - 0.5);
    EXPECT_NEAR(barostat_mass_of(lmp, "baro"), nkt * pdamp * pdamp, 1e-8 * nkt * pdamp * pdamp)
        << "part " << part << " load " << load;
  }
  EXPECT_GT(previous, 0.0);
  EXPECT_DOUBLE_EQ(previous, 1.0);    // the hold: the grains have carried the final pressure
}

TEST(PressureRampLoadMass, LightUnloadedBarostatCollapsesTheGasSooner)
{
  auto volume_after = [&](const std::string &keyword, int nsteps) {
    Lammps lmp;
    lmp.commands(packing() + DILUTE + FRICTIONAL +
                 "fix baro all nph/sphere/ramp iso 0.0 0.02 5.0 ptemp 1e-4 ramp 20.0 " + keyword +
                 "\nfix damp all viscous 0.5\n" + fmt::format("run {} post no", nsteps));
    return lmp->domain->xprd * lmp->domain->yprd * lmp->domain->zprd;
  };
  const double start = 8 * 7 * 7 * 7;
  const double heavy = volume_after("", 400);
  const double light = volume_after("pdamp_unloaded 0.5", 400);
  EXPECT_LT(heavy, start);
  EXPECT_LT(light, 0.9 * heavy) << "heavy " << heavy << " light " << light;
  // Pdamp itself as the unloaded damping time is the barostat without the keyword
  const double same = volume_after("pdamp_unloaded 5.0", 400);
  EXPECT_NEAR(same, heavy, 1e-12 * heavy);
}

TEST(PressureRampLoadMass, HoldsTheFinalPressure)
{
  Lammps lmp;
  lmp.commands(packing() + DILUTE + FRICTIONAL +
               "fix baro all nph/sphere/ramp iso 0.0 0.02 5.0 ptemp 1e-4 ramp 20.0 "
               "pdamp_unloaded 0.5\n"
               "fix damp all viscous 0.5\n"
               "compute p all pressure thermo_temp\n"
               "fix avg all ave/time 10 200 4000 c_p\n"
               "run 16000 post no");
  EXPECT_NEAR(lmp->modify->get_fix_by_id("avg")->compute_scalar(), 0.02, 0.03 * 0.02);
}

TEST(PressureRampLoadMass, RestartInTheMiddleOfTheRampMatchesTheUninterruptedRun)
{
  const GcTest::ScratchFile restart("ramp_load", "restart");
  const std::string model = std::string(DILUTE) + FRICTIONAL +
      "fix baro all nph/sphere/ramp iso 0.0 0.02 5.0 ptemp 1e-4 ramp 20.0 pdamp_unloaded 0.5\n"
      "fix damp all viscous 0.5\n";
  std::vector<double> x_ref;
  double box_ref, load_ref, load_written;
  {
    Lammps lmp;
    lmp.commands(packing() + model);
    lmp.commands("run 1500 post no\nwrite_restart " + restart.path);
    load_written = load_of(lmp, "baro");
    lmp.commands("run 1000 post no");
    x_ref = lmp.gather("x");
    box_ref = lmp->domain->prd[0];
    load_ref = load_of(lmp, "baro");
  }
  EXPECT_GT(load_written, 0.0);
  EXPECT_LT(load_written, load_ref);
  Lammps lmp;
  lmp.commands("read_restart " + restart.path +
               "\ncomm_modify vel yes\n"
               "fix baro all nph/sphere/ramp iso 0.0 0.02 5.0 ptemp 1e-4 ramp 20.0 "
               "pdamp_unloaded 0.5\nfix damp all viscous 0.5\nrun 0 post no");
  EXPECT_DOUBLE_EQ(load_of(lmp, "baro"), load_written);
  lmp.commands("run 1000 post no");
  // on several ranks the sums run in another order after the restart
  EXPECT_NEAR(load_of(lmp, "baro"), load_ref, 1e-10 * load_ref);
  EXPECT_NEAR(lmp->domain->prd[0], box_ref, 1e-12 * box_ref);
  EXPECT_LE(max_relative_difference(x_ref, lmp.gather("x")), 1e-12);
}

// the restart layout before keyword pdamp_unloaded: ramp origin and ramp time
TEST(PressureRampLoadMass, ReadsTheFirstRestartLayout)
{
  const std::string fix = "fix baro all nph/sphere/ramp iso 0.002 0.02 5.0 ptemp 1e-4 ramp 20.0";
  Lammps lmp;
  lmp.commands(packing() + FRICTIONAL + fix + "\nfix damp all viscous 0.5\nrun 300 post no");
  auto *baro = dynamic_cast<LAMMPS_NS::FixNH *>(lmp->modify->get_fix_by_id("baro"));
  ASSERT_NE(baro, nullptr);
  std::vector<double> state(256);    // far more than fix nh's state of an iso barostat
  const int n = baro->pack_restart_data(state.data());
  ASSERT_LT(n, 256);
  // this layout: ..., origin, layout marker, ramp time, load
  EXPECT_DOUBLE_EQ(state[n - 4], 0.0);
  EXPECT_LT(state[n - 3], 0.0);
  EXPECT_DOUBLE_EQ(state[n - 2], 20.0);
  EXPECT_GT(state[n - 1], 0.0);
  // the first layout ends at origin and ramp time; another origin, to see it read
  std::vector<double> first(state.begin(), state.begin() + n - 4);
  first.push_back(1.0);
  first.push_back(20.0);
  lmp.commands(fix + " pdamp_unloaded 0.5");
  lmp->modify->get_fix_by_id("baro")->restart(reinterpret_cast<char *>(first.data()));
  EXPECT_EQ(load_of(lmp, "baro"), 0.0);
  auto expected = [&] {
    return 0.002 + 0.018 * (simulation_time(lmp) - 1.0) / 20.0;
  };
  lmp.commands("run 0 post no");    // t = 1.5
  EXPECT_NEAR(target_of(lmp, "baro"), expected(), 1e-15);
  lmp.commands("run 1000 post no");    // t = 6.5
  EXPECT_NEAR(target_of(lmp, "baro"), expected(), 1e-15);
  EXPECT_GT(load_of(lmp, "baro"), 0.0);    // found again from the pressure
}

TEST(PressureRampBadInput, ErrorsNameTheProblem)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4", "ramp TAU_RAMP"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp", "ramp"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 0", "must be > 0"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp -3", "must be > 0"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10 origin", "origin"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10 target", "target"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10 target 1-x", "variable name"},
      {"group one id 1\nfix b one nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10", "group all"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10 bogus 3", "bogus"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10 pdamp_unloaded", "pdamp_unloaded"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10 pdamp_unloaded 0",
       "pdamp_unloaded must be > 0, got 0"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10 pdamp_unloaded -1",
       "pdamp_unloaded must be > 0, got -1"},
      {"fix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10 pdamp_unloaded 6",
       "pdamp_unloaded 6 exceeds Pdamp 5"},
      {"fix b all nph/sphere/ramp iso 0 0 5 ptemp 1e-4 ramp 10 pdamp_unloaded 1",
       "pdamp_unloaded needs a positive final pressure"},
      {"set group all omega 0 0 0\nfix b all nph/sphere/ramp iso 0 1 5 ramp 10\nrun 0 post no",
       "ptemp"},
      {"change_box all boundary p p f\nfix b all nph/sphere/ramp iso 0 1 5 ptemp 1e-4 ramp 10",
       "non-periodic"},
  };
  for (const auto &[command, expected] : cases) {
    Lammps lmp;
    lmp.commands(packing());
    lmp.commands(FRICTIONAL);
    const std::string message = lmp.error_of(command);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "command: " << command << "\nmessage: " << message;
  }
}
