"""harness/python/reproduce_fmpy.py, the fmpy-only reproduction route, run as a user runs it: its
steady states agree with `spine-cosim run --case N --json` within 1e-6 (in the units of
each value: N, mm, deg, N·mm), its files are in spine-cosim's formats, and a case the plant
discards ends as `missing` with the FMU's reason and an incomplete CSV, as in spine-cosim.

Cases 2 and 3 with the FMUs' defaults keep this in seconds (all five complete under the defaults,
run by hand: harness/python/README.md has the figures). The discard path is exercised with 0.1 kg
vertebrae (`--set plant.mass.vertebra=0.0001`) in case 1, which the loop cannot hold at the default
0.1 ms exchange (the report's mass × step study: unstable at every step down to 0.02 ms; case 3's
11.2 kg carried at every level hold it).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys

from conftest import REPO, dist_dir, fmu_path, missing

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.results import read_csv, steady_values  # noqa: E402
from spine_fmpy.rust import require_spine_cosim  # noqa: E402

TOLERANCE = 1e-6
"""The agreement asked of the two routes on the steady states (the same calls make them bit-identical in fact)."""

SCRIPT = REPO / "harness" / "python" / "reproduce_fmpy.py"


LIGHT_VERTEBRAE = ["--set", "plant.mass.vertebra=0.0001"]
"""0.1 kg vertebrae (t): the loop at the controller's defaults cannot hold case 1 with them at 0.1 ms."""


def rust_run(binary, case: int, extra: list[str] = ()):
    """`spine-cosim run --case N --json [extra]`: (summary or None, stderr)."""
    done = subprocess.run(
        [str(binary), "run", "--case", str(case), "--dist", str(dist_dir()), "--json", *extra],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=600,
    )
    return (json.loads(done.stdout) if done.returncode == 0 else None), done.stderr


def test_reproduce_fmpy_agrees_with_spine_cosim(tmp_path):
    fmu_path("SpinePlant"), fmu_path("NeuroFuzzyController")
    binary = require_spine_cosim(missing)
    out = tmp_path / "python"
    cases = [2, 3]
    done = subprocess.run(
        [sys.executable, str(SCRIPT), "--dist", str(dist_dir()), "--out", str(out), "--cases", *map(str, cases)],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=600,
    )
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    # With the defaults no case stops, and the exit status is 0.
    assert summary["missing"] == [], summary["missing"]
    assert done.returncode == 0, f"exit {done.returncode}:\n{done.stdout}\n{done.stderr}"
    assert summary["info"]["algorithm"] == "jacobi" and summary["info"]["step_s"] == 1e-4
    completed = {c["case"]: c for c in summary["cases"]}
    assert sorted(completed) == cases

    for case in cases:
        rust, stderr = rust_run(binary, case)
        assert rust is not None, f"spine-cosim stopped case {case} where fmpy's run completed: {stderr}"
        ours, theirs = steady_values(completed[case]), steady_values(rust)
        assert ours.keys() == theirs.keys()
        differences = {k: abs(ours[k] - theirs[k]) for k in ours}
        worst = max(differences, key=differences.get)
        print(f"\nreproduce_fmpy vs spine-cosim run, case {case}: max |difference| {differences[worst]:.3g} ({worst})")
        assert differences[worst] <= TOLERANCE, (case, worst, ours[worst], theirs[worst])

    header, rows = read_csv(out / "case-3.csv")
    assert rows[-1][0] == 20.0 and len(rows) == 2001 and "plant.muscle.L1_left.force" in header
    png = out / "case-3.png"
    assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000


def test_reproduce_fmpy_stops_where_spine_cosim_stops(tmp_path):
    """A case the plant discards (0.1 kg vertebrae, case 1: its levels L2-L5 carry no load, so no carried mass) ends as `missing` with the FMU's reason
    and an incomplete CSV, exit status 1, at the time spine-cosim stops with the same setting."""
    fmu_path("SpinePlant"), fmu_path("NeuroFuzzyController")
    binary = require_spine_cosim(missing)
    out = tmp_path / "python"
    done = subprocess.run(
        [sys.executable, str(SCRIPT), "--dist", str(dist_dir()), "--out", str(out), "--cases", "1", "--no-plots",
         *LIGHT_VERTEBRAE],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=600,
    )
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert done.returncode == 1, f"exit {done.returncode}:\n{done.stdout}\n{done.stderr}"
    assert summary["cases"] == [] and [m["case"] for m in summary["missing"]] == [1], summary
    failure = summary["missing"][0]["failure"]
    rust, stderr = rust_run(binary, 1, LIGHT_VERTEBRAE)
    assert rust is None, f"spine-cosim completed case 1; fmpy's run stopped: {failure}"
    # The same communication point: spine-cosim prints it as step count × step, fmpy's master as a
    # running sum (0.30760000000000004), so they agree to far below the 0.1 ms step, not to the digit.
    stopped = re.search(r"stopped the run at t = ([0-9.e+-]+) s", stderr)
    assert stopped is not None, stderr
    assert abs(float(stopped.group(1)) - failure["time_s"]) < 1e-9, (failure, stderr)
    assert "fmi2Discard" in failure["message"], failure
    assert (out / "case-1.incomplete.csv").is_file() and not (out / "case-1.csv").exists()
