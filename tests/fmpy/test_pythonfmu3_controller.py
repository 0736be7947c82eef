"""A third-party FMI 3.0 controller swapped in for ours, holding the posture.

pythonfmu3 (an FMI 3.0 exporter that is not ours) builds `PyPid3.fmu` from the Python class in
`pythonfmu3_pid.py` (a PID loop per level on our controllers' ports, with its own gains: see that
file); fmpy validates it; then it replaces our controller beside our FMI 3.0 SpinePlant
(`dist/fmi3/`), with nothing else changed, in load case 1 (Table 1's largest loads, the slowest to
settle): (a) in fmpy's FMI 3.0 loop (spine_fmpy's master on fmpy's FMU3Slave), (b) under `spine-cosim
run --controller` (the Rust master). Each run is 2 s at the default exchange step, 0.1 ms (the
physical one); Jacobi. At its end: max |e| below MAX_ERROR_MM, every muscle force finite and within
FORCE_TOLERANCE_N of the static inverse (`spine-cosim statics --case 1`), no level co-activated.
Both masters must give the same run, and so must our PidController with the same gains set (the
same law in Rust): the wrapper hands every value through unchanged, call for call.

What pythonfmu3's wrapper (0.3.4, its prebuilt `binaries/x86_64-linux` library from the wheel)
needs and does, as found here:
- It calls the Python C API without linking libpython. In a Python host (fmpy) the FMU's class runs
  in the host's own interpreter (it shares `sys.modules`, and the wrapper prepends the FMU's
  resources folder to `sys.path`). Any other host must load a shared libpython first: `spine-cosim
  run --preload` with the venv's base interpreter's (LIBDIR/LDLIBRARY; Debian's python3 has it in
  `libpython3.11-dev`, which `.ci/run` installs when it is missing), then the wrapper starts an
  embedded interpreter that sees the standard library and the FMU's copy of pythonfmu3 only.
- FMI 3.0 wants exactly one independent variable (fmpy validate reports its absence); pythonfmu3
  does not add it, so the class declares `time`. Setting a variable that has no setter (such as
  `time`) makes the wrapper return fmi3Fatal, not fmi3Error.
- `fmi3DoStep` never writes `eventHandlingNeeded` or `earlyReturn`, nor `terminateSimulation` when
  `do_step` returns a bool: an importer must initialise them (fmpy and our master set them false).
- No `dependencies` on the outputs: an importer assumes each activation depends on every input.
"""

from __future__ import annotations

import math
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest
from conftest import REPO, fmu3_path, missing

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.master import Experiment  # noqa: E402
from spine_fmpy.paper import MUSCLES, NODES  # noqa: E402
from spine_fmpy.results import read_csv, write_csv  # noqa: E402
from spine_fmpy.rust import require_spine_cosim, run_spine_cosim, statics  # noqa: E402
from spine_fmpy.spine import run_case  # noqa: E402

SOURCE = Path(__file__).with_name("pythonfmu3_pid.py")
"""The controller's Python class."""

MODEL_ID = "PyPid3"
"""Its class name, the FMU's model identifier."""

GAINS = {"kp": 0.1, "ki": 5.0, "kd": 0.001}
"""The gains of `pythonfmu3_pid.py` (1/mm, 1/(mm·s), s/mm), set in our PidController for the
comparison; `test_the_fmu_is_on_our_controllers_ports` checks they are the FMU's start values."""

CASE = 1
STOP_S = 2.0
"""2 s (20 000 steps): with a Python call per variable and step, (a) takes 3.5 s and (b) 3.3 s
(both spine-cosim runs) on the loaded 2-core machine; the gains settle the loop within it (see
`pythonfmu3_pid.py`)."""

MAX_ERROR_MM = 1e-3
"""|Z_target − Z| allowed at 2 s: four times the 2.6e-4 mm both runs reach (the loop is still
converging then: the same law gives 1.5e-2 mm at 1 s and 4.0e-6 mm at 3 s), and fifty times inside
the 0.05 mm the spine runs of `harness/tests/spine_run.rs` allow at 20 s."""

FORCE_TOLERANCE_N = 0.2
"""|F − F_static| allowed at 2 s: three times the largest difference reached (0.068 N, L2_right,
58.7 N against 58.8 N). At steady state statics alone decides the active forces, whatever the
controller."""

COACTIVATION = 1e-3
"""A level co-activates when both its muscles are above this (below 1 N at f_max = 800 N), as in
`harness/tests/spine_run.rs`."""

RELATIVE_TOLERANCE = 1e-9
"""Between runs that make the same IEEE operations in the same order: they are expected to be
bit-identical; 1e-9 leaves room only for the CSV's text round trip (as test_cosim_fmpy_fmi3.py)."""


@pytest.fixture(scope="module")
def controller_fmu(tmp_path_factory) -> Path:
    """`PyPid3.fmu`, built by pythonfmu3's command line from `pythonfmu3_pid.py`."""
    work = tmp_path_factory.mktemp("pythonfmu3")
    run = subprocess.run(
        [sys.executable, "-m", "pythonfmu3", "build", "-f", str(SOURCE), "-d", str(work)],
        cwd=work,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, f"pythonfmu3 build failed:\n{run.stdout}\n{run.stderr}"
    fmu = work / f"{MODEL_ID}.fmu"
    assert fmu.is_file(), f"pythonfmu3 wrote no {fmu}"
    return fmu


@pytest.fixture(scope="module")
def plant_fmu() -> Path:
    """Our FMI 3.0 SpinePlant."""
    return fmu3_path("SpinePlant")


@pytest.fixture(scope="module")
def spine_cosim() -> Path:
    """The spine-cosim binary (see spine_fmpy.rust.find_spine_cosim)."""
    return require_spine_cosim(missing)


@pytest.fixture(scope="module")
def static_inverse(spine_cosim) -> dict:
    """`spine-cosim statics --case 1 --json`."""
    return statics(spine_cosim, CASE)


@pytest.fixture(scope="module")
def fmpy_run(controller_fmu, plant_fmu, tmp_path_factory):
    """(a): (summary, CSV path) of the swapped system in fmpy's FMI 3.0 loop."""
    results, summary = run_case(plant_fmu, controller_fmu, CASE, Experiment(stop=STOP_S))
    assert results.failure is None, f"the fmpy run stopped: {results.failure}"
    return summary, write_csv(tmp_path_factory.mktemp("fmpy") / "fmpy.csv", results)


def libpython() -> Path:
    """The shared libpython of this interpreter (the venv's base), for spine-cosim's --preload."""
    path = Path(sysconfig.get_config_var("LIBDIR") or "") / (sysconfig.get_config_var("LDLIBRARY") or "")
    if not (path.is_file() and ".so" in path.name):
        version = f"{sys.version_info[0]}.{sys.version_info[1]}"
        missing(
            f"no shared libpython at {path} (LIBDIR/LDLIBRARY of {sys.executable}): pythonfmu3's "
            f"FMUs need it outside a Python host (Debian: libpython{version}-dev)"
        )
    return path


def check_posture(label: str, summary: dict, static_inverse: dict) -> None:
    """The end of a run holds the target posture with the static inverse's forces."""
    assert summary["time"] == pytest.approx(STOP_S, abs=1e-12), label
    error = summary["max_abs_error"]
    forces = {m["name"]: m["force"] for m in summary["muscles"]}
    static_forces = {m["name"]: m["force"] for m in static_inverse["muscles"]}
    assert sorted(forces) == sorted(static_forces) == sorted(MUSCLES), label
    worst = max(abs(forces[m] - static_forces[m]) for m in MUSCLES)
    print(f"\n{label}: max |e| = {error:.3g} mm, max |F - F_static| = {worst:.3g} N")
    assert error < MAX_ERROR_MM, f"{label}: max |e| = {error} mm"
    for muscle in MUSCLES:
        assert math.isfinite(forces[muscle]), f"{label}: {muscle} force {forces[muscle]}"
        assert abs(forces[muscle] - static_forces[muscle]) < FORCE_TOLERANCE_N, (
            f"{label}: {muscle} force {forces[muscle]} N vs statics {static_forces[muscle]} N"
        )
    activations = {m["name"]: m["activation"] for m in summary["muscles"]}
    for node in NODES:
        left, right = activations[f"{node}_left"], activations[f"{node}_right"]
        assert min(left, right) <= COACTIVATION, f"{label}: {node} co-activates ({left}, {right})"


def max_relative_difference(rows_a, rows_b) -> float:
    """Largest |a − b| / max(|a|, |b|) over every cell (0 where both are equal)."""
    worst = 0.0
    for a, b in zip(rows_a, rows_b, strict=True):
        for x, y in zip(a, b, strict=True):
            if x != y:
                worst = max(worst, abs(x - y) / max(abs(x), abs(y)))
    return worst


def test_fmpy_validates_the_fmu(controller_fmu):
    from fmpy.validation import validate_fmu

    problems = validate_fmu(str(controller_fmu))
    assert problems == [], f"fmpy validate on {controller_fmu.name}: {problems}"


def test_the_fmu_is_on_our_controllers_ports(controller_fmu, plant_fmu):
    from fmpy import read_model_description

    ours = read_model_description(str(fmu3_path("PidController")))
    theirs = read_model_description(str(controller_fmu))
    plant = read_model_description(str(plant_fmu))
    assert theirs.fmiVersion == "3.0" and theirs.coSimulation is not None
    assert "PythonFMU3" in theirs.generationTool, theirs.generationTool

    def names(md, causality):
        return sorted(v.name for v in md.modelVariables if v.causality == causality)

    activations = sorted(f"muscle.{m}.activation" for m in MUSCLES)
    assert names(theirs, "input") == names(ours, "input")
    assert names(theirs, "output") == activations
    assert set(activations) <= set(names(ours, "output"))
    assert set(names(theirs, "input")) <= set(names(plant, "output"))
    assert set(activations) <= set(names(plant, "input"))
    starts = {v.name: float(v.start) for v in theirs.modelVariables if v.causality == "parameter"}
    assert {name: starts[f"pid.{name}"] for name in GAINS} == GAINS
    assert [starts[f"target.{node}.z"] for node in NODES] == [
        float(v.start) for v in ours.modelVariables if v.name.startswith("target.")
    ]


def test_it_holds_the_posture_in_fmpys_fmi3_loop(fmpy_run, static_inverse):
    summary, _ = fmpy_run
    check_posture("fmpy FMI 3.0 loop, SpinePlant + PyPid3", summary, static_inverse)


def test_it_holds_the_posture_under_spine_cosim(
    controller_fmu, plant_fmu, spine_cosim, static_inverse, fmpy_run, tmp_path
):
    import json

    common = ["run", "--case", str(CASE), "--plant", str(plant_fmu), "--stop", str(STOP_S)]
    theirs_csv = tmp_path / "pythonfmu3.csv"
    summary = json.loads(
        run_spine_cosim(
            spine_cosim,
            [*common, "--controller", str(controller_fmu), "--preload", str(libpython()),
             "--out", str(theirs_csv), "--json"],
        )
    )
    check_posture("spine-cosim, SpinePlant + PyPid3", summary, static_inverse)

    header, rows = read_csv(theirs_csv)
    assert all(math.isfinite(x) for row in rows for x in row), "a non-finite value in the run"
    fmpy_header, fmpy_rows = read_csv(fmpy_run[1])
    assert fmpy_header == header
    assert len(rows) == len(fmpy_rows) == 201, (len(rows), len(fmpy_rows))
    worst = max_relative_difference(rows, fmpy_rows)
    print(f"spine-cosim vs fmpy, PyPid3: max relative difference {worst:.3g}")
    assert worst <= RELATIVE_TOLERANCE, f"spine-cosim and fmpy differ by {worst:.3g} (relative)"

    ours_csv = tmp_path / "pid.csv"
    gains = [
        f"controller.pid.{node}.{name}={value!r}" for node in NODES for name, value in GAINS.items()
    ]
    run_spine_cosim(
        spine_cosim,
        [*common, "--controller", str(fmu3_path("PidController")), "--out", str(ours_csv),
         *[arg for gain in gains for arg in ("--set", gain)]],
    )
    ours_header, ours_rows = read_csv(ours_csv)
    assert set(header) <= set(ours_header), sorted(set(header) - set(ours_header))
    pick = [0] + [ours_header.index(name) + 1 for name in header]
    worst = max_relative_difference(rows, [[row[i] for i in pick] for row in ours_rows])
    print(f"PyPid3 vs our PidController with its gains: max relative difference {worst:.3g}")
    assert worst <= RELATIVE_TOLERANCE, f"the same law in Rust differs by {worst:.3g} (relative)"
