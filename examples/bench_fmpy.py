"""Benchmark (not a test): wall time of the 30 s paper-case1 closed loop co-simulated by
the fmpy master of examples/cosim.py (3 FMUs, 30 000 Gauss-Seidel steps), and the sizes of
target/fmu/*.fmu.  Run: .venv/bin/python examples/bench_fmpy.py"""

import os
import statistics
import time

from cosim import FMU_DIR, run_case

walls = []
for _ in range(3):
    t0 = time.perf_counter()
    run_case("FtcController", stop=30.0, step=1e-3)
    walls.append(time.perf_counter() - t0)
print(f"fmpy 30 s closed loop (FtcController + QuadrotorPlant + AttitudeReference, h = 1 ms): median {statistics.median(walls):.2f} s of {['%.2f' % w for w in walls]}")
for f in sorted(os.listdir(FMU_DIR)):
    if f.endswith(".fmu"):
        print(f"  {f:24} {os.path.getsize(os.path.join(FMU_DIR, f)) / 1024:7.1f} KiB")
