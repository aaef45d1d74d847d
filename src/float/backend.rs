//! The backends: each one's reciprocal square root, arcsine series and contract.

use crate::contract::Contract;

/// The reciprocal square root and arcsine a float backend uses, and how it decides wide cones.
pub trait FloatMath: Copy + core::fmt::Debug + PartialEq + private::Sealed {
    /// The backend's name, as used in tables and CSV headers.
    const NAME: &'static str;
    /// The backend's accuracy contract.
    const CONTRACT: Contract;
    /// Whether a light whose cutOffAngle is at least 2⁻⁶ rad has its cone decided by the
    /// cosine-square test alone (within 13 ulps of cos²: 2.5e-5 rad at worst there), without the
    /// tangent form near the edges.
    const WIDE_CONES_BY_COSINE: bool;
    /// 1/√x for x ≥ 0 normal (finite at 0 and for subnormals, where only x·rsqrt(x) is used).
    fn rsqrt(x: f32) -> f32;
    /// asin x for x in [0, 0.7072] (the smaller of sin θ and cos θ).
    fn asin_small(x: f32) -> f32;
}

mod private {
    pub trait Sealed {}
    impl Sealed for super::Libm {}
    #[cfg(feature = "micromath")]
    impl Sealed for super::Micromath {}
}

/// The accurate `f32` backend: 1/√x within 2.5 ulps, asin within 5.3e-8 rad.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Libm;

/// The fast `f32` backend (feature `micromath`): micromath's reciprocal square root guess and
/// one Newton step, a short arcsine series.
#[cfg(feature = "micromath")]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Micromath;

/// The `f32` + libm backend's contract: output within 2⁻²⁰ of the exact value at a point within
/// 2⁻²⁰ rad in angle, 2⁻²⁰ relative in distance and 2⁻¹⁶ in position.
pub const LIBM: Contract = Contract {
    output_step: 1.0 / 1048576.0,
    angle: 1.0 / 1048576.0,
    distance: 1.0 / 1048576.0,
    position: crate::POINT_RESOLUTION,
};

/// The micromath backend's contract: output within 2⁻²⁰ of the exact value at a point within
/// 0.035 rad in angle, 7 % relative in distance and 2⁻¹⁶ in position. (The kernel keeps well
/// inside: its reciprocal square root is within 1.8e-3, its arcsine within 2.6e-4 rad.)
#[cfg(feature = "micromath")]
pub const MICROMATH: Contract = Contract {
    output_step: 1.0 / 1048576.0,
    angle: 0.035,
    distance: 0.07,
    position: crate::POINT_RESOLUTION,
};

/// One Newton step for 1/√x from y, with h = x/2: y·(1.5 − h·y²) (relative error e → 1.5e²).
#[inline(always)]
fn newton(y: f32, h: f32) -> f32 {
    y * (1.5 - h * y * y)
}

/// x + x³·(c₀ + c₁x² + …), by Horner in x².
#[inline(always)]
fn odd_series(x: f32, c: &[f32]) -> f32 {
    let z = x * x;
    let mut p = c[c.len() - 1];
    let mut i = c.len() - 1;
    while i > 0 {
        i -= 1;
        p = p * z + c[i];
    }
    x + x * z * p
}

/// asin x − x = x³·P(x²) on [0, 0.7072], weighted minimax of degree 5 in x²: within 5.3e-8.
const ASIN_LIBM: [f32; 6] = [
    0.166_638_85,
    0.075_810_99,
    0.036_297,
    0.070_361_33,
    -0.071_305_93,
    0.111_494_05,
];

/// The same of degree 1: within 2.6e-4.
#[cfg(feature = "micromath")]
const ASIN_MICROMATH: [f32; 2] = [0.154_985_95, 0.131_496_45];

impl FloatMath for Libm {
    const NAME: &'static str = "libm";
    const CONTRACT: Contract = LIBM;
    const WIDE_CONES_BY_COSINE: bool = false;

    /// The classic guess (within 3.4 %) and three Newton steps: within 1.5e-7 (2.5 ulps).
    #[inline(always)]
    fn rsqrt(x: f32) -> f32 {
        let h = 0.5 * x;
        let y = f32::from_bits(0x5f37_59df_u32.wrapping_sub(x.to_bits() >> 1));
        newton(newton(newton(y, h), h), h)
    }

    #[inline(always)]
    fn asin_small(x: f32) -> f32 {
        odd_series(x, &ASIN_LIBM)
    }
}

#[cfg(feature = "micromath")]
impl FloatMath for Micromath {
    const NAME: &'static str = "micromath";
    const CONTRACT: Contract = MICROMATH;
    const WIDE_CONES_BY_COSINE: bool = true;

    /// micromath's `invsqrt` (the bit-level guess, within 3.4 %) and one Newton step: within
    /// 1.8e-3.
    #[inline(always)]
    fn rsqrt(x: f32) -> f32 {
        newton(micromath::F32Ext::invsqrt(x), 0.5 * x)
    }

    #[inline(always)]
    fn asin_small(x: f32) -> f32 {
        odd_series(x, &ASIN_MICROMATH)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reciprocal square roots' documented bounds, on every 3rd f32 of [1, 4) (both
    /// exponent parities; the guess and the steps scale exactly by 4 elsewhere).
    #[test]
    fn reciprocal_square_roots_within_their_bounds() {
        let (mut libm, mut micro) = (0f64, 0f64);
        let mut b = 1.0f32.to_bits();
        while b < 4.0f32.to_bits() {
            let x = f32::from_bits(b);
            let exact = 1.0 / libm::sqrt(x as f64);
            libm = libm.max((Libm::rsqrt(x) as f64 / exact - 1.0).abs());
            #[cfg(feature = "micromath")]
            {
                micro = micro.max((Micromath::rsqrt(x) as f64 / exact - 1.0).abs());
            }
            b += 3;
        }
        assert!(libm <= 1.5e-7, "libm rsqrt {libm:e}");
        assert!(micro <= 1.8e-3, "micromath rsqrt {micro:e}");
        // Finite at 0 and for subnormals, where only x·rsqrt(x) (0) is used.
        for x in [0.0, f32::from_bits(1), f32::MIN_POSITIVE / 2.0] {
            assert!(Libm::rsqrt(x).is_finite() && x * Libm::rsqrt(x) < 1e-18);
        }
    }

    /// The arcsine series' documented bounds over [0, 0.7072], f32 evaluation included.
    #[test]
    fn arcsine_series_within_their_bounds() {
        let (mut libm, mut micro) = (0f64, 0f64);
        for i in 0..=200_000 {
            let x = (0.7072 * i as f64 / 200_000.0) as f32;
            let exact = libm::asin(x as f64);
            libm = libm.max((Libm::asin_small(x) as f64 - exact).abs());
            #[cfg(feature = "micromath")]
            {
                micro = micro.max((Micromath::asin_small(x) as f64 - exact).abs());
            }
        }
        assert!(libm <= 1.2e-7, "libm asin {libm:e}");
        assert!(micro <= 2.6e-4, "micromath asin {micro:e}");
    }
}
