"""The two controller FMUs seen by an independent importer (fmpy): the same ports (the swap contract), the
sign convention, activations in [0, 1], tunable parameters, and FMU states that restore bit-identically."""

from __future__ import annotations

import shutil
import struct
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

TARGET_Z_MM = [10.0, 6.2, 3.0, 1.7, 0.4]
LEVELS = ["L1", "L2", "L3", "L4", "L5"]
MUSCLES = [f"{level}_{side}" for level in LEVELS for side in ("left", "right")]
CONTROLLERS = ["neuro_fuzzy_controller_fmu", "pid_controller_fmu"]


@pytest.fixture(params=CONTROLLERS)
def controller_fmu(request):
    """Each controller FMU in turn."""
    return request.getfixturevalue(request.param)


def variables(path):
    return {v.name: v for v in read_model_description(str(path)).modelVariables}


def test_both_controllers_have_the_same_ports(neuro_fuzzy_controller_fmu, pid_controller_fmu):
    ports = []
    for path in (neuro_fuzzy_controller_fmu, pid_controller_fmu):
        vs = variables(path)
        inputs = {n: v.unit for n, v in vs.items() if v.causality == "input"}
        activations = {n: v.unit for n, v in vs.items() if n.startswith("muscle.") and v.causality == "output"}
        ports.append((inputs, activations))
    expected_inputs = {f"node.{l}.z": "mm" for l in LEVELS} | {f"node.{l}.z_dot": "mm/s" for l in LEVELS}
    expected_outputs = {f"muscle.{m}.activation": "1" for m in MUSCLES}
    assert ports[0] == ports[1] == (expected_inputs, expected_outputs)


def test_targets_default_to_table_2(controller_fmu):
    vs = variables(controller_fmu)
    for level, z in zip(LEVELS, TARGET_Z_MM):
        v = vs[f"target.{level}.z"]
        assert v.causality == "parameter" and v.variability == "tunable" and v.unit == "mm"
        assert float(v.start) == z


def held_inputs(level_offsets_mm, stop_s=1.0):
    """A constant input signal for simulate_fmu: each node at target + offset, at rest."""
    names = [f"node.{l}.z" for l in LEVELS] + [f"node.{l}.z_dot" for l in LEVELS]
    dtype = [("time", np.float64)] + [(n, np.float64) for n in names]
    row = [TARGET_Z_MM[i] + level_offsets_mm[i] for i in range(5)] + [0.0] * 5
    return np.array([tuple([0.0] + row), tuple([stop_s] + row)], dtype=dtype)


def test_node_left_of_target_drives_its_right_muscle_only(controller_fmu):
    # L3 0.5 mm toward -Z of its target: only L3_right (origin at Z = +D) may pull, and it must.
    offsets = [0.0, 0.0, -0.5, 0.0, 0.0]
    outputs = [f"muscle.{m}.activation" for m in MUSCLES]
    result = simulate_fmu(
        str(controller_fmu),
        stop_time=1.0,
        step_size=1e-3,
        input=held_inputs(offsets),
        output=outputs,
        fmi_type="CoSimulation",
    )
    for name in outputs:
        values = result[name]
        assert np.all((values >= 0.0) & (values <= 1.0)), name
    assert result["muscle.L3_right.activation"][-1] > 0.05
    # The other nodes sit on target up to the round-off of fmpy's linear interpolation of the inputs
    # (~1e-16 mm), so their muscles stay off to within that: 1e-12 is far above it and far below any
    # real activation.
    for name in outputs:
        if name != "muscle.L3_right.activation":
            assert np.all(np.abs(result[name]) < 1e-12), f"{name} must stay off"
    assert np.all(result["muscle.L3_left.activation"] == 0.0), "the opposing muscle of L3 must stay off"


class Slave:
    """A thin driver over fmpy's FMU2Slave with variables by name."""

    def __init__(self, path, unzipped, name):
        md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.outputs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzipped,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set(self, values):
        self.fmu.setReal([self.vr[n] for n in values], list(values.values()))

    def step_along(self, k0, n, h=1e-3):
        """n steps from step k0 along an oscillating trajectory; returns the bytes of all outputs."""
        out = bytearray()
        for k in range(k0, k0 + n):
            t = k * h
            values = {}
            for i, level in enumerate(LEVELS):
                values[f"node.{level}.z"] = TARGET_Z_MM[i] + 0.6 * np.sin(7.0 * t + i)
                values[f"node.{level}.z_dot"] = 4.2 * np.cos(7.0 * t + i)
            self.set(values)
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            out += struct.pack(f"{len(self.outputs)}d", *self.fmu.getReal(self.outputs))
        return bytes(out)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def test_serialised_state_restores_bit_identically_in_another_instance(controller_fmu):
    unzipped = extract(str(controller_fmu))
    try:
        a = Slave(controller_fmu, unzipped, "a")
        a.step_along(0, 200)
        state = a.fmu.getFMUstate()
        serialised = a.fmu.serializeFMUstate(state)
        continued = a.step_along(200, 100)
        b = Slave(controller_fmu, unzipped, "b")
        restored = b.fmu.deSerializeFMUstate(serialised)
        b.fmu.setFMUstate(restored)
        assert b.step_along(200, 100) == continued
        a.fmu.freeFMUstate(state)
        b.fmu.freeFMUstate(restored)
        a.close()
        b.close()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)


def test_a_tunable_target_moves_the_set_point(controller_fmu):
    # Node L1 held exactly at Table 2: with the default target nothing activates; with the target raised
    # by 0.5 mm the node is now left of its target and L1_right must activate.
    unzipped = extract(str(controller_fmu))
    try:
        s = Slave(controller_fmu, unzipped, "tune")
        at_rest = {f"node.{l}.z": TARGET_Z_MM[i] for i, l in enumerate(LEVELS)}
        s.set(at_rest)
        for k in range(50):
            s.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        right = s.vr["muscle.L1_right.activation"]
        assert s.fmu.getReal([right]) == [0.0]
        s.set({"target.L1.z": TARGET_Z_MM[0] + 0.5})
        for k in range(50, 550):
            s.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        assert s.fmu.getReal([right])[0] > 0.01
        s.close()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)


def test_libcosim_loads_and_steps_both_controllers(neuro_fuzzy_controller_fmu, pid_controller_fmu):
    # libcosim's FMI Library parser is stricter than fmpy's; its step size is integer nanoseconds.
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    execution = CosimExecution.from_step_size(step_size=1_000_000)
    indices = {}
    for path in (neuro_fuzzy_controller_fmu, pid_controller_fmu):
        slave = CosimLocalSlave(fmu_path=str(path), instance_name=path.stem)
        indices[path.stem] = execution.add_local_slave(local_slave=slave)
        assert indices[path.stem] >= 0, f"libcosim rejected {path.name}"
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    assert execution.step(step_count=100)
    for name, index in indices.items():
        refs = [v.reference for v in execution.slave_variables(slave_index=index)
                if v.name.decode().endswith(".activation")]
        assert len(refs) == 10, name
        # inputs at their start values (Table 2, at rest): every activation stays 0
        assert observer.last_real_values(slave_index=index, variable_references=refs) == [0.0] * 10
