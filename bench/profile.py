#!/usr/bin/python3
"""Instruction and cache profile of the contact loops, per contact and per neighbor.

Every variant of pair_throughput.py (or those named with --variants) runs on
the benchmark packing under callgrind (valgrind --tool=callgrind
--cache-sim=yes --branch-sim=yes), which counts events only inside the pair
style's compute() and what it calls: instructions (Ir), data reads and writes
(Dr, Dw), first-level and last-level data cache misses (D1mr + D1mw, DLmr +
DLmw) and mispredicted conditional branches (Bcm).  A run of 1 + STEPS steps
minus a run of 1 step gives the events of STEPS plain force steps (the setup
and the last step of a run also tally energy and virial).  Each variant runs at two
neighbor skins: the touching pairs are the same, the non-touching neighbors
differ, so that

    events per step = c_touch * touching pairs + c_gap * non-touching neighbors

gives c_gap (the cost of a neighbor that is not in contact) from the difference
and c_touch (a contact, including its share of the per-grain loop overhead)
from the rest.  The neighbor and contact counts come from the same input run
natively (LAMMPS' neighbor total, compute contact/atom).  Callgrind simulates
two cache levels, by default those of the development machine's AMD EPYC (Zen 5:
48 KiB 12-way L1 data cache, 32 MiB 16-way L3 as the last level; the virtual
machine reports a 512 MiB L3, which would hide every miss); its counts do not
depend on the machine's load, so this benchmark may share the cores.

    bench/profile.py build/bench/packing.32k.data --steps 5
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import lammps_runs  # noqa: E402
import pair_throughput  # noqa: E402

EVENTS = ("Ir", "Dr", "Dw", "D1m", "DLm", "Bcm")
# callgrind collects inside the pair style's compute(): stock styles and ours
COLLECT = "*Pair*::compute(int, int)"


def variant_input(data, pair, steps, skin, counts):
    lines = pair_throughput.initial_state(data, pair, skin) + [f"run {steps} post no"]
    if counts:
        lines += ["compute z all contact/atom", "compute zsum all reduce sum c_z",
                  "thermo_style custom step c_zsum", "run 0",
                  'print "CONTACTS $(c_zsum/2.0)"']
    return "\n".join(lines) + "\n"


def counts(data, pair, steps, skin):
    """(touching pairs, neighbors of the half list) after the steps"""
    with tempfile.TemporaryDirectory() as folder:
        infile = os.path.join(folder, "in.counts")
        with open(infile, "w", encoding="utf-8") as handle:
            handle.write(variant_input(data, pair, steps, skin, counts=True))
        log = lammps_runs.run(["-in", infile], folder)
    contacts = float(re.search(r"^CONTACTS (\S+)", log, re.M)[1])
    neighbors = int(re.findall(r"^Total # of neighbors = (\d+)", log, re.M)[-1])
    return contacts, neighbors


def callgrind(data, pair, steps, skin, caches):
    """events inside the pair's compute() in a run of STEPS steps (and its setup)"""
    with tempfile.TemporaryDirectory() as folder:
        infile = os.path.join(folder, "in.profile")
        with open(infile, "w", encoding="utf-8") as handle:
            handle.write(variant_input(data, pair, steps, skin, counts=False))
        # bin/lmp is a script that execs LAMMPS: follow it, keep LAMMPS' output
        command = ["valgrind", "--tool=callgrind", "--cache-sim=yes", "--branch-sim=yes",
                   f"--D1={caches[0]}", f"--LL={caches[1]}",
                   "--trace-children=yes", "--trace-children-skip=*orted*,*dirname*",
                   f"--toggle-collect={COLLECT}",
                   "--callgrind-out-file=callgrind.out.%p"]
        command += lammps_runs.command(["-in", infile, "-screen", "none", "-log", "none"])
        subprocess.run(command, cwd=folder, env=lammps_runs.environment(), check=True,
                       capture_output=True)
        outputs = []
        for name in os.listdir(folder):
            if name.startswith("callgrind.out."):
                with open(os.path.join(folder, name), encoding="utf-8") as handle:
                    outputs.append(handle.read())
        text = next(out for out in outputs if re.search(r"^cmd:\s+\S*/lmp ", out, re.M))
    names = re.search(r"^events: (.*)$", text, re.M)[1].split()
    totals = re.search(r"^(?:summary|totals): (.*)$", text, re.M)[1].split()
    raw = dict(zip(names, (float(value) for value in totals)))
    raw.setdefault("Bcm", 0.0)
    events = {"Ir": raw["Ir"], "Dr": raw["Dr"], "Dw": raw["Dw"],
              "D1m": raw["D1mr"] + raw["D1mw"], "DLm": raw["DLmr"] + raw["DLmw"],
              "Bcm": raw["Bcm"]}
    return events


def per_step(data, pair, steps, skin, caches):
    """events of one plain force step: (1 + steps) steps minus 1 step"""
    long_run = callgrind(data, pair, 1 + steps, skin, caches)
    short_run = callgrind(data, pair, 1, skin, caches)
    return {name: (long_run[name] - short_run[name]) / steps for name in EVENTS}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("data")
    parser.add_argument("--steps", type=int, default=5)
    parser.add_argument("--skins", type=float, nargs=2, default=[0.1, 0.3])
    parser.add_argument("--variants", nargs="+", help="labels of pair_throughput.VARIANTS")
    parser.add_argument("--D1", default="49152,12,64", help="size,associativity,line of L1d")
    parser.add_argument("--LL", default="33554432,16,64", help="the same of the last level")
    args = parser.parse_args()
    data = os.path.abspath(args.data)
    chosen = pair_throughput.chosen_variants(args.variants, with_references=False)
    with open(data, encoding="utf-8") as handle:
        natoms = int(re.search(r"(\d+) atoms", handle.read(4096))[1])

    print(f"# callgrind, {args.steps} plain steps, skins {args.skins[0]:g} and "
          f"{args.skins[1]:g}, D1 {args.D1}, LL {args.LL}; events per touching contact and "
          "per non-touching neighbor; neighbors per grain of the half list at the larger skin")
    print(f"{'variant':42s} {'contacts/grain':>14s} {'neigh/grain':>11s} "
          + " ".join(f"{'touch ' + e:>10s}" for e in EVENTS) + " "
          + " ".join(f"{'gap ' + e:>8s}" for e in EVENTS))
    for label, pair, _ in chosen:
        rows = []
        for skin in args.skins:
            contacts, neighbors = counts(data, pair, 1 + args.steps, skin)
            events = per_step(data, pair, args.steps, skin, (args.D1, args.LL))
            rows.append((contacts, neighbors, events))
        (contacts, n_small, small), (_, n_large, large) = rows
        gap = {e: (large[e] - small[e]) / (n_large - n_small) for e in EVENTS}
        touch = {e: (small[e] - gap[e] * (n_small - contacts)) / contacts for e in EVENTS}
        print(f"{label:42s} {2 * contacts / natoms:14.2f} {n_large / natoms:11.2f} "
              + " ".join(f"{touch[e]:10.1f}" for e in EVENTS) + " "
              + " ".join(f"{gap[e]:8.2f}" for e in EVENTS), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
