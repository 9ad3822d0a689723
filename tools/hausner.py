#!/usr/bin/python3
"""The Hausner ratio of a powder from an ensemble of poured and tapped beds.

For each seed, OUT/seed<S>/ gets a bed poured under gravity by
examples/pouring/in.pour (bed.data, log.pour) and its tapping series by
examples/pouring/in.tap (tap.dat, log.tap*): shaker taps of the floor (--tap
floor) or the drops of a tap tester (--tap drop: a free fall of --drop-height
stopped at --gamma g), each followed by a rest (--relax; with --ke-stop until
the bed is at rest).  The bulk density of a bed is
in.tap's phi_bulk: the grain volume in a slab from 2 d_max above the floor to
2 d_max below the surface, over the slab's volume, so the wall and surface
layers do not count (tap 0 is the poured bed).  Beds run --jobs at a time, each
on --np ranks; a finished pour or tapping series is not run again, and a
series stopped part way continues from its newest restart file (one every
--save taps), so the same command resumes an interrupted ensemble; with a
larger --ntaps it taps the beds on from their last restart file.

Knight's law (Nan and Hoy's Eq. 1 with A < 0), phi(n) = phi_f + A / (1 + B
ln(1 + n / tau)), is fitted to the ensemble mean phi_bulk(n) weighted by its
standard error.  Reported (OUT/hausner.tsv, mean +- standard error over the
seeds; the fit's values +- its standard errors):
  phi_poured  phi_bulk of the poured beds (tap 0)
  phi_tapped  phi_bulk of the last --last taps; phi_f of the fit
  H           phi_tapped / phi_poured per bed (rho_tapped / rho_poured at one
              grain density), and phi_f / phi_poured
  Carr        100 (1 - 1/H), per bed and from the fit
  (surface)   phi_poured, phi_tapped and H from in.tap's phi of the mean
              height instead: the volume a tap tester reads at the bed's
              surface, with the floor layers and any gap or crack in the bed
  rise_per_decade  the slope of phi_bulk against log10(taps) over the last
              decade of taps, per bed: how fast the beds still compact
  ke_rest     the largest kinetic energy per grain (in m g d) at the end of the
              rests of the taps measured, over the beds: a bed still moving
              has no bulk density yet
OUT/taps.tsv has phi_bulk(n) of every bed with the mean and its error,
OUT/hausner.png the mean with the fit.

  tools/hausner.py --model 4 --seeds 1 2 3 --out hausner_m4
  tools/hausner.py --model 4 --seeds 1 2 3 --tap drop --gamma 300 --ke-stop 1e-6 --out drop_m4
  tools/hausner.py --model 2 --seeds 1 2 3 --n 2000 --ntaps 100 --jobs 2 --out hausner_m2 \\
      --var gc_mu=0.3
"""

import argparse
import math
import pathlib
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import gc_analysis  # noqa: E402
import lammps_runs  # noqa: E402
import sweep  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
POUR = ROOT / "examples" / "pouring" / "in.pour"
TAP = ROOT / "examples" / "pouring" / "in.tap"


class Bed:
    """One seed's bed: its pour, then its tapping series, in OUT/seed<S>/."""

    def __init__(self, args, seed):
        self.args, self.seed = args, seed
        self.folder = args.out / f"seed{seed}"
        self.process = None
        self.stage = None

    @property
    def table(self):
        return self.folder / "tap.dat"

    def poured(self):
        return (self.folder / "bed.data").exists()

    def taps_done(self):
        """Taps of the table, 0 (the poured bed) included, each counted once."""
        if not self.table.exists() or not self.table.read_text().strip():
            return 0
        return len(gc_analysis.read_tap_columns(self.table)["tap"])

    def tapped(self):
        return self.taps_done() == self.args.ntaps + 1

    def done(self):
        return self.poured() and self.tapped()

    def newest_restart(self):
        taps = [int(path.suffix[1:]) for path in self.folder.glob("tap.restart.*")
                if path.suffix[1:].isdigit()]
        return max(taps, default=0)

    def common_vars(self):
        pairs = [("potentials", ROOT / "potentials"), ("model", self.args.model),
                 ("g", self.args.g)] + list(self.args.var)
        return [word for name, value in pairs for word in ("-var", name, str(value))]

    def start(self):
        """The next stage of the bed: its pour, or its taps (continued if a restart exists)."""
        self.folder.mkdir(parents=True, exist_ok=True)
        if not self.poured():
            self.stage = "pour"
            words = ["-in", POUR, "-var", "n", self.args.n, "-var", "side", self.args.side,
                     "-var", "seed", self.seed, "-var", "ke_stop", self.args.ke_stop,
                     "-var", "out", "bed", "-log", "log.pour"]
        else:
            self.stage = "tap"
            resume = self.newest_restart()
            if resume == 0 and self.table.exists():
                self.table.unlink()    # no restart to continue from: start the series again
            words = ["-in", TAP, "-var", "bed", "bed.data", "-var", "out", "tap",
                     "-var", "ntaps", self.args.ntaps, "-var", "tap_style", self.args.tap,
                     "-var", "gamma", self.args.gamma, "-var", "drop_height",
                     self.args.drop_height, "-var", "relax", self.args.relax,
                     "-var", "ke_stop", self.args.ke_stop, "-var", "nsave", self.args.save,
                     "-var", "resume", resume, "-log", f"log.tap.{resume}"]
        command = lammps_runs.command(words + self.common_vars() + ["-screen", "none"],
                                      self.args.np, lmp=self.args.lmp)
        self.process = subprocess.Popen(command, cwd=self.folder, env=lammps_runs.environment(),
                                        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                        text=True)

    def finish(self):
        """Wait for the running stage; an error if it failed or left its output incomplete."""
        _, errors = self.process.communicate()
        failed = self.process.returncode != 0
        self.process = None
        if failed:
            raise RuntimeError(f"{self.folder}: the {self.stage} failed: see its log\n"
                               f"{errors[-2000:]}")
        if self.stage == "pour" and not self.poured():
            raise RuntimeError(f"{self.folder}: the pour wrote no bed.data: see log.pour")
        if self.stage == "tap" and not self.tapped():
            raise RuntimeError(f"{self.folder}: the tapping series has {self.taps_done() - 1} "
                               f"of {self.args.ntaps} taps: see its log")

    def series(self):
        """The tapping series read once: tap, phi_bulk, phi of the mean height (the bed's
        volume read at its surface, gaps included) and, in tables written since in.tap
        records it, ke per grain (m g d) after each tap's rest."""
        columns = gc_analysis.read_tap_columns(self.table)
        if "phi_bulk" not in columns:
            raise ValueError(f"{self.table}: no column phi_bulk (it has {' '.join(columns)})")
        return columns


def run_ensemble(beds, jobs, every):
    """Every stage of every unfinished bed, jobs at a time; after a failure the running
    stages finish (their beds stay resumable) and the first failure is raised."""
    pending = [bed for bed in beds if not bed.done()]
    running, failures = [], []
    last_report = time.monotonic()
    while running or (pending and not failures):
        while pending and not failures and len(running) < jobs:
            bed = pending.pop(0)
            bed.start()
            running.append(bed)
            print(f"hausner: seed {bed.seed}: {bed.stage} started", flush=True)
        time.sleep(0.2)
        for bed in [bed for bed in running if bed.process.poll() is not None]:
            running.remove(bed)
            stage = bed.stage
            try:
                bed.finish()
            except RuntimeError as failure:
                failures.append(failure)
                continue
            print(f"hausner: seed {bed.seed}: {stage} done", flush=True)
            if not bed.done():
                pending.insert(0, bed)
        if running and time.monotonic() - last_report > every:
            last_report = time.monotonic()
            print("hausner: running " + ", ".join(f"seed {b.seed} {b.stage} (taps "
                                                  f"{max(b.taps_done() - 1, 0)})"
                                                  for b in running), flush=True)
    if failures:
        raise failures[0]


def analyse(beds, last):
    """The ensemble's table of phi_bulk(n) and the summary rows."""
    series = [bed.series() for bed in beds]
    taps = series[0]["tap"]
    if any(len(s["tap"]) != len(taps) or np.any(s["tap"] != taps) for s in series):
        raise ValueError("the beds' tapping series have different taps")
    phi = np.array([s["phi_bulk"] for s in series])
    if np.any(phi <= 0.0):
        raise ValueError("a bed has phi_bulk 0: it is thinner than its slab (4 d_max and a "
                         "layer); pour more grains (--n) or use a narrower box (--side)")
    mean = phi.mean(axis=0)
    error = phi.std(axis=0, ddof=1) / math.sqrt(len(beds)) if len(beds) > 1 else None
    poured = phi[:, 0]
    tapped = phi[:, -last:].mean(axis=1)
    ratio = tapped / poured
    rows = []

    def row(quantity, source, value, err):
        rows.append({"quantity": quantity, "source": source, "value": value, "error": err})

    spread = gc_analysis.mean_and_error
    row("phi_poured", f"tap 0, {len(beds)} beds", *spread(poured))
    row("phi_tapped", f"last {last} taps", *spread(tapped))
    row("H", f"per bed, last {last} taps", *spread(ratio))
    row("Carr", f"per bed, last {last} taps", *spread(100.0 * (1.0 - 1.0 / ratio)))
    surface = np.array([s["phi"] for s in series])
    row("phi_poured", "surface, tap 0", *spread(surface[:, 0]))
    row("phi_tapped", f"surface, last {last} taps", *spread(surface[:, -last:].mean(axis=1)))
    row("H", f"surface, per bed, last {last} taps",
        *spread(surface[:, -last:].mean(axis=1) / surface[:, 0]))
    # how fast the beds still compact: a far-from-saturated series has no phi_f, but a rate
    late = taps >= max(1.0, taps[-1] / 10.0)
    if late.sum() >= 3:
        slopes = [np.polyfit(np.log10(taps[late]), series_k[late], 1)[0] for series_k in phi]
        row("rise_per_decade", f"phi_bulk per decade of taps, taps {taps[late][0]:.0f}-"
            f"{taps[-1]:.0f}, per bed", *spread(slopes))
    if all("ke" in s for s in series):
        row("ke_rest", f"largest of tap 0 and the last {last} taps",
            max(max(s["ke"][0], s["ke"][-last:].max()) for s in series), math.nan)
    fit = None
    try:
        sigma = error if error is not None and np.all(error > 0.0) else None
        fit = gc_analysis.fit_settling(taps, mean, sigma=sigma)
    except (ValueError, RuntimeError) as failure:
        print(f"hausner: no Knight fit ({failure})")
    if fit is not None:
        p0, p0_err = spread(poured)
        h = fit["phi_inf"] / p0
        h_err = h * math.hypot(fit["phi_inf_err"] / fit["phi_inf"],
                               (p0_err if math.isfinite(p0_err) else 0.0) / p0)
        # a series far from saturation leaves phi_f free (at its bound, or with an error
        # larger than the rise so far); one that jumps in the first tap and then only
        # fluctuates leaves Knight's time scale free (not known to a decade)
        rise = abs(mean[-1] - mean[0])
        label = "Knight fit"
        if fit["phi_inf"] >= 0.999 or not fit["phi_inf_err"] < max(rise, 1e-3):
            label = "Knight fit, undetermined"
            print(f"hausner: the taps leave Knight's phi_f undetermined ({fit['phi_inf']:.4f} +- "
                  f"{fit['phi_inf_err']:.2g}, the beds moved by {rise:.4f}): tap more (--ntaps) "
                  "or harder (--gamma); H of the last taps stands")
        elif not fit["log10_tau_slow_err"] < 1.0:
            label = "Knight fit, undetermined"
            print(f"hausner: the taps leave Knight's tau_slow undetermined ({fit['tau_slow']:.3g}, "
                  f"log10 +- {fit['log10_tau_slow_err']:.2g}): the beds changed within the first "
                  "taps and then only fluctuate; H of the last taps stands")
        row("phi_tapped", f"{label}: phi_f", fit["phi_inf"], fit["phi_inf_err"])
        row("H", f"{label}: phi_f / phi_poured", h, h_err)
        row("Carr", label, 100.0 * (1.0 - 1.0 / h), 100.0 * h_err / h**2)
        for name in ("A", "B", "tau_slow"):
            row(f"knight_{name}", label, fit[name], fit[name + "_err"])
        row("knight_rms", f"{label}: residual", fit["rms"], math.nan)
    columns = {"tap": taps, "phi_bulk_mean": mean,
               "phi_bulk_se": error if error is not None else np.full(len(taps), math.nan)}
    columns.update({f"seed{bed.seed}": phi[k] for k, bed in enumerate(beds)})
    return columns, rows, fit


def text(value):
    """A table cell: numbers to 10 significant digits (taps as integers)."""
    if isinstance(value, str):
        return value
    return f"{value:.0f}" if float(value).is_integer() and abs(value) < 1e9 else f"{value:.10g}"


def write_outputs(out, columns, rows, fit):
    names = list(columns)
    sweep.write_tsv(out / "taps.tsv", names,
                    [[text(columns[name][k]) for name in names] for k in range(len(columns["tap"]))])
    header = ("quantity", "source", "value", "error")
    sweep.write_tsv(out / "hausner.tsv", header, [[text(row[c]) for c in header] for row in rows])
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axis = plt.subplots(figsize=(6.4, 4.8))
    taps = np.maximum(columns["tap"], 0.5)
    for name in names[3:]:
        axis.plot(taps, columns[name], "-", lw=0.7, color="0.7")
    # the standard error as a band: a bar per tap hides the fit once there are hundreds
    mean, error = columns["phi_bulk_mean"], columns["phi_bulk_se"]
    axis.plot(taps, mean, "o", ms=2, color="C0", label="mean of the beds")
    axis.fill_between(taps, mean - error, mean + error, color="C0", alpha=0.3, lw=0,
                      label="standard error")
    if fit is not None:
        n = np.geomspace(0.5, taps.max(), 200)
        axis.plot(n, gc_analysis.settling_law(n, fit["phi_inf"], fit["A"], fit["B"],
                                              fit["tau_slow"]), "-", color="k", lw=1, zorder=3,
                  label=f"Knight: phi_f = {fit['phi_inf']:.4f}")
    axis.set_xscale("log")
    axis.set_xlabel("taps (0 plotted at 0.5)")
    axis.set_ylabel("phi_bulk")
    axis.legend()
    figure.tight_layout()
    figure.savefig(out / "hausner.png", dpi=120)
    plt.close(figure)


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default="4", help="parameter set (1-4, default 4)")
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--n", type=int, default=1000, help="grains per bed (default 1000)")
    parser.add_argument("--side", type=float, default=10.0, help="box side (default 10)")
    parser.add_argument("--g", type=float, default=1e-3, help="gravity (default 1e-3)")
    parser.add_argument("--ntaps", type=int, default=30, help="taps per bed (default 30)")
    parser.add_argument("--tap", choices=("floor", "drop"), default="floor",
                        help="floor: a shaker's cosine lift; drop: a tap tester's fall and stop")
    parser.add_argument("--gamma", type=float, default=3.0,
                        help="peak acceleration of the floor or the stop / g (default 3)")
    parser.add_argument("--drop-height", type=float, default=10.0,
                        help="--tap drop: height of the fall (default 10)")
    parser.add_argument("--relax", type=float, default=200.0, help="rest after each tap")
    parser.add_argument("--ke-stop", type=float, default=0.0,
                        help="rest on, in steps of --relax, until the kinetic energy per grain "
                        "is below this many m g d (default 0: one rest)")
    parser.add_argument("--save", type=int, default=5, help="taps between restart files")
    parser.add_argument("--last", type=int, default=3, help="taps averaged for phi_tapped")
    parser.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                        help="an in.pour / in.tap variable for both runs (repeatable)")
    parser.add_argument("--jobs", type=int, default=1, help="beds at a time")
    parser.add_argument("--np", type=int, default=1, help="MPI ranks per bed")
    parser.add_argument("--every", type=float, default=600.0, help="seconds between reports")
    parser.add_argument("--lmp", default=str(lammps_runs.LMP), help=argparse.SUPPRESS)
    parser.add_argument("--out", type=pathlib.Path, required=True)
    args = parser.parse_args(argv)
    pairs = []
    for item in args.var:
        name, equals, value = item.partition("=")
        if not equals or not name or not value:
            parser.error(f"--var {item}: use NAME=VALUE")
        pairs.append((name, value))
    args.var = pairs
    for name in ("n", "ntaps", "save", "last", "jobs", "np"):
        if getattr(args, name) < 1:
            parser.error(f"--{name} must be >= 1, got {getattr(args, name)}")
    for name in ("gamma", "drop_height", "relax"):
        if not getattr(args, name) > 0.0:
            parser.error(f"--{name.replace('_', '-')} must be positive, got {getattr(args, name)}")
    if not args.ke_stop >= 0.0:
        parser.error(f"--ke-stop must be zero or positive, got {args.ke_stop}")
    if args.last > args.ntaps:
        parser.error(f"--last {args.last} is more than the {args.ntaps} taps")
    if len(set(args.seeds)) != len(args.seeds):
        parser.error(f"--seeds {' '.join(map(str, args.seeds))}: a seed twice")
    return args


def main(argv=None):
    args = parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    beds = [Bed(args, seed) for seed in args.seeds]
    # a bed poured or tapped with other settings would mix into the ensemble
    settings = {"model": args.model, "n": args.n, "side": args.side, "g": args.g,
                "ntaps": args.ntaps, "gamma": args.gamma, "relax": args.relax,
                "var": sorted(args.var)}
    # written when set, so that the record of an ensemble of shaker taps is what it was
    if args.tap == "drop":
        settings.update(tap="drop", drop_height=args.drop_height)
    if args.ke_stop > 0.0:
        settings["ke_stop"] = args.ke_stop
    record = args.out / "settings.txt"
    text = "\n".join(f"{key} {value}" for key, value in settings.items()) + "\n"
    if record.exists() and record.read_text() != text:
        # more taps continue the series from their newest restart files
        old = dict(line.partition(" ")[::2] for line in record.read_text().splitlines())
        tapped_before = int(old.pop("ntaps", "0"))
        now = {key: str(value) for key, value in settings.items() if key != "ntaps"}
        if old != now or tapped_before > args.ntaps:
            print(f"hausner: {args.out} holds beds of other settings ({record}); use another "
                  "--out (only --ntaps may grow)", file=sys.stderr)
            return 2
    record.write_text(text)
    try:
        run_ensemble(beds, args.jobs, args.every)
        columns, rows, fit = analyse(beds, args.last)
    except (RuntimeError, ValueError) as failure:
        print(f"hausner: {failure}", file=sys.stderr)
        return 1
    write_outputs(args.out, columns, rows, fit)
    for row in rows:
        print(f"{row['quantity']:12s} {row['value']:.5g} +- {row['error']:.2g}  ({row['source']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
