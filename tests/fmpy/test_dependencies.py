"""The output dependencies each FMU declares in <ModelStructure> are the ones it has, found by probing,
for the FMI 2.0 and the FMI 3.0 archive of every FMU.

After initialisation (and a short warm-up that makes every dependency observable, see `WARM_UP`),
each input is changed alone, up and down, with no step in between, and every output is read again:
an output that changed depends directly on that input. The observed sets must equal the declared
`dependencies` of <ModelStructure><Outputs>, both ways: a declared dependency that never shows is as
much a failure as an undeclared one that does.
"""

from __future__ import annotations

import shutil

import pytest

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from conftest import fmu3_path

LEVELS = ["L1", "L2", "L3", "L4", "L5"]
TARGET_Z_MM = [10.0, 6.2, 3.0, 1.7, 0.4]
STEP_S = 1e-3
FMI3_IDS = {"SpinePlant", "NeuroFuzzyController", "PidController", "TransportDelay"}
"""The FMUs with an FMI 3.0 archive (xtask/src/fmus.rs)."""


def probe_deltas(name: str) -> list[float]:
    """The changes tried on input `name`: small against its range, large against round-off. Within
    the critic's error limit (0.5 mm) and its rate scale for the controllers' node inputs, so that
    the saturation of the critic signals cannot hide a dependency."""
    if name.endswith(".activation"):
        return [0.2, -0.2]
    if name.endswith(".z"):
        return [0.05, -0.05]
    if name.endswith(".z_dot"):
        return [0.5, -0.5]
    if name.startswith("load."):
        return [50.0, -50.0]
    if name.startswith("u["):
        return [1.0, -1.0]
    raise AssertionError(f"no probe step for input {name}: add one")


def set_node_offsets(fmu, vrs, offset_mm: float, rate_mm_per_s: float):
    for i, level in enumerate(LEVELS):
        fmu.setReal([vrs[f"node.{level}.z"]], [TARGET_Z_MM[i] + offset_mm])
        fmu.setReal([vrs[f"node.{level}.z_dot"]], [rate_mm_per_s])


def warm_up_controller(fmu, vrs, time_s: float) -> float:
    """Error and error rate toward one side, then the other, so that both muscles of every level
    have learnt weights on rules of both inputs (the neuro-fuzzy weights start at zero: before
    learning every activation is 0 whatever the inputs); then a probe point on target, where the
    rules both sides learnt overlap."""
    for offset, rate in ((0.3, 1.0), (-0.3, -1.0)):
        set_node_offsets(fmu, vrs, offset, rate)
        for _ in range(300):
            fmu.doStep(currentCommunicationPoint=time_s, communicationStepSize=STEP_S)
            time_s += STEP_S
    set_node_offsets(fmu, vrs, 0.0, 0.1)
    return time_s


def warm_up_plant(fmu, vrs, time_s: float) -> float:
    """A few steps with the muscles on, so that the state (and the muscles' velocities) is not the
    reference one; activations back at 0.3 for the probe (not at a clamp bound)."""
    muscles = [n for n in vrs if n.endswith(".activation")]
    for name in muscles:
        fmu.setReal([vrs[name]], [0.3])
    for _ in range(20):
        fmu.doStep(currentCommunicationPoint=time_s, communicationStepSize=STEP_S)
        time_s += STEP_S
    return time_s


def warm_up_delay(fmu, vrs, time_s: float) -> float:
    """Steps past the delay with every channel at its own value, so that the outputs are inputs
    held one delay earlier (not the initial outputs) when the probe changes an input."""
    for k, name in enumerate(n for n in vrs if n.startswith("u[")):
        fmu.setReal([vrs[name]], [0.1 * (k + 1)])
    for _ in range(20):
        fmu.doStep(currentCommunicationPoint=time_s, communicationStepSize=STEP_S)
        time_s += STEP_S
    return time_s


WARM_UP = {
    "SpinePlant": warm_up_plant,
    "TransportDelay": warm_up_delay,
    "NeuroFuzzyController": warm_up_controller,
    # At the start values every level sits on its target at rest with a zero integral: u = 0, so
    # the up and down probes each switch on one side.
    "PidController": lambda fmu, vrs, time_s: time_s,
}


def declared_dependencies(md) -> dict[str, set[str]]:
    declared = {}
    for unknown in md.outputs:
        assert unknown.dependencies is not None, f"{unknown.variable.name} declares no dependencies"
        assert unknown.dependenciesKind == ["dependent"] * len(unknown.dependencies)
        declared[unknown.variable.name] = {v.name for v in unknown.dependencies}
    return declared


def observed_dependencies(fmu, inputs, outputs, vrs) -> dict[str, set[str]]:
    out_vrs = [vrs[n] for n in outputs]
    base = fmu.getReal(out_vrs)
    observed = {n: set() for n in outputs}
    for name in inputs:
        (start,) = fmu.getReal([vrs[name]])
        for delta in probe_deltas(name):
            fmu.setReal([vrs[name]], [start + delta])
            changed = fmu.getReal(out_vrs)
            for out, a, b in zip(outputs, base, changed):
                if a != b:
                    observed[out].add(name)
        fmu.setReal([vrs[name]], [start])
        assert fmu.getReal(out_vrs) == base, f"outputs not restored after resetting {name}"
    return observed


class Fmi3AsFmi2:
    """An FMI 3.0 slave with the FMI 2.0 calls this test makes."""

    def __init__(self, fmu: FMU3Slave):
        self.fmu = fmu

    def getReal(self, vrs):
        return self.fmu.getFloat64(vrs)

    def setReal(self, vrs, values):
        self.fmu.setFloat64(vrs, values)

    def doStep(self, currentCommunicationPoint, communicationStepSize):
        self.fmu.doStep(currentCommunicationPoint, communicationStepSize)


def started(md, unzipped, version: int):
    """An initialised instance with FMI 2.0 method names."""
    args = dict(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="probe",
    )
    if version == 3:
        fmu = FMU3Slave(**args)
        fmu.instantiate()
        fmu.enterInitializationMode(startTime=0.0)
        fmu.exitInitializationMode()
        return fmu, Fmi3AsFmi2(fmu)
    fmu = FMU2Slave(**args)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, fmu


def test_declared_output_dependencies_are_the_probed_ones(model_id, packaged_fmu):
    """Every FMI 2.0 FMU of the manifest."""
    check_declared_dependencies(model_id, packaged_fmu, 2)


@pytest.mark.parametrize("fmi3_id", sorted(FMI3_IDS))
def test_declared_output_dependencies_are_the_probed_ones_in_fmi3(fmi3_id):
    """Every FMU with an FMI 3.0 archive."""
    check_declared_dependencies(fmi3_id, fmu3_path(fmi3_id), 3)


def check_declared_dependencies(model_id, path, version):
    """Probes the FMU at `path` (FMI `version`) and compares with its declared dependencies."""
    assert model_id in WARM_UP, f"{model_id}: add its warm-up to WARM_UP"
    md = read_model_description(str(path))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    declared = declared_dependencies(md)
    assert set(declared) == set(outputs)
    unzipped = extract(str(path))
    try:
        fmu, calls = started(md, unzipped, version)
        WARM_UP[model_id](calls, vrs, 0.0)
        observed = observed_dependencies(calls, inputs, outputs, vrs)
        fmu.terminate()
        fmu.freeInstance()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    undeclared = {o: sorted(observed[o] - declared[o]) for o in outputs if observed[o] - declared[o]}
    unseen = {o: sorted(declared[o] - observed[o]) for o in outputs if declared[o] - observed[o]}
    assert not undeclared, f"{model_id}: outputs change with inputs they do not declare: {undeclared}"
    assert not unseen, f"{model_id}: declared dependencies that probing never shows: {unseen}"
    # The point of the declarations: the plant's node outputs, which a master feeds back to the
    # controller, do not depend on any input (no algebraic loop through the controller).
    if model_id == "SpinePlant":
        assert all(not declared[o] for o in outputs if o.startswith("node."))
        assert declared["muscle.L1_left.force"] == {"muscle.L1_left.activation"}
