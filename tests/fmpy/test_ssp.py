"""The repository's SSP system (systems/spine.ssd, packed with the FMUs of dist/) run for 20 s at
0.1 ms (the FMUs' default exchange) by fmpy's `fmpy.ssp.simulation.simulate_ssp` converges to the steady state of the same file
in `spine-cosim run --system` and to the static inverse of `spine-cosim statics --case N`, within
2 N per muscle. (test_master_ssp.py checks the file's schema
and a 1 s run; this file checks the 20 s steady state.)

What fmpy's SSP support does and does not do, and how the test copes:
- It only has a Jacobi loop (every FMU steps on the connector values of the previous step), starts
  every input at 0.0 (not at the connected output's initial value), accumulates time
  (`time += step_size`) and labels each result row with the step's start time.
- It ignores ParameterBindings (the .ssd has none): the case's loads (N) and origin distance (mm)
  go in through `parameter_set`; every other parameter keeps the FMUs' defaults.
- It records only the connectors of the .ssd: activations and node positions, not the plant's
  muscle forces. The force difference is therefore taken as |Δα| × F/α, with F/α the statics' force
  per unit activation (f_max·f_l at the static lengths, ≈ 880 N; the largest over the active
  muscles, applied to all ten: the node positions, hence muscle lengths, agree to 0.05 mm).
- Case 3 is the case the importers are compared on; case 4 (a load on a lower level) is run too, as it costs ≈ 4 s.

At 3e13564 this failed: fmpy's zero inputs at t = 0 showed the controller a 10 mm error at L1 for one
step, which sent the loop into a limit cycle of the L1 pair (820 N in case 3). Since 897126f the
controller's critic saturates the error at `controller.critic_error_limit` (0.5 mm), and this holds.
"""

from __future__ import annotations

import json
import sys
import time
import zipfile
from pathlib import Path
from types import SimpleNamespace

import pytest
from conftest import REPO, fmu_path, missing

from fmpy.ssp.simulation import simulate_ssp

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.paper import MUSCLES, NODES, case_parameters  # noqa: E402
from spine_fmpy.rust import require_spine_cosim, run_spine_cosim, statics  # noqa: E402

SSD = REPO / "systems" / "spine.ssd"
STOP_S = 20.0
STEP_S = 1e-4
FORCE_TOLERANCE_N = 2.0
"""The steady-state tolerance per muscle force asked of every importer."""


def pack(directory: Path) -> Path:
    """systems/spine.ssd as SystemStructure.ssd with the FMUs under resources/."""
    archive = directory / "spine.ssp"
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.write(SSD, "SystemStructure.ssd")
        for model_id in ("SpinePlant", "NeuroFuzzyController"):
            zf.write(fmu_path(model_id), f"resources/{model_id}.fmu")
    return archive


@pytest.mark.parametrize("case", [3, 4])
def test_simulate_ssp_converges_to_the_statics(case, tmp_path):
    if not SSD.is_file():
        missing(f"{SSD} not found")
    binary = require_spine_cosim(missing)
    reference = statics(binary, case)
    parameter_set = SimpleNamespace(
        parameters=[SimpleNamespace(name=f"plant.{k}", value=v) for k, v in case_parameters(case).items()]
    )
    archive = pack(tmp_path)
    started = time.perf_counter()
    result = simulate_ssp(str(archive), stop_time=STOP_S, step_size=STEP_S, parameter_set=parameter_set)
    seconds = time.perf_counter() - started
    # fmpy accumulates `time += step_size`: 0.1 ms is not exact in binary, so after 200000 steps the
    # time is a rounding short of 20 s and fmpy takes one step more.
    assert len(result) in (round(STOP_S / STEP_S), round(STOP_S / STEP_S) + 1)

    targets = dict(zip(NODES, [10.0, 6.2, 3.0, 1.7, 0.4]))
    position_errors = {n: abs(result[f"plant.node.{n}.z"][-1] - t) for n, t in targets.items()}
    force_per_activation = max(m["force"] / m["activation"] for m in reference["muscles"] if m["activation"] > 1e-6)
    force_errors = {
        name: abs(result[f"plant.muscle.{name}.activation"][-1] - m["activation"]) * force_per_activation
        for name, m in zip(MUSCLES, reference["muscles"])
    }
    # The same file in spine-cosim (its Jacobi has the same one-step delay; only the first step's
    # inputs differ: fmpy starts them at 0.0): the same steady state within 2 N.
    rust = json.loads(run_spine_cosim(binary, ["run", "--system", str(archive), "--case", str(case), "--json"]))
    rust_errors = {
        m["name"]: abs(result[f"plant.muscle.{m['name']}.activation"][-1] - m["activation"]) * force_per_activation
        for m in rust["muscles"]
    }
    print(
        f"\nsimulate_ssp vs spine-cosim run --system, case {case}: max |dF| {max(rust_errors.values()):.3g} N"
        f"\nsimulate_ssp case {case}: {len(result)} steps in {seconds:.1f} s wall; "
        f"max |dZ| {max(position_errors.values()):.4f} mm, max |dF| {max(force_errors.values()):.2f} N "
        f"(F/alpha {force_per_activation:.1f} N)"
    )
    # 0.05 mm: the settle band of the issues.
    assert max(position_errors.values()) < 0.05, position_errors
    assert max(rust_errors.values()) < FORCE_TOLERANCE_N, rust_errors
    assert max(force_errors.values()) < FORCE_TOLERANCE_N, force_errors
