"""The Table 3 band: how far the segment loads move when the five target Z are offset within the
paper's stated residual error (±0.2 mm), against the paper's published control columns.

From the rows of a study whose parameters are `offset.L1` .. `offset.L5` and whose outputs are
`compression_<segment>` and `shear_<segment>` (segment as `L1_L2`; N), per case:
- the band: min and max of each output over the completed samples;
- the nominal value (the sample with every offset 0, when the design has it);
- whether each published value lies inside the band;
- a linear model of each output in the offsets (least squares over the samples; its largest
  residual says how linear the loads are within ±0.2 mm) and, from it, the offsets within
  ±0.2 mm that come closest to the published column (bounded least squares, each value weighted
  by Table 3's printed resolution: 1 N for compression, 0.1 N for shear), the start of a fit
  on the model itself (`shipped.fit_published`).

Units: N for loads, mm for offsets.
"""

from __future__ import annotations

import numpy as np

from ..paper import NODES, SEGMENTS, TABLE3_CONTROL, TABLE3_PRINTED_RESOLUTION_N

QUANTITIES = ("compression", "shear")
OFFSETS = [f"offset.{node}" for node in NODES]
OFFSET_LIMIT_MM = 0.2
"""The paper's stated bound on the steady error |target − z| (Results, first paragraph)."""


def output_name(quantity: str, segment: str) -> str:
    """The study output of one load, e.g. `compression_L5_S1`."""
    return f"{quantity}_{segment.replace('-', '_')}"


def case_rows(rows: list[dict], case: int) -> list[dict]:
    """The completed rows of one case."""
    return [r for r in rows if r["case"] == case and r["status"] == "ok"]


def linear_model(rows: list[dict]) -> dict:
    """Least-squares fit value ≈ c0 + J·offsets per output: {name: (c0, J[5], max |residual|)}."""
    X = np.array([[r[o] for o in OFFSETS] for r in rows])
    A = np.hstack([np.ones((len(rows), 1)), X])
    model = {}
    for quantity in QUANTITIES:
        for segment in SEGMENTS:
            name = output_name(quantity, segment)
            y = np.array([r[name] for r in rows])
            coefficients, *_ = np.linalg.lstsq(A, y, rcond=None)
            residual = float(np.abs(A @ coefficients - y).max())
            model[name] = (float(coefficients[0]), coefficients[1:].tolist(), residual)
    return model


def fit_offsets(model: dict, published: dict) -> dict:
    """The offsets within ±0.2 mm whose linear-model loads come closest to a published column
    (weighted by the printed resolution); with the predicted loads and their differences."""
    from scipy.optimize import lsq_linear

    names, rows, rhs, weights = [], [], [], []
    for quantity in QUANTITIES:
        for k, segment in enumerate(SEGMENTS):
            name = output_name(quantity, segment)
            c0, J, _ = model[name]
            w = 1.0 / TABLE3_PRINTED_RESOLUTION_N[quantity]
            names.append(name)
            rows.append(np.array(J) * w)
            rhs.append((published[quantity][k] - c0) * w)
            weights.append(w)
    fit = lsq_linear(np.array(rows), np.array(rhs), bounds=(-OFFSET_LIMIT_MM, OFFSET_LIMIT_MM))
    offsets = fit.x.tolist()
    predicted = {n: model[n][0] + float(np.dot(model[n][1], offsets)) for n in names}
    return {"offsets_mm": offsets, "predicted": predicted, "at_bound": [abs(abs(x) - OFFSET_LIMIT_MM) < 1e-9 for x in offsets]}


def analyse(rows: list[dict], cases) -> dict:
    """The band of every case of the study (JSON-ready)."""
    out = {"offset_limit_mm": OFFSET_LIMIT_MM, "cases": []}
    for case in cases:
        done = case_rows(rows, case)
        entry = {"case": case, "samples": len(done), "failed": sum(1 for r in rows if r["case"] == case and r["status"] != "ok")}
        if not done:
            out["cases"].append(entry)
            continue
        nominal = next((r for r in done if all(r[o] == 0.0 for o in OFFSETS)), None)
        published = TABLE3_CONTROL.get(case)
        loads = []
        for quantity in QUANTITIES:
            for k, segment in enumerate(SEGMENTS):
                name = output_name(quantity, segment)
                values = [r[name] for r in done]
                load = {"quantity": quantity, "segment": segment, "min": min(values), "max": max(values),
                        "nominal": nominal[name] if nominal else None}
                if published is not None:
                    p = published[quantity][k]
                    load["published"] = p
                    load["inside"] = load["min"] <= p <= load["max"]
                loads.append(load)
        entry["loads"] = loads
        if len(done) > len(OFFSETS):
            model = linear_model(done)
            entry["linearity_residual_n"] = {n: m[2] for n, m in model.items()}
            if published is not None:
                entry["linear_fit"] = fit_offsets(model, published)
        out["cases"].append(entry)
    return out


def markdown(summary: dict) -> str:
    """The band as Markdown tables, one per case, and the fitted offsets."""
    lines = []
    for entry in summary["cases"]:
        case = entry["case"]
        lines.append(f"### Case {case}\n")
        if "loads" not in entry:
            lines.append(f"No completed sample ({entry['failed']} failed).\n")
            continue
        lines.append(f"{entry['samples']} completed samples, {entry['failed']} failed.\n")
        has_paper = "published" in entry["loads"][0]
        head = "| load | segment | band min (N) | band max (N) | width (N) | nominal (N) |"
        rule = "|---|---|---|---|---|---|"
        if has_paper:
            head += " paper (N) | inside |"
            rule += "---|---|"
        lines += [head, rule]
        for load in entry["loads"]:
            nominal = "—" if load["nominal"] is None else f"{load['nominal']:.1f}"
            cells = [load["quantity"], load["segment"], f"{load['min']:.1f}", f"{load['max']:.1f}",
                     f"{load['max'] - load['min']:.1f}", nominal]
            if has_paper:
                cells += [f"{load['published']:g}", "yes" if load["inside"] else "**no**"]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
        if "linearity_residual_n" in entry:
            worst = max(entry["linearity_residual_n"].items(), key=lambda kv: kv[1])
            lines.append(f"Largest departure of the loads from a linear function of the offsets: {worst[1]:.3g} N ({worst[0]}).\n")
        if "fit" in entry:
            fit = entry["fit"]
            offsets = ", ".join(f"{node} {x:+.3f}" for node, x in zip(NODES, fit["offsets_mm"]))
            if "differences" not in fit:
                lines.append(f"Fit of the offsets to the paper's column: {fit['status']} ({offsets}).")
            else:
                bound = [n for n, b in zip(NODES, fit["at_bound"]) if b]
                worst = max(fit["differences"].items(), key=lambda kv: abs(kv[1]))
                lines.append(f"Offsets (mm) within ±{summary['offset_limit_mm']} mm that bring the loads closest to the paper's "
                             f"column ({fit['method']}, {fit['evaluations']} runs): {offsets}"
                             f"{' (at the bound: ' + ', '.join(bound) + ')' if bound else ''}. There the largest difference "
                             f"from the paper is {worst[1]:+.1f} N ({worst[0]}); the column is reproduced to its printed "
                             f"digit: {'yes' if fit['reproduced'] else 'no'}. Model − paper there (N): "
                             + ", ".join(f"{n} {d:+.1f}" for n, d in fit["differences"].items()) + ".")
            lines.append("")
    return "\n".join(lines)


def figure(summary: dict, path) -> None:
    """Compression and shear bands per segment, one column per case, with our nominal values and
    the paper's published ones marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cases = [e for e in summary["cases"] if "loads" in e]
    fig, axes = plt.subplots(2, len(cases), figsize=(3.2 * len(cases), 6.5), squeeze=False)
    x = np.arange(len(SEGMENTS))
    for j, entry in enumerate(cases):
        for i, quantity in enumerate(QUANTITIES):
            ax = axes[i][j]
            loads = [l for l in entry["loads"] if l["quantity"] == quantity]
            low = np.array([l["min"] for l in loads])
            high = np.array([l["max"] for l in loads])
            ax.bar(x, high - low, bottom=low, width=0.5, color="tab:blue", alpha=0.35, label="band (±0.2 mm)")
            if loads[0]["nominal"] is not None:
                ax.plot(x, [l["nominal"] for l in loads], "o", color="tab:blue", ms=4, label="ours, nominal")
            if "published" in loads[0]:
                ax.plot(x, [l["published"] for l in loads], "x", color="tab:red", ms=6, mew=2, label="paper")
            ax.set_xticks(x, SEGMENTS, rotation=45, fontsize=7)
            ax.set_title(f"case {entry['case']}: {quantity}", fontsize=9)
            if j == 0:
                ax.set_ylabel(f"{quantity} (N)")
            ax.grid(alpha=0.3)
    with_paper = next((j for j, e in enumerate(cases) if "published" in e["loads"][0]), 0)
    axes[0][with_paper].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
