"""The parameter studies' dependencies come with the test command: `tests/fmpy/requirements.txt`
(which `cargo xtask test` installs into `.venv`, `--only-binary=:all:`) pins Dask distributed and
SALib, and the interpreter running this suite has exactly those versions and can import what the
study engine uses (the results are CSV: no pyarrow)."""

from __future__ import annotations

import re
from importlib import metadata

from conftest import REPO

REQUIREMENTS = REPO / "tests" / "fmpy" / "requirements.txt"


def pins() -> dict:
    """{distribution name (lower case, extras dropped): pinned version} of the requirements file."""
    out = {}
    for line in REQUIREMENTS.read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            match = re.fullmatch(r"([A-Za-z0-9_.-]+)(\[[^\]]*\])?==(\S+)", line)
            assert match, f"{REQUIREMENTS}: `{line}` is not pinned as name==version"
            out[match.group(1).lower()] = match.group(3)
    return out


def test_the_study_dependencies_are_pinned_and_installed_at_their_pins():
    pinned = pins()
    assert "dask[distributed]" in REQUIREMENTS.read_text(encoding="utf-8")
    for name in ("dask", "distributed", "salib", "scipy", "fmpy", "numpy"):
        assert name in pinned, f"{name} is not pinned in {REQUIREMENTS}"
        assert metadata.version(name) == pinned[name], f"{name}: installed {metadata.version(name)}, pinned {pinned[name]}"


def test_the_study_engine_imports_what_it_uses():
    from distributed import Client, LocalCluster  # noqa: F401
    from SALib.analyze import sobol as analyse  # noqa: F401
    from SALib.sample import sobol as sample  # noqa: F401
    from scipy.optimize import least_squares  # noqa: F401
