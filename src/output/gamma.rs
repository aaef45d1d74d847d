//! Gamma correction: a level in [0, 1] to a 16-bit duty by a constant table, integer-only.

use crate::tier::{Level, Tier};

/// Table nodes: the curve at x = i/256 for i in 0..=256.
const NODES: usize = 257;

/// Full scale of a duty: 1.0 is 65 535.
const FULL: u16 = u16::MAX;

/// A transfer curve held as a table: 257 nodes, the curve's values at x = i/256 (i = 0 … 256)
/// as 16-bit duties (1.0 → 65 535), linearly interpolated between them.
///
/// A table is built at compile time ([`power`](Self::power), [`srgb`](Self::srgb), or
/// [`from_table`](Self::from_table) for a curve of your own) and is 514 bytes of flash; applying
/// it ([`apply`](Self::apply)) is two loads, a multiply and a shift. Every table is
/// non-decreasing with 0 → 0 and 1 → 65 535, so a gamma-corrected fade never steps back and
/// black and full stay exact.
///
/// The built-in curves are [`SRGB`], [`GAMMA_2_2`] and [`GAMMA_2_8`]:
///
/// ```
/// use spotlight::output::{Gamma, GAMMA_2_2, SRGB};
/// use spotlight::precise::Level;
///
/// assert_eq!(SRGB.apply(Level::ZERO), 0);
/// assert_eq!(SRGB.apply(Level::ONE), 65_535);
/// // Half the level is a fifth of the light on an LED: 65 535 · 0.5^2.2, rounded.
/// assert_eq!(GAMMA_2_2.apply(Level::from_raw(32_768).unwrap()), 14_263);
/// // A curve of your own, computed during const evaluation.
/// const GAMMA_2_5: Gamma = match Gamma::power(2.5) {
///     Some(gamma) => gamma,
///     None => panic!("not a gamma"),
/// };
/// assert!(GAMMA_2_5.apply(Level::from_raw(32_768).unwrap()) < 14_263);
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Gamma {
    table: [u16; NODES],
}

/// The sRGB transfer function (IEC 61966-2-1): linear below 0.04045, then
/// ((x + 0.055)/1.055)^2.4. What a colour picked on a screen means in light.
pub static SRGB: Gamma = Gamma::srgb();

/// x^2.2: the usual LED gamma.
pub static GAMMA_2_2: Gamma = match Gamma::power(2.2) {
    Some(gamma) => gamma,
    None => panic!("2.2 is a gamma"),
};

/// x^2.8: a steeper curve, common for WS2812 strips (Adafruit's and FastLED's tables use it).
pub static GAMMA_2_8: Gamma = match Gamma::power(2.8) {
    Some(gamma) => gamma,
    None => panic!("2.8 is a gamma"),
};

impl Gamma {
    /// The curve x^`gamma`, or `None` unless `gamma` is finite and positive.
    ///
    /// Each node is 65 535 · (i/256)^`gamma` rounded to nearest (half up), computed in f64
    /// during const evaluation (call it in a `const` or `static`: it is float code, never
    /// linked then). The nodes equal those of `libm::pow` (a test checks every node of the
    /// built-in curves).
    pub const fn power(gamma: f64) -> Option<Gamma> {
        if !(gamma.is_finite() && gamma > 0.0) {
            return None;
        }
        let mut table = [0; NODES];
        let mut i = 1;
        while i < NODES {
            table[i] = node(pow(i as f64 / 256.0, gamma));
            i += 1;
        }
        Gamma::from_table(table)
    }

    /// The sRGB curve ([`SRGB`]), each node rounded to nearest (half up) as in
    /// [`power`](Self::power).
    pub const fn srgb() -> Gamma {
        let mut table = [0; NODES];
        let mut i = 1;
        while i < NODES {
            let x = i as f64 / 256.0;
            let y = if x <= 0.040_45 {
                x / 12.92
            } else {
                pow((x + 0.055) / 1.055, 2.4)
            };
            table[i] = node(y);
            i += 1;
        }
        match Gamma::from_table(table) {
            Some(gamma) => gamma,
            None => panic!("the sRGB curve is monotone"),
        }
    }

    /// A curve from its 257 nodes (the duties at x = i/256), or `None` unless they are
    /// non-decreasing from 0 to 65 535.
    pub const fn from_table(table: [u16; NODES]) -> Option<Gamma> {
        if table[0] != 0 || table[NODES - 1] != FULL {
            return None;
        }
        let mut i = 1;
        while i < NODES {
            if table[i] < table[i - 1] {
                return None;
            }
            i += 1;
        }
        Some(Gamma { table })
    }

    /// The nodes: the curve at x = i/256 as 16-bit duties.
    pub const fn table(&self) -> &[u16; NODES] {
        &self.table
    }

    /// The curve at `level`, as a 16-bit duty (1.0 → 65 535): the level in steps of 2⁻¹⁶
    /// (`fast` levels fall on the nodes), interpolated linearly between the two nodes around
    /// it and rounded to nearest (half up). Non-decreasing in the level, 0 → 0, 1 → 65 535.
    ///
    /// Within 1.5 duty steps (2.3e-5 of full scale, 1/170 of an 8-bit step) of
    /// 65 535 · curve(level) for every `precise` level, for the three built-in curves: the
    /// nodes' rounding (½), the chord's bow (65 535 · max|curve''| / (8 · 256²), 0.63 for
    /// γ 2.8) and this rounding (½); measured 1.26 (sRGB), 1.23 (γ 2.2) and 1.46 (γ 2.8) by
    /// a test over all 65 537 levels. Integer-only, no panic.
    #[inline]
    pub fn apply<T: Tier>(&self, level: Level<T>) -> u16 {
        // The level in steps of 2^-16: at most 65 536.
        let x = level.raw() << (16 - T::LEVEL_BITS);
        // Node i ≤ 255 and the fraction f ≤ 256 past it (1.0 is node 255 plus 256/256).
        let i = (x >> 8).min(255);
        let f = x - (i << 8);
        let (lo, hi) = match (self.table.get(i as usize), self.table.get(i as usize + 1)) {
            (Some(&lo), Some(&hi)) => (u32::from(lo), u32::from(hi)),
            _ => return FULL,
        };
        // (hi − lo)·f ≤ 65 535 · 256 < 2^24; the sum is at most hi.
        (lo + ((hi.saturating_sub(lo) * f + 128) >> 8)) as u16
    }

    /// [`apply`](Self::apply) to each channel of a colour.
    #[inline]
    pub fn apply_color<T: Tier>(&self, color: [Level<T>; 3]) -> [u16; 3] {
        color.map(|level| self.apply(level))
    }
}

/// A curve's value in [0, 1] as a duty: round half up of 65 535 · y.
const fn node(y: f64) -> u16 {
    let d = y * FULL as f64 + 0.5;
    if d >= FULL as f64 {
        FULL
    } else if d > 0.0 {
        d as u16
    } else {
        0
    }
}

/// x^y for x in (0, 1] and y > 0, as exp(y · ln x), each to about 1e-15 relative: what
/// `libm::pow` gives, within the f64 rounding that a 16-bit node cannot see. Const evaluation
/// only.
const fn pow(x: f64, y: f64) -> f64 {
    exp(y * ln(x))
}

/// ln x for a normal positive x: x = m · 2^e with m in [√½, √2), then
/// ln m = 2·atanh(s), s = (m − 1)/(m + 1), |s| < 0.172, by its series to s^41.
const fn ln(x: f64) -> f64 {
    let bits = x.to_bits();
    let mut e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mut m = f64::from_bits((bits & ((1 << 52) - 1)) | (1023 << 52));
    if m > core::f64::consts::SQRT_2 {
        m /= 2.0;
        e += 1;
    }
    let s = (m - 1.0) / (m + 1.0);
    let s2 = s * s;
    let (mut term, mut sum, mut k) = (s, 0.0, 1);
    while k <= 41 {
        sum += term / k as f64;
        term *= s2;
        k += 2;
    }
    2.0 * sum + e as f64 * core::f64::consts::LN_2
}

/// e^y for y ≤ 0: y = k·ln 2 + r with |r| ≤ ½ ln 2, e^r by its Taylor series to r^24, times 2^k;
/// 0 below e^−700.
const fn exp(y: f64) -> f64 {
    if y < -700.0 {
        return 0.0;
    }
    let kf = y / core::f64::consts::LN_2;
    let k = if kf < 0.0 { kf - 0.5 } else { kf + 0.5 } as i64;
    let r = y - k as f64 * core::f64::consts::LN_2;
    let (mut term, mut sum, mut n) = (1.0, 1.0, 1);
    while n <= 24 {
        term = term * r / n as f64;
        sum += term;
        n += 1;
    }
    sum * f64::from_bits(((k + 1023) as u64) << 52)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{fast, precise};

    /// The exact curves, in f64 with libm.
    fn srgb_exact(x: f64) -> f64 {
        if x <= 0.040_45 {
            x / 12.92
        } else {
            libm::pow((x + 0.055) / 1.055, 2.4)
        }
    }

    /// A built-in curve: its name, its table and the exact curve.
    type Curve = (&'static str, &'static Gamma, fn(f64) -> f64);

    fn curves() -> [Curve; 3] {
        [
            ("sRGB", &SRGB, srgb_exact),
            ("2.2", &GAMMA_2_2, |x| libm::pow(x, 2.2)),
            ("2.8", &GAMMA_2_8, |x| libm::pow(x, 2.8)),
        ]
    }

    /// Every node is round half up of 65 535 · curve(i/256) with libm's pow: the const-fn
    /// logarithm and exponential change no node.
    #[test]
    fn nodes_are_libm_pow_rounded() {
        for (name, gamma, exact) in curves() {
            for (i, &node) in gamma.table().iter().enumerate() {
                let want = libm::floor(65535.0 * exact(i as f64 / 256.0) + 0.5);
                assert_eq!(f64::from(node), want, "{name} node {i}");
            }
        }
        for g in [0.5, 1.0, 1.8, 2.4, 2.6, 3.0, 4.5] {
            let gamma = Gamma::power(g).expect("a gamma");
            for (i, &node) in gamma.table().iter().enumerate() {
                let want = libm::floor(65535.0 * libm::pow(i as f64 / 256.0, g) + 0.5);
                assert_eq!(f64::from(node), want, "γ {g} node {i}");
            }
        }
    }

    #[test]
    fn tables_are_monotone_from_zero_to_full() {
        for (name, gamma, _) in curves() {
            let t = gamma.table();
            assert_eq!((t[0], t[256]), (0, 65535), "{name}");
            assert!(t.windows(2).all(|w| w[0] <= w[1]), "{name}");
            // Strictly increasing above the first few nodes: the curve is not flat.
            assert!(t[64..].windows(2).all(|w| w[0] < w[1]), "{name}");
        }
    }

    /// Every `precise` level: monotone, exact at 0 and 1, and within 1.5 duty steps of the
    /// exact curve; the interpolation's rounding is half up, exactly.
    #[test]
    fn apply_is_monotone_and_close_to_the_curve() {
        for (name, gamma, exact) in curves() {
            let (mut last, mut worst) = (0, 0.0f64);
            for raw in 0..=65536 {
                let level = precise::Level::from_raw(raw).unwrap();
                let y = gamma.apply(level);
                assert!(y >= last, "{name} steps back at {raw}");
                last = y;
                let err = (f64::from(y) - 65535.0 * exact(f64::from(raw) / 65536.0)).abs();
                worst = worst.max(err);
                // The interpolation, rounded half up, in exact rationals.
                let t = gamma.table();
                let (i, f) = (
                    (raw >> 8).min(255) as usize,
                    raw - ((raw >> 8).min(255) << 8),
                );
                let (lo, hi) = (u64::from(t[i]), u64::from(t[i + 1]));
                let num = lo * 256 + (hi - lo) * u64::from(f);
                assert_eq!(u64::from(y), (num + 128) / 256, "{name} at {raw}");
            }
            assert_eq!(last, 65535);
            assert_eq!(gamma.apply(precise::Level::ZERO), 0);
            assert!(worst <= 1.5, "{name}: {worst}");
        }
    }

    /// `fast` levels fall on the nodes.
    #[test]
    fn fast_levels_are_the_nodes() {
        for (_, gamma, _) in curves() {
            for raw in 0..=256 {
                let level = fast::Level::from_raw(raw).unwrap();
                assert_eq!(gamma.apply(level), gamma.table()[raw as usize]);
            }
        }
    }

    #[test]
    fn invalid_curves_are_refused() {
        for g in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(Gamma::power(g), None, "{g}");
        }
        let mut table = *SRGB.table();
        assert!(Gamma::from_table(table).is_some());
        table[100] = table[101] + 1;
        assert_eq!(Gamma::from_table(table), None);
        let mut table = *SRGB.table();
        table[256] = 65534;
        assert_eq!(Gamma::from_table(table), None);
        let mut table = *SRGB.table();
        table[0] = 1;
        assert_eq!(Gamma::from_table(table), None);
    }
}
