#!/usr/bin/python3
"""Throughput of pair granular/rognon against stock LAMMPS styles.

All variants run side by side in one LAMMPS input on the same packing (a data
file from in.prepare_packing), each from the same state: read_data, small
random velocities and spins, 100 warm-up steps, then the timed steps.  The
variants are repeated in rounds (all variants once per round), so that a slow
phase of the machine hits all of them alike.  The table gives medians over the
rounds: the loop rate, the Pair time per step (slowest rank), the ratios of
Pair and loop times against the matching stock styles (and against the same
variant with "simd no", one contact at a time), taken within each round, and
the memory per atom (LAMMPS' estimate: atoms, neighbor lists, contact history).

    bench/pair_throughput.py build/bench/packing.32k.data --steps 1000 --np 1 --rounds 3
"""

import argparse
import os
from statistics import median
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import lammps_runs  # noqa: E402

# label, pair and fix commands, labels of the stock styles to compare with
STOCK = [
    ("stock gran/hertz/history", "pair_style gran/hertz/history 1000 NULL 200 NULL 0.5 1\n"
     "pair_coeff * *", ()),
    ("stock granular: hertz", "pair_style granular\n"
     "pair_coeff * * hertz 1000 200 damping viscoelastic tangential linear_nohistory 0 0", ()),
    ("stock granular: + sliding", "pair_style granular\n"
     "pair_coeff * * hertz 1000 200 damping viscoelastic tangential linear_history 285.7 0.5 0.5",
     ()),
    ("stock granular: + rolling + twisting", "pair_style granular\n"
     "pair_coeff * * hertz 1000 200 damping viscoelastic tangential linear_history 285.7 0.5 0.5 "
     "rolling sds 285.7 0.5 0.5 twisting marshall", ()),
    ("stock granular: jkr + rolling + twisting", "pair_style granular\n"
     "pair_coeff * * jkr 1000 200 0.3 0.01 damping viscoelastic tangential linear_history "
     "285.7 0.5 0.5 rolling sds 285.7 0.5 0.5 twisting marshall", ()),
]
ROGNON = [
    ("rognon: hertz", "pair_style granular/rognon\npair_coeff * * kn 1000 damp 200",
     ("stock granular: hertz",)),
    ("rognon: + sliding", "pair_style granular/rognon\n"
     "pair_coeff * * kn 1000 damp 200 tangential 285.7 0.5 0.5",
     ("stock granular: + sliding", "stock gran/hertz/history")),
    ("rognon: + rolling + twisting", "pair_style granular/rognon\n"
     "pair_coeff * * kn 1000 damp 200 tangential 285.7 0.5 0.5\n"
     "fix roll all friction/rolling 285.7 0.5 0.5\nfix twist all friction/twisting marshall",
     ("stock granular: + rolling + twisting",)),
    ("rognon: + cohesion + rolling + twisting", "pair_style granular/rognon\n"
     "pair_coeff * * kn 1000 damp 200 cohesion 0.01 0.01 tangential 285.7 0.5 0.5\n"
     "fix roll all friction/rolling 285.7 0.5 0.5\nfix twist all friction/twisting marshall",
     ("stock granular: jkr + rolling + twisting",)),
]
# each also with touching pairs one at a time (simd no: the scalar path of the
# contact loop), which the SIMD blocks are compared with
SCALAR = [(label + ", simd no", pair.replace("granular/rognon", "granular/rognon simd no", 1),
           references) for label, pair, references in ROGNON]
VARIANTS = STOCK + [(label, pair, references + (label + ", simd no",))
                    for label, pair, references in ROGNON] + SCALAR


def make_input(data, steps, rounds, variants):
    lines = []
    for rnd in range(rounds):
        for label, pair, _ in variants:
            lines += variant_input(data, steps, rnd, label, pair)
    return "\n".join(lines) + "\n"


def chosen_variants(labels, with_references=True, scalar=True):
    """the variants named (all if none), with the styles they are compared with;
    scalar=False leaves out those with simd no"""
    if not scalar:
        return [v for v in chosen_variants(labels, with_references) if v not in SCALAR]
    if not labels:
        return VARIANTS
    unknown = set(labels) - {label for label, _, _ in VARIANTS}
    if unknown:
        raise SystemExit(f"unknown variants {sorted(unknown)}")
    wanted = set(labels)
    if with_references:
        wanted |= {ref for label, _, refs in VARIANTS if label in labels for ref in refs}
    return [variant for variant in VARIANTS if variant[0] in wanted]


def initial_state(data, pair, skin=None):
    """input lines: the packing with small random velocities and spins, the pair, nve/sphere"""
    neighbor = [f"neighbor {skin} bin"] if skin is not None else []
    return [
        "units lj", "atom_style sphere", "atom_modify map array", "comm_modify vel yes",
        f"read_data {data}", *neighbor, pair, "velocity all create 1e-4 8271 loop geom",
        "variable wx atom 0.01*sin(17.0*x+3.0*y)", "set group all omega v_wx v_wx v_wx",
        "fix integrate all nve/sphere", "timestep 0.005", "thermo 0"
    ]


def variant_input(data, steps, rnd, label, pair):
    return (["clear", f'print "VARIANT {rnd} {label}"'] + initial_state(data, pair)
            + ["run 100 post no", f"run {steps}"])


def parse(log):
    """{(round, label): the timed run of that variant (lammps_runs.runs)}"""
    results = {}
    for chunk in log.split("\nVARIANT ")[1:]:
        heading, text = chunk.split("\n", 1)
        rnd, label = heading.strip().split(" ", 1)
        results[(int(rnd), label)] = lammps_runs.runs(text)[-1]
    return results


def pair_time(run):
    """Pair seconds of the slowest rank"""
    return run["timing"]["Pair"][2]


def loop_time(run):
    """loop seconds"""
    return run["seconds"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data")
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--np", type=int, default=1)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--variants", nargs="+", metavar="LABEL",
                        help="only these (and the stock styles they are compared with)")
    parser.add_argument("--no-scalar", action="store_true",
                        help="leave out the variants with simd no (for a build older than it)")
    parser.add_argument("--log", help="LAMMPS log (default build/bench/log.pair_throughput.npN)")
    args = parser.parse_args()
    variants = chosen_variants(args.variants, scalar=not args.no_scalar)

    work = os.path.join(ROOT, "build", "bench")
    os.makedirs(work, exist_ok=True)
    infile = os.path.join(work, "in.pair_throughput")
    with open(infile, "w") as f:
        f.write(make_input(os.path.abspath(args.data), args.steps, args.rounds, variants))
    log = args.log or os.path.join(work, f"log.pair_throughput.np{args.np}")
    subprocess.run(lammps_runs.command(["-in", infile, "-log", log, "-screen", "none"], args.np),
                   check=True, env=lammps_runs.environment())
    with open(log, encoding="utf-8") as f:
        results = parse(f.read())

    print(f"# {args.steps} steps, {args.np} rank(s), {args.rounds} rounds, "
          f"data {os.path.basename(args.data)}, medians over the rounds")
    print(f"{'variant':48s} {'Matom-step/s':>12s} {'Pair us/step':>12s} {'bytes/atom':>10s}  "
          "time of the compared style / this one: Pair, loop")
    for label, _, references in variants:
        runs = [results[(rnd, label)] for rnd in range(args.rounds)]
        rate = median([r["atoms"] * r["steps"] / r["seconds"] / 1e6 for r in runs])
        pair = median([pair_time(r) / r["steps"] * 1e6 for r in runs])
        # ratios taken within each round, then the median
        def ratio(reference, time):
            return median([time(results[(rnd, reference)]) / time(results[(rnd, label)])
                           for rnd in range(args.rounds)])

        ratios = [f"{ratio(ref, pair_time):.2f}x, {ratio(ref, loop_time):.2f}x {ref}"
                  for ref in references if ref in {v[0] for v in variants}]
        # LAMMPS' own estimate (atoms, neighbor lists, history), all ranks
        memory = median([r["mbytes"][1] * 1024**2 * r["procs"] / r["atoms"] for r in runs])
        print(f"{label:48s} {rate:12.2f} {pair:12.1f} {memory:10.0f}  {'; '.join(ratios)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
