#!/usr/bin/python3
"""compute voids/subcell on 1 - 16 ranks: time per evaluation and merge traffic.

Runs the driver bench_void_merge (built with the tests, bench/void_merge.cpp)
for each packing and rank count: a dilute state (dilute:N, N grains at
random at packing fraction 0.05) and any data file (a settled packing).
Prints ms per evaluation (slowest rank), the merge's propagation rounds and
the largest bytes sent / received by one rank, and the bytes every rank
received in the allgather merge it replaced.  With --before FOLDER (a plugin
build folder holding granularcohesiveplugin.so of another version) the time
per evaluation of that build is printed next to it.

    bench/void_merge.py dilute:8000 build/long/m4-k3-n8000/.../settle.data \\
        --np 1 2 4 8 16 --before build/sq-before/plugin
"""

import argparse
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import lammps_runs  # noqa: E402


def driver(build, packing, nprocs, evals, plugin_folder, time_only):
    env = lammps_runs.environment()
    env["LAMMPS_PLUGIN_PATH"] = str(plugin_folder)
    env["LD_LIBRARY_PATH"] = str(build / "lammps")
    args = [packing, evals] + (["time-only"] if time_only else [])
    command = lammps_runs.command(args, nprocs, lmp=build / "plugin/unittest/bench_void_merge")
    out = subprocess.run(command, env=env, check=True, capture_output=True, text=True).stdout.split()
    return [float(v) for v in out]


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("packings", nargs="+", help="dilute:N or a data file")
    parser.add_argument("--np", type=int, nargs="+", default=[1, 2, 4, 8, 16])
    parser.add_argument("--evals", type=int, default=5)
    parser.add_argument("--build", type=pathlib.Path, default=ROOT / "build")
    parser.add_argument("--before", type=pathlib.Path, metavar="FOLDER")
    args = parser.parse_args()
    build = args.build.resolve()
    print(f"# {args.evals} evaluations; ms per evaluation (slowest rank); bytes per rank "
          "(largest over ranks); allgather: bytes every rank received in the old merge")
    print(f"{'packing':>24} {'ranks':>5} {'subcells':>9} {'ms':>8}"
          + (f" {'before ms':>9}" if args.before else "")
          + f" {'rounds':>6} {'sent B':>10} {'received B':>10} {'allgather B':>11}")
    for packing in args.packings:
        for nprocs in args.np:
            ranks, cells, _, ms, rounds, sent, received, old = driver(
                build, packing, nprocs, args.evals, build / "plugin", False)
            line = f"{pathlib.Path(packing).name:>24} {nprocs:>5} {cells:>9.0f} {ms:>8.2f}"
            if args.before:
                before = driver(build, packing, nprocs, args.evals, args.before.resolve(), True)
                line += f" {before[3]:>9.2f}"
            print(line + f" {rounds:>6.0f} {sent:>10.0f} {received:>10.0f} {old:>11.0f}",
                  flush=True)


if __name__ == "__main__":
    main()
