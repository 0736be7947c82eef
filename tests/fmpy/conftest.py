"""Shared fixtures of the fmpy harness: where the packaged FMUs are, and how a missing one fails.

`cargo xtask dist` writes `dist/<Id>.fmu` for every FMU of its table and `dist/manifest.json`
listing them. A test asks for an FMU by model identifier, through `fmu_path(...)` or the
fixtures below, and gets its path. A missing one (no dist run, deleted file) FAILS the test when
SPINE_REQUIRE_ALL=1 (as `cargo xtask test` sets it, for the Rust tests too), and skips it with
the reason otherwise; an identifier that is not in the manifest always fails.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
"""The repository root."""


def dist_dir() -> Path:
    """`$SPINE_DIST`, else `<repo>/dist`."""
    return Path(os.environ.get("SPINE_DIST") or REPO / "dist")


REQUIRE_ALL = "SPINE_REQUIRE_ALL"
"""The variable that makes every missing piece a failure (the Rust tests read it too)."""


def required() -> bool:
    """Whether missing tooling or FMUs are failures (SPINE_REQUIRE_ALL=1) rather than skips."""
    return os.environ.get(REQUIRE_ALL) == "1"


def missing(reason: str):
    """Fail (when required) or skip the current test, saying what is missing."""
    if required():
        pytest.fail(f"{reason} ({REQUIRE_ALL}=1: a failure, not a skip)", pytrace=False)
    pytest.skip(reason)


MIN_FREE_TEMP_BYTES = 256 * 1024 * 1024
"""Free space the suite needs in the temporary directory: the importers unpack every FMU there (a
few MB each, hundreds of times), and libcosim segfaults, taking the whole session with it, when an
unpacked file cannot be written."""


def pytest_sessionstart(session):
    """Stop at once, saying why, when the temporary directory is too full for the importers."""
    temp = tempfile.gettempdir()
    free = shutil.disk_usage(temp).free
    if free < MIN_FREE_TEMP_BYTES:
        pytest.exit(
            f"only {free // 2**20} MiB free in the temporary directory {temp}; the importers unpack "
            f"the FMUs there and need at least {MIN_FREE_TEMP_BYTES // 2**20} MiB (set TMPDIR "
            "to a folder with room)",
            returncode=1,
        )


def load_manifest() -> dict | None:
    """The parsed `dist/manifest.json`, or None when dist has not run."""
    path = dist_dir() / "manifest.json"
    if not path.is_file():
        return None
    return json.loads(path.read_text(encoding="utf-8"))


def manifest_ids() -> list[str]:
    """Model identifiers of every FMU in the manifest, in table order."""
    manifest = load_manifest()
    return [entry["id"] for entry in manifest["fmus"]] if manifest else []


def fmu_path(model_id: str) -> Path:
    """The path of `dist/<model_id>.fmu`, or skip/fail as the module docstring says."""
    manifest = load_manifest()
    if manifest is None:
        missing(f"{dist_dir() / 'manifest.json'} not found: run `cargo xtask dist`")
    entry = next((e for e in manifest["fmus"] if e["id"] == model_id), None)
    if entry is None:
        pytest.fail(
            f"{model_id} is not in the FMU table of xtask/src/fmus.rs "
            f"(dist/manifest.json lists {[e['id'] for e in manifest['fmus']]})",
            pytrace=False,
        )
    path = dist_dir() / entry["file"]
    if not path.is_file():
        missing(f"{path} not found although dist/manifest.json lists it: run `cargo xtask dist`")
    return path


def fmu3_path(model_id: str) -> Path:
    """The path of the FMI 3.0 archive `dist/fmi3/<model_id>.fmu`, or skip/fail as for `fmu_path`."""
    manifest = load_manifest()
    if manifest is None:
        missing(f"{dist_dir() / 'manifest.json'} not found: run `cargo xtask dist`")
    entry = next((e for e in manifest.get("fmi3", []) if e["id"] == model_id), None)
    if entry is None:
        missing(f"{model_id} has no FMI 3.0 archive in dist/manifest.json: run `cargo xtask dist`")
    path = dist_dir() / entry["file"]
    if not path.is_file():
        missing(f"{path} not found although dist/manifest.json lists it: run `cargo xtask dist`")
    return path


def pytest_generate_tests(metafunc):
    """A test with a `model_id` argument runs once per FMU of the manifest."""
    if "model_id" in metafunc.fixturenames:
        ids = manifest_ids() or ["<no dist/manifest.json>"]
        metafunc.parametrize("model_id", ids)


@pytest.fixture
def packaged_fmu(model_id) -> Path:
    """The archive of the parametrised `model_id` (see `pytest_generate_tests`)."""
    return fmu_path(model_id)


@pytest.fixture
def spine_plant_fmu() -> Path:
    """`dist/SpinePlant.fmu`."""
    return fmu_path("SpinePlant")


@pytest.fixture
def neuro_fuzzy_controller_fmu() -> Path:
    """`dist/NeuroFuzzyController.fmu`."""
    return fmu_path("NeuroFuzzyController")


@pytest.fixture
def pid_controller_fmu() -> Path:
    """`dist/PidController.fmu`."""
    return fmu_path("PidController")


@pytest.fixture
def repo_root() -> Path:
    """The repository root."""
    return REPO
