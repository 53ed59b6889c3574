"""PythonFMU peer: the NumPy FTC controller (numpy_ftc.FtcNumpy) packaged as an FMI 2.0
co-simulation FMU with `pythonfmu` (PyPI), the way a Python user would ship the controller
without our crate. Same variable names as our FtcController.fmu, so it connects by name to
QuadrotorPlant.fmu and AttitudeReference.fmu.

Build (benches/peer_comparison.py does this):
    .venv/bin/python -m pythonfmu build -f benches/peers/ftc_pythonfmu.py \
        benches/peers/numpy_ftc.py -d target/peers

Timing: like FtcController.fmu, the inputs sampled at the start of doStep(t, h) give the
moments output after it (one update of dt = h).
"""

import numpy as np
from pythonfmu import Fmi2Causality, Fmi2Slave, Real

from numpy_ftc import FtcNumpy

INPUTS = ("roll", "pitch", "yaw", "p", "q", "r", "roll_ref", "pitch_ref", "yaw_ref")
OUTPUTS = ("Mx", "My", "Mz")


class FtcPythonController(Fmi2Slave):
    author = "quad-ftc benchmark peer"
    description = "NumPy adaptive FTC controller (Yang et al., Drones 2023) packaged with pythonfmu"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        for name in INPUTS:
            setattr(self, name, 0.0)
            self.register_variable(Real(name, causality=Fmi2Causality.input))
        for name in OUTPUTS:
            setattr(self, name, 0.0)
            self.register_variable(Real(name, causality=Fmi2Causality.output))
        self.ctl = FtcNumpy()
        self._zero = np.zeros(3)

    def do_step(self, current_time, step_size):
        tau = self.ctl.update(
            np.array([self.roll, self.pitch, self.yaw]),
            np.array([self.p, self.q, self.r]),
            np.array([self.roll_ref, self.pitch_ref, self.yaw_ref]),
            self._zero,
            step_size,
        )
        self.Mx, self.My, self.Mz = float(tau[0]), float(tau[1]), float(tau[2])
        return True
