"""What a whole `spine-cosim run --case 1 --json` costs (20 s of simulated time at a 1 ms and at a
0.1 ms exchange step, process start to exit), beside the fmpy loop over the same FMUs (this
package's master on fmpy's FMU2Slave, the same FMI calls, from loading the FMUs to the last
step), with their ratio. Issue 10's targets for spine-cosim: at most 50 ms at 1 ms, 0.3 s at 0.1 ms
(wall time, median of 5). The 0.1 ms runs are on the FMUs' defaults (the physical trunk-slice
masses, whose largest converging step in case 1 is ~0.32 ms); the 1 ms runs on the first
defaults (50 kg per vertebra, 50 /s mass damping, the 35 mm block's radius of gyration: the
report's "50 kg (first defaults)" configuration), where 1 ms converges.

    ../../.venv/bin/python -m spine_fmpy.bench [--repeat 5] [--fmpy-repeat 3] [--dist DIR]

Prints, per step size, the medians of wall time and of CPU time (user + system: the machine may be
shared, and wall time then includes time spent waiting for a core) and checks that both routes
ended at the same state (max |e| of their summaries).
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

from .master import Experiment
from .rust import REPO, find_spine_cosim
from .spine import run_case

CASE = 1
STOP_S = 20.0
STEPS_S = (1e-3, 1e-4)
TARGETS_S = {1e-3: 0.05, 1e-4: 0.3}
# Plant parameters over the FMU's defaults, per step: at 1 ms the first defaults (the physical
# masses are unstable at 1 ms).
FIRST_DEFAULTS = {
    "plant.mass.vertebra": 0.05,
    "plant.damping.rayleigh_alpha": 50.0,
    "plant.mass.vertebra_radius_of_gyration": round(35.0 / 6**0.5, 4),
}
OVERRIDES = {1e-3: FIRST_DEFAULTS, 1e-4: {}}


def _children_cpu_s() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def spine_cosim_run(binary: Path, dist: Path, step_s: float) -> tuple[float, float, dict]:
    """One `spine-cosim run --case 1 --json` process: (wall s, CPU s, its JSON summary)."""
    args = [
        str(binary), "run", "--case", str(CASE), "--json", "--stop", str(STOP_S), "--step", str(step_s),
        "--plant", str(dist / "SpinePlant.fmu"), "--controller", str(dist / "NeuroFuzzyController.fmu"),
    ]
    for name, value in OVERRIDES[step_s].items():
        args += ["--set", f"{name}={value}"]
    cpu = _children_cpu_s()
    started = time.perf_counter()
    done = subprocess.run(args, cwd=REPO, capture_output=True, text=True)
    wall = time.perf_counter() - started
    cpu = _children_cpu_s() - cpu
    if done.returncode != 0:
        raise RuntimeError(f"`{' '.join(args)}` exited with {done.returncode}: {done.stderr.strip()}")
    return wall, cpu, json.loads(done.stdout)


def fmpy_run(dist: Path, step_s: float) -> tuple[float, float, dict]:
    """The same experiment on the fmpy master in this process: (wall s, CPU s, its summary)."""
    experiment = Experiment(stop=STOP_S, step=step_s)
    cpu = time.process_time()
    started = time.perf_counter()
    results, summary = run_case(
        dist / "SpinePlant.fmu", dist / "NeuroFuzzyController.fmu", CASE, experiment, OVERRIDES[step_s]
    )
    wall = time.perf_counter() - started
    cpu = time.process_time() - cpu
    if summary is None:
        raise RuntimeError(f"the fmpy run stopped: {results.failure}")
    return wall, cpu, summary


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m spine_fmpy.bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=5, help="spine-cosim runs per step size (default 5)")
    parser.add_argument("--fmpy-repeat", type=int, default=3, help="fmpy runs per step size (default 3)")
    parser.add_argument("--dist", type=Path, default=REPO / "dist", help="folder of the packaged FMUs")
    args = parser.parse_args(argv)
    binary = find_spine_cosim()
    if binary is None:
        print("spine-cosim not found: build it (cargo build --release -p harness) or set SPINE_COSIM", file=sys.stderr)
        return 2
    for fmu in ("SpinePlant.fmu", "NeuroFuzzyController.fmu"):
        if not (args.dist / fmu).is_file():
            print(f"{args.dist / fmu} not found: run `cargo xtask dist`", file=sys.stderr)
            return 2
    print(f"spine-cosim: {binary}; FMUs: {args.dist}; case {CASE}, {STOP_S:g} s, Jacobi")
    for step_s in STEPS_S:
        rust = [spine_cosim_run(binary, args.dist, step_s) for _ in range(args.repeat)]
        python = [fmpy_run(args.dist, step_s) for _ in range(args.fmpy_repeat)]
        rust_wall = statistics.median(r[0] for r in rust)
        rust_cpu = statistics.median(r[1] for r in rust)
        py_wall = statistics.median(r[0] for r in python)
        py_cpu = statistics.median(r[1] for r in python)
        gap = abs(rust[0][2]["max_abs_error"] - python[0][2]["max_abs_error"])
        steps = round(STOP_S / step_s)
        on = ", ".join(f"{k}={v}" for k, v in OVERRIDES[step_s].items()) or "the FMUs' defaults"
        print(
            f"step {step_s * 1e3:g} ms ({steps} steps; {on}):\n"
            f"  spine-cosim whole process, median of {args.repeat}: wall {rust_wall * 1e3:.1f} ms, "
            f"CPU {rust_cpu * 1e3:.1f} ms ({rust_cpu / steps * 1e6:.2f} us/step; target wall <= "
            f"{TARGETS_S[step_s] * 1e3:g} ms)\n"
            f"  fmpy loop, same FMUs, median of {args.fmpy_repeat}: wall {py_wall * 1e3:.1f} ms, "
            f"CPU {py_cpu * 1e3:.1f} ms\n"
            f"  fmpy / spine-cosim: wall {py_wall / rust_wall:.1f}x, CPU {py_cpu / rust_cpu:.1f}x; "
            f"max |e| differs by {gap:.1e} mm"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
