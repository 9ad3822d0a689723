#!/usr/bin/python3
"""compute voids/subcell: cost of one evaluation against one force step.

Runs bench/in.voids_cost for each N (and rounds of it), reads LAMMPS' timing
breakdown of the two timed runs (thermo every step, without and with the
compute) and prints medians: ms per force step (loop time of the first run per
step), ms per evaluation (extra Output time per step of the second run,
slowest rank) and their ratio.

    bench/voids_cost.py --n 1000 10000 100000 --np 1 --rounds 3
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile
from statistics import median

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def timings(log):
    """[(loop seconds, Output max seconds)] of every run in a log."""
    loops = [float(t) for t in re.findall(r"^Loop time of (\S+) on", log, re.M)]
    outputs = [float(t) for t in re.findall(r"^Output\s*\|\s*\S+\s*\|\s*\S+\s*\|\s*(\S+)", log,
                                            re.M)]
    return list(zip(loops, outputs))


def measure(n, phi, steps, nprocs):
    command = [os.path.join(ROOT, "bin/lmp"), "-in", os.path.join(ROOT, "bench/in.voids_cost"),
               "-var", "n", str(n), "-var", "phi", str(phi), "-var", "steps", str(steps),
               "-var", "potentials", os.path.join(ROOT, "potentials"), "-screen", "none"]
    if nprocs > 1:
        command = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + command
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    with tempfile.TemporaryDirectory() as folder:
        log = os.path.join(folder, "log.lammps")
        subprocess.run(command + ["-log", log], cwd=folder, env=env, check=True)
        with open(log, encoding="utf-8") as handle:
            runs = timings(handle.read())
    (loop_without, output_without), (_, output_with) = runs[-2], runs[-1]
    step_ms = 1e3 * loop_without / steps
    eval_ms = 1e3 * (output_with - output_without) / steps
    return step_ms, eval_ms


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, nargs="+", default=[1000, 10000, 100000])
    parser.add_argument("--phi", type=float, default=0.35)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--np", type=int, default=1)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    print(f"# phi {args.phi}, {args.steps} steps, {args.np} rank(s), medians of {args.rounds}")
    print(f"{'grains':>8} {'ms/force step':>14} {'ms/evaluation':>14} {'eval/step':>10}")
    for n in args.n:
        results = [measure(n, args.phi, args.steps, args.np) for _ in range(args.rounds)]
        step = median(r[0] for r in results)
        evaluation = median(r[1] for r in results)
        ratio = median(r[1] / r[0] for r in results)
        print(f"{n:>8} {step:>14.3f} {evaluation:>14.3f} {ratio:>10.2f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
