#!/usr/bin/python3
"""What sets the time scale of the fall of phi_settled: the ramp or the barostat?

Reads sweep folders of tools/sweep.py (results.tsv and each run's settle.dat
and log.settle) and writes one table and one figure:

  tools/kinetics.py FOLDER [FOLDER ...] --out DIR

For every run it takes the barostat's settings from the fix command in the
log (pdamp, ptemp, drag) and computes

- W/V0 = (N + 1) ptemp pdamp^2 / V0: fix nh's barostat mass over the initial
  volume (N grains at phi_init);
- t_c = (W tau_ramp / (V0 P_targ))^(1/3): the time in which the ramped target
  pressure collapses a gas that carries no pressure (W d(omega)/dt = -V P(t)
  integrated over the volume change from phi_init to a packing); if the fall
  is the barostat's, phi_settled is a function of t_c alone, if it is the
  ramp's, of tau_ramp alone;
- t_collapse: when phi first reached COLLAPSED (0.2), the collapse as it
  happened (the grains' motion resists it, so it is slower than t_c);
- the barostat's stability: the rms of P - P_target over P_targ over the
  whole hold (t >= tau_ramp: how the box rings after the ramp) and over its
  second half (the settled state), and the range of phi over that second half.

Rows are averaged over seeds (mean +- standard error) for each model,
tau_ramp and set of grid values; an entry is settled when, over the second
half of the hold, the pressure's rms deviation is at most SETTLED_P of P_targ
and phi moves by at most SETTLED_PHI (the figure draws the others open: their
phi does not count).  table.tsv, table.rst and kinetics.png go to DIR.
"""

import argparse
import math
import pathlib
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import gc_analysis  # noqa: E402
import sweep  # noqa: E402

MEAN_GRAIN_VOLUME = 39.0 * math.pi / 125.0    # 50:50 of diameters 1.0 and 1.4
COLLAPSED = 0.2                                 # phi of the collapsed gas
SETTLED_P, SETTLED_PHI = 0.1, 0.002             # settled: late in the hold
BAROSTAT = re.compile(r"^fix\s+\S+\s+all\s+nph/sphere/ramp\s+iso\s+\S+\s+(\S+)\s+(\S+)(.*)$",
                      re.MULTILINE)
COLUMNS = ("model", "tau_ramp", "grid", "pdamp", "ptemp", "drag", "W_per_V0", "t_c", "t_collapse",
           "seeds", "phi", "phi_se", "f_v", "N_dv", "N_structural", "largest", "P_dev", "P_dev_late",
           "phi_swing", "settled")


def barostat_settings(log_text):
    """(P_targ, pdamp, ptemp, drag) of the fix nph/sphere/ramp command in a log (LAMMPS
    echoes a command once per variable it substitutes: the last echo has them all)."""
    matches = [m for m in BAROSTAT.finditer(log_text) if "$" not in m.group(0)]
    if not matches:
        raise ValueError("no fix nph/sphere/ramp iso command in the log")
    match = matches[-1]
    words = match.group(3).split()

    def keyword(name, default):
        return float(words[words.index(name) + 1]) if name in words else default

    return float(match.group(1)), float(match.group(2)), keyword("ptemp", math.nan), \
        keyword("drag", 0.0)


def hold_stability(table, p_targ):
    """rms(P - P_target) / P_targ over the hold and over its second half, and the range of
    phi over that second half."""
    time, tau = table["time"], table.tau_ramp
    hold = time >= tau
    if not hold.any():
        return math.nan, math.nan, math.nan
    late = time >= tau + 0.5 * (time[-1] - tau)
    deviation = table["P"] - table["P_target"]

    def rms(rows):
        return float(np.sqrt(np.mean(deviation[rows] ** 2)) / p_targ)

    return rms(hold), rms(late), float(np.ptp(table["phi"][late]))


def run_entry(folder, row):
    """One run's numbers: its results row with the barostat's settings and stability."""
    run = sweep.row_folder(folder, row)
    table = gc_analysis.read_table(run / "settle.dat")
    p_targ, pdamp, ptemp, drag = barostat_settings((run / "log.settle").read_text())
    n = int(row["n"])
    volume = n * MEAN_GRAIN_VOLUME / table["phi"][0]
    w_per_v0 = (n + 1) * ptemp * pdamp ** 2 / volume
    p_dev, p_dev_late, swing = hold_stability(table, p_targ)
    return {**row, "grid": sweep.grid_folder(sweep.grid_point(row)) or "-", "pdamp": pdamp, "ptemp": ptemp,
            "drag": drag, "W_per_V0": w_per_v0,
            "t_c": (w_per_v0 * row["tau_ramp"] / p_targ) ** (1.0 / 3.0),
            "t_collapse": table.time_to(COLLAPSED),
            "P_dev": p_dev, "P_dev_late": p_dev_late, "phi_swing": swing}


def collect(folders):
    """Entries averaged over seeds, one per model, tau_ramp and grid point."""
    groups = {}
    for folder in folders:
        for row in sweep.read_results(folder / "results.tsv"):
            run = run_entry(folder, row)
            key = (int(run["model"]), run["tau_ramp"], str(folder), run["grid"])
            groups.setdefault(key, []).append(run)
    entries = []
    for (model, tau, _, grid), runs in sorted(groups.items()):
        phi, phi_se = gc_analysis.mean_and_error(r["phi_settled"] for r in runs)
        first = runs[0]
        entry = {"model": model, "tau_ramp": tau, "grid": grid, "seeds": len(runs),
                 "phi": phi, "phi_se": phi_se}
        for name in ("pdamp", "ptemp", "drag", "W_per_V0", "t_c"):
            entry[name] = first[name]
        for name in ("t_collapse", "f_v", "N_dv", "N_structural", "largest", "P_dev",
                     "P_dev_late", "phi_swing"):
            entry[name] = float(np.mean([r[name] for r in runs]))
        entry["settled"] = "yes" if all(r["P_dev_late"] <= SETTLED_P
                                        and r["phi_swing"] <= SETTLED_PHI for r in runs) else "no"
        entries.append(entry)
    return entries


def write_tables(entries, out):
    with open(out / "table.tsv", "w", encoding="utf-8") as handle:
        handle.write("\t".join(COLUMNS) + "\n")
        for e in entries:
            handle.write("\t".join(e[c] if isinstance(e[c], str) else f"{e[c]:.4g}"
                                   for c in COLUMNS) + "\n")
    header = ("model", "tau_ramp", "grid", "W/V0", "t_c", "t_collapse", "seeds", "phi_settled",
              "f_v",
              "N_dv", "P rms, hold", "P rms, late", "phi range, late", "settled")
    lines = [(str(e["model"]), f"{e['tau_ramp']:g}", e["grid"], f"{e['W_per_V0']:.3g}",
              f"{e['t_c']:.3g}", f"{e['t_collapse']:.3g}", str(e["seeds"]), f"{e['phi']:.4f} +- {e['phi_se']:.4f}",
              f"{e['f_v']:.4f}", f"{e['N_dv']:.1f}", f"{e['P_dev']:.3f}",
              f"{e['P_dev_late']:.3f}", f"{e['phi_swing']:.4f}", e["settled"]) for e in entries]
    widths = [max(len(h), *(len(line[k]) for line in lines)) for k, h in enumerate(header)]
    rule = "  ".join("=" * w for w in widths)
    text = [rule, "  ".join(h.ljust(w) for h, w in zip(header, widths)).rstrip(), rule]
    text += ["  ".join(cell.ljust(w) for cell, w in zip(line, widths)).rstrip() for line in lines]
    (out / "table.rst").write_text("\n".join(text + [rule]) + "\n")


def plot(entries, path):
    models = sorted({e["model"] for e in entries})
    figure, axes = plt.subplots(len(models), 2, figsize=(10, 3.6 * len(models)), squeeze=False)
    for row, model in enumerate(models):
        ours = [e for e in entries if e["model"] == model]
        for grid in sorted({e["grid"] for e in ours}):
            line = sorted((e for e in ours if e["grid"] == grid), key=lambda e: e["tau_ramp"])
            for axis, x in ((axes[row][0], "tau_ramp"), (axes[row][1], "t_collapse")):
                drawn = axis.errorbar([e[x] for e in line], [e["phi"] for e in line],
                                      [0.0 if math.isnan(e["phi_se"]) else e["phi_se"]
                                       for e in line], marker="o", ms=4, capsize=2,
                                      label=grid)
                loose = [e for e in line if e["settled"] != "yes"]
                axis.plot([e[x] for e in loose], [e["phi"] for e in loose], "o", ms=6,
                          mfc="white", color=drawn.lines[0].get_color(), zorder=5)
        if model == 4:
            tau = np.geomspace(min(e["tau_ramp"] for e in ours),
                               max(e["tau_ramp"] for e in ours), 100)
            axes[row][0].plot(tau, gc_analysis.paper_model4_law(tau), "k--", lw=1,
                              label="Nan & Hoy's law")
        axes[row][0].set_xlabel("tau_ramp")
        axes[row][1].set_xlabel(f"t_collapse: time to phi = {COLLAPSED}")
        for axis in axes[row]:
            axis.set_xscale("log")
            axis.set_ylabel(f"phi_settled, model {model}")
        axes[row][0].legend(fontsize="x-small", title="open: not settled",
                            title_fontsize="x-small")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", type=pathlib.Path, nargs="+", help="sweep folders")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."))
    args = parser.parse_args(argv)
    try:
        entries = collect(args.folders)
    except sweep.DuplicateRun as error:
        raise SystemExit(f"kinetics: {error}") from None
    if not entries:
        raise SystemExit("kinetics: no finished runs in " + ", ".join(map(str, args.folders)))
    args.out.mkdir(parents=True, exist_ok=True)
    write_tables(entries, args.out)
    plot(entries, args.out / "kinetics.png")
    print((args.out / "table.rst").read_text(), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
