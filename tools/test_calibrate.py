#!/usr/bin/python3
"""Tests of tools/calibrate.py with a stand-in for LAMMPS whose optimum is known (run by ctest)."""

import contextlib
import io
import math
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time
import unittest
from unittest import mock

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import calibrate  # noqa: E402
import calibration_inputs  # noqa: E402
import stand_in  # noqa: E402
import sweep  # noqa: E402

TOOL = pathlib.Path(__file__).resolve().parent / "calibrate.py"

# The stand-in's law: model 4 settles at 0.45 + 0.05 log10(F_c / 0.3) - s log10(tau / 100)
# with s = 0.01 D / 0.005, lowered by 0.2 sqrt(A) under fncrit "shift A" and by 1e-3 per
# seed mod 3; models 1 - 3 at 0.6.  The targets below are the law at F_c 0.3, D 0.005, net.
# A run whose tau_ramp is FAKE_DRIFT_TAU still compacts by 0.01 through its hold (unsettled).
FAKE_LMP = """\
#!{python}
import math, os, pathlib, sys, time
words = sys.argv[1:]
var = {{words[k + 1]: words[k + 2] for k in range(len(words) - 2) if words[k] == "-var"}}
tau, hold = float(var["tau"]), float(var.get("hold", "50"))
if var["model"] == "4":
    phi = (0.45 + 0.05 * math.log10(float(var.get("gc_Fc", "0.3")) / 0.3)
           - 0.01 * float(var.get("gc_D", "0.005")) / 0.005 * math.log10(tau / 100))
    fncrit = var.get("gc_fncrit", "net").split()
    if fncrit[0] == "shift":
        phi -= 0.2 * math.sqrt(float(fncrit[1]))
else:
    phi = 0.6
phi -= 1e-3 * (int(var["seed"]) % 3)
with open({calls!r} + ".started", "a") as started:
    started.write(os.getcwd() + "\\n")
restarts = pathlib.Path(".")
if "nrestart" in var:                   # a long run's restart files ...
    for step in (100, 200, 300, 400):
        (restarts / f"settle.restart.{{step}}").write_text("restart")
time.sleep(float(os.environ.get("FAKE_SECONDS", "0")))
if "nrestart" in var:                   # ... and those left of them at its end
    (restarts / "seen").write_text(" ".join(sorted(
        f.name for f in restarts.glob("settle.restart.*"))))
rows = ["# model {{}} n {{}} tau_ramp {{}} hold {{}} P_targ 1e-3 seed {{}} dt 0.01".format(
            var["model"], var["n"], var["tau"], hold, var["seed"]),
        "# time phi P_target P f_v N_dv N_structural largest"]
for k in range(11):
    t = (tau + hold) * k / 10
    p = 1e-3 * min(1.0, t / tau)
    phi_t = 0.05 + (phi - 0.05) * min(1.0, t / tau)
    if tau == float(os.environ.get("FAKE_DRIFT_TAU", "nan")):
        phi_t += 0.01 * max(0.0, t - tau) / hold
    rows.append(f"{{t:g}} {{phi_t:.6f}} {{p:g}} {{p:g}} 0.01 1 0 1")
pathlib.Path("settle.dat").write_text("\\n".join(rows) + "\\n")
pathlib.Path(words[words.index("-log") + 1]).write_text("stand-in\\n")
with open({calls!r}, "a") as calls:
    calls.write(os.getcwd() + "\\n")
"""

TARGETS = """\
model tau phi tol
4 100 0.45 0.005
4 1000 0.44 0.005
4 1e4 0.43 0.005
"""

SPACE = """\
name        low   high  scale
gc_Fc       0.01  1     log
gc_D        5e-4  0.05  log
gc_fncrit   1e-4  1     log  or net  as "shift {}"
"""


class CalibrateTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.path = pathlib.Path(self.folder.name)
        self.calls = self.path / "calls"
        self.fake = stand_in.write(self.path, FAKE_LMP, calls=str(self.calls))
        self.targets = self.write("targets.tsv", TARGETS)
        self.space = self.write("space.tsv", SPACE)
        self.out = self.path / "study"

    def tearDown(self):
        self.folder.cleanup()

    def write(self, name, text):
        path = self.path / name
        path.write_text(text)
        return path

    def argv(self, trials, *extra, out=None):
        return ["--targets", str(self.targets), "--space", str(self.space), "--trials",
                str(trials), "--out", str(out or self.out), "--n", "500", "--hold", "50",
                "--lmp", str(self.fake), "--startup", "5", *extra]

    def calibrate(self, trials, *extra, out=None):
        output = io.StringIO()
        with contextlib.redirect_stdout(output):
            code = calibrate.main(self.argv(trials, *extra, out=out))
        self.assertEqual(code, 0, output.getvalue())
        return output.getvalue()

    def trials(self):
        return sweep.read_rows(self.out / "trials.tsv")

    def run_folders(self):
        return self.calls.read_text().split() if self.calls.exists() else []

    def assert_no_run_twice(self):
        folders = self.run_folders()
        self.assertEqual(len(folders), len(set(folders)), "a finished run was run again")

    def test_finds_the_known_optimum(self):
        self.calibrate(40, "--pruner", "none")
        best = sweep.read_rows(self.out / "best.tsv")
        self.assertLess(best[0]["objective"], 1.0, best[0])
        self.assertEqual(best[0]["gc_fncrit"], "net")
        self.assertAlmostEqual(best[0]["gc_Fc"] / 0.3, 1.0, delta=0.3)
        self.assertAlmostEqual(best[0]["gc_D"] / 0.005, 1.0, delta=0.3)
        rows = self.trials()
        self.assertEqual(len(rows), 40)
        self.assertEqual({r["state"] for r in rows}, {"COMPLETE"})
        # the values a trial ran with: four significant digits, as in its run folders
        self.assertTrue(all(f"{r['gc_Fc']:.4g}" == sweep.canonical(r["gc_Fc"]) for r in rows))
        self.assertTrue(all(f"gc_Fc={sweep.canonical(r['gc_Fc'])}," in " ".join(
            self.run_folders()) for r in rows))
        # the objective is the worst target's distance in units of its tolerance
        row = rows[7]
        law = [0.45 + 0.05 * math.log10(row["gc_Fc"] / 0.3) - 0.01 * row["gc_D"]
               / 0.005 * k - 0.002 for k in range(3)]     # seed 2231: -0.002
        if row["gc_fncrit"] != "net":
            law = [phi - 0.2 * float(row["gc_fncrit"].split()[1]) ** 0.5 for phi in law]
        self.assertAlmostEqual(row["objective"], max(abs(p - q) / 0.005 for p, q in zip(
            law, (0.45, 0.44, 0.43))), delta=2e-3)
        self.assertGreater((self.out / "best.png").stat().st_size, 5000)
        self.assertGreater((self.out / "trials.png").stat().st_size, 5000)
        importances = sweep.read_rows(self.out / "importances.tsv")
        over = {kind: {r["parameter"]: r for r in importances if r["over"] == kind}
                for kind in ("finished", "numbers")}
        self.assertEqual(set(over["finished"]), {"gc_Fc", "gc_D", "gc_fncrit:or"})
        self.assertEqual(set(over["numbers"]), {"gc_Fc", "gc_D", "gc_fncrit"})
        self.assertEqual({r["trials"] for r in over["finished"].values()}, {40})
        shifted = sum(r["gc_fncrit"] != "net" for r in rows)
        self.assertEqual({r["trials"] for r in over["numbers"].values()}, {shifted})
        for kind in over.values():
            self.assertAlmostEqual(sum(r["importance"] for r in kind.values()), 1.0, delta=0.01)
        self.assert_no_run_twice()

    def test_importances_see_what_the_objective_depends_on(self):
        # at tau_ramp 100 the stand-in's D has no effect (its slope multiplies log10(tau / 100));
        # random points (all startup trials): fANOVA on a sampler's clustered points is not
        self.targets = self.write("targets.tsv", "model tau phi tol\n4 100 0.45 0.005\n")
        self.calibrate(40, "--pruner", "none", "--startup", "40")
        rows = sweep.read_rows(self.out / "importances.tsv")
        for kind in ("finished", "numbers"):
            found = {r["parameter"]: r["importance"] for r in rows if r["over"] == kind}
            self.assertLess(found["gc_D"], 0.1, (kind, found))
            self.assertGreater(found["gc_Fc"], 2 * found["gc_D"], (kind, found))
        numbers = {r["parameter"]: r["importance"] for r in rows if r["over"] == "numbers"}
        self.assertGreater(numbers["gc_fncrit"], 2 * numbers["gc_D"], numbers)

    def test_a_variable_of_one_model_reaches_that_models_runs_alone(self):
        self.targets = self.write("targets.tsv", "model tau phi tol\n3 100 0.6 0.005\n"
                                  "4 100 0.45 0.005\n")
        self.space = self.write("space.tsv", "gc_Fc@4 0.01 1 log\ngc_D 5e-4 0.05 log\n")
        self.calibrate(3, "--pruner", "none")
        folders = self.run_folders()
        model3 = [f for f in folders if "/model3_" in f]
        model4 = [f for f in folders if "/model4_" in f]
        self.assertEqual((len(model3), len(model4)), (3, 3), folders)
        self.assertTrue(all("gc_Fc=" not in f and "gc_D=" in f for f in model3), model3)
        self.assertTrue(all("gc_Fc=" in f and "gc_D=" in f for f in model4), model4)
        rows = self.trials()
        self.assertIn("gc_Fc@4", rows[0])
        for row in rows:                    # the stand-in's model 4 takes the drawn F_c
            self.assertAlmostEqual(row["phi_m4_tau100"], 0.45 + 0.05 * math.log10(
                row["gc_Fc@4"] / 0.3) - 0.002, delta=2e-6)

    def test_a_second_call_finishes_the_study_and_runs_nothing_twice(self):
        self.calibrate(4)
        first = len(self.run_folders())
        self.calibrate(4)
        self.assertEqual(len(self.run_folders()), first, "a finished trial was evaluated again")
        self.calibrate(6)
        rows = self.trials()
        self.assertEqual(len(rows), 6)
        self.assert_no_run_twice()
        # the second call draws new points, not those of the first call again
        points = [(r["gc_Fc"], r["gc_D"], r["gc_fncrit"]) for r in rows]
        self.assertEqual(len(set(points)), len(points), points)

    def test_a_refined_study_does_not_replay_the_random_points_of_another(self):
        self.calibrate(3, "--pruner", "none")
        first = {(r["gc_Fc"], r["gc_D"]) for r in self.trials()}
        self.targets = self.write("targets2.tsv", TARGETS + "3 100 0.6 0.005\n")
        other = self.path / "refined"
        self.calibrate(3, "--pruner", "none", out=other)
        second = {(r["gc_Fc"], r["gc_D"]) for r in sweep.read_rows(other / "trials.tsv")}
        self.assertEqual(first & second, set(), (first, second))

    def test_resume_after_a_kill(self):
        env = dict(os.environ, FAKE_SECONDS="0.3")
        process = subprocess.Popen([sys.executable, str(TOOL), *self.argv(6)], env=env,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                   start_new_session=True)
        # killed while a run goes (started, not finished): its trial is left running
        started = pathlib.Path(str(self.calls) + ".started")
        deadline = time.time() + 120
        while time.time() < deadline and not (
                len(self.run_folders()) >= 5 and started.exists()
                and len(started.read_text().split()) > len(self.run_folders())):
            time.sleep(0.02)
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()
        killed_at = len(self.run_folders())
        self.assertGreaterEqual(killed_at, 5)
        self.assertLess(len(self.trials()) if (self.out / "trials.tsv").exists() else 0, 6)
        output = self.calibrate(6)
        self.assertIn("left running by", output)
        rows = self.trials()
        self.assertEqual(len(rows), 6)
        self.assertTrue({r["state"] for r in rows} <= {"COMPLETE", "PRUNED"})
        self.assert_no_run_twice()

    def test_two_workers_share_one_study(self):
        argv = self.argv(10, "--storage", "journal")
        env = dict(os.environ, FAKE_SECONDS="0.05")
        workers = [subprocess.Popen([sys.executable, str(TOOL), *argv, "--worker", str(k)],
                                    env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
                   for k in range(2)]
        outputs = [w.communicate(timeout=300)[0].decode() for w in workers]
        for worker, output in zip(workers, outputs):
            self.assertEqual(worker.returncode, 0, output)
        # both worked, and together they ran no trial twice
        self.assertTrue(all("objective so far" in output for output in outputs))
        numbers = [int(r["number"]) for r in self.trials()]
        self.assertEqual(len(numbers), len(set(numbers)))
        # a worker may start one as the other ends
        self.assertIn(len(numbers), (10, 11), "\n".join(outputs))
        self.assert_no_run_twice()

    def test_a_trial_is_drawn_whole_under_the_study_lock(self):
        # TPE of Optuna 3.1 fails on another worker's half-drawn trial (optuna/optuna#4459):
        # every value of a trial is drawn while its worker holds DIR/.study.lock
        held, drawn = [0], []

        class CountingLock(calibrate.StudyLock):
            def __enter__(self):
                held[0] += 1
                return super().__enter__()

            def __exit__(self, *exc):
                held[0] -= 1
                return super().__exit__(*exc)

        suggest = calibration_inputs.Parameter.suggest

        def recording_suggest(parameter, trial):
            drawn.append(held[0])
            return suggest(parameter, trial)

        with mock.patch.object(calibrate, "StudyLock", CountingLock), \
                mock.patch.object(calibration_inputs.Parameter, "suggest", recording_suggest):
            self.calibrate(7, "--jobs", "2")
        self.assertEqual(len(drawn), 3 * 7)
        self.assertTrue(all(count > 0 for count in drawn), drawn)
        self.assertEqual(held[0], 0)

    def test_an_error_of_the_tool_loses_no_trial(self):
        values = calibrate.target_values
        calls = [0]

        def failing_third(target, runs):
            calls[0] += 1
            if calls[0] == 3:
                raise ValueError("a stand-in for a bug")
            return values(target, runs)

        with mock.patch.object(calibrate, "target_values", failing_third), \
                contextlib.redirect_stderr(io.StringIO()) as errors:
            output = io.StringIO()
            with contextlib.redirect_stdout(output):
                self.assertEqual(calibrate.main(self.argv(4)), 1)
        self.assertIn("stopped by an error of the tool: ValueError('a stand-in for a bug')",
                      errors.getvalue())
        self.assertIn("trial 0 stopped by an error of the tool", output.getvalue())
        self.assertEqual(self.trials(), [])                         # no trial finished
        # the next call asks trial 0's values again (its runs are done: not run again)
        output = self.calibrate(4)
        rows = self.trials()
        self.assertEqual(len(rows), 4)
        self.assertTrue({r["state"] for r in rows} <= {"COMPLETE", "PRUNED"})
        self.assertNotIn(0, [r["number"] for r in rows])
        self.assert_no_run_twice()

    def test_pruning_stops_a_bad_trial_before_its_long_ramp(self):
        self.calibrate(3, "--pruner", "threshold 3", "--enqueue", "gc_Fc=0.01,gc_D=0.005,"
                       "gc_fncrit=net")
        bad = self.trials()[0]
        self.assertEqual(bad["gc_Fc"], 0.01)
        self.assertEqual(bad["state"], "PRUNED")
        self.assertEqual(str(bad["phi_m4_tau10000"]), "nan")
        self.assertGreater(bad["objective"], 3)
        tau_1e4 = [f for f in self.run_folders() if "gc_Fc=0.01," in f and "tau10000" in f]
        self.assertEqual(tau_1e4, [], "the pruned trial ran its longest ramp")
        # a trial is never pruned after its last target: one target, nothing pruned
        self.targets = self.write("one.tsv", "model tau phi tol\n4 100 0.45 0.005\n")
        self.calibrate(2, "--pruner", "threshold 3", "--enqueue", "gc_Fc=0.01,gc_D=0.005,"
                       "gc_fncrit=net", out=self.path / "one")
        rows = sweep.read_rows(self.path / "one/trials.tsv")
        self.assertEqual([r["state"] for r in rows], ["COMPLETE", "COMPLETE"])

    def test_a_set_is_enqueued_once(self):
        # calls that only enqueue (the study holds --trials already) leave one waiting trial
        # with the set, not one per call; a partial set is enqueued once too
        for _ in range(2):
            self.calibrate(0, "--enqueue", "gc_Fc=0.02,gc_D=0.005,gc_fncrit=net",
                           "--enqueue", "gc_Fc=0.03")
        self.calibrate(3)
        rows = self.trials()
        self.assertEqual([r["gc_Fc"] for r in rows[:2]], [0.02, 0.03])
        self.assertNotIn(rows[2]["gc_Fc"], (0.02, 0.03))
        # once run, neither is enqueued again
        self.calibrate(4, "--enqueue", "gc_Fc=0.02,gc_D=0.005,gc_fncrit=net",
                       "--enqueue", "gc_Fc=0.03")
        self.assertNotIn(self.trials()[3]["gc_Fc"], (0.02, 0.03))

    def test_the_targets_that_did_not_settle_are_named(self):
        # seed 2231 packs 0.448 at tau_ramp 100, and its drift through the hold adds 0.01
        with mock.patch.dict(os.environ, FAKE_DRIFT_TAU="100"):
            output = self.calibrate(1, "--confirm", "1",
                                    "--enqueue", "gc_Fc=0.3,gc_D=0.005,gc_fncrit=net")
        self.assertEqual(self.trials()[0]["settled"], "no: m4_tau100")
        self.assertEqual(sweep.read_rows(self.out / "confirm.tsv")[0]["settled"],
                         "no: m4_tau100")
        self.assertIn("m4_tau100: phi 0.4580 (target 0.4500; not settled)", output)
        self.assertIn("m4_tau1000: phi 0.4380 (target 0.4400); objective", output)
        self.assertEqual(calibrate.unsettled_keys("no: m4_tau100,m4_tau1000"),
                         {"m4_tau100", "m4_tau1000"})
        self.assertIsNone(calibrate.unsettled_keys("no"))
        self.assertEqual(calibrate.unsettled_keys("yes"), set())

    def test_a_running_run_keeps_only_its_two_newest_restart_files(self):
        with mock.patch.object(calibrate, "TEND_EVERY", 0.1), \
                mock.patch.dict(os.environ, FAKE_SECONDS="0.5"):
            self.calibrate(1, "--restart-every", "100")
        seen = [(pathlib.Path(f) / "seen").read_text() for f in self.run_folders()]
        self.assertEqual(seen, ["settle.restart.300 settle.restart.400"] * 3)
        self.assertFalse(list(self.out.glob("runs/*/*/settle.restart.*")),
                         "a finished run keeps none")

    def test_the_study_is_rebuilt_from_its_table(self):
        self.calibrate(5)
        table = (self.out / "trials.tsv").read_text()
        best = (self.out / "best.tsv").read_text()
        calls = len(self.run_folders())
        (self.out / "study.db").unlink()
        output = self.calibrate(5)
        self.assertIn("rebuilt the study", output)
        self.assertEqual(len(self.run_folders()), calls)
        self.assertEqual((self.out / "trials.tsv").read_text(), table)
        self.assertEqual((self.out / "best.tsv").read_text(), best)
        self.calibrate(7)
        self.assertEqual(len(self.trials()), 7)

    def test_a_rebuilt_study_keeps_the_numbers_of_its_table(self):
        # a record with gaps (trials asked again are not written) renumbered 1, 3, 5, 7, 9
        self.calibrate(5)
        path = self.out / "trials.tsv"
        lines = path.read_text().splitlines()
        renumbered = [lines[0]] + [f"{2 * k + 1}\t" + line.split("\t", 1)[1]
                                   for k, line in enumerate(lines[1:])]
        path.write_text("\n".join(renumbered) + "\n")
        (self.out / "study.db").unlink()
        output = self.calibrate(7)
        numbers = [int(row["number"]) for row in self.trials()]
        self.assertEqual(numbers, [1, 3, 5, 7, 9, 10, 11])
        best = [int(row["number"]) for row in sweep.read_rows(self.out / "best.tsv")]
        self.assertTrue(set(best) <= set(numbers), best)
        self.assertRegex(output, r"trial 1[01] m4_tau100")
        self.assertNotRegex(output, r"trial [0-6] m4_tau")

    def test_confirmation_with_more_seeds(self):
        self.calibrate(6, "--confirm", "2", "--enqueue", "gc_Fc=0.3,gc_D=0.005,gc_fncrit=net")
        rows = sweep.read_rows(self.out / "confirm.tsv")
        self.assertEqual(len(rows), 2)
        self.assertEqual(rows[0]["seeds"], 3)
        # seeds 2231, 2232, 2233: offsets 2, 0, 1 thousandths, mean 0.449 +- 0.000577
        self.assertEqual(rows[0]["phi_m4_tau100"], "0.4490 +- 0.0006")
        self.assertAlmostEqual(rows[0]["objective"], 0.2, places=3)

    def test_a_changed_study_is_refused(self):
        self.calibrate(2)
        with contextlib.redirect_stderr(io.StringIO()) as errors:
            self.assertEqual(calibrate.main(self.argv(2, "--var", "T0", "1e-4")), 2)
        self.assertIn("other var", errors.getvalue())

    def test_bad_input_is_named(self):
        cases = [
            ("space", "gc_foo 1 2 log\n", "line 1: unknown variable 'gc_foo'"),
            ("space", "gc_Fc 1 0.1 log\n", "line 1: low 1 must be below high 0.1"),
            ("space", "gc_Fc 0 1 log\n", "line 1: a log scale needs low > 0, got 0"),
            ("space", "gc_Fc 0.1 1 cubic\n", "line 1: scale must be log or linear, got 'cubic'"),
            ("space", "gc_Fc 0.1 x log\n", "line 1: high must be a number, got 'x'"),
            ("space", "gc_fncrit 1e-6 1 log as shift\n", "line 1: 'as' takes a text with one {}"),
            ("space", "pdamp@9 5 200 log\n", "line 1: pdamp@9: model '9' does not exist"),
            ("space", "pdamp@four 5 200 log\n", "line 1: pdamp@four: model 'four' does not"),
            ("space", "pdamp 5 200 log\npdamp@4 5 200 log\n",
             "line 2: pdamp@4 and pdamp would both set pdamp for one model"),
            ("space", "gc_Fc@3 0.01 1 log\n", "gc_Fc@3 is for a model that no target of"),
            ("targets", "", "no targets"),
            ("targets", "model tau phi tol\n", "a header but no targets"),
            ("targets", "model tau phi\n4 100 0.4\n", "line 1: the header must begin"),
            ("targets", "model tau phi tol\n4 100 0.4\n", "line 2: 3 values, the header names 4"),
            ("targets", "model tau phi tol\n7 100 0.4 0.01\n", "line 2: model '7' does not exist"),
            ("targets", "model tau phi tol\n4 1e2 abc 0.01\n", "line 2: phi must be a number, "
             "got 'abc'"),
            ("targets", "model tau phi tol\n4 100 0.4 0\n", "line 2: tol must be positive"),
            ("targets", "model tau phi tol\n4 100 0.4 0.01\n4 1e2 0.4 0.01\n",
             "line 3: a second target for model 4 at tau 1e2"),
        ]
        for kind, text, message in cases:
            with self.subTest(message):
                path = self.write(f"bad_{kind}.tsv", text)
                argv = self.argv(1, out=self.path / "bad")
                argv[argv.index(f"--{kind}") + 1] = str(path)
                with contextlib.redirect_stderr(io.StringIO()) as errors:
                    self.assertEqual(calibrate.main(argv), 2)
                self.assertIn(f"{path}", errors.getvalue())
                self.assertIn(message, errors.getvalue())
        with contextlib.redirect_stderr(io.StringIO()), self.assertRaises(SystemExit):
            calibrate.main(self.argv(1, "--var", "gc_nothing", "1"))
        self.assertEqual(self.run_folders(), [])

    def test_slurm_array_of_workers(self):
        script = self.path / "study.sbatch"
        self.calibrate(3, "--storage", "journal", "--jobs", "4", "--slurm", str(script),
                       "--sbatch", "time=24:00:00")
        text = script.read_text()
        self.assertIn("#SBATCH --array=0-3", text)
        self.assertIn("#SBATCH --time=24:00:00", text)
        self.assertIn("--storage journal", text)
        self.assertTrue(text.rstrip().endswith('--jobs 1 --worker "$SLURM_ARRAY_TASK_ID"'))
        self.assertNotIn("--slurm", text)
        self.assertEqual(self.run_folders(), [])


if __name__ == "__main__":
    unittest.main()
