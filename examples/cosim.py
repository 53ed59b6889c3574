"""A small, reusable fmpy co-simulation master for the project's four FMUs.

    from cosim import CoSim
    with CoSim(controller="FtcController") as sim:
        sim.set("QuadrotorPlant", com_offset_x=0.03)
        sim.set("FtcController", ka=2.0)
        out = sim.run(stop=30.0, step=1e-3)      # dict of numpy arrays
    out["roll"], out["Mx_cmd"], ...

The FMUs (target/fmu/*.fmu, built by `cargo xtask fmu`) are loaded with fmpy's
FMU2Slave and connected by name: every input takes the output of the same name of
another FMU (an input no FMU provides, such as the plant's collective `thrust`, keeps the
FMU's own value: hover m g). Each communication step k (t_k = k*h, the same time grid as the native
simulator) is Gauss-Seidel: the controller is stepped first (it samples the plant and
reference outputs at t_k), then the plant (it takes the controller's new moments), then the
reference, a source whose outputs at t_k were read before it advances. This is exactly the
native loop of `ftc simulate`, so the trajectories agree to rounding.

`CoSim(..., fmi=3)` runs the same loop over the FMI 3.0 FMUs (target/fmu/fmi3/, fmpy's
FMU3Slave); `event_mode=True` has the master tick the controller's `sample_clock` in the event
mode, and `scheduled=True` drives the controller through Scheduled Execution
(fmi3ActivateModelPartition at every tick). All give the FMI 2.0 loop's numbers.

Recorded channels use the native CSV names: row k holds the plant state and reference at
t_k, the controller outputs computed from them (Mx_cmd.. and diagnostics), and the moments
the plant applied over [t_k, t_k + h] (Mx..).
"""

import ctypes
import os
import shutil
import tempfile
import threading

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2OK
from fmpy.fmi3 import FMU3ScheduledExecution, FMU3Slave, fmi3IntervalQualifier

# fmpy changes the process's working directory while it loads an FMU's library and restores
# it afterwards; with units loaded and freed from several threads, one thread could restore a
# directory that another has just deleted. Loading and deleting hold this lock.
_FMU_DIRS = threading.Lock()

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FMU_DIR = os.path.join(ROOT, "target", "fmu")
FMU3_DIR = os.path.join(FMU_DIR, "fmi3")
CONTROLLERS = ("FtcController", "SmcNdoController", "PidController")

# Recorded name -> (FMU role, variable name, when): "pre" = before the step of t_k, "post" = after.
RECORD = {
    # The truth the native log holds in roll..r; the plant's roll..r outputs are what its
    # sensors report (the truth with the sensors off), recorded as *_measured.
    "roll": ("plant", "roll_true", "pre"), "pitch": ("plant", "pitch_true", "pre"), "yaw": ("plant", "yaw_true", "pre"),
    "p": ("plant", "p_true", "pre"), "q": ("plant", "q_true", "pre"), "r": ("plant", "r_true", "pre"),
    "roll_measured": ("plant", "roll", "pre"), "pitch_measured": ("plant", "pitch", "pre"), "yaw_measured": ("plant", "yaw", "pre"),
    "p_measured": ("plant", "p", "pre"), "q_measured": ("plant", "q", "pre"), "r_measured": ("plant", "r", "pre"),
    "roll_ref": ("reference", "roll_ref", "pre"), "pitch_ref": ("reference", "pitch_ref", "pre"), "yaw_ref": ("reference", "yaw_ref", "pre"),
    "Mx_cmd": ("controller", "Mx", "post"), "My_cmd": ("controller", "My", "post"), "Mz_cmd": ("controller", "Mz", "post"),
    "Mx": ("plant", "Mx_applied", "post"), "My": ("plant", "My_applied", "post"), "Mz": ("plant", "Mz_applied", "post"),
}
FTC_DIAGNOSTICS = ["chi_x", "chi_y", "chi_z", "N_x", "N_y", "N_z", "h_hat", "gamma_hat_x", "gamma_hat_y", "gamma_hat_z", "constraint_measure", "reference_limited_x", "reference_limited_y", "reference_limited_z"]
SMC_DIAGNOSTICS = ["dist_est_x", "dist_est_y", "dist_est_z", "sliding_x", "sliding_y", "sliding_z"]
# The native log holds -integrator in dist_est_* (crates/ftc-core/src/sim.rs).
PID_DIAGNOSTICS = ["rate_setpoint_x", "rate_setpoint_y", "rate_setpoint_z", "integrator_x", "integrator_y", "integrator_z"]


class FmuError(RuntimeError):
    """An FMI call returned a status other than fmi2OK; `messages` holds the FMU's log."""

    def __init__(self, what, status, messages):
        super().__init__(f"{what} returned status {status}; log: {messages[-3:]}")
        self.status = status
        self.messages = messages


def make_callbacks(sink):
    """fmi2CallbackFunctions whose logger appends (instance, status, category, message) to sink."""

    def log(env, name, status, category, message):
        sink.append((name.decode() if name else "", status, category.decode() if category else "", message.decode() if message else ""))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(log)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(lambda n, s: ctypes.cast(ctypes.create_string_buffer(n * s), ctypes.c_void_p).value or 0)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(lambda p: None)
    cb._keep = log  # keep the Python function alive
    return cb


class Unit:
    """One loaded FMU instance: variables by name and preallocated transfer buffers."""

    def __init__(self, name, fmu_dir, instance_name=None, unzip_root=None):
        self._open(name, fmu_dir, unzip_root)
        self.callbacks = make_callbacks(self.messages)
        with _FMU_DIRS:
            self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance_name or name)
        self.fmu.instantiate(callbacks=self.callbacks)
        self.outputs = [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.inputs = [v.name for v in self.md.modelVariables if v.causality == "input"]
        self._out_vr = (ctypes.c_uint * len(self.outputs))(*[self.vars[n].valueReference for n in self.outputs])
        self._out_buf = (ctypes.c_double * len(self.outputs))()
        self.out = np.frombuffer(self._out_buf, dtype=np.float64)
        self.out_index = {n: i for i, n in enumerate(self.outputs)}
        self._in_vr = (ctypes.c_uint * len(self.inputs))(*[self.vars[n].valueReference for n in self.inputs])
        self._in_buf = (ctypes.c_double * len(self.inputs))()
        self.inp = np.frombuffer(self._in_buf, dtype=np.float64)

    def _open(self, name, fmu_dir, unzip_root):
        """Read `<fmu_dir>/<name>.fmu`'s description and unzip it (both FMI versions)."""
        path = os.path.join(fmu_dir, name + ".fmu")
        if not os.path.exists(path):
            raise FileNotFoundError(f"{path} not found; run `cargo xtask fmu`")
        self.name = name
        self.md = read_model_description(path)
        self.unzipdir = extract(path, unzipdir=tempfile.mkdtemp(prefix=name + "-", dir=unzip_root))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.messages = []

    def get_bool(self, name):
        """A Boolean variable's value now (both FMI versions)."""
        return bool(self.fmu.getBoolean([self.vars[name].valueReference])[0])

    def keep_inputs(self, names):
        """Write only these inputs; the others keep the FMU's own value (e.g. the plant's
        collective `thrust`, hover m g until set)."""
        self.inputs = [n for n in self.inputs if n in names]
        self._in_vr = (ctypes.c_uint * len(self.inputs))(*[self.vars[n].valueReference for n in self.inputs])
        self._in_buf = (ctypes.c_double * len(self.inputs))()
        self.inp = np.frombuffer(self._in_buf, dtype=np.float64)

    def check(self, status, what):
        if status != fmi2OK:
            raise FmuError(f"{self.name}.{what}", status, self.messages)

    def set(self, **params):
        """Set parameters (or inputs) by name; Real, Integer/Enumeration and Boolean."""
        for k, value in params.items():
            if k not in self.vars:
                raise KeyError(f"{self.name} has no variable `{k}`")
            v = self.vars[k]
            vr = [v.valueReference]
            if v.type == "Real":
                self.check(self.fmu.fmi2SetReal(self.fmu.component, (ctypes.c_uint * 1)(*vr), 1, (ctypes.c_double * 1)(float(value))), f"setReal({k})")
            elif v.type in ("Integer", "Enumeration"):
                self.check(self.fmu.fmi2SetInteger(self.fmu.component, (ctypes.c_uint * 1)(*vr), 1, (ctypes.c_int * 1)(int(value))), f"setInteger({k})")
            elif v.type == "Boolean":
                self.check(self.fmu.fmi2SetBoolean(self.fmu.component, (ctypes.c_uint * 1)(*vr), 1, (ctypes.c_int * 1)(1 if value else 0)), f"setBoolean({k})")
            else:
                raise TypeError(f"{k}: type {v.type} not supported")

    def read_outputs(self):
        self.check(self.fmu.fmi2GetReal(self.fmu.component, self._out_vr, len(self.outputs), self._out_buf), "getReal(outputs)")

    def write_inputs(self):
        if self.inputs:
            self.check(self.fmu.fmi2SetReal(self.fmu.component, self._in_vr, len(self.inputs), self._in_buf), "setReal(inputs)")

    def do_step(self, t, h):
        self.check(self.fmu.fmi2DoStep(self.fmu.component, t, h, 1), f"doStep(t={t})")

    def free(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()
        with _FMU_DIRS:
            shutil.rmtree(self.unzipdir, ignore_errors=True)


class Unit3(Unit):
    """The same unit through FMI 3.0 Co-Simulation (target/fmu/fmi3/*.fmu, fmpy's FMU3Slave).

    With event_mode=False the controller ticks its sample clock itself inside fmi3DoStep. With
    event_mode=True the master ticks it: before each step it enters the event mode, sets the
    inputs, activates `sample_clock` and updates the discrete states, then returns to the step
    mode; fmi3DoStep only advances time. Both give the FMI 2.0 loop's numbers."""

    def __init__(self, name, fmu_dir, instance_name=None, unzip_root=None, event_mode=False):
        self._open(name, fmu_dir, unzip_root)
        self.clock = [v.valueReference for v in self.md.modelVariables if v.type == "Clock"]
        self.event_mode = event_mode and bool(self.clock)
        with _FMU_DIRS:
            self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.unzipdir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance_name or name)
        self.fmu.instantiate(eventModeUsed=self.event_mode, logMessage=lambda env, status, cat, msg: self.messages.append((status, cat, msg)))
        self._ports()

    def _ports(self):
        """The Float64 inputs and outputs, by name and value reference, and their buffers."""
        self.outputs = [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Float64"]
        self.inputs = [v.name for v in self.md.modelVariables if v.causality == "input" and v.type == "Float64"]
        self.out_index = {n: i for i, n in enumerate(self.outputs)}
        self.out = np.zeros(len(self.outputs))
        self.inp = np.zeros(len(self.inputs))
        self._out_vr = [self.vars[n].valueReference for n in self.outputs]
        self._in_vr = [self.vars[n].valueReference for n in self.inputs]

    def keep_inputs(self, names):
        self.inputs = [n for n in self.inputs if n in names]
        self._in_vr = [self.vars[n].valueReference for n in self.inputs]
        self.inp = np.zeros(len(self.inputs))

    def set(self, **params):
        for k, value in params.items():
            if k not in self.vars:
                raise KeyError(f"{self.name} has no variable `{k}`")
            v = self.vars[k]
            if v.type == "Float64":
                self.fmu.setFloat64([v.valueReference], [float(value)])
            elif v.type == "Int32":
                self.fmu.setInt32([v.valueReference], [int(value)])
            elif v.type == "Enumeration":
                self.fmu.setInt64([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                raise TypeError(f"{k}: type {v.type} not supported")

    def initialize(self, start, stop):
        self.fmu.enterInitializationMode(startTime=start, stopTime=stop)
        self.fmu.exitInitializationMode()
        if self.event_mode:
            self.fmu.enterStepMode()

    def read_outputs(self):
        self.out[:] = self.fmu.getFloat64(self._out_vr)

    def write_inputs(self):
        if self.inputs:
            self.fmu.setFloat64(self._in_vr, list(self.inp))

    def do_step(self, t, h):
        if self.event_mode:
            self.fmu.enterEventMode()
            self.write_inputs()
            self.fmu.setClock(self.clock, [True])
            self.fmu.updateDiscreteStates()
            self.fmu.enterStepMode()
        self.fmu.doStep(t, h)


class UnitSE(Unit3):
    """A controller through FMI 3.0 Scheduled Execution (fmpy's FMU3ScheduledExecution).

    After initialization the master reads the clock's interval (fmi3GetIntervalDecimal: the
    parameter `sample_time`). A communication step [t, t + h) then activates the model
    partition at every clock tick t0 + i*interval inside it, with the inputs the master set
    before: the controller's update runs in fmi3ActivateModelPartition."""

    def __init__(self, name, fmu_dir, instance_name=None, unzip_root=None):
        self._open(name, fmu_dir, unzip_root)
        if self.md.scheduledExecution is None:
            raise ValueError(f"{name} has no Scheduled Execution interface")
        self.clock = [v.valueReference for v in self.md.modelVariables if v.type == "Clock"]
        self.event_mode = False
        with _FMU_DIRS:
            self.fmu = FMU3ScheduledExecution(guid=self.md.guid, unzipDirectory=self.unzipdir, modelIdentifier=self.md.scheduledExecution.modelIdentifier, instanceName=instance_name or name)
        self.fmu.instantiate(logMessage=lambda env, status, cat, msg: self.messages.append((status, cat, msg)))
        self._ports()
        self.ticks = 0

    def interval(self):
        """The clock interval the FMU reports (fmi3GetIntervalDecimal) and its qualifier."""
        vr = (ctypes.c_uint32 * 1)(*self.clock)
        out = (ctypes.c_double * 1)()
        q = (fmi3IntervalQualifier * 1)()
        self.fmu.getIntervalDecimal(vr, out, q)
        return out[0], q[0]

    def initialize(self, start, stop):
        self.fmu.enterInitializationMode(startTime=start, stopTime=stop)
        self.period, _ = self.interval()
        self.fmu.exitInitializationMode()
        self.start = start
        self.ticks = 0

    def do_step(self, t, h):
        # Every tick in [t, t + h): counted from the start, so no interval is accumulated.
        while self.start + self.ticks * self.period < t + h - 1e-12 * max(1.0, abs(t)):
            self.fmu.activateModelPartition(self.clock[0], self.start + self.ticks * self.period)
            self.ticks += 1


class CoSim:
    """Reference -> controller -> plant, connected by name (see the module docstring).
    fmi=3 loads the FMI 3.0 FMUs (Unit3); event_mode=True lets the master tick the
    controller's clock; scheduled=True runs the controller through Scheduled Execution
    (UnitSE)."""

    def __init__(self, controller="FtcController", fmu_dir=None, fmi=2, event_mode=False, scheduled=False):
        if controller not in CONTROLLERS:
            raise ValueError(f"controller must be one of {CONTROLLERS}")
        if fmi not in (2, 3):
            raise ValueError(f"fmi must be 2 or 3, not {fmi!r}")
        self.controller_name = controller
        self.fmi = fmi
        if fmi == 3:
            fmu_dir = fmu_dir or FMU3_DIR
            ctrl_unit = UnitSE(controller, fmu_dir) if scheduled else Unit3(controller, fmu_dir, event_mode=event_mode)
            self.units = {
                "controller": ctrl_unit,
                "plant": Unit3("QuadrotorPlant", fmu_dir),
                "reference": Unit3("AttitudeReference", fmu_dir),
            }
        else:
            if event_mode or scheduled:
                raise ValueError("event_mode and scheduled need fmi=3")
            fmu_dir = fmu_dir or FMU_DIR
            self.units = {
                "controller": Unit(controller, fmu_dir),
                "plant": Unit("QuadrotorPlant", fmu_dir),
                "reference": Unit("AttitudeReference", fmu_dir),
            }
        self.by_name = {u.name: u for u in self.units.values()}
        # Connections by name: for each input, the unit whose output has the same name; an
        # input that no unit provides (the plant's `thrust`) keeps the FMU's own value.
        self.links = {}
        for u in self.units.values():
            u.keep_inputs([n for n in u.inputs if any(o is not u and n in o.out_index for o in self.units.values())])
        for role, u in self.units.items():
            src = []
            for i, n in enumerate(u.inputs):
                owners = [o for o in self.units.values() if o is not u and n in o.out_index]
                if len(owners) != 1:
                    raise ValueError(f"input {u.name}.{n} has {len(owners)} sources")
                src.append((i, owners[0], owners[0].out_index[n]))
            self.links[role] = src
        self.initialized = False

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        for u in self.units.values():
            u.free()

    def set(self, fmu_name, **params):
        """Set parameters of one FMU by name, before `run` (e.g. set("QuadrotorPlant", com_offset_x=0.03))."""
        if self.initialized:
            raise RuntimeError("parameters are fixed once the run has started")
        self.by_name[fmu_name].set(**params)

    def initialize(self, start=0.0, stop=30.0):
        for u in self.units.values():
            if self.fmi == 3:
                u.initialize(start, stop)
                continue
            u.check(u.fmu.fmi2SetupExperiment(u.fmu.component, 0, 0.0, start, 1, stop), "setupExperiment")
            u.check(u.fmu.fmi2EnterInitializationMode(u.fmu.component), "enterInitializationMode")
            u.check(u.fmu.fmi2ExitInitializationMode(u.fmu.component), "exitInitializationMode")
        self.initialized = True
        for u in self.units.values():
            u.read_outputs()

    def _feed(self, role):
        u = self.units[role]
        for i, src, j in self.links[role]:
            u.inp[i] = src.out[j]
        u.write_inputs()

    def step(self, t, h):
        """One Gauss-Seidel communication step from t (controller, plant, reference)."""
        for role in ("controller", "plant", "reference"):
            self._feed(role)
            self.units[role].do_step(t, h)
            self.units[role].read_outputs()

    def run(self, stop=30.0, step=1e-3, start=0.0, booleans=False):
        """Initialize (if needed) and run to `stop`; returns a dict of numpy arrays. With
        booleans=True the controller's Boolean diagnostics (reference_limited_*) are recorded too,
        as 0/1 (a getBoolean per flag and step)."""
        if not self.initialized:
            self.initialize(start, stop)
        n = int(round((stop - start) / step))
        diag = {"FtcController": FTC_DIAGNOSTICS, "PidController": PID_DIAGNOSTICS}.get(self.controller_name, SMC_DIAGNOSTICS)
        rec = dict(RECORD)
        ctrl = self.units["controller"]
        flags = [d for d in diag if booleans and d not in ctrl.out_index and d in ctrl.vars]
        for d in diag:
            if d in ctrl.out_index:
                rec[d] = ("controller", d, "post")
        pre = [(k, self.units[r], self.units[r].out_index[v]) for k, (r, v, w) in rec.items() if w == "pre"]
        post = [(k, self.units[r], self.units[r].out_index[v]) for k, (r, v, w) in rec.items() if w == "post"]
        data = {k: np.empty(n) for k in [*rec, *flags]}
        data["time"] = np.empty(n)
        for k in range(n):
            t = start + k * step
            data["time"][k] = t
            for name, u, j in pre:
                data[name][k] = u.out[j]
            self.step(t, step)
            for name, u, j in post:
                data[name][k] = u.out[j]
            for name in flags:
                data[name][k] = float(ctrl.get_bool(name))
        return data


def run_case(controller="FtcController", plant=None, ctrl=None, reference=None, stop=30.0, step=1e-3, fmu_dir=None, fmi=2, event_mode=False, scheduled=False):
    """Convenience: one run with parameter dicts for the plant, controller and reference."""
    with CoSim(controller, fmu_dir, fmi=fmi, event_mode=event_mode, scheduled=scheduled) as sim:
        if plant:
            sim.set("QuadrotorPlant", **plant)
        if ctrl:
            sim.set(controller, **ctrl)
        if reference:
            sim.set("AttitudeReference", **reference)
        return sim.run(stop=stop, step=step)
