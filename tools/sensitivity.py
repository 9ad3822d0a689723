#!/usr/bin/python3
"""Sensitivity of phi_settled to the parameters the paper does not state.

One knob at a time is moved away from the base set (the parameter sets in
potentials/ and the defaults of examples/settling/in.settle, with any --var
overrides) while everything else stays at its base value.  Every knob value
is a tools/sweep.py grid point of its own, in OUT/<knob>/, and the base runs
are in OUT/base/; a finished run is never run again, so the study resumes.

  tools/sensitivity.py run --out build/sensitivity --tau 100 --seeds 1 2 --n 1000
  tools/sensitivity.py report build/sensitivity   # table.tsv, table.rst, sensitivity.png

'report' writes, per knob, value and model: the mean phi_settled over seeds,
its standard error, the change against the base runs of the same seeds (mean
and standard error of the paired differences), and the mean time at which
phi first reached 0.3 (how fast the dilute start was compressed).
"""

import argparse
import math
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import gc_analysis  # noqa: E402
import sweep  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent

# knob: (what it is, the models it acts in, values as factors of the base value
# or, for a word-valued knob, the alternatives)
KNOBS = {
    "gc_damp": ("normal damping eta_n0", (1, 2, 3, 4), (0.2, 5.0)),
    "gc_kt": ("sliding stiffness k_t (k_t/k_n)", (2, 4), (0.3, 3.0)),
    "gc_xgt": ("tangential / normal damping x_gt", (2, 4), (0.2, 2.0)),
    "gc_kr": ("rolling stiffness k_r", (2, 4), (0.3, 3.0)),
    "gc_gr": ("rolling damping g_r", (2, 4), (0.1, 10.0)),
    "gc_twisting": ("twisting model", (2, 4), ("sds 0.3 0.01 0.15",)),
    "gc_fncrit": ("critical force convention F_n0", (4,), ("shifted", "net")),
    "gc_Fc": ("pull-off force F_c", (3, 4), (0.3, 3.0)),
    "gc_D": ("cohesion range D", (3, 4), (0.3, 3.0)),
    "pdamp": ("barostat damping time", (1, 2, 3, 4), (0.3, 3.0, 10.0)),
    "ptemp": ("barostat kinetic temperature", (1, 2, 3, 4), (0.1, 10.0)),
    "ke_stop": ("push-off end: kinetic energy per grain", (2, 3, 4), (0.01, 100.0)),
    "hold": ("hold after the ramp", (1, 2, 3, 4), (0.3, 3.0)),
    "phi_init": ("initial packing fraction", (2, 3, 4), (0.4, 3.0)),
}
COMPRESSED = 0.3     # phi whose arrival time measures how fast the gas was compressed
VARIABLE = re.compile(r"^variable\s+(\S+)\s+index\s+(\S+)")


# in.settle variables whose negative default means the parameter set's value
FROM_PARAMETER_SET = {"hold": "gc_hold", "pdamp": "gc_pdamp"}


def base_values(model, overrides):
    """The index variables of in.settle and the model's parameter set, with overrides.

    References (${gc_kt}) and immediate expressions ($(5.0*v_gc_kscale^(2.0/3.0)))
    are evaluated as LAMMPS would, so the base follows gc_kscale.
    """
    values = {}
    for path in (ROOT / "examples/settling/in.settle",
                 ROOT / f"potentials/nan_hoy_model{model}.mod"):
        for line in path.read_text().splitlines():
            match = VARIABLE.match(line)
            if match and match.group(1) not in values:
                values[match.group(1)] = match.group(2)
    values.update(overrides)

    def value(name):
        text = values[name]
        reference = re.fullmatch(r"\$\{(\w+)\}", text)
        if reference:
            return value(reference.group(1))
        expression = re.fullmatch(r"\$\(([^:]*)(:%[^)]*)?\)", text)
        if expression:
            python = re.sub(r"v_(\w+)", lambda m: f"({float(value(m.group(1)))!r})",
                            expression.group(1)).replace("^", "**")
            return f"{eval(python, {'__builtins__': {}}):.15g}"  # numbers and operators only
        return text

    resolved = {name: value(name) for name in values}
    for name, chosen in FROM_PARAMETER_SET.items():
        if float(resolved[name]) < 0:
            resolved[name] = resolved[chosen]
    return resolved


def knob_values(knob, base):
    """The values a knob takes besides its base value, as in.settle strings."""
    _, _, choices = KNOBS[knob]
    if isinstance(choices[0], str):
        return [choice for choice in choices if choice != base]
    return [f"{float(base) * factor:.6g}" for factor in choices]


def sweep_argv(args, out, models, extra, varied=None):
    argv = ["--models", *map(str, models), "--tau", *map(str, args.tau),
            "--seeds", *map(str, args.seeds), "--n", str(args.n), "--hold", str(args.hold),
            "--out", str(out), *sweep.run_options_argv(args)]
    if args.dt is not None:
        argv += ["--dt", str(args.dt)]
    for name, value in args.var:
        if name != varied:     # a base override of the knob itself gives way to its values
            argv += ["--var", name, value]
    return argv + extra


def run(args):
    overrides = dict(args.var)
    status = sweep.main(sweep_argv(args, args.out / "base", args.models, []))
    for knob in args.knobs:
        models = [m for m in args.models if m in KNOBS[knob][1]]
        if not models:
            continue
        # a knob's base value is the same in every model it acts in
        base = base_values(models[0], {"hold": f"{args.hold:g}", **overrides})
        values = knob_values(knob, base[knob])
        argv = sweep_argv(args, args.out / knob, models, ["--grid", knob, *values], knob)
        status |= sweep.main(argv)
    return status


def select(rows, model, tau):
    """The rows of one model and ramp time."""
    return [r for r in rows if r["model"] == model and r["tau_ramp"] == tau]


def paired_change(rows, base_rows):
    """Mean and standard error of phi - phi_base over the seeds both have."""
    base = {(r["tau_ramp"], r["seed"]): r["phi_settled"] for r in base_rows}
    deltas = [r["phi_settled"] - base[(r["tau_ramp"], r["seed"])] for r in rows
              if (r["tau_ramp"], r["seed"]) in base]
    return gc_analysis.mean_and_error(deltas)


def with_compression_time(rows, folder):
    """Add 't_compress' to each row of the sweep into folder: when phi first reached
    COMPRESSED (nan if never)."""
    for row in rows:
        table = gc_analysis.read_table(sweep.row_folder(folder, row) / "settle.dat")
        row["t_compress"] = table.time_to(COMPRESSED)
    return rows


def collect(folder):
    """{knob: {value: rows}} and the base rows, from a study folder."""
    results = {}
    base = with_compression_time(sweep.read_results(folder / "base/results.tsv"),
                                 folder / "base")
    for knob in KNOBS:
        path = folder / knob / "results.tsv"
        if not path.exists():
            continue
        for row in sweep.read_results(path):
            results.setdefault(knob, {}).setdefault(sweep.canonical(row[knob]), []).extend(
                with_compression_time([row], folder / knob))
    for knob, by_value in results.items():     # values in ascending order
        results[knob] = dict(sorted(by_value.items(), key=lambda item: sort_key(item[0])))
    return results, base


def sort_key(value):
    try:
        return (0, float(value), "")
    except ValueError:
        return (1, 0.0, value)


def report(args):
    results, base = collect(args.folder)
    lines = ["# knob\tvalue\tmodel\ttau_ramp\tseeds\tphi_settled\tse\tdelta_vs_base\tse_delta"
             f"\tt_phi{COMPRESSED:g}"]
    taus = sorted({r["tau_ramp"] for r in base})
    for model in sorted({int(r["model"]) for r in base}):
        for tau in taus:
            rows = select(base, model, tau)
            mean, error = gc_analysis.mean_and_error([r["phi_settled"] for r in rows])
            arrival, _ = gc_analysis.mean_and_error([r["t_compress"] for r in rows])
            lines.append(f"base\t-\t{model}\t{tau:g}\t{len(rows)}\t{mean:.4f}\t{error:.4f}"
                         f"\t0\t0\t{arrival:.1f}")
    for knob, by_value in results.items():
        for value, rows in by_value.items():
            for model in sorted({int(r["model"]) for r in rows}):
                for tau in taus:
                    mine, theirs = select(rows, model, tau), select(base, model, tau)
                    if not mine:
                        continue
                    mean, error = gc_analysis.mean_and_error([r["phi_settled"] for r in mine])
                    delta, delta_error = paired_change(mine, theirs)
                    arrival, _ = gc_analysis.mean_and_error([r["t_compress"] for r in mine])
                    lines.append(f"{knob}\t{value}\t{model}\t{tau:g}\t{len(mine)}\t{mean:.4f}"
                                 f"\t{error:.4f}\t{delta:+.4f}\t{delta_error:.4f}"
                                 f"\t{arrival:.1f}")
    (args.folder / "table.tsv").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    if taus:
        (args.folder / "table.rst").write_text(rst_table(results, base, taus[0]))
    plot(args.folder / "sensitivity.png", results, base, taus[0] if taus else None)
    return 0


def rst_table(results, base, tau):
    """The changes at one tau_ramp as a reStructuredText table, a row per knob value."""
    models = sorted({int(r["model"]) for r in base})
    header = ["parameter", "value"] + [f"model {m}" for m in models]
    rows = []
    for knob, by_value in results.items():
        for value, runs in by_value.items():
            cells = [KNOBS[knob][0], value]
            for model in models:
                mine, theirs = select(runs, model, tau), select(base, model, tau)
                delta, error = paired_change(mine, theirs) if mine else (math.nan, math.nan)
                cells.append("-" if math.isnan(delta) else f"{delta:+.4f} +- {error:.4f}")
            rows.append(cells)
    widths = [max(len(row[k]) for row in [header] + rows) for k in range(len(header))]
    rule = " ".join("=" * w for w in widths)
    lines = [rule, " ".join(h.ljust(w) for h, w in zip(header, widths)), rule]
    lines += [" ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip() for row in rows]
    return "\n".join(lines + [rule]) + "\n"


def plot(path, results, base, tau):
    """One panel per model: phi_settled change of each knob value against base."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    models = sorted({int(r["model"]) for r in base})
    if not models:
        return
    fig, axes = plt.subplots(1, len(models), figsize=(4.2 * len(models), 5.5), sharey=True,
                             squeeze=False)
    labels = [(knob, value) for knob, by_value in results.items() for value in by_value]
    for axis, model in zip(axes[0], models):
        theirs = select(base, model, tau)
        for position, (knob, value) in enumerate(labels):
            mine = select(results[knob][value], model, tau)
            if mine:
                delta, error = paired_change(mine, theirs)
                axis.errorbar([delta], [position], xerr=[0 if math.isnan(error) else error],
                              fmt="o", color="C0")
        axis.axvline(0.0, color="grey", lw=0.8)
        axis.set_title(f"model {model}, tau_ramp {tau:g}")
        axis.set_xlabel("phi_settled - base")
    axes[0][0].set_yticks(range(len(labels)))
    axes[0][0].set_yticklabels([f"{knob} {value}" for knob, value in labels], fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    verbs = parser.add_subparsers(dest="verb", required=True)
    study = verbs.add_parser("run", help="run (or resume) the study")
    study.add_argument("--out", type=pathlib.Path, default=ROOT / "build/sensitivity")
    study.add_argument("--models", type=int, nargs="+", default=[2, 3, 4], choices=[1, 2, 3, 4])
    study.add_argument("--knobs", nargs="+", default=list(KNOBS), choices=list(KNOBS))
    study.add_argument("--tau", type=float, nargs="+", default=[100.0])
    study.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    study.add_argument("--n", type=int, default=1000)
    study.add_argument("--hold", type=float, default=1000.0)
    study.add_argument("--dt", type=float, help="time step (default: the parameter set's)")
    study.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                       help="base-set override for every run (e.g. gc_damp 5); repeatable")
    sweep.add_run_options(study, every=120.0)
    table = verbs.add_parser("report", help="table and figure of a study folder")
    table.add_argument("folder", type=pathlib.Path)
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    try:
        return run(args) if args.verb == "run" else report(args)
    except sweep.DuplicateRun as error:
        raise SystemExit(f"sensitivity: {error}") from None


if __name__ == "__main__":
    sys.exit(main())
