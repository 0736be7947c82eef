"""Results files in `spine-cosim`'s formats: the CSV (fmpy's layout: a quoted header with `time`
first, one column per `<instance>.<variable>`, Booleans as True/False) and the JSON summary of the
architecture page (`harness/src/summary.rs`, `harness/src/results/spine_summary.rs`).

Units: forces N, moments N·mm, positions mm, angles deg, time s.
"""

from __future__ import annotations

import csv
import json
import os
from pathlib import Path

from .master import Results
from .paper import MUSCLES, NODES, SEGMENTS

PLANT = "plant"
"""Instance name of the plant in the spine system (as `harness::ssp::PLANT`)."""

CONTROLLER = "controller"
"""Instance name of the controller in the spine system (as `harness::ssp::CONTROLLER`)."""


def _cell(value: float, kind: str) -> str:
    if kind in ("Integer", "Enumeration"):
        return str(int(value))
    if kind == "Boolean":
        return "True" if value != 0.0 else "False"
    return repr(float(value))


def write_csv(path: Path, results: Results) -> Path:
    """Writes `results` to `path` (via a temporary file, renamed when complete); a run that stopped
    early goes to `<stem>.incomplete.csv` instead, as `spine-cosim run --out` does. Returns the
    path written. Reals are written with Python's shortest round-trip repr (exact doubles)."""
    path = Path(path)
    target = path if results.failure is None else path.with_name(f"{path.stem}.incomplete.csv")
    partial = path.with_name(f".{path.name}.partial")
    with open(partial, "w", encoding="utf-8", newline="") as f:
        f.write(",".join(['"time"'] + ['"' + c.replace('"', '""') + '"' for c in results.columns]) + "\n")
        for row in results.rows:
            f.write(
                ",".join([repr(float(row[0]))] + [_cell(v, k) for v, k in zip(row[1:], results.kinds)]) + "\n"
            )
    if results.failure is not None and path.exists():
        path.unlink()
    os.replace(partial, target)
    return target


def read_csv(path: Path) -> tuple[list[str], list[list[float]]]:
    """Reads a CSV of this layout (ours or spine-cosim's): (header without `time`, rows of floats
    with time first; True/False read as 1.0/0.0)."""
    with open(path, encoding="utf-8", newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        if header[0] != "time":
            raise ValueError(f"{path}: the first column is {header[0]!r}, expected 'time'")
        rows = []
        for line in reader:
            rows.append([1.0 if c == "True" else 0.0 if c == "False" else float(c) for c in line])
    return header[1:], rows


def spine_summary(case: int, results: Results, targets_mm: list[float]) -> dict:
    """The architecture page's JSON summary of a spine run, from its last recorded row;
    `targets_mm[i]` is the controller's target Z of node L(i+1) (mm). Same fields and order as
    `spine-cosim run --json` (`moment` per segment included, statics-only fields omitted)."""
    last = results.last
    muscles = [
        {
            "name": m,
            "force": last(f"{PLANT}.muscle.{m}.force"),
            "activation": last(f"{CONTROLLER}.muscle.{m}.activation"),
        }
        for m in MUSCLES
    ]
    segments = []
    for s in SEGMENTS:
        v = s.replace("-", "_")
        segment = {
            "name": s,
            "compression": last(f"{PLANT}.segment.{v}.compression"),
            "shear": last(f"{PLANT}.segment.{v}.shear"),
            "follower_angle": last(f"{PLANT}.segment.{v}.follower_angle"),
        }
        if f"{PLANT}.segment.{v}.moment" in results.columns:
            segment["moment"] = last(f"{PLANT}.segment.{v}.moment")
        segments.append(segment)
    nodes, error = [], 0.0
    for node, target in zip(NODES, targets_mm):
        z = last(f"{PLANT}.node.{node}.z")
        error = max(error, abs(target - z))
        nodes.append({"name": node, "x": last(f"{PLANT}.node.{node}.x"), "z": z})
    return {
        "case": case,
        "source": "cosimulation",
        "muscles": muscles,
        "segments": segments,
        "nodes": nodes,
        "max_abs_error": error,
        "time": results.rows[-1][0],
    }


def write_json(path: Path, value) -> None:
    """Writes `value` as indented JSON (UTF-8, trailing newline)."""
    Path(path).write_text(json.dumps(value, indent=2) + "\n", encoding="utf-8")


def steady_values(summary: dict) -> dict[str, float]:
    """The steady-state numbers of a summary, flattened by name (e.g. `muscle.L1_left.force`,
    `segment.L1-L2.shear`, `node.L3.z`, `max_abs_error`), for comparisons."""
    values = {}
    for m in summary["muscles"]:
        values[f"muscle.{m['name']}.force"] = m["force"]
        values[f"muscle.{m['name']}.activation"] = m["activation"]
    for s in summary["segments"]:
        for key in ("compression", "shear", "follower_angle", "moment"):
            if s.get(key) is not None:
                values[f"segment.{s['name']}.{key}"] = s[key]
    for n in summary["nodes"]:
        values[f"node.{n['name']}.x"] = n["x"]
        values[f"node.{n['name']}.z"] = n["z"]
    if summary.get("max_abs_error") is not None:
        values["max_abs_error"] = summary["max_abs_error"]
    return values
