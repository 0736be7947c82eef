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


@pytest.mark.parametrize("name,count", [(BAND, 5 * 3**5), (SENSITIVITY, 1024 * (8 + 2)), (STEADY, 1024 * (8 + 2))])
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


def test_grouped_sobol_indices_of_a_known_function_are_found_with_narrow_intervals():
    """The transient study's design (seven parameters and the five offsets as one group) on
    y = 2·EI/EI₀ + Σ offsets, whose indices are known: Var(2·EI/EI₀) = 4·0.5²/12 = 1/12 (EI
    uniform over ±25 %), Var(Σ offsets) = 5·0.4²/12 = 1/15, so S(EI) = 5/9, S(offsets) = 4/9, the
    rest 0, additive (S1 = ST). The estimates must lie within their own 95 % intervals of these,
    and the half-widths stay below 0.08: SALib's bootstrap gives 0.04-0.06 at the shipped
    n = 1024 for indices near 0.5 (0.06-0.08 at n = 512, 0.08-0.12 at n = 256; 0 for the factors
    y does not depend on), so a design or grouping that lost samples or mixed factors up fails here."""
    from spine_fmpy.study import sensitivity

    fmu_path("SpinePlant"), fmu_path("NeuroFuzzyController")
    spec = load_spec(STUDIES / f"{SENSITIVITY}.toml", dist_dir())
    assert spec.factors()[-1] == "target offsets" and len(spec.factors()) == 8
    names = [p.name for p in spec.parameters]
    ei = names.index("plant.beam.EI")
    ei0 = sum(spec.parameters[ei].bounds) / 2.0
    rows = []
    for s in samples(spec):
        offsets = sum(v for n, v in zip(names, s.values) if n.startswith("offset."))
        y = 2.0 * s.values[ei] / ei0 + offsets
        rows.append({"sample": s.index, "case": s.case, "status": "ok", **{o.name: y for o in spec.outputs}})
    summary = sensitivity.analyse(spec, rows)
    assert summary["members"]["target offsets"] == [f"offset.{n}" for n in NODES]
    result = summary["cases"][0]["outputs"][spec.outputs[0].name]
    expected = {"plant.beam.EI": 5 / 9, "target offsets": 4 / 9}
    for i, factor in enumerate(summary["parameters"]):
        for key in ("S1", "ST"):
            value, half = result[key][i], result[f"{key}_conf"][i]
            assert abs(value - expected.get(factor, 0.0)) <= half + 1e-3, (factor, key, value, half)
            assert half < 0.08, (factor, key, half)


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
