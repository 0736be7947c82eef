#!/usr/bin/env python3
"""The Python route of the reproduction: the five load cases of the paper's Table 1 with the
SpinePlant and NeuroFuzzyController FMUs, driven only by fmpy (no Rust master involved).

For each case: 20 s at a 1 ms communication step (defaults), the Rust master's algorithm (Jacobi by
default, as `spine-cosim run` and `spine-cosim reproduce`), every output recorded every 10 ms.
Writes into --out (default results/python):

- `case-N.csv`: every recorded output, `spine-cosim run --out` layout (`case-N.incomplete.csv` when
  an FMU stopped the run);
- `summary.json`: `{"cases": [...], "missing": [...], "info": {...}}`: the completed cases in the
  JSON of `spine-cosim run --json` (architecture page schema), the failed ones with the FMU's reason,
  and the settings, versions and wall times;
- `case-N.png`: node Z error (mm) and muscle forces (N) over time (matplotlib).

Usage: python harness/python/reproduce_fmpy.py [--dist dist] [--out results/python] [--cases 1 2 3 4 5]
       [--stop 20] [--step 0.001] [--algorithm jacobi|gauss-seidel] [--set plant.mass.vertebra=0.001 ...]
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import fmpy  # noqa: E402

from spine_fmpy.master import Experiment, Results  # noqa: E402
from spine_fmpy.paper import CASES, MUSCLES, NODES  # noqa: E402
from spine_fmpy.results import CONTROLLER, PLANT, steady_values, write_csv, write_json  # noqa: E402
from spine_fmpy.spine import run_case  # noqa: E402


def parse_set(text: str) -> tuple[str, float]:
    """`instance.variable=value` → (target, value); value as a float."""
    name, sep, value = text.partition("=")
    if not sep or "." not in name:
        raise argparse.ArgumentTypeError(f"--set {text}: expected INSTANCE.VARIABLE=VALUE, e.g. plant.mass.vertebra=0.001")
    try:
        return name.strip(), float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--set {text}: {value!r} is not a number") from None


def plot_case(path: Path, case: int, results: Results, targets_mm: list[float]) -> None:
    """Node Z error (mm) and the ten muscle forces (N) over time, one PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = [row[0] for row in results.rows]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for node, target in zip(NODES, targets_mm):
        top.plot(t, [target - z for z in results.column(f"{PLANT}.node.{node}.z")], label=node)
    top.set_ylabel("Z target − Z (mm)")
    top.set_title(f"Case {case}: SpinePlant + NeuroFuzzyController, fmpy master")
    top.legend(ncol=5, fontsize="small")
    top.grid(alpha=0.3)
    for muscle in MUSCLES:
        bottom.plot(t, results.column(f"{PLANT}.muscle.{muscle}.force"), label=muscle, lw=1)
    bottom.set_xlabel("time (s)")
    bottom.set_ylabel("muscle force (N)")
    bottom.legend(ncol=5, fontsize="x-small")
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def reproduce(dist: Path, out: Path, cases: list[int], experiment: Experiment, extra: dict, plots: bool = True) -> dict:
    """Runs the cases, writes the files (see the module documentation), returns the summary."""
    out.mkdir(parents=True, exist_ok=True)
    plant, controller = dist / "SpinePlant.fmu", dist / "NeuroFuzzyController.fmu"
    for path in (plant, controller):
        if not path.is_file():
            raise SystemExit(f"{path}: no such file (build the FMUs with `cargo xtask dist`, or pass --dist)")
    summary = {"cases": [], "missing": [], "info": {}}
    walls = {}
    for case in cases:
        started = time.perf_counter()
        results, case_summary = run_case(plant, controller, case, experiment, extra)
        walls[str(case)] = round(time.perf_counter() - started, 3)
        written = write_csv(out / f"case-{case}.csv", results)
        if case_summary is None:
            failure = results.failure
            summary["missing"].append(
                {
                    "case": case,
                    "controller": "NeuroFuzzyController",
                    "failure": {"time_s": failure.time, "message": str(failure)},
                }
            )
            print(f"case {case}: stopped: {failure}; results so far in {written}", file=sys.stderr)
            continue
        summary["cases"].append(case_summary)
        if plots:
            targets = [results.after[f"{CONTROLLER}.target.{node}.z"] for node in NODES]
            plot_case(out / f"case-{case}.png", case, results, targets)
        print(
            f"case {case}: max |e| = {case_summary['max_abs_error']:.4f} mm at t = {case_summary['time']} s "
            f"({walls[str(case)]} s wall); {written}"
        )
    summary["info"] = {
        "route": "fmpy (harness/python/reproduce_fmpy.py)",
        "fmpy": fmpy.__version__,
        "python": platform.python_version(),
        "algorithm": experiment.algorithm,
        "start_s": experiment.start,
        "stop_s": experiment.stop,
        "step_s": experiment.step,
        "record_every": experiment.every(),
        "parameters": extra,
        "wall_time_s": walls,
    }
    write_json(out / "summary.json", summary)
    return summary


def main(argv: list[str] | None = None) -> int:
    """Command line entry point (see the module documentation)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--dist", type=Path, default=Path("dist"), help="folder of the FMUs (cargo xtask dist)")
    parser.add_argument("--out", type=Path, default=Path("results/python"), help="output folder")
    parser.add_argument("--cases", type=int, nargs="+", default=CASES, choices=CASES, help="load cases of Table 1")
    parser.add_argument("--stop", type=float, default=20.0, help="stop time (s)")
    parser.add_argument("--step", type=float, default=1e-4, help="communication step (s; the FMUs' default)")
    parser.add_argument("--algorithm", choices=["jacobi", "gauss-seidel"], default="jacobi")
    parser.add_argument("--set", type=parse_set, action="append", default=[], metavar="INSTANCE.VARIABLE=VALUE",
                        help="a parameter over the case's, e.g. plant.mass.vertebra=0.001 (repeatable)")
    parser.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    parser.add_argument("--compare", type=Path, metavar="SUMMARY.json",
                        help="a Rust summary (`spine-cosim reproduce`'s summary.json, or one `spine-cosim run "
                             "--json` object) to compare the steady states with; prints the largest difference")
    args = parser.parse_args(argv)
    experiment = Experiment(stop=args.stop, step=args.step, algorithm=args.algorithm)
    try:
        experiment.validate()
    except ValueError as error:
        parser.error(str(error))
    summary = reproduce(args.dist, args.out, args.cases, experiment, dict(args.set), plots=not args.no_plots)
    print(f"wrote {args.out / 'summary.json'}: {len(summary['cases'])} cases complete, {len(summary['missing'])} stopped")
    if args.compare:
        for case, difference, name in compare(summary, json.loads(args.compare.read_text(encoding="utf-8"))):
            print(f"case {case}: largest |fmpy - Rust| over the steady-state values = {difference:.3g} ({name})")
    return 0 if not summary["missing"] else 1


def compare(ours: dict, theirs: dict) -> list[tuple[int, float, str]]:
    """Per case present in both: (case, largest absolute difference over the steady-state values
    both have, in their units (N, mm, deg, N·mm), and where). `theirs` is a summary with "cases" or
    one case object."""
    their_cases = {c["case"]: c for c in theirs.get("cases", [theirs] if "case" in theirs else [])}
    out = []
    for case in ours["cases"]:
        if case["case"] in their_cases:
            a, b = steady_values(case), steady_values(their_cases[case["case"]])
            common = sorted(set(a) & set(b))
            worst = max(common, key=lambda k: abs(a[k] - b[k]))
            out.append((case["case"], abs(a[worst] - b[worst]), worst))
    return out


if __name__ == "__main__":
    sys.exit(main())
