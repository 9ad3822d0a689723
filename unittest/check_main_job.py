#!/usr/bin/python3
"""Check the outputs of the main job (bin/settle) in a folder: they exist,
agree with each other and are physically sane."""

import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "tools"))
import gc_analysis  # noqa: E402


def check(folder):
    log = (folder / "log.settle").read_text()
    found = re.search(r"^settled: model (\d) n (\d+) tau_ramp (\S+) phi = (\S+) f_v = (\S+) "
                      r"N_dv = (\d+) structural voids = (\d+) largest = (\d+)$", log, re.M)
    assert found, "no 'settled:' line in log.settle"
    phi, f_v = float(found[4]), float(found[5])
    n_dv, structural, largest = (int(found[k]) for k in (6, 7, 8))
    assert 0.2 < phi < 0.75, f"phi_settled {phi} out of range"
    assert 0.0 <= f_v < 0.5 and structural <= n_dv and (n_dv == 0) == (largest == 0)

    table = gc_analysis.read_table(folder / "settle.dat")
    assert table.complete(), "settle.dat stops before tau_ramp + hold"
    settled = table.settled()
    assert abs(settled["phi"] - phi) < 1e-4 and abs(settled["f_v"] - f_v) < 1e-4
    assert abs(settled["P"] / settled["P_target"] - 1.0) < 0.1, "pressure not held at target"
    assert table["phi"][0] < 0.06 and table["phi"][-1] > 4 * table["phi"][0]

    _, labels = gc_analysis.read_grid(folder / "settle.voids.grid")
    sizes = gc_analysis.void_sizes(labels)
    assert len(sizes) == n_dv, f"{len(sizes)} voids in the grid, {n_dv} in the log"
    assert abs(sum(sizes.values()) / labels.size - f_v) < 1e-4
    assert max(sizes.values(), default=0) == largest
    assert sum(size >= 10 for size in sizes.values()) == structural

    for name in ("settling.png", "voids.png"):
        assert (folder / name).stat().st_size > 5000, f"{name} missing or empty"
    print(f"main job outputs agree: phi {phi}, f_v {f_v}, N_dv {n_dv}, structural {structural}")


if __name__ == "__main__":
    check(pathlib.Path(sys.argv[1]))
