"""A study specification (TOML) and its validation against the FMUs' modelDescriptions.

Everything a spec can get wrong is found here, before any sample runs, and reported as one
`SpecError` line naming the spec file, the entry and what is allowed. Layout (units are the FMUs':
mm, N, s, ...):

    title = "..."                      # optional
    cases = [3]                        # load cases of Table 1 (1..5); each sample runs in each case

    [fmus]                             # the spine system: instance name = FMU file
    dir = "../../../dist"              # optional, relative to the spec's folder (default: the folder)
    plant = "SpinePlant.fmu"
    controller = "NeuroFuzzyController.fmu"

    [simulation]
    stop = 20.0                        # s
    step = 0.0001                      # s, communication step (default: the FMUs' 0.1 ms)
    algorithm = "jacobi"               # or "gauss-seidel"
    record_every = 10                  # steps between recorded rows (default: every 10 ms)
    method = "cosimulation"            # fmpy; "spine-cosim": the same run by `spine-cosim run`;
                                       # "statics": steady state from `spine-cosim statics`

    [design]
    method = "grid"                    # grid | sobol | morris
    n = 64                             # sobol: base samples N (N·(D+2) runs); morris: trajectories
    levels = 4                         # morris: grid levels
    second_order = false               # sobol
    seed = 1                           # sobol (scramble), morris

    [parameters]                       # FMU variables by `instance.variable`, or `offset.Lk`
    "plant.beam.EI" = { bounds = [1.5e6, 2.3e6] }            # SALib: unif over [lo, hi]
    "controller.eta" = { distribution = "logunif", bounds = [0.5, 2.0] }
    "offset.L1" = { bounds = [-0.2, 0.2], levels = 3, why = "the paper's < 0.2 mm" }  # grid: 3 values
    "plant.mass.vertebra" = { values = [0.03, 0.05] }        # grid: these values
    "plant.damping.rayleigh_alpha" = { factor = [0.5, 2.0] } # bounds: 0.5 and 2 × the FMU's start value
    "offset.L2" = { bounds = [-0.2, 0.2], group = "offsets" } # sobol/morris: one factor with the others of its group

    [outputs]                          # name = series reduced over time
    compression = { of = "plant.segment.L5_S1.compression" }              # take = "end"
    force_sum = { of = "plant.muscle.*.force", combine = "sum" }
    peak_error = { of = "error.*", combine = "max_abs", take = "max" }    # error.Lk = target − z (mm)
    peak_force = { of = "plant.muscle.*.force", combine = "max", take = "max", window = [0.0, 5.0] }

`offset.Lk` (mm) is added to the controller's `target.Lk.z` start value: the posture the loop holds
(and, with method = "statics", the posture the static inverse holds).

`group` (sobol and morris designs) makes the parameters that share it one factor of the design
(SALib's groups): they are drawn together, and their indices are those of the group. A Saltelli
design then has N·(G+2) runs for G factors.
"""

from __future__ import annotations

import difflib
import fnmatch
import hashlib
import math
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from ..master import Experiment
from ..paper import CASES, NODES

INSTANCES = ("plant", "controller")
"""The spine system's instances, in declaration order (as `spine-cosim run`)."""

OFFSET_PREFIX = "offset."
"""Pseudo-parameters `offset.L1` .. `offset.L5`: target offsets (mm) added to `controller.target.Lk.z`."""

ERROR_PREFIX = "error."
"""Pseudo-outputs `error.L1` .. `error.L5`: the controller's target Z minus the plant's Z (mm)."""

DESIGNS = ("grid", "sobol", "morris")
COMBINES = ("sum", "max", "min", "max_abs")
TAKES = ("end", "max", "min", "max_abs", "time_of_max", "time_of_min", "time_of_max_abs")
METHODS = ("cosimulation", "spine-cosim", "statics")
"""`cosimulation`: the fmpy master; `spine-cosim`: the same co-simulation by the Rust master
(`spine-cosim run`, bit-identical to the fmpy master's, faster); `statics`: the static inverse."""


class SpecError(ValueError):
    """A study spec that cannot run; the message is one line naming the file, the entry and what
    is allowed."""


@dataclass(frozen=True)
class Parameter:
    """One varied quantity: where it is set and how it is drawn."""

    name: str
    """As written in the spec: `instance.variable` or `offset.Lk`."""
    instance: str
    """Instance the value is set on (`plant` or `controller`)."""
    variable: str
    """FMU variable the value is set on (for `offset.Lk`: `target.Lk.z`)."""
    kind: str
    """modelDescription type: Real or Integer."""
    distribution: str
    """SALib distribution name (unif, logunif, triang, norm, truncnorm, lognorm, ...)."""
    bounds: tuple[float, ...]
    """SALib's bounds of the distribution (unif: [lo, hi]; norm: [mean, sd]; ...)."""
    values: tuple[float, ...] | None = None
    """Grid values (explicit `values`, or `levels` evenly spaced over uniform bounds)."""
    base: float = 0.0
    """Added to every drawn value before it is set: the target's start value for offsets, else 0."""
    why: str = ""
    """The spec's reason for the range (reported with the results)."""
    group: str | None = None
    """The factor this parameter belongs to (SALib's group), or None: a factor of its own."""

    @property
    def factor(self) -> str:
        """The name of the design factor this parameter is part of."""
        return self.group if self.group is not None else self.name

    def setting(self, value: float) -> tuple[str, str, float]:
        """(instance, variable, value to set) for a drawn value."""
        return self.instance, self.variable, self.base + value


@dataclass(frozen=True)
class Output:
    """One kept number per sample: a series (one column, or several combined per time) reduced
    over time."""

    name: str
    of: str
    """Column or fnmatch pattern of `instance.variable` columns (or `error.Lk`)."""
    columns: tuple[str, ...]
    """The columns `of` matches, in the FMUs' order."""
    combine: str | None
    take: str
    window: tuple[float, float] | None


@dataclass(frozen=True)
class Design:
    """How the samples are drawn."""

    method: str
    n: int = 0
    levels: int = 4
    second_order: bool = False
    seed: int | None = None


@dataclass(frozen=True)
class Spec:
    """A validated study."""

    path: Path
    title: str
    fmus: dict
    """Instance name -> FMU path, declaration order."""
    cases: tuple[int, ...]
    experiment: Experiment
    method: str
    design: Design
    parameters: tuple[Parameter, ...]
    outputs: tuple[Output, ...]
    targets_mm: dict = field(default_factory=dict)
    """The controller's target Z start values (mm), by node."""

    def problem(self) -> dict:
        """SALib's problem dict of the varied parameters (with `groups` when any parameter has
        a group)."""
        problem = {
            "num_vars": len(self.parameters),
            "names": [p.name for p in self.parameters],
            "bounds": [list(p.bounds) for p in self.parameters],
            "dists": [p.distribution for p in self.parameters],
        }
        if any(p.group is not None for p in self.parameters):
            problem["groups"] = [p.factor for p in self.parameters]
        return problem

    def factors(self) -> list[str]:
        """The design's factors in first-appearance order: groups, and ungrouped parameters."""
        return list(dict.fromkeys(p.factor for p in self.parameters))

    def fmu_digests(self) -> dict:
        """SHA-256 of each FMU file, by instance."""
        return {name: hashlib.sha256(Path(path).read_bytes()).hexdigest() for name, path in self.fmus.items()}


def load_spec(path, dist: Path | None = None) -> Spec:
    """Reads and validates a spec file; `dist` replaces its `[fmus] dir`. Raises SpecError."""
    path = Path(path)
    where = str(path)
    if not path.is_file():
        raise SpecError(f"{where}: no such spec file")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as error:
        raise SpecError(f"{where}: not valid TOML: {error}") from None
    return parse_spec(data, path, dist)


def parse_spec(data: dict, path: Path, dist: Path | None = None) -> Spec:
    """Validates parsed TOML `data` of the spec at `path` (relative FMU paths resolve against its
    folder, or against `dist`). Raises SpecError."""
    where = str(path)

    def fail(message: str):
        raise SpecError(f"{where}: {message}")

    _only(data, {"title", "cases", "fmus", "simulation", "design", "parameters", "outputs"}, "the top level", fail)
    fmus = _fmus(data.get("fmus"), path, dist, fail)
    descriptions = {name: _description(name, fmu, fail) for name, fmu in fmus.items()}
    variables = {name: {v.name: v for v in md.modelVariables} for name, md in descriptions.items()}

    cases = data.get("cases", [3])
    if not isinstance(cases, list) or not cases or any(c not in CASES or isinstance(c, bool) for c in cases):
        fail(f"cases = {cases!r}: give a non-empty list of Table 1 cases from {CASES}")
    if len(set(cases)) != len(cases):
        fail(f"cases = {cases!r}: a case is listed twice")

    experiment, method = _simulation(data.get("simulation", {}), fail)
    design = _design(data.get("design"), fail)
    targets = {}
    for node in NODES:
        target = variables["controller"].get(f"target.{node}.z")
        if target is None:
            fail(f"{fmus['controller']} has no parameter target.{node}.z: it is not a spine controller")
        targets[node] = float(target.start)
    parameters = _parameters(data.get("parameters"), variables, targets, design, method, fail)
    outputs = _outputs(data.get("outputs"), descriptions, method, fail)
    return Spec(
        path=path,
        title=str(data.get("title", path.stem)),
        fmus=fmus,
        cases=tuple(cases),
        experiment=experiment,
        method=method,
        design=design,
        parameters=parameters,
        outputs=outputs,
        targets_mm=targets,
    )


def _only(table: dict, allowed: set, what: str, fail) -> None:
    unknown = sorted(set(table) - allowed)
    if unknown:
        fail(f"{what}: unknown key `{unknown[0]}` (allowed: {', '.join(sorted(allowed))})")


def _fmus(table, path: Path, dist: Path | None, fail) -> dict:
    if not isinstance(table, dict):
        fail("[fmus] is missing: name the plant and controller FMU files")
    _only(table, {"dir", *INSTANCES}, "[fmus]", fail)
    folder = Path(dist) if dist is not None else path.parent / table.get("dir", ".")
    fmus = {}
    for name in INSTANCES:
        file = table.get(name)
        if not isinstance(file, str):
            fail(f"[fmus] {name} is missing: give the {name} FMU file (e.g. {name} = \"SpinePlant.fmu\")")
        fmu = Path(file) if Path(file).is_absolute() else folder / file
        if not fmu.is_file():
            fail(f"[fmus] {name}: {fmu} does not exist (build the FMUs with `cargo xtask dist`)")
        fmus[name] = fmu.resolve()
    return fmus


def _description(name: str, fmu: Path, fail):
    try:
        md = read_model_description(str(fmu))
    except Exception as error:  # fmpy raises zip, XML and schema errors alike
        fail(f"[fmus] {name}: {fmu} is not a readable FMU: {' '.join(str(error).split())}")
    if md.fmiVersion != "2.0" or md.coSimulation is None:
        fail(f"[fmus] {name}: {fmu} is not an FMI 2.0 co-simulation FMU")
    return md


def _number(value, what: str, fail) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        fail(f"{what} = {value!r}: expected a finite number")
    return float(value)


def _simulation(table, fail) -> tuple[Experiment, str]:
    if not isinstance(table, dict):
        fail("[simulation] must be a table")
    _only(table, {"stop", "step", "algorithm", "record_every", "method"}, "[simulation]", fail)
    record_every = table.get("record_every")
    if record_every is not None and (not isinstance(record_every, int) or isinstance(record_every, bool) or record_every < 1):
        fail(f"[simulation] record_every = {record_every!r}: expected an integer ≥ 1 (steps)")
    experiment = Experiment(
        stop=_number(table.get("stop", 20.0), "[simulation] stop", fail),
        step=_number(table.get("step", 1e-4), "[simulation] step", fail),
        algorithm=table.get("algorithm", "jacobi"),
        record_every=record_every,
    )
    try:
        experiment.validate()
    except ValueError as error:
        fail(f"[simulation]: {error}")
    method = table.get("method", "cosimulation")
    if method not in METHODS:
        fail(f"[simulation] method = {method!r}: allowed are {', '.join(METHODS)}")
    return experiment, method


def _design(table, fail) -> Design:
    if not isinstance(table, dict):
        fail("[design] is missing: give method = \"grid\", \"sobol\" or \"morris\"")
    _only(table, {"method", "n", "levels", "second_order", "seed"}, "[design]", fail)
    method = table.get("method")
    if method not in DESIGNS:
        fail(f"[design] method = {method!r}: allowed are {', '.join(DESIGNS)}")
    seed = table.get("seed")
    if seed is not None and (not isinstance(seed, int) or isinstance(seed, bool) or seed < 0):
        fail(f"[design] seed = {seed!r}: expected an integer ≥ 0")
    if method == "grid":
        extra = sorted(set(table) - {"method"})
        if extra:
            fail(f"[design] {extra[0]}: a grid takes its values from each parameter's `levels` or `values`")
        return Design("grid")
    n = table.get("n")
    if not isinstance(n, int) or isinstance(n, bool) or n < 2:
        fail(f"[design] n = {n!r}: expected an integer ≥ 2 ({'base samples' if method == 'sobol' else 'trajectories'})")
    if method == "sobol":
        if n & (n - 1):
            fail(f"[design] n = {n}: Sobol' sampling needs a power of 2 (e.g. {1 << n.bit_length()})")
        second = table.get("second_order", False)
        if not isinstance(second, bool):
            fail(f"[design] second_order = {second!r}: expected true or false")
        if "levels" in table:
            fail("[design] levels: only a morris design has levels")
        return Design("sobol", n=n, second_order=second, seed=seed)
    levels = table.get("levels", 4)
    if not isinstance(levels, int) or isinstance(levels, bool) or levels < 2 or levels % 2:
        fail(f"[design] levels = {levels!r}: Morris needs an even number of levels ≥ 2")
    if "second_order" in table:
        fail("[design] second_order: only a sobol design has second-order indices")
    return Design("morris", n=n, levels=levels, seed=seed)


def _suggest(name: str, names) -> str:
    close = difflib.get_close_matches(name, list(names), n=3, cutoff=0.6)
    return f" (did you mean {', '.join(close)}?)" if close else ""


def _parameters(table, variables: dict, targets: dict, design: Design, method: str, fail) -> tuple[Parameter, ...]:
    if not isinstance(table, dict) or not table:
        fail("[parameters] is missing or empty: vary at least one parameter")
    parameters = []
    for name, entry in table.items():
        what = f"[parameters] {name}"
        if not isinstance(entry, dict):
            fail(f"{what}: expected a table such as {{ bounds = [lo, hi] }}")
        _only(entry, {"bounds", "factor", "distribution", "levels", "values", "why", "group"}, what, fail)
        why = entry.get("why", "")
        if not isinstance(why, str):
            fail(f"{what}: why = {why!r}: expected a sentence saying why this range")
        group = entry.get("group")
        if group is not None:
            if not isinstance(group, str) or not group.strip():
                fail(f"{what}: group = {group!r}: expected the name of the factor it belongs to")
            if design.method == "grid":
                fail(f"{what}: a grid has no groups; `group` belongs to a sobol or morris design")
            if group in table:
                fail(f"{what}: group = {group!r} is also the name of a parameter; name the group otherwise")
        start = None
        if name.startswith(OFFSET_PREFIX):
            node = name[len(OFFSET_PREFIX):]
            if node not in NODES:
                fail(f"{what}: offsets are per level, offset.L1 .. offset.L5")
            instance, variable, kind, base = "controller", f"target.{node}.z", "Real", targets[node]
            low, high = -math.inf, math.inf
        else:
            instance, _, variable = name.partition(".")
            if instance not in INSTANCES or not variable:
                fail(f"{what}: name a variable as plant.<variable> or controller.<variable>, or a target offset offset.Lk")
            v = variables[instance].get(variable)
            if v is None:
                fail(f"{what}: the {instance} FMU has no variable `{variable}`{_suggest(variable, variables[instance])}")
            if v.causality not in ("parameter", "input"):
                fail(f"{what}: `{variable}` is an {v.causality} of the {instance} FMU; only parameters and inputs can be set")
            if v.type not in ("Real", "Integer"):
                fail(f"{what}: `{variable}` is a {v.type}; Real and Integer variables can be varied")
            if method == "statics" and instance == "controller" and not (variable.startswith("target.") and variable.endswith(".z")):
                fail(f"{what}: the static inverse does not depend on the controller's `{variable}` (only its targets); use method = \"cosimulation\"")
            kind, base = v.type, 0.0
            start = float(v.start) if v.start is not None else None
            low = float(v.min) if v.min is not None else -math.inf
            high = float(v.max) if v.max is not None else math.inf
        if "factor" in entry:
            entry = _factor_bounds(entry, start, what, fail)
        drawn = _draw(name, entry, instance, variable, kind, base, (low, high), design, fail)
        parameters.append(replace(drawn, why=why, group=group))
    return tuple(parameters)


def _factor_bounds(entry: dict, start: float | None, what: str, fail) -> dict:
    """`factor = [lo, hi]` as bounds: lo and hi times the variable's start value in the
    modelDescription (so a range follows the FMU's default)."""
    if "bounds" in entry or "values" in entry:
        fail(f"{what}: give `factor` or `bounds`/`values`, not both")
    if start is None or start == 0.0:
        fail(f"{what}: `factor` scales the variable's start value, and it has {'none' if start is None else 'start 0'}")
    factor = entry["factor"]
    if not isinstance(factor, list) or len(factor) != 2:
        fail(f"{what}: factor = {factor!r}: expected [lo, hi], multiples of the start value {start:g}")
    lo, hi = (_number(f, f"{what} factor", fail) for f in factor)
    if entry.get("distribution", "unif") not in ("unif", "logunif"):
        fail(f"{what}: `factor` gives the bounds of a unif or logunif distribution")
    bounds = sorted([lo * start, hi * start])
    return {**{k: v for k, v in entry.items() if k != "factor"}, "bounds": bounds}


def _draw(name, entry, instance, variable, kind, base, limits, design: Design, fail) -> Parameter:
    what = f"[parameters] {name}"
    low, high = limits
    distribution = entry.get("distribution", "unif")
    values = entry.get("values")
    levels = entry.get("levels")
    if design.method == "grid":
        if (values is None) == (levels is None):
            fail(f"{what}: a grid needs either `levels` (with uniform bounds) or `values`")
        if "distribution" in entry and distribution != "unif":
            fail(f"{what}: a grid spaces values evenly; distribution = {distribution!r} needs a sobol or morris design")
        if values is not None:
            if "bounds" in entry:
                fail(f"{what}: give `values` or `bounds` with `levels`, not both")
            if not isinstance(values, list) or not values:
                fail(f"{what}: values = {values!r}: expected a non-empty list of numbers")
            grid = tuple(_number(x, f"{what} values", fail) for x in values)
            if len(set(grid)) != len(grid):
                fail(f"{what}: values = {values!r} lists a value twice")
        else:
            if not isinstance(levels, int) or isinstance(levels, bool) or levels < 1:
                fail(f"{what}: levels = {levels!r}: expected an integer ≥ 1")
            lo, hi = _bounds(entry, what, fail, pair=True)
            grid = (0.5 * (lo + hi),) if levels == 1 else tuple(float(x) for x in np.linspace(lo, hi, levels))
        if kind == "Integer" and any(x != round(x) for x in grid):
            fail(f"{what}: `{variable}` is an Integer; grid values must be whole numbers")
        for x in grid:
            if not low <= base + x <= high:
                fail(f"{what}: value {x:g} is outside the variable's range [{low:g}, {high:g}] in the modelDescription")
        return Parameter(name, instance, variable, kind, "unif", (min(grid), max(grid)), grid, base)
    if values is not None or levels is not None:
        fail(f"{what}: `values`/`levels` belong to a grid; a {design.method} design draws from `bounds` and `distribution`")
    if kind == "Integer":
        fail(f"{what}: `{variable}` is an Integer; SALib samples are continuous: vary it with a grid's values")
    if not isinstance(distribution, str):
        fail(f"{what}: distribution = {distribution!r}: expected a SALib distribution name")
    bounds = _bounds(entry, what, fail, pair=False)
    from SALib.util import scale_samples

    probe = {"num_vars": 1, "names": [name], "bounds": [list(bounds)], "dists": [distribution]}
    try:
        quantiles = scale_samples(np.array([[1e-9], [0.5], [1.0 - 1e-9]]), probe)[:, 0]
    except (ValueError, IndexError, TypeError) as error:
        fail(f"{what}: SALib refuses distribution = {distribution!r} with bounds = {list(bounds)}: {' '.join(str(error).split())}")
    if not np.all(np.isfinite(quantiles)):
        fail(f"{what}: distribution = {distribution!r} with bounds = {list(bounds)} does not give finite values")
    if distribution in ("unif", "logunif", "triang", "truncnorm"):
        lowest, highest = float(quantiles.min()), float(quantiles.max())
        if not (low <= base + lowest and base + highest <= high):
            fail(f"{what}: bounds = {list(bounds)} leave the variable's range [{low:g}, {high:g}] in the modelDescription")
    return Parameter(name, instance, variable, kind, distribution, bounds, None, base)


def _bounds(entry, what, fail, pair: bool) -> tuple[float, ...]:
    bounds = entry.get("bounds")
    if not isinstance(bounds, list) or len(bounds) < 2:
        fail(f"{what}: bounds = {bounds!r}: expected [lo, hi] (or the distribution's SALib bounds)")
    numbers = tuple(_number(b, f"{what} bounds", fail) for b in bounds)
    if pair:
        if len(numbers) != 2:
            fail(f"{what}: bounds = {bounds!r}: a grid's levels span [lo, hi]")
    if entry.get("distribution", "unif") in ("unif", "logunif") and not numbers[0] < numbers[1]:
        fail(f"{what}: bounds = {bounds!r} is an empty range: the lower bound must be below the upper")
    return numbers


def available_columns(descriptions: dict) -> list[str]:
    """Every recordable column: the FMUs' outputs as `instance.variable` (declaration order), then
    `error.L1` .. `error.L5`."""
    columns = [
        f"{name}.{v.name}"
        for name, md in descriptions.items()
        for v in md.modelVariables
        if v.causality == "output" and v.type in ("Real", "Integer", "Boolean", "Enumeration")
    ]
    return columns + [f"{ERROR_PREFIX}{node}" for node in NODES]


def statics_columns() -> set:
    """The columns a static-inverse summary gives (see `sample.statics_values`)."""
    from ..paper import MUSCLES, SEGMENTS

    columns = {f"plant.muscle.{m}.force" for m in MUSCLES}
    columns |= {f"controller.muscle.{m}.activation" for m in MUSCLES}
    for s in SEGMENTS:
        v = s.replace("-", "_")
        columns |= {f"plant.segment.{v}.{q}" for q in ("compression", "shear", "moment", "follower_angle")}
    for n in NODES:
        columns |= {f"plant.node.{n}.x", f"plant.node.{n}.z", f"{ERROR_PREFIX}{n}"}
    return columns


def _outputs(table, descriptions: dict, method: str, fail) -> tuple[Output, ...]:
    if not isinstance(table, dict) or not table:
        fail("[outputs] is missing or empty: keep at least one output")
    columns = available_columns(descriptions)
    reserved = {"sample", "case", "status", "reason", "method", "wall_s"}
    outputs = []
    for name, entry in table.items():
        what = f"[outputs] {name}"
        if name in reserved:
            fail(f"{what}: `{name}` is a column of every results row; choose another name")
        if not isinstance(entry, dict):
            fail(f"{what}: expected a table such as {{ of = \"plant.segment.L5_S1.compression\" }}")
        _only(entry, {"of", "combine", "take", "window"}, what, fail)
        of = entry.get("of")
        if not isinstance(of, str):
            fail(f"{what}: `of` is missing: name a column such as plant.segment.L5_S1.compression")
        matched = tuple(c for c in columns if fnmatch.fnmatchcase(c, of))
        if not matched:
            fail(f"{what}: of = {of!r} matches no output of the FMUs{_suggest(of, columns)}")
        combine = entry.get("combine")
        if combine is None and len(matched) > 1:
            fail(f"{what}: of = {of!r} matches {len(matched)} columns: give combine = one of {', '.join(COMBINES)}")
        if combine is not None and combine not in COMBINES:
            fail(f"{what}: combine = {combine!r}: allowed are {', '.join(COMBINES)}")
        take = entry.get("take", "end")
        if take not in TAKES:
            fail(f"{what}: take = {take!r}: allowed are {', '.join(TAKES)}")
        window = entry.get("window")
        if window is not None:
            if not isinstance(window, list) or len(window) != 2:
                fail(f"{what}: window = {window!r}: expected [t_start, t_end] in s")
            window = tuple(_number(t, f"{what} window", fail) for t in window)
            if not window[0] < window[1]:
                fail(f"{what}: window = {list(window)} is empty")
        if method == "statics":
            if take != "end" or window is not None:
                fail(f"{what}: method = \"statics\" gives the steady state only; take = {take!r} needs a co-simulation")
            missing = [c for c in matched if c not in statics_columns()]
            if missing:
                fail(f"{what}: the static inverse does not give {missing[0]}; use method = \"cosimulation\"")
        outputs.append(Output(name, of, matched, combine, take, window))
    return tuple(outputs)
