"""harness/python/reproduce_fmpy.py, the fmpy-only reproduction route, run as a user runs it: its
steady states agree with `spine-cosim run --case N --json` within 1e-6 (issue 7; in the units of
each value: N, mm, deg, N·mm), its files are in spine-cosim's formats, and a case the plant
discards ends as `missing` with the FMU's reason and an incomplete CSV, as in spine-cosim.

Cases 2 and 3 keep this in seconds (with the plant's default 1 kg vertebrae under Jacobi, case 2
was measured to stop at t = 1.686 s; either outcome is compared with spine-cosim's); all five were run by hand (harness/python/README.md has the figures).
"""

from __future__ import annotations

import json
import subprocess
import sys

from conftest import REPO, dist_dir, fmu_path, missing

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.results import read_csv, steady_values  # noqa: E402
from spine_fmpy.rust import require_spine_cosim, run_spine_cosim  # noqa: E402

TOLERANCE = 1e-6
"""Issue 7's agreement on the steady states (the same calls make them bit-identical in fact)."""

SCRIPT = REPO / "harness" / "python" / "reproduce_fmpy.py"


def rust_run(binary, case: int):
    """`spine-cosim run --case N --json`: (summary or None, stderr)."""
    done = subprocess.run(
        [str(binary), "run", "--case", str(case), "--dist", str(dist_dir()), "--json"],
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
    # Exit status 1 exactly when a case stopped.
    assert done.returncode == (1 if summary["missing"] else 0), f"exit {done.returncode}:\n{done.stdout}\n{done.stderr}"
    assert summary["info"]["algorithm"] == "jacobi" and summary["info"]["step_s"] == 1e-3
    completed = {c["case"]: c for c in summary["cases"]}
    stopped = {m["case"]: m for m in summary["missing"]}
    assert sorted([*completed, *stopped]) == cases
    assert 3 in completed, f"case 3 stopped: {stopped.get(3)}"

    for case in cases:
        rust, stderr = rust_run(binary, case)
        if case in stopped:
            # Stops where spine-cosim stops, with the plant's reason, and leaves an incomplete CSV.
            failure = stopped[case]["failure"]
            assert rust is None, f"spine-cosim completed case {case}; fmpy's run stopped: {failure}"
            assert f"t = {failure['time_s']} s" in stderr and "fmi2Discard" in failure["message"], (failure, stderr)
            assert (out / f"case-{case}.incomplete.csv").is_file() and not (out / f"case-{case}.csv").exists()
            continue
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
