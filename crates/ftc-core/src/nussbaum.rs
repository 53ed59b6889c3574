//! Nussbaum-type function, eq. (15): N(χ) = e^{χ²/2}(χ² + 2) sin χ.

use crate::math::{exp, sin, sqrt};

/// N(χ) of eq. (15). Finite for |χ| below about 37.5; callers keep χ bounded
/// (see [`clamp_chi`]).
#[inline]
pub fn nussbaum(chi: f64) -> f64 {
    let c2 = chi * chi;
    exp(0.5 * c2) * (c2 + 2.0) * sin(chi)
}

/// The safeguard on χ: a projection onto [−χ_max, χ_max]. With the default χ_max = 5π/2
/// one full sign search is possible in each direction (N changes sign at ±π and ±2π),
/// and |N| ≤ e^{χ_max²/2}(χ_max² + 2) ≈ 1.5e15 stays finite in f64.
#[inline]
pub fn clamp_chi(chi: f64, chi_max: f64) -> f64 {
    chi.clamp(-chi_max, chi_max)
}

/// χ at the top of the first lobe of (15), where N'(χ) = 0 (N ≈ 167 at χ ≈ 2.9).
pub fn first_lobe_peak() -> f64 {
    // N is unimodal on (0, π): golden-section search.
    let (mut a, mut b) = (1.0, core::f64::consts::PI);
    let r = 0.5 * (sqrt(5.0) - 1.0);
    for _ in 0..80 {
        let c = b - r * (b - a);
        let d = a + r * (b - a);
        if nussbaum(c) < nussbaum(d) {
            a = c;
        } else {
            b = d;
        }
    }
    0.5 * (a + b)
}

/// The χ in [0, peak] of the first lobe with N(χ) = `gain` (bisection; N rises there).
/// Gains above the peak value give the peak.
pub fn inverse_on_first_lobe(gain: f64) -> f64 {
    let peak = first_lobe_peak();
    if gain.is_nan() || gain >= nussbaum(peak) {
        return peak;
    }
    let (mut lo, mut hi) = (0.0, peak);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if nussbaum(mid) < gain {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Largest χ_max accepted: e^{χ²/2} overflows f64 near |χ| ≈ 37.6.
pub const CHI_MAX_LIMIT: f64 = 30.0;

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn eq15_hand_computed() {
        assert_eq!(nussbaum(0.0), 0.0);
        // χ = 1: e^{0.5}·3·sin 1 = 1.6487212707·3·0.8414709848 = 4.16211...
        assert!((nussbaum(1.0) - 1.6487212707001282 * 3.0 * 0.8414709848078965).abs() < 1e-12);
        // Sign change at π and 2π, odd function.
        assert!(nussbaum(3.1) > 0.0 && nussbaum(3.2) < 0.0 && nussbaum(6.4) > 0.0);
        assert_eq!(nussbaum(-1.3), -nussbaum(1.3));
        // |N| passes 1e6 near χ ≈ 4.6.
        assert!(nussbaum(4.5).abs() < 1e6 && nussbaum(4.8).abs() > 1e6);
        assert!(nussbaum(CHI_MAX_LIMIT).is_finite());
        assert_eq!(clamp_chi(9.0, 7.5), 7.5);
    }

    #[test]
    fn first_lobe_inverse_and_peak() {
        // N(0.43) = e^{0.09245}·2.1849·sin 0.43 = 0.99936: χ₀ for a nominal gain of 1.
        let x = inverse_on_first_lobe(1.0);
        assert!((nussbaum(x) - 1.0).abs() < 1e-12 && (x - 0.4302).abs() < 1e-3, "{x}");
        let p = first_lobe_peak();
        assert!(p > 2.8 && p < 3.0 && nussbaum(p) > 160.0, "{p}");
        assert!(nussbaum(p - 0.01) < nussbaum(p) && nussbaum(p + 0.01) < nussbaum(p));
        assert_eq!(inverse_on_first_lobe(1e9), p);
    }
}
