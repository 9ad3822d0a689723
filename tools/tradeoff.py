#!/usr/bin/python3
"""How far each parameter set is from the paper, for model 4 and for model 3.

    tools/tradeoff.py TABLE [TABLE ...] [--default SET] --out DIR

reads tables of tools/kinetics.py (seed means per model, tau_ramp and grid
point, with whether the entry settled; a set is one grid point) and records
of tools/calibrate.py (DIR/trials.tsv; a set is one trial, named by the
study's folder and the trial's number, e.g. 'all_models 16', at the ramps
that both models' targets have).  For each set with both models at the
same tau_ramp values:

- model 4 error: the largest |phi_settled - paper's law| over tau_ramp
  (Nan & Hoy's fit: 0.435, 0.434, 0.424 at tau_ramp 1e2, 1e3, 1e4), the
  order of weight (a) of the calibration;
- model 3 error: the larger of the largest |phi_settled - MODEL3_TARGET| and
  the change of phi_settled from the shortest to the longest ramp over
  MODEL3_CHANGE (allowed: 0.015), scaled to the same 0.02 tolerance: (b).

Prints one line per set (sorted by the model-4 error) and writes
DIR/tradeoff.png: left, model-3 error against model-4 error, one point per
set, with the tolerances of the calibration; right, the change of each
model from the shortest to the longest ramp, against the paper's (model 4
falls by its law, model 3 within MODEL3_CHANGE).  A set with an entry that
did not settle is drawn open and marked in the list (its numbers do not
count).  --default SET names the package's default set: it is drawn as a
star and marked "default set" in the list.  Labels leave out
gc_fncrit=elastic, the convention of the kinetics study; other conventions
are named.
"""

import argparse
import math
import pathlib
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import calibrate  # noqa: E402
import gc_analysis  # noqa: E402
import sweep  # noqa: E402

TOLERANCE = 0.02                 # of phi_settled, models 3 and 4
MODEL3_TARGET = 0.52             # the paper's model 3, about
MODEL3_CHANGE = 0.015            # allowed change of model 3 from 1e2 to 1e4


def read_sets(path):
    """{set: {model: {tau_ramp: (phi, settled)}}} from a table of tools/kinetics.py or a
    trials.tsv of tools/calibrate.py."""
    rows = sweep.read_rows(path)
    if rows and "number" in rows[0] and "state" in rows[0]:
        return read_trials(path.resolve().parent.name, rows)
    sets = {}
    for entry in rows:
        models = sets.setdefault(str(entry["grid"]), {})
        models.setdefault(int(entry["model"]), {})[entry["tau_ramp"]] = (
            entry["phi"], entry["settled"] == "yes")
    return sets


TRIAL_COLUMN = re.compile(r"^phi_m(\d)_tau(\S+)$")      # calibrate.py's target keys


def read_trials(study, rows):
    """The sets of a calibration record: each trial's phi per model and tau_ramp, with its
    settled column ('no' alone: none of the trial's targets counts as settled)."""
    sets = {}
    for row in rows:
        unsettled = calibrate.unsettled_keys(str(row["settled"]))
        models = {}
        for column, phi in row.items():
            found = TRIAL_COLUMN.match(column)
            if not found or isinstance(phi, str) or math.isnan(phi):
                continue
            ok = unsettled is not None and column[len("phi_"):] not in unsettled
            models.setdefault(int(found[1]), {})[float(found[2])] = (phi, ok)
        common = set(models.get(3, {})) & set(models.get(4, {}))
        sets[f"{study} {row['number']:g}"] = {m: {tau: models[m][tau] for tau in common}
                                              for m in (3, 4) if m in models}
    return sets


def errors(models):
    """(model-4 error, model-3 error, settled, the mean curves) of a set with both models at
    the same tau_ramp values, else None."""
    if 3 not in models or 4 not in models or set(models[3]) != set(models[4]) \
            or len(models[4]) < 2:
        return None
    means = {m: {tau: phi for tau, (phi, _) in curve.items()} for m, curve in models.items()}
    settled = all(ok for m in (3, 4) for _, ok in models[m].values())
    taus = sorted(means[4])
    error4 = max(abs(means[4][tau] - gc_analysis.paper_model4_law(tau)) for tau in taus)
    level3 = max(abs(means[3][tau] - MODEL3_TARGET) for tau in taus)
    change3 = abs(means[3][taus[-1]] - means[3][taus[0]]) / MODEL3_CHANGE * TOLERANCE
    return error4, max(level3, change3), settled, means


def fall(curve):
    """phi after the shortest ramp minus phi after the longest."""
    taus = sorted(curve)
    return curve[taus[0]] - curve[taus[-1]]


def label(grid):
    return ",".join(part for part in grid.split(",") if part != "gc_fncrit=elastic") or grid


def plot(results, path, default=None):
    figure, (axis, falls) = plt.subplots(1, 2, figsize=(13, 5))
    for grid, (error4, error3, settled, means) in results:
        marker, size = ("*", 11) if grid == default else ("o", 5)
        text = label(grid) + (" (default set)" if grid == default else "")
        for where, point in ((axis, (error4, error3)), (falls, (fall(means[4]), fall(means[3])))):
            where.plot(*point, marker, ms=size, mfc=None if settled else "white")
            where.annotate(text, point, fontsize="xx-small", xytext=(3, 3),
                           textcoords="offset points")
    taus = sorted({tau for _, (*_, means) in results for tau in means[4]})
    falls.axhspan(-MODEL3_CHANGE, MODEL3_CHANGE, color="green", alpha=0.1,
                  label=f"model 3 within {MODEL3_CHANGE}")
    falls.plot(gc_analysis.paper_model4_law(taus[0]) - gc_analysis.paper_model4_law(taus[-1]), 0,
               "D", color="green", label=f"the paper, tau_ramp {taus[0]:g} - {taus[-1]:g}")
    falls.axvline(0, color="grey", lw=0.5)
    falls.set_xlabel("model 4: phi_settled at the shortest ramp - at the longest")
    falls.set_ylabel("model 3: the same")
    falls.legend(fontsize="x-small", loc="upper left")
    axis.axhline(TOLERANCE, color="green", ls=":", lw=1)
    axis.axvline(TOLERANCE, color="green", ls=":", lw=1, label=f"tolerance {TOLERANCE}")
    axis.set_xlabel("model 4: largest |phi_settled - paper's law| over tau_ramp")
    axis.set_ylabel(f"model 3: level (|phi - {MODEL3_TARGET}|) or change, scaled")
    axis.set_xlim(left=0)
    axis.set_ylim(bottom=0)
    axis.legend(fontsize="x-small", loc="upper left")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("tables", type=pathlib.Path, nargs="+",
                        help="table.tsv of tools/kinetics.py or trials.tsv of tools/calibrate.py")
    parser.add_argument("--default", metavar="SET",
                        help="the package's default set: its grid column, or 'STUDY N'")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."))
    args = parser.parse_args(argv)
    results = []
    for table in args.tables:
        for grid, models in read_sets(table).items():
            found = errors(models)
            if found is not None:
                results.append((grid, found))
    if not results:
        raise SystemExit("tradeoff: no set has both models at the same tau_ramp values")
    if args.default is not None and args.default not in dict(results):
        raise SystemExit(f"tradeoff: --default {args.default}: no such set with both models "
                         "in the table")
    results.sort(key=lambda item: item[1][0])
    for grid, (error4, error3, settled, means) in results:
        curves = "; ".join(f"model {m}: " + " / ".join(f"{means[m][t]:.3f}" for t in sorted(means[m]))
                           for m in (4, 3))
        print(f"{label(grid)}: model 4 error {error4:.3f}, model 3 error {error3:.3f} ({curves})"
              + ("" if settled else "; not all settled")
              + ("; default set" if grid == args.default else ""))
    args.out.mkdir(parents=True, exist_ok=True)
    plot(results, args.out / "tradeoff.png", args.default)
    return 0


if __name__ == "__main__":
    sys.exit(main())
