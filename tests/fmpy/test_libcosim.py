"""libcosimpy (the Open Simulation Platform's libcosim with the FMI Library parser, stricter than
fmpy's) loads every packaged FMU with no warning or error from its parser, connects SpinePlant and
NeuroFuzzyController, runs case 3 for 20 s at 0.1 ms with the FMUs' default parameters, holds the
posture and settles within 2 N of the static inverse (the steady-state tolerance asked of
every importer).

Every libcosim call runs in a subprocess (`python -m spine_fmpy.libcosim_run`), so a crash of the
C++ library is a failed test, not a dead pytest. libcosim's log (TRACE level, FMI Library messages
included) is captured from that process's stdout. Times are integer nanoseconds: a float step
crashes libcosim.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import zipfile

import pytest
from conftest import REPO, dist_dir, fmu_path, manifest_ids, missing

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.paper import MUSCLES, NODES  # noqa: E402
from spine_fmpy.rust import require_spine_cosim, run_spine_cosim, statics  # noqa: E402

CASE = 3
STEP_NS = 100_000
"""0.1 ms (the FMUs' default exchange), as an integer number of nanoseconds."""
STOP_S = 20.0
FORCE_TOLERANCE_N = 2.0
"""The steady-state tolerance per muscle force asked of every importer."""

PROBLEM = re.compile(r"\[(warning|error|fatal)\]")
"""A libcosim log line of level warning, error or fatal (the FMI Library parser reports through
these levels)."""


def libcosim(*args: str, timeout: float = 300.0) -> tuple[list[str], dict]:
    """Runs `spine_fmpy.libcosim_run` in a subprocess: (log lines, the RESULT object)."""
    done = subprocess.run(
        [sys.executable, "-m", "spine_fmpy.libcosim_run", *args],
        cwd=REPO / "harness" / "python",
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    lines = done.stdout.splitlines() + done.stderr.splitlines()
    result = [line for line in lines if line.startswith("RESULT ")]
    assert done.returncode == 0 and result, (
        f"libcosim process exited with {done.returncode}:\n" + "\n".join(lines[-40:])
    )
    return [line for line in lines if not line.startswith("RESULT ")], json.loads(result[-1][7:])


def problems(lines: list[str]) -> list[str]:
    """The log lines of level warning, error or fatal."""
    return [line for line in lines if PROBLEM.search(line)]


def test_libcosim_parses_every_packaged_fmu_without_warning():
    paths = [str(fmu_path(model_id)) for model_id in manifest_ids()]
    if not paths:
        missing("dist/manifest.json lists no FMU: run `cargo xtask dist`")
    lines, result = libcosim("load", *paths)
    assert all(index >= 0 for index in result["indices"]), result
    assert any("Parsing finished successfully" in line for line in lines), "no parser log captured"
    assert problems(lines) == [], "\n".join(problems(lines))


def test_the_parser_check_sees_a_broken_model_description(neuro_fuzzy_controller_fmu, tmp_path):
    """The check above can fail: an output made `fixed` with a start value (two rule violations)
    makes FMI Library log errors (libcosim still loads it, so only the log tells)."""
    broken = tmp_path / "Broken.fmu"
    with zipfile.ZipFile(neuro_fuzzy_controller_fmu) as source, zipfile.ZipFile(broken, "w") as target:
        for item in source.infolist():
            data = source.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode("utf-8")
                head, tail = text.split('name="muscle.L1_left.activation"', 1)
                tail = tail.replace('variability="continuous"', 'variability="fixed"', 1)
                tail = tail.replace('<Real unit="1"/>', '<Real unit="1" start="0.5"/>', 1)
                data = (head + 'name="muscle.L1_left.activation"' + tail).encode("utf-8")
            target.writestr(item, data)
    lines, _ = libcosim("load", str(broken))
    found = problems(lines)
    assert any("FMI Library" in line and "muscle.L1_left.activation" in line for line in found), "\n".join(lines)


@pytest.fixture(scope="module")
def case_3_run():
    """libcosim's run of case 3 (the FMUs' defaults, 20 s, 0.1 ms): (log lines, RESULT)."""
    plant, controller = fmu_path("SpinePlant"), fmu_path("NeuroFuzzyController")
    return libcosim("run", str(plant), str(controller), str(CASE), str(STOP_S), str(STEP_NS))


@pytest.fixture(scope="module")
def spine_cosim():
    return require_spine_cosim(missing)


def test_libcosim_runs_case_3_and_holds_the_posture(case_3_run):
    lines, result = case_3_run
    assert result["connected"] == 20, "10 node connections (z, z_dot) and 10 activations"
    assert result["ok"] and result["time_ns"] == round(STOP_S * 1e9), result
    assert problems(lines) == [], "\n".join(problems(lines))
    # 0.05 mm: the settle band of the issues.
    targets = [10.0, 6.2, 3.0, 1.7, 0.4]
    errors = [abs(z - t) for z, t in zip(result["z"], targets)]
    assert max(errors) < 0.05, dict(zip(NODES, errors))


def test_libcosim_reaches_the_rust_jacobi_steady_state_within_2_n(case_3_run, spine_cosim):
    """libcosim's coupling is Jacobi: it must land where `spine-cosim run --algorithm jacobi` does.
    2 N: the importers' steady-state tolerance (measured: 8.6e-7 N)."""
    _, result = case_3_run
    rust = json.loads(run_spine_cosim(spine_cosim, ["run", "--case", str(CASE), "--dist", str(dist_dir()), "--json"]))
    differences = {m["name"]: abs(f - m["force"]) for f, m in zip(result["forces"], rust["muscles"])}
    print(f"\nlibcosim vs spine-cosim (Jacobi), case {CASE}: max |dF| = {max(differences.values()):.3g} N")
    assert max(differences.values()) < FORCE_TOLERANCE_N, differences


def test_libcosim_case_3_settles_within_2_n_of_the_statics(case_3_run, spine_cosim):
    """libcosim's Jacobi run of case 3 ends within 2 N per muscle of the static inverse
    (`spine-cosim statics --case 3`): a co-activating loop can hold the posture and still fail this."""
    _, result = case_3_run
    reference = statics(spine_cosim, CASE)
    differences = {m["name"]: abs(f - m["force"]) for f, m in zip(result["forces"], reference["muscles"])}
    print(f"\nlibcosim vs statics, case {CASE}: max |dF| = {max(differences.values()):.3g} N")
    assert list(differences) == MUSCLES
    assert max(differences.values()) < FORCE_TOLERANCE_N, differences
