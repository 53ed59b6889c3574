"""Runs a system through ecos's Python API (ecospy) in its own process, so that an abort inside
the importer (fmi4c) cannot take the test process with it:

    python ecos_api.py job.json out.npz

job: {"ssp": path} or {"models": {instance: fmu path}}, "params": {"instance::var": value},
"record": [[instance, var], ...], "steps": n, "step": h. Writes every recorded value after
each step to out.npz before the simulation is freed.
"""
import json
import sys

import numpy as np
from ecospy import EcosSimulation, EcosSimulationStructure
from ecospy.lib import EcosLib


def main(job_path, out_path):
    job = json.loads(open(job_path).read())
    EcosLib.set_log_level("warn")
    if "ssp" in job:
        sim = EcosSimulation(ssp_path=job["ssp"], step_size=job["step"])
    else:
        structure = EcosSimulationStructure()
        for name, path in job["models"].items():
            structure.add_model(name, path)
        sim = EcosSimulation(structure=structure, step_size=job["step"])
    for ident, value in job.get("params", {}).items():
        sim.set_real(ident, float(value))
    if not sim.init():
        raise SystemExit(f"ecos init failed: {EcosLib.get_last_error()}")
    ids = [f"{c}::{v}" for c, v in job["record"]]
    rec = np.empty((job["steps"], len(ids)))
    times = np.empty(job["steps"])
    for k in range(job["steps"]):
        sim.step()
        times[k] = sim.get_time()
        rec[k] = [sim.get_real(i) for i in ids]
    np.savez(out_path, values=rec, time=times)
    sim.terminate()
    sim.free()


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
