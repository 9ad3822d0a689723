#!/usr/bin/python3
"""Cost of the walls: fix wall/rognon against stock fix wall/gran, planes and
regions, side by side in one LAMMPS input.

--n grains of diameter 1 between two planes 1.2 apart (z), periodic in x and
y, with pair_style zero, so that a step costs the integration and the wall:
every grain lies within 0.3 of the plane centre, touches a plane (overlaps
up to 0.2) or lies in the gap between them; small random velocities and spins
load the sliding, rolling and twisting springs.  Variants, each from the
same state, in rounds: no wall (the baseline), the planes (zplane 0 1.2) and
a region slab (block INF INF INF INF 0 1.2) with fix wall/rognon (Hertz,
cohesion, sliding, rolling, twisting) and with stock fix wall/gran and
fix wall/gran/region (hertz, viscoelastic damping, linear_history sliding,
sds rolling, marshall twisting).  Wall time per step is the variant's
Modify time minus the baseline's (slowest rank), median over rounds.

    bench/walls.py --n 100000 --np 1 2 --rounds 3
"""

import argparse
import pathlib
import statistics
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import lammps_runs  # noqa: E402

LAW = "kn 1000 damp 50 tangential 285.7 0.5 0.5 rolling 285.7 0.5 0.5 twisting marshall"
STOCK = ("granular hertz 1000 50 damping viscoelastic tangential linear_history 285.7 0.5 0.5 "
         "rolling sds 285.7 0.5 0.5 twisting marshall")
VARIANTS = {
    "none": "",
    "rognon planes": f"fix w all wall/rognon {LAW} cohesion 0.01 0.01 zplane 0 1.2",
    "stock planes": f"fix w all wall/gran {STOCK} zplane 0 1.2",
    "rognon region": f"fix w all wall/rognon {LAW} cohesion 0.01 0.01 region slab",
    "stock region": f"fix w all wall/gran/region {STOCK} region slab",
}
PAIRS = [("rognon planes", "stock planes"), ("rognon region", "stock region")]

SETUP = """units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
region box block 0 {side} 0 {side} -0.1 1.3
create_box 1 box
region middle block INF INF INF INF 0.3 0.9
create_atoms 1 random {n} 4711 middle
set type 1 diameter 1.0
set type 1 density 1.909859317102744
velocity all create 1e-4 8837 loop geom
set group all omega 0.01 -0.02 0.015
timestep 0.0005
write_restart start.restart
"""

VARIANT_RUN = """clear
read_restart start.restart
region slab block INF INF INF INF 0 1.2 side in
pair_style zero 1.0
pair_coeff * *
neighbor 0.2 bin
comm_modify vel yes
fix 1 all nve/sphere
{wall}
run {warmup} post no
run {steps}
"""


def timed_input(n, steps, warmup, order):
    side = round((n / 0.6) ** 0.5)    # 0.6 grains per unit area
    text = SETUP.format(side=side, n=n)
    for label in order:
        text += VARIANT_RUN.format(wall=VARIANTS[label], warmup=warmup, steps=steps)
    return text


def measure(n, nprocs, steps, warmup, rounds):
    order = list(VARIANTS)
    per_step = {label: [] for label in order}
    with tempfile.TemporaryDirectory() as folder:
        for _ in range(rounds):
            (pathlib.Path(folder) / "in.walls").write_text(timed_input(n, steps, warmup, order))
            log = lammps_runs.run(["-in", "in.walls"], folder, nprocs)
            timed = [run for run in lammps_runs.runs(log) if run["timing"]]
            for label, run in zip(order, timed):
                per_step[label].append(run["timing"]["Modify"][2] / steps)
    base = statistics.median(per_step["none"])
    return {label: statistics.median(values) - base for label, values in per_step.items()
            if label != "none"}, base


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=100000)
    parser.add_argument("--np", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--warmup", type=int, default=20)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    print(f"# {args.n} grains between two walls, {args.steps} steps; wall cost = Modify time "
          f"per step minus that without a wall (slowest rank), median of {args.rounds} rounds")
    print(f"{'ranks':>5} {'variant':>14} {'us/step':>10} {'ns/grain':>9} {'ratio':>6}")
    for nprocs in args.np:
        cost, base = measure(args.n, nprocs, args.steps, args.warmup, args.rounds)
        for ours, stock in PAIRS:
            for label in (ours, stock):
                ratio = f"{cost[ours] / cost[stock]:6.2f}" if label == ours else ""
                print(f"{nprocs:>5} {label:>14} {1e6 * cost[label]:>10.1f} "
                      f"{1e9 * cost[label] * nprocs / args.n:>9.1f} {ratio:>6}", flush=True)
        print(f"{nprocs:>5} {'(baseline)':>14} {1e6 * base:>10.1f}", flush=True)


if __name__ == "__main__":
    main()
