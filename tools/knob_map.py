#!/usr/bin/python3
"""What every knob does to model 4's kinetics: one table and one figure.

Each --entry names one setting and where its runs are:

  tools/knob_map.py --entry "T0|net, T0 1e-6|build/mech/t0:T0=1e-06,gc_fncrit=net" \\
                    --entry "shift A|A 0.01|build/mech/shift:gc_fncrit=shift_0.01" --out DIR

MECHANISM|SETTING|FOLDER[:NAME=VALUE,...][ + FOLDER...]: FOLDER is a sweep folder of
tools/sweep.py (results.tsv, and the runs' own folders when they are still
there) or a results.tsv copied from one; NAME=VALUE keep the rows whose grid
column NAME has that value (VALUE as the folder names spell it: spaces as _);
several sources joined by " + " make one setting (ramps from two sweeps).
For each entry and model the seed means at each tau_ramp give

- phi at 1e2 ... 1e5 (mean +- standard error, '(1)' after a single seed);
- the fall per decade: minus the least-squares slope of phi against
  log10(tau_ramp) over every run of the entry, with its standard error;
- the largest deviation from Nan and Hoy's law of model 4 (their fit, with
  tau_slow 2.2e4) over the ramps run;
- the creep in the hold: phi(tau_ramp + hold) - phi(tau_ramp + hold/10) of the
  shortest ramp, from each run's settle.dat (mean over seeds; '-' without
  run folders), the paper's "still increasing at t = 10 tau_ramp";
- f_v and the structural voids (N_structural) at each tau_ramp;
- settled: 'yes' when every run's pressure follows the target late in the
  hold and phi has stopped there (tools/kinetics.py's criterion), 'creeps'
  when the pressure follows but phi still rises in some run (the paper's
  creep), 'no' when the pressure of some run does not follow ('-' without
  run folders).

map.tsv, map.rst (model 4) and flat.rst (models 1 - 3: their level and
their change from the shortest to the longest ramp) and map.png (phi against
tau_ramp, one panel per mechanism, the paper's law dashed) go to --out.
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
import collapse  # noqa: E402
import gc_analysis  # noqa: E402
import kinetics  # noqa: E402
import sweep  # noqa: E402

TAUS = (1e2, 1e3, 1e4, 1e5)
CREEP_START = 0.1    # creep from tau_ramp + CREEP_START hold to the end of the hold


def parse_entry(spec):
    """'MECHANISM|SETTING|FOLDER[:filters][ + ...]' -> (mechanism, setting, [(folder, filters)])."""
    parts = spec.split("|")
    if len(parts) != 3 or not all(parts):
        raise SystemExit(f"knob_map: --entry {spec!r} is not MECHANISM|SETTING|FOLDER[:NAME=VALUE]")
    sources = [collapse.parse_table(source.strip()) for source in parts[2].split(" + ")]
    return parts[0], parts[1], sources


def rows_of(path, filters):
    """(folder or None, rows that pass the filters)."""
    table = path / "results.tsv" if path.is_dir() else path
    try:
        rows = sweep.read_results(table)
    except sweep.DuplicateRun as error:
        raise SystemExit(f"knob_map: {error}") from None
    kept = []
    for row in rows:
        for name, value in filters.items():
            if name not in row:
                raise SystemExit(f"knob_map: {table} has no column {name}")
        if all(sweep.canonical(row[name]).replace(" ", "_") == value
               or collapse.same(row[name], value) for name, value in filters.items()):
            kept.append(row)
    return (path if path.is_dir() else None), kept


def run_details(folder, row):
    """Creep over the hold and settledness of one run, None without its folder."""
    if folder is None:
        return None
    run = sweep.row_folder(folder, row)
    if not (run / "settle.dat").exists():
        return None
    table = gc_analysis.read_table(run / "settle.dat")
    time, phi = table["time"], table["phi"]
    tau, hold = table.tau_ramp, float(table.meta["hold"])
    start = np.interp(tau + CREEP_START * hold, time, phi)
    entry = kinetics.run_entry(folder, row)
    if entry["P_dev_late"] > kinetics.SETTLED_P:
        state = "no"
    else:
        state = "yes" if entry["phi_swing"] <= kinetics.SETTLED_PHI else "creeps"
    return {"creep": float(phi[-1] - start), "settled": state}


def summarise(mechanism, setting, runs_of):
    """One map row per model of the entry; runs_of: [(folder or None, row)]."""
    rows = [row for _, row in runs_of]
    folder_of = {id(row): folder for folder, row in runs_of}
    out = []
    for model in sorted({int(r["model"]) for r in rows}):
        runs = [r for r in rows if int(r["model"]) == model]
        taus = sorted({float(r["tau_ramp"]) for r in runs})
        entry = {"mechanism": mechanism, "setting": setting, "model": model, "taus": taus}
        for tau in taus:
            at = [r for r in runs if float(r["tau_ramp"]) == tau]
            mean, se = gc_analysis.mean_and_error(float(r["phi_settled"]) for r in at)
            entry[("phi", tau)] = (mean, se, len(at))
            entry[("voids", tau)] = float(np.mean([float(r["N_structural"]) for r in at]))
            entry[("f_v", tau)] = float(np.mean([float(r["f_v"]) for r in at]))
        x = np.array([math.log10(float(r["tau_ramp"])) for r in runs])
        y = np.array([float(r["phi_settled"]) for r in runs])
        entry["fall"], entry["fall_se"] = math.nan, math.nan
        if len(set(x)) >= 2:
            design = np.vstack([x, np.ones_like(x)]).T
            coef, residual, _, _ = np.linalg.lstsq(design, y, rcond=None)
            entry["fall"] = -float(coef[0])
            if len(x) > 2:
                sigma2 = float(np.sum((y - design @ coef) ** 2)) / (len(x) - 2)
                entry["fall_se"] = math.sqrt(sigma2 / float(np.sum((x - x.mean()) ** 2)))
        entry["paper_dev"] = max(abs(entry[("phi", t)][0] - float(gc_analysis.paper_model4_law(t)))
                                 for t in taus)
        shortest = [r for r in runs if float(r["tau_ramp"]) == taus[0]]
        details = [run_details(folder_of[id(r)], r) for r in shortest]
        every = [run_details(folder_of[id(r)], r) for r in runs]
        entry["creep"] = (float(np.mean([d["creep"] for d in details]))
                          if details and all(details) else math.nan)
        states = {d["settled"] for d in every} if all(every) else {"-"}
        entry["settled"] = next(s for s in ("-", "no", "creeps", "yes") if s in states)
        out.append(entry)
    return out


def phi_text(entry, tau):
    if ("phi", tau) not in entry:
        return ""
    mean, se, seeds = entry[("phi", tau)]
    return f"{mean:.3f} (1)" if seeds < 2 else f"{mean:.3f} +- {se:.3f}"


def number(value, digits):
    return "-" if math.isnan(value) else f"{value:+.{digits}f}"


def table_rst(header, lines):
    widths = [max(len(h), *(len(line[k]) for line in lines)) for k, h in enumerate(header)]
    rule = "  ".join("=" * w for w in widths)
    text = [rule, "  ".join(h.ljust(w) for h, w in zip(header, widths)).rstrip(), rule]
    text += ["  ".join(cell.ljust(w) for cell, w in zip(line, widths)).rstrip() for line in lines]
    return "\n".join(text + [rule]) + "\n"


def paper_line():
    law = [float(gc_analysis.paper_model4_law(t)) for t in TAUS]
    return ["paper", "Nan & Hoy, model 4"] + [f"{phi:.3f}" for phi in law] + \
        [f"{(law[0] - law[-1]) / (len(TAUS) - 1):+.3f}", "0", "> 0", "",
         "1 / 27 at 1e4 / 1e5 (N 1e5)", ""]


def write(entries, out):
    out.mkdir(parents=True, exist_ok=True)
    model4 = [e for e in entries if e["model"] == 4]
    header = ["mechanism", "setting", "phi 1e2", "phi 1e3", "phi 1e4", "phi 1e5",
              "fall/decade", "largest dev. from paper", "creep in hold", "f_v, slowest",
              "structural voids", "settled"]
    lines = [paper_line()]
    for e in model4:
        slowest = e["taus"][-1]
        fall = number(e["fall"], 3) + ("" if math.isnan(e["fall_se"]) else f" +- {e['fall_se']:.3f}")
        lines.append([e["mechanism"], e["setting"]] + [phi_text(e, t) for t in TAUS] +
                     [fall, f"{e['paper_dev']:.3f}", number(e["creep"], 4),
                      f"{e[('f_v', slowest)]:.4f}",
                      " / ".join(f"{e[('voids', t)]:g}" for t in e["taus"]), e["settled"]])
    (out / "map.rst").write_text(table_rst(header, lines))
    flat = [e for e in entries if e["model"] != 4]
    if flat:
        header = ["mechanism", "setting", "model", "phi, shortest ramp", "phi, longest ramp",
                  "change", "settled"]
        rows = []
        for e in flat:
            first, last = e[("phi", e["taus"][0])][0], e[("phi", e["taus"][-1])][0]
            rows.append([e["mechanism"], e["setting"], str(e["model"]), phi_text(e, e["taus"][0]),
                         phi_text(e, e["taus"][-1]), f"{last - first:+.3f}", e["settled"]])
        (out / "flat.rst").write_text(table_rst(header, rows))
    with open(out / "map.tsv", "w", encoding="utf-8") as handle:
        handle.write("mechanism\tsetting\tmodel\ttau_ramp\tphi\tphi_se\tseeds\tf_v\tN_structural"
                     "\tfall\tfall_se\tcreep\tsettled\n")
        for e in entries:
            for tau in e["taus"]:
                mean, se, seeds = e[("phi", tau)]
                handle.write(f"{e['mechanism']}\t{e['setting']}\t{e['model']}\t{tau:g}\t{mean:.5f}"
                             f"\t{se:.5f}\t{seeds}\t{e[('f_v', tau)]:.5f}\t{e[('voids', tau)]:g}"
                             f"\t{e['fall']:.5f}\t{e['fall_se']:.5f}\t{e['creep']:.5f}"
                             f"\t{e['settled']}\n")


def plot(entries, path):
    model4 = [e for e in entries if e["model"] == 4]
    mechanisms = list(dict.fromkeys(e["mechanism"] for e in model4))
    columns = min(3, len(mechanisms))
    rows = math.ceil(len(mechanisms) / columns)
    figure, axes = plt.subplots(rows, columns, figsize=(4.6 * columns, 3.6 * rows),
                                squeeze=False, sharey=True)
    tau = np.geomspace(1e2, 1e5, 100)
    for k, mechanism in enumerate(mechanisms):
        axis = axes[k // columns][k % columns]
        for e in (e for e in model4 if e["mechanism"] == mechanism):
            x = e["taus"]
            y = [e[("phi", t)][0] for t in x]
            err = [0.0 if math.isnan(e[("phi", t)][1]) else e[("phi", t)][1] for t in x]
            axis.errorbar(x, y, err, marker="o", ms=4, capsize=2, label=e["setting"])
        axis.plot(tau, gc_analysis.paper_model4_law(tau), "k--", lw=1.2, label="Nan & Hoy")
        axis.set_xscale("log")
        axis.set_title(mechanism, fontsize="small")
        axis.set_xlabel("tau_ramp")
        axis.set_ylabel("phi_settled, model 4")
        axis.legend(fontsize="x-small")
    for k in range(len(mechanisms), rows * columns):
        axes[k // columns][k % columns].set_visible(False)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--entry", action="append", required=True,
                        metavar="MECHANISM|SETTING|FOLDER[:NAME=VALUE,...]")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."))
    args = parser.parse_args(argv)
    entries = []
    for spec in args.entry:
        mechanism, setting, sources = parse_entry(spec)
        runs_of = []
        for path, filters in sources:
            folder, rows = rows_of(path, filters)
            runs_of += [(folder, row) for row in rows]
        if not runs_of:
            print(f"knob_map: no finished runs for {spec}", file=sys.stderr)
            continue
        entries += summarise(mechanism, setting, runs_of)
    if not entries:
        raise SystemExit("knob_map: no entries with runs")
    write(entries, args.out)
    plot(entries, args.out / "map.png")
    print((args.out / "map.rst").read_text(), end="")
    if (args.out / "flat.rst").exists():
        print((args.out / "flat.rst").read_text(), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
