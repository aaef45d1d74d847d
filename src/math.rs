//! `const` f64 helpers for per-light precomputation (core has no `sqrt` or trigonometry without std).
//!
//! Used only when a light is compiled or re-aimed, never on a tier's per-point path. Each is
//! checked against `libm` in the unit tests below.

/// π/2 in f64.
pub(crate) const HALF_PI: f64 = core::f64::consts::FRAC_PI_2;

/// √x for finite x ≥ 0 (within 1 ulp); 0 for x ≤ 0.
pub(crate) const fn sqrt(x: f64) -> f64 {
    if x.is_nan() || x <= 0.0 {
        return 0.0;
    }
    // Halving the exponent gives a start within a factor √2; Newton doubles the correct bits.
    let mut r = f64::from_bits((x.to_bits() >> 1) + (1023u64 << 51));
    let mut i = 0;
    while i < 7 {
        r = 0.5 * (r + x / r);
        i += 1;
    }
    r
}

/// (sin x, cos x) for x in [0, π/2], by Taylor series (absolute error below 1e-15).
pub(crate) const fn sin_cos(x: f64) -> (f64, f64) {
    let x2 = x * x;
    let (mut s, mut c) = (x, 1.0);
    let (mut ts, mut tc) = (x, 1.0);
    let mut k = 1.0;
    while k < 60.0 {
        ts = -ts * x2 / ((2.0 * k) * (2.0 * k + 1.0));
        tc = -tc * x2 / ((2.0 * k - 1.0) * (2.0 * k));
        s += ts;
        c += tc;
        k += 1.0;
    }
    (s, c)
}

/// The Euclidean norm of a vector.
pub(crate) const fn norm(v: [f64; 3]) -> f64 {
    // Scale first so that squares of f32-range values neither overflow nor underflow.
    let m = max3(v);
    if m == 0.0 {
        return 0.0;
    }
    let (a, b, c) = (v[0] / m, v[1] / m, v[2] / m);
    m * sqrt(a * a + b * b + c * c)
}

const fn max3(v: [f64; 3]) -> f64 {
    v[0].abs().max(v[1].abs()).max(v[2].abs())
}

/// `v` divided by its norm; `v` must be non-zero.
pub(crate) const fn normalise(v: [f64; 3]) -> [f64; 3] {
    let n = norm(v);
    [v[0] / n, v[1] / n, v[2] / n]
}

/// `f32` components widened to `f64`.
pub(crate) const fn widen(v: [f32; 3]) -> [f64; 3] {
    [v[0] as f64, v[1] as f64, v[2] as f64]
}

/// ⌈log2 x⌉-free exponent: the `e` with 2^e ≤ x < 2^(e+1), for finite x > 0.
pub(crate) const fn exponent(x: f64) -> i32 {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    if biased == 0 {
        // Subnormal: scale into the normal range first.
        exponent(x * 4503599627370496.0) - 52
    } else {
        biased - 1023
    }
}

/// x · 2^e, exact while the result stays normal.
pub(crate) const fn ldexp(x: f64, e: i32) -> f64 {
    let mut r = x;
    let mut k = e;
    while k > 0 {
        let step = if k > 1000 { 1000 } else { k };
        r *= pow2(step);
        k -= step;
    }
    while k < 0 {
        let step = if k < -1000 { -1000 } else { k };
        r *= pow2(step);
        k -= step;
    }
    r
}

/// 2^e for e in [-1022, 1023].
const fn pow2(e: i32) -> f64 {
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// ⌈x⌉ for finite x in the i64 range.
pub(crate) const fn ceil(x: f64) -> f64 {
    let t = x as i64 as f64;
    if t < x {
        t + 1.0
    } else {
        t
    }
}

/// x rounded to the nearest integer (ties away from zero), as i64 (saturating).
pub(crate) const fn round(x: f64) -> i64 {
    if x >= 0.0 {
        (x + 0.5) as i64
    } else {
        (x - 0.5) as i64
    }
}

/// A xorshift64 stream from `seed` (not 0): the unit tests' reproducible draws.
#[cfg(test)]
pub(crate) fn draws(mut x: u64) -> impl FnMut() -> u64 {
    move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sqrt_matches_libm() {
        for &x in &[
            0.0, 1e-300, 1e-45, 0.5, 1.0, 2.0, 3.0, 1e10, 1.7e308, 123.456,
        ] {
            let e = libm::sqrt(x);
            assert!((sqrt(x) - e).abs() <= e * 2.3e-16, "{x}");
        }
    }

    #[test]
    fn sin_cos_match_libm() {
        let mut x = 0.0;
        while x <= HALF_PI {
            let (s, c) = sin_cos(x);
            assert!((s - libm::sin(x)).abs() < 1e-15, "{x}");
            assert!((c - libm::cos(x)).abs() < 1e-15, "{x}");
            x += 1e-3;
        }
    }

    #[test]
    fn exponent_and_ldexp() {
        assert_eq!(exponent(1.0), 0);
        assert_eq!(exponent(0.75), -1);
        assert_eq!(exponent(3.0e38), 127);
        assert_eq!(exponent(1.0e-45), -150);
        assert_eq!(ldexp(1.5, 10), 1536.0);
        assert_eq!(ldexp(1.0, -1074), f64::from_bits(1));
        assert_eq!(ceil(2.1), 3.0);
        assert_eq!(ceil(2.0), 2.0);
        assert_eq!(round(-2.5), -3);
    }

    #[test]
    fn norm_of_extreme_vectors() {
        assert_eq!(norm([3.0, 4.0, 0.0]), 5.0);
        let tiny = 1.0e-45_f32 as f64;
        assert!((norm([tiny, tiny, 0.0]) / tiny - core::f64::consts::SQRT_2).abs() < 1e-15);
        let huge = f32::MAX as f64;
        assert!((norm([huge, huge, huge]) / huge - libm::sqrt(3.0)).abs() < 1e-15);
    }
}
