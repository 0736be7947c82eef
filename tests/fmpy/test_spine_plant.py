"""SpinePlant.fmu under fmpy alone: validation, open-loop runs that settle or stop at the
instability through the standard statuses (with the FMU's logged reason), and a serialised FMU state
that continues bit-identically in another Python process."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

CASE_1_LOADS = [635.0, 0.0, 0.0, 0.0, 0.0]  # paper Table 1, the FMU's defaults
NODES = ["L1", "L2", "L3", "L4", "L5"]


def test_validate_reports_no_problem(spine_plant_fmu):
    assert validate_fmu(str(spine_plant_fmu)) == []


def test_small_loads_with_zero_activations_settle(spine_plant_fmu):
    # 10 N per level, 50 N in all, is far below the column's ~130 N Euler load: the open-loop column
    # deflects a little and comes to rest (mass-proportional damping, see the FMU's documentation).
    # The creep is overdamped and decays about as k / (α m): with the first defaults' 50 kg
    # vertebrae at a time constant of ≈ 6.5 s (measured then: |z_dot| ≤ 1.5e-2 mm/s at 20 s, 5e-9
    # at 120 s); the default 1.8 kg slices settle sooner. The run lasts 120 s of model time at a
    # 10 ms step (the plant alone needs no fine exchange: it sub-steps at 1 ms inside a step), not
    # at the DefaultExperiment's 0.1 ms, which is for the closed loop.
    stop_s = 120.0
    start = {f"load.{n}.P": 10.0 for n in NODES}
    outputs = [f"node.{n}.z" for n in NODES] + [f"node.{n}.z_dot" for n in NODES]
    result = simulate_fmu(
        str(spine_plant_fmu), stop_time=stop_s, step_size=0.01, output_interval=0.01, start_values=start, output=outputs
    )
    assert result["time"][-1] == stop_s, "the run must reach the stop time"
    last_second = result[result["time"] >= stop_s - 1.0]
    for n in NODES:
        # At rest: velocities below 1e-6 mm/s (the run shows ~1e-8), positions constant to 1e-6 mm.
        assert np.abs(last_second[f"node.{n}.z_dot"]).max() < 1e-6, n
        z = last_second[f"node.{n}.z"]
        assert np.ptp(z) < 1e-6, n
        assert np.isfinite(z).all(), n


def test_case_1_with_zero_activations_stops_at_the_instability(spine_plant_fmu):
    messages = []

    def logger(_env, _name, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    result = simulate_fmu(
        str(spine_plant_fmu), stop_time=20.0, output=["node.L1.z"], logger=logger
    )
    # fmpy stops at fmi2Discard + fmi2Terminated and records the last successful time.
    stop = result["time"][-1]
    assert 0.0 < stop < 20.0, f"case 1 without muscles must fall before 20 s, stopped at {stop} s"
    discards = [m for m in messages if m[1] == "logStatusDiscard"]
    assert discards, f"no logStatusDiscard message among {messages}"
    status, _, text = discards[-1]
    assert status == 2 and "unstable" in text and "L1" in text, discards[-1]
    # The Python process survived and the library is still usable: a stable run works afterwards.
    again = simulate_fmu(
        str(spine_plant_fmu), stop_time=0.5, start_values={"load.L1.P": 20.0}, output=["node.L1.z"]
    )
    assert again["time"][-1] == 0.5


def _vrs(md, names):
    by_name = {v.name: v.valueReference for v in md.modelVariables}
    return [by_name[n] for n in names]


def test_serialized_state_continues_bit_identically_in_another_process(spine_plant_fmu, tmp_path):
    md = read_model_description(str(spine_plant_fmu))
    unzipped = str(extract(str(spine_plant_fmu), unzipdir=str(tmp_path / "fmu")))
    outputs = [f"node.{n}.z" for n in NODES] + ["muscle.L1_left.force", "segment.L5_S1.compression"]
    activations = [f"muscle.{n}_{s}.activation" for n in NODES for s in ("left", "right")]
    fmu = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="first",
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal(_vrs(md, [f"load.{n}.P" for n in NODES]), [60.0] * 5)
    fmu.exitInitializationMode()
    h = 0.01
    for k in range(10):
        fmu.setReal(_vrs(md, activations), [0.01 * ((k + m) % 3) for m in range(10)])
        fmu.doStep(k * h, h)
    state = fmu.getFMUstate()
    data = bytes(fmu.serializeFMUstate(state))
    fmu.freeFMUstate(state)
    fmu.doStep(10 * h, h)
    expected = [float(x).hex() for x in fmu.getReal(_vrs(md, outputs))]
    fmu.terminate()
    fmu.freeInstance()

    (tmp_path / "state.bin").write_bytes(data)
    script = textwrap.dedent(
        f"""
        import json, sys
        from fmpy.fmi2 import FMU2Slave
        fmu = FMU2Slave(guid={md.guid!r}, unzipDirectory={unzipped!r},
                        modelIdentifier="SpinePlant", instanceName="second")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        state = fmu.deSerializeFMUstate(open({str(tmp_path / 'state.bin')!r}, "rb").read())
        fmu.setFMUstate(state)
        fmu.freeFMUstate(state)
        fmu.doStep({10 * h!r}, {h!r})
        print(json.dumps([float(x).hex() for x in fmu.getReal({_vrs(md, outputs)!r})]))
        fmu.terminate()
        fmu.freeInstance()
        """
    )
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout.strip().splitlines()[-1]) == expected


def test_libcosimpy_loads_and_steps_the_fmu(spine_plant_fmu):
    # libcosim parses with the FMI Library, stricter than fmpy; its times are integer nanoseconds.
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    execution = CosimExecution.from_step_size(step_size=10_000_000)  # 10 ms in ns
    index = execution.add_local_slave(
        CosimLocalSlave(fmu_path=str(spine_plant_fmu), instance_name="plant")
    )
    assert index >= 0, "libcosim refused SpinePlant.fmu"
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    assert "node.L1.z" in refs and "muscle.L5_right.activation" in refs
    assert execution.real_initial_value(index, refs["load.L1.P"], 20.0)  # below buckling
    assert execution.simulate_until(target_time=500_000_000)  # 0.5 s in ns
    [z] = observer.last_real_values(index, [refs["node.L1.z"]])
    # Under 20 N the top vertebra moves a little from its Table 2 position Z = 10 mm.
    assert 9.0 < z < 13.0, z
