#!/usr/bin/python3
"""OpenMP threads against MPI ranks on one node: the main job and a throughput table.

Main job: examples/settling/in.settle as bin/settle runs it (model 4, N 2000,
push-off, ramp and hold), on 1 rank, 2 ranks (newton on and off) and 1 rank x
2 threads (-sf omp -pk omp 2).  The configurations follow different
trajectories (forces summed in another order), so the push-off may take a
different number of steps: the table gives the loop time of ramp and hold
(the same number of steps everywhere), the total loop time and the ratios
against the best 2-rank run, taken within each round.

Throughput: bench/in.threads (model 4 with the ramp barostat holding P_targ)
on the settled packing of the main job (2000 grains, kept in build/bench)
and on it replicated 2 x 2 x 2 (16000) and 4 x 4 x 4 (128000), in the same
configurations: atom-steps per second, LAMMPS' memory estimate per atom (all
ranks) and the parallel efficiency rate / (cores x rate on one core).

The configurations of a round run one after another, rounds repeat them, so
that a slow phase of the machine hits all of them alike; medians over the
rounds.  Run nothing else on the machine meanwhile.

    bench/threads.py --rounds 3                 # both parts
    bench/threads.py --part throughput --n 2000 16000
"""

import argparse
import pathlib
import shutil
import sys
import tempfile
from statistics import median

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import lammps_runs  # noqa: E402

POTENTIALS = ROOT / "potentials"
WORK = ROOT / "build" / "bench"

# label, MPI ranks, OpenMP threads per rank, newton
CONFIGS = [
    ("1 rank", 1, 1, "on"),
    ("2 ranks, newton on", 2, 1, "on"),
    ("2 ranks, newton off", 2, 1, "off"),
    ("1 rank x 2 threads", 1, 2, "on"),
]


def thread_args(nthreads):
    return ["-sf", "omp", "-pk", "omp", nthreads] if nthreads > 1 else []


def run_config(config, args, keep=None):
    """the runs of a LAMMPS log (lammps_runs.runs) of one configuration; keep(folder)
    may copy files from the run's folder before it goes"""
    _, nprocs, nthreads, newton = config
    with tempfile.TemporaryDirectory() as folder:
        log = lammps_runs.run(thread_args(nthreads) + ["-var", "newton", newton] + args, folder,
                              nprocs)
        if keep:
            keep(pathlib.Path(folder))
    return lammps_runs.runs(log)


SETTLED = WORK / "settled.2k.data"


def keep_settled(folder):
    if not SETTLED.exists():
        WORK.mkdir(parents=True, exist_ok=True)
        shutil.copy(folder / "settle.data", SETTLED)


def main_job(config, tau, hold):
    runs = run_config(config, ["-in", ROOT / "examples/settling/in.settle", "-var", "potentials",
                               POTENTIALS, "-var", "model", 4, "-var", "n", 2000, "-var", "tau",
                               tau, "-var", "hold", hold], keep_settled)
    # the push-off (ended by fix halt), ramp and hold, and a closing run 0
    ramp = max(runs[1:], key=lambda r: r["steps"])
    return {"ramp": ramp["seconds"], "total": sum(r["seconds"] for r in runs)}


def throughput(config, n, atom_steps):
    replicate = round((n / 2000) ** (1 / 3))
    if 2000 * replicate**3 != n:
        raise SystemExit(f"--n {n}: the settled packing of 2000 grains replicated r^3 times")
    if not SETTLED.exists():
        print(f"# preparing {SETTLED} (a main job)", flush=True)
        main_job(CONFIGS[0], 1000.0, 200.0)
    steps = max(100, round(atom_steps / n))
    run = run_config(config, ["-in", ROOT / "bench/in.threads", "-var", "data", SETTLED, "-var",
                              "replicate", replicate, "-var", "steps", steps, "-var",
                              "potentials", POTENTIALS])[-1]
    return {"rate": run["atoms"] * run["steps"] / run["seconds"], "steps": run["steps"],
            "bytes": run["mbytes"][1] * 1024**2 * run["procs"] / run["atoms"]}


def cores(config):
    return config[1] * config[2]


def print_main_job(results, rounds, tau, hold):
    print(f"# main job: model 4, N 2000, tau {tau}, hold {hold}; medians of {rounds} rounds; "
          "ratios: time of the best 2-rank run / this one, within each round")
    print(f"{'configuration':24s} {'ramp+hold s':>11s} {'total s':>8s} {'ratio ramp':>10s} "
          f"{'ratio total':>11s}")
    two_ranks = [c for c in CONFIGS if c[1] == 2]
    for config in CONFIGS:
        mine = results[config[0]]
        ramp = median(r["ramp"] for r in mine)
        total = median(r["total"] for r in mine)

        def ratio(key):
            return median(min(results[c[0]][k][key] for c in two_ranks) / mine[k][key]
                          for k in range(rounds))

        print(f"{config[0]:24s} {ramp:11.1f} {total:8.1f} {ratio('ramp'):9.2f}x "
              f"{ratio('total'):10.2f}x", flush=True)


def print_throughput(results, rounds, n):
    steps = results[CONFIGS[0][0]][0]["steps"]
    print(f"# throughput, N {n}: bench/in.threads, {steps} steps, medians of {rounds} rounds; "
          "efficiency: rate / (cores x rate of 1 rank), within each round")
    print(f"{'configuration':24s} {'Matom-step/s':>12s} {'steps/s':>8s} {'bytes/atom':>10s} "
          f"{'efficiency':>10s}")
    for config in CONFIGS:
        mine = results[config[0]]
        rate = median(r["rate"] for r in mine)
        memory = median(r["bytes"] for r in mine)
        efficiency = median(mine[k]["rate"] / (cores(config) * results[CONFIGS[0][0]][k]["rate"])
                            for k in range(rounds))
        print(f"{config[0]:24s} {rate / 1e6:12.3f} {rate / n:8.1f} {memory:10.0f} "
              f"{efficiency:10.2f}", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--part", choices=["both", "main-job", "throughput"], default="both")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--tau", type=float, default=1000.0, help="main job: ramp time")
    parser.add_argument("--hold", type=float, default=200.0, help="main job: hold time")
    parser.add_argument("--n", type=int, nargs="+", default=[2000, 16000, 128000],
                        help="throughput: grains (2000 r^3)")
    parser.add_argument("--atom-steps", type=float, default=1e7,
                        help="throughput: timed steps x grains (at least 100 steps)")
    args = parser.parse_args()

    if args.part in ("both", "main-job"):
        results = {config[0]: [] for config in CONFIGS}
        for _ in range(args.rounds):
            for config in CONFIGS:
                results[config[0]].append(main_job(config, args.tau, args.hold))
        print_main_job(results, args.rounds, args.tau, args.hold)
    if args.part in ("both", "throughput"):
        for n in args.n:
            results = {config[0]: [] for config in CONFIGS}
            for _ in range(args.rounds):
                for config in CONFIGS:
                    results[config[0]].append(throughput(config, n, args.atom_steps))
            print_throughput(results, args.rounds, n)
    return 0


if __name__ == "__main__":
    sys.exit(main())
