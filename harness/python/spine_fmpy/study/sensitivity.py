"""Sobol' indices (SALib) of a study drawn with the sobol design: first-order S1 and total ST of
each output with respect to each factor (a parameter, or a group of them), with SALib's bootstrap
95 % confidence intervals.

Saltelli's scheme evaluates the model in blocks of D + 2 rows for D factors (one base sample: A,
B and the D mixed rows). A sample that did not complete (its FMU stopped the run) invalidates its block, so
whole blocks with a failed sample are dropped and the indices are estimated from the remaining
blocks; how many were dropped is reported beside the indices.
"""

from __future__ import annotations

import numpy as np

from .spec import Spec

CONFIDENCE = 0.95
"""Confidence level of the bootstrap intervals."""

RESAMPLES = 1000
"""Bootstrap resamples of SALib's interval estimate."""


def analyse(spec: Spec, rows: list[dict], seed: int = 0) -> dict:
    """The indices of every output of a sobol-design study, per case (JSON-ready)."""
    from SALib.analyze import sobol

    if spec.design.method != "sobol" or spec.design.second_order:
        raise ValueError("Sobol' indices need a sobol design without second order")
    problem = spec.problem()
    factors = spec.factors()
    block = len(factors) + 2
    per_case = len(rows) // len(spec.cases)
    members = {f: [p.name for p in spec.parameters if p.factor == f] for f in factors}
    out = {"parameters": factors, "members": members, "varied": problem["names"], "bounds": problem["bounds"],
           "dists": problem["dists"], "base_samples": spec.design.n, "confidence": CONFIDENCE, "cases": []}
    for k, case in enumerate(spec.cases):
        case_rows = sorted((r for r in rows if r["case"] == case), key=lambda r: r["sample"])
        if len(case_rows) != per_case:
            raise ValueError(f"case {case}: {len(case_rows)} rows, expected {per_case}: the study is not complete")
        blocks = [case_rows[i:i + block] for i in range(0, per_case, block)]
        kept = [b for b in blocks if all(r["status"] == "ok" for r in b)]
        entry = {"case": case, "blocks": len(blocks), "dropped_blocks": len(blocks) - len(kept), "outputs": {}}
        if len(kept) < 2:
            out["cases"].append(entry)
            continue
        for output in spec.outputs:
            y = np.array([r[output.name] for b in kept for r in b], dtype=float)
            if np.ptp(y) == 0.0:
                entry["outputs"][output.name] = {"constant": float(y[0])}
                continue
            s = sobol.analyze(problem, y, calc_second_order=False, num_resamples=RESAMPLES,
                              conf_level=CONFIDENCE, seed=seed)
            entry["outputs"][output.name] = {
                "mean": float(y.mean()),
                "std": float(y.std()),
                **{key: [float(v) for v in s[key]] for key in ("S1", "S1_conf", "ST", "ST_conf")},
            }
        out["cases"].append(entry)
    return out


def markdown(summary: dict, labels: dict | None = None) -> str:
    """One table per case and output: S1 and ST ± their half-widths."""
    labels = labels or {}
    lines = []
    for entry in summary["cases"]:
        lines.append(f"#### Case {entry['case']}\n")
        lines.append(f"{entry['blocks'] - entry['dropped_blocks']} of {entry['blocks']} Saltelli blocks used "
                     f"({entry['dropped_blocks']} dropped: a sample in them did not complete).\n")
        for name, result in entry["outputs"].items():
            title = labels.get(name, name)
            if "constant" in result:
                lines.append(f"**{title}**: constant ({result['constant']:.4g}) over the samples.\n")
                continue
            lines.append(f"**{title}** (mean {result['mean']:.4g}, sd {result['std']:.3g}). {headline(summary, result)}\n")
            lines += ["| factor | S1 | ST |", "|---|---|---|"]
            members = summary.get("members", {})
            for i, parameter in enumerate(summary["parameters"]):
                grouped = members.get(parameter, [parameter])
                label = parameter if grouped == [parameter] else f"{parameter} ({', '.join(grouped)})"
                lines.append(f"| {label} | {result['S1'][i]:.3f} ± {result['S1_conf'][i]:.3f} "
                             f"| {result['ST'][i]:.3f} ± {result['ST_conf'][i]:.3f} |")
            lines.append("")
    return "\n".join(lines)


def headline(summary: dict, result: dict) -> str:
    """One sentence: the parameters by total index (those whose interval excludes 0.05), and how
    wide the intervals are."""
    order = sorted(range(len(summary["parameters"])), key=lambda i: -result["ST"][i])
    clear = [i for i in order if result["ST"][i] - result["ST_conf"][i] > 0.05]
    widest = max(max(result["S1_conf"]), max(result["ST_conf"]))
    named = ", ".join(f"{summary['parameters'][i]} (ST {result['ST'][i]:.2f} ± {result['ST_conf'][i]:.2f})" for i in clear)
    lead = f"Total index clearly above 0.05: {named}." if clear else "No total index is clearly above 0.05."
    width = "wide" if widest > 0.1 else "narrow"
    return f"{lead} The intervals are {width}: half-widths up to {widest:.2f}."


def figure(summary: dict, path, labels: dict | None = None) -> None:
    """S1 and ST bars with their confidence intervals, one panel per output (first case)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = labels or {}
    entry = summary["cases"][0]
    outputs = [(n, r) for n, r in entry["outputs"].items() if "constant" not in r]
    parameters = summary["parameters"]
    fig, axes = plt.subplots(len(outputs), 1, figsize=(9, 2.4 * len(outputs)), squeeze=False)
    x = np.arange(len(parameters))
    for ax, (name, result) in zip(axes[:, 0], outputs):
        ax.bar(x - 0.2, result["S1"], 0.4, yerr=result["S1_conf"], capsize=2, label="S1 (first order)")
        ax.bar(x + 0.2, result["ST"], 0.4, yerr=result["ST_conf"], capsize=2, label="ST (total)")
        ax.set_title(f"case {entry['case']}: {labels.get(name, name)}", fontsize=9)
        ax.set_xticks(x, parameters, rotation=30, ha="right", fontsize=7)
        ax.axhline(0.0, color="black", lw=0.5)
        ax.grid(alpha=0.3, axis="y")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
