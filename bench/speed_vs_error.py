#!/usr/bin/python3
"""Speed against error of the time step dt.

(a) Head-on collisions of two small grains at relative speed 0.1
    (bench/in.collision): contact time and restitution for each dt against a
    dt -> 0 reference (dt = 1e-5) and, without damping, against Hertz'
    analytic contact time; steps per contact.
(b) A small model 4 settling run (examples/settling/in.settle, fixed seed):
    phi_settled and f_v for each dt against the smallest dt, next to the
    wall time per simulated time unit; the scatter of phi_settled over seeds
    at the recommended dt says which errors are below the statistical noise.

Writes a table to stdout and the plot build/bench/speed_vs_error.png (--plot).

    bench/speed_vs_error.py --np 1
"""

import argparse
import math
import os
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import gc_analysis  # noqa: E402
import lammps_runs  # noqa: E402


def hertz_contact_time(v, kn=1000.0, m_eff=0.5, r_eff=0.25):
    """Undamped Hertz: t_c = 2 (delta_max / v) sqrt(pi) Gamma(7/5) / Gamma(9/10)."""
    stiffness = kn * math.sqrt(r_eff)
    delta_max = (5.0 * m_eff * v * v / (4.0 * stiffness)) ** 0.4
    return 2.0 * delta_max / v * math.sqrt(math.pi) * math.gamma(1.4) / math.gamma(0.9)


def collision(dt, v, damp, cohesion):
    """(contact time, restitution) of one collision, crossings interpolated."""
    with tempfile.TemporaryDirectory() as folder:
        args = ["-in", os.path.join(ROOT, "bench/in.collision"), "-var", "dt", repr(dt),
                "-var", "v", repr(v), "-var", "damp", repr(damp)]
        if cohesion:
            args += ["-var", "Fc", repr(cohesion[0]), "-var", "D", repr(cohesion[1])]
        lammps_runs.run(args, folder)
        data = np.loadtxt(os.path.join(folder, "collision.dat"))
    t, overlap, vrel = data[:, 0], data[:, 1], data[:, 2]
    touching = overlap > 0
    start = np.argmax(touching)
    end = start + np.argmin(touching[start:])
    if not touching.any() or end == start:
        return float("nan"), float("nan")

    def crossing(k):    # zero of the overlap between steps k-1 and k
        return t[k - 1] + (t[k] - t[k - 1]) * overlap[k - 1] / (overlap[k - 1] - overlap[k])

    return crossing(end) - crossing(start), -vrel[-1] / v


def settling(dt, seed, n, tau, hold, nprocs):
    """(phi_settled, f_v, wall seconds per simulated time unit)"""
    with tempfile.TemporaryDirectory() as folder:
        log = lammps_runs.run(
            ["-in", os.path.join(ROOT, "examples/settling/in.settle"),
             "-var", "potentials", os.path.join(ROOT, "potentials"), "-var", "model", "4",
             "-var", "n", n, "-var", "tau", repr(tau), "-var", "hold", repr(hold),
             "-var", "dt", repr(dt), "-var", "seed", seed, "-var", "nthermo", round(10 / dt)],
            folder, nprocs)
        settled = gc_analysis.read_table(os.path.join(folder, "settle.dat")).settled()
    longest = max(lammps_runs.runs(log), key=lambda run: run["steps"])
    return settled["phi"], settled["f_v"], longest["seconds"] / (longest["steps"] * dt)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--dt", type=float, nargs="+", default=[0.04, 0.02, 0.01, 0.005, 0.0025])
    parser.add_argument("--reference-dt", type=float, default=0.00125,
                        help="dt of the settling reference")
    parser.add_argument("--n", type=int, default=500)
    parser.add_argument("--tau", type=float, default=100.0)
    parser.add_argument("--hold", type=float, default=100.0)
    parser.add_argument("--seeds", type=int, nargs="+", default=[2231, 4466, 6697, 8928],
                        help="the first is the fixed seed; all give the scatter")
    parser.add_argument("--np", type=int, default=1)
    parser.add_argument("--plot", default=os.path.join(ROOT, "build/bench/speed_vs_error.png"))
    args = parser.parse_args()
    v = 0.1
    dts = sorted(args.dt, reverse=True)

    print(f"# (a) head-on collision, relative speed {v}, 2 grains d = 1, m = 1")
    cases = [("Hertz, no damping", 0.0, None), ("model 4 normal law", 200.0, (0.003, 0.01))]
    analytic = hertz_contact_time(v)
    errors = {}
    for label, damp, cohesion in cases:
        ref_tc, ref_e = collision(1e-5, v, damp, cohesion)
        print(f"# {label}: reference (dt 1e-5) t_c = {ref_tc:.6f}, e = {ref_e:.6f}" +
              (f"; Hertz analytic t_c = {analytic:.6f}" if damp == 0 else ""))
        print(f"{'dt':>8} {'steps/contact':>14} {'t_c':>10} {'err t_c':>9} {'e':>9} {'err e':>9}")
        for dt in dts:
            tc, e = collision(dt, v, damp, cohesion)
            errors.setdefault(label + ": contact time", []).append(abs(tc / ref_tc - 1))
            errors.setdefault(label + ": restitution", []).append(abs(e - ref_e))
            print(f"{dt:>8g} {tc / dt:>14.1f} {tc:>10.6f} {abs(tc / ref_tc - 1):>9.2e} "
                  f"{e:>9.6f} {abs(e - ref_e):>9.2e}", flush=True)

    print(f"# (b) model 4 settling, n {args.n}, tau_ramp {args.tau:g}, hold {args.hold:g}, "
          f"seed {args.seeds[0]}, {args.np} rank(s)")
    ref_phi, ref_fv, ref_wall = settling(args.reference_dt, args.seeds[0], args.n, args.tau,
                                         args.hold, args.np)
    print(f"# reference dt {args.reference_dt:g}: phi {ref_phi:.5f}, f_v {ref_fv:.5f}, "
          f"{ref_wall:.4f} s per time unit")
    print(f"{'dt':>8} {'phi':>9} {'err phi':>9} {'f_v':>9} {'err f_v':>9} {'s/time unit':>12}")
    walls = []
    for dt in dts:
        phi, f_v, wall = settling(dt, args.seeds[0], args.n, args.tau, args.hold, args.np)
        errors.setdefault("settling: phi", []).append(abs(phi - ref_phi))
        errors.setdefault("settling: f_v", []).append(abs(f_v - ref_fv))
        walls.append(wall)
        print(f"{dt:>8g} {phi:>9.5f} {abs(phi - ref_phi):>9.2e} {f_v:>9.5f} "
              f"{abs(f_v - ref_fv):>9.2e} {wall:>12.4f}", flush=True)
    recommended = 0.01 if 0.01 in dts else dts[len(dts) // 2]
    phis = [settling(recommended, seed, args.n, args.tau, args.hold, args.np)[0]
            for seed in args.seeds]
    scatter = float(np.std(phis, ddof=1))
    print(f"# seed scatter of phi at dt {recommended:g} over {len(phis)} seeds: {scatter:.2e} "
          f"(mean {np.mean(phis):.5f})")

    plot(dts, errors, walls, scatter, args.plot)
    print(f"# plot: {args.plot}")
    return 0


def plot(dts, errors, walls, scatter, path):
    """Errors against dt (zero errors are left out) and wall time against dt."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
    for label, values in errors.items():
        shown = np.asarray(values) > 0
        left.plot(np.asarray(dts)[shown], np.asarray(values)[shown], "o-", label=label)
    left.axhline(scatter, color="grey", ls=":", label="phi: seed scatter")
    left.set_xscale("log")
    left.set_yscale("log")
    left.set_xlabel("dt")
    left.set_ylabel("error (relative for t_c, absolute otherwise)")
    left.legend(fontsize="x-small")
    right.plot(dts, walls, "o-")
    right.set_xscale("log")
    right.set_yscale("log")
    right.set_xlabel("dt")
    right.set_ylabel("wall s per time unit (settling)")
    figure.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    figure.savefig(path, dpi=120)
    plt.close(figure)


if __name__ == "__main__":
    sys.exit(main())
