"""Peak |e| and peak muscle force of a controller's transient against the pre-activation: every
muscle starts at lambda times its static-inverse activation (the controller's parameters
`controller.<muscle>.initial_activation`), lambda = 0 (the paper) .. 1. Cases 1-5, the FMUs'
default physical parameters and exchange step, 20 s.

Run from the repository root after `cargo xtask dist` and a release build (`cargo xtask envelope`
does all of it):

    python3 results/envelope/preactivation.py --controller PidController

writes results/envelope/preactivation-<controller>.json: every run with its verdict, figures and
the one command that repeats it, and where the runs were made (commit, FMU hashes, wall time)."""

import argparse
import datetime
import hashlib
import json
import os
import re
import subprocess
import time

LAMBDAS = [0.0, 0.25, 0.5, 0.75, 1.0]
CONTROLLERS = ["NeuroFuzzyController", "PidController"]
OUT = "results/envelope"


def git(*args):
    return subprocess.run(["git", *args], check=True, capture_output=True, text=True).stdout.strip()


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def judge(binary, cmd):
    """One run: (passed, detail, peak |e| mm or None, peak force N or None)."""
    out = subprocess.run([binary, *cmd], capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"preactivation.py: `spine-cosim {' '.join(cmd)}` failed: {out.stderr.strip()}")
    m = re.match(r"case \d \S+: \S+: (pass|FAIL) (.*)", out.stdout.strip())
    if not m:
        raise SystemExit(f"preactivation.py: unexpected verdict line: {out.stdout.strip()!r}")
    figures = re.search(r"peak \|e\| ([\d.e+-]+) mm, peak force ([\d.]+) N", m[2])
    peak_e, peak_f = (float(figures[1]), float(figures[2])) if figures else (None, None)
    return m[1] == "pass", m[2], peak_e, peak_f


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--controller", choices=CONTROLLERS, default="NeuroFuzzyController")
    p.add_argument("--order", choices=["jacobi", "gauss-seidel"], default="jacobi")
    p.add_argument("--binary", default=os.environ.get("SPINE_COSIM", "./target/release/spine-cosim"))
    p.add_argument("--commit", help="the commit the binary and FMUs were built from (default: HEAD)")
    p.add_argument("--note", help="anything else about how the runs were made")
    a = p.parse_args()
    started = time.monotonic()
    fmus = ["SpinePlant.fmu", f"{a.controller}.fmu"]
    runs = []
    for case in range(1, 6):
        statics = json.loads(subprocess.run([a.binary, "statics", "--case", str(case), "--json"],
                                            check=True, capture_output=True, text=True).stdout)
        for lam in LAMBDAS:
            cmd = ["envelope", "--controller", f"dist/{a.controller}.fmu", "--case", str(case),
                   "--algorithm", a.order, "--vary", "step", "--from", "1e-5", "--to", "1e-3",
                   "--at", "1e-4", "--stop", "20"]
            for m in statics["muscles"]:
                cmd += ["--set", f"controller.controller.{m['name']}.initial_activation={lam * m['activation']!r}"]
            passed, detail, peak_e, peak_f = judge(a.binary, cmd)
            runs.append({"case": case, "lambda": lam, "passed": passed, "detail": detail,
                         "peak_error_mm": peak_e, "peak_force_n": peak_f,
                         "command": "spine-cosim " + " ".join(cmd)})
            print(f"case {case} lambda {lam}: {'pass' if passed else 'FAIL'} {detail}", flush=True)
    doc = {
        "controller": a.controller,
        "order": a.order,
        "provenance": {
            "commit": a.commit or git("rev-parse", "HEAD"),
            # The campaign's own outputs do not count: they are what is being written.
            "tree_clean": None if a.commit else git("status", "--porcelain", "--", ".", f":!{OUT}") == "",
            "fmus": {f: sha256(f"dist/{f}") for f in fmus},
            "wall_s": round(time.monotonic() - started, 1),
            "finished": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "note": a.note,
        },
        "runs": runs,
    }
    path = f"{OUT}/preactivation-{a.controller}.json"
    with open(path + ".part", "w") as f:
        f.write(json.dumps(doc, indent=2) + "\n")
    os.replace(path + ".part", path)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
