"""One sample of a study, run where it lands (in-process or on a Dask worker): a closed-loop
co-simulation on the package's fmpy master (`spine.spine_system`, `master.System`), or the plant's
static inverse from `spine-cosim statics --json` when only the steady state is asked for (falling
back to the co-simulation where the binary is absent). Returns the sample's status, reason and
outputs; never raises for a failure of the sample itself.

With method `spine-cosim` the same co-simulation is run by the Rust master (`spine-cosim run`,
whose rows equal the fmpy master's bit for bit: tests/fmpy/test_cosim_fmpy.py), a few times faster
than the fmpy loop; a worker without the binary runs it on the fmpy master instead.

Statuses: `ok`; `discard` (an FMU returned fmi2Discard from a step: e.g. the plant found the column
unstable); `fmi-error` (an FMU returned fmi2Error or fmi2Fatal); `statics-error` (`spine-cosim
statics` found no solution or refused the input); `error` (anything else the sample raised).
"""

from __future__ import annotations

import csv
import json
import re
import subprocess
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from fmpy.fmi1 import FMICallException

from ..master import Experiment, Results, UnpackedFmus
from ..paper import NODES
from ..rust import find_spine_cosim
from ..spine import spine_system
from .spec import ERROR_PREFIX, Output

UNPACKED = UnpackedFmus()
"""This process's extracted FMUs, shared by the samples it runs."""

STATICS_TIMEOUT_S = 300.0
"""Longest a `spine-cosim statics` call may take (it takes well under a second)."""

RUN_TIMEOUT_S = 3600.0
"""Longest a `spine-cosim run` of one sample may take (a 20 s run at 0.1 ms takes about 2 s)."""


@dataclass(frozen=True)
class SampleTask:
    """Everything a worker needs to run one sample (picklable; no paths: the FMUs are the
    worker's own copies)."""

    index: int
    case: int
    settings: tuple[tuple[str, str, float], ...]
    """(instance, variable, value) set after the case's Table 1 parameters, in order."""
    experiment: Experiment
    method: str
    outputs: tuple[Output, ...]
    targets_mm: tuple[float, ...]
    """The controller's target Z start values of L1..L5 (mm), before any setting."""

    def to_plain(self) -> dict:
        """The task as built-in types only: a Dask scheduler unpickles task arguments, and it
        need not have this package."""
        plain = asdict(self)
        plain["outputs"] = [asdict(o) for o in self.outputs]
        return plain

    @staticmethod
    def from_plain(plain: dict) -> SampleTask:
        """The inverse of `to_plain`."""
        return SampleTask(
            index=plain["index"],
            case=plain["case"],
            settings=tuple(tuple(s) for s in plain["settings"]),
            experiment=Experiment(**plain["experiment"]),
            method=plain["method"],
            outputs=tuple(Output(**o) for o in plain["outputs"]),
            targets_mm=tuple(plain["targets_mm"]),
        )


def run_sample(task, fmus: dict) -> dict:
    """Runs `task` (a SampleTask or its `to_plain` dict) with the FMU files `fmus` (instance -> path); returns {"status", "reason",
    "method", "outputs": {name: value or None}, "wall_s"}."""
    started = time.perf_counter()
    if isinstance(task, dict):
        task = SampleTask.from_plain(task)
    if task.method in ("statics", "spine-cosim"):
        binary = find_spine_cosim()
        if binary is not None:
            result = _statics(task, binary) if task.method == "statics" else _rust_cosimulation(task, fmus, binary)
        else:
            result = _cosimulation(task, fmus)
            result["reason"] = result["reason"] or (
                f"spine-cosim not found on this worker: co-simulated instead of {task.method} (on the fmpy master)")
    else:
        result = _cosimulation(task, fmus)
    result["wall_s"] = time.perf_counter() - started
    return result


def _row(status: str, reason: str, method: str, outputs: dict | None, task: SampleTask) -> dict:
    values = outputs if outputs is not None else {o.name: None for o in task.outputs}
    return {"status": status, "reason": " ".join(reason.split()), "method": method, "outputs": values}


def _cosimulation(task: SampleTask, fmus: dict) -> dict:
    extra = {f"{instance}.{variable}": value for instance, variable, value in task.settings}
    system = spine_system(Path(fmus["plant"]), Path(fmus["controller"]), task.case, extra, UNPACKED)
    read_after = [("controller", f"target.{node}.z") for node in NODES]
    try:
        results = system.run(task.experiment, read_after=read_after)
    except FMICallException as error:
        messages = "; ".join(f"{c.name}: {c.last_message()}" for c in system.components)
        return _row("fmi-error", f"{error} ({messages})", "cosimulation", None, task)
    except Exception as error:  # a sample's own failure is a row, not a lost sample
        return _row("error", f"{type(error).__name__}: {error}", "cosimulation", None, task)
    if results.failure is not None:
        status = "discard" if results.failure.status == "fmi2Discard" else "fmi-error"
        return _row(status, str(results.failure), "cosimulation", None, task)
    targets = [results.after[f"controller.target.{node}.z"] for node in NODES]
    return _row("ok", "", "cosimulation", reduce_results(task.outputs, results, targets), task)


def series_table(results: Results, targets_mm: list[float]) -> tuple[np.ndarray, dict]:
    """(times, {column: values}) of a run, with `error.Lk` = target − plant Z (mm) added."""
    data = np.asarray(results.rows, dtype=float)
    columns = {name: data[:, i + 1] for i, name in enumerate(results.columns)}
    for node, target in zip(NODES, targets_mm):
        columns[f"{ERROR_PREFIX}{node}"] = target - columns[f"plant.node.{node}.z"]
    return data[:, 0], columns


def reduce_output(output: Output, times: np.ndarray, columns: dict) -> float:
    """One output of a run: its columns combined per time, then reduced over its window."""
    stacked = np.vstack([columns[c] for c in output.columns])
    combine = output.combine
    if combine is None:
        series = stacked[0]
    elif combine == "sum":
        series = stacked.sum(axis=0)
    elif combine == "max":
        series = stacked.max(axis=0)
    elif combine == "min":
        series = stacked.min(axis=0)
    else:
        series = np.abs(stacked).max(axis=0)
    if output.window is not None:
        inside = (times >= output.window[0]) & (times <= output.window[1])
        times, series = times[inside], series[inside]
        if series.size == 0:
            return float("nan")
    take = output.take
    if take == "end":
        return float(series[-1])
    if take == "max":
        return float(series.max())
    if take == "min":
        return float(series.min())
    if take == "max_abs":
        return float(np.abs(series).max())
    if take == "time_of_max":
        return float(times[int(np.argmax(series))])
    if take == "time_of_min":
        return float(times[int(np.argmin(series))])
    return float(times[int(np.argmax(np.abs(series)))])


def reduce_results(outputs, results: Results, targets_mm: list[float]) -> dict:
    """Every output of a complete run, by name."""
    times, columns = series_table(results, targets_mm)
    return {o.name: reduce_output(o, times, columns) for o in outputs}


def value_text(value) -> str:
    """A setting as `spine-cosim --set` reads it: a whole number without a fraction (an Integer
    variable refuses `4.0`; a Real reads `4` as the same double), any other value as its shortest
    round-trip repr."""
    number = float(value)
    return str(int(number)) if number.is_integer() else repr(number)


def statics_arguments(task: SampleTask) -> list[str]:
    """The `spine-cosim statics` arguments of a sample: its case, JSON, and one `--set` per
    setting (the same overrides `spine-cosim run` takes)."""
    arguments = ["statics", "--case", str(task.case), "--json"]
    for instance, variable, value in task.settings:
        arguments += ["--set", f"{instance}.{variable}={value_text(value)}"]
    return arguments


def statics_values(summary: dict, targets_mm: list[float]) -> dict:
    """The columns of a static-inverse summary (`spine-cosim statics --json`), named as the
    co-simulation's (`plant.segment.L5_S1.compression`, `error.L1`, ...)."""
    values = {}
    for m in summary["muscles"]:
        values[f"plant.muscle.{m['name']}.force"] = m["force"]
        values[f"controller.muscle.{m['name']}.activation"] = m["activation"]
    for s in summary["segments"]:
        v = s["name"].replace("-", "_")
        for key in ("compression", "shear", "moment", "follower_angle"):
            if s.get(key) is not None:
                values[f"plant.segment.{v}.{key}"] = s[key]
    for node, target in zip(summary["nodes"], targets_mm):
        values[f"plant.node.{node['name']}.x"] = node["x"]
        values[f"plant.node.{node['name']}.z"] = node["z"]
        values[f"{ERROR_PREFIX}{node['name']}"] = target - node["z"]
    return values


def _targets(task: SampleTask) -> list[float]:
    targets = list(task.targets_mm)
    for instance, variable, value in task.settings:
        for k, node in enumerate(NODES):
            if instance == "controller" and variable == f"target.{node}.z":
                targets[k] = value
    return targets


def run_arguments(task: SampleTask, fmus: dict, out: Path) -> list[str]:
    """The `spine-cosim run` arguments of a sample: the spine system of `fmus`, its case, the
    experiment, one `--set` per setting, the CSV to write."""
    e = task.experiment
    arguments = ["run", "--plant", str(fmus["plant"]), "--controller", str(fmus["controller"]),
                 "--case", str(task.case), "--start", repr(e.start), "--stop", repr(e.stop), "--step", repr(e.step),
                 "--algorithm", e.algorithm, "--record-every", str(e.every())]
    for instance, variable, value in task.settings:
        arguments += ["--set", f"{instance}.{variable}={value_text(value)}"]
    return arguments + ["--out", str(out)]


def _rust_cosimulation(task: SampleTask, fmus: dict, binary: Path) -> dict:
    with tempfile.TemporaryDirectory(prefix="spine-sample-") as folder:
        out = Path(folder) / "run.csv"
        try:
            done = subprocess.run([str(binary), *run_arguments(task, fmus, out)], capture_output=True, text=True,
                                  timeout=RUN_TIMEOUT_S)
        except (OSError, subprocess.TimeoutExpired) as error:
            return _row("error", f"{binary}: {error}", "spine-cosim", None, task)
        if done.returncode != 0:
            lines = done.stderr.strip().splitlines() or [f"exit status {done.returncode}"]
            return _row(_failed_run_status(done.returncode, lines[-1]), lines[-1], "spine-cosim", None, task)
        try:
            with out.open(newline="", encoding="utf-8") as f:
                reader = csv.reader(f)
                header = next(reader)
                rows = [[_csv_number(x) for x in row] for row in reader]
            results = Results(header[1:], ["Real"] * (len(header) - 1), rows)
            outputs = reduce_results(task.outputs, results, _targets(task))
        except Exception as error:  # a sample's own failure is a row, not a lost sample
            return _row("error", f"{out.name} of spine-cosim run: {type(error).__name__}: {error}", "spine-cosim", None, task)
    return _row("ok", "", "spine-cosim", outputs, task)


def _failed_run_status(returncode: int, line: str) -> str:
    """The status of a `spine-cosim run` that exited with `returncode`, from its last stderr line:
    a step an FMU discarded, an FMU error, or anything else (killed, refused arguments)."""
    if returncode < 0:
        return "error"
    if re.search(r"\bfmi[23]Discard\b", line):
        return "discard"
    if re.search(r"\bfmi[23](Error|Fatal)\b", line):
        return "fmi-error"
    return "error"


def _csv_number(text: str) -> float:
    """A cell of `spine-cosim run`'s CSV: a number, or a Boolean output as 1/0."""
    if text in ("True", "true"):
        return 1.0
    if text in ("False", "false"):
        return 0.0
    return float(text)


def _statics(task: SampleTask, binary: Path) -> dict:
    try:
        done = subprocess.run(
            [str(binary), *statics_arguments(task)], capture_output=True, text=True, timeout=STATICS_TIMEOUT_S
        )
    except (OSError, subprocess.TimeoutExpired) as error:
        return _row("statics-error", f"{binary}: {error}", "statics", None, task)
    if done.returncode != 0:
        lines = done.stderr.strip().splitlines() or [f"exit status {done.returncode}"]
        return _row("statics-error", lines[-1], "statics", None, task)
    columns = statics_values(json.loads(done.stdout), _targets(task))
    times = np.zeros(1)
    outputs = {o.name: reduce_output(o, times, {c: np.array([columns[c]]) for c in o.columns}) for o in task.outputs}
    return _row("ok", "", "statics", outputs, task)
