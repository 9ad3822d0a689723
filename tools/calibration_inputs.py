"""The two input files of tools/calibrate.py, the targets and the search space: reading
them with errors that name the file, line and value, and the point a model's runs take."""

import math
import pathlib
import shlex
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import sweep  # noqa: E402

ROOT = sweep.ROOT
QUANTITIES = ("phi", "f_v", "N_structural")     # what a target may fix
SIGNIFICANT = 4                                   # digits of a value a trial uses


class InputError(ValueError):
    """Bad targets or space file: the message names the file, line and value."""


def known_variables():
    """The variables of in.settle and of every parameter set: what --var may set."""
    names = set()
    files = [ROOT / "examples/settling/in.settle", *sorted((ROOT / "potentials").glob("*.mod"))]
    for path in files:
        for line in path.read_text(encoding="utf-8").splitlines():
            words = line.split()
            if len(words) >= 3 and words[0] == "variable":
                names.add(words[1])
    return names - {"model", "tau", "seed", "n"}


def existing_models():
    """The model numbers of potentials/nan_hoy_model*.mod."""
    return sorted(int(p.stem[len("nan_hoy_model"):]) for p in
                  (ROOT / "potentials").glob("nan_hoy_model*.mod"))


def file_lines(path):
    """(line number, words) of the lines of a whitespace table with shell quoting and
    '#' comments, blank lines skipped."""
    try:
        text = pathlib.Path(path).read_text(encoding="utf-8")
    except OSError as error:
        raise InputError(f"{path}: cannot be read ({error.strerror})") from None
    lines = []
    for number, line in enumerate(text.splitlines(), 1):
        try:
            words = shlex.split(line, comments=True)
        except ValueError as error:
            raise InputError(f"{path} line {number}: {error}: {line.strip()!r}") from None
        if words:
            lines.append((number, words))
    return lines


def number(word, where, what):
    try:
        value = float(word)
    except ValueError:
        raise InputError(f"{where}: {what} must be a number, got {word!r}") from None
    if not math.isfinite(value):
        raise InputError(f"{where}: {what} must be finite, got {word!r}")
    return value


class Target:
    """One target: a model, a ramp time and the values (with tolerances) it should give."""

    def __init__(self, model, tau, goals):
        self.model, self.tau, self.goals = model, tau, goals   # goals: {quantity: (value, tol)}

    @property
    def key(self):
        return f"m{self.model}_tau{sweep.canonical(self.tau)}"

    def distance(self, values):
        """Largest |value - goal| / tol of this target's quantities."""
        return max(abs(values[q] - goal) / tol for q, (goal, tol) in self.goals.items())


def read_targets(path):
    lines = file_lines(path)
    if not lines:
        raise InputError(f"{path}: no targets (a header 'model tau phi tol', then one a line)")
    header_line, header = lines[0]
    required = ["model", "tau", "phi", "tol"]
    optional = {q: f"tol_{q}" for q in QUANTITIES[1:]}
    if header[:4] != required:
        raise InputError(f"{path} line {header_line}: the header must begin 'model tau phi tol', "
                         f"got {' '.join(header)!r}")
    rest = header[4:]
    for k in range(0, len(rest), 2):
        if rest[k] not in optional or rest[k + 1:k + 2] != [optional.get(rest[k])]:
            raise InputError(f"{path} line {header_line}: optional columns come in pairs "
                             f"{' '.join(f'{q} {t}' for q, t in optional.items())}, got "
                             f"{' '.join(rest[k:k + 2])!r}")
    models = existing_models()
    targets = []
    for line, words in lines[1:]:
        where = f"{path} line {line}"
        if len(words) != len(header):
            raise InputError(f"{where}: {len(words)} values, the header names {len(header)}: "
                             f"{' '.join(words)!r}")
        row = dict(zip(header, words))
        if not row["model"].isdigit() or int(row["model"]) not in models:
            raise InputError(f"{where}: model {row['model']!r} does not exist (potentials/ has "
                             f"models {', '.join(map(str, models))})")
        tau = number(row["tau"], where, "tau")
        if tau <= 0:
            raise InputError(f"{where}: tau must be positive, got {row['tau']!r}")
        goals = {}
        for quantity, tol_name in [("phi", "tol"), *optional.items()]:
            if quantity not in row or row[quantity] == "-":
                continue
            goal = number(row[quantity], where, quantity)
            tol = number(row[tol_name], where, tol_name)
            if tol <= 0:
                raise InputError(f"{where}: {tol_name} must be positive, got {row[tol_name]!r}")
            if quantity == "phi" and not 0 < goal < 1:
                raise InputError(f"{where}: phi must lie in (0, 1), got {row['phi']!r}")
            goals[quantity] = (goal, tol)
        target = Target(int(row["model"]), tau, goals)
        if any(t.key == target.key for t in targets):
            raise InputError(f"{where}: a second target for model {target.model} at tau "
                             f"{row['tau']}")
        targets.append(target)
    if not targets:
        raise InputError(f"{path}: a header but no targets")
    # cheapest ramp first: the long ones are run only for trials still promising
    return sorted(targets, key=lambda t: (t.tau, t.model))


def rounded(value, low, high):
    """value to SIGNIFICANT digits, inside [low, high]."""
    return min(high, max(low, float(f"{value:.{SIGNIFICANT}g}")))


class Parameter:
    """One variable of the search space."""

    def __init__(self, name, choices=None, low=None, high=None, log=False, alt=None,
                 template="{}"):
        self.name, self.choices, self.low, self.high = name, choices, low, high
        self.log, self.alt, self.template = log, alt, template
        variable, _, model = name.partition("@")
        self.variable = variable                        # what in.settle is given
        self.model = int(model) if model else None      # NAME@M: model M's runs alone

    def applies_to(self, model):
        return self.model is None or self.model == model

    @property
    def switch(self):
        """The categorical parameter that chooses between the 'or' value and the range."""
        return f"{self.name}:or"

    def suggest(self, trial):
        """The variable's value in a trial, as -var text."""
        if self.choices is not None:
            return trial.suggest_categorical(self.name, self.choices)
        if self.alt is not None and trial.suggest_categorical(self.switch, [False, True]):
            return self.alt
        value = rounded(trial.suggest_float(self.name, self.low, self.high, log=self.log),
                        self.low, self.high)
        return self.template.format(sweep.canonical(value))

    def params(self, text):
        """The Optuna parameters that give the value text (a row of trials.tsv)."""
        if self.choices is not None:
            return {self.name: text}
        if self.alt is not None and text == self.alt:
            return {self.switch: True}
        prefix, _, suffix = self.template.partition("{}")
        if not (text.startswith(prefix) and text.endswith(suffix)):
            raise InputError(f"{self.name}: {text!r} is not of the form {self.template!r}")
        value = float(text[len(prefix):len(text) - len(suffix)])
        return {**({self.switch: False} if self.alt is not None else {}), self.name: value}

    def distributions(self):
        import optuna
        if self.choices is not None:
            return {self.name: optuna.distributions.CategoricalDistribution(self.choices)}
        found = {self.name: optuna.distributions.FloatDistribution(self.low, self.high,
                                                                   log=self.log)}
        if self.alt is not None:
            found[self.switch] = optuna.distributions.CategoricalDistribution([False, True])
        return found


def read_space(path):
    known, models = known_variables(), existing_models()
    parameters = []
    for line, words in file_lines(path):
        where = f"{path} line {line}"
        if words[0] == "name" and not parameters:
            continue                                            # the header
        name = words[0]
        variable, at, model = name.partition("@")
        if variable not in known:
            raise InputError(f"{where}: unknown variable {variable!r}: not a variable of "
                             "examples/settling/in.settle or potentials/*.mod (model, tau, seed "
                             "and n are set by the targets and options)")
        if at and (not model.isdigit() or int(model) not in models):
            raise InputError(f"{where}: {name}: model {model!r} does not exist (potentials/ "
                             f"has models {', '.join(map(str, models))})")
        if any(p.name == name for p in parameters):
            raise InputError(f"{where}: {name} is given twice")
        both = [p.name for p in parameters if p.variable == variable and
                (p.model is None or not at)]
        if both:
            raise InputError(f"{where}: {name} and {both[0]} would both set {variable} "
                             "for one model")
        if len(words) >= 2 and words[1] == "choice":
            if len(words) < 3:
                raise InputError(f"{where}: {name} choice lists no values")
            parameters.append(Parameter(name, choices=words[2:]))
            continue
        if len(words) < 4:
            raise InputError(f"{where}: expected 'name low high log|linear [or VALUE] "
                             f"[as TEXT]' or 'name choice V1 V2 ...', got {' '.join(words)!r}")
        low, high = number(words[1], where, "low"), number(words[2], where, "high")
        scale = words[3]
        if scale not in ("log", "linear"):
            raise InputError(f"{where}: scale must be log or linear, got {scale!r}")
        if low >= high:
            raise InputError(f"{where}: low {words[1]} must be below high {words[2]}")
        if scale == "log" and low <= 0:
            raise InputError(f"{where}: a log scale needs low > 0, got {words[1]}")
        options, k = {}, 4
        while k < len(words):
            if words[k] not in ("or", "as") or k + 1 >= len(words) or words[k] in options:
                raise InputError(f"{where}: after the scale come 'or VALUE' and 'as TEXT' "
                                 f"(each once), got {' '.join(words[k:])!r}")
            options[words[k]] = words[k + 1]
            k += 2
        template = options.get("as", "{}")
        if template.count("{}") != 1:
            raise InputError(f"{where}: 'as' takes a text with one {{}} for the number, got "
                             f"{template!r}")
        parameters.append(Parameter(name, low=low, high=high, log=scale == "log",
                                    alt=options.get("or"), template=template))
    if not parameters:
        raise InputError(f"{path}: no variables to search")
    return parameters


def model_point(space, point, model):
    """The -var values of a point that one model's runs take (NAME@M only for model M),
    under in.settle's names; '-' (a variable the trial did not draw) is left out."""
    return {p.variable: point[p.name] for p in space
            if p.applies_to(model) and point[p.name] != "-"}
