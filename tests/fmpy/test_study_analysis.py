"""The shipped studies and their analyses: the specs in harness/python/studies validate against
the packaged FMUs (so a renamed variable or a changed range fails here, not after hours of
samples); `factor` ranges follow the FMU's start value; the Table 3 values of the Python side are
the Rust side's; the band analysis finds the band, the published values inside it and, for loads
linear in the offsets, the exact linear model and the offsets that reproduce a column.
"""

from __future__ import annotations

import itertools
import re
import sys

import numpy as np
import pytest
from conftest import REPO, dist_dir, fmu_path

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.paper import NODES, SEGMENTS, TABLE3_CONTROL  # noqa: E402
from spine_fmpy.study import band, load_spec, samples  # noqa: E402
from spine_fmpy.study.shipped import BAND, SENSITIVITY, STEADY, STUDIES  # noqa: E402


@pytest.mark.parametrize("name,count", [(BAND, 5 * 3**5), (SENSITIVITY, 16 * (12 + 2)), (STEADY, 256 * (8 + 2))])
def test_the_shipped_specs_validate_against_the_fmus(name, count):
    fmu_path("SpinePlant"), fmu_path("NeuroFuzzyController")
    spec = load_spec(STUDIES / f"{name}.toml", dist_dir())
    assert len(samples(spec)) == count
    assert all(p.why for p in spec.parameters), "every shipped range says why"


def test_factor_ranges_scale_the_fmu_start_value():
    fmu_path("SpinePlant")
    spec = load_spec(STUDIES / f"{SENSITIVITY}.toml", dist_dir())
    ei = next(p for p in spec.parameters if p.name == "plant.beam.EI")
    from fmpy import read_model_description

    start = next(float(v.start) for v in read_model_description(str(fmu_path("SpinePlant"))).modelVariables
                 if v.name == "beam.EI")
    assert ei.bounds == (0.75 * start, 1.25 * start)


def test_table3_control_columns_equal_the_rust_reference():
    """harness/src/report/reference.rs is the Rust source of Table 3; the Python copy must not drift."""
    text = (REPO / "harness" / "src" / "report" / "reference.rs").read_text(encoding="utf-8")
    blocks = re.findall(r"case: (\d),\s*control: Table3Column \{\s*shear_n: \[([^\]]*)\],\s*compression_n: \[([^\]]*)\]", text)
    rust = {int(c): {"shear": [float(x) for x in s.split(",")], "compression": [float(x) for x in k.split(",")]}
            for c, s, k in blocks}
    assert rust == TABLE3_CONTROL


def linear_rows(case: int, c0: dict, slope: dict) -> list[dict]:
    """Rows of a 3-level offset grid whose loads are exactly c0 + slope·offsets."""
    rows = []
    for i, offsets in enumerate(itertools.product([-0.2, 0.0, 0.2], repeat=5)):
        row = {"sample": i, "case": case, "status": "ok"}
        row.update({f"offset.{n}": x for n, x in zip(NODES, offsets)})
        for name in c0:
            row[name] = c0[name] + sum(a * x for a, x in zip(slope[name], offsets))
        rows.append(row)
    return rows


def test_band_of_linear_loads_is_found_with_its_model_and_a_reproducing_fit():
    case = 3
    published = TABLE3_CONTROL[case]
    # Loads linear in the offsets whose column at offsets (0.1, -0.05, 0, 0.02, -0.1) mm is the paper's.
    truth = [0.1, -0.05, 0.0, 0.02, -0.1]
    names = [band.output_name(q, s) for q in band.QUANTITIES for s in SEGMENTS]
    rng = np.random.default_rng(15)
    slope = {n: (300.0 * rng.standard_normal(5)).tolist() for n in names}
    c0 = {}
    for q in band.QUANTITIES:
        for k, s in enumerate(SEGMENTS):
            n = band.output_name(q, s)
            c0[n] = published[q][k] - sum(a * x for a, x in zip(slope[n], truth))
    rows = linear_rows(case, c0, slope)
    rows.append({**rows[0], "sample": 999, "status": "discard"})
    summary = band.analyse(rows, [case])
    entry = summary["cases"][0]
    assert entry["samples"] == 243 and entry["failed"] == 1
    for load in entry["loads"]:
        n = band.output_name(load["quantity"], load["segment"])
        half_width = 0.2 * sum(abs(a) for a in slope[n])
        assert load["min"] == pytest.approx(c0[n] - half_width) and load["max"] == pytest.approx(c0[n] + half_width)
        assert load["nominal"] == pytest.approx(c0[n]) and load["inside"]
    assert max(entry["linearity_residual_n"].values()) < 1e-9
    assert entry["linear_fit"]["offsets_mm"] == pytest.approx(truth, abs=1e-9)
    assert "| compression | L5-S1 |" in band.markdown(summary)
