"""The studies that ship (`harness/python/studies/*.toml`), run and analysed into one folder:

    python -m spine_fmpy.study.shipped --out results/studies [--quick] [--workers N | --scheduler A | --serial]

writes, per study, its results (`<name>.csv`, `<name>.study.json`), its analysis (`<name>.json`)
and figure (`<name>.png`); a throughput measurement (`throughput.json`: the same samples serially
and on the cluster); and `report.md`, the report's section on them. `cargo xtask study` runs it.
`--quick` shrinks every study (fewer samples, shorter runs) to check the pipeline in minutes; its
report says so on its first line.

Runs resume: an interrupted call continues where it stopped (see `store`).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
import tomllib
from pathlib import Path

from ..paper import NODES, SEGMENTS, TABLE3_PRINTED_RESOLUTION_N
from . import band, sensitivity
from .runner import run_study, tasks_of
from .design import Sample
from .sample import run_sample
from .spec import Spec, parse_spec

STUDIES = Path(__file__).resolve().parents[2] / "studies"
"""Folder of the shipped specs."""

BAND = "table3-band"
SENSITIVITY = "sensitivity"
"""The transient's sensitivity (co-simulations)."""
STEADY = "sensitivity-steady"
"""The steady loads' sensitivity (static inverse)."""

LABELS = {
    "compression_L5_S1": "L5-S1 compression, steady (static inverse) (N)",
    "muscle_force_sum": "sum of the ten muscle forces, steady (static inverse) (N)",
    "peak_error": "peak |target − z| over the run, any level (mm)",
    "late_peak_error": "peak |target − z| from 1 s to the end of the run (3 s), any level (mm)",
    "peak_muscle_force": "peak muscle force over the run, any muscle (N)",
}

THROUGHPUT_BASE_SAMPLES = 8
"""Base samples of the throughput measurement: 8·(8 + 2) = 80 co-simulations of the transient
sensitivity study's design, on the fmpy master (the engine's default route; the study itself runs
on the Rust master): enough that the cluster's start is a small part of its time."""

THROUGHPUT_STOP_S = 3.0
"""Simulated time of each throughput sample (s): the transient study's own. With 1 s samples the
cluster's fixed costs (each worker unpacks the FMUs for its first sample) hid its parallelism:
measured on the shared machine, 1.31 samples/s serially against 0.79 on two workers."""


def load(name: str, quick: bool, dist: Path | None) -> Spec:
    """A shipped spec; `quick` shrinks it (band: 2 levels, cases 3 and 4; sensitivity: n = 8,
    2 s runs; steady sensitivity: n = 16)."""
    path = STUDIES / f"{name}.toml"
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    if quick:
        if name == BAND:
            data["cases"] = [3, 4]
            for entry in data["parameters"].values():
                entry["levels"] = 2
        elif name == STEADY:
            data["design"]["n"] = 16
        else:
            data["design"]["n"] = 8
            data["simulation"]["stop"] = 2.0
    return parse_spec(data, path, dist)


FIT_EVALUATIONS = 80
"""Largest number of model runs of one case's offset fit."""


def loads_at(spec: Spec, case: int, offsets_mm) -> dict | None:
    """The segment loads (N) of one run of the band study's model at the given offsets (mm), or
    None when the run did not complete."""
    values = tuple(float(offsets_mm[NODES.index(p.name.split(".", 1)[1])]) for p in spec.parameters)
    result = run_sample(tasks_of(spec, [Sample(-1, case, values)])[0], spec.fmus)
    return result["outputs"] if result["status"] == "ok" else None


def best_grid_offsets(rows: list[dict], case: int) -> list[float] | None:
    """The offsets (mm) of the band study's completed sample of `case` closest to the paper's
    column, by the fit's weighted norm; None without a published column or a completed sample."""
    from ..paper import TABLE3_CONTROL

    published = TABLE3_CONTROL.get(case)
    done = band.case_rows(rows, case)
    if published is None or not done:
        return None

    def misfit(row):
        return sum(((row[band.output_name(q, seg)] - published[q][k]) / TABLE3_PRINTED_RESOLUTION_N[q]) ** 2
                   for q in band.QUANTITIES for k, seg in enumerate(SEGMENTS))

    best = min(done, key=misfit)
    return [best[o] for o in band.OFFSETS]


def fit_published(spec: Spec, case: int, starts_mm: list[list[float]]) -> dict:
    """The offsets within ±0.2 mm that bring the model's ten loads closest to the paper's column
    (each weighted by its printed resolution), by bounded least squares on the model itself from
    each start (the linear estimate, the best grid sample: the loads are far from linear in the
    offsets), keeping the best; the loads there, their differences from the paper, and whether
    they equal the printed values to the last digit."""
    import numpy as np
    from scipy.optimize import least_squares

    from ..paper import TABLE3_CONTROL

    names = [(q, k, band.output_name(q, s)) for q in band.QUANTITIES for k, s in enumerate(SEGMENTS)]

    def weighted(offsets):
        loads = loads_at(spec, case, offsets)
        if loads is None:
            return np.full(len(names), 1e6)
        return np.array([(loads[n] - TABLE3_CONTROL[case][q][k]) / TABLE3_PRINTED_RESOLUTION_N[q] for q, k, n in names])

    limit = band.OFFSET_LIMIT_MM
    fits = [least_squares(weighted, np.clip(start, -limit, limit), bounds=(-limit, limit), diff_step=1e-3,
                          max_nfev=FIT_EVALUATIONS) for start in starts_mm]
    fit = min(fits, key=lambda f: f.cost)
    offsets = fit.x.tolist()
    loads = loads_at(spec, case, offsets)
    if loads is None:
        return {"offsets_mm": offsets, "status": "the run at the fitted offsets did not complete"}
    differences = {n: loads[n] - TABLE3_CONTROL[case][q][k] for q, k, n in names}
    reproduced = all(abs(differences[n]) <= 0.5 * TABLE3_PRINTED_RESOLUTION_N[q] for q, _, n in names)
    return {"offsets_mm": offsets, "at_bound": [abs(abs(x) - limit) < 1e-6 for x in offsets],
            "method": spec.method, "evaluations": int(sum(f.nfev for f in fits)), "starts": len(fits),
            "weighted_rms": float(np.sqrt(2.0 * fit.cost / len(names))),
            "differences": differences, "reproduced": reproduced}


def run_band(out: Path, quick: bool, where: dict, dist: Path | None) -> tuple[dict, dict]:
    """The band study and its analysis."""
    spec = load(BAND, quick, dist)
    report = run_study(spec, out / f"{BAND}.csv", **where)
    summary = band.analyse(report.rows, spec.cases)
    for entry in summary["cases"]:
        if "linear_fit" in entry:
            starts = [entry["linear_fit"]["offsets_mm"]]
            grid = best_grid_offsets(report.rows, entry["case"])
            if grid is not None:
                starts.append(grid)
            entry["fit"] = fit_published(spec, entry["case"], starts)
    band.figure(summary, out / f"{BAND}.png")
    (out / f"{BAND}.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    return summary, _run_facts(report)


def run_sensitivity(name: str, out: Path, quick: bool, where: dict, dist: Path | None) -> tuple[dict, dict, Spec]:
    """A sensitivity study (`SENSITIVITY` or `STEADY`) and its indices."""
    spec = load(name, quick, dist)
    report = run_study(spec, out / f"{name}.csv", **where)
    summary = sensitivity.analyse(spec, report.rows)
    sensitivity.figure(summary, out / f"{name}.png", LABELS)
    (out / f"{name}.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    return summary, _run_facts(report), spec


def _run_facts(report) -> dict:
    return {"samples": report.total, "ran": report.submitted, "reused": report.reused, "seconds": report.seconds,
            "workers": report.workers, "statuses": report.counts(), "throughput": report.throughput()}


def throughput(out: Path, quick: bool, workers: int | None, dist: Path | None) -> dict:
    """The same samples (the transient sensitivity study at n = THROUGHPUT_BASE_SAMPLES, each
    THROUGHPUT_STOP_S long, on the fmpy master) serially and on a LocalCluster: samples per second
    of each, measured now (fresh files, nothing reused)."""
    path = STUDIES / f"{SENSITIVITY}.toml"
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    data["design"]["n"] = THROUGHPUT_BASE_SAMPLES
    data["simulation"]["stop"] = 1.0 if quick else THROUGHPUT_STOP_S
    data["simulation"]["method"] = "cosimulation"
    spec = parse_spec(data, path, dist)
    folder = out / "throughput"
    load_before = os.getloadavg()
    serial = run_study(spec, folder / "serial.csv", serial=True, overwrite=True)
    started = time.perf_counter()
    cluster = run_study(spec, folder / "cluster.csv", workers=workers, overwrite=True)
    with_startup = time.perf_counter() - started
    same = [{k: v for k, v in r.items() if k != "wall_s"} for r in serial.rows] == [
        {k: v for k, v in r.items() if k != "wall_s"} for r in cluster.rows]
    facts = {
        "samples": serial.total,
        "stop_s": spec.experiment.stop,
        "serial_samples_per_s": serial.throughput(),
        "cluster_samples_per_s": cluster.throughput(),
        "cluster_workers": cluster.workers,
        "cluster_seconds_with_startup": with_startup,
        "speedup": cluster.throughput() / serial.throughput() if serial.throughput() else None,
        "same_rows": same,
        "serial_mean_sample_wall_s": sum(r["wall_s"] for r in serial.rows) / len(serial.rows),
        "cluster_mean_sample_wall_s": sum(r["wall_s"] for r in cluster.rows) / len(cluster.rows),
        "cpus": os.cpu_count(),
        "load_average_1_5_15_min_before": list(load_before),
        "load_average_1_5_15_min_after": list(os.getloadavg()),
    }
    (out / "throughput.json").write_text(json.dumps(facts, indent=2) + "\n", encoding="utf-8")
    return facts


def report_markdown(quick: bool, band_summary, band_facts, sensitivities: list, speed) -> str:
    """The report section."""
    o = []
    if quick:
        o.append("**QUICK RUN** (`--quick`: shrunken studies to check the pipeline; not the shipped results).\n")
    o.append("## Parameter studies (Dask)\n")
    o.append("Run by `cargo xtask study` (`python -m spine_fmpy.study.shipped`): each sample is one run of the real "
             "FMUs through the fmpy master, or through the Rust master where a spec says `method = \"spine-cosim\"` "
             "(bit-identical rows, about three times faster), or the plant's static inverse where only the steady state "
             "is asked, on a Dask LocalCluster. Specs: `harness/python/studies/`.\n")
    if band_summary is not None:
        o.append("### Table 3 band: the loads the paper's stated error allows\n")
        o.append(f"Every target Z offset by −0.2, 0 or +0.2 mm per level (3^5 postures per case), the paper's own bound on its "
                 f"steady error. {band_facts['samples']} samples ({_statuses(band_facts)}).\n")
        o.append(f"![Table 3 band]({BAND}.png)\n")
        o.append(band.markdown(band_summary))
        inside = [(e["case"], l) for e in band_summary["cases"] for l in e.get("loads", []) if "inside" in l]
        if inside:
            n_in = sum(1 for _, l in inside if l["inside"])
            o.append(f"Published values inside the band: {n_in} of {len(inside)}.\n")
            outside = [f"case {c} {l['quantity']} {l['segment']} ({l['published']:g} N; band {l['min']:.1f} to {l['max']:.1f})"
                       for c, l in inside if not l["inside"]]
            if outside:
                o.append("No admissible error reaches: " + "; ".join(outside) + ".\n")
    for name, sens_summary, sens_facts, sens_spec in sensitivities:
        what = "the steady loads" if sens_spec.method == "statics" else "the transient"
        runs = "static-inverse solves" if sens_spec.method == "statics" else (
            f"co-simulations of {sens_spec.experiment.stop:g} s at {1e3 * sens_spec.experiment.step:g} ms")
        o.append(f"### Sensitivity of {what}: Sobol' indices\n")
        o.append(f"{sens_spec.title} (`{name}.toml`). Saltelli's scheme, n = {sens_summary['base_samples']} base samples, "
                 f"{sens_facts['samples']} {runs} ({_statuses(sens_facts)}); "
                 f"{int(100 * sens_summary['confidence'])} % bootstrap intervals (± half-widths). Ranges:\n")
        o += ["| parameter | distribution | bounds | why |", "|---|---|---|---|"]
        for p in sens_spec.parameters:
            o.append(f"| {p.name} | {p.distribution} | [{p.bounds[0]:.4g}, {p.bounds[1]:.4g}] | {p.why} |")
        o.append("")
        o.append(f"![Sobol indices, {what}]({name}.png)\n")
        o.append(sensitivity.markdown(sens_summary, LABELS))
    if speed is not None:
        o.append("### Throughput\n")
        o.append(f"The same {speed['samples']} co-simulations ({speed['stop_s']:g} s each): serially "
                 f"{speed['serial_samples_per_s']:.2f} samples/s, on a LocalCluster of {speed['cluster_workers']} worker processes "
                 f"{speed['cluster_samples_per_s']:.2f} samples/s ({speed['speedup']:.2f}×; "
                 f"{speed['cluster_seconds_with_startup']:.1f} s including the cluster's start); rows identical: "
                 f"{'yes' if speed['same_rows'] else 'NO'}. One sample took {speed['serial_mean_sample_wall_s']:.2f} s "
                 f"serially and {speed['cluster_mean_sample_wall_s']:.2f} s in a worker (means of the rows' wall times). Measured on a machine of {speed['cpus']} CPUs shared with other "
                 f"jobs (1-minute load average {speed['load_average_1_5_15_min_before'][0]:.1f} before, "
                 f"{speed['load_average_1_5_15_min_after'][0]:.1f} after): the figures are what this run got, "
                 f"not the scaling of an idle machine.\n")
    return "\n".join(o)


def _statuses(facts: dict) -> str:
    return ", ".join(f"{n} {s}" for s, n in sorted(facts["statuses"].items()))


def main(argv: list[str] | None = None) -> int:
    """Entry point."""
    p = argparse.ArgumentParser(prog="python -m spine_fmpy.study.shipped", description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, default=Path("results/studies"))
    p.add_argument("--quick", action="store_true", help="shrunken studies, to check the pipeline")
    p.add_argument("--only", choices=[BAND, STEADY, SENSITIVITY], help="run one study")
    p.add_argument("--no-throughput", action="store_true", help="skip the serial-against-cluster measurement")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int)
    where.add_argument("--scheduler")
    where.add_argument("--serial", action="store_true")
    p.add_argument("--dist", type=Path)
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    where = {"workers": args.workers, "scheduler": args.scheduler, "serial": args.serial}
    band_summary = band_facts = speed = None
    sensitivities = []
    if args.only in (None, BAND):
        band_summary, band_facts = run_band(args.out, args.quick, where, args.dist)
        print(f"{BAND}: {_statuses(band_facts)}; {band_facts['throughput']:.2f} samples/s")
    for name in (STEADY, SENSITIVITY):
        if args.only in (None, name):
            sens_summary, sens_facts, sens_spec = run_sensitivity(name, args.out, args.quick, where, args.dist)
            sensitivities.append((name, sens_summary, sens_facts, sens_spec))
            print(f"{name}: {_statuses(sens_facts)}; {sens_facts['throughput']:.2f} samples/s")
    if not args.no_throughput and args.only is None:
        speed = throughput(args.out, args.quick, args.workers, args.dist)
        print(f"throughput: serial {speed['serial_samples_per_s']:.2f}, cluster {speed['cluster_samples_per_s']:.2f} samples/s")
    text = report_markdown(args.quick, band_summary, band_facts, sensitivities, speed)
    (args.out / "report.md").write_text(text + "\n", encoding="utf-8")
    print(f"wrote {args.out / 'report.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
