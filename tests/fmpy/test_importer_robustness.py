"""What a careless Python importer does to our FMUs: illegal call sequences and NaN/inf inputs get
error statuses with a logged reason and the process survives; two instances driven from two Python
threads give identical results.

The call sequences run in a subprocess (`python -m spine_fmpy.call_probe F.fmu`), so a crash of an
FMU is a failed test, not a dead pytest. Statuses are fmi2Status numbers: 0 OK, 1 Warning,
2 Discard, 3 Error.
"""

from __future__ import annotations

import json
import subprocess
import sys
import threading

import pytest
from conftest import REPO
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.paper import MUSCLES, NODES, case_parameters  # noqa: E402

OK, WARNING, ERROR = 0, 1, 3

# Expected statuses per scenario of spine_fmpy.call_probe (the fixed-parameter scenario exists for
# FMUs that have a fixed Real parameter). "logged" is how many error messages the FMU must log.
EXPECTED = {
    "doStep before initialisation, then Reset and a normal start": ([ERROR, ERROR, OK, OK, OK, OK, OK], 2),
    "enterInitializationMode twice": ([OK, ERROR], 1),
    "getReal of an unknown value reference": ([ERROR], 1),
    "setReal with NULL arrays": ([OK, ERROR], 1),
    "NaN into every Real input": ([ERROR, OK], 1),
    "doStep at a communication point other than the FMU's time": ([ERROR], 1),
    "doStep with a negative step": ([ERROR, OK], 1),
    "setReal and doStep after terminate": ([OK, OK, ERROR, ERROR], 2),
    "fmi2Instantiate with a wrong GUID, and as model exchange": (["NULL", "NULL"], 2),
}



STEP_S = 1e-4
"""The spine system's default exchange step (s)."""

def probe(path) -> list[dict]:
    done = subprocess.run(
        [sys.executable, "-m", "spine_fmpy.call_probe", str(path)],
        cwd=REPO / "harness" / "python",
        capture_output=True,
        text=True,
        timeout=120,
    )
    scenarios = [json.loads(line[9:]) for line in done.stdout.splitlines() if line.startswith("SCENARIO ")]
    last = scenarios[-1]["name"] if scenarios else "(none)"
    assert done.returncode == 0 and done.stdout.rstrip().endswith("DONE"), (
        f"the probe process exited with {done.returncode} after scenario {last!r}:\n{done.stderr[-3000:]}"
    )
    return scenarios


def test_illegal_calls_get_error_statuses_and_the_process_survives(packaged_fmu):
    scenarios = {s["name"]: s for s in probe(packaged_fmu)}
    for name, (statuses, logged) in EXPECTED.items():
        got = scenarios.pop(name)
        assert got["statuses"] == statuses, f"{name}: statuses {got['statuses']}, expected {statuses}"
        assert len(got["messages"]) == logged and all(got["messages"]), f"{name}: logged {got['messages']}"
    nan_parameter = next(n for n in scenarios if n.startswith("NaN into the parameter"))
    assert scenarios.pop(nan_parameter)["statuses"] == [ERROR], nan_parameter
    fixed = [n for n in scenarios if n.startswith("setReal of the fixed parameter")]
    for name in fixed:
        assert scenarios.pop(name)["statuses"] == [ERROR], name
    # +inf is not refused by setReal; the step after it must not pass silently (the plant clamps the
    # activation with a warning, the controllers refuse the step), and what is read stays finite.
    inf = scenarios.pop("+inf into a Real input, then doStep and read every output")
    set_status, step_status, get_status, finite = inf["statuses"]
    assert set_status in (OK, ERROR) and step_status in (WARNING, ERROR), inf
    assert get_status != OK or finite == "finite", inf
    assert not scenarios, f"scenarios without an expectation: {list(scenarios)}"


def closed_loop(plant_dir, plant_md, controller_dir, controller_md, name: str, steps: int, out: list):
    """Case 3 at the default 0.1 ms exchange for `steps` steps (Jacobi, as the master); appends every
    step's ten forces (N) and five node Z (mm) to `out`."""
    def slave(directory, md, instance):
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=directory, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=instance)
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        return fmu, {v.name: v.valueReference for v in md.modelVariables}

    plant, pvr = slave(plant_dir, plant_md, f"plant-{name}")
    controller, cvr = slave(controller_dir, controller_md, f"controller-{name}")
    parameters = case_parameters(3)
    plant.setReal([pvr[k] for k in parameters], list(parameters.values()))
    for fmu in (plant, controller):
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
    measured = [f"node.{n}.{q}" for q in ("z", "z_dot") for n in NODES]
    activations = [f"muscle.{m}.activation" for m in MUSCLES]
    recorded = [pvr[f"muscle.{m}.force"] for m in MUSCLES] + [pvr[f"node.{n}.z"] for n in NODES]
    for k in range(steps):
        a = controller.getReal([cvr[n] for n in activations])
        z = plant.getReal([pvr[n] for n in measured])
        plant.setReal([pvr[n] for n in activations], a)
        controller.setReal([cvr[n] for n in measured], z)
        plant.doStep(k * STEP_S, STEP_S)
        controller.doStep(k * STEP_S, STEP_S)
        out.append(plant.getReal(recorded))
    for fmu in (plant, controller):
        fmu.terminate()
        fmu.fmi2FreeInstance(fmu.component)


def test_two_instances_in_two_threads_match_one_alone(spine_plant_fmu, neuro_fuzzy_controller_fmu):
    """Both pairs of instances share one loaded library each (same unzip directory, so the same
    dlopen handle): any global state would mix them. ctypes releases the GIL around every FMU call,
    so the two threads' steps do interleave. Equality is exact: same inputs, same code."""
    plant_dir, controller_dir = extract(str(spine_plant_fmu)), extract(str(neuro_fuzzy_controller_fmu))
    plant_md, controller_md = read_model_description(str(spine_plant_fmu)), read_model_description(str(neuro_fuzzy_controller_fmu))
    steps = 1500
    alone: list = []
    closed_loop(plant_dir, plant_md, controller_dir, controller_md, "alone", steps, alone)
    outs: list[list] = [[], []]
    errors: list = []

    def worker(i):
        try:
            closed_loop(plant_dir, plant_md, controller_dir, controller_md, f"thread{i}", steps, outs[i])
        except Exception as error:  # reported below: a thread's exception must fail the test
            errors.append(error)

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    assert not errors, errors
    assert len(outs[0]) == len(outs[1]) == len(alone) == steps
    for k in range(steps):
        assert outs[0][k] == alone[k] and outs[1][k] == alone[k], f"step {k} differs"
    # Not a vacuous comparison: the loop moved (forces rise from 0 while the load ramps).
    assert max(abs(f) for f in alone[-1][:10]) > 1.0, alone[-1]


@pytest.fixture(autouse=True)
def _no_leftover_threads():
    before = threading.active_count()
    yield
    assert threading.active_count() == before, "a test left threads running"
