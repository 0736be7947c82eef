"""Each controller FMU holds the SpinePlant FMU (case 1 of Table 1) when an independent importer (fmpy)
couples them at the default 0.1 ms step, in two exchange orders:

- plant-first: plant outputs(t) -> controller inputs -> controller outputs (feed-through) -> plant inputs ->
  both step (what a Gauss-Seidel master that steps the plant first does);
- jacobi: both FMUs' outputs at t are read first, then every input is set, then both step (the controller's
  output the plant gets was computed from the previous measurement: one step more delay)."""

from __future__ import annotations

import shutil

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

LEVELS = ["L1", "L2", "L3", "L4", "L5"]
MUSCLES = [f"{level}_{side}" for level in LEVELS for side in ("left", "right")]
TARGET_Z_MM = [10.0, 6.2, 3.0, 1.7, 0.4]
STEP_S = 1e-4
STOP_S = 3.0


def instantiate(path, unzipped, name, parameters):
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=name,
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    if parameters:
        fmu.setReal([vr[n] for n in parameters], list(parameters.values()))
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, vr


@pytest.mark.parametrize("order", ["plant-first", "jacobi"])
@pytest.mark.parametrize("controller", ["neuro_fuzzy_controller_fmu", "pid_controller_fmu"])
def test_controller_fmu_holds_case_1(request, spine_plant_fmu, controller, order):
    """Every FMU with its default parameters (the plant's defaults are case 1)."""
    controller_fmu = request.getfixturevalue(controller)
    plant_dir = extract(str(spine_plant_fmu))
    ctrl_dir = extract(str(controller_fmu))
    try:
        plant, pvr = instantiate(spine_plant_fmu, plant_dir, "plant", {})
        ctrl, cvr = instantiate(controller_fmu, ctrl_dir, "controller", {})
        measured = [pvr[f"node.{l}.z"] for l in LEVELS] + [pvr[f"node.{l}.z_dot"] for l in LEVELS]
        fed = [cvr[f"node.{l}.z"] for l in LEVELS] + [cvr[f"node.{l}.z_dot"] for l in LEVELS]
        activations_out = [cvr[f"muscle.{m}.activation"] for m in MUSCLES]
        activations_in = [pvr[f"muscle.{m}.activation"] for m in MUSCLES]
        steps = round(STOP_S / STEP_S)
        tail_error = 0.0
        for k in range(steps):
            t = k * STEP_S
            if order == "jacobi":
                z, alpha = plant.getReal(measured), ctrl.getReal(activations_out)
                ctrl.setReal(fed, z)
                plant.setReal(activations_in, alpha)
            else:
                ctrl.setReal(fed, plant.getReal(measured))
                plant.setReal(activations_in, ctrl.getReal(activations_out))
            plant.doStep(currentCommunicationPoint=t, communicationStepSize=STEP_S)
            ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=STEP_S)
            if k >= steps - 500:
                z = plant.getReal(measured[:5])
                tail_error = max(tail_error, max(abs(a - b) for a, b in zip(TARGET_Z_MM, z)))
        # 0.05 mm: the controllers' settle band; both settle within 2 s in case 1 (measured with the cores).
        assert tail_error < 0.05, f"max |e| over the last 0.5 s: {tail_error} mm"
        for fmu in (plant, ctrl):
            fmu.terminate()
            fmu.freeInstance()
    finally:
        shutil.rmtree(plant_dir, ignore_errors=True)
        shutil.rmtree(ctrl_dir, ignore_errors=True)
