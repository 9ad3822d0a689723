#!/usr/bin/python3
"""Tests of the analysis tools on small synthetic outputs (run by ctest)."""

import contextlib
import io
import math
import os
import pathlib
import stat
import subprocess
import sys
import tempfile
import textwrap
import unittest

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "bench"))
import collapse  # noqa: E402
import gc_analysis  # noqa: E402
import kinetics  # noqa: E402
import knob_map  # noqa: E402
import lammps_runs  # noqa: E402
import plots  # noqa: E402
import sensitivity  # noqa: E402
import sizes  # noqa: E402
import stiffness_dt  # noqa: E402
import sweep  # noqa: E402
import tradeoff  # noqa: E402

PAPER = gc_analysis.PAPER_MODEL4


def write_table(path, model=4, tau=100.0, hold=50.0, rows=None, phi_end=0.4):
    """A settle.dat as in.settle writes it; phi rises to phi_end."""
    times = np.linspace(0.0, tau + hold, 16)
    phi = 0.05 + (phi_end - 0.05) * np.minimum(1.0, times / tau)
    lines = [f"# model {model} n 500 tau_ramp {tau:g} hold {hold:g} P_targ 1e-3 seed 1 dt 0.01",
             "# " + " ".join(gc_analysis.COLUMNS)]
    for k, t in enumerate(times if rows is None else times[:rows]):
        target = 1e-3 * min(1.0, t / tau)
        lines.append(f"{t:g} {phi[k]:.6f} {target:g} {0.98 * target:g} {0.5 / (1 + k):.6f} "
                     f"{k} {k // 4} {20 - k}")
    path.write_text("\n".join(lines) + "\n")


def write_grid(path, labels):
    """A 'dump grid' file of one label per subcell (x fastest)."""
    nz, ny, nx = labels.shape
    header = textwrap.dedent(f"""\
        ITEM: TIMESTEP
        100
        ITEM: BOX BOUNDS pp pp pp
        0 {nx * 1.1}
        0 {ny * 1.1}
        0 {nz * 1.1}
        ITEM: DIMENSION
        3
        ITEM: GRID SIZE nx ny nz
        {nx} {ny} {nz}
        ITEM: GRID CELLS c_v:grid:label
        """)
    path.write_text(header + "\n".join(str(v) for v in labels.ravel()) + "\n")


class CollapseTest(unittest.TestCase):
    """tools/collapse.py on tables of a made-up phi_settled(tau_ramp, F_c)."""

    HEADER = "gc_fncrit\tgc_Fc\tmodel\ttau_ramp\tseed\tn\thold\tphi_settled\n"

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.path = pathlib.Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def table(self, name, law, fcs, taus, column=True):
        lines = [self.HEADER if column else self.HEADER.replace("gc_Fc\t", "")]
        for fc in fcs:
            for tau in taus:
                for seed, noise in ((1, 0.001), (2, -0.001)):
                    cells = ["elastic", f"{fc:g}", "4", f"{tau:g}", str(seed), "1000", "1000",
                             f"{law(tau, fc) + noise:.6f}"]
                    if not column:
                        del cells[1]
                    lines.append("\t".join(cells) + "\n")
        (self.path / name).write_text("".join(lines))
        return str(self.path / name)

    def test_a_curve_of_tau_fc_squared_is_found(self):
        def law(tau, fc):
            x = math.log10(tau * fc ** 2)
            return 0.4 - 0.06 * x + 0.004 * x * x

        fitted = self.table("fc.tsv", law, (0.01, 0.02), (100, 1000, 10000))
        # a table without the knob's column gets its value from the filter
        base = self.table("base.tsv", law, (0.05,), (100, 1000, 10000), column=False)
        check = self.table("check.tsv", law, (0.2,), (100,))
        out = self.path / "out"
        with contextlib.redirect_stdout(io.StringIO()) as printed:
            self.assertEqual(collapse.main([fitted, base + ":gc_Fc=0.05,gc_fncrit=elastic",
                                            "--knob", "gc_Fc", "--predict", check,
                                            "--out", str(out)]), 0)
        text = printed.getvalue()
        self.assertIn("9 means, beta(gc_Fc) = 2 (range", text)
        self.assertIn("seed scatter 0.0010", text)
        self.assertRegex(text, r"predicted gc_Fc = 0.2, tau_ramp 100: measured 0.\d+ \+- 0.0010 "
                               r"\(2 seeds\), curve 0.\d+, difference [+-]0.000\d")
        self.assertGreater((out / "collapse.png").stat().st_size, 5000)

    def test_two_knobs_are_scanned_together(self):
        def law(tau, fc, d):
            x = math.log10(tau * fc ** 2 * d)
            return 0.3 - 0.05 * x

        for d in (0.005, 0.03):
            self.table(f"d{d:g}.tsv", lambda tau, fc: law(tau, fc, d), (0.01, 0.05),
                       (100, 1000, 10000))
        tables = [str(self.path / f"d{d:g}.tsv") + f":gc_D={d:g}" for d in (0.005, 0.03)]
        result = collapse.collapse(collapse.read_means(tables, ["gc_Fc", "gc_D"], 4))
        self.assertEqual(result["betas"], [2.0, 1.0])
        self.assertLess(result["rms"], 1e-3)

    def test_a_knob_that_moves_the_level_does_not_collapse(self):
        def law(tau, fc):
            return 0.5 - 0.05 * math.log10(tau) + 3.0 * fc

        means = collapse.read_means([self.table("level.tsv", law, (0.01, 0.03, 0.05),
                                                (100, 1000, 10000))], ["gc_Fc"], 4)
        result = collapse.collapse(means)
        self.assertGreater(result["rms"], 10 * result["scatter"])

    def test_filters_and_missing_columns_are_reported(self):
        table = self.table("t.tsv", lambda tau, fc: 0.4, (0.01,), (100, 1000), column=False)
        with self.assertRaisesRegex(SystemExit, "has no gc_Fc: give it as"):
            collapse.read_means([table], ["gc_Fc"], 4)
        with self.assertRaisesRegex(SystemExit, "is not NAME=VALUE"):
            collapse.read_means([table + ":gc_Fc"], ["gc_Fc"], 4)
        self.assertEqual(collapse.read_means([table + ":gc_Fc=0.01,gc_fncrit=net"], ["gc_Fc"], 4),
                         {})
        with self.assertRaisesRegex(SystemExit, "one value of knob 1 only"):
            collapse.collapse(collapse.read_means([table + ":gc_Fc=0.01"] * 1 +
                                                  [self.table("u.tsv", lambda tau, fc: 0.3,
                                                              (0.01,), (1e4, 1e5))],
                                                  ["gc_Fc"], 4))


class TradeoffTest(unittest.TestCase):
    """tools/tradeoff.py on made-up tables of tools/kinetics.py and tools/calibrate.py."""

    def test_errors_of_each_set_against_the_paper(self):
        taus = (100.0, 1000.0, 10000.0)
        rows = ["model\ttau_ramp\tgrid\tphi\tsettled"]
        for tau, bump in zip(taus, (0.0, 0.01, -0.005)):    # set A: the paper's law + bump
            rows.append(f"4\t{tau:g}\tgc_fncrit=elastic,gc_Fc=0.1\t"
                        f"{gc_analysis.paper_model4_law(tau) + bump:.6f}\tyes")
        for tau, phi in zip(taus, (0.53, 0.525, 0.52)):
            rows.append(f"3\t{tau:g}\tgc_fncrit=elastic,gc_Fc=0.1\t{phi}\tyes")
        for model, settled in ((4, "yes"), (3, "no")):    # set B: one entry did not settle
            for tau in taus:
                rows.append(f"{model}\t{tau:g}\tpdamp=20\t0.4\t{settled}")
        for model, phi in ((4, 0.45), (3, 0.50)):    # set C, the default: another convention
            for tau in taus:
                rows.append(f"{model}\t{tau:g}\tgc_fncrit=net,gc_Fc=0.3\t{phi}\tyes")
        rows.append("4\t100\tonly_model4=1\t0.4\tyes")    # no model 3: left out
        with tempfile.TemporaryDirectory() as tmp:
            table = pathlib.Path(tmp) / "table.tsv"
            table.write_text("\n".join(rows) + "\n")
            with contextlib.redirect_stdout(io.StringIO()) as printed:
                self.assertEqual(tradeoff.main([str(table), "--default", "gc_fncrit=net,gc_Fc=0.3",
                                                "--out", tmp]), 0)
            self.assertGreater((pathlib.Path(tmp) / "tradeoff.png").stat().st_size, 5000)
            with self.assertRaisesRegex(SystemExit, "--default only_model4=1: no such set"):
                tradeoff.main([str(table), "--default", "only_model4=1", "--out", tmp])
        lines = printed.getvalue().splitlines()
        self.assertEqual(len(lines), 3)
        # model 3 error: the change 0.01 over the allowed 0.015, scaled to 0.02
        self.assertRegex(lines[0], r"^gc_Fc=0.1: model 4 error 0.010, model 3 error 0.013 ")
        # model 4: 0.45 against 0.424 at 1e4; model 3: 0.02 below 0.52, no change
        self.assertRegex(lines[1], r"^gc_fncrit=net,gc_Fc=0.3: model 4 error 0.026, "
                         r"model 3 error 0.020 .*; default set$")
        self.assertTrue(lines[2].startswith("pdamp=20: ") and lines[2].endswith("not all settled"))
        self.assertAlmostEqual(gc_analysis.paper_model4_law(100.0), 0.435, places=3)

    def test_sets_of_a_calibration_record(self):
        header = "number\tstate\tgc_Fc\tphi_m3_tau100\tphi_m4_tau100\tphi_m4_tau1000\t" \
                 "phi_m3_tau10000\tphi_m4_tau10000\tsettled\tobjective"
        rows = [header,
                "0\tCOMPLETE\t0.3\t0.53\t0.44\t0.43\t0.52\t0.42\tno: m4_tau1000\t1.5",
                "1\tCOMPLETE\t0.1\t0.55\t0.45\t0.44\t0.50\t0.44\tno: m3_tau10000\t2.5",
                "2\tCOMPLETE\t0.2\t0.53\t0.44\t0.43\t0.52\t0.42\tno\t1.5",
                "3\tPRUNED\t0.01\t0.62\tnan\tnan\tnan\tnan\tyes\t5.0"]
        with tempfile.TemporaryDirectory() as tmp:
            table = pathlib.Path(tmp) / "my_study" / "trials.tsv"
            table.parent.mkdir()
            table.write_text("\n".join(rows) + "\n")
            sets = tradeoff.read_sets(table)
            # each trial at the ramps both models have; the 1e3 ramp of model 4 is left out
            self.assertEqual(sets["my_study 0"], {3: {100.0: (0.53, True), 10000.0: (0.52, True)},
                                                  4: {100.0: (0.44, True),
                                                      10000.0: (0.42, True)}})
            self.assertEqual(sets["my_study 1"][3][10000.0], (0.50, False))
            self.assertFalse(any(ok for m in (3, 4) for _, ok in sets["my_study 2"][m].values()))
            self.assertIsNone(tradeoff.errors(sets["my_study 3"]))
            self.assertAlmostEqual(tradeoff.fall({100.0: 0.44, 10000.0: 0.42}), 0.02)
            with contextlib.redirect_stdout(io.StringIO()) as printed:
                self.assertEqual(tradeoff.main([str(table), "--default", "my_study 0",
                                                "--out", tmp]), 0)
            self.assertTrue((pathlib.Path(tmp) / "tradeoff.png").exists())
        lines = printed.getvalue().splitlines()
        self.assertEqual(len(lines), 3)
        # trial 0: model 4 0.44 / 0.42 against 0.435 / 0.424; model 3 0.01 above 0.52, its
        # change 0.01 over the allowed 0.015, scaled to 0.02
        self.assertRegex(lines[0], r"^my_study 0: model 4 error 0.005, model 3 error 0.013 .*"
                         r"; default set$")
        self.assertTrue(lines[-1].startswith("my_study 1: ")
                        and lines[-1].endswith("not all settled"))


class FitTest(unittest.TestCase):
    def synthetic(self, noise, seed=5):
        tau = np.geomspace(1e2, 1e6, 9)
        phi = gc_analysis.settling_law(tau, PAPER["phi_inf"], PAPER["A"], PAPER["B"],
                                       PAPER["tau_slow"])
        return tau, phi + np.random.default_rng(seed).normal(0.0, noise, tau.size)

    def test_exact_data_recover_parameters(self):
        tau, phi = self.synthetic(0.0)
        for phi_inf in (PAPER["phi_inf"], None):
            fit = gc_analysis.fit_settling(tau, phi, phi_inf=phi_inf)
            self.assertAlmostEqual(fit["phi_inf"], PAPER["phi_inf"], delta=1e-4)
            self.assertAlmostEqual(fit["A"], PAPER["A"], delta=1e-4)
            self.assertAlmostEqual(fit["B"], PAPER["B"], delta=1e-4)
            self.assertAlmostEqual(fit["tau_slow"] / PAPER["tau_slow"], 1.0, delta=1e-3)
            self.assertLess(fit["rms"], 1e-8)

    def test_noisy_data_within_uncertainties(self):
        noise = 2e-3
        tau, phi = self.synthetic(noise)
        fit = gc_analysis.fit_settling(tau, phi, phi_inf=PAPER["phi_inf"],
                                       sigma=np.full(tau.size, noise))
        for name in ("A", "B"):
            self.assertGreater(fit[name + "_err"], 0.0)
            self.assertLess(abs(fit[name] - PAPER[name]), 4 * fit[name + "_err"], name)
        self.assertLess(abs(fit["log10_tau_slow"] - np.log10(PAPER["tau_slow"])),
                        4 * fit["log10_tau_slow_err"])
        self.assertLess(fit["rms"], 3 * noise)

    def test_tapping_law_rises_and_is_recovered(self):
        # Knight's law: phi rises to phi_f = 0.62 by Delta = 0.04 (A = -0.04)
        taps = np.arange(0.0, 200.0)
        phi = gc_analysis.settling_law(taps, 0.62, -0.04, 0.5, 3.0)
        fit = gc_analysis.fit_settling(taps, phi)
        self.assertAlmostEqual(fit["phi_inf"], 0.62, delta=1e-4)
        self.assertAlmostEqual(fit["A"], -0.04, delta=1e-4)
        self.assertAlmostEqual(fit["B"], 0.5, delta=1e-3)
        self.assertAlmostEqual(fit["tau_slow"], 3.0, delta=1e-2)
        with tempfile.TemporaryDirectory() as folder:
            table = pathlib.Path(folder) / "tap.dat"
            np.savetxt(table, np.column_stack([taps, 10.0 * taps, phi]))
            self.assertEqual(plots.main(["taps", str(table), "--out", folder]), 0)
            self.assertGreater((pathlib.Path(folder) / "taps.png").stat().st_size, 5000)
            self.assertIn("phi_inf = 0.6200", (pathlib.Path(folder) / "taps_fit.txt").read_text())

    def test_continued_tapping_series_keeps_the_last_row_of_each_tap(self):
        with tempfile.TemporaryDirectory() as folder:
            table = pathlib.Path(folder) / "tap.dat"
            # taps 0 .. 5, then continued from the restart after tap 3
            table.write_text("0 0 0.50\n1 10 0.51\n2 20 0.52\n3 30 0.53\n4 40 0.54\n5 50 0.55\n"
                             "4 40 0.64\n5 50 0.65\n6 60 0.66\n")
            taps, time, phi = gc_analysis.read_taps(table)
            np.testing.assert_array_equal(taps, np.arange(7))
            np.testing.assert_array_equal(time, 10.0 * np.arange(7))
            np.testing.assert_array_equal(phi[3:], [0.53, 0.64, 0.65, 0.66])
            table.write_text("0 0.5\n1 0.6\n")
            with self.assertRaisesRegex(ValueError, "2 columns"):
                gc_analysis.read_taps(table)

    def test_too_few_points_is_an_error(self):
        with self.assertRaisesRegex(ValueError, "at least 4 points"):
            gc_analysis.fit_settling([1e2, 1e3, 1e4], [0.4, 0.39, 0.38])


class OverlapTest(unittest.TestCase):
    def test_overlaps_across_the_periodic_boundary(self):
        box = np.array([[-1.0, 9.0]] * 3)
        positions = np.array([[-0.9, 0.0, 0.0], [8.8, 0.0, 0.0], [4.0, 4.0, 4.0],
                              [4.0, 4.0, 5.15]])
        diameters = np.array([1.0, 1.0, 1.4, 1.0])
        overlaps = np.sort(gc_analysis.contact_overlaps(box, positions, diameters))
        # 0.3 apart through the x boundary: overlap 0.7; 1.15 apart (radii 0.7 + 0.5): 0.05
        np.testing.assert_allclose(overlaps, [0.05, 0.7], atol=1e-12)

    def test_read_spheres(self):
        with tempfile.TemporaryDirectory() as folder:
            path = pathlib.Path(folder) / "a.data"
            path.write_text("LAMMPS data file\n\n2 atoms\n2 atom types\n\n0 5 xlo xhi\n"
                            "0 6 ylo yhi\n0 7 zlo zhi\n\nAtoms # sphere\n\n"
                            "1 1 1.0 1.9 1.0 2.0 3.0 0 0 0\n2 2 1.4 1.9 4.0 2.0 3.0 0 0 0\n\n"
                            "Velocities\n\n1 0 0 0 0 0 0\n")
            box, positions, diameters = gc_analysis.read_spheres(path)
        np.testing.assert_array_equal(box, [[0, 5], [0, 6], [0, 7]])
        np.testing.assert_array_equal(diameters, [1.0, 1.4])
        np.testing.assert_array_equal(positions[1], [4.0, 2.0, 3.0])


class TimingTest(unittest.TestCase):
    def test_breakdown_of_the_longest_run(self):
        section = ("Section |  min time  |  avg time  |  max time  |%varavg| %total\n"
                   "---------------------------------------------------------------\n"
                   "Pair    | 1 | 1 | 1 |   0.0 | {pair}\nNeigh   | 1 | 1 | 1 |   0.0 |  0.12\n"
                   "Comm    | 1 | 1 | 1 |   0.0 |  6.02\nOutput  | 1 | 1 | 1 |   0.0 |  0.07\n"
                   "Modify  | 1 | 1 | 1 |   0.0 | 13.09\nOther   |   | 0.5 |  |     |  1.12\n")
        with tempfile.TemporaryDirectory() as folder:
            log = pathlib.Path(folder) / "log.settle"
            log.write_text("Loop time of 0.002 on 1 procs for 100 steps with 1000 atoms\n\n"
                           + section.format(pair="10.0") +
                           "Loop time of 48.9 on 1 procs for 200000 steps with 1000 atoms\n\n"
                           + section.format(pair="79.58"))
            shares = gc_analysis.read_timing(log)
        self.assertEqual(shares["Pair"], 79.58)
        self.assertEqual(sorted(shares), ["Comm", "Modify", "Neigh", "Other", "Output", "Pair"])

    def test_runs_of_a_log(self):
        log = ("Per MPI rank memory allocation (min/avg/max) = 16.5 | 17.25 | 18 Mbytes\n"
               "Loop time of 0.5 on 2 procs for 100 steps with 1000 atoms\n\n"
               "Per MPI rank memory allocation (min/avg/max) = 19 | 19.5 | 20 Mbytes\n"
               "Loop time of 48.9 on 2 procs for 200000 steps with 1000 atoms\n\n"
               "Section |  min time  |  avg time  |  max time  |%varavg| %total\n"
               "---------------------------------------------------------------\n"
               "Pair    | 30 | 35.5 | 41 |   2.0 | 72.6\n"
               "Other   |    | 0.5  |    |       |  1.1\n\n"
               "Loop time of 1e-06 on 2 procs for 0 steps with 1000 atoms\n")
        first, timed, last = lammps_runs.runs(log)
        self.assertEqual((first["seconds"], first["procs"], first["steps"], first["atoms"]),
                         (0.5, 2, 100, 1000))
        self.assertEqual(first["mbytes"], (16.5, 17.25, 18.0))
        self.assertIsNone(first["timing"])    # run ... post no
        self.assertEqual(timed["timing"], {"Pair": (30.0, 35.5, 41.0, 72.6),
                                           "Other": (None, 0.5, None, 1.1)})
        self.assertEqual(timed["mbytes"], (19.0, 19.5, 20.0))
        self.assertIsNone(last["mbytes"])

    def test_command_line(self):
        self.assertEqual(lammps_runs.command(["-in", "in.x"], 1, "lmp"), ["lmp", "-in", "in.x"])
        self.assertEqual(lammps_runs.command(["-var", "n", 5], 4, "lmp", "srun -n {np}"),
                         ["srun", "-n", "4", "lmp", "-var", "n", "5"])
        self.assertEqual(lammps_runs.command([], 2, "lmp")[:3], ["mpirun", "-np", "2"])


class StiffnessChoiceTest(unittest.TestCase):
    @staticmethod
    def entry(kscale, dtscale, tau, error):
        return {"model": 4, "tau_ramp": tau, "kscale": kscale, "dtscale": dtscale,
                "within": abs(error) <= stiffness_dt.TOLERANCE}

    def test_a_soft_setting_behind_a_failing_one_is_not_chosen(self):
        ref = stiffness_dt.REFERENCE[0]     # kscales below are relative to the reference's
        errors = {(1.0, 1.0): 0.0, (1.0, 2.0): 0.002, (1.0, 4.0): 0.03, (0.3, 1.0): 0.004,
                  (0.3, 2.0): 0.004, (0.1, 1.0): 0.02, (0.1, 2.0): 0.01, (0.03, 2.0): 0.001,
                  (0.03, 1.0): 0.001, (3.0, 1.0): 0.0}     # stiffer than the reference: never
        entries = [self.entry(ref * k, d, tau, e) for (k, d), e in errors.items()
                   for tau in (100, 1000)]
        kscale, dtscale, speedup = stiffness_dt.choose(entries, 4)
        self.assertEqual((kscale / ref, dtscale), (0.3, 2.0))
        self.assertAlmostEqual(speedup, 2.0 / 0.3 ** (1.0 / 3.0))
        # failing at one ramp time is failing
        entries = [e for e in entries if (e["kscale"], e["dtscale"]) != (ref * 0.3, 2.0)
                   or e["tau_ramp"] == 100] + [self.entry(ref * 0.3, 2.0, 1000, 0.009)]
        self.assertEqual(stiffness_dt.choose(entries, 4)[:2], (ref, 2.0))   # 2.0 beats 1.49

    def test_contact_time(self):
        # k_eff = 1.5 (500 s)^(2/3) F^(1/3): the cohesive contact is faster, both slow down as s^(-1/3)
        self.assertAlmostEqual(stiffness_dt.contact_time(4, 1.0), 0.2793, places=4)
        self.assertAlmostEqual(stiffness_dt.contact_time(2, 0.001) / stiffness_dt.contact_time(2, 1.0),
                               10.0)


class ReadTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.path = pathlib.Path(self.folder.name)

    def tearDown(self):
        self.folder.cleanup()

    def test_table(self):
        write_table(self.path / "settle.dat", tau=100, hold=50)
        table = gc_analysis.read_table(self.path / "settle.dat")
        self.assertEqual(table.model, 4)
        self.assertEqual(len(table), 16)
        self.assertTrue(table.complete())
        settled = table.settled()
        self.assertAlmostEqual(settled["time"], 150.0)
        self.assertAlmostEqual(settled["phi"], 0.4)
        self.assertEqual(settled["N_dv"], 15)
        self.assertAlmostEqual(table.time_to(0.3), 100 * 0.25 / 0.35, places=4)
        self.assertEqual(table.time_to(0.05), 0.0)
        self.assertTrue(np.isnan(table.time_to(0.41)))

    def test_unfinished_table_and_torn_last_row(self):
        write_table(self.path / "settle.dat", rows=5)
        with open(self.path / "settle.dat", "a", encoding="utf-8") as handle:
            handle.write("55.5 0.3")
        table = gc_analysis.read_table(self.path / "settle.dat")
        self.assertEqual(len(table), 5)
        self.assertFalse(table.complete())

    def test_continued_run_replaces_the_rows_from_its_restart_time(self):
        write_table(self.path / "settle.dat", rows=10)
        lines = (self.path / "settle.dat").read_text().splitlines()
        # continued from the restart at the 7th row: title again, rows 7 .. 16
        write_table(self.path / "more.dat")
        more = (self.path / "more.dat").read_text().splitlines()
        (self.path / "settle.dat").write_text("\n".join(lines + more[1:2] + more[8:]) + "\n")
        table = gc_analysis.read_table(self.path / "settle.dat")
        self.assertEqual(len(table), 16)
        self.assertTrue(np.all(np.diff(table["time"]) > 0))
        self.assertEqual(table["N_dv"][9], 9)

    def test_wrong_columns_are_an_error(self):
        (self.path / "bad.dat").write_text("# model 4\n# time phi\n0 0.05\n")
        with self.assertRaisesRegex(ValueError, "columns"):
            gc_analysis.read_table(self.path / "bad.dat")

    def test_grid_and_void_sizes(self):
        labels = -np.ones((3, 4, 5), dtype=int)
        labels[0, 0, :3] = 0           # a void of 3 subcells along x
        labels[2, 3, 4] = 59           # the last subcell: index 4 + 5 * 3 + 20 * 2
        write_grid(self.path / "v.grid", labels)
        box, read = gc_analysis.read_grid(self.path / "v.grid")
        self.assertEqual(read.shape, (3, 4, 5))
        self.assertAlmostEqual(box[0][1], 5.5)
        np.testing.assert_array_equal(read, labels)
        self.assertEqual(gc_analysis.void_sizes(read), {0: 3, 59: 1})

    def test_truncated_grid_is_an_error(self):
        write_grid(self.path / "v.grid", -np.ones((2, 2, 2), dtype=int))
        text = (self.path / "v.grid").read_text().splitlines()
        (self.path / "v.grid").write_text("\n".join(text[:-2]) + "\n")
        with self.assertRaisesRegex(ValueError, "6 cells"):
            gc_analysis.read_grid(self.path / "v.grid")


class SweepAndPlotsTest(unittest.TestCase):
    """The sweep driver with a stand-in for LAMMPS, then the figures of it."""

    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.path = pathlib.Path(self.folder.name)
        # stand-in for lmp: writes the table in.settle would write (phi falls with tau)
        self.fake = self.path / "fake_lmp"
        self.fake.write_text(textwrap.dedent(f"""\
            #!{sys.executable}
            import sys, pathlib
            sys.path.insert(0, {str(pathlib.Path(__file__).resolve().parent)!r})
            import numpy as np, test_tools
            words = sys.argv[1:]
            var = {{words[k + 1]: words[k + 2] for k in range(len(words) - 2) if words[k] == "-var"}}
            tau = float(var["tau"])
            labels = -np.ones((4, 4, 4), dtype=int)
            labels[1, 1, 1:] = 21
            test_tools.write_grid(pathlib.Path("settle.voids.grid"), labels)
            phi = 0.6 if var["model"] != "4" else 0.45 - 0.01 * np.log10(tau)
            phi += 1e-5 * float(var.get("gc_damp", 0)) + 0.01 * (var.get("gc_fncrit") == "net")
            phi += 1e-3 * (int(var["seed"]) % 7)
            test_tools.write_table(pathlib.Path("settle.dat"), model=int(var["model"]),
                                   tau=tau, hold=float(var["hold"]), phi_end=phi)
            pathlib.Path(words[words.index("-log") + 1]).write_text(
                "fix baro all nph/sphere/ramp iso 0.0 ${{ptarg}} ${{pdamp}} ptemp 1e-4 ramp 1\\n"
                "fix baro all nph/sphere/ramp iso 0.0 1e-3 " + var.get("pdamp", "20.0")
                + " ptemp " + var.get("ptemp", "1e-4") + " drag 0.0 ramp " + var["tau"] + "\\n")
            with open("{self.path}/calls", "a") as calls:
                calls.write(var["model"] + " " + var["tau"] + " " + var["hold"] + " "
                            + var.get("resume", "-") + " " + words[words.index("-log") + 1]
                            + "\\n")
            if "resume" in var:      # the restart files a continuation finds
                pathlib.Path("seen").write_text(" ".join(sorted(
                    f.name for f in pathlib.Path(".").glob("settle.restart.*"))))
            if "nrestart" in var and "resume" not in var:   # stopped after three restart files
                lines = pathlib.Path("settle.dat").read_text().splitlines()
                pathlib.Path("settle.dat").write_text("\\n".join(lines[:3]) + "\\n")
                for step in (100, 250, 500):
                    pathlib.Path(f"settle.restart.{{step}}").write_text("restart")
                sys.exit(1)
            """))
        self.fake.chmod(self.fake.stat().st_mode | stat.S_IEXEC)

    def tearDown(self):
        self.folder.cleanup()

    def run_sweep(self, taus):
        argv = ["--models", "1", "4", "--tau", *taus, "--hold", "50", "--n", "500",
                "--jobs", "2", "--lmp", str(self.fake), "--out", str(self.path / "sweep"),
                "--every", "1000"]
        self.assertEqual(sweep.main(argv), 0)
        return sweep.read_results(self.path / "sweep/results.tsv")

    def test_a_second_sweep_into_the_folder_keeps_the_first_ones_rows(self):
        self.run_sweep(["100", "1000"])
        rows = self.run_sweep(["1e4"])
        self.assertEqual(sorted({r["tau_ramp"] for r in rows}), [100, 1000, 1e4])
        self.assertEqual(len(rows), 6)
        rows = self.run_sweep(["100"])       # rows of runs it has are its own, not twice
        self.assertEqual(len(rows), 6)

    def test_sweep_resumes_and_plots(self):
        rows = self.run_sweep(["100", "1000"])
        self.assertEqual(len(rows), 4)
        rows = self.run_sweep(["100", "1000", "1e4", "1e5", "1e6"])
        self.assertEqual(len(rows), 10)
        calls = (self.path / "calls").read_text().split("\n")
        self.assertEqual(len([c for c in calls if c]), 10, "finished runs were run again")
        model4 = sorted((r["tau_ramp"], r["phi_settled"]) for r in rows if r["model"] == 4)
        self.assertAlmostEqual(model4[0][1], 0.435, places=5)   # + 0.005 from the seed
        self.assertAlmostEqual(model4[-1][1], 0.395, places=5)

        out = self.path / "figures"
        self.assertEqual(plots.main(["sweep", str(self.path / "sweep"), "--out", str(out)]), 0)
        for name in ("fig1a_phi_t.png", "fig1b_phi_t_tau.png", "fig1c_phi_settled.png",
                     "fig2_voids_phi.png", "fig3_voids.png"):
            self.assertGreater((out / name).stat().st_size, 5000, name)
        report = (out / "fit.txt").read_text()
        self.assertIn("fit, phi_inf = 0.135: phi_inf = 0.1350", report)
        self.assertIn("fit, phi_inf free", report)
        self.assertIn("model 1: tau 100: 0.6050", report)

        # the same Fig. 1c from the sweep's table alone
        table_out = self.path / "from_table"
        self.assertEqual(plots.main(["settled", str(self.path / "sweep" / "results.tsv"),
                                     "--out", str(table_out)]), 0)
        self.assertGreater((table_out / "fig1c_phi_settled.png").stat().st_size, 5000)
        self.assertEqual((table_out / "fit.txt").read_text(), report)

    def calls(self):
        return [c for c in (self.path / "calls").read_text().split("\n") if c]

    def test_sweep_grid(self):
        argv = ["--models", "4", "--tau", "100", "--hold", "50", "--n", "500", "--jobs", "2",
                "--grid", "gc_damp", "5", "200", "--grid", "gc_fncrit", "shifted", "net",
                "--lmp", str(self.fake), "--out", str(self.path / "grid"), "--every", "1000"]
        self.assertEqual(sweep.main(argv), 0)
        rows = sweep.read_results(self.path / "grid/results.tsv")
        self.assertEqual(len(rows), 4)
        point = {(r["gc_damp"], r["gc_fncrit"]): r["phi_settled"] for r in rows}
        base = 0.45 - 0.02 + 1e-3 * (2231 % 7)
        self.assertAlmostEqual(point[(5.0, "shifted")], base + 5e-5, places=5)
        self.assertAlmostEqual(point[(200.0, "net")], base + 2e-3 + 0.01, places=5)
        table = self.path / "grid/gc_damp=200,gc_fncrit=net/model4_tau100_seed2231/settle.dat"
        self.assertTrue(table.exists())
        self.assertEqual(sweep.main(argv), 0)
        self.assertEqual(len(self.calls()), 4, "finished grid points were run again")
        with self.assertRaises(SystemExit):
            sweep.main(argv + ["--var", "gc_damp", "7"])
        with self.assertRaises(SystemExit):
            sweep.main(argv + ["--grid", "seed", "1", "2"])

    def test_a_value_is_one_run_however_it_is_spelled(self):
        # the command: ptemp typed as 1e-6, which %g prints as 1e-06
        argv = ["--models", "4", "--tau", "100", "1000", "10000", "--seeds", "1", "--n", "500",
                "--hold", "50", "--jobs", "2", "--grid", "ptemp", "1e-6", "--lmp", str(self.fake),
                "--out", str(self.path / "spell"), "--every", "1000"]
        self.assertEqual(sweep.main(argv), 0)
        rows = sweep.read_results(self.path / "spell/results.tsv")
        self.assertEqual(len(rows), 3)
        self.assertEqual(sorted(r["tau_ramp"] for r in rows), [100, 1000, 10000])
        self.assertTrue((self.path / "spell/ptemp=1e-06/model4_tau100_seed1").is_dir())
        # other spellings of the same value, and of tau: the same runs, found again
        for spelling in ("1e-06", "0.000001", "1.0e-6"):
            again = argv[:]
            again[again.index("1e-6")] = spelling
            again[again.index("10000")] = "1e4"
            self.assertEqual(sweep.main(again), 0)
            self.assertEqual(len(sweep.read_results(self.path / "spell/results.tsv")), 3)
        self.assertEqual(len(self.calls()), 3, "a respelled run was run again")
        # a second value into the same folder adds its own rows only
        more = argv[:]
        more[more.index("1e-6")] = "2.50e-6"
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            self.assertEqual(sweep.main(more), 0)
        self.assertIn("sweep: 3 of 3 runs done; ", printed.getvalue())
        self.assertTrue(printed.getvalue().rstrip().endswith("results.tsv has 6 rows"))
        rows = sweep.read_results(self.path / "spell/results.tsv")
        self.assertEqual(sorted({r["ptemp"] for r in rows}), [1e-6, 2.5e-6])
        self.assertEqual(len(rows), 6)
        self.assertEqual(sweep.canonical("285.71428"), "285.71428")   # %g would round it
        self.assertEqual(sweep.canonical(" 5.0"), "5")
        self.assertEqual(sweep.canonical("sds 1 2 3"), "sds 1 2 3")

    def test_a_table_that_has_a_run_twice_is_refused(self):
        self.run_sweep(["100", "1000"])
        table = self.path / "sweep/results.tsv"
        lines = table.read_text().splitlines()
        # the second row again, its tau spelled as the old bug left it in another form
        twice = lines[2].split("\t")
        twice[1] = "1e+02" if twice[1] == "100" else "1.0e3"
        table.write_text("\n".join(lines + ["\t".join(twice)]) + "\n")
        with self.assertRaisesRegex(sweep.DuplicateRun, "model 1, tau_ramp 1.*appears twice"):
            sweep.read_results(table)
        with self.assertRaisesRegex(SystemExit, "plots: .*model 1, tau_ramp 1.*appears twice"):
            plots.main(["settled", str(table), "--out", str(self.path / "refused")])
        # the sensitivity study and the stiffness study read such tables too
        for reader, folder in ((sensitivity, "study/base"), (stiffness_dt, "stiffness/m1")):
            (self.path / folder).mkdir(parents=True)
            (self.path / folder / "results.tsv").write_text(table.read_text())
            with self.assertRaisesRegex(SystemExit, "appears twice"):
                reader.main(["report", str((self.path / folder).parent)])
        # a rerun of the sweep writes the table back with every run once
        self.run_sweep(["100", "1000"])
        self.assertEqual(len(sweep.read_results(table)), 4)
        # one run in two tables is one run too
        copy = self.path / "copy.tsv"
        copy.write_text(table.read_text())
        with self.assertRaisesRegex(SystemExit, "plots: the tables .*appears twice"):
            plots.main(["settled", str(table), str(copy), "--out", str(self.path / "refused")])

    def test_kinetics_table_of_barostat_masses(self):
        argv = ["--models", "4", "--tau", "100", "1000", "--seeds", "1", "2", "--n", "500",
                "--hold", "50", "--jobs", "2", "--grid", "pdamp", "10", "20",
                "--lmp", str(self.fake), "--out", str(self.path / "mass"), "--every", "1000"]
        self.assertEqual(sweep.main(argv), 0)
        out = self.path / "kinetics"
        self.assertEqual(kinetics.main([str(self.path / "mass"), "--out", str(out)]), 0)
        lines = (out / "table.tsv").read_text().splitlines()
        header = lines[0].split("\t")
        rows = [dict(zip(header, line.split("\t"))) for line in lines[1:]]
        self.assertEqual(len(rows), 4)
        entry = next(r for r in rows if r["grid"] == "pdamp=10" and r["tau_ramp"] == "1000")
        self.assertEqual(entry["seeds"], "2")
        volume = 500 * kinetics.MEAN_GRAIN_VOLUME / 0.05       # the stand-in starts at 0.05
        w_per_v0 = 501 * 1e-4 * 10 ** 2 / volume
        self.assertAlmostEqual(float(entry["W_per_V0"]) / w_per_v0, 1.0, places=3)
        self.assertAlmostEqual(float(entry["t_c"]) / (w_per_v0 * 1000 / 1e-3) ** (1 / 3), 1.0,
                               places=3)
        self.assertAlmostEqual(float(entry["P_dev"]), 0.02, places=4)   # P = 0.98 P_target
        self.assertAlmostEqual(float(entry["P_dev_late"]), 0.02, places=4)
        # the stand-in's phi rises linearly from 0.05 over the ramp to 0.421, 0.422 (seeds
        # 1, 2): it reaches 0.2 at 0.15 / 0.371 and 0.15 / 0.372 of tau_ramp
        expected = 500 * (0.15 / 0.371 + 0.15 / 0.372)
        self.assertAlmostEqual(float(entry["t_collapse"]), expected, delta=0.1)
        self.assertEqual(float(entry["phi_swing"]), 0.0)
        self.assertEqual(entry["settled"], "yes")
        self.assertGreater((out / "kinetics.png").stat().st_size, 5000)
        # one seed: no standard error (nan in the table), its point drawn without a bar
        one = argv[:]
        one[one.index("--seeds") + 2:one.index("--n")] = []
        one[one.index(str(self.path / "mass"))] = str(self.path / "one")
        self.assertEqual(sweep.main(one), 0)
        self.assertEqual(kinetics.main([str(self.path / "one"), "--out", str(self.path / "k1")]), 0)
        single = (self.path / "k1/table.tsv").read_text().splitlines()[1].split("\t")
        self.assertEqual(single[header.index("seeds")], "1")
        self.assertEqual(single[header.index("phi_se")], "nan")
        self.assertGreater((self.path / "k1/kinetics.png").stat().st_size, 5000)
        self.assertEqual(kinetics.barostat_settings(
            "fix b all nph/sphere/ramp iso 0 2e-3 7 ptemp 1e-5 drag 0.5 ramp 10\n"),
            (2e-3, 7.0, 1e-5, 0.5))

    def test_knob_map_of_two_settings(self):
        argv = ["--models", "1", "4", "--tau", "100", "1000", "10000", "--seeds", "1", "2",
                "--n", "500", "--hold", "50", "--jobs", "2", "--grid", "gc_fncrit", "net",
                "shift 0.5", "--lmp", str(self.fake), "--out", str(self.path / "knobs"),
                "--every", "1000"]
        self.assertEqual(sweep.main(argv), 0)
        out = self.path / "map"
        folder = self.path / "knobs"
        self.assertEqual(knob_map.main(["--entry", f"shift|net|{folder}:gc_fncrit=net",
                                        "--entry", f"shift|A 0.5|{folder}:gc_fncrit=shift_0.5",
                                        "--out", str(out)]), 0)
        lines = (out / "map.tsv").read_text().splitlines()
        header = lines[0].split("\t")
        rows = [dict(zip(header, line.split("\t"))) for line in lines[1:]]
        self.assertEqual(len(rows), 12)    # 2 settings x 2 models x 3 ramps
        net = [r for r in rows if r["setting"] == "net" and r["model"] == "4"]
        # the stand-in: 0.45 - 0.01 log10(tau) + 0.01 (net) + 0.001 seed
        self.assertAlmostEqual(float(net[0]["phi"]), 0.4415, places=5)
        self.assertAlmostEqual(float(net[0]["phi_se"]), 0.0005, places=5)
        for row in net:
            self.assertAlmostEqual(float(row["fall"]), 0.01, places=5)
            self.assertAlmostEqual(float(row["creep"]), 0.0, places=6)    # flat in the hold
            self.assertEqual(row["settled"], "yes")
            self.assertEqual(row["seeds"], "2")
        shifted = [r for r in rows if r["setting"] == "A 0.5" and r["model"] == "4"]
        self.assertAlmostEqual(float(shifted[0]["phi"]), 0.4315, places=5)
        text = (out / "map.rst").read_text()
        self.assertIn("Nan & Hoy, model 4", text)
        self.assertIn("+0.010 +- 0.000", text)
        flat = (out / "flat.rst").read_text()
        self.assertIn("+0.000", flat)      # model 1 of the stand-in is flat
        self.assertGreater((out / "map.png").stat().st_size, 5000)
        with self.assertRaisesRegex(SystemExit, "not MECHANISM"):
            knob_map.main(["--entry", "just a folder", "--out", str(out)])

    def test_slurm_job_array(self):
        out, script = self.path / "array", self.path / "m.sbatch"
        argv = ["--models", "1", "4", "--tau", "100", "1000", "--seeds", "1", "--hold", "50",
                "--n", "500", "--lmp", str(self.fake), "--out", str(out), "--every", "1000"]
        self.assertEqual(sweep.main(argv + ["--slurm", str(script), "--sbatch", "time=01:00:00"]), 0)
        self.assertFalse((self.path / "calls").exists(), "--slurm must not run anything")
        text = script.read_text()
        self.assertEqual(subprocess.run(["bash", "-n", str(script)]).returncode, 0)
        for line in ("#SBATCH --array=0-3", "#SBATCH --ntasks=1", "#SBATCH --time=01:00:00",
                     "#   1: model1_tau1000_seed1", "#   2: model4_tau100_seed1"):
            self.assertIn(line + "\n", text)
        self.assertNotIn("--slurm", text.splitlines()[-1])

        def task(index):
            env = dict(os.environ, SLURM_ARRAY_TASK_ID=str(index))
            return subprocess.run(["bash", str(script)], env=env, capture_output=True,
                                  text=True, cwd=self.path)

        self.assertEqual(task(2).returncode, 0)
        self.assertEqual(self.calls(), ["4 100 50 - log.settle"])
        rows = sweep.read_results(out / "results.tsv")
        self.assertEqual([(r["model"], r["tau_ramp"]) for r in rows], [(4, 100)])
        self.assertIn("is done already", task(2).stdout)
        self.assertEqual(len(self.calls()), 1, "a finished task ran again")
        self.assertNotEqual(task(4).returncode, 0, "a task beyond the array must fail")
        # the local sweep afterwards runs only what no task has run
        self.assertEqual(sweep.main(argv + ["--jobs", "1"]), 0)
        self.assertEqual(len(self.calls()), 4)
        self.assertEqual(len(sweep.read_results(out / "results.tsv")), 4)
        with self.assertRaises(SystemExit):
            sweep.main(argv + ["--sbatch", "time=01:00:00"])
        with self.assertRaises(SystemExit):
            sweep.main(argv + ["--slurm", str(script), "--sbatch=--time=1"])

    def test_sweep_launcher(self):
        args = sweep.parse_args(["--np", "4", "--launcher", "srun -n {np} --exclusive",
                                 "--lmp", str(self.fake), "--out", str(self.path)])
        run = sweep.Run(args, 4, 100.0, 1, {})
        self.assertEqual(run.command[:5], ["srun", "-n", "4", "--exclusive", str(self.fake)])
        with self.assertRaises(SystemExit):
            sweep.parse_args(["--launcher", "srun -n 4"])

    def test_sweep_continues_from_restart_files(self):
        argv = ["--models", "4", "--tau", "100", "--hold", "50", "--n", "500", "--jobs", "1",
                "--restart-every", "1000", "--lmp", str(self.fake),
                "--out", str(self.path / "long"), "--every", "1000"]
        folder = self.path / "long/model4_tau100_seed2231"
        self.assertEqual(sweep.main(argv), 1, "an interrupted run is reported")
        self.assertFalse((self.path / "long/results.tsv").read_text().split("\n")[1])
        first_wall = float((folder / "wall_s").read_text())
        self.assertEqual(sweep.main(argv), 0)
        self.assertEqual(self.calls(), ["4 100 50 - log.settle", "4 100 50 500 log.settle.500"])
        self.assertEqual((folder / "seen").read_text(), "settle.restart.250 settle.restart.500")
        self.assertFalse(list(folder.glob("settle.restart.*")), "a finished run keeps none")
        self.assertGreaterEqual(float((folder / "wall_s").read_text()), first_wall)
        rows = sweep.read_results(self.path / "long/results.tsv")
        self.assertEqual(len(rows), 1)
        self.assertEqual(sweep.main(argv), 0)
        self.assertEqual(len(self.calls()), 2, "a finished run was continued again")
        # without --restart-every an unfinished run starts over, stale restart files go
        (folder / "settle.restart.700").write_text("restart")
        (folder / "settle.dat").write_text("\n".join(
            (folder / "settle.dat").read_text().splitlines()[:3]) + "\n")
        self.assertEqual(sweep.main(argv[:10] + argv[12:]), 0)
        self.assertEqual(self.calls()[-1], "4 100 50 - log.settle")
        self.assertFalse(list(folder.glob("settle.restart.*")))

    def test_sensitivity_study(self):
        out = self.path / "study"
        argv = ["run", "--knobs", "gc_damp", "gc_fncrit", "hold", "gc_kt", "--models", "3", "4",
                "--tau", "100", "--seeds", "1", "2", "--hold", "50", "--lmp", str(self.fake),
                "--out", str(out), "--every", "1000", "--var", "gc_damp", "100", "--var", "gc_fncrit", "net"]
        self.assertEqual(sensitivity.main(argv), 0)
        # base: 2 models x 2 seeds; gc_damp 20, 500: 8; fncrit shifted (model 4): 2;
        # hold 15, 150: 8; gc_kt acts in models 2 and 4: 2 values x 2 seeds
        self.assertEqual(len(self.calls()), 4 + 8 + 2 + 8 + 4)
        self.assertEqual(sorted({c.split()[2] for c in self.calls()}), ["15", "150", "50"])
        self.assertEqual(sensitivity.main(argv), 0)
        self.assertEqual(len(self.calls()), 26, "finished runs were run again")
        self.assertEqual(sensitivity.main(["report", str(out)]), 0)
        rows = [line.split("\t") for line in (out / "table.tsv").read_text().splitlines()[1:]]
        change = {(r[0], r[1], r[2]): float(r[7]) for r in rows}
        arrival = {(r[0], r[1], r[2]): float(r[9]) for r in rows}
        # the stand-in's phi rises linearly over the ramp (tau 100) to ~0.45 or 0.6
        self.assertTrue(40 < arrival[("base", "-", "4")] < 70, arrival)
        self.assertTrue(40 < arrival[("hold", "150", "3")] < 70, arrival)
        # the base override gc_damp 100 gives way to the knob's values
        self.assertAlmostEqual(change[("gc_damp", "500", "4")], 1e-5 * 400, places=6)
        self.assertAlmostEqual(change[("gc_damp", "20", "3")], -1e-5 * 80, places=6)
        self.assertAlmostEqual(change[("gc_fncrit", "shifted", "4")], -0.01, places=6)
        self.assertNotIn(("gc_fncrit", "shifted", "3"), change)
        self.assertAlmostEqual(change[("hold", "150", "3")], 0.0, places=6)
        self.assertGreater((out / "sensitivity.png").stat().st_size, 5000)
        rst = (out / "table.rst").read_text().splitlines()
        self.assertTrue(rst[0].startswith("===") and rst[-1] == rst[0])
        self.assertIn("+0.0040 +- 0.0000", next(r for r in rst if "eta_n0" in r and " 500 " in r))
        self.assertEqual(next(r for r in rst if "convention" in r).split()[-4], "-")   # model 3
        self.assertEqual(sensitivity.knob_values("gc_kr", sensitivity.base_values(
            4, {"gc_kt": "100"})["gc_kr"]), ["30", "300"])
        # in.settle's pdamp and hold default to the parameter set's
        self.assertEqual(sensitivity.base_values(3, {})["pdamp"], "63.2456")
        self.assertEqual(sensitivity.base_values(4, {})["pdamp"], "20.0")
        self.assertEqual(sensitivity.base_values(1, {})["hold"], "3000.0")
        self.assertEqual(sensitivity.base_values(2, {})["pdamp"], "63.2456")
        self.assertEqual(sensitivity.base_values(1, {"pdamp": "5"})["pdamp"], "5")

    def test_plots_of_one_run(self):
        write_table(self.path / "settle.dat")
        labels = -np.ones((5, 5, 5), dtype=int)
        labels[0, 0, :] = 0
        labels[0, 1:, 0] = 0           # 9 subcells: below the threshold of 10
        labels[3, 3, 3] = 93
        write_grid(self.path / "v.grid", labels)
        self.assertEqual(plots.plot_voids(self.path / "v.grid", self.path / "a.png"), 2)
        self.assertEqual(plots.plot_voids(self.path / "v.grid", self.path / "b.png", 9), 1)
        out = self.path / "one"
        plots.main(["run", str(self.path / "settle.dat"), "--grid", str(self.path / "v.grid"),
                    "--out", str(out)])
        self.assertGreater((out / "settling.png").stat().st_size, 5000)
        self.assertGreater((out / "voids.png").stat().st_size, 5000)


    def test_hold_creep_and_its_figure(self):
        # phi = 0.4 + 0.01 log10(t / tau) through a hold of 300 tau_ramp
        tau = 100.0
        times = np.concatenate([np.linspace(0.0, tau, 11), np.geomspace(tau, 301 * tau, 60)[1:]])
        phi = np.where(times < tau, 0.05 + 0.35 * times / tau,
                       0.4 + 0.01 * np.log10(np.maximum(times, tau) / tau))
        lines = [f"# model 4 n 500 tau_ramp {tau:g} hold {300 * tau:g} P_targ 1e-3 seed 1 dt 0.01",
                 "# " + " ".join(gc_analysis.COLUMNS)]
        lines += [f"{t:.9g} {p:.9f} 1e-3 1e-3 0 0 0 0" for t, p in zip(times, phi)]
        run = self.path / "model4_tau100_seed1"
        run.mkdir()
        (run / "settle.dat").write_text("\n".join(lines) + "\n")
        points, rates = gc_analysis.hold_creep(gc_analysis.read_table(run / "settle.dat"))
        self.assertEqual([m for m, _ in points], [1, 2, 10, 100])     # 1000 tau_ramp not reached
        self.assertAlmostEqual(points[2][1], 0.41, delta=2e-5)
        self.assertAlmostEqual(points[3][1], 0.42, delta=2e-5)
        self.assertEqual([m for m, _ in rates], [1, 10])               # the decade from 100 not whole
        for _, rate in rates:
            self.assertAlmostEqual(rate, 0.01, delta=1e-4)
        out = self.path / "hold"
        self.assertEqual(plots.main(["hold", str(run / "settle.dat"), "--out", str(out)]), 0)
        rows = (out / "hold.tsv").read_text().splitlines()
        self.assertEqual(rows[1].split("\t"), ["model4_tau100_seed1", "100", "1", "0.40000", "0.01000"])
        self.assertEqual(rows[-1].split("\t")[-1], "-")
        self.assertGreater((out / "hold.png").stat().st_size, 5000)

class SizesTest(unittest.TestCase):
    """tools/sizes.py: fix pour's diam words for a size distribution."""

    @staticmethod
    def classes(words):
        words = words.split()
        if words[0] == "one":
            return [float(words[1])], [1.0]
        values = [float(w) for w in words[2:]]
        return values[0::2], values[1::2]

    def words_of(self, *argv):
        output = io.StringIO()
        with contextlib.redirect_stdout(output):
            self.assertEqual(sizes.main(list(argv)), 0)
        return output.getvalue().strip()

    def test_lognormal_by_volume_has_its_mass_median_at_d50(self):
        d, f = self.classes(self.words_of("lognormal", "2.0", "1.3", "--classes", "41"))
        self.assertEqual(len(d), 41)
        self.assertAlmostEqual(sum(f), 1.0, places=12)    # fix pour allows 1e-10
        volume = np.array(f) * np.array(d)**3
        # the cumulative fraction at each class centre: half of the class counted
        share = volume / volume.sum()
        self.assertAlmostEqual(float(np.interp(0.5, np.cumsum(share) - 0.5 * share, d)), 2.0,
                               delta=0.01)
        # by number: the number median is d50, the mass median above it (Hatch-Choate)
        d, f = self.classes(self.words_of("lognormal", "2.0", "1.3", "--basis", "number",
                                          "--classes", "41"))
        f = np.array(f)
        self.assertAlmostEqual(float(np.interp(0.5, np.cumsum(f) - 0.5 * f, d)), 2.0, delta=0.01)

    def test_table_fractions_by_volume_become_number_fractions(self):
        with tempfile.TemporaryDirectory() as folder:
            table = pathlib.Path(folder) / "psd.tsv"
            table.write_text("# diameter fraction\n1.0 0.2\n2.0 0.8\n")
            d, f = self.classes(self.words_of("table", str(table)))
            self.assertEqual(d, [1.0, 2.0])
            self.assertAlmostEqual(f[0], 2.0 / 3.0, places=6)
            d, f = self.classes(self.words_of("table", str(table), "--basis", "number"))
            self.assertAlmostEqual(f[0], 0.2, places=6)
            table.write_text("1.0 0.2\n-2.0 0.8\n")
            errors = io.StringIO()
            with contextlib.redirect_stderr(errors):
                self.assertEqual(sizes.main(["table", str(table)]), 1)
            self.assertIn("psd.tsv:2: diameter must be > 0", errors.getvalue())

    def test_paper_and_one_size(self):
        self.assertEqual(self.words_of("paper"), "poly 2 1 0.5 1.4 0.5")
        self.assertEqual(self.words_of("mono", "1.2"), "one 1.2")
        errors = io.StringIO()
        with contextlib.redirect_stderr(errors), self.assertRaises(SystemExit):
            sizes.parse_args(["lognormal", "1.0"])
        self.assertIn("lognormal takes 2 values, got 1", errors.getvalue())


if __name__ == "__main__":
    unittest.main()
