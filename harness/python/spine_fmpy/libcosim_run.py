"""Runs the spine system in libcosimpy (OSP's libcosim) as a script, so that a test can run it in
a subprocess (a crash in the C++ library fails the test instead of killing pytest).

Usage: python -m spine_fmpy.libcosim_run run PLANT.fmu CONTROLLER.fmu CASE STOP_S STEP_NS [VAR=VALUE ...]
       python -m spine_fmpy.libcosim_run load F.fmu ...   (only add each FMU to an execution)

libcosim logs to stdout (FMI Library's parser messages among them, at every level with TRACE);
the result is the last line, `RESULT <json>`: the plant's muscle forces (N), node Z (mm), the
controller's activations (1) at the stop time, and whether simulate_until succeeded. Times are
integer nanoseconds, as libcosim requires.
"""

from __future__ import annotations

import json
import sys

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from .paper import MUSCLES, NODES, case_parameters


def load(paths: list[str]) -> int:
    """Adds each FMU to a fresh execution (libcosim parses and instantiates it); prints
    `RESULT {"indices": [...]}` (a negative index: refused)."""
    log_output_level(CosimLogLevel.TRACE)
    indices = []
    for i, path in enumerate(paths):
        execution = CosimExecution.from_step_size(step_size=1_000_000)
        indices.append(execution.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name=f"fmu{i}")))
    print("RESULT " + json.dumps({"indices": indices}), flush=True)
    return 0


def main(argv: list[str]) -> int:
    """Entry point; see the module documentation."""
    if argv[0] == "load":
        return load(argv[1:])
    if argv[0] != "run":
        raise SystemExit(f"unknown mode {argv[0]!r} (allowed: run, load)")
    plant_fmu, controller_fmu, case, stop_s, step_ns = argv[1:6]
    extra = dict(a.split("=", 1) for a in argv[6:])
    log_output_level(CosimLogLevel.TRACE)
    step_ns = int(step_ns)
    execution = CosimExecution.from_step_size(step_size=step_ns)
    plant = execution.add_local_slave(CosimLocalSlave(fmu_path=plant_fmu, instance_name="plant"))
    controller = execution.add_local_slave(CosimLocalSlave(fmu_path=controller_fmu, instance_name="controller"))
    if plant < 0 or controller < 0:
        print("RESULT " + json.dumps({"loaded": False}))
        return 1
    vr_plant = {v.name.decode(): v.reference for v in execution.slave_variables(plant)}
    vr_ctrl = {v.name.decode(): v.reference for v in execution.slave_variables(controller)}
    parameters = case_parameters(int(case))
    parameters.update({k: float(v) for k, v in extra.items()})
    for name, value in parameters.items():
        assert execution.real_initial_value(plant, vr_plant[name], float(value)), name
    connected = 0
    for node in NODES:
        for suffix in ("z", "z_dot"):
            name = f"node.{node}.{suffix}"
            if name in vr_ctrl:
                connected += execution.connect_real_variables(plant, vr_plant[name], controller, vr_ctrl[name]) == 0
    for muscle in MUSCLES:
        name = f"muscle.{muscle}.activation"
        connected += execution.connect_real_variables(controller, vr_ctrl[name], plant, vr_plant[name]) == 0
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    stop_ns = round(float(stop_s) * 1e9)
    ok = execution.simulate_until(target_time=stop_ns)
    status = execution.status()
    forces = observer.last_real_values(plant, [vr_plant[f"muscle.{m}.force"] for m in MUSCLES])
    z = observer.last_real_values(plant, [vr_plant[f"node.{n}.z"] for n in NODES])
    activations = observer.last_real_values(controller, [vr_ctrl[f"muscle.{m}.activation"] for m in MUSCLES])
    print(
        "RESULT "
        + json.dumps(
            {
                "loaded": True,
                "connected": connected,
                "ok": ok,
                "time_ns": status.current_time,
                "forces": forces,
                "z": z,
                "activations": activations,
            }
        ),
        flush=True,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
