"""The study engine's static shortcut (`[simulation] method = "statics"`): a sample asks
`spine-cosim statics --json` with the sample's overrides (`--set plant.<variable>=...`, `--set
controller.target.Lk.z=...`), and a worker without the binary co-simulates instead. The same
two perturbed samples (EI, A, the origin distance D and two target offsets changed together) run
both ways, on the real FMUs and the real binary: the steady muscle forces agree within 0.6 N.

The co-simulations run 30 s at a 0.2 ms exchange. The learning loop settles slowly with these
perturbations: measured with `spine-cosim run` on case 3 (1.8 kg trunk slices), the sample with
EI = 2.2e6 is 0.72 N from the static inverse at 20 s and 0.27 N at 30 s (the other 0.36 N and
0.004 N). Its fixed point does not depend on the exchange step (0.1 and 0.2 ms end within 3e-3 N
of each other at 30 s), and 0.2 ms is inside the 0.31 ms up to which the loop converges in every
case, so the coarser step halves the cost of the module's two fmpy runs (about 7 s of CPU each).
"""

from __future__ import annotations

import sys

import pytest
from conftest import REPO, fmu_path, missing

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.paper import MUSCLES  # noqa: E402
from spine_fmpy.rust import require_spine_cosim  # noqa: E402
from spine_fmpy.study import run_study  # noqa: E402
from spine_fmpy.study.spec import parse_spec  # noqa: E402

FORCE_TOLERANCE_N = 0.6
"""Muscle forces of the closed loop at 30 s against the static inverse: the requirement on the
shortcut (the loop's steady state is the static inverse; what is left is how far the loop still
is from it; 0.27 N at most measured, see the module's docstring)."""


def spec_data(method: str) -> dict:
    """Two samples of case 3, each with EI, A, D and the L1 and L4 targets changed."""
    return {
        "title": f"static shortcut against the co-simulation ({method})",
        "cases": [3],
        "fmus": {"plant": str(fmu_path("SpinePlant")), "controller": str(fmu_path("NeuroFuzzyController"))},
        "simulation": {"method": method, "stop": 30.0, "step": 2e-4},
        "design": {"method": "grid"},
        "parameters": {
            "plant.beam.EI": {"values": [1.6e6, 2.2e6]},
            "plant.beam.A": {"values": [1050.0]},
            "plant.muscle.origin_distance": {"values": [40.0]},
            "offset.L1": {"values": [0.15]},
            "offset.L4": {"values": [-0.1]},
        },
        "outputs": {f"force_{m}": {"of": f"plant.muscle.{m}.force"} for m in MUSCLES}
        | {"compression_L5_S1": {"of": "plant.segment.L5_S1.compression"}},
    }


@pytest.fixture(scope="module")
def binary():
    return require_spine_cosim(missing)


@pytest.fixture(scope="module")
def statics_rows(binary, tmp_path_factory, monkeypatch_module):
    monkeypatch_module.setenv("SPINE_COSIM", str(binary))
    spec = parse_spec(spec_data("statics"), tmp_path_factory.mktemp("statics") / "spec.toml")
    report = run_study(spec, spec.path.with_name("rows.csv"), serial=True)
    return report.rows


@pytest.fixture(scope="module")
def monkeypatch_module():
    with pytest.MonkeyPatch.context() as patch:
        yield patch


def test_statics_samples_use_the_binary_with_the_overrides(statics_rows):
    assert [r["status"] for r in statics_rows] == ["ok", "ok"], statics_rows
    assert all(r["method"] == "statics" and r["reason"] == "" for r in statics_rows), statics_rows
    # The overrides reached the solve: EI alone differs between the two samples, and it moves
    # the loads (the offsets move L5-S1 compression by hundreds of N in case 3).
    assert statics_rows[0]["compression_L5_S1"] != statics_rows[1]["compression_L5_S1"]


def test_a_worker_without_the_binary_co_simulates_to_the_same_steady_forces(statics_rows, tmp_path, monkeypatch):
    monkeypatch.setenv("SPINE_COSIM", str(tmp_path / "no-spine-cosim-here"))
    spec = parse_spec(spec_data("statics"), tmp_path / "spec.toml")
    rows = run_study(spec, tmp_path / "rows.csv", serial=True).rows
    assert [r["status"] for r in rows] == ["ok", "ok"], rows
    for row in rows:
        assert row["method"] == "cosimulation" and "co-simulated instead of statics" in row["reason"], row
    worst = 0.0
    for cosim, statics in zip(rows, statics_rows):
        for m in MUSCLES:
            difference = abs(cosim[f"force_{m}"] - statics[f"force_{m}"])
            worst = max(worst, difference)
            assert difference <= FORCE_TOLERANCE_N, (
                f"sample {cosim['sample']} (EI {cosim['plant.beam.EI']:g}): {m} {cosim[f'force_{m}']:.3f} N "
                f"co-simulated, {statics[f'force_{m}']:.3f} N static inverse"
            )
    print(f"\nstatic shortcut vs 30 s co-simulation, 2 perturbed samples: max |dF| = {worst:.3g} N")


def rust_spec_data(method: str) -> dict:
    """Two short transient samples of case 3 (EI, an offset and the learning rate changed)."""
    return {
        "title": f"the Rust master against the fmpy master ({method})",
        "cases": [3],
        "fmus": {"plant": str(fmu_path("SpinePlant")), "controller": str(fmu_path("NeuroFuzzyController"))},
        "simulation": {"method": method, "stop": 0.4, "step": 1e-4},
        "design": {"method": "grid"},
        "parameters": {
            "plant.beam.EI": {"values": [1.6e6, 2.2e6]},
            "offset.L2": {"values": [0.1]},
            "controller.controller.eta": {"values": [1.5]},
        },
        "outputs": {
            "peak_error": {"of": "error.*", "combine": "max_abs", "take": "max"},
            "late_peak_error": {"of": "error.*", "combine": "max_abs", "take": "max", "window": [0.2, 0.4]},
            "peak_muscle_force": {"of": "plant.muscle.*.force", "combine": "max", "take": "max"},
            "compression_L5_S1": {"of": "plant.segment.L5_S1.compression"},
        },
    }


def test_spine_cosim_samples_equal_the_fmpy_masters_bit_for_bit(binary, tmp_path, monkeypatch):
    """method = "spine-cosim" runs each sample with `spine-cosim run` (the shipped transient
    study does, for speed); its outputs must be the fmpy master's exactly, and a worker without
    the binary must run the fmpy master instead and say so."""
    monkeypatch.setenv("SPINE_COSIM", str(binary))
    rust_spec = parse_spec(rust_spec_data("spine-cosim"), tmp_path / "rust.toml")
    rust = run_study(rust_spec, tmp_path / "rust.csv", serial=True).rows
    fmpy_spec = parse_spec(rust_spec_data("cosimulation"), tmp_path / "fmpy.toml")
    fmpy = run_study(fmpy_spec, tmp_path / "fmpy.csv", serial=True).rows
    assert [r["status"] for r in rust + fmpy] == ["ok"] * 4, rust + fmpy
    assert [r["method"] for r in rust] == ["spine-cosim"] * 2 and [r["method"] for r in fmpy] == ["cosimulation"] * 2
    names = list(rust_spec_data("x")["outputs"])
    assert [[r[n] for n in names] for r in rust] == [[r[n] for n in names] for r in fmpy]
    assert rust[0]["compression_L5_S1"] != rust[1]["compression_L5_S1"], "the EI override must reach the run"

    monkeypatch.setenv("SPINE_COSIM", str(tmp_path / "no-spine-cosim-here"))
    fallback = run_study(parse_spec(rust_spec_data("spine-cosim"), tmp_path / "fallback.toml"),
                         tmp_path / "fallback.csv", serial=True).rows
    assert [r["method"] for r in fallback] == ["cosimulation"] * 2
    assert all("co-simulated instead of spine-cosim" in r["reason"] for r in fallback), fallback
    assert [[r[n] for n in names] for r in fallback] == [[r[n] for n in names] for r in fmpy]


def test_a_spine_cosim_sample_whose_run_fails_is_a_row_with_its_reason(binary, tmp_path, monkeypatch):
    """A sample whose `spine-cosim run` stops (here the plant's instability bound, fmi2Discard, at
    1.18 s of case 1 with a learning rate 10⁶ times the default) is a `discard` row naming the
    reason, and an Integer parameter reaches the run as an integer."""
    monkeypatch.setenv("SPINE_COSIM", str(binary))
    data = rust_spec_data("spine-cosim") | {"cases": [1]}
    data["simulation"] = {"method": "spine-cosim", "stop": 1.5, "step": 1e-4}
    data["parameters"] = {"controller.controller.eta": {"values": [1e6]},
                          "plant.integrator.max_newton_iterations": {"values": [40]}}
    rows = run_study(parse_spec(data, tmp_path / "unstable.toml"), tmp_path / "unstable.csv", serial=True).rows
    assert [r["status"] for r in rows] == ["discard"], rows
    assert "fmi2Discard" in rows[0]["reason"] and "unstable" in rows[0]["reason"], rows[0]["reason"]
