"""The importers of the venv work on this machine, independently of our FMUs.

pythonfmu builds a one-line FMU (y = a + b); fmpy simulates it and libcosimpy (OSP's libcosim,
bundled in its wheel) loads and steps it. When a test of our FMUs fails in an importer, this
file tells whether the importer itself works here.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ADDER = textwrap.dedent(
    """
    from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


    class Adder(Fmi2Slave):
        description = "y = a + b"

        def __init__(self, **kwargs):
            super().__init__(**kwargs)
            self.a = 1.5
            self.b = 2.25
            self.y = 0.0
            self.register_variable(Real("a", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
            self.register_variable(Real("b", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
            self.register_variable(Real("y", causality=Fmi2Causality.output))

        def do_step(self, current_time, step_size):
            self.y = self.a + self.b
            return True
    """
)


@pytest.fixture(scope="module")
def adder_fmu(tmp_path_factory) -> Path:
    work = tmp_path_factory.mktemp("adder")
    (work / "adder.py").write_text(ADDER, encoding="utf-8")
    run = subprocess.run(
        [sys.executable, "-m", "pythonfmu", "build", "-f", "adder.py", "-d", str(work)],
        cwd=work,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, f"pythonfmu build failed:\n{run.stdout}\n{run.stderr}"
    fmu = work / "Adder.fmu"
    assert fmu.is_file(), f"pythonfmu wrote no {fmu}"
    return fmu


def test_fmpy_simulates_a_pythonfmu_fmu(adder_fmu):
    from fmpy import simulate_fmu

    result = simulate_fmu(str(adder_fmu), stop_time=1.0, output_interval=0.25, start_values={"a": 2.0})
    # Exact in binary floating point: 2.0 + 2.25.
    assert result["y"][-1] == 4.25


def test_libcosimpy_runs_a_pythonfmu_fmu(adder_fmu):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    execution = CosimExecution.from_step_size(step_size=100_000_000)  # 0.1 s in ns
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=str(adder_fmu), instance_name="adder"))
    assert index >= 0, "libcosim refused the FMU"
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    names = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    assert set(names) == {"a", "b", "y"}, names
    assert execution.real_initial_value(index, names["a"], 2.5)
    assert execution.simulate_until(target_time=1_000_000_000)  # 1 s in ns
    # Exact in binary floating point: 2.5 + 2.25.
    assert observer.last_real_values(index, [names["y"]]) == [4.75]
