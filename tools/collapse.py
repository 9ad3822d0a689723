#!/usr/bin/python3
"""Does phi_settled fall onto one curve of tau_ramp * K^beta, for a knob K?

    tools/collapse.py --knob gc_Fc [--knob gc_D ...] --model 4 \\
        doc/results/kinetics/fc_results.tsv \\
        doc/results/kinetics/pdamp_results.tsv:pdamp=20,gc_Fc=0.05 \\
        --predict doc/results/kinetics/predict_results.tsv --out DIR

Each TABLE is a results.tsv of tools/sweep.py; the NAME=VALUE filters after
the colon keep the rows that have them.  A NAME the table has no column for
gives all its rows that value: a sweep's --var settings are not in its table.

The runs of the model are averaged over seeds (mean +- standard error) per
knob value and tau_ramp.  For each beta of a grid, x = log10(tau_ramp) +
beta log10(K), and a quadratic in x is fitted to the means; the rms of the
residuals measures the collapse.  Printed: the best beta, the range of beta
whose rms^2 stays within se^2 of the best (se: the mean standard error of
the means, the seed scatter), the rms at beta = 0 (no collapse), and for the
--predict tables (runs not in the fit) each mean against the curve.  With
several knobs x = log10(tau_ramp) + sum of beta_k log10(K_k), the betas
scanned together (each range: over the other betas).
DIR/collapse.png shows the means against x at the best beta, and the rms
against (the first) beta.
"""

import argparse
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import gc_analysis  # noqa: E402
import sweep  # noqa: E402

BETAS = np.round(np.arange(-1.0, 4.0001, 0.02), 2)
BETAS_JOINT = np.round(np.arange(-1.0, 4.0001, 0.05), 2)    # per knob, with several knobs
DEGREE = 2


def parse_table(spec):
    """TABLE[:NAME=VALUE,...] -> (path, {name: value})."""
    path, _, filters = spec.partition(":")
    wanted = {}
    for item in filter(None, filters.split(",")):
        name, sep, value = item.partition("=")
        if not sep:
            raise SystemExit(f"collapse: filter {item!r} of {spec} is not NAME=VALUE")
        wanted[name] = value
    return pathlib.Path(path), wanted


def same(a, b):
    try:
        return math.isclose(float(a), float(b), rel_tol=1e-9)
    except ValueError:
        return a == b


def read_means(specs, knobs, model):
    """Seed means {(K_1, ..., tau_ramp): (mean, se, seeds)} of the model's rows that pass the
    filters."""
    runs = {}
    for spec in specs:
        path, wanted = parse_table(spec)
        try:
            rows = sweep.read_results(path)
        except sweep.DuplicateRun as error:
            raise SystemExit(f"collapse: {error}") from None
        for row in rows:
            values = {**{k: v for k, v in wanted.items() if k not in row}, **row}
            if int(values["model"]) != model:
                continue
            if not all(same(values[k], v) for k, v in wanted.items()):
                continue
            for knob in knobs:
                if knob not in values:
                    raise SystemExit(f"collapse: {path} has no {knob}: give it as "
                                     f"{path}:{knob}=VALUE")
            key = tuple(float(values[knob]) for knob in knobs) + (float(values["tau_ramp"]),)
            runs.setdefault(key, []).append(float(values["phi_settled"]))
    means = {}
    for key, phis in sorted(runs.items()):
        mean, se = gc_analysis.mean_and_error(phis)
        means[key] = (mean, se, len(phis))
    return means


def abscissa(keys, betas):
    return np.array([math.log10(key[-1]) + sum(b * math.log10(k) for b, k in zip(betas, key))
                     for key in keys])


def fit(means, betas):
    """(rms residual, coefficients) of the quadratic in x through the means."""
    keys = list(means)
    x = abscissa(keys, betas)
    y = np.array([means[k][0] for k in keys])
    coefficients = np.polyfit(x, y, DEGREE)
    return float(np.sqrt(np.mean((np.polyval(coefficients, x) - y) ** 2))), coefficients


def collapse(means):
    """Best betas, their ranges, the rms against the first beta, the fitted curve and the
    seed scatter."""
    if len(means) <= DEGREE + 1:
        raise SystemExit(f"collapse: {len(means)} means are too few for a curve of degree {DEGREE}")
    nknobs = len(next(iter(means))) - 1
    for k in range(nknobs):
        if len({key[k] for key in means}) < 2:
            raise SystemExit(f"collapse: the tables have one value of knob {k + 1} only")
    grid = BETAS if nknobs == 1 else BETAS_JOINT
    points = np.array(np.meshgrid(*[grid] * nknobs, indexing="ij")).reshape(nknobs, -1).T
    fits = [fit(means, betas) for betas in points]
    rms = np.array([residual for residual, _ in fits])
    best = int(np.argmin(rms))
    errors = [se for _, se, seeds in means.values() if seeds > 1]
    scatter = float(np.mean(errors)) if errors else 0.0
    inside = points[rms ** 2 <= rms[best] ** 2 + scatter ** 2]
    first = {beta: float(rms[points[:, 0] == beta].min()) for beta in grid}
    return {"betas": [float(b) for b in points[best]], "low": [float(v) for v in inside.min(0)],
            "high": [float(v) for v in inside.max(0)], "rms": float(rms[best]),
            "rms0": float(rms[np.all(points == 0.0, axis=1)][0]), "scatter": scatter,
            "curve": fits[best][1], "grid": grid,
            "rms_of_beta": np.array([first[b] for b in grid])}


def describe(knobs, values):
    return ", ".join(f"{knob} = {value:g}" for knob, value in zip(knobs, values))


def plot(means, result, knobs, predicted, path):
    figure, (left, right) = plt.subplots(1, 2, figsize=(10, 3.8))
    betas = result["betas"]
    for values in sorted({key[:-1] for key in means}):
        keys = [key for key in means if key[:-1] == values]
        left.errorbar(abscissa(keys, betas), [means[k][0] for k in keys],
                      [means[k][1] for k in keys], marker="o", ms=4, capsize=2, ls="",
                      label=describe(knobs, values))
    for values in sorted({key[:-1] for key in predicted}):
        keys = [key for key in predicted if key[:-1] == values]
        left.errorbar(abscissa(keys, betas), [predicted[k][0] for k in keys],
                      [predicted[k][1] for k in keys], marker="s", ms=6, mfc="white", capsize=2,
                      ls="", label=describe(knobs, values) + ", predicted")
    everything = list(means) + list(predicted)
    x = abscissa(everything, betas)
    grid = np.linspace(x.min(), x.max(), 100)
    left.plot(grid, np.polyval(result["curve"], grid), "k-", lw=1, label="quadratic fit")
    left.set_xlabel("log10(tau_ramp " + " ".join(f"{k}^{b:g}" for k, b in zip(knobs, betas)) + ")")
    left.set_ylabel("phi_settled")
    left.legend(fontsize="x-small")
    right.plot(result["grid"], result["rms_of_beta"], "k-")
    right.axhline(result["scatter"], color="grey", ls=":", label="seed scatter (mean s.e.)")
    right.axvspan(result["low"][0], result["high"][0], color="C0", alpha=0.2,
                  label="range of beta")
    right.set_xlabel(f"beta of {knobs[0]}")
    right.set_ylabel("rms residual of phi_settled")
    right.set_yscale("log")
    right.legend(fontsize="x-small")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("tables", nargs="+", help="TABLE[:NAME=VALUE,...] of the fit")
    parser.add_argument("--knob", required=True, action="append",
                        help="a column K, e.g. gc_Fc (repeatable)")
    parser.add_argument("--model", type=int, default=4)
    parser.add_argument("--predict", nargs="*", default=[], help="tables compared, not fitted")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."))
    args = parser.parse_args(argv)
    means = read_means(args.tables, args.knob, args.model)
    result = collapse(means)
    predicted = read_means(args.predict, args.knob, args.model) if args.predict else {}
    exponents = ", ".join(f"beta({knob}) = {b:g} (range {lo:g} .. {hi:g})" for knob, b, lo, hi
                          in zip(args.knob, result["betas"], result["low"], result["high"]))
    print(f"collapse of model {args.model} on tau_ramp " + " ".join(f"{k}^beta" for k in args.knob)
          + f": {len(means)} means, {exponents}, rms {result['rms']:.4f} against "
          f"{result['rms0']:.4f} at beta 0; seed scatter {result['scatter']:.4f}")
    for key, (mean, se, seeds) in predicted.items():
        curve = float(np.polyval(result["curve"], abscissa([key], result["betas"])[0]))
        print(f"  predicted {describe(args.knob, key[:-1])}, tau_ramp {key[-1]:g}: measured "
              f"{mean:.4f} +- {se:.4f} ({seeds} seeds), curve {curve:.4f}, "
              f"difference {mean - curve:+.4f}")
    args.out.mkdir(parents=True, exist_ok=True)
    plot(means, result, args.knob, predicted, args.out / "collapse.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
