#!/usr/bin/python3
"""How far each parameter set is from the paper, for model 4 and for model 3.

    tools/tradeoff.py doc/results/kinetics/table.tsv [--default GRID] --out DIR

reads the table of tools/kinetics.py (seed means per model, tau_ramp and
grid point, with whether the entry settled).  A set is one grid point; for
each set with both models at the same tau_ramp values:

- model 4 error: the largest |phi_settled - paper's law| over tau_ramp
  (Nan & Hoy's fit: 0.435, 0.434, 0.424 at tau_ramp 1e2, 1e3, 1e4), the
  order of weight (a) of the calibration;
- model 3 error: the larger of the largest |phi_settled - MODEL3_TARGET| and
  the change of phi_settled from the shortest to the longest ramp over
  MODEL3_CHANGE (allowed: 0.015), scaled to the same 0.02 tolerance: (b).

Prints one line per set (sorted by the model-4 error) and writes
DIR/tradeoff.png: model-3 error against model-4 error, one point per set,
with the tolerances of the calibration; a set with an entry that did not
settle is drawn open and marked in the list (its numbers do not count).
--default GRID names the grid point that is the package's default set: it
is drawn as a star and marked "default set" in the list.  Labels leave out
gc_fncrit=elastic, the convention of the kinetics study; other conventions
are named.
"""

import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import gc_analysis  # noqa: E402
import sweep  # noqa: E402

TOLERANCE = 0.02                 # of phi_settled, models 3 and 4
MODEL3_TARGET = 0.52             # the paper's model 3, about
MODEL3_CHANGE = 0.015            # allowed change of model 3 from 1e2 to 1e4


def read_sets(path):
    """{grid: {model: {tau_ramp: (phi, settled)}}} from a table of tools/kinetics.py."""
    sets = {}
    for entry in sweep.read_rows(path):
        models = sets.setdefault(str(entry["grid"]), {})
        models.setdefault(int(entry["model"]), {})[entry["tau_ramp"]] = (
            entry["phi"], entry["settled"] == "yes")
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


def label(grid):
    return ",".join(part for part in grid.split(",") if part != "gc_fncrit=elastic") or grid


def plot(results, path, default=None):
    figure, axis = plt.subplots(figsize=(7, 5))
    for grid, (error4, error3, settled, _) in results:
        marker, size = ("*", 11) if grid == default else ("o", 5)
        axis.plot(error4, error3, marker, ms=size, mfc=None if settled else "white")
        text = label(grid) + (" (default set)" if grid == default else "")
        axis.annotate(text, (error4, error3), fontsize="xx-small",
                      xytext=(3, 3), textcoords="offset points")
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
    parser.add_argument("table", type=pathlib.Path, help="table.tsv of tools/kinetics.py")
    parser.add_argument("--default", metavar="GRID",
                        help="the grid point of the package's default set (its grid column)")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."))
    args = parser.parse_args(argv)
    results = []
    for grid, models in read_sets(args.table).items():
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
