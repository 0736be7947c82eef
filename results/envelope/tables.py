"""The campaign's figure, results/envelope/envelope.png, from its JSON files (campaign.sh,
preactivation.py): each bound per case, controller and exchange order (bars: the value that
holds; crosses: the one that fails), and the pre-activation sweep's peak |e|. The tables are in
the report (results/report.md, "Robustness envelope"), which `spine-cosim reproduce` writes from
the same files. Run from the repository root with the test suite's venv (matplotlib)."""

import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

O = "results/envelope"
CONTROLLERS = {"NeuroFuzzyController": "NF", "PidController": "PID"}
ORDERS = {"jacobi": "", "gauss-seidel": ".gauss-seidel"}
BOUNDS = {
    "load": ("largest extra L1 load held 0.5 s, |e| < 2 mm", "N", False),
    "moment": ("largest L1 moment held 0.5 s, |e| < 2 mm", "N·mm", False),
    "stiffness": ("lowest stiffness factor, |e| < 0.01 mm at 20 s", "1", True),
    "delay": ("longest plant → controller delay, |e| < 0.01 mm at 20 s", "s", True),
}


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        return None


fig, axes = plt.subplots(1, 5, figsize=(24, 4.5))
series = [(c, o) for c in CONTROLLERS for o in ORDERS]
width = 0.8 / len(series)
for ax, (bound, (title, unit, log)) in zip(axes, BOUNDS.items()):
    for k, (controller, order) in enumerate(series):
        doc = load(f"{O}/{bound}-{controller}{ORDERS[order]}.json")
        if doc is None:
            continue
        rows = [(s["case"], s["envelope"]["largest_passing"], s["envelope"]["smallest_failing"])
                for s in doc["cases"]]
        xs = [c + width * (k - (len(series) - 1) / 2) for c, _, _ in rows]
        ax.bar(xs, [p for _, p, _ in rows], width=width,
               label=f"{CONTROLLERS[controller]} {order}: holds")
        ax.plot(xs, [f for _, _, f in rows], "kx", markersize=4,
                label="fails" if k == len(series) - 1 else None)
    ax.set_title(title, fontsize=8)
    ax.set_xlabel("load case")
    ax.set_ylabel(unit)
    ax.set_xticks(range(1, 6))
    if log:
        ax.set_yscale("log")
    ax.legend(fontsize=6)
ax = axes[4]
for controller, short in CONTROLLERS.items():
    doc = load(f"{O}/preactivation-{controller}.json")
    if doc is None:
        continue
    for case in range(1, 6):
        pts = [(r["lambda"], r["peak_error_mm"]) for r in doc["runs"]
               if r["case"] == case and r["passed"] and r["peak_error_mm"] is not None]
        ax.plot([x for x, _ in pts], [y for _, y in pts], "o-" if short == "NF" else "s--",
                color=f"C{case - 1}", label=f"{short} case {case}")
ax.set_title("peak |e| of the transient against pre-activation λ (converged runs)", fontsize=8)
ax.set_xlabel("λ (fraction of the static inverse's activation)")
ax.set_ylabel("mm")
ax.legend(fontsize=6, ncol=2)
fig.tight_layout()
fig.savefig(f"{O}/envelope.png.part.png", dpi=110)
os.replace(f"{O}/envelope.png.part.png", f"{O}/envelope.png")
