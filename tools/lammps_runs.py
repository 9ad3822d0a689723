"""Running the embedded LAMMPS from the package's scripts, and reading its logs.

One place for the command line (bin/lmp, behind a launcher such as mpirun for
more than one rank), the environment (Open MPI refuses to run as root unless
told) and the log lines that the benchmarks and tools read: loop times, the
timing breakdown and the memory estimate.  Standard library only.
"""

import os
import pathlib
import re
import shlex
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[1]
LMP = ROOT / "bin" / "lmp"
MPIRUN = "mpirun -np {np} --oversubscribe"


def environment():
    """The environment for LAMMPS runs: os.environ, plus Open MPI's consent to root."""
    env = dict(os.environ)
    if os.geteuid() == 0:
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return env


def command(args, nprocs=1, lmp=LMP, launcher=MPIRUN):
    """Command line of LAMMPS with arguments args; the launcher (with {np}) for nprocs > 1."""
    prefix = shlex.split(launcher.format(np=nprocs)) if nprocs > 1 else []
    return prefix + [str(lmp)] + [str(arg) for arg in args]


def run(args, folder, nprocs=1, log="log.lammps"):
    """Run LAMMPS in folder, output to the log file only; returns the log's text."""
    args = list(args) + ["-screen", "none", "-log", log]
    subprocess.run(command(args, nprocs), cwd=folder, env=environment(), check=True)
    return (pathlib.Path(folder) / log).read_text(encoding="utf-8")


_LOOP = re.compile(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")
_MEMORY = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+)")


def runs(text):
    """Every run of a LAMMPS log, in order, as a dict: seconds, procs, steps, atoms (its
    'Loop time' line); mbytes, the (min, avg, max) memory estimate per rank printed at its
    setup (None if none); timing, its breakdown {section: (min, avg, max, %total)} in
    seconds per rank (None after 'run ... post no'; None for the min and max of Other)."""
    found = []
    mbytes = None
    lines = text.splitlines()
    for k, line in enumerate(lines):
        m = _MEMORY.match(line)
        if m:
            mbytes = tuple(float(value) for value in m.groups())
            continue
        m = _LOOP.match(line)
        if m:
            found.append({"seconds": float(m[1]), "procs": int(m[2]), "steps": int(m[3]),
                          "atoms": int(m[4]), "mbytes": mbytes, "timing": None})
            mbytes = None
        elif line.startswith("Section |") and found:
            timing = {}
            for row in lines[k + 2:k + 8]:
                words = [word.strip() for word in row.split("|")]
                if len(words) == 6:
                    timing[words[0]] = tuple(float(words[c]) if words[c] else None
                                             for c in (1, 2, 3, 5))
            found[-1]["timing"] = timing
    return found
