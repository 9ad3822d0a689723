#!/usr/bin/python3
"""Check one drop tap of in.tap on a lone grain far above the floor.  In the
lab the grain falls freely all the time, so in the cylinder's frame (no
gravity in the fall of t_f = sqrt(2 h / g), then the stop's impulse
sqrt(2 g h) and g until the end of the tap at time T) it must fall at g T as
well: a stop's pulse of the wrong size, or gravity left on in the fall, is
off by far more than the tolerance.  Its kinetic energy per m g d (m = d = 1)
is then g T^2 / 2."""

import sys

import numpy as np


def check(path, g):
    rows = np.loadtxt(path, ndmin=2)
    before, after = rows[rows[:, 0] == 0][0], rows[rows[:, 0] == 1][0]
    assert before[4] == 0.0, f"the grain moved before the tap: ke {before[4]}"
    expected = g * after[1]**2 / 2.0
    # the fall and the stop are whole time steps (dt / t of each); ke has 4 digits
    assert abs(after[4] - expected) <= 2e-3 * expected, \
        f"ke {after[4]} after the drop, expected {expected}"
    print(f"{path}: ke {after[4]:.6g} after one drop tap (expected {expected:.6g})")


if __name__ == "__main__":
    check(sys.argv[1], float(sys.argv[2]))
