"""FMI 3.0 in the fmpy suite, on the test-support toy (tests/support/src/toy_fmu3.c and
toy_fmu3.xml, compiled here with the system C compiler): fmpy validates it with no problem;
spine_fmpy's master drives it through fmpy's FMU3Slave and writes the CSV `spine-cosim run`
writes, byte for byte; and an fmi3DoStep that returns early ends both runs at the same point,
each naming the early return.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile

import pytest
from conftest import REPO, missing

sys.path.insert(0, str(REPO / "harness" / "python"))

from fmpy.validation import validate_fmu  # noqa: E402
from spine_fmpy.master import Experiment, System  # noqa: E402
from spine_fmpy.results import write_csv  # noqa: E402
from spine_fmpy.rust import require_spine_cosim, run_spine_cosim  # noqa: E402

SUPPORT = REPO / "tests" / "support" / "src"


@pytest.fixture(scope="module")
def toy3(tmp_path_factory):
    """The FMI 3.0 toy FMU (model identifier `toy3`, no units), built from test-support's source."""
    if shutil.which("cc") is None:
        missing("no C compiler `cc` to build the FMI 3.0 toy FMU")
    folder = tmp_path_factory.mktemp("toy3")
    library = folder / "toy3.so"
    subprocess.run(
        ["cc", "-shared", "-fPIC", "-O2", "-fvisibility=hidden", "-o", str(library), str(SUPPORT / "toy_fmu3.c"), "-lm"],
        check=True,
    )
    description = (SUPPORT / "toy_fmu3.xml").read_text(encoding="utf-8")
    description = description.replace("{id}", "toy3").replace("{u}", "").replace("{y}", "")
    fmu = folder / "toy3.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("modelDescription.xml", description)
        archive.write(library, "binaries/x86_64-linux/toy3.so")
    return fmu


@pytest.fixture(scope="module")
def spine_cosim():
    """The spine-cosim binary (see spine_fmpy.rust.find_spine_cosim)."""
    return require_spine_cosim(missing)


def one_component_ssd(path, fmu):
    path.write_text(
        f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="toy3">
  <ssd:System name="toy3">
    <ssd:Elements>
      <ssd:Component name="toy" type="application/x-fmu-sharedlibrary" source="{fmu}"/>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
""",
        encoding="utf-8",
    )
    return path


PARAMETERS = [("toy", "k", 3.0), ("toy", "c", 0.5), ("toy", "u", 2.0)]
EXPERIMENT = dict(stop=1.0, step=0.1, record_every=1)


def test_fmpy_validates_the_fmi3_toy(toy3):
    assert validate_fmu(str(toy3)) == []


def test_the_fmpy_master_on_fmi3_writes_the_csv_of_spine_cosim(toy3, spine_cosim, tmp_path):
    rust_csv = tmp_path / "rust.csv"
    sets = [arg for name, variable, value in PARAMETERS for arg in ("--set", f"{name}.{variable}={value}")]
    run_spine_cosim(
        spine_cosim,
        ["run", "--system", str(one_component_ssd(tmp_path / "toy3.ssd", toy3)), "--stop", "1", "--step", "0.1",
         "--record-every", "1", *sets, "--out", str(rust_csv)],
    )
    results = System([("toy", toy3)], PARAMETERS).run(Experiment(**EXPERIMENT))
    assert results.failure is None, results.failure
    python_csv = write_csv(tmp_path / "python.csv", results)
    assert python_csv.read_text() == rust_csv.read_text()
    # y = k·u + c·t after the last step.
    assert results.last("toy.y") == 3.0 * 2.0 + 0.5 * 1.0
    assert results.last("toy.steps") == 10


def test_an_fmi3_early_return_ends_both_runs_at_the_same_point(toy3, spine_cosim, tmp_path):
    parameters = PARAMETERS + [("toy", "return_early_at", 0.45)]
    results = System([("toy", toy3)], parameters).run(Experiment(**EXPERIMENT))
    failure = results.failure
    assert failure is not None and failure.time == 0.4 and failure.status == "fmi3OK", failure
    assert "earlyReturn" in failure.reason and "0.45" in failure.reason, failure
    assert len(results.rows) == 5
    sets = [arg for name, variable, value in parameters for arg in ("--set", f"{name}.{variable}={value}")]
    with pytest.raises(RuntimeError) as stopped:
        run_spine_cosim(
            spine_cosim,
            ["run", "--system", str(one_component_ssd(tmp_path / "toy3.ssd", toy3)), "--stop", "1", "--step", "0.1",
             *sets],
        )
    assert "toy stopped the run at t = 0.4 s: fmi3DoStep returned fmi3OK early (earlyReturn) at t = 0.45 s" in str(
        stopped.value
    )
