"""A third-party FMI 3.0 controller for the swap tests: one PID loop per lumbar level, written in
Python and exported with pythonfmu3 (an exporter that is not ours), on the controllers' ports so
that it plugs into SpinePlant unchanged.

Ports (the swap contract of the architecture page): inputs `node.Li.z` (mm) and `node.Li.z_dot`
(mm/s); outputs `muscle.Li_side.activation` (1); parameters `target.Li.z` (mm, the paper's Table 2
posture) and the gains `pid.kp` (1/mm), `pid.ki` (1/(mm·s)), `pid.kd` (s/mm), one set for all
levels.

Per level: e = target − z, u = kp·e + ki·∫e dt + kd·(−ż). The right muscle pulls the node toward +Z:
α_right = clamp(u, 0, 1), α_left = clamp(−u, 0, 1), so a pair never co-activates. The activations
are computed when read, from the current inputs and integrals (direct feedthrough); `do_step`
advances ∫e with the inputs the step starts from, and freezes it while a muscle is saturated and
e would drive u further out (conditional anti-windup).

Gains, and why they are not our PidController's (kp 0.5 /mm at L1 and 0.1 at L2-L5, ki 2 /(mm·s),
kd 0.001 s/mm): a Python call per variable and per step makes every simulated second cost tens of
thousands of interpreter round trips, so the swap tests run 2 s instead of 20 s, and the integral
gain is raised to settle within them. Measured with the same law (our PidController with these
gains set; case 1, Jacobi, 0.1 ms): after 2 s, ki = 2 leaves |e| = 5.0e-3 mm, ki = 5 2.6e-4 mm,
ki = 10 2.2e-3 mm (it overshoots), ki = 20 0.39 mm (the posture is lost). kp is one value for all
levels, ours at L2-L5: L1 would take 0.5 (6.7e-5 mm), but three gains keep the interface small.
kd is ours.

FMI 3.0 wants exactly one independent variable (fmpy validate reports its absence) and pythonfmu3
does not add one: the class declares `time`.

The FMU's embedded interpreter sees the standard library and the copy of pythonfmu3 inside the
archive only, so this file imports nothing else.
"""

from pythonfmu3 import Fmi3Causality, Fmi3Slave, Fmi3Variability, Float64, Unit

NODES = ["L1", "L2", "L3", "L4", "L5"]
TARGET_MM = [10.0, 6.2, 3.0, 1.7, 0.4]  # the paper's Table 2 Z coordinates
GAINS = {"pid.kp": (0.1, "1/mm"), "pid.ki": (5.0, "1/(mm.s)"), "pid.kd": (0.001, "s/mm")}
UNITS = [
    Unit("mm", m=1, factor=1e-3),
    Unit("mm/s", m=1, s=-1, factor=1e-3),
    Unit("1/mm", m=-1, factor=1e3),
    Unit("1/(mm.s)", m=-1, s=-1, factor=1e3),
    Unit("s/mm", m=-1, s=1, factor=1e3),
]


class PyPid3(Fmi3Slave):
    """The controller; every variable lives in `values` by its FMI name."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.author = "spine-cosim tests"
        self.description = "PID per level on node Z, written in Python (pythonfmu3)"
        self.values = {}
        self.integral_mm_s = [0.0] * len(NODES)
        self.register_units(UNITS)
        self.register_variable(
            Float64("time", causality=Fmi3Causality.independent, variability=Fmi3Variability.continuous,
                    getter=lambda: self.values.get("time", 0.0), setter=None)
        )
        for i, node in enumerate(NODES):
            self._settable(f"target.{node}.z", TARGET_MM[i], "mm", Fmi3Causality.parameter, Fmi3Variability.tunable)
        for name, (value, unit) in GAINS.items():
            self._settable(name, value, unit, Fmi3Causality.parameter, Fmi3Variability.tunable)
        for i, node in enumerate(NODES):
            self._settable(f"node.{node}.z", TARGET_MM[i], "mm", Fmi3Causality.input, Fmi3Variability.continuous)
        for node in NODES:
            self._settable(f"node.{node}.z_dot", 0.0, "mm/s", Fmi3Causality.input, Fmi3Variability.continuous)
        for level, node in enumerate(NODES):
            for side, sign in (("left", -1.0), ("right", 1.0)):
                self.register_variable(
                    Float64(f"muscle.{node}_{side}.activation", causality=Fmi3Causality.output,
                            variability=Fmi3Variability.continuous,
                            getter=lambda level=level, sign=sign: self._activation(level, sign), setter=None)
                )

    def _settable(self, name, start, unit, causality, variability):
        self.values[name] = start
        self.register_variable(
            Float64(name, start=start, unit=unit, causality=causality, variability=variability,
                    getter=lambda: self.values[name],
                    setter=lambda value: self.values.__setitem__(name, value))
        )

    def _error_mm(self, level):
        node = NODES[level]
        return self.values[f"target.{node}.z"] - self.values[f"node.{node}.z"]

    def _command(self, level):
        """u of a level (1), from the current inputs and integral."""
        v = self.values
        e_dot = -v[f"node.{NODES[level]}.z_dot"]
        return v["pid.kp"] * self._error_mm(level) + v["pid.ki"] * self.integral_mm_s[level] + v["pid.kd"] * e_dot

    def _activation(self, level, sign):
        # `+ 0.0` turns a clamped −0.0 into +0.0.
        return min(max(sign * self._command(level), 0.0), 1.0) + 0.0

    def do_step(self, current_time, step_size):
        for level in range(len(NODES)):
            u = self._command(level)
            e = self._error_mm(level)
            winding_up = abs(u) >= 1.0 and (self.values["pid.ki"] * e) * u > 0.0
            if not winding_up:
                self.integral_mm_s[level] += e * step_size
        self.values["time"] = current_time + step_size
        return True
