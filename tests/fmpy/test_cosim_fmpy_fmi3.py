"""fmpy's FMI 3.0 loop over our FMI 3.0 FMUs equals `spine-cosim run` over the same archives:
SpinePlant and NeuroFuzzyController from `dist/fmi3/` (and mixed with the FMI 2.0 ones of
`dist/`), driven from Python by spine_fmpy's master on fmpy's FMU3Slave (the same calls in the
same order as the Rust master), against the Rust master's CSV, at every recorded point, both
algorithms.

Short runs: 0.2 s of load case 3 at 1 ms, recorded every step (the case whose transient is
largest, so that every step changes the trajectories). Tolerance 1e-9 relative, as for the FMI
2.0 comparison (test_cosim_fmpy.py): both sides make the same calls with the same doubles into the
same libraries, so the results are expected to be bit-identical, and 1e-9 leaves room only for
the text round trip of the CSV.
"""

from __future__ import annotations

import sys

import pytest
from conftest import REPO, dist_dir, fmu_path, missing

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.master import Experiment  # noqa: E402
from spine_fmpy.results import read_csv, write_csv  # noqa: E402
from spine_fmpy.rust import require_spine_cosim, run_spine_cosim  # noqa: E402
from spine_fmpy.spine import spine_system  # noqa: E402

RELATIVE_TOLERANCE = 1e-9
"""The bound; see the module docstring."""

CASE = 3
STOP_S = 0.2
STEP_S = 1e-3


def fmi3_path(model_id: str):
    """`dist/fmi3/<model_id>.fmu`, or skip/fail as conftest's `missing` says."""
    path = dist_dir() / "fmi3" / f"{model_id}.fmu"
    if not path.is_file():
        missing(f"{path} not found: run `cargo xtask dist`")
    return path


@pytest.fixture(scope="module")
def spine_cosim():
    """The spine-cosim binary (see spine_fmpy.rust.find_spine_cosim)."""
    return require_spine_cosim(missing)


def max_relative_difference(rows_a, rows_b) -> float:
    """Largest |a − b| / max(|a|, |b|) over every cell (0 where both are equal)."""
    worst = 0.0
    for a, b in zip(rows_a, rows_b):
        for x, y in zip(a, b):
            if x != y:
                worst = max(worst, abs(x - y) / max(abs(x), abs(y)))
    return worst


@pytest.mark.parametrize("algorithm", ["jacobi", "gauss-seidel"])
@pytest.mark.parametrize("standards", ["3+3", "2+3", "3+2"])
def test_fmpy_fmi3_loop_equals_spine_cosim(spine_cosim, tmp_path, algorithm, standards):
    plant_standard, controller_standard = standards.split("+")
    plant = fmi3_path("SpinePlant") if plant_standard == "3" else fmu_path("SpinePlant")
    controller = (
        fmi3_path("NeuroFuzzyController") if controller_standard == "3" else fmu_path("NeuroFuzzyController")
    )
    rust_csv = tmp_path / "rust.csv"
    run_spine_cosim(
        spine_cosim,
        [
            "run", "--case", str(CASE), "--plant", str(plant), "--controller", str(controller),
            "--algorithm", algorithm, "--stop", str(STOP_S), "--step", str(STEP_S),
            "--record-every", "1", "--out", str(rust_csv),
        ],
    )
    experiment = Experiment(stop=STOP_S, step=STEP_S, algorithm=algorithm, record_every=1)
    results = spine_system(plant, controller, CASE).run(experiment)
    assert results.failure is None, f"the fmpy run stopped: {results.failure}"
    python_csv = write_csv(tmp_path / "python.csv", results)

    rust_header, rust_rows = read_csv(rust_csv)
    python_header, python_rows = read_csv(python_csv)
    assert python_header == rust_header
    assert len(python_rows) == len(rust_rows) == 201, (len(python_rows), len(rust_rows))
    worst = max_relative_difference(rust_rows, python_rows)
    print(f"\nFMI {standards}, {algorithm}: max relative difference {worst:.3g}")
    assert worst <= RELATIVE_TOLERANCE, f"max relative difference {worst:.3g}"
