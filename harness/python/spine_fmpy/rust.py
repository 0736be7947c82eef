"""Finding and running the Rust `spine-cosim` binary, to compare the fmpy route with it."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]
"""The repository root."""


def spine_cosim_candidates() -> list[Path]:
    """Where `spine-cosim` is looked for, in order: `$SPINE_COSIM`; then `release/` and `debug/` of
    `$CARGO_TARGET_DIR` (when set) and of `<repo>/target`."""
    candidates = []
    if os.environ.get("SPINE_COSIM"):
        candidates.append(Path(os.environ["SPINE_COSIM"]))
    roots = [Path(os.environ["CARGO_TARGET_DIR"])] if os.environ.get("CARGO_TARGET_DIR") else []
    roots.append(REPO / "target")
    for root in roots:
        candidates += [root / "release" / "spine-cosim", root / "debug" / "spine-cosim"]
    return candidates


def find_spine_cosim() -> Path | None:
    """`$SPINE_COSIM` when set (the only candidate then: a wrong path is not silently replaced;
    None if it is not an executable file); else the most recently built of the existing
    `release/` and `debug/` binaries of the first target directory that has one (so that a stale
    release binary does not shadow the debug one `cargo test` just rebuilt); else None."""
    def executable(p: Path) -> bool:
        return p.is_file() and os.access(p, os.X_OK)

    if os.environ.get("SPINE_COSIM"):
        path = Path(os.environ["SPINE_COSIM"])
        return path if executable(path) else None
    candidates = spine_cosim_candidates()
    for release, debug in zip(candidates[0::2], candidates[1::2]):
        found = [p for p in (release, debug) if executable(p)]
        if found:
            return max(found, key=lambda p: p.stat().st_mtime)
    return None


def run_spine_cosim(binary: Path, args: list[str], timeout: float = 600.0) -> str:
    """Runs `binary args...` from the repository root and returns its stdout; raises RuntimeError
    with its stderr on a non-zero exit."""
    done = subprocess.run(
        [str(binary), *args], cwd=REPO, capture_output=True, text=True, timeout=timeout
    )
    if done.returncode != 0:
        raise RuntimeError(
            f"`{binary} {' '.join(args)}` exited with {done.returncode}: {done.stderr.strip()}"
        )
    return done.stdout


def statics(binary: Path, case: int) -> dict:
    """`spine-cosim statics --case N --json`, parsed."""
    return json.loads(run_spine_cosim(binary, ["statics", "--case", str(case), "--json"]))


def require_spine_cosim(missing) -> Path:
    """The binary, or `missing(reason)` (the test suite's skip-or-fail) naming where it looked."""
    binary = find_spine_cosim()
    if binary is None:
        missing(
            "spine-cosim not found (looked at "
            + ", ".join(str(p) for p in spine_cosim_candidates())
            + "): build it with `cargo build -p harness` or set SPINE_COSIM"
        )
    return binary
