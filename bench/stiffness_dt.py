#!/usr/bin/python3
"""Stiffness x time step against the error of phi_settled (models 1-4).

'run' drives tools/sweep.py over the parameter sets' stiffness scale
gc_kscale (k_n = 1000 gc_kscale, everything else scaled with it, see
potentials/README.md) and time-step scale gc_dtscale (dt = 0.01 gc_dtscale
gc_kscale^(-1/3)), for every model, ramp time and seed; resumable like the
sweep.  'report' compares each setting with the reference (REFERENCE: the
parameter sets' default gc_kscale 3, i.e. k_n 3000, and gc_dtscale 1):

  mean phi_settled over seeds with its standard error, the error against
  the reference with the standard error of the difference, f_v and N_dv,
  the overlaps of the settled packing (mean and largest, in units of the
  small diameter), steps per contact time, the speed-up against the
  reference (its ratio of steps per simulated time unit: the cost of a step
  does not depend on the setting) and the measured wall time per simulated
  time unit with its ratio (noisy when runs share the machine);

and picks, per model, the cheapest setting whose error stays within
max(0.005, its standard error) at every ramp time, together with every
setting between it and the reference.  It writes OUT/table.tsv,
OUT/table.rst (for doc/Speed_benchmarks.rst) and OUT/speed_vs_error.png.

'check' runs each model's chosen setting and the reference at a longer
ramp (OUT/m<M>-reference, OUT/m<M>-chosen under its own folder) and prints
the error there, as 'report' would.

  bench/stiffness_dt.py run --out build/stiffness --jobs 2
  bench/stiffness_dt.py report build/stiffness
  bench/stiffness_dt.py check build/stiffness --out build/stiffness-check --tau 10000
"""

import argparse
import math
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
import gc_analysis  # noqa: E402
import sweep  # noqa: E402

KSCALES = ("1", "0.3", "0.1", "0.03", "0.01", "0.003", "0.001")
DTSCALES = {1: ("1", "2", "4", "8"), 2: ("1", "2", "4", "8"), 3: ("1", "2", "4"),
            4: ("1", "2", "4")}
HOLD = {1: 3000.0, 2: 1000.0, 3: 1000.0, 4: 1000.0}   # frictionless grains settle slowly
TOLERANCE = 0.005
REFERENCE = (3.0, 1.0)       # (gc_kscale, gc_dtscale) of the parameter sets' defaults
COHESIVE = (3, 4)
F_C, P_TARG = 0.3, 1e-3      # the parameter sets' F_c and in.settle's P_targ


def contact_time(model, kscale):
    """Half period of a small-small contact linearised at its characteristic load.

    The load is F_c with cohesion and P_targ d^2 without; k_eff = dF/d delta of
    F = k_n sqrt(R_eff) delta^(3/2) at that load; m_eff = 1/2, R_eff = 1/4.
    """
    load = F_C if model in COHESIVE else P_TARG
    stiffness = 1.5 * (1000.0 * kscale * math.sqrt(0.25)) ** (2.0 / 3.0) * load ** (1.0 / 3.0)
    return math.pi * math.sqrt(0.5 / stiffness)


def time_step(kscale, dtscale):
    """The parameter sets' gc_dt."""
    return 0.01 * dtscale / kscale ** (1.0 / 3.0)


def sweep_argv(args, model, out, kscales, dtscales):
    """tools/sweep.py arguments for one model over a kscale x dtscale grid."""
    return ["--models", str(model), "--tau", *map(str, args.tau),
            "--seeds", *map(str, args.seeds), "--n", str(args.n),
            "--hold", f"{HOLD[model]:g}", "--out", str(out), *sweep.run_options_argv(args),
            "--grid", "gc_kscale", *kscales, "--grid", "gc_dtscale", *dtscales]


def run(args):
    status = 0
    for model in args.models:
        status |= sweep.main(sweep_argv(args, model, args.out / f"m{model}", args.kscale,
                                        DTSCALES[model]))
    return status


def check(args):
    """The chosen setting of each model and the reference at the --tau ramp times."""
    entries = summarise(args.study)
    status = 0
    for model in args.models:
        best = choose(entries, model)
        if best is None:
            print(f"model {model}: no chosen setting to check")
            continue
        settings = [("reference", REFERENCE)]
        if best[:2] != REFERENCE:
            settings.append(("chosen", best[:2]))
        for name, (kscale, dtscale) in settings:
            status |= sweep.main(sweep_argv(args, model, args.out / f"m{model}-{name}",
                                            [f"{kscale:g}"], [f"{dtscale:g}"]))
    for e in summarise(args.out):
        print(f"model {e['model']} tau_ramp {e['tau_ramp']:g} gc_kscale {e['kscale']:g} "
              f"gc_dtscale {e['dtscale']:g}: phi {e['phi']:.4f} +- {e['phi_se']:.4f}, error "
              f"{e['error']:+.4f} +- {e['error_se']:.4f} ({'within' if e['within'] else 'OUTSIDE'}"
              f" the tolerance), speed-up {e['speedup']:.2f}")
    return status


def overlaps(folder):
    """(mean, largest) overlap of the settled packing of one run."""
    box, positions, diameters = gc_analysis.read_spheres(folder / "settle.data")
    values = gc_analysis.contact_overlaps(box, positions, diameters)
    return (float(values.mean()), float(values.max())) if len(values) else (0.0, 0.0)


def summarise(out):
    """One entry per model, ramp time, kscale and dtscale, with its error against the reference.

    Every sweep folder under OUT (a results.tsv with gc_kscale and gc_dtscale
    columns) counts, so further settings can be added as sweeps of their own.
    """
    groups = {}
    for table in sorted(out.glob("*/results.tsv")):
        for row in sweep.read_results(table):
            key = (int(row["model"]), row["tau_ramp"], row["gc_kscale"], row["gc_dtscale"])
            # a run found in two sweeps is one run (same input, same result): counted once
            groups.setdefault(key, {}).setdefault(int(row["seed"]), (table.parent, row))
    entries = []
    for (model, tau, kscale, dtscale), by_seed in sorted(groups.items()):
        found = list(by_seed.values())
        rows = [row for _, row in found]
        phi, phi_se = gc_analysis.mean_and_error(r["phi_settled"] for r in rows)
        shapes = [overlaps(sweep.row_folder(folder, r)) for folder, r in found]
        wall = sum(r["wall_s"] for r in rows) / len(rows)
        dt = time_step(kscale, dtscale)
        entries.append({
            "model": model, "tau_ramp": tau, "kscale": kscale, "dtscale": dtscale,
            "k_n": 1000.0 * kscale, "dt": dt, "steps_per_contact": contact_time(model, kscale) / dt,
            "seeds": len(rows), "phi": phi, "phi_se": phi_se,
            "f_v": gc_analysis.mean_and_error(r["f_v"] for r in rows)[0],
            "N_dv": gc_analysis.mean_and_error(r["N_dv"] for r in rows)[0],
            "overlap_mean": sum(s[0] for s in shapes) / len(shapes),
            "overlap_max": max(s[1] for s in shapes),
            "wall_per_time": wall / (tau + rows[0]["hold"])})
    references = {(e["model"], e["tau_ramp"]): e for e in entries
                  if (e["kscale"], e["dtscale"]) == REFERENCE}
    for entry in entries:
        reference = references.get((entry["model"], entry["tau_ramp"]))
        if reference is None:
            entry.update(error=math.nan, error_se=math.nan, speedup=math.nan,
                         wall_speedup=math.nan, within=False)
            continue
        error = entry["phi"] - reference["phi"]
        error_se = 0.0 if entry is reference else math.hypot(entry["phi_se"], reference["phi_se"])
        entry.update(error=error, error_se=error_se, speedup=entry["dt"] / reference["dt"],
                     wall_speedup=reference["wall_per_time"] / entry["wall_per_time"],
                     within=abs(error) <= max(TOLERANCE, 0.0 if math.isnan(error_se) else error_se))
    return entries


def choose(entries, model):
    """Cheapest (kscale, dtscale) of the model whose error, and that of every setting between it
    and the reference (stiffer, or a smaller step), is within the tolerance at every ramp time.

    Requiring the whole path to pass keeps a soft setting whose error crosses zero by chance
    (the error need not be monotonic in the stiffness) from being chosen.
    """
    own = [e for e in entries if e["model"] == model]
    taus = {e["tau_ramp"] for e in own}
    settings = {(e["kscale"], e["dtscale"]) for e in own}

    def at(kscale, dtscale):
        return [e for e in own if (e["kscale"], e["dtscale"]) == (kscale, dtscale)]

    best = None
    for kscale, dtscale in settings:
        # the candidate at every ramp time; the settings on its path at those they were run at
        path = [(k, d) for k, d in settings if kscale <= k <= REFERENCE[0] and d <= dtscale]
        if kscale > REFERENCE[0] or len(at(kscale, dtscale)) != len(taus) or \
                not all(e["within"] for k, d in path for e in at(k, d)):
            continue
        speedup = time_step(kscale, dtscale) / time_step(*REFERENCE)
        if best is None or speedup > best[2]:
            best = (kscale, dtscale, speedup)
    return best


COLUMNS = ("model", "tau_ramp", "kscale", "dtscale", "k_n", "dt", "steps_per_contact", "seeds",
           "phi", "phi_se", "error", "error_se", "within", "f_v", "N_dv", "overlap_mean",
           "overlap_max", "speedup", "wall_per_time", "wall_speedup")


def text(value):
    if isinstance(value, bool):
        return "yes" if value else "no"
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def condensed_table(entries):
    """RST table for the doc: per model the time-step ladder at the reference k_n, the stiffness
    ladder at the reference's steps per contact time and the chosen setting, with the
    errors at both ramp times (* = outside the tolerance; the reference row gives phi)."""
    taus = sorted({e["tau_ramp"] for e in entries})
    rows = []
    for model in sorted({e["model"] for e in entries}):
        own = {(e["kscale"], e["dtscale"], e["tau_ramp"]): e
               for e in entries if e["model"] == model}
        best = choose(entries, model)
        settings = sorted({(k, d) for k, d, _ in own if k == REFERENCE[0] or d == 1.0
                           or (best and (k, d) == best[:2])}, key=lambda s: (-s[0], s[1]))
        for kscale, dtscale in settings:
            first = next(own[(kscale, dtscale, tau)] for tau in taus
                         if (kscale, dtscale, tau) in own)
            cells = [f"{model}", f"{1000 * kscale:g}",
                     f"{first['dt']:.3g} ({first['steps_per_contact']:.0f})"]
            for tau in taus:
                e = own.get((kscale, dtscale, tau))
                if e is None:
                    cells.append("")
                elif (kscale, dtscale) == REFERENCE:     # the reference: its own value
                    cells.append(f"phi = {e['phi']:.4f} +- {e['phi_se']:.4f}")
                else:
                    cells.append(f"{e['error']:+.4f} +- {e['error_se']:.4f}"
                                 + ("" if e["within"] else " \\*"))
            chosen = best is not None and (kscale, dtscale) == best[:2]
            cells += [f"{first['overlap_mean']:.2g} / {first['overlap_max']:.2g}",
                      f"{first['speedup']:.2f}" + (" (chosen)" if chosen else "")]
            rows.append(cells)
    header = ["model", "k_n", "dt (steps per t_c)", *[f"error at tau_ramp {tau:g}" for tau in taus],
              "overlap mean / max", "speed-up"]
    lines = [".. list-table::", "   :header-rows: 1", ""]
    for cells in [header] + rows:
        lines += [f"   * - {cells[0]}"] + [f"     - {cell}" for cell in cells[1:]]
    return "\n".join(lines) + "\n"


def report(args):
    entries = summarise(args.out)
    if not entries:
        sys.stderr.write(f"stiffness_dt: no results.tsv under {args.out}\n")
        return 1
    with open(args.out / "table.tsv", "w", encoding="utf-8") as handle:
        handle.write("\t".join(COLUMNS) + "\n")
        for entry in entries:
            handle.write("\t".join(text(entry[c]) for c in COLUMNS) + "\n")
    (args.out / "table.rst").write_text(condensed_table(entries), encoding="utf-8")
    print("\t".join(COLUMNS))
    for entry in entries:
        print("\t".join(text(entry[c]) for c in COLUMNS))
    for model in sorted({e["model"] for e in entries}):
        best = choose(entries, model)
        if best is None:
            print(f"model {model}: no setting within the tolerance at every ramp time")
        else:
            print(f"model {model}: fastest within max({TOLERANCE}, SE) at every ramp time: "
                  f"gc_kscale {best[0]:g} gc_dtscale {best[1]:g}, speed-up {best[2]:.2f}")
    print("where the wall time of the reference runs goes (% of the ramp and hold):")
    for model, shares in timing(args.out).items():
        print(f"model {model}: "
              + ", ".join(f"{name} {value:.1f}" for name, value in shares.items()))
    plot(entries, args.out / "speed_vs_error.png")
    return 0


def timing(out):
    """Mean timing breakdown of the reference runs of each model."""
    found = {}
    for log in sorted(out.glob("m[1-4]/gc_kscale=1,gc_dtscale=1/*/log.settle")):
        table = log.parent / "settle.dat"
        if not (table.exists() and gc_analysis.read_table(table).complete()):
            continue     # a run still going (or failed) has no breakdown of its ramp yet
        model = int(log.parts[-4][1:])
        found.setdefault(model, []).append(gc_analysis.read_timing(log))
    return {model: {name: sum(s[name] for s in shares) / len(shares) for name in shares[0]}
            for model, shares in sorted(found.items())}


def plot(entries, path):
    """Cost per simulated time unit (steps, relative to the reference) against the error."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    models = sorted({e["model"] for e in entries})
    figure, axes = plt.subplots(1, len(models), figsize=(4.2 * len(models), 4.0), squeeze=False)
    kscales = sorted({e["kscale"] for e in entries}, reverse=True)
    colours = plt.cm.viridis([k / max(1, len(kscales) - 1) for k in range(len(kscales))])
    markers = {0.5: "*", 1.0: "o", 2.0: "s", 3.0: "v", 4.0: "^", 8.0: "D"}
    span = 0.05     # errors beyond +-span are drawn at the edge, as arrows
    for axis, model in zip(axes[0], models):
        axis.axvspan(-TOLERANCE, TOLERANCE, color="0.9")
        for e in (e for e in entries if e["model"] == model):
            colour = colours[kscales.index(e["kscale"])]
            fill = colour if e["tau_ramp"] < 500 else "none"
            if abs(e["error"]) > span:
                axis.plot(math.copysign(span, e["error"]), 1.0 / e["speedup"],
                          ">" if e["error"] > 0 else "<", color=colour, mfc=fill, ms=5)
                continue
            axis.errorbar(e["error"], 1.0 / e["speedup"], xerr=e["error_se"], fmt=markers.get(
                e["dtscale"], "x"), color=colour, mfc=fill, ms=5, lw=0.8)
        axis.set_xlim(-1.1 * span, 1.1 * span)
        axis.set_yscale("log")
        axis.set_xlabel("phi_settled - reference")
        axis.set_title(f"model {model}")
    axes[0][0].set_ylabel("cost per simulated time unit / reference's")
    handles = [plt.Line2D([], [], color=c, marker="o", ls="", label=f"kscale {k:g}")
               for k, c in zip(kscales, colours)]
    handles += [plt.Line2D([], [], color="k", marker=m, ls="", mfc="none", label=f"dtscale {d:g}")
                for d, m in markers.items()]
    axes[0][-1].legend(handles=handles, fontsize="x-small", loc="best")
    figure.suptitle("filled: tau_ramp 100, open: tau_ramp 1000; grey: |error| < 0.005; "
                    "arrows: errors beyond 0.05",
                    fontsize="small")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    verbs = parser.add_subparsers(dest="verb", required=True)
    study = verbs.add_parser("run", help="run (or resume) the study")
    study.add_argument("--out", type=pathlib.Path, default=ROOT / "build/stiffness")
    study.add_argument("--models", type=int, nargs="+", default=[4, 2, 3, 1], choices=[1, 2, 3, 4])
    study.add_argument("--kscale", nargs="+", default=list(KSCALES))
    study.add_argument("--tau", type=float, nargs="+", default=[100.0, 1000.0])
    study.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    study.add_argument("--n", type=int, default=1000)
    sweep.add_run_options(study, every=600.0)
    table = verbs.add_parser("report", help="table, choice and figure of a study folder")
    table.add_argument("out", type=pathlib.Path)
    longer = verbs.add_parser("check", help="the chosen settings at a longer ramp")
    longer.add_argument("study", type=pathlib.Path, help="folder of the study")
    longer.add_argument("--out", type=pathlib.Path, default=ROOT / "build/stiffness-check")
    longer.add_argument("--models", type=int, nargs="+", default=[4, 2, 3, 1],
                        choices=[1, 2, 3, 4])
    longer.add_argument("--tau", type=float, nargs="+", default=[10000.0])
    longer.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    longer.add_argument("--n", type=int, default=1000)
    sweep.add_run_options(longer, every=600.0)
    args = parser.parse_args(argv)
    args.out = args.out.resolve()
    try:
        return {"run": run, "report": report, "check": check}[args.verb](args)
    except sweep.DuplicateRun as error:
        raise SystemExit(f"stiffness_dt: {error}") from None


if __name__ == "__main__":
    sys.exit(main())
