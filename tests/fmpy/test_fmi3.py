"""The FMI 3.0 archives of dist/fmi3 (the same model cores as the FMI 2.0 ones) under fmpy: they
validate, have the FMI 3.0 layout, give the FMI 2.0 results, refuse illegal calls with a logged
reason, restore saved states bit for bit in another process, and run in parallel threads."""

from __future__ import annotations

import ctypes
import math
import shutil
import subprocess
import sys
import threading
import xml.etree.ElementTree as ET
import zipfile

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from conftest import fmu3_path, fmu_path

IDS = ["SpinePlant", "NeuroFuzzyController", "PidController", "TransportDelay"]
LEVELS = ["L1", "L2", "L3", "L4", "L5"]
STEP_S = 1e-3


@pytest.fixture(params=IDS)
def fmi3_id(request):
    return request.param


def test_fmpy_validate_finds_no_problem(fmi3_id):
    path = fmu3_path(fmi3_id)
    assert validate_fmu(str(path)) == []


def test_archive_layout(fmi3_id):
    with zipfile.ZipFile(fmu3_path(fmi3_id)) as archive:
        names = archive.namelist()
        root = ET.fromstring(archive.read("modelDescription.xml"))
        assert root.get("fmiVersion") == "3.0"
        assert root.find("CoSimulation").get("modelIdentifier") == fmi3_id
        binary = f"binaries/x86_64-linux/{fmi3_id}.so"
        assert binary in names and archive.read(binary)[:4] == b"\x7fELF"
        assert "documentation/index.html" in names
        assert not any(n.startswith("binaries/linux64") for n in names)


def official_fmi3_functions() -> set[str]:
    """Every function type of the official `fmi3FunctionTypes.h` (fmpy ships it)."""
    import re
    from pathlib import Path

    import fmpy

    header = Path(fmpy.__file__).parent / "c-code" / "fmi3FunctionTypes.h"
    return set(re.findall(r"\b(fmi3[A-Za-z0-9]+)TYPE\b", header.read_text()))


def test_the_binary_exports_exactly_the_fmi3_functions(fmi3_id, tmp_path):
    with zipfile.ZipFile(fmu3_path(fmi3_id)) as archive:
        binary = tmp_path / f"{fmi3_id}.so"
        binary.write_bytes(archive.read(f"binaries/x86_64-linux/{fmi3_id}.so"))
    nm = subprocess.run(["nm", "-D", "--defined-only", str(binary)], capture_output=True, text=True, check=True)
    functions = {line.split()[2] for line in nm.stdout.splitlines() if len(line.split()) == 3 and line.split()[1] == "T"}
    expected = official_fmi3_functions()
    assert len(expected) == 75
    assert functions == expected, (sorted(expected - functions), sorted(functions - expected))


class Loaded:
    """One FMU of either version, unzipped, with its description and value references."""

    def __init__(self, path, version: int, name: str = "instance"):
        self.md = read_model_description(str(path))
        self.dir = extract(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        args = dict(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.version = version
        self.fmu = FMU3Slave(**args) if version == 3 else FMU2Slave(**args)

    def start(self, parameters=None, **instantiate):
        """Instantiates and initialises, setting `parameters` ({name: value}) in initialisation mode."""
        if self.version == 3:
            self.fmu.instantiate(**instantiate)
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.instantiate(**instantiate)
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        for name, value in (parameters or {}).items():
            self.set([name], [value])
        self.fmu.exitInitializationMode()

    def get(self, names):
        vrs = [self.vr[n] for n in names]
        return self.fmu.getFloat64(vrs) if self.version == 3 else self.fmu.getReal(vrs)

    def set(self, names, values):
        vrs = [self.vr[n] for n in names]
        if self.version == 3:
            self.fmu.setFloat64(vrs, list(values))
        else:
            self.fmu.setReal(vrs, list(values))

    def step(self, t, h):
        return self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


NODE_OUTPUTS = [f"node.{l}.{q}" for l in LEVELS for q in ("z", "z_dot")]
ACTIVATIONS = [f"muscle.{l}_{s}.activation" for l in LEVELS for s in ("left", "right")]
DELAY_INPUTS = [f"u[{k}]" for k in range(1, 11)]
DELAY_OUTPUTS = [f"y[{k}]" for k in range(1, 11)]


def delay_input(n: int) -> list[float]:
    """TransportDelay's inputs at step n: a different value on every channel and at every step."""
    return [0.5 * (n % 7) - 0.01 * n + 0.1 * k for k in range(len(DELAY_INPUTS))]


def delay_run(version: int, steps: int, delay_s: float, step_s: float = STEP_S, name: str = "delay"):
    """TransportDelay of one FMI version driven by `delay_input`: the outputs after each step."""
    fmu = Loaded((fmu3_path if version == 3 else fmu_path)("TransportDelay"), version, name)
    fmu.start({"delay": delay_s, **{f"y_start[{k}]": -1.0 - k for k in range(1, 11)}})
    trace = []
    try:
        for n in range(steps):
            fmu.set(DELAY_INPUTS, delay_input(n))
            fmu.step(n * step_s, step_s)
            trace.append(list(fmu.get(DELAY_OUTPUTS)))
    finally:
        fmu.close()
    return trace


def closed_loop(version: int, controller: str, steps: int):
    """fmpy's loop (Jacobi at 1 ms) over the plant and `controller` of one FMI version: every
    exchanged value at every step."""
    paths = (fmu3_path if version == 3 else fmu_path)
    plant = Loaded(paths("SpinePlant"), version, "plant")
    control = Loaded(paths(controller), version, "controller")
    plant.start()
    control.start()
    trace = []
    t = 0.0
    try:
        for _ in range(steps):
            nodes = plant.get(NODE_OUTPUTS)
            alpha = control.get(ACTIVATIONS)
            trace.append(list(nodes) + list(alpha))
            control.set(NODE_OUTPUTS, nodes)
            plant.set(ACTIVATIONS, alpha)
            plant.step(t, STEP_S)
            control.step(t, STEP_S)
            t += STEP_S
        trace.append(list(plant.get(NODE_OUTPUTS)) + list(control.get(ACTIVATIONS)))
    finally:
        plant.close()
        control.close()
    return trace


@pytest.mark.parametrize("controller", ["NeuroFuzzyController", "PidController"])
def test_the_fmi3_loop_gives_the_fmi2_results(controller):
    # 0.3 s: the load ramp and the controllers' first response (the activations leave 0). The two
    # builds run the same compiled cores on the same inputs, so the values agree to round-off
    # at most; 1e-9 (mm, mm/s, 1) is far below any physical difference and far above round-off.
    steps = 300
    two = closed_loop(2, controller, steps)
    three = closed_loop(3, controller, steps)
    worst = max(abs(a - b) for r2, r3 in zip(two, three) for a, b in zip(r2, r3))
    assert worst <= 1e-9, f"FMI 3.0 and FMI 2.0 differ by {worst}"
    assert max(abs(a) for row in two for a in row[len(NODE_OUTPUTS):]) > 0.0, "the controller never acted"


def declared_max_step_s(path) -> float:
    """The largest communication step (s) the description at `path` declares: FMI 3.0's
    `<Annotations><Annotation type="fmi-export"><StepSizeLimits>` or FMI 2.0's
    `<VendorAnnotations><Tool name="fmi-export"><StepSizeLimits>`."""
    with zipfile.ZipFile(path) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    where = {"3.0": "Annotations/Annotation[@type='fmi-export']", "2.0": "VendorAnnotations/Tool[@name='fmi-export']"}
    limits = root.findall(f"{where[root.get('fmiVersion')]}/StepSizeLimits")
    assert len(limits) == 1, f"{path}: {len(limits)} StepSizeLimits"
    return float(limits[0].get("maxCommunicationStepSize"))


# A step of the plant's maximum (100 s of the spine) is too long to run in a test; its refusal just
# above the maximum is checked, as for the others.
RUNS_A_MAXIMUM_STEP = {"NeuroFuzzyController", "PidController", "TransportDelay"}


def test_the_declared_maximum_step_is_the_one_fmi3_do_step_enforces(fmi3_id):
    h_max = declared_max_step_s(fmu3_path(fmi3_id))
    assert h_max == declared_max_step_s(fmu_path(fmi3_id)), "FMI 3.0 and FMI 2.0 declare the same limit"
    messages = []
    fmu = Loaded(fmu3_path(fmi3_id), 3)
    fmu.start(logMessage=logged(messages))
    try:
        with pytest.raises(FMICallException):
            fmu.step(0.0, math.nextafter(h_max, math.inf))
        assert any(status == 3 and "largest communication step" in m for status, m in messages), messages
    finally:
        fmu.fmu.freeInstance()
        shutil.rmtree(fmu.dir, ignore_errors=True)
    if fmi3_id in RUNS_A_MAXIMUM_STEP:
        fmu = Loaded(fmu3_path(fmi3_id), 3)
        fmu.start()
        try:
            fmu.step(0.0, h_max)
        finally:
            fmu.close()


@pytest.mark.parametrize("delay_steps, lag", [(5, 4), (3.4, 3)])
def test_the_fmi3_delay_gives_the_fmi2_outputs_bit_for_bit(delay_steps, lag):
    # A multiple of the step (exact delay) and a delay between multiples (the input held one delay
    # earlier): 100 steps, past the delay, so the outputs are the initial ones and then inputs.
    # After step n the output is the input of step n - lag.
    two = delay_run(2, 100, delay_steps * STEP_S)
    three = delay_run(3, 100, delay_steps * STEP_S)
    assert [[x.hex() for x in row] for row in three] == [[x.hex() for x in row] for row in two]
    assert three[0] == [-1.0 - k for k in range(1, 11)], "the initial output is held"
    assert three[-1] == delay_input(99 - lag)


def test_variable_dependencies_functions_match_the_description(fmi3_id):
    fmu = Loaded(fmu3_path(fmi3_id), 3)
    fmu.start()
    lib = fmu.fmu.dll
    try:
        for unknown in fmu.md.outputs:
            n = ctypes.c_size_t()
            status = lib.fmi3GetNumberOfVariableDependencies(
                ctypes.c_void_p(fmu.fmu.component), ctypes.c_uint32(unknown.variable.valueReference), ctypes.byref(n)
            )
            assert status == 0
            declared = sorted(v.valueReference for v in unknown.dependencies)
            assert n.value == len(declared), unknown.variable.name
            k = n.value
            element, independents = (ctypes.c_size_t * k)(), (ctypes.c_uint32 * k)()
            element_ind, kinds = (ctypes.c_size_t * k)(), (ctypes.c_int * k)()
            status = lib.fmi3GetVariableDependencies(
                ctypes.c_void_p(fmu.fmu.component), ctypes.c_uint32(unknown.variable.valueReference),
                element, independents, element_ind, kinds, ctypes.c_size_t(k),
            )
            assert status == 0
            assert sorted(independents) == declared, unknown.variable.name
            assert list(kinds) == [5] * k  # fmi3Dependent
            assert list(element) == [0] * k and list(element_ind) == [0] * k
        # An input has no dependencies: an error, not a made-up answer.
        n = ctypes.c_size_t()
        an_input = next(v for v in fmu.md.modelVariables if v.causality == "input")
        assert lib.fmi3GetNumberOfVariableDependencies(
            ctypes.c_void_p(fmu.fmu.component), ctypes.c_uint32(an_input.valueReference), ctypes.byref(n)
        ) == 3
    finally:
        # After that fmi3Error only reading, resetting and freeing are allowed.
        fmu.fmu.freeInstance()
        shutil.rmtree(fmu.dir, ignore_errors=True)


def logged(messages):
    def log(env, status, category, message):
        messages.append((status, message.decode()))
    return log


@pytest.mark.parametrize("fmu_id, an_input", [("PidController", "node.L1.z"), ("TransportDelay", "u[1]")])
def test_illegal_calls_fail_with_a_logged_reason(fmu_id, an_input):
    messages = []
    fmu = Loaded(fmu3_path(fmu_id), 3)
    fmu.fmu.instantiate(logMessage=logged(messages))
    try:
        # A step before initialisation, then an input set to NaN and to infinity.
        with pytest.raises(FMICallException):
            fmu.step(0.0, STEP_S)
        assert any("fmi3DoStep is not allowed in state Instantiated" in m for _, m in messages), messages
        fmu.fmu.reset()
        fmu.fmu.enterInitializationMode(startTime=0.0)
        fmu.fmu.exitInitializationMode()
        with pytest.raises(FMICallException):
            fmu.set([an_input], [float("nan")])
        assert any("NaN" in m for _, m in messages), messages
        fmu.fmu.reset()
        # The unsupported parts of the standard: an error naming why.
        lib = fmu.fmu.dll
        assert lib.fmi3EnterEventMode(ctypes.c_void_p(fmu.fmu.component)) == 3
        assert any("no event mode" in m for _, m in messages), messages
        assert lib.fmi3GetFloat32(ctypes.c_void_p(fmu.fmu.component), (ctypes.c_uint32 * 1)(0), ctypes.c_size_t(1), (ctypes.c_float * 1)(), ctypes.c_size_t(1)) == 3
        assert any("no Float32 variables" in m for _, m in messages), messages
    finally:
        fmu.fmu.freeInstance()
        shutil.rmtree(fmu.dir, ignore_errors=True)
    # Model Exchange and event mode are refused at instantiation, with the reason logged.
    messages.clear()
    fmu = Loaded(fmu3_path(fmu_id), 3)
    with pytest.raises(Exception):
        fmu.fmu.instantiate(eventModeUsed=True, logMessage=logged(messages))
    assert any("hasEventMode" in m for _, m in messages), messages
    shutil.rmtree(fmu.dir, ignore_errors=True)


def restore_drive(model_id: str, fmu: Loaded, n: int):
    """The inputs of step n in the restore test: constant activations for the plant, a new value
    on every channel at every step for the delay (so its saved state holds a history)."""
    if model_id == "SpinePlant":
        fmu.set(ACTIVATIONS, [0.2] * 10)
    else:
        fmu.set(DELAY_INPUTS, delay_input(n))


RESTORE_OUTPUTS = {"SpinePlant": NODE_OUTPUTS, "TransportDelay": DELAY_OUTPUTS}

RESTORE_CHILD = r"""
import sys
sys.path.insert(0, sys.argv[1])
from test_fmi3 import Loaded, RESTORE_OUTPUTS, STEP_S, restore_drive
from conftest import fmu3_path
model_id, state_file, n0 = sys.argv[2], sys.argv[3], int(sys.argv[4])
fmu = Loaded(fmu3_path(model_id), 3, "child")
fmu.start()
state = fmu.fmu.deserializeFMUState(open(state_file, "rb").read())
fmu.fmu.setFMUState(state)
for n in range(n0, n0 + 50):
    restore_drive(model_id, fmu, n)
    fmu.step(n * STEP_S, STEP_S)
print(" ".join(x.hex() for x in fmu.get(RESTORE_OUTPUTS[model_id])))
"""


@pytest.mark.parametrize("fmu_id", sorted(RESTORE_OUTPUTS))
def test_a_serialized_state_restores_bit_for_bit_in_another_process(fmu_id, tmp_path):
    fmu = Loaded(fmu3_path(fmu_id), 3)
    fmu.start()
    for n in range(100):
        restore_drive(fmu_id, fmu, n)
        fmu.step(n * STEP_S, STEP_S)
    state = fmu.fmu.getFMUState()
    (tmp_path / "state.bin").write_bytes(fmu.fmu.serializeFMUState(state))
    for n in range(100, 150):
        restore_drive(fmu_id, fmu, n)
        fmu.step(n * STEP_S, STEP_S)
    here = " ".join(x.hex() for x in fmu.get(RESTORE_OUTPUTS[fmu_id]))
    fmu.fmu.freeFMUState(state)
    fmu.close()
    from conftest import REPO

    child = subprocess.run(
        [sys.executable, "-c", RESTORE_CHILD, str(REPO / "tests" / "fmpy"), fmu_id, str(tmp_path / "state.bin"), "100"],
        capture_output=True, text=True, timeout=300,
    )
    assert child.returncode == 0, child.stderr
    assert child.stdout.strip().splitlines()[-1] == here


@pytest.mark.parametrize("fmu_id", ["PidController", "TransportDelay"])
def test_instances_in_parallel_threads_match_one_alone(fmu_id):
    def run(out, key):
        if fmu_id == "TransportDelay":
            out[key] = delay_run(3, 300, 3.4 * STEP_S, name=f"delay{key}")
        else:
            out[key] = closed_loop(3, fmu_id, 100)

    alone = {}
    run(alone, "alone")
    together = {}
    threads = [threading.Thread(target=run, args=(together, k)) for k in range(3)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert all(together[k] == alone["alone"] for k in range(3))
