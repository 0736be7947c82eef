"""TransportDelay.fmu alone, driven by an independent importer (fmpy's FMU2Slave): the output is the
input held over each communication step, one delay earlier, as its modelDescription states. For a
delay that is a multiple k of the step the samples come out exactly k steps later; for any other
delay each sample comes out ceil(delay / step) steps later (the held input one delay earlier); until
then the outputs are the parameters y_start, held."""

from __future__ import annotations

import math
import shutil

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import fmu_path

CHANNELS = 10
STEP_S = 1e-3
STEPS = 40
INITIAL = [-(k + 1) * 1.5 for k in range(CHANNELS)]
"""y_start[k]: values no input takes, so that a held initial output cannot pass for an input."""


def sample(n: int, k: int) -> float:
    """The input of channel k over step n: distinct for every (step, channel)."""
    return 1000.0 * (k + 1) + n + 0.25 * math.sin(n)


@pytest.fixture(scope="module")
def unzipped():
    path = fmu_path("TransportDelay")
    directory = extract(str(path))
    yield path, directory
    shutil.rmtree(directory, ignore_errors=True)


def run_delay(unzipped, delay_s: float, steps: int = STEPS, step_s: float = STEP_S):
    """The outputs before the first step and after each of `steps` steps, inputs `sample(n, k)`."""
    path, directory = unzipped
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    u = [vr[f"u[{k + 1}]"] for k in range(CHANNELS)]
    y = [vr[f"y[{k + 1}]"] for k in range(CHANNELS)]
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=directory,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="delay")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.setReal([vr["delay"]], [delay_s])
        fmu.setReal([vr[f"y_start[{k + 1}]"] for k in range(CHANNELS)], INITIAL)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        outputs = [list(fmu.getReal(y))]
        for n in range(steps):
            fmu.setReal(u, [sample(n, k) for k in range(CHANNELS)])
            fmu.doStep(currentCommunicationPoint=n * step_s, communicationStepSize=step_s)
            outputs.append(list(fmu.getReal(y)))
        fmu.terminate()
    finally:
        fmu.freeInstance()
    return outputs


def expected(n: int, lag_steps: int) -> list[float]:
    """The outputs at t_n = n h of a delay of `lag_steps` whole steps: u of step n - lag, or y_start."""
    m = n - lag_steps
    return [sample(m, k) if m >= 0 else INITIAL[k] for k in range(CHANNELS)]


@pytest.mark.parametrize("steps_of_delay", [1, 3, 7])
def test_a_delay_of_whole_steps_shifts_every_sample_exactly(unzipped, steps_of_delay):
    outputs = run_delay(unzipped, steps_of_delay * STEP_S)
    for n, out in enumerate(outputs):
        # Exact: the samples pass through the line unchanged, bit for bit.
        assert out == expected(n, steps_of_delay), f"t = {n} steps"


@pytest.mark.parametrize("delay_in_steps", [0.3, 2.5, 4.999])
def test_a_delay_between_steps_is_the_held_input_one_delay_earlier(unzipped, delay_in_steps):
    # u is held over [t_m, t_m+1), so u(t_n - d) is the sample of the step holding t_n - d: the
    # one ceil(d / h) steps back.
    lag = math.ceil(delay_in_steps)
    outputs = run_delay(unzipped, delay_in_steps * STEP_S)
    for n, out in enumerate(outputs):
        assert out == expected(n, lag), f"d = {delay_in_steps} h, t = {n} steps"


def test_the_initial_output_is_held_until_one_delay_has_passed(unzipped):
    delay_steps = 25
    outputs = run_delay(unzipped, delay_steps * STEP_S, steps=delay_steps + 2)
    for n in range(delay_steps):
        assert outputs[n] == INITIAL, f"t = {n} steps, before one delay"
    assert outputs[delay_steps] == [sample(0, k) for k in range(CHANNELS)], "the first input, one delay on"
    assert outputs[delay_steps + 1] == [sample(1, k) for k in range(CHANNELS)]
