#!/usr/bin/python3
"""Time and memory of compute structure/factor against grid size and ranks.

For each grid and rank count, one LAMMPS run on an ideal gas of --n points
(pair_style zero, so a step costs next to nothing): a run without the
compute, then --evals steps that evaluate it every step (thermo 1).  Time per
evaluation = loop time of those steps minus the same steps without the
compute, over --evals; memory = growth of LAMMPS' per-rank estimate (max over
ranks) once the compute has been evaluated.  With --builds LABEL=FOLDER
(GC_BUILD folders, see bin/lmp) it runs each build and reports the largest
relative difference of S(q) from the first build's on the same input.

    bench/structure_factor.py --grid 64 128 256 --np 1 2 4 8 \\
        --builds before=build/sq-before after=build
"""

import argparse
import os
import pathlib
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import lammps_runs  # noqa: E402

INPUT = """units lj
atom_style sphere
region box block 0 {side} 0 {side} 0 {side}
create_box 1 box
create_atoms 1 random {n} 4711 NULL
pair_style zero 1.0
pair_coeff * *
thermo_style custom step
run {evals}
compute sq all structure/factor grid {grid}
thermo_style custom step c_sq[1][2]
thermo 1
run {evals}
fix out all ave/time 1 1 1 c_sq[*] mode vector file sq.dat format " %.15g"
run 0
"""


def read_shells(path):
    rows = [line.split() for line in path.read_text().splitlines()
            if line and not line.startswith("#")]
    return [float(row[2]) for row in rows if len(row) == 4]


def measure(build, grid, nprocs, n, evals):
    with tempfile.TemporaryDirectory() as folder:
        path = pathlib.Path(folder)
        (path / "in.sq").write_text(INPUT.format(side=round(n ** (1 / 3)), n=n, grid=grid,
                                                 evals=evals))
        saved = os.environ.get("GC_BUILD")
        os.environ["GC_BUILD"] = str(build)
        try:
            log = lammps_runs.run(["-in", "in.sq"], folder, nprocs)
        finally:
            if saved is None:
                del os.environ["GC_BUILD"]
            else:
                os.environ["GC_BUILD"] = saved
        plain, evaluated = lammps_runs.runs(log)[:2]
        last = lammps_runs.runs(log)[2]
        return {"ms": 1e3 * (evaluated["seconds"] - plain["seconds"]) / evals,
                "mib": last["mbytes"][2] - plain["mbytes"][2],
                "shells": read_shells(path / "sq.dat")}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--grid", type=int, nargs="+", default=[64, 128, 256])
    parser.add_argument("--np", type=int, nargs="+", default=[1, 2, 4, 8])
    parser.add_argument("--n", type=int, default=32768)
    parser.add_argument("--evals", type=int, default=5)
    parser.add_argument("--builds", nargs="+", default=[f"this={ROOT / 'build'}"],
                        metavar="LABEL=FOLDER")
    args = parser.parse_args()
    builds = []
    for item in args.builds:
        label, sep, folder = item.partition("=")
        if not sep or not label or not folder:
            parser.error(f"--builds takes LABEL=FOLDER, got '{item}'")
        builds.append((label, pathlib.Path(folder).resolve()))

    print(f"# ideal gas of {args.n} points, {args.evals} evaluations; ms per evaluation, "
          f"MiB per rank (max), largest |S/S_{builds[0][0]} - 1|")
    print(f"{'grid':>5} {'ranks':>5}" + "".join(f" {label + ' ms':>12} {label + ' MiB':>12}"
                                              for label, _ in builds) + f" {'max diff':>9}")
    for grid in args.grid:
        for nprocs in args.np:
            results = [measure(folder, grid, nprocs, args.n, args.evals) for _, folder in builds]
            reference = results[0]["shells"]
            diff = max(abs(s / r - 1.0) for result in results[1:]
                       for s, r in zip(result["shells"], reference) if r > 0) \
                if len(results) > 1 else 0.0
            print(f"{grid:>5} {nprocs:>5}" + "".join(f" {r['ms']:>12.1f} {r['mib']:>12.1f}"
                                                      for r in results) + f" {diff:>9.1e}",
                  flush=True)


if __name__ == "__main__":
    main()
