"""NumPy peer: the same adaptive FTC controller (Yang et al., Drones 2023, eqs. 17-43) and
quadrotor attitude plant (eqs. 1-9, RK4) that ftc-core implements, written the way a
competent Python user would write them without our crate: NumPy arrays for every vector
and matrix, constants precomputed once, no per-step allocation of big arrays, the
paper's equations one NumPy expression each.

It is a benchmark peer, not a second implementation to maintain: `check_against()`
(run by benches/peer_comparison.py) compares its trajectory with the core's CSV
(`ftc simulate paper-case1-dx-m4cm`) so that both do the same work.

The defaults are ftc-core's defaults for the preset `paper-case1-dx-m4cm`
(FtcParams::default(), PlantParams::default() with dx = -4 cm at 10 s, the paper's
reference, h = 1 ms, 30 s).
"""

from __future__ import annotations

import math

import numpy as np

RBF_CENTRES = np.array([-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5])
COS_PITCH_GUARD = 1e-3


def ftc_defaults() -> dict:
    return dict(
        k1=np.full(3, 1.23), ka=1.23, kn=0.8, eta=0.5, h_leakage=0.01, k_vartheta=0.05,
        ell_gamma=0.15, c_kappa=np.full(3, 0.23), kb=np.full(3, 0.25), discount=0.97,
        interval=0.1, critic_rate=0.75, critic_leakage=0.01, eta_kappa=0.75,
        kappa_leakage=1.0, actor_rate=0.82, actor_leakage=1.23,
        critic_centres=RBF_CENTRES.copy(), critic_widths=np.full(7, 10.0),
        actor_centres=RBF_CENTRES.copy(), actor_widths=np.full(7, 10.0),
        filter_time_constant=0.02, chi_max=2.5 * math.pi, chi_initial=np.zeros(3),
        h_initial=0.0, constraint_enabled=True, sample_time=0.001,
    )


def plant_defaults() -> dict:
    return dict(
        inertia=np.diag([0.0820, 0.0845, 0.1377]), mass=4.34,
        com_offset=np.array([-0.04, 0.0, 0.0]), com_offset_time=10.0,
        effectiveness=np.array([0.8, 0.83, 0.8]), fault_time=5.0,
        stuck_moment=np.zeros(3), stuck_time=0.0, moment_limit=np.full(3, 10.0),
        dist_amplitude=np.array([2.5, 5.5, 5.5]), dist_frequency=np.array([3.0, 4.0, 4.0]),
        dist_phase=np.array([0.2, -0.2, 0.2]), dist_scale=1.0,
        initial_attitude=np.array([0.017, 0.026, 0.017]), initial_rates=np.zeros(3),
        substeps=1,
    )


def skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def euler_rate_matrix(g):
    """R(gamma) of eq. (2) with the theta = +-90 deg guard."""
    sf, cf = np.sin(g[0]), np.cos(g[0])
    st, ct = np.sin(g[1]), np.cos(g[1])
    if abs(ct) < COS_PITCH_GUARD:
        ct = -COS_PITCH_GUARD if ct < 0 else COS_PITCH_GUARD
    tt, sec = st / ct, 1.0 / ct
    return np.array([[1.0, sf * tt, cf * tt], [0.0, cf, -sf], [0.0, sf * sec, cf * sec]])


def euler_rate_matrix_inverse(g):
    sf, cf = np.sin(g[0]), np.cos(g[0])
    st, ct = np.sin(g[1]), np.cos(g[1])
    return np.array([[1.0, 0.0, -st], [0.0, cf, sf * ct], [0.0, -sf, cf * ct]])


def inertia_operator(x):
    """L(x) with J x = L(x) theta, theta = [J11, J12, J13, J22, J23, J33]."""
    return np.array([[x[0], x[1], x[2], 0.0, 0.0, 0.0],
                     [0.0, x[0], 0.0, x[1], x[2], 0.0],
                     [0.0, 0.0, x[0], 0.0, x[1], x[2]]])


def nussbaum(chi):
    c2 = chi * chi
    return np.exp(0.5 * c2) * (c2 + 2.0) * np.sin(chi)


class FtcNumpy:
    """The controller of Section 4 with the same conventions as ftc_core::Ftc."""

    def __init__(self, params: dict | None = None):
        p = ftc_defaults() if params is None else params
        self.p = p
        self.delay = max(1, int(round(p["interval"] / p["sample_time"])))
        n = self.delay
        self.cost_weights = p["discount"] ** (1.0 - np.arange(n) / n)
        self.cost_shift = p["discount"] ** (-1.0 / n)
        self.critic_c = p["critic_centres"]
        self.critic_iw = 1.0 / p["critic_widths"] ** 2
        self.actor_c = p["actor_centres"]
        self.actor_iw = 1.0 / p["actor_widths"] ** 2
        self.filter_alpha_dt = None
        self.reset()

    def reset(self):
        p = self.p
        self.Wc = np.zeros((7, 3))
        self.Wa = np.zeros((7, 3))
        self.kappa = np.zeros(3)
        self.chi = np.array(p["chi_initial"], dtype=float)
        self.h_hat = p["h_initial"]
        self.filt = np.zeros(3)
        self.cost = np.zeros(3)
        self.hist_f = np.zeros((self.delay, 7))
        self.hist_r = np.zeros((self.delay, 3))
        self.head = 0
        self.samples = 0

    @staticmethod
    def features(x, centres, inv_w2):
        """Gaussian RBF layer, node j centred at c_j [1,1,1]: exp(-||x - c_j||^2 / b_j^2)."""
        d = (x[:, None] - centres[None, :]) ** 2
        return np.exp(-d.sum(axis=0) * inv_w2)

    def update(self, gamma, omega, gamma_c, gamma_c_dot, dt):
        p = self.p
        z1 = gamma / p["kb"]
        z2 = gamma - gamma_c
        rm = euler_rate_matrix(gamma)
        rm_inv = euler_rate_matrix_inverse(gamma)
        reward = (z1 * z1 > p["c_kappa"]).astype(float)
        gamma_hat = np.zeros(3)
        penalty = np.zeros(3)
        new_Wc, new_kappa, new_cost = self.Wc, self.kappa, self.cost
        if p["constraint_enabled"]:
            h_now = self.features(z1, self.critic_c, self.critic_iw)
            if self.samples < self.delay:
                h_old, r_old = h_now, np.zeros(3)
            else:
                h_old, r_old = self.hist_f[self.head], self.hist_r[self.head]
            hs = p["sample_time"]
            new_cost = hs * self.cost_weights[0] * reward + self.cost_shift * (
                self.cost - hs * self.cost_weights[self.delay - 1] * r_old)
            new_cost = np.maximum(new_cost, 0.0)
            dh = h_now * p["discount"] - h_old
            gamma_hat = self.Wc.T @ h_now
            td = self.kappa + self.Wc.T @ dh
            dw = -np.outer(dh, td) * p["critic_rate"] - self.Wc * (p["critic_leakage"] * p["critic_rate"])
            new_Wc = self.Wc + dw * dt
            coupling = p["ell_gamma"] * (z2 @ gamma_hat)
            dk = (new_cost - self.kappa) * (p["eta_kappa"] * p["kappa_leakage"]) - p["eta_kappa"] * coupling
            new_kappa = self.kappa + dk * dt
            penalty = gamma_hat * (p["ell_gamma"] * self.kappa.sum())
            self.hist_f[self.head] = h_now
            self.hist_r[self.head] = reward

        omega_c = rm_inv @ (-(p["k1"] * z2) + gamma_c_dot - penalty)
        if self.samples == 0:
            self.filt = omega_c
        tf = p["filter_time_constant"]
        omega_c_dot = (omega_c - self.filt) / tf
        new_filt = self.filt + (omega_c - self.filt) * (1.0 - np.exp(-dt / tf))

        z3 = omega - omega_c
        S = -(skew(omega) @ inertia_operator(omega)) - inertia_operator(omega_c_dot)
        psi = np.linalg.norm(S)
        vartheta = p["k_vartheta"] / (1.0 + np.abs(S).sum(axis=1).max())
        robust = np.tanh(z3 / vartheta)
        phi = self.features(z3, self.actor_c, self.actor_iw)
        f_hat = self.Wa.T @ phi
        omega_a = -z3 * p["ka"] - robust * (psi * self.h_hat) - rm.T @ z2 - f_hat
        tau = nussbaum(self.chi) * omega_a

        chi_dot = -(z3 * omega_a) * p["kn"]
        new_chi = np.clip(self.chi + chi_dot * dt, -p["chi_max"], p["chi_max"])
        new_h = self.h_hat + (p["eta"] * psi * (z3 @ robust) - p["eta"] * p["h_leakage"] * self.h_hat) * dt
        ea = z3 + gamma_hat
        new_Wa = self.Wa + (np.outer(phi, ea) * p["actor_rate"] - self.Wa * (p["actor_leakage"] * p["actor_rate"])) * dt

        # Commit only finite values.
        if np.isfinite(new_chi).all():
            self.chi = new_chi
        if math.isfinite(new_h):
            self.h_hat = max(new_h, 0.0)
        if np.isfinite(new_Wa).all():
            self.Wa = new_Wa
        if np.isfinite(new_Wc).all():
            self.Wc = new_Wc
        if np.isfinite(new_kappa).all():
            self.kappa = new_kappa
        if np.isfinite(new_cost).all():
            self.cost = new_cost
        if np.isfinite(new_filt).all():
            self.filt = new_filt
        if p["constraint_enabled"]:
            self.head = (self.head + 1) % self.delay
            self.samples += 1
            if self.samples % self.delay == 0:
                # Exact re-summation of c(t) from the reward history (removes round-off).
                n = self.delay
                idx = (self.head - 1 - np.arange(n)) % n
                self.cost = (p["sample_time"] * self.cost_weights[:, None] * self.hist_r[idx]).sum(axis=0)
        else:
            self.samples += 1
        return tau


class PlantNumpy:
    """Eqs. (1)-(9): J omega' = -omega x J omega + Lambda + v + d, gamma' = R(gamma) omega, RK4."""

    def __init__(self, params: dict | None = None):
        p = plant_defaults() if params is None else params
        self.p = p
        j0 = p["inertia"]
        rho = p["com_offset"]
        dj = p["mass"] * ((rho @ rho) * np.eye(3) - np.outer(rho, rho))
        self.J = (j0, j0 + dj)
        self.Jinv = (np.linalg.inv(j0), np.linalg.inv(j0 + dj))
        self.reset()

    def reset(self):
        self.t = 0.0
        self.gamma = np.array(self.p["initial_attitude"], dtype=float)
        self.omega = np.array(self.p["initial_rates"], dtype=float)

    def disturbance(self, t):
        p = self.p
        return p["dist_scale"] * p["dist_amplitude"] * np.sin(p["dist_frequency"] * t + p["dist_phase"])

    def step(self, dt, tau):
        p = self.p
        t0, t1 = self.t, self.t + dt
        eps = 1e-12 * max(dt, 1.0)
        cuts = sorted(s for s in (p["com_offset_time"], p["fault_time"], p["stuck_time"])
                      if t0 < s < t1 and s - t0 > eps and t1 - s > eps)
        a = t0
        for b in cuts + [t1]:
            if b > a:
                self._integrate(a, b, tau)
                a = b
        self.t = t1

    def _integrate(self, a, b, tau):
        p = self.p
        tm = 0.5 * (a + b)
        offset_on = tm >= p["com_offset_time"]
        eff = p["effectiveness"] if tm >= p["fault_time"] else 1.0
        stuck = p["stuck_moment"] if tm >= p["stuck_time"] else 0.0
        lim = p["moment_limit"]
        v = eff * np.clip(tau, -lim, lim) + stuck
        rho = p["com_offset"] if offset_on else np.zeros(3)
        lam = skew(v) @ rho  # eq. (7) as printed
        J, Jinv = (self.J[1], self.Jinv[1]) if offset_on else (self.J[0], self.Jinv[0])
        forcing = lam + v

        def deriv(t, g, w):
            wd = Jinv @ (-(skew(w) @ (J @ w)) + forcing + self.disturbance(t))
            return euler_rate_matrix(g) @ w, wd

        n = max(1, int(p["substeps"]))
        h = (b - a) / n
        g, w = self.gamma, self.omega
        for k in range(n):
            t = a + h * k
            k1g, k1w = deriv(t, g, w)
            k2g, k2w = deriv(t + 0.5 * h, g + k1g * (0.5 * h), w + k1w * (0.5 * h))
            k3g, k3w = deriv(t + 0.5 * h, g + k2g * (0.5 * h), w + k2w * (0.5 * h))
            k4g, k4w = deriv(t + h, g + k3g * h, w + k3w * h)
            g = g + (k1g + k2g * 2.0 + k3g * 2.0 + k4g) * (h / 6.0)
            w = w + (k1w + k2w * 2.0 + k3w * 2.0 + k4w) * (h / 6.0)
        self.gamma, self.omega = g, w


def paper_reference(t):
    """Section 6: roll 0 before 1 s, 0.087 rad on 1-8 s, 0.02 on 8-20 s, 0.05 after; pitch 0; yaw 0.035."""
    roll = 0.0
    for ts, v in ((1.0, 0.087), (8.0, 0.02), (20.0, 0.05)):
        if t >= ts:
            roll = v
    return np.array([roll, 0.0, 0.035]), np.zeros(3)


def simulate(duration=30.0, h=0.001, ftc_params=None, plant_params=None):
    """Closed loop in the core's order: plant output -> reference(t_k) -> update -> plant step.
    Logs time, attitude, rates and the commanded moment of every step (preallocated)."""
    ctl = FtcNumpy(ftc_params)
    plant = PlantNumpy(plant_params)
    n = int(round(duration / h))
    log = np.empty((n, 10))
    for k in range(n):
        t = k * h
        plant.t = t
        g, w = plant.gamma, plant.omega
        gc, gcd = paper_reference(t)
        tau = ctl.update(g, w, gc, gcd, h)
        log[k, 0] = t
        log[k, 1:4] = g
        log[k, 4:7] = w
        log[k, 7:10] = tau
        plant.step(h, tau)
    return log


LOG_COLUMNS = ["time", "roll", "pitch", "yaw", "p", "q", "r", "Mx_cmd", "My_cmd", "Mz_cmd"]


def load_core_csv(path):
    """The core's CSV (ftc simulate ... --out) restricted to LOG_COLUMNS."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return data[:, [header.index(c) for c in LOG_COLUMNS]]


def compare(log, core):
    """Max |difference| per quantity group between a peer log and the core's."""
    n = min(len(log), len(core))
    d = np.abs(log[:n] - core[:n])
    return {
        "steps": n,
        "time": float(d[:, 0].max()),
        "attitude_rad": float(d[:, 1:4].max()),
        "rates_rad_s": float(d[:, 4:7].max()),
        "moment_Nm": float(d[:, 7:10].max()),
        "moment_scale_Nm": float(np.abs(core[:n, 7:10]).max()),
    }


if __name__ == "__main__":
    import sys
    import time

    t0 = time.perf_counter()
    log = simulate()
    print(f"NumPy peer: 30 s closed loop in {time.perf_counter() - t0:.2f} s")
    if len(sys.argv) > 1:
        print(compare(log, load_core_csv(sys.argv[1])))
