//! Where a compiled light sits: its fields checked, its ancestor transform classified, its world
//! location in raw units, its axis in the frame it is evaluated in, and the fixed-point inverse that
//! maps points into its local frame. Shared by the fixed-point tiers and the float backends;
//! nothing here runs per point.

use crate::light::InvalidField;
use crate::math;
use crate::transform::{Affine, Shape, TransformError};
use crate::SpotLight;
use core::fmt;

/// Location components (world units) a compiled light can hold: |x| ≤ 2^30.
pub const LOCATION_LIMIT: f64 = 1073741824.0;

/// Fraction bits of a light's world location, and of the raw offsets taken from it: raw units are
/// 2⁻³² world units.
pub(crate) const RAW_BITS: i32 = 32;

/// Why a light cannot be compiled.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum CompileError {
    /// A field is outside its VRML97 range.
    Light(InvalidField),
    /// The ancestor transform is not finite or not invertible.
    Transform(TransformError),
    /// The light's world location has a component beyond ±[`LOCATION_LIMIT`].
    LocationOutOfRange {
        /// Which component (0, 1, 2).
        component: u8,
        /// Its world value.
        value: f64,
    },
}

impl fmt::Display for CompileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CompileError::Light(e) => e.fmt(f),
            CompileError::Transform(e) => e.fmt(f),
            CompileError::LocationOutOfRange { component, value } => write!(
                f,
                "world location[{component}] = {value} is out of range; allowed: [-2^30, 2^30]"
            ),
        }
    }
}

impl core::error::Error for CompileError {}

impl From<InvalidField> for CompileError {
    fn from(e: InvalidField) -> Self {
        CompileError::Light(e)
    }
}

impl From<TransformError> for CompileError {
    fn from(e: TransformError) -> Self {
        CompileError::Transform(e)
    }
}

/// What every tier and backend checks and computes first when compiling: the light's fields, the
/// shape of its ancestor transform and its world location in raw units (2⁻³²), in that order.
pub(crate) const fn placement(
    light: &SpotLight,
    ancestors: &Affine,
) -> Result<(Shape, [i64; 3]), CompileError> {
    if let Err(e) = light.validate() {
        return Err(CompileError::Light(e));
    }
    let shape = match ancestors.shape() {
        Ok(shape) => shape,
        Err(e) => return Err(CompileError::Transform(e)),
    };
    match world_location(ancestors, light.location) {
        Ok(location) => Ok((shape, location)),
        Err(e) => Err(e),
    }
}

/// The light's world location in raw units (2⁻³²).
pub(crate) const fn world_location(
    ancestors: &Affine,
    location: [f32; 3],
) -> Result<[i64; 3], CompileError> {
    let w = ancestors.apply(math::widen(location));
    let mut raw = [0i64; 3];
    let mut i = 0;
    while i < 3 {
        if w[i].is_nan() || w[i].abs() > LOCATION_LIMIT {
            return Err(CompileError::LocationOutOfRange {
                component: i as u8,
                value: w[i],
            });
        }
        raw[i] = math::round(math::ldexp(w[i], RAW_BITS));
        i += 1;
    }
    Ok(raw)
}

/// The unit axis of a light aimed along `direction` (in its local frame): through the ancestors'
/// linear part when the light is evaluated in the world frame (`world`), as it is otherwise.
pub(crate) const fn axis(ancestors: &Affine, direction: [f32; 3], world: bool) -> [f64; 3] {
    let d = math::widen(direction);
    let d = if world { ancestors.apply_linear(d) } else { d };
    math::normalize(d)
}

/// Fraction bits of the local map's entries ([`q62_inverse`]).
pub(crate) const MAP_BITS: i32 = 62;

/// The inverse linear part `inverse` as `(m, exp)`: entries in Q62 relative to the power of two
/// 2^exp above its largest entry (so every entry of `m` is at most 2^62 in magnitude),
/// `inverse ≈ m · 2^(exp − 62)`. Each entry keeps the f64 inverse's 53 significant bits, or is
/// within 2^-63 of its largest entry: the map stays exact to far below the point format's
/// resolution even where the transform's condition number lets the local offset be 10⁶ times
/// shorter than the products it is summed from.
pub(crate) const fn q62_inverse(inverse: [[f64; 3]; 3]) -> ([[i64; 3]; 3], i32) {
    let mut largest = 0.0f64;
    let mut r = 0;
    while r < 3 {
        let mut c = 0;
        while c < 3 {
            largest = largest.max(inverse[r][c].abs());
            c += 1;
        }
        r += 1;
    }
    let exp = math::exponent(largest) + 1;
    let mut m = [[0i64; 3]; 3];
    let mut r = 0;
    while r < 3 {
        let mut c = 0;
        while c < 3 {
            m[r][c] = math::round(math::ldexp(inverse[r][c], MAP_BITS - exp));
            c += 1;
        }
        r += 1;
    }
    (m, exp)
}

/// `m · v`, exact: an offset `v` (raw units, |v_i| < 2^63) mapped by the Q62 inverse `m` of
/// [`q62_inverse`]; the local offset in raw units is the result times 2^(exp − 62). Each product
/// is below 2^125 in magnitude and their sum below 2^127, so nothing is rounded before the
/// caller normalises the result.
#[inline(always)]
pub(crate) fn map(m: &[[i64; 3]; 3], v: &[i64; 3]) -> [i128; 3] {
    let row = |r: &[i64; 3]| {
        r[0] as i128 * v[0] as i128 + r[1] as i128 * v[1] as i128 + r[2] as i128 * v[2] as i128
    };
    [row(&m[0]), row(&m[1]), row(&m[2])]
}
