"""The repository's SSP system (systems/spine.ssd) in fmpy: schema-valid, and it runs in
fmpy.ssp.simulation.simulate_ssp with the packaged FMUs (the same file spine-cosim runs).

The .ssp archive is packed here: SystemStructure.ssd plus resources/SpinePlant.fmu and
resources/NeuroFuzzyController.fmu from dist/.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

from conftest import REPO, fmu_path

from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

SSD = REPO / "systems" / "spine.ssd"
TARGET_Z_MM = {"L1": 10.0, "L2": 6.2, "L3": 3.0, "L4": 1.7, "L5": 0.4}


def pack(tmp_path: Path) -> Path:
    archive = tmp_path / "spine.ssp"
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.write(SSD, "SystemStructure.ssd")
        for model_id in ("SpinePlant", "NeuroFuzzyController"):
            zf.write(fmu_path(model_id), f"resources/{model_id}.fmu")
    return archive


def test_spine_ssd_is_schema_valid_with_twenty_connections(tmp_path):
    # OMSimulator opens an SSD only with its annotation naming the system's master kind; it stays
    # schema-valid SSP 1.0 with it (ssc:Annotation holds any content).
    assert '<ssc:Annotation type="org.openmodelica">' in SSD.read_text()
    ssd = read_ssd(str(pack(tmp_path)), validate=True)
    assert [c.name for c in ssd.system.elements] == ["plant", "controller"]
    assert len(ssd.system.connections) == 20


def test_spine_ssp_runs_in_fmpy_simulate_ssp_and_holds_the_posture(tmp_path):
    # No parameter set: the FMUs' defaults, which are load case 1 of Table 1 (fmpy has Jacobi only).
    result = simulate_ssp(str(pack(tmp_path)), stop_time=1.0, step_size=1e-4)
    assert len(result) >= 1000
    names = result.dtype.names
    assert "plant.node.L1.z" in names and "controller.muscle.L1_left.activation" in names
    # After 1 s (load ramped over 0.2 s) the loop holds every node within 0.5 mm of its target.
    for node, target in TARGET_Z_MM.items():
        z = result[f"plant.node.{node}.z"][-1]
        assert abs(z - target) < 0.5, f"{node}: z = {z} mm, target {target} mm"
