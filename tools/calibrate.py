#!/usr/bin/python3
"""Calibrate in.settle / parameter-set variables against target packing fractions (Optuna).

  tools/calibrate.py --targets T.tsv --space S.tsv --trials 60 --out DIR [--n 1000]
      [--hold 1000] [--seeds 2231] [--var NAME VALUE ...] [--jobs 1] [--np 1]
      [--confirm 5] [--storage sqlite|journal] [--slurm FILE]

T.tsv, the targets (a header line, then one target a line; '#' starts a comment):
    model  tau    phi    tol   [f_v tol_f_v] [N_structural tol_N_structural]
    4      100    0.435  0.01
  a '-' in an optional column means no target of that quantity on that line.
S.tsv, the search space (one variable a line, an optional header 'name ...'):
    gc_Fc      0.01  1     log                  log-uniform in [0.01, 1]
    pdrag      0     2     linear               uniform in [0, 2]
    T0         1e-8  1e-3  log  or 0            exactly 0, or log-uniform
    gc_fncrit  1e-6  1     log  or net  as "shift {}"   net, or "shift A"
    gc_twisting choice marshall "sds 1 0.1 0.5" one of the listed values
    pdamp@4    5     2000  log                  model 4's runs alone (the others
                                            keep their parameter file's value)
  Names are variables of examples/settling/in.settle or potentials/*.mod (what
  tools/sweep.py takes with --var); 'as' writes the number into a text; a
  number is used with four significant digits.

A trial picks a value of every variable (define-by-run: the number of an
'or' variable is drawn only when the 'or' value is not), then runs its
targets from the cheapest ramp up, each with --seeds, through tools/sweep.py's
runner: the same folders DIR/runs/<variables>/model<M>_tau<T>_seed<S>/, the
same skipping of finished runs and continuation from restart files (of
which a running run keeps its two newest).  The
objective is the largest |value - target| / tol over the targets run so far;
after each target the trial reports it, and a trial the pruner (--pruner)
finds worse than the study's others stops there, before its longer ramps.

The study lives in DIR: study.db (SQLite) or, with --storage journal, the
journal file study.journal that workers on several machines of a cluster share
(--slurm FILE writes a job array of --jobs such workers).  --trials counts the
finished trials DIR holds, so the same command after a kill finishes the
study: a trial its dead worker left running is retried with the same values,
and its finished runs are not run again.  study.json holds the settings the
trials were run with; a second call with other targets, space, n, hold,
seeds or --var is refused.  The record to commit is DIR/trials.tsv (one row a
trial: number, state, variables, each target's value, settled, objective);
settled is 'yes' or 'no: ' and the targets whose runs had not settled
(tools/kinetics.py's rule: over the hold's second half the pressure's rms
deviation within 10% of its target and phi's range within 0.002; best.png
draws them open).  From it and study.json a machine without the database
rebuilds the study (its trials keep their numbers; new ones count on from
the largest).

At the end: DIR/best.tsv (the best complete trials, best first), with
--confirm K the K best run with --confirm-seeds more seeds (confirm.tsv: each
target's mean +- standard error, the objective from the means),
importances.tsv (Optuna's fANOVA importances for log(objective), mean and sd
over five forests, over the finished trials, a pruned one at the objective it
had reached; of an 'or' variable these see only whether it took its 'or'
value, so a second set, 'numbers', is over the trials that drew all numbers),
best.png (each best set's phi(tau_ramp) against the targets), trials.png
(every trial's objective against each variable).
"""

import argparse
import contextlib
import fcntl
import json
import math
import os
import pathlib
import shlex
import socket
import statistics
import sys
import threading
import time
import traceback
import warnings
import zlib
from types import SimpleNamespace

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import gc_analysis  # noqa: E402
import kinetics  # noqa: E402
import sweep  # noqa: E402
from calibration_inputs import (QUANTITIES, InputError, known_variables,  # noqa: E402
                                model_point, read_space, read_targets, rounded)

RESULT_COLUMN = {"phi": "phi_settled", "f_v": "f_v", "N_structural": "N_structural"}
TEND_EVERY = 60.0                                 # seconds between tendings of running runs
MIN_IMPORTANCE_TRIALS = 4                         # fewer trials give no importances
EVALUATOR_SEEDS = 5                               # fANOVA forests averaged per importance


# ---------------------------------------------------------------------- runs

def run_settings(args):
    """The attributes tools/sweep.py's Run takes from its options."""
    return SimpleNamespace(out=args.out / "runs", n=args.n, hold=args.hold, var=args.var,
                           dt=None, restart_every=args.restart_every, np=args.np,
                           lmp=args.lmp, launcher=args.launcher)


def complete(runs, jobs):
    """Run the unfinished runs, jobs at a time; the runs that failed.  A run another worker
    of the study is running (it holds the lock file of the run's folder) is waited for,
    not run a second time.  Running runs are tended every TEND_EVERY seconds."""
    todo, active, failed = list(runs), [], []
    tended = time.time()
    while todo or active:
        for run in list(todo):
            if len(active) >= jobs:
                break
            lock = claim(run.folder)
            if lock is None:
                continue                                # another worker's: look again later
            todo.remove(run)
            if run.done():
                lock.close()
                continue
            run.start()
            run.lock = lock
            active.append(run)
        time.sleep(0.1)
        for run in [r for r in active if r.process.poll() is not None]:
            active.remove(run)
            if not run.finish():
                failed.append(run)
            run.lock.close()
        if time.time() - tended >= TEND_EVERY:
            tended = time.time()
            for run in active:
                run.tend()
    return failed


def claim(folder):
    """The open lock file of a run's folder, locked for this process (released when it is
    closed or the process dies), or None while another process holds it."""
    folder.mkdir(parents=True, exist_ok=True)
    handle = open(folder / ".lock", "a", encoding="utf-8")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        handle.close()
        return None
    return handle


class StudyLock:
    """The study folder's lock across processes (DIR/.study.lock, blocking): what a worker
    does to the study in one piece (draw a trial, tell it and write trials.tsv, fail and
    re-ask left trials), so that no worker sees a half-drawn trial or writes trials.tsv from
    a view older than another worker's last table."""

    def __init__(self, folder):
        self.path = folder / ".study.lock"

    def __enter__(self):
        self.handle = open(self.path, "a", encoding="utf-8")
        fcntl.flock(self.handle, fcntl.LOCK_EX)
        return self

    def __exit__(self, *exc):
        self.handle.close()


def target_values(target, runs):
    """Mean over the runs' seeds of each quantity of the target, its standard error, and
    whether every run settled (kinetics.py's criterion, late in the hold)."""
    results = [run.result() for run in runs]
    values, errors = {}, {}
    for quantity in QUANTITIES:
        values[quantity], errors[quantity] = gc_analysis.mean_and_error(
            r[RESULT_COLUMN[quantity]] for r in results)
    settled = True
    for run in runs:
        table = run.table()
        _, late, swing = kinetics.hold_stability(table, float(table.meta["P_targ"]))
        settled &= late <= kinetics.SETTLED_P and swing <= kinetics.SETTLED_PHI
    return values, errors, settled


def settled_text(unsettled):
    """The record's settled column: 'yes', or 'no: ' and the keys of the targets whose runs
    had not settled."""
    return "no: " + ",".join(unsettled) if unsettled else "yes"


def unsettled_keys(text):
    """The target keys a settled column names; None if it does not say which ('no' of a
    record from before they were named, '-')."""
    if text == "yes":
        return set()
    return set(text[len("no: "):].split(",")) if text.startswith("no: ") else None


class Study:
    """The Optuna study in DIR and what the tool does with it."""

    def __init__(self, args, targets, space):
        import optuna
        optuna.logging.set_verbosity(optuna.logging.WARNING)
        warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
        self.optuna = optuna
        self.args, self.targets, self.space = args, targets, space
        self.worker = f"{socket.gethostname()}:{os.getpid()}"
        self.lock = threading.Lock()
        self.errors = []                                # the tool's errors in worker threads
        self.check_settings()
        if args.storage == "journal":
            path = str(args.out / "study.journal")
            storage = optuna.storages.JournalStorage(optuna.storages.JournalFileStorage(
                path, lock_obj=optuna.storages.JournalFileOpenLock(path)))
        else:
            storage = f"sqlite:///{args.out / 'study.db'}"
        self.study = optuna.create_study(study_name="calibration", storage=storage,
                                         pruner=self.pruner(), direction="minimize",
                                         load_if_exists=True)
        self.rebuild_from_table()
        recorded = [t.user_attrs["number"] for t in self.study.get_trials(deepcopy=False)
                    if "number" in t.user_attrs]
        self.number_shift = max(recorded) + 1 - len(recorded) if recorded else 0
        # a call that continues a study draws anew: seeded by the trials it finds as well, its
        # sampler does not replay the points of the call before it (whose runs exist); and by
        # the study's targets and space, so that a study refined from another (a target added,
        # a bound moved) does not start with the other's random points again
        seed = (args.sampler_seed + args.worker + 1000 * len(self.study.trials)
                + 1000003 * (zlib.crc32(json.dumps(self.settings(), sort_keys=True).encode())
                             % 1000))
        self.study.sampler = optuna.samplers.TPESampler(seed=seed, multivariate=True, group=True,
                                                        constant_liar=True,
                                                        n_startup_trials=args.startup)

    def pruner(self):
        kind, value = self.args.pruner
        if kind == "median":
            return self.optuna.pruners.MedianPruner(n_startup_trials=self.args.startup)
        if kind == "threshold":
            return self.optuna.pruners.ThresholdPruner(upper=value)
        return self.optuna.pruners.NopPruner()

    def settings(self):
        """What makes two calls one study (how runs are run may change between calls)."""
        return {"targets": self.args.targets.read_text(encoding="utf-8"),
                "space": self.args.space.read_text(encoding="utf-8"),
                "n": self.args.n, "hold": self.args.hold, "seeds": self.args.seeds,
                "var": [list(pair) for pair in self.args.var]}

    def check_settings(self):
        path = self.args.out / "study.json"
        mine = self.settings()
        if path.exists():
            theirs = json.loads(path.read_text(encoding="utf-8"))
            changed = [key for key in mine if theirs.get(key) != mine[key]]
            if changed:
                raise InputError(f"{path}: this study was run with other {', '.join(changed)}; "
                                 "use another --out for a new study")
        else:
            self.args.out.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(mine, indent=1) + "\n", encoding="utf-8")

    # ------------------------------------------------------------ the record
    def columns(self):
        extra = [f"{q}_{t.key}" for t in self.targets for q in t.goals if q != "phi"]
        return ["number", "state", *(p.name for p in self.space),
                *(f"phi_{t.key}" for t in self.targets), *extra, "settled", "objective"]

    def rebuild_from_table(self):
        """A study with no trials but a trials.tsv beside it: the trials of the table."""
        path = self.args.out / "trials.tsv"
        if self.study.trials or not path.exists():
            return
        states = self.optuna.trial.TrialState
        rows = sweep.read_rows(path)
        for row in rows:
            params, distributions = {}, {}
            for parameter in self.space:
                text = sweep.canonical(row[parameter.name])
                if text == "-":
                    continue
                found = parameter.params(text)
                params.update(found)
                distributions.update({k: v for k, v in parameter.distributions().items()
                                      if k in found})
            worst, intermediate, attrs = 0.0, {}, {}
            for step, target in enumerate(self.targets):
                value = row[f"phi_{target.key}"]
                if isinstance(value, str) or math.isnan(value):
                    break
                values = {"phi": value, **{q: row[f"{q}_{target.key}"] for q in target.goals
                                           if q != "phi"}}
                attrs[target.key] = values
                worst = max(worst, target.distance(values))
                intermediate[step] = worst
            state = getattr(states, row["state"])
            attrs["settled"] = row["settled"]
            self.study.add_trial(self.optuna.trial.create_trial(
                state=state, params=params, distributions=distributions,
                value=row["objective"] if state == states.COMPLETE else None,
                intermediate_values=intermediate,
                user_attrs={**attrs, "number": int(row["number"])}))
        print(f"calibrate: rebuilt the study from {path} ({len(rows)} trials)", flush=True)

    def number(self, trial):
        """A trial's number in the record: a trial rebuilt from trials.tsv keeps its number
        there (Optuna numbers the trials it is given from 0), later trials count on from the
        largest."""
        return trial.user_attrs.get("number", trial.number + self.number_shift)

    def point(self, trial):
        """A finished trial's variables as -var text ('-' for none)."""
        names = {p.name: p for p in self.space}
        found = {}
        for name, parameter in names.items():
            if parameter.choices is not None:
                found[name] = trial.params.get(name, "-")
            elif parameter.alt is not None and trial.params.get(parameter.switch):
                found[name] = parameter.alt
            elif name in trial.params:
                value = rounded(trial.params[name], parameter.low, parameter.high)
                found[name] = parameter.template.format(sweep.canonical(value))
            else:
                found[name] = "-"
        return found

    def write_trials(self):
        states = self.optuna.trial.TrialState
        rows = []
        for trial in self.study.trials:
            if trial.state == states.RUNNING or trial.user_attrs.get("killed"):
                continue
            if trial.state == states.WAITING:
                continue
            point = self.point(trial)
            values = [trial.user_attrs.get(t.key, {}) for t in self.targets]
            row = [str(self.number(trial)), trial.state.name, *(point[p.name] for p in self.space),
                   *(f"{v['phi']:.6f}" if "phi" in v else "nan" for v in values)]
            row += [f"{v[q]:.6g}" if q in v else "nan" for t, v in zip(self.targets, values)
                    for q in t.goals if q != "phi"]
            row += [trial.user_attrs.get("settled", "-"), f"{self.reached(trial):.4f}"]
            rows.append(row)
        sweep.write_tsv(self.args.out / "trials.tsv", self.columns(), rows)
        return rows

    # ------------------------------------------------------------ the trials
    def finished_count(self):
        """Trials that count against --trials: finished, failed by their set (not killed),
        and running in a live worker."""
        states = self.optuna.trial.TrialState
        return sum(1 for t in self.study.get_trials(deepcopy=False)
                   if t.state in (states.COMPLETE, states.PRUNED, states.RUNNING)
                   or (t.state == states.FAIL and not t.user_attrs.get("killed")))

    def retry_killed(self):
        """Trials left running by a dead worker of this machine (or all running trials,
        with --fail-running) fail and are asked again with the same values.  A running trial
        without a worker died between its ask and its draw: no live worker leaves one, since
        both happen under the study lock, which this holds too."""
        host = socket.gethostname()
        with StudyLock(self.args.out):
            for trial in self.study.get_trials(deepcopy=False,
                                               states=(self.optuna.trial.TrialState.RUNNING,)):
                worker = trial.user_attrs.get("worker")
                name, _, pid = (worker or "").rpartition(":")
                if (not self.args.fail_running and worker is not None
                        and (name != host or pid_alive(int(pid)))):
                    continue
                self.ask_again(trial, f"was left running by {worker or 'a worker'}")

    def ask_again(self, trial, why):
        """A trial that its set did not fail fails, marked killed (it neither counts nor is
        written), and its values are asked again."""
        storage = self.study._storage
        storage.set_trial_user_attr(trial._trial_id, "killed", True)
        storage.set_trial_state_values(trial._trial_id, state=self.optuna.trial.TrialState.FAIL)
        self.study.enqueue_trial(trial.params, user_attrs={"retry_of": self.number(trial)})
        print(f"calibrate: trial {self.number(trial)} {why}: asked again with its values",
              flush=True)

    def enqueue(self, texts):
        """--enqueue NAME=VALUE,... : a first trial with these values (the rest drawn)."""
        names = {p.name: p for p in self.space}
        # an enqueued trial keeps its set as fixed_params: a waiting one has no params yet,
        # a run one has the rest drawn besides; a trial rebuilt from the table has params only
        queued = {tuple(sorted(values.items())) for t in self.study.trials
                  for values in (t.params, t.system_attrs.get("fixed_params") or {})}
        for text in texts:
            params = {}
            for item in text.split(","):
                name, _, value = item.partition("=")
                if name not in names:
                    raise InputError(f"--enqueue {text!r}: {name!r} is not in {self.args.space}")
                params.update(names[name].params(value.strip()))
            if tuple(sorted(params.items())) not in queued:
                self.study.enqueue_trial(params)

    @contextlib.contextmanager
    def exclusive(self):
        """The study to this thread alone: the other threads of this call and the other
        workers of the study wait."""
        with self.lock, StudyLock(self.args.out):
            yield

    def draw(self):
        """A new trial and its whole point, in one piece under both locks: TPE of Optuna 3.1
        (multivariate, constant liar) fails on another worker's trial that holds some of a
        group's values and not yet its categorical one (optuna/optuna#4459), so no worker
        may see a trial half drawn.  None once DIR holds --trials."""
        with self.exclusive():
            if self.finished_count() >= self.args.trials:
                return None, None
            trial = self.study.ask()
            trial.set_user_attr("worker", self.worker)
            return trial, {p.name: p.suggest(trial) for p in self.space}

    def objective(self, trial, point):
        settings = run_settings(self.args)
        worst, unsettled = 0.0, []
        for step, target in enumerate(self.targets):
            runs = [sweep.Run(settings, target.model, target.tau, seed,
                              model_point(self.space, point, target.model))
                    for seed in self.args.seeds]
            failed = complete(runs, 1)
            if failed:
                raise RuntimeError(f"run {failed[0].folder} failed (see its log.settle)")
            values, _, target_settled = target_values(target, runs)
            if not target_settled:
                unsettled.append(target.key)
            trial.set_user_attr(target.key, {q: values[q] for q in QUANTITIES})
            trial.set_user_attr("settled", settled_text(unsettled))
            worst = max(worst, target.distance(values))
            trial.report(worst, step)
            print(f"calibrate: trial {self.number(trial)} {target.key}: phi {values['phi']:.4f} "
                  f"(target {target.goals['phi'][0]:.4f}"
                  f"{'' if target_settled else '; not settled'}); objective so far {worst:.3f}",
                  flush=True)
            if step + 1 < len(self.targets) and trial.should_prune():
                raise self.optuna.TrialPruned()
        return worst

    def work(self):
        """One worker thread: trials until DIR holds --trials of them.  An error of the tool
        (not of a run) stops the thread; its trial is asked again by the next call."""
        states = self.optuna.trial.TrialState
        trial = None
        try:
            while True:
                trial, point = self.draw()
                if trial is None:
                    return
                state, value = states.FAIL, None
                try:
                    value = self.objective(trial, point)
                    state = states.COMPLETE
                except self.optuna.TrialPruned:
                    state = states.PRUNED
                except RuntimeError as error:
                    sys.stderr.write(f"calibrate: trial {self.number(trial)} failed: {error}\n")
                with self.exclusive():
                    self.study.tell(trial, value, state=state)
                    number, trial = self.number(trial), None   # told: never asked again
                    self.write_trials()
                print(f"calibrate: trial {number} {state.name}"
                      + (f", objective {value:.3f}" if value is not None else ""), flush=True)
        except Exception as error:
            self.errors.append(error)
            traceback.print_exc()
            if trial is not None:
                with self.exclusive():
                    self.ask_again(trial, f"stopped by an error of the tool ({error!r})")

    def optimize(self):
        self.retry_killed()
        threads = [threading.Thread(target=self.work) for _ in range(self.args.jobs)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()

    # ------------------------------------------------------------ the results
    def best(self, count):
        complete_trials = [t for t in self.study.trials
                           if t.state == self.optuna.trial.TrialState.COMPLETE]
        return sorted(complete_trials, key=lambda t: (t.value, t.number))[:count]

    def write_best(self):
        best = self.best(self.args.best)
        rows = [[str(self.number(t)), *(self.point(t)[p.name] for p in self.space),
                 *(f"{t.user_attrs[x.key]['phi']:.6f}" for x in self.targets),
                 f"{t.value:.4f}"] for t in best]
        sweep.write_tsv(self.args.out / "best.tsv", ["number", *(p.name for p in self.space),
                                               *(f"phi_{t.key}" for t in self.targets),
                                               "objective"], rows)
        return best

    def confirm(self, best):
        """The best trials with more seeds: per target mean +- se over all its seeds."""
        settings = run_settings(self.args)
        seeds = [*self.args.seeds, *self.args.confirm_seeds]
        groups = []
        for trial in best:
            point = self.point(trial)
            groups.append((trial, [[sweep.Run(settings, t.model, t.tau, s,
                                              model_point(self.space, point, t.model))
                                    for s in seeds] for t in self.targets]))
        failed = complete([run for _, runs in groups for per in runs for run in per],
                          self.args.jobs)
        if failed:
            raise RuntimeError(f"confirmation run {failed[0].folder} failed")
        rows, confirmed = [], []
        for trial, runs in groups:
            entry = {"number": self.number(trial), "point": self.point(trial), "targets": []}
            worst = 0.0
            for target, per in zip(self.targets, runs):
                values, errors, settled = target_values(target, per)
                worst = max(worst, target.distance(values))
                entry["targets"].append((target, values, errors, settled))
            entry["objective"] = worst
            confirmed.append(entry)
            rows.append([str(entry["number"]), *(entry["point"][p.name] for p in self.space),
                         *(f"{v['phi']:.4f} +- {e['phi']:.4f}" for _, v, e, _ in entry["targets"]),
                         settled_text([t.key for t, *_, s in entry["targets"] if not s]),
                         str(len(seeds)), f"{worst:.4f}"])
        confirmed.sort(key=lambda e: e["objective"])
        rows.sort(key=lambda r: float(r[-1]))
        sweep.write_tsv(self.args.out / "confirm.tsv",
                  ["number", *(p.name for p in self.space),
                   *(f"phi_{t.key}" for t in self.targets), "settled", "seeds", "objective"],
                  rows)
        return confirmed

    def reached(self, trial):
        """A trial's objective: a complete one's value, else the largest it had reported (a
        pruned trial's lower bound, the objective only grows; nan before its first target)."""
        if trial.state == self.optuna.trial.TrialState.COMPLETE:
            return trial.value
        return max(trial.intermediate_values.values(), default=math.nan)

    def finished_objectives(self):
        """Every finished trial with its objective, a pruned one's the one it had reached, so
        that the trials a pruner stopped early still say which values fail."""
        states = self.optuna.trial.TrialState
        return [(t, self.reached(t)) for t in self.study.trials
                if t.state == states.COMPLETE or (t.state == states.PRUNED and t.intermediate_values)]

    def importances_over(self, finished, names):
        """fANOVA importances of the variables names for log(objective), over the finished
        trials that have them all: mean and standard deviation over EVALUATOR_SEEDS forests."""
        scratch = self.optuna.create_study(direction="minimize")
        for trial, objective in finished:
            if all(name in trial.params for name in names):
                scratch.add_trial(self.optuna.trial.create_trial(
                    params={n: trial.params[n] for n in names},
                    distributions={n: trial.distributions[n] for n in names},
                    value=math.log(max(objective, 1e-12))))
        if len(scratch.trials) < MIN_IMPORTANCE_TRIALS:
            return len(scratch.trials), {}
        found = {name: [] for name in names}
        for seed in range(EVALUATOR_SEEDS):
            evaluator = self.optuna.importance.FanovaImportanceEvaluator(seed=seed)
            for name, value in self.optuna.importance.get_param_importances(
                    scratch, evaluator=evaluator, params=list(names)).items():
                found[name].append(value)
        summary = {name: (statistics.mean(v), statistics.stdev(v)) for name, v in found.items()}
        return len(scratch.trials), dict(sorted(summary.items(), key=lambda kv: -kv[1][0]))

    def write_importances(self):
        """importances.tsv over two sets of trials: 'finished', every finished trial with the
        variables every trial has (of an 'or' variable, only whether it took the 'or' value),
        and 'numbers', the trials that drew a number for every 'or' variable, with those
        numbers (T0's value is seen only there)."""
        finished = self.finished_objectives()
        names = {"finished": [p.name if p.alt is None else p.switch for p in self.space],
                 "numbers": [p.name for p in self.space]}
        rows, result = [], {}
        for over, wanted in names.items():
            if over == "numbers" and wanted == names["finished"]:
                continue                                # no 'or' variable: one set only
            count, found = self.importances_over(finished, wanted)
            rows += [[over, str(count), name, f"{mean:.4f}", f"{sd:.4f}"]
                     for name, (mean, sd) in found.items()]
            if over == "finished":
                result = {name: mean for name, (mean, _) in found.items()}
        if rows:
            sweep.write_tsv(self.args.out / "importances.tsv",
                            ["over", "trials", "parameter", "importance", "sd"], rows)
        return result

    def plot(self, best, confirmed):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        models = sorted({t.model for t in self.targets})
        figure, axes = plt.subplots(1, len(models), figsize=(5 * len(models), 4), squeeze=False)
        for axis, model in zip(axes[0], models):
            mine = [t for t in self.targets if t.model == model]
            taus = [t.tau for t in mine]
            axis.errorbar(taus, [t.goals["phi"][0] for t in mine],
                          yerr=[t.goals["phi"][1] for t in mine], fmt="s", color="k",
                          capsize=4, label="target +- tol")
            if confirmed:
                for entry in confirmed:
                    chosen = [(t.tau, v["phi"], e["phi"], s) for t, v, e, s in entry["targets"]
                              if t.model == model]
                    ramps, phis, errors, settled = zip(*chosen)
                    line = axis.errorbar(ramps, phis, yerr=errors, marker="o", capsize=2,
                                         label=f"trial {entry['number']} "
                                               f"({entry['objective']:.2f})")
                    self.mark_unsettled(axis, ramps, phis, settled, line[0].get_color())
            else:
                for trial in best:
                    phis = [trial.user_attrs[t.key]["phi"] for t in mine]
                    line, = axis.plot(taus, phis, "o-",
                                      label=f"trial {self.number(trial)} ({trial.value:.2f})")
                    unsettled = unsettled_keys(trial.user_attrs.get("settled", "-")) or set()
                    self.mark_unsettled(axis, taus, phis, [t.key not in unsettled for t in mine],
                                        line.get_color())
            axis.set_xscale("log")
            axis.set_xlabel("tau_ramp")
            axis.set_ylabel(f"phi_settled, model {model}")
            axis.legend(fontsize="x-small", title="open: not settled", title_fontsize="x-small")
        figure.tight_layout()
        figure.savefig(self.args.out / "best.png", dpi=120)
        plt.close(figure)

    @staticmethod
    def mark_unsettled(axis, taus, phis, settled, colour):
        """Draw the points of runs that had not settled open (white inside)."""
        open_points = [(tau, phi) for tau, phi, ok in zip(taus, phis, settled) if not ok]
        if open_points:
            axis.plot(*zip(*open_points), "o", color=colour, mfc="white", zorder=3)

    def plot_trials(self):
        """trials.png: the objective of every finished trial against each numeric variable
        (open circles: pruned, their objective so far)."""
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        states = self.optuna.trial.TrialState
        numeric = [p for p in self.space if p.choices is None]
        if not numeric:
            return
        finished = self.finished_objectives()
        figure, axes = plt.subplots(1, len(numeric), figsize=(4 * len(numeric), 3.5),
                                    squeeze=False)
        for axis, parameter in zip(axes[0], numeric):
            for state, fill in ((states.COMPLETE, "full"), (states.PRUNED, "none")):
                points = [(rounded(t.params[parameter.name], parameter.low, parameter.high),
                           objective) for t, objective in finished
                          if t.state == state and parameter.name in t.params]
                if points:
                    axis.plot(*zip(*points), "o", color="C0", fillstyle=fill,
                              label=state.name.lower())
            axis.set_xscale("log" if parameter.log else "linear")
            axis.set_yscale("log")
            axis.set_xlabel(parameter.name)
            axis.set_ylabel("objective (max |value - target| / tol)")
            if axis.get_legend_handles_labels()[0]:     # no finished trial used it: no legend
                axis.legend(fontsize="x-small")
        figure.tight_layout()
        figure.savefig(self.args.out / "trials.png", dpi=110)
        plt.close(figure)

    def report(self):
        best = self.write_best()
        confirmed = self.confirm(best[:self.args.confirm]) if self.args.confirm and best else []
        importances = self.write_importances()
        if best:
            self.plot(best[:max(self.args.confirm, 3)], confirmed)
        self.plot_trials()
        counts = {}
        for trial in self.study.trials:
            if not trial.user_attrs.get("killed"):
                counts[trial.state.name] = counts.get(trial.state.name, 0) + 1
        print("calibrate: " + ", ".join(f"{n} {s.lower()}" for s, n in sorted(counts.items()))
              + f" trials in {self.args.out}", flush=True)
        if best:
            print(f"calibrate: best trial {self.number(best[0])}, objective {best[0].value:.3f}: "
                  + ", ".join(f"{k} {v}" for k, v in self.point(best[0]).items()), flush=True)
        if confirmed:
            print(f"calibrate: confirmed with {1 + len(self.args.confirm_seeds)} seeds: best "
                  f"trial {confirmed[0]['number']}, objective {confirmed[0]['objective']:.3f}",
                  flush=True)
        if importances:
            print("calibrate: importances " + ", ".join(f"{k} {v:.2f}"
                                                        for k, v in importances.items()),
                  flush=True)


def pid_alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return pid > 0


# ------------------------------------------------------------------ command

def write_slurm_script(args, argv):
    """A job array of --jobs workers on one journal study."""
    kept = sweep.without_slurm_options(argv)
    task = [sys.executable, str(pathlib.Path(__file__).resolve()), *kept, "--jobs", "1"]
    lines = ["#!/bin/bash", "#SBATCH --job-name=gc-calibrate", f"#SBATCH --array=0-{args.jobs - 1}",
             f"#SBATCH --ntasks={args.np}", f"#SBATCH --output={args.out}/slurm-%A_%a.out",
             *(f"#SBATCH --{option}" for option in args.sbatch),
             f"# {args.jobs} workers of one study (journal storage), written by tools/calibrate.py",
             "set -euo pipefail", f"cd {shlex.quote(os.getcwd())}",
             " ".join(map(shlex.quote, task)) + ' --worker "$SLURM_ARRAY_TASK_ID"']
    args.slurm.write_text("\n".join(lines) + "\n")
    args.slurm.chmod(0o755)


def parse_pruner(text):
    words = text.split()
    if words == ["median"] or words == ["none"]:
        return words[0], None
    if len(words) == 2 and words[0] == "threshold":
        try:
            return "threshold", float(words[1])
        except ValueError:
            pass
    raise argparse.ArgumentTypeError(f"--pruner takes median, none or 'threshold X', got {text!r}")


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--targets", type=pathlib.Path, required=True)
    parser.add_argument("--space", type=pathlib.Path, required=True)
    parser.add_argument("--trials", type=int, required=True,
                        help="finished trials DIR holds when the tool stops")
    parser.add_argument("--out", type=pathlib.Path, required=True, help="the study's folder")
    parser.add_argument("--n", type=int, default=1000, help="grains per run")
    parser.add_argument("--hold", type=float, default=None, help="hold after the ramp (default: "
                        "the parameter set's gc_hold)")
    parser.add_argument("--seeds", type=int, nargs="+", default=[2231],
                        help="seeds of every trial's runs (the objective takes their mean)")
    parser.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="a fixed in.settle variable for every run; repeatable")
    parser.add_argument("--restart-every", type=int, default=0, metavar="STEPS",
                        help="restart files every STEPS steps: a killed run continues from them")
    parser.add_argument("--pruner", type=parse_pruner, default=("median", None),
                        help="median (default: a trial worse than the median of the others at "
                        "the same target stops), 'threshold X' (stops above X), none")
    parser.add_argument("--startup", type=int, default=8,
                        help="trials drawn at random before TPE, and before the median prunes")
    parser.add_argument("--sampler-seed", type=int, default=1)
    parser.add_argument("--worker", type=int, default=0, metavar="K",
                        help="this worker's number among several on one study: its sampler's "
                        "seed is --sampler-seed + K + 1000 x the trials the study holds when it "
                        "starts, + a number of the study's settings (the Slurm array passes its "
                        "task id)")
    parser.add_argument("--enqueue", action="append", default=[], metavar="NAME=VALUE,...",
                        help="a trial with these values first (the others drawn), unless the "
                        "study holds one already; repeatable; with --trials 0 it only enqueues")
    parser.add_argument("--best", type=int, default=10, help="rows of best.tsv")
    parser.add_argument("--confirm", type=int, default=0, metavar="K",
                        help="re-run the K best trials with --confirm-seeds")
    parser.add_argument("--confirm-seeds", type=int, nargs="+", default=None,
                        help="seeds added by --confirm (default: the next two after --seeds)")
    parser.add_argument("--storage", choices=("sqlite", "journal"), default="sqlite",
                        help="sqlite: DIR/study.db; journal: DIR/study.journal (workers on "
                        "several machines of a shared filesystem)")
    parser.add_argument("--fail-running", action="store_true",
                        help="retry every trial the study holds as running (when no worker runs)")
    sweep.add_run_options(parser, every=60.0)
    parser.set_defaults(jobs=1)
    parser.add_argument("--slurm", type=pathlib.Path, metavar="FILE",
                        help="write a Slurm job array of --jobs workers and stop (journal storage)")
    parser.add_argument("--sbatch", action="append", default=[], metavar="KEY=VALUE")
    args = parser.parse_args(argv)
    if args.trials < 0 or args.jobs < 1 or args.np < 1 or args.n < 2 or args.confirm < 0:
        parser.error("--trials, --jobs, --np, --n and --confirm must be positive")
    if args.hold is not None and args.hold < 0:
        parser.error("--hold must not be negative")
    if args.slurm and args.storage != "journal":
        parser.error("--slurm needs --storage journal (workers on several nodes share it)")
    names = [name for name, _ in args.var]
    unknown = sorted(set(names) - known_variables())
    if unknown:
        parser.error(f"--var {unknown[0]}: not a variable of in.settle or potentials/*.mod")
    if args.confirm_seeds is None:
        args.confirm_seeds = [max(args.seeds) + 1, max(args.seeds) + 2]
    args.out = args.out.resolve()
    if os.sep in str(args.lmp):
        args.lmp = args.lmp.resolve()
    return args


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    try:
        targets = read_targets(args.targets)
        space = read_space(args.space)
        clash = sorted({p.variable for p in space} & {name for name, _ in args.var})
        if clash:
            raise InputError(f"{clash[0]} is both searched ({args.space}) and fixed (--var)")
        unused = [p.name for p in space if p.model is not None
                  and p.model not in {t.model for t in targets}]
        if unused:
            raise InputError(f"{args.space}: {unused[0]} is for a model that no target of "
                             f"{args.targets} runs")
        if args.slurm:
            args.out.mkdir(parents=True, exist_ok=True)
            write_slurm_script(args, argv)
            print(f"calibrate: wrote {args.slurm}, {args.jobs} workers: sbatch {args.slurm}")
            return 0
        study = Study(args, targets, space)
        study.enqueue(args.enqueue)
        study.optimize()
        with StudyLock(args.out):
            study.write_trials()
        if study.errors:
            sys.stderr.write(f"calibrate: stopped by an error of the tool: {study.errors[0]!r} "
                             "(its trial is asked again by the next call)\n")
            return 1
        study.report()
    except InputError as error:
        sys.stderr.write(f"calibrate: {error}\n")
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
