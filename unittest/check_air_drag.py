#!/usr/bin/python3
"""Check a pour of in.pour with -var air_drag gamma: under gravity g and the
drag -gamma v a grain of mass m comes to its terminal speed m g / gamma within
a few 1 / gamma (fix pour inserts grains at the speed of a free fall from the
top of its region), so after the last insertion and 5 / gamma the kinetic
energy per grain of the table (column 3) stays below that of the heaviest
grain at its terminal speed, m (m g / gamma)^2 / 2; and while most grains
fall it is a fair share of it (without the drag a grain falling the box's
height is ten times faster; a drag ten times too strong is ten times
slower)."""

import sys

import numpy as np


def check(path, g, gamma, d_max):
    rows = np.loadtxt(path, ndmin=2)
    inserted = np.nonzero(np.diff(rows[:, 1]) > 0)[0]
    last_insertion = rows[inserted[-1] + 1, 0] if len(inserted) else rows[0, 0]
    rows = rows[rows[:, 0] >= last_insertion + 5.0 / gamma]
    assert len(rows) >= 2, f"{path}: no rows after the insertions and 5 / gamma"
    m_max = d_max**3  # density 6 / pi: a grain of diameter 1 has mass 1
    bound = 0.5 * m_max * (m_max * g / gamma)**2
    largest = rows[:, 2].max()
    assert largest <= bound * (1.0 + 1e-6), \
        f"ke per grain {largest} above the terminal-speed bound {bound}"
    assert largest >= 0.2 * bound, \
        f"ke per grain at most {largest}: the grains fall far slower than m g / gamma ({bound})"
    print(f"{path}: largest ke per grain {largest:.4g}, terminal-speed bound {bound:.4g}")


if __name__ == "__main__":
    check(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]))
