"""A fixed-step FMI 2.0 and 3.0 co-simulation master on fmpy's `FMU2Slave` and `FMU3Slave`,
doing exactly what the Rust master (`fmi-master/src/master/`) does, call for call, so that both
give bit-identical results.

FMI 3.0 components are driven through the same calls by `_Fmi3Calls`: fmi3InstantiateCoSimulation
(no event mode, no early return allowed), the experiment's times passed to
fmi3EnterInitializationMode (FMI 3.0 has no SetupExperiment), Float64 / Int32 / Boolean for Real
/ Integer / Boolean, and an fmi3DoStep that returns early or asks to terminate ending the run as a
failed step does (status fmi3OK, the reason saying which).

What "exactly" means (read from `fmi-master/src/master/{simulation,exchange,recording,experiment,
order}.rs` and `harness/src/cli/run.rs`):

- Set-up, for every component in declaration order: fmi2Instantiate (loggingOn = true), then
  fmi2SetupExperiment(no tolerance, start, stop defined); then the parameter values, one
  fmi2SetReal/Integer/Boolean per value, in the given order; then fmi2EnterInitializationMode of
  every component, then fmi2ExitInitializationMode of every component.
- Connections of the spine system: every output of one component to the input of the same name
  in another (outputs in modelDescription order, sources in declaration order).
- Communication points t_n = start + n·h, the last one exactly `stop`; the step size passed to
  fmi2DoStep is t_{n+1} − t_n (not h: the difference of the two products, as in Rust).
- Jacobi: for each destination component with inputs (declaration order) read its connected
  outputs from each source (one fmi2GetReal per source, sources in declaration order); then, for
  each destination, one fmi2SetReal of all its inputs; then fmi2DoStep of every component in
  declaration order.
- Gauss-Seidel (order derived from the connections: topological, a cycle broken at the earliest
  declared component, i.e. plant then controller): per component in that order, read and set its
  inputs, then fmi2DoStep.
- Recording: every Real, Integer, Boolean output of every component (component order, then
  variable order), at t0 after initialisation, after every k-th step and after the last step.
- A step that does not return fmi2OK/fmi2Warning stops the run; the failure names the instance,
  the time, the status and the FMU's last logged message. After a complete run, fmi2Terminate of
  every component.

Units are those of the FMUs (mm, N, s, ...); this module knows nothing about spines.
"""

from __future__ import annotations

import atexit
import ctypes
import math
import shutil
from dataclasses import dataclass, field
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy import calloc, free

STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]
"""fmi2Status values by number."""

STATUS_NAMES_3 = ["fmi3OK", "fmi3Warning", "fmi3Discard", "fmi3Error", "fmi3Fatal"]
"""fmi3Status values by number."""

TYPES_3 = {"Float64": "Real", "Int32": "Integer", "Boolean": "Boolean", "String": "String"}
"""FMI 3.0 variable types by the FMI 2.0 name the master uses for them (the others it does not
exchange or record, as the Rust master)."""


class EarlyStop(Exception):
    """fmi3DoStep returned OK or Warning but did not complete the step: `reason` says how."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


class _Fmi3Calls:
    """An fmpy `FMU3Slave` behind the FMI 2.0 calls the loop makes (see the module docstring)."""

    def __init__(self, slave: FMU3Slave):
        self.slave = slave
        self._experiment = (None, 0.0, None)

    @property
    def component(self):
        return self.slave.component

    @component.setter
    def component(self, value):
        self.slave.component = value

    def setupExperiment(self, tolerance=None, startTime=0.0, stopTime=None):
        self._experiment = (tolerance, startTime, stopTime)

    def enterInitializationMode(self):
        tolerance, start, stop = self._experiment
        self.slave.enterInitializationMode(tolerance=tolerance, startTime=start, stopTime=stop)

    def exitInitializationMode(self):
        self.slave.exitInitializationMode()

    def getReal(self, vr):
        return self.slave.getFloat64(vr)

    def setReal(self, vr, values):
        self.slave.setFloat64(vr, values)

    def getInteger(self, vr):
        return self.slave.getInt32(vr)

    def setInteger(self, vr, values):
        self.slave.setInt32(vr, values)

    def getBoolean(self, vr):
        return self.slave.getBoolean(vr)

    def setBoolean(self, vr, values):
        self.slave.setBoolean(vr, values)

    def doStep(self, time, step, no_set_state_prior):
        _, terminate, early, last = self.slave.doStep(time, step, no_set_state_prior)
        if terminate:
            raise EarlyStop(f"fmi3DoStep asked to end the simulation (terminateSimulation) at t = {last} s")
        if early:
            raise EarlyStop(f"fmi3DoStep returned early (earlyReturn) at t = {last} s")

    def terminate(self):
        self.slave.terminate()

    def freeInstance(self):
        self.slave.freeInstance()


@dataclass
class Experiment:
    """A fixed-step experiment; times in s. `record_every` None means every 10 ms of simulated
    time (at least every step), as `spine-cosim run` does."""

    start: float = 0.0
    stop: float = 20.0
    step: float = 1e-4
    """The spine system's default exchange (the FMUs' DefaultExperiment, 0.1 ms)."""
    algorithm: str = "jacobi"
    record_every: int | None = None

    def validate(self) -> None:
        """Raises ValueError naming what is wrong: times finite, step > 0, stop > start, a known
        algorithm (jacobi or gauss-seidel), record_every ≥ 1."""
        if not (math.isfinite(self.start) and math.isfinite(self.stop)):
            raise ValueError(f"start {self.start} s and stop {self.stop} s must be finite numbers")
        if not (math.isfinite(self.step) and self.step > 0.0):
            raise ValueError(f"the communication step must be positive, got {self.step} s")
        if self.stop <= self.start:
            raise ValueError(f"the stop time {self.stop} s must be after the start time {self.start} s")
        if self.algorithm not in ("jacobi", "gauss-seidel"):
            raise ValueError(f"algorithm {self.algorithm!r}: allowed are 'jacobi' and 'gauss-seidel'")
        if self.every() < 1:
            raise ValueError(f"outputs must be recorded every k ≥ 1 steps, got {self.record_every}")

    def every(self) -> int:
        """Record every k steps: `record_every`, or round(0.01 s / step) (half away from zero,
        as Rust's f64::round), at least 1."""
        if self.record_every is not None:
            return self.record_every
        return max(1, math.floor(0.01 / self.step + 0.5))

    def step_count(self) -> int:
        """Number of communication steps N (the last point t_N is `stop`)."""
        steps = (self.stop - self.start) / self.step
        # 1e-9 steps absorb the rounding of e.g. 20 / 0.001, as in experiment.rs.
        return max(1, math.ceil(steps - 1e-9))

    def time(self, n: int) -> float:
        """Communication point n (s): start + n·step, and exactly `stop` for n = N."""
        if n >= self.step_count():
            return self.stop
        return self.start + n * self.step


@dataclass
class StepFailure(Exception):
    """A step, exchange or read that an FMU did not complete."""

    instance: str
    time: float
    status: str
    reason: str

    def __str__(self) -> str:
        return f"{self.instance} at t = {self.time} s: {self.status}: {self.reason}"


class UnpackedFmus:
    """FMU archives read and extracted once per process, for many runs of the same files (a
    study's samples); keyed by path, size and modification time, removed by `clear` or at exit."""

    def __init__(self):
        self._entries: dict = {}
        atexit.register(self.clear)

    def get(self, path: Path) -> tuple[object, str]:
        """(modelDescription, extraction folder) of the archive at `path`."""
        path = Path(path).resolve()
        status = path.stat()
        key = (str(path), status.st_size, status.st_mtime_ns)
        if key not in self._entries:
            self._entries[key] = (read_model_description(str(path)), extract(str(path)))
        return self._entries[key]

    def clear(self) -> None:
        """Removes every extraction folder."""
        for _, folder in self._entries.values():
            shutil.rmtree(folder, ignore_errors=True)
        self._entries.clear()


@dataclass
class Component:
    """One FMU instance of a system: its fmpy slave, value references and log messages."""

    name: str
    path: Path
    description: object = None
    unzip_dir: str = ""
    fmu: FMU2Slave | None = None
    variables: dict = field(default_factory=dict)
    messages: list = field(default_factory=list)
    _callbacks: object = None

    unpacked: UnpackedFmus | None = None
    """Where the archive is read and extracted once for many runs; None: per run."""

    def load(self) -> None:
        """Reads the modelDescription, extracts the archive and loads the library."""
        if self.unpacked is not None:
            self.description, self.unzip_dir = self.unpacked.get(self.path)
        else:
            self.description = read_model_description(str(self.path))
            self.unzip_dir = extract(str(self.path))
        if self.description.coSimulation is None:
            raise ValueError(f"{self.path}: not a co-simulation FMU")
        self.variables = {v.name: v for v in self.description.modelVariables}
        arguments = dict(
            guid=self.description.guid,
            unzipDirectory=self.unzip_dir,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=self.name,
        )
        if self.is_fmi3():
            self.fmu = _Fmi3Calls(FMU3Slave(**arguments))
        else:
            self.fmu = FMU2Slave(**arguments)

    def is_fmi3(self) -> bool:
        """Whether the FMU is FMI 3.0."""
        return self.description.fmiVersion.startswith("3.")

    def kind(self, variable) -> str:
        """The variable's type by its FMI 2.0 name (Float64 is Real, ...)."""
        return TYPES_3.get(variable.type, variable.type) if self.is_fmi3() else variable.type

    def status_name(self, status: int) -> str:
        """The status's name in the FMU's standard."""
        names = STATUS_NAMES_3 if self.is_fmi3() else STATUS_NAMES
        return names[status] if 0 <= status < len(names) else f"status {status}"

    def _log(self, _env, _instance, status, category, message) -> None:
        self.messages.append(
            (
                status,
                (category or b"").decode("utf-8", "replace"),
                (message or b"").decode("utf-8", "replace"),
            )
        )
        del self.messages[:-100]

    def _log3(self, _env, status, category, message) -> None:
        self._log(None, None, status, category, message)

    def instantiate(self) -> None:
        """fmi2Instantiate / fmi3InstantiateCoSimulation with loggingOn, the messages kept in
        `messages` (last 100)."""
        if self.is_fmi3():
            self.fmu.slave.instantiate(loggingOn=True, logMessage=self._log3)
            return
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._callbacks = callbacks
        self.fmu.instantiate(callbacks=callbacks, loggingOn=True)

    def last_message(self) -> str:
        """The FMU's last logged message, or a note that it logged none."""
        return self.messages[-1][2] if self.messages else "the FMU logged no reason"

    def outputs(self) -> list:
        """Real, Integer, Boolean and Enumeration outputs, in modelDescription order."""
        if self.is_fmi3():
            allowed = ("Real", "Integer", "Boolean")
            return [
                v
                for v in self.description.modelVariables
                if v.causality == "output" and self.kind(v) in allowed and not v.dimensions
            ]
        return [
            v
            for v in self.description.modelVariables
            if v.causality == "output" and v.type in ("Real", "Integer", "Boolean", "Enumeration")
        ]

    def set_value(self, name: str, value) -> None:
        """Sets one variable by name (Real, Integer/Enumeration or Boolean)."""
        variable = self.variables.get(name)
        if variable is None:
            raise KeyError(f"{self.name} has no variable `{name}`")
        vr = [variable.valueReference]
        kind = self.kind(variable)
        if kind == "Real":
            self.fmu.setReal(vr, [float(value)])
        elif kind in ("Integer", "Enumeration") and not (self.is_fmi3() and kind == "Enumeration"):
            self.fmu.setInteger(vr, [int(value)])
        elif kind == "Boolean":
            self.fmu.setBoolean(vr, [bool(value)])
        else:
            raise TypeError(f"{self.name}.{name} is a {variable.type} (allowed: Real, Integer, Boolean)")

    def get_real(self, name: str) -> float:
        """Reads one Real variable by name."""
        return self.fmu.getReal([self.variables[name].valueReference])[0]

    def close(self) -> None:
        """Frees the instance and removes the extracted files (unless `unpacked` keeps them)."""
        if self.fmu is not None and self.fmu.component is not None:
            self.fmu.freeInstance()
            self.fmu.component = None
        if self.unzip_dir and self.unpacked is None:
            shutil.rmtree(self.unzip_dir, ignore_errors=True)
            self.unzip_dir = ""


class _Plan:
    """Everything one destination component receives (Reals only: the spine system has no other
    connection types)."""

    def __init__(self, destination: int, pulls: list, references: list):
        self.destination = destination
        self.pulls = pulls  # [(source index, [source value references])]
        self.references = references  # destination value references, in pull order
        self.values = (ctypes.c_double * len(references))()
        """The values in transit, in `references` order: one buffer per run, refilled each step."""


def _real_getter(fmu, references: list, into, offset: int):
    """A call that reads the Reals `references` of `fmu` (an `FMU2Slave` or `_Fmi3Calls`) into
    `into[offset:]`: the same fmi2GetReal / fmi3GetFloat64 call (and status check) as fmpy's
    `getReal`, with its arrays built once instead of per step."""
    count = len(references)
    vrs = (ctypes.c_uint * count)(*references)
    view = (ctypes.c_double * count).from_buffer(into, offset * ctypes.sizeof(ctypes.c_double))
    if isinstance(fmu, _Fmi3Calls):
        slave = fmu.slave
        return lambda: slave.fmi3GetFloat64(slave.component, vrs, count, view, count)
    return lambda: fmu.fmi2GetReal(fmu.component, vrs, count, view)


def _real_setter(fmu, references: list, values):
    """A call that sets the Reals `references` of `fmu` to `values` (a ctypes buffer): fmpy's
    `setReal` call with its arrays built once."""
    count = len(references)
    vrs = (ctypes.c_uint * count)(*references)
    if isinstance(fmu, _Fmi3Calls):
        slave = fmu.slave
        return lambda: slave.fmi3SetFloat64(slave.component, vrs, count, values, count)
    return lambda: fmu.fmi2SetReal(fmu.component, vrs, count, values)


def identical_name_connections(components: list[Component]) -> list[tuple[int, str, int, str]]:
    """Every output of one component to the input of the same name in another: (source index,
    output name, destination index, input name), sources and outputs in declaration order."""
    connections = []
    for i, source in enumerate(components):
        for output in source.outputs():
            for j, target in enumerate(components):
                if i != j:
                    variable = target.variables.get(output.name)
                    if variable is not None and variable.causality == "input":
                        if target.kind(variable) != source.kind(output):
                            raise TypeError(
                                f"{source.name}.{output.name} -> {target.name}.{output.name}: "
                                f"types differ ({output.type} -> {variable.type})"
                            )
                        connections.append((i, output.name, j, output.name))
    return connections


def _plans(components: list[Component], connections) -> list[_Plan]:
    plans = []
    for d in range(len(components)):
        pulls, references = [], []
        for s in range(len(components)):
            reals = [c for c in connections if c[2] == d and c[0] == s]
            if reals:
                pulls.append((s, [components[s].variables[c[1]].valueReference for c in reals]))
                references += [components[d].variables[c[3]].valueReference for c in reals]
        if references:
            plans.append(_Plan(d, pulls, references))
    return plans


def derived_order(count: int, connections) -> list[int]:
    """Gauss-Seidel order: sources before destinations; a cycle broken at the earliest declared
    remaining component (as order.rs)."""
    placed = [False] * count
    order = []
    while len(order) < count:
        ready = next(
            (
                j
                for j in range(count)
                if not placed[j]
                and all(c[2] != j or c[0] == j or placed[c[0]] for c in connections)
            ),
            None,
        )
        if ready is None:
            ready = next(j for j in range(count) if not placed[j])
        placed[ready] = True
        order.append(ready)
    return order


@dataclass
class Results:
    """Recorded rows: `columns` are `<instance>.<variable>`, `rows` are [time, values...]."""

    columns: list[str]
    kinds: list[str]
    rows: list[list[float]]
    failure: StepFailure | None = None
    after: dict = field(default_factory=dict)
    """Values read after fmi2Terminate (`System.run`'s `read_after`), by `<instance>.<variable>`."""

    def column(self, name: str) -> list[float]:
        """All recorded values of one column."""
        index = self.columns.index(name) + 1
        return [row[index] for row in self.rows]

    def last(self, name: str) -> float:
        """The last recorded value of one column."""
        return self.rows[-1][self.columns.index(name) + 1]


class System:
    """Components connected output → input by identical names (the spine system: `plant` and
    `controller`), with parameter values applied before initialisation."""

    def __init__(
        self,
        components: list[tuple[str, Path]],
        parameters: list[tuple[str, str, object]],
        unpacked: UnpackedFmus | None = None,
    ):
        """`components`: (instance name, FMU path) in declaration order; `parameters`:
        (instance name, variable name, value) in application order; `unpacked`: reuse archives
        extracted by earlier runs (default: extract per run, remove after)."""
        self.components = [Component(name, Path(path), unpacked=unpacked) for name, path in components]
        self.parameters = parameters

    def component(self, name: str) -> Component:
        """The component called `name`."""
        return next(c for c in self.components if c.name == name)

    def run(self, experiment: Experiment, read_after: list[tuple[str, str]] = ()) -> Results:
        """Loads, initialises and runs the system; frees everything before returning. A step
        failure ends the run early: `Results.failure` says why, the rows so far are kept. After a
        complete run the Real variables `read_after` ((instance, variable) pairs) are read into
        `Results.after`."""
        experiment.validate()
        try:
            return self._run(experiment, list(read_after))
        finally:
            for component in self.components:
                component.close()

    def _run(self, experiment: Experiment, read_after: list[tuple[str, str]]) -> Results:
        components = self.components
        for component in components:
            component.load()
        connections = identical_name_connections(components)
        plans = _plans(components, connections)
        plan_of = {plan.destination: plan for plan in plans}
        order = derived_order(len(components), connections)

        for component in components:
            component.instantiate()
            component.fmu.setupExperiment(tolerance=None, startTime=experiment.start, stopTime=experiment.stop)
        for name, variable, value in self.parameters:
            self.component(name).set_value(variable, value)
        for component in components:
            component.fmu.enterInitializationMode()
        for component in components:
            component.fmu.exitInitializationMode()

        records = [(c, [v.valueReference for v in c.outputs()], [c.kind(v) for v in c.outputs()]) for c in components]
        columns = [f"{c.name}.{v.name}" for c in components for v in c.outputs()]
        kinds = [c.kind(v) for c in components for v in c.outputs()]
        results = Results(columns, kinds, [])

        def record(time: float) -> None:
            row = [time]
            for component, references, types in records:
                reals = [r for r, t in zip(references, types) if t == "Real"]
                values = iter(component.fmu.getReal(reals)) if reals else iter(())
                for r, t in zip(references, types):
                    if t == "Real":
                        row.append(next(values))
                    elif t == "Boolean":
                        row.append(1.0 if component.fmu.getBoolean([r])[0] else 0.0)
                    else:
                        row.append(float(component.fmu.getInteger([r])[0]))
            results.rows.append(row)

        getters, setters = {}, {}
        for plan in plans:
            offset, calls = 0, []
            for source, references in plan.pulls:
                calls.append(_real_getter(components[source].fmu, references, plan.values, offset))
                offset += len(references)
            getters[plan.destination] = calls
            setters[plan.destination] = _real_setter(components[plan.destination].fmu, plan.references, plan.values)

        def pull(plan: _Plan) -> None:
            for get in getters[plan.destination]:
                get()

        def push(plan: _Plan) -> None:
            setters[plan.destination]()

        count = experiment.step_count()
        start, h, stop = experiment.start, experiment.step, experiment.stop
        points = [start + n * h for n in range(count)] + [stop]
        every = experiment.every()
        jacobi = experiment.algorithm == "jacobi"
        record(experiment.start)
        for n in range(count):
            time = points[n]
            step = points[n + 1] - time
            current = None
            try:
                if jacobi:
                    for plan in plans:
                        pull(plan)
                    for plan in plans:
                        push(plan)
                    for current in range(len(components)):
                        components[current].fmu.doStep(time, step, True)
                else:
                    for current in order:
                        plan = plan_of.get(current)
                        if plan is not None:
                            pull(plan)
                            push(plan)
                        components[current].fmu.doStep(time, step, True)
            except FMICallException as error:
                component = components[current if current is not None else 0]
                results.failure = StepFailure(
                    component.name, time, component.status_name(error.status), component.last_message()
                )
                return results
            except EarlyStop as stop:
                component = components[current]
                results.failure = StepFailure(
                    component.name, time, "fmi3OK", f"{stop.reason}: {component.last_message()}"
                )
                return results
            done = n + 1
            if done % every == 0 or done == count:
                record(points[done])
        for component in components:
            component.fmu.terminate()
        for name, variable in read_after:
            results.after[f"{name}.{variable}"] = self.component(name).get_real(variable)
        return results
