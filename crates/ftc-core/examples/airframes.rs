//! Prints the airframe table of `docs/paper-map.md` ("Airframes") from `airframe.rs`:
//! `cargo run -p ftc-core --example airframes`.

use ftc_core::rotor::RotorParams;
use ftc_core::{Airframe, Vec3};

fn hover_speed(r: &RotorParams, thrust: f64) -> f64 {
    r.speeds_for(&r.allocate(thrust, &Vec3::zeros())).0[0]
}

fn main() {
    println!(
        "| id | m (kg) | J* diag (kg·m²) | l (m) | lx, ly (m) | k_f (N·s²/rad²) | k_m/k_f (m) | \
         ϖ_min–ϖ_max (rad/s) | τ_m (s) | hover ϖ (rad/s) | T_max/(m g) | authority at hover \
         Mx, My, Mz (N·m) | source |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for a in Airframe::ALL {
        let r = a.rotors();
        let [lx, ly] = r.lever_arms();
        let j = a.inertia();
        let auth = a.moment_authority();
        let tw = 4.0 * r.thrust_coefficient * r.speed_max * r.speed_max / a.hover_thrust();
        println!(
            "| `{}` | {:.4} | {:.4e}, {:.4e}, {:.4e} | {:.4} | {:.4}, {:.4} | {:.4e} | {:.4e} | \
             {:.1}–{:.1} | {} | {:.1} | {:.2} | {:.3e}, {:.3e}, {:.3e} | {} |",
            a.id(),
            a.mass(),
            j[0],
            j[1],
            j[2],
            r.arm_length,
            lx,
            ly,
            r.thrust_coefficient,
            r.torque_ratio(),
            r.speed_min,
            r.speed_max,
            r.time_constant,
            hover_speed(&r, a.hover_thrust()),
            tw,
            auth[0],
            auth[1],
            auth[2],
            a.source()
        );
    }
}
