"""Read the outputs of examples/settling and fit the settling law.

The settling example writes a table (``settle.dat``): a first comment line
with the run's settings as key-value pairs, a comment line naming the
columns, then one row per output step.  Its last step writes the void labels
of the settled packing with ``dump grid`` (``settle.voids.grid``).
"""

import math
import pathlib

import numpy as np

import lammps_runs

COLUMNS = ("time", "phi", "P_target", "P", "f_v", "N_dv", "N_structural", "largest")

# Nan & Hoy's fit of model 4 (DESIGN.md section 1)
PAPER_MODEL4 = {"phi_inf": 0.135, "A": 0.300, "B": 0.098, "tau_slow": 2.2e4}


class Table:
    """One run's output table: ``meta`` (settings) and one array per column."""

    def __init__(self, meta, columns, path=None):
        self.meta = meta
        self.columns = columns
        self.path = path

    def __getitem__(self, name):
        return self.columns[name]

    def __len__(self):
        return len(self.columns["time"])

    @property
    def tau_ramp(self):
        return float(self.meta["tau_ramp"])

    @property
    def model(self):
        return int(self.meta["model"])

    def settled(self):
        """The last row as a dict: phi_settled = phi(tau_ramp + hold)."""
        return {name: float(values[-1]) for name, values in self.columns.items()}

    def time_to(self, phi):
        """First time phi reaches the given value (linear between rows), nan if never."""
        values, times = self["phi"], self["time"]
        above = np.nonzero(values >= phi)[0]
        if len(above) == 0:
            return math.nan
        k = above[0]
        if k == 0:
            return float(times[0])
        share = (phi - values[k - 1]) / (values[k] - values[k - 1])
        return float(times[k - 1] + share * (times[k] - times[k - 1]))

    def complete(self):
        """True when the table reaches tau_ramp + hold."""
        end = self.tau_ramp + float(self.meta["hold"])
        return len(self) > 0 and self["time"][-1] >= end * (1.0 - 1e-9)


def parse_settings(line):
    """'# model 4 n 1000 tau_ramp 100' -> {'model': '4', 'n': '1000', ...}"""
    words = line.lstrip("#").split()
    if len(words) % 2:
        raise ValueError(f"settings line has an odd number of words: {line!r}")
    return dict(zip(words[0::2], words[1::2]))


def read_table(path):
    """Read a settle.dat table; a partly written last row is ignored.

    A run continued from a restart file appends rows from the restart's time
    on: they replace the rows of the first run from that time.
    """
    with open(path, encoding="utf-8") as handle:
        lines = handle.read().splitlines()
    if len(lines) < 2 or not lines[0].startswith("#") or not lines[1].startswith("#"):
        raise ValueError(f"{path}: not a settling table (two comment lines expected)")
    meta = parse_settings(lines[0])
    names = lines[1].lstrip("#").split()
    if tuple(names) != COLUMNS:
        raise ValueError(f"{path}: columns {names}, expected {list(COLUMNS)}")
    rows = []
    for line in lines[2:]:
        words = line.split()
        if len(words) == len(COLUMNS) and not line.startswith("#"):
            row = [float(word) for word in words]
            while rows and rows[-1][0] >= row[0]:
                rows.pop()
            rows.append(row)
    data = np.array(rows, dtype=float).reshape(-1, len(COLUMNS))
    return Table(meta, {name: data[:, k] for k, name in enumerate(COLUMNS)}, pathlib.Path(path))


def read_tap_columns(path):
    """The columns of an in.tap table by name, one row per tap in tap order:
    tap, time, phi (of the mean height), then, where the table has them,
    phi_bulk (of the bed's interior) and ke (per grain after the rest, in
    m g d).  A series continued from a restart file writes the taps after it
    again: the last row counts."""
    data = np.loadtxt(path, comments="#", ndmin=2)
    if data.shape[1] not in (3, 4, 5):
        raise ValueError(f"{path}: {data.shape[1]} columns, an in.tap table has 3 to 5 "
                         "(tap time phi [phi_bulk [ke]])")
    last = {int(row[0]): row for row in data}
    rows = np.array([last[tap] for tap in sorted(last)])
    names = ("tap", "time", "phi", "phi_bulk", "ke")[:data.shape[1]]
    return {name: rows[:, k] for k, name in enumerate(names)}


def read_taps(path, column="phi"):
    """(taps, time, values) of one column of an in.tap table (read_tap_columns):
    phi, phi_bulk or ke."""
    columns = read_tap_columns(path)
    if column not in ("phi", "phi_bulk", "ke") or column not in columns:
        raise ValueError(f"{path}: no column {column} (it has {' '.join(columns)})")
    return columns["tap"], columns["time"], columns[column]


def read_grid(path):
    """Read a 'dump grid' file of one per-subcell value.

    Returns (box, labels): box as [[lo, hi]] * 3 and labels as an integer
    array indexed [iz, iy, ix] (the dump lists subcells with x fastest).
    Only the last snapshot of the file is returned.
    """
    with open(path, encoding="utf-8") as handle:
        lines = handle.read().splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")]
    if not starts:
        raise ValueError(f"{path}: no 'ITEM: TIMESTEP' found")
    block = lines[starts[-1]:]
    box = size = first = None
    for k, line in enumerate(block):
        if line.startswith("ITEM: BOX BOUNDS"):
            box = [[float(v) for v in block[k + d].split()[:2]] for d in (1, 2, 3)]
        elif line.startswith("ITEM: GRID SIZE"):
            size = [int(v) for v in block[k + 1].split()]
        elif line.startswith("ITEM: GRID CELLS"):
            first = k + 1
            break
    if box is None or size is None or first is None:
        raise ValueError(f"{path}: box, grid size or cells missing")
    count = size[0] * size[1] * size[2]
    values = np.array([int(float(v)) for v in block[first:first + count]], dtype=np.int64)
    if len(values) != count:
        raise ValueError(f"{path}: {len(values)} cells, grid size says {count}")
    return box, values.reshape(size[2], size[1], size[0])


def hold_creep(table, multiples=(1, 2, 10, 100, 1000), decades=(1, 10, 100)):
    """How phi goes on rising in the hold, against log t (Nan and Hoy's Fig. 1a).

    Returns (points, rates): points [(m, phi(m tau_ramp))] for the multiples
    the run reaches (linear between rows); rates [(m, dphi/dlog10 t)] for the
    decades m tau_ramp to 10 m tau_ramp (m in decades) the run covers: the
    least-squares slope of phi against log10 t over its rows in that decade.
    """
    time, phi, tau = table["time"], table["phi"], table.tau_ramp
    end = time[-1] * (1.0 + 1e-9)
    points = [(m, float(np.interp(m * tau, time, phi))) for m in multiples if m * tau <= end]
    rates = []
    for m in decades:
        inside = (time >= m * tau) & (time <= 10 * m * tau * (1.0 + 1e-9))
        if 10 * m * tau <= end and np.count_nonzero(inside) >= 3:
            rates.append((m, float(np.polyfit(np.log10(time[inside]), phi[inside], 1)[0])))
    return points, rates


def void_sizes(labels):
    """{label: number of subcells} of every void in a label grid."""
    found, counts = np.unique(labels[labels >= 0], return_counts=True)
    return dict(zip(found.tolist(), counts.tolist()))


def read_spheres(path):
    """Box edges (lo, hi per axis), positions and diameters of a write_data file of spheres."""
    with open(path, encoding="utf-8") as handle:
        lines = handle.read().splitlines()
    box = [None, None, None]
    for line in lines:
        words = line.split()
        for axis, name in enumerate(("xlo", "ylo", "zlo")):
            if len(words) == 4 and words[2] == name:
                box[axis] = (float(words[0]), float(words[1]))
    starts = [k for k, line in enumerate(lines) if line.startswith("Atoms")]
    if None in box or not starts or "sphere" not in lines[starts[0]]:
        raise ValueError(f"{path}: box or 'Atoms # sphere' section missing")
    rows = []
    for line in lines[starts[0] + 2:]:
        if not line.strip():
            break
        rows.append([float(v) for v in line.split()[2:7]])   # diameter density x y z
    atoms = np.array(rows)
    return np.array(box), atoms[:, 2:5], atoms[:, 0]


def contact_overlaps(box, positions, diameters):
    """Overlaps r_i + r_j - |x_i - x_j| > 0 of all touching pairs in a periodic box."""
    from scipy.spatial import cKDTree
    lengths = box[:, 1] - box[:, 0]
    wrapped = np.mod(positions - box[:, 0], lengths)
    tree = cKDTree(wrapped, boxsize=lengths)
    pairs = tree.query_pairs(float(diameters.max()), output_type="ndarray")
    if len(pairs) == 0:
        return np.zeros(0)
    i, j = pairs[:, 0], pairs[:, 1]
    separation = wrapped[i] - wrapped[j]
    separation -= lengths * np.round(separation / lengths)
    overlap = 0.5 * (diameters[i] + diameters[j]) - np.linalg.norm(separation, axis=1)
    return overlap[overlap > 0]


def read_timing(path):
    """Shares (in %) of Pair, Neigh, Comm, Output, Modify, Other in the longest run of a log."""
    timed = [run for run in lammps_runs.runs(pathlib.Path(path).read_text(encoding="utf-8"))
             if run["timing"]]
    if not timed:
        raise ValueError(f"{path}: no timing breakdown")
    longest = max(timed, key=lambda run: run["steps"])
    return {name: values[3] for name, values in longest["timing"].items()}


def mean_and_error(values):
    """Mean and standard error of the mean (nan where there are too few values)."""
    values = list(values)
    if not values:
        return math.nan, math.nan
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, math.nan
    variance = sum((v - mean) ** 2 for v in values) / (len(values) - 1)
    return mean, math.sqrt(variance / len(values))


def settling_law(tau, phi_inf, amplitude, b, tau_slow):
    """phi_settled(tau) = phi_inf + A / (1 + B ln(1 + tau / tau_slow))"""
    return phi_inf + amplitude / (1.0 + b * np.log1p(np.asarray(tau, dtype=float) / tau_slow))


def paper_model4_law(tau):
    """Nan & Hoy's fit of their model 4: phi_settled at tau_ramp tau (array or number)."""
    law = PAPER_MODEL4
    return settling_law(tau, law["phi_inf"], law["A"], law["B"], law["tau_slow"])


def fit_settling(tau, phi, phi_inf=None, sigma=None):
    """Fit the settling law to phi_settled(tau_ramp), or to phi(taps) (Knight's
    law for tapping, the same form with A < 0: phi rises towards phi_inf).

    phi_inf=None fits it too; a number holds it fixed (the paper: 0.135).
    sigma: standard errors of phi (then the uncertainties are absolute;
    otherwise they are scaled by the scatter of the residuals).  tau_slow is
    fitted as log10(tau_slow) so that decades weigh alike.  Returns a dict of
    values and of standard errors (key + '_err'), the residual rms and the
    number of points; errors are inf where the data do not determine a value.
    """
    from scipy.optimize import curve_fit

    tau = np.asarray(tau, dtype=float)
    phi = np.asarray(phi, dtype=float)
    free_inf = phi_inf is None
    needed = 4 if free_inf else 3
    if len(tau) < needed:
        raise ValueError(f"the fit needs at least {needed} points, got {len(tau)}")

    def law(t, *p):
        inf = p[0] if free_inf else phi_inf
        a, b, log_slow = p[-3:]
        return settling_law(t, inf, a, b, 10.0**log_slow)

    # falling data (settling) start from A > 0 above phi_inf, rising data (tapping) below it
    rising = phi[np.argmax(tau)] > phi[np.argmin(tau)]
    inf_start = (min(phi.max() + 0.01, 1.0) if rising else max(phi.min() - 0.05, 0.0)) \
        if free_inf else phi_inf
    amplitude = phi[np.argmin(tau)] - inf_start
    start = [amplitude if abs(amplitude) > 1e-3 else math.copysign(1e-3, amplitude),
             0.1, math.log10(max(np.median(tau), 1e-3))]
    lower, upper = [-2.0 if rising else 0.0, 0.0, -3.0], [0.0 if rising else 2.0, 1e3, 12.0]
    if free_inf:
        start = [inf_start] + start
        lower, upper = [0.0] + lower, [1.0] + upper
    params, cov = curve_fit(law, tau, phi, p0=start, bounds=(lower, upper), sigma=sigma,
                            absolute_sigma=sigma is not None, maxfev=20000)
    errors = np.sqrt(np.clip(np.diag(cov), 0.0, np.inf))
    errors[~np.isfinite(errors)] = np.inf
    names = (["phi_inf"] if free_inf else []) + ["A", "B", "log10_tau_slow"]
    result = {name: float(v) for name, v in zip(names, params)}
    result.update({name + "_err": float(e) for name, e in zip(names, errors)})
    if not free_inf:
        result["phi_inf"], result["phi_inf_err"] = float(phi_inf), 0.0
    result["tau_slow"] = 10.0**result["log10_tau_slow"]
    result["tau_slow_err"] = result["tau_slow"] * math.log(10.0) * result["log10_tau_slow_err"]
    residual = phi - law(tau, *params)
    result["rms"] = float(np.sqrt(np.mean(residual**2)))
    result["points"] = len(tau)
    return result
