"""A third-party controller FMU for the swap test, exported with pythonfmu (not our exporter).

Per level Li: e = target - z (mm), u = kp e + ki ∫e dt + kd (-z_dot); the right muscle gets
clamp(u, 0, 1), the left clamp(-u, 0, 1). Inputs node.Li.z (mm) and node.Li.z_dot (mm/s),
outputs muscle.Li_side.activation (1): the swap contract of the architecture page. The integral
is not advanced while the command is saturated in the direction of the error (anti-windup).
"""
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real

NODES = ["L1", "L2", "L3", "L4", "L5"]
TARGET_MM = [10.0, 6.2, 3.0, 1.7, 0.4]  # the paper's Table 2 Z coordinates


class PyPid(Fmi2Slave):
    author = "spine-cosim tests"
    description = "PID per level on node Z, written in Python (pythonfmu)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.values = {}
        self.integral = [0.0] * 5
        for i, node in enumerate(NODES):
            self._real(f"node.{node}.z", TARGET_MM[i], Fmi2Causality.input, None)
            self._real(f"node.{node}.z_dot", 0.0, Fmi2Causality.input, None)
            for side in ("left", "right"):
                self._real(f"muscle.{node}_{side}.activation", 0.0, Fmi2Causality.output, None)
        self._real("pid.kp", 0.5, Fmi2Causality.parameter, Fmi2Variability.tunable)
        self._real("pid.ki", 2.0, Fmi2Causality.parameter, Fmi2Variability.tunable)
        self._real("pid.kd", 0.002, Fmi2Causality.parameter, Fmi2Variability.tunable)

    def _real(self, name, start, causality, variability):
        self.values[name] = start
        getter = lambda: self.values[name]
        setter = None if causality == Fmi2Causality.output else (lambda v: self.values.__setitem__(name, v))
        self.register_variable(Real(name, causality=causality, variability=variability,
                                    getter=getter, setter=setter))

    def do_step(self, current_time, step_size):
        kp, ki, kd = self.values["pid.kp"], self.values["pid.ki"], self.values["pid.kd"]
        for i, node in enumerate(NODES):
            e = TARGET_MM[i] - self.values[f"node.{node}.z"]
            u = kp * e + ki * self.integral[i] - kd * self.values[f"node.{node}.z_dot"]
            if not (abs(u) >= 1.0 and ki * e * u > 0.0):
                self.integral[i] += e * step_size
            self.values[f"muscle.{node}_right.activation"] = min(max(u, 0.0), 1.0)
            self.values[f"muscle.{node}_left.activation"] = min(max(-u, 0.0), 1.0)
        return True
