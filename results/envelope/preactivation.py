"""Peak |e| and peak muscle force of the neuro-fuzzy loop's transient against the pre-activation:
every muscle starts at lambda times its static-inverse activation, lambda = 0 (the paper) .. 1.
Cases 1-5, Jacobi, the FMUs' default physical parameters and exchange step, 20 s.
Run from the repository root after `cargo xtask dist` and a release build; writes
results/envelope/preactivation.txt, one line per run with the command that made it."""

import json
import subprocess

B = "./target/release/spine-cosim"
LAMBDAS = [0.0, 0.25, 0.5, 0.75, 1.0]
lines = []
for case in range(1, 6):
    statics = json.loads(subprocess.run([B, "statics", "--case", str(case), "--json"],
                                        check=True, capture_output=True, text=True).stdout)
    for lam in LAMBDAS:
        sets = []
        for m in statics["muscles"]:
            sets += ["--set", f"controller.controller.{m['name']}.initial_activation={lam * m['activation']!r}"]
        cmd = [B, "envelope", "--case", str(case), "--algorithm", "jacobi", "--vary", "step",
               "--from", "1e-5", "--to", "1e-3", "--at", "1e-4", "--stop", "20"] + sets
        out = subprocess.run(cmd, capture_output=True, text=True)
        text = (out.stdout + out.stderr).strip()
        lines.append(f"case {case} lambda {lam}: {text}\n    command: {' '.join(cmd)}")
        print(lines[-1], flush=True)
with open("results/envelope/preactivation.txt", "w") as f:
    f.write("\n".join(lines) + "\n")
