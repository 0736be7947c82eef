"""SpinePlant + NeuroFuzzyController co-simulated from Python with fmpy's FMU2Slave objects
(harness/python/spine_fmpy, the same calls in the same order as the Rust master) equal the Rust
master's CSV (`spine-cosim run --case 3 --out F.csv`) at every recorded point, for both
algorithms, and give the same JSON summary.

Tolerance 1e-9 relative (the bound set for two masters making the same calls). Both sides make the same FMI calls with the same doubles into the
same libraries, so the results are in fact expected to be bit-identical; 1e-9 leaves room only for
the text round trip of the CSV (both write shortest round-trip reprs, so that is exact too).
The measured difference is printed (pytest -s) for the report.
"""

from __future__ import annotations

import json
import sys
import time

import pytest
from conftest import REPO, dist_dir, missing

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.master import Experiment  # noqa: E402
from spine_fmpy.results import read_csv, write_csv  # noqa: E402
from spine_fmpy.rust import require_spine_cosim, run_spine_cosim  # noqa: E402
from spine_fmpy.spine import run_case  # noqa: E402

RELATIVE_TOLERANCE = 1e-9
"""The bound; see the module docstring."""

CASE = 3


@pytest.fixture(scope="module")
def spine_cosim():
    """The spine-cosim binary (see spine_fmpy.rust.find_spine_cosim)."""
    return require_spine_cosim(missing)


def max_relative_difference(rows_a, rows_b) -> tuple[float, int, int]:
    """Largest |a − b| / max(|a|, |b|) over every cell (0 where both are equal, including 0 = 0),
    with the row and column where it occurs."""
    worst = (0.0, -1, -1)
    for i, (a, b) in enumerate(zip(rows_a, rows_b)):
        for j, (x, y) in enumerate(zip(a, b)):
            if x != y:
                d = abs(x - y) / max(abs(x), abs(y))
                if d > worst[0]:
                    worst = (d, i, j)
    return worst


@pytest.mark.parametrize("algorithm", ["jacobi", "gauss-seidel"])
def test_fmpy_master_equals_the_rust_master_csv(spine_cosim, spine_plant_fmu, neuro_fuzzy_controller_fmu, tmp_path, algorithm):
    rust_csv = tmp_path / "rust.csv"
    started = time.perf_counter()
    rust_json = run_spine_cosim(
        spine_cosim,
        ["run", "--case", str(CASE), "--algorithm", algorithm, "--dist", str(dist_dir()), "--out", str(rust_csv), "--json"],
    )
    rust_seconds = time.perf_counter() - started

    started = time.perf_counter()
    # 20 s at 0.1 ms, recorded every 10 ms: spine-cosim run's defaults.
    results, summary = run_case(spine_plant_fmu, neuro_fuzzy_controller_fmu, CASE, Experiment(algorithm=algorithm))
    python_seconds = time.perf_counter() - started
    assert results.failure is None, f"the fmpy run stopped: {results.failure}"
    python_csv = write_csv(tmp_path / "python.csv", results)

    rust_header, rust_rows = read_csv(rust_csv)
    python_header, python_rows = read_csv(python_csv)
    assert python_header == rust_header
    assert len(python_rows) == len(rust_rows) == 2001, (len(python_rows), len(rust_rows))
    assert [r[0] for r in python_rows] == [r[0] for r in rust_rows], "recorded times differ"
    worst, row, column = max_relative_difference(rust_rows, python_rows)
    print(
        f"\ncase {CASE} {algorithm}: {len(rust_rows)} rows x {len(rust_header)} columns, "
        f"max relative difference {worst:.3g}; wall time Rust {rust_seconds:.2f} s, fmpy {python_seconds:.2f} s"
    )
    assert worst <= RELATIVE_TOLERANCE, (
        f"max relative difference {worst:.3g} at t = {rust_rows[row][0]} s in column "
        f"{(['time'] + rust_header)[column]}: Rust {rust_rows[row][column]}, fmpy {python_rows[row][column]}"
    )
    # The summaries are built from the same last row and the same targets: equal as parsed JSON.
    assert summary == json.loads(rust_json)


def test_the_comparison_sees_a_one_ulp_change(spine_plant_fmu, neuro_fuzzy_controller_fmu, tmp_path):
    """The comparison is not vacuous: perturbing one load by 1e-9 N (far below anything physical)
    changes the recorded trajectories by more than the tolerance somewhere."""
    experiment = Experiment(stop=1.0)
    base, _ = run_case(spine_plant_fmu, neuro_fuzzy_controller_fmu, CASE, experiment)
    nudged, _ = run_case(spine_plant_fmu, neuro_fuzzy_controller_fmu, CASE, experiment, extra={"plant.load.L1.P": 110.0 + 1e-9})
    worst, _, _ = max_relative_difference(base.rows, nudged.rows)
    assert worst > RELATIVE_TOLERANCE, worst
