"""Illegal FMI 2.0 call sequences and NaN inputs on one FMU, through fmpy's raw function bindings
(so statuses come back as numbers instead of exceptions). Meant to run in a subprocess, so that a
crash shows as a non-zero exit instead of killing the caller:

    python -m spine_fmpy.call_probe F.fmu

Prints one line `SCENARIO <json>` per scenario as soon as it is done (so a crash names the
scenario running), then `DONE`. Each JSON has the scenario `name`, the `statuses` it got (fmi2Status
numbers, or "NULL"/"non-NULL" for fmi2Instantiate) and the error-level `messages` the FMU logged.
"""

from __future__ import annotations

import ctypes
import json
import math
import pathlib
import shutil
import sys

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2Boolean,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Real,
    fmi2ValueReference,
)

OK, WARNING, DISCARD, ERROR = 0, 1, 2, 3


class Probe:
    """One FMU under probe: fresh instances on demand, raw calls, the log."""

    def __init__(self, path: str):
        self.md = read_model_description(path)
        self.unzip = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.messages: list[tuple[int, str]] = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzip,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName="probe",
        )
        self.f = self.slave._functions

    def _log(self, _env, _name, status, _category, message):
        self.messages.append((status, (message or b"").decode("utf-8", "replace")))

    def instantiate(self, guid: str | None = None, kind: int = 1):
        """Raw fmi2Instantiate: the component pointer or None."""
        resources = pathlib.Path(self.unzip, "resources").as_uri().encode()
        return self.f["fmi2Instantiate"](
            b"probe", kind, (guid or self.md.guid).encode(), resources, ctypes.byref(self.callbacks), fmi2Boolean(0), fmi2Boolean(1)
        )

    def initialised(self):
        """A fresh instance in stepComplete at t = 0."""
        c = self.instantiate()
        assert self.f["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0) == OK
        assert self.f["fmi2EnterInitializationMode"](c) == OK
        assert self.f["fmi2ExitInitializationMode"](c) == OK
        return c

    def set_reals(self, c, names: list[str], values: list[float]) -> int:
        refs = (fmi2ValueReference * len(names))(*[self.vr[n] for n in names])
        vals = (fmi2Real * len(values))(*values)
        return self.f["fmi2SetReal"](c, refs, len(names), vals)

    def get_reals(self, c, refs: list[int]) -> int:
        array = (fmi2ValueReference * len(refs))(*refs)
        out = (fmi2Real * len(refs))()
        return self.f["fmi2GetReal"](c, array, len(refs), out)

    def step(self, c, t: float = 0.0, h: float = 1e-3) -> int:
        return self.f["fmi2DoStep"](c, t, h, 1)

    def inputs(self) -> list[str]:
        return [v.name for v in self.md.modelVariables if v.causality == "input" and v.type == "Real"]

    def tunable_or_fixed_real_parameter(self, variability: str) -> str | None:
        return next(
            (v.name for v in self.md.modelVariables
             if v.causality == "parameter" and v.variability == variability and v.type == "Real"),
            None,
        )

    def scenarios(self):
        """Yields (name, statuses) per scenario; every scenario starts from a fresh instance."""
        f = self.f

        c = self.instantiate()
        s = [self.step(c)]  # doStep before initialisation
        s.append(f["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0))  # in the error state
        s.append(f["fmi2Reset"](c))  # allowed after an error
        s.append(f["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0))
        s.append(f["fmi2EnterInitializationMode"](c))
        s.append(f["fmi2ExitInitializationMode"](c))
        s.append(self.step(c))
        f["fmi2FreeInstance"](c)
        yield "doStep before initialisation, then Reset and a normal start", s

        c = self.instantiate()
        f["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0)
        s = [f["fmi2EnterInitializationMode"](c), f["fmi2EnterInitializationMode"](c)]
        f["fmi2FreeInstance"](c)
        yield "enterInitializationMode twice", s

        c = self.initialised()
        s = [self.get_reals(c, [999_999])]
        f["fmi2FreeInstance"](c)
        yield "getReal of an unknown value reference", s

        c = self.initialised()
        s = [self.set_reals(c, [self.inputs()[0]], [0.0]), f["fmi2SetReal"](c, None, 1, None)]
        f["fmi2FreeInstance"](c)
        yield "setReal with NULL arrays", s

        c = self.initialised()
        inputs = self.inputs()
        s = [self.set_reals(c, inputs, [math.nan] * len(inputs))]
        s.append(f["fmi2Reset"](c))
        f["fmi2FreeInstance"](c)
        yield "NaN into every Real input", s

        c = self.initialised()
        s = [self.set_reals(c, [inputs[0]], [math.inf]), self.step(c)]
        outputs = [v.valueReference for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]
        values = (fmi2Real * len(outputs))()
        s.append(f["fmi2GetReal"](c, (fmi2ValueReference * len(outputs))(*outputs), len(outputs), values))
        s.append("finite" if all(math.isfinite(v) for v in values) else "non-finite")
        f["fmi2FreeInstance"](c)
        yield "+inf into a Real input, then doStep and read every output", s

        tunable = self.tunable_or_fixed_real_parameter("tunable") or self.tunable_or_fixed_real_parameter("fixed")
        c = self.instantiate()
        f["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0)
        s = [self.set_reals(c, [tunable], [math.nan])]
        f["fmi2FreeInstance"](c)
        yield f"NaN into the parameter {tunable} before initialisation", s

        fixed = self.tunable_or_fixed_real_parameter("fixed")
        if fixed is not None:
            c = self.initialised()
            start = float(self.variables[fixed].start)
            s = [self.set_reals(c, [fixed], [start])]
            f["fmi2FreeInstance"](c)
            yield f"setReal of the fixed parameter {fixed} after initialisation", s

        c = self.initialised()
        s = [self.step(c, t=0.5)]
        f["fmi2FreeInstance"](c)
        yield "doStep at a communication point other than the FMU's time", s

        c = self.initialised()
        s = [self.step(c, h=-1e-3), f["fmi2Reset"](c)]
        f["fmi2FreeInstance"](c)
        yield "doStep with a negative step", s

        c = self.initialised()
        s = [self.step(c), f["fmi2Terminate"](c), self.set_reals(c, [inputs[0]], [0.0]), self.step(c, t=1e-3)]
        f["fmi2FreeInstance"](c)
        yield "setReal and doStep after terminate", s

        s = ["NULL" if self.instantiate(guid="{00000000-0000-0000-0000-000000000000}") is None else "non-NULL"]
        s.append("NULL" if self.instantiate(kind=0) is None else "non-NULL")
        yield "fmi2Instantiate with a wrong GUID, and as model exchange", s

    def run(self) -> None:
        for name, statuses in self.scenarios():
            errors = [m for status, m in self.messages if status >= ERROR]
            print("SCENARIO " + json.dumps({"name": name, "statuses": statuses, "messages": errors}), flush=True)
            self.messages.clear()
        shutil.rmtree(self.unzip, ignore_errors=True)
        print("DONE", flush=True)


if __name__ == "__main__":
    Probe(sys.argv[1]).run()
