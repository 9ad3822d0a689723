#!/usr/bin/python3
"""Time per step against N and ranks, and compute voids/subcell next to it.

Runs bench/in.scaling for each N and rank count (and rounds of it), reads
LAMMPS' timing breakdown of the three timed runs (thermo every step: without
the compute, with it defined, with it in the thermo line) and prints medians:
ms per force step (loop time of the first run), the rate in atom-steps per
second, LAMMPS' memory estimate per atom, the step time with the compute
defined relative to without (its wider ghost shell), ms per voids evaluation
(extra Output time per step of the third run over the second, slowest rank)
and the ratio evaluation / force step.

    bench/scaling.py --n 1000 10000 100000 --np 1 2 --rounds 3
"""

import argparse
import os
import sys
import tempfile
from statistics import median

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import lammps_runs  # noqa: E402


def measure(n, phi, steps, nprocs):
    with tempfile.TemporaryDirectory() as folder:
        log = lammps_runs.run(["-in", os.path.join(ROOT, "bench/in.scaling"), "-var", "n", n,
                               "-var", "phi", phi, "-var", "steps", steps,
                               "-var", "potentials", os.path.join(ROOT, "potentials")],
                              folder, nprocs)
    # the last three runs: no compute, compute defined, compute evaluated every step
    plain, defined, evaluated = lammps_runs.runs(log)[-3:]
    return {"step_ms": 1e3 * plain["seconds"] / steps, "rate": n * steps / plain["seconds"],
            "bytes_per_atom": plain["mbytes"][1] * 1024**2 * nprocs / n,
            "ghost_shell": defined["seconds"] / plain["seconds"],
            "eval_ms": 1e3 * (evaluated["timing"]["Output"][2] - defined["timing"]["Output"][2])
            / steps}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, nargs="+", default=[1000, 10000, 100000])
    parser.add_argument("--np", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--phi", type=float, default=0.35)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    print(f"# model 4, phi {args.phi}, {args.steps} steps, medians of {args.rounds} rounds")
    print(f"{'grains':>8} {'ranks':>5} {'ms/step':>9} {'Matom-step/s':>12} {'bytes/atom':>10} "
          f"{'ghost shell':>11} {'ms/voids eval':>13} {'eval/step':>9}")
    for n in args.n:
        for nprocs in args.np:
            runs = [measure(n, args.phi, args.steps, nprocs) for _ in range(args.rounds)]
            value = {key: median(r[key] for r in runs) for key in runs[0]}
            ratio = median(r["eval_ms"] / r["step_ms"] for r in runs)
            print(f"{n:>8} {nprocs:>5} {value['step_ms']:>9.3f} {value['rate'] / 1e6:>12.2f} "
                  f"{value['bytes_per_atom']:>10.0f} {value['ghost_shell']:>11.2f} "
                  f"{value['eval_ms']:>13.3f} {ratio:>9.2f}",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
