"""Quick start: co-simulate the paper's Case 1 with the FMUs in fmpy and plot it.

    cargo xtask fmu                       # builds target/fmu/*.fmu
    .venv/bin/python examples/fmpy_quickstart.py

Copy this file next to the four .fmu files (and examples/cosim.py) to use it elsewhere.
"""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from cosim import CoSim  # noqa: E402  (examples/cosim.py: load, connect by name, Gauss-Seidel)

OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "out")

with CoSim(controller="FtcController") as sim:  # or "SmcNdoController"
    sim.set("QuadrotorPlant", com_offset_x=0.03)  # CoM offset Δx = +3 cm from t = 10 s
    sim.set("FtcController", ka=1.23, kn=0.8, ell_gamma=0.15)  # gains by name (the paper's)
    run = sim.run(stop=30.0, step=1e-3)  # dict of numpy arrays, native CSV names

os.makedirs(OUT, exist_ok=True)
fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
for a in ("roll", "pitch", "yaw"):
    ax[0].plot(run["time"], run[a], label=a)
    ax[0].plot(run["time"], run[a + "_ref"], "--", lw=0.8)
for m in ("Mx_cmd", "My_cmd", "Mz_cmd"):
    ax[1].plot(run["time"], run[m], label=m)
ax[0].set_ylabel("attitude [rad]")
ax[1].set_ylabel("moment [N.m]")
ax[1].set_xlabel("time [s]")
for x in ax:
    x.legend(loc="upper right")
fig.tight_layout()
path = os.path.join(OUT, "fmpy_quickstart.png")
fig.savefig(path, dpi=120)
print(f"wrote {path}")
