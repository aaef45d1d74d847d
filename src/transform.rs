//! Affine ancestor transforms: where a light sits in the world.
//!
//! VRML97 places a light by the Transform nodes above it; composed, they are one affine map
//! `world = linear · local + translation`. A light compiled under a transform is evaluated in its
//! own local frame (the spec measures dL "in the light's coordinate system"). Under a rotation with
//! a uniform scale that is the same as moving the light into the world (radius × s, c2 / s,
//! c3 / s²), which costs nothing per point; only a non-uniform scale needs the per-point map.

use crate::math;
use crate::text::message;

/// An affine map `p ↦ linear · p + translation`, row-major, as authored (`f32`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Affine {
    /// The 3×3 linear part, `linear[row][column]`.
    pub linear: [[f32; 3]; 3],
    /// The translation.
    pub translation: [f32; 3],
}

/// How a transform acts on lengths and angles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Shape {
    /// A rotation (or reflection) times a uniform scale `s > 0`: lengths scale by `s`, angles are kept.
    Uniform(f64),
    /// Anything else invertible: the inverse of the linear part, row-major.
    General([[f64; 3]; 3]),
}

/// Relative tolerance below which a linear part counts as a uniform scale (f32 rotations carry
/// errors near 6e-8).
const UNIFORM_TOLERANCE: f64 = 2.4e-7;

impl Affine {
    /// The identity.
    pub const IDENTITY: Affine = Affine {
        linear: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        translation: [0.0; 3],
    };

    /// A translation by `t`.
    pub const fn translation(t: [f32; 3]) -> Affine {
        Affine {
            translation: t,
            ..Affine::IDENTITY
        }
    }

    /// A scale by `s` along the axes.
    pub const fn scale(s: [f32; 3]) -> Affine {
        Affine {
            linear: [[s[0], 0.0, 0.0], [0.0, s[1], 0.0], [0.0, 0.0, s[2]]],
            translation: [0.0; 3],
        }
    }

    /// A rotation by `angle` radians about `axis` (a VRML SFRotation; right-handed).
    ///
    /// A zero axis gives the identity.
    pub fn rotation(axis: [f32; 3], angle: f32) -> Affine {
        let a = math::widen(axis);
        if math::norm(a) == 0.0 {
            return Affine::IDENTITY;
        }
        let [x, y, z] = math::normalise(a);
        let (s, c) = (libm::sin(angle as f64), libm::cos(angle as f64));
        let t = 1.0 - c;
        let m = [
            [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
        ];
        Affine {
            linear: narrow3x3(m),
            translation: [0.0; 3],
        }
    }

    /// `self ∘ inner`: apply `inner` first, then `self` (a parent transform times its child's).
    pub const fn then_apply(&self, inner: &Affine) -> Affine {
        let (a, b) = (widen3x3(self.linear), widen3x3(inner.linear));
        let mut m = [[0.0f64; 3]; 3];
        let mut r = 0;
        while r < 3 {
            let mut c = 0;
            while c < 3 {
                m[r][c] = a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c];
                c += 1;
            }
            r += 1;
        }
        let t = self.apply(math::widen(inner.translation));
        Affine {
            linear: narrow3x3(m),
            translation: [t[0] as f32, t[1] as f32, t[2] as f32],
        }
    }

    /// Whether every entry is finite (a composition can overflow `f32`).
    pub fn is_finite(&self) -> bool {
        self.linear
            .iter()
            .flatten()
            .chain(&self.translation)
            .all(|x| x.is_finite())
    }

    /// `linear · p + translation`, in f64.
    pub const fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let t = math::widen(self.translation);
        let l = self.apply_linear(p);
        [l[0] + t[0], l[1] + t[1], l[2] + t[2]]
    }

    /// `linear · v`, in f64 (for directions).
    pub const fn apply_linear(&self, v: [f64; 3]) -> [f64; 3] {
        mul3(widen3x3(self.linear), v)
    }

    /// Maps a world point into the local frame (the inverse map), in f64.
    ///
    /// Returns an error when the transform is not finite or not invertible.
    pub const fn to_local(&self, p: [f64; 3]) -> Result<[f64; 3], TransformError> {
        let inv = match self.inverse() {
            Ok(inv) => inv,
            Err(e) => return Err(e),
        };
        let t = math::widen(self.translation);
        Ok(mul3(inv, [p[0] - t[0], p[1] - t[1], p[2] - t[2]]))
    }

    /// The inverse of the linear part, row-major.
    pub const fn inverse(&self) -> Result<[[f64; 3]; 3], TransformError> {
        if let Err(e) = self.check_finite() {
            return Err(e);
        }
        let m = widen3x3(self.linear);
        let cof = [
            [
                m[1][1] * m[2][2] - m[1][2] * m[2][1],
                m[0][2] * m[2][1] - m[0][1] * m[2][2],
                m[0][1] * m[1][2] - m[0][2] * m[1][1],
            ],
            [
                m[1][2] * m[2][0] - m[1][0] * m[2][2],
                m[0][0] * m[2][2] - m[0][2] * m[2][0],
                m[0][2] * m[1][0] - m[0][0] * m[1][2],
            ],
            [
                m[1][0] * m[2][1] - m[1][1] * m[2][0],
                m[0][1] * m[2][0] - m[0][0] * m[2][1],
                m[0][0] * m[1][1] - m[0][1] * m[1][0],
            ],
        ];
        let det = m[0][0] * cof[0][0] + m[0][1] * cof[1][0] + m[0][2] * cof[2][0];
        // Singular, or so close to it that the inverse overflows or loses all precision.
        let scale = frobenius(m);
        if !det.is_finite() || det.abs() <= 1e-30 * scale * scale * scale {
            return Err(TransformError::Singular {
                determinant: det as f32,
            });
        }
        let mut inv = [[0.0; 3]; 3];
        let mut r = 0;
        while r < 3 {
            let mut c = 0;
            while c < 3 {
                inv[r][c] = cof[r][c] / det;
                c += 1;
            }
            r += 1;
        }
        Ok(inv)
    }

    /// Classifies the linear part (after checking it is finite and invertible).
    pub(crate) const fn shape(&self) -> Result<Shape, TransformError> {
        let inv = match self.inverse() {
            Ok(inv) => inv,
            Err(e) => return Err(e),
        };
        let m = widen3x3(self.linear);
        // Gram matrix MᵀM equals s²·I exactly when M is a rotation or reflection times s.
        let mut g = [[0.0f64; 3]; 3];
        let mut r = 0;
        while r < 3 {
            let mut c = 0;
            while c < 3 {
                g[r][c] = m[0][r] * m[0][c] + m[1][r] * m[1][c] + m[2][r] * m[2][c];
                c += 1;
            }
            r += 1;
        }
        let s2 = (g[0][0] + g[1][1] + g[2][2]) / 3.0;
        let mut r = 0;
        while r < 3 {
            let mut c = 0;
            while c < 3 {
                let expected = if r == c { s2 } else { 0.0 };
                if (g[r][c] - expected).abs() > UNIFORM_TOLERANCE * s2 {
                    return Ok(Shape::General(inv));
                }
                c += 1;
            }
            r += 1;
        }
        Ok(Shape::Uniform(math::sqrt(s2)))
    }

    const fn check_finite(&self) -> Result<(), TransformError> {
        let mut r = 0;
        while r < 3 {
            let mut c = 0;
            while c < 4 {
                let value = if c < 3 {
                    self.linear[r][c]
                } else {
                    self.translation[r]
                };
                if !value.is_finite() {
                    return Err(TransformError::NotFinite {
                        row: r as u8,
                        column: c as u8,
                        value,
                    });
                }
                c += 1;
            }
            r += 1;
        }
        Ok(())
    }
}

impl Default for Affine {
    fn default() -> Self {
        Affine::IDENTITY
    }
}

const fn mul3(m: [[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

const fn frobenius(m: [[f64; 3]; 3]) -> f64 {
    let (a, b, c) = (math::norm(m[0]), math::norm(m[1]), math::norm(m[2]));
    math::norm([a, b, c])
}

const fn widen3x3(m: [[f32; 3]; 3]) -> [[f64; 3]; 3] {
    [math::widen(m[0]), math::widen(m[1]), math::widen(m[2])]
}

const fn narrow3x3(m: [[f64; 3]; 3]) -> [[f32; 3]; 3] {
    let mut out = [[0.0f32; 3]; 3];
    let mut r = 0;
    while r < 3 {
        let mut c = 0;
        while c < 3 {
            out[r][c] = m[r][c] as f32;
            c += 1;
        }
        r += 1;
    }
    out
}

/// Why a transform cannot place a light.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum TransformError {
    /// An entry is NaN or infinite (`column` 3 is the translation).
    NotFinite {
        /// Row, 0..3.
        row: u8,
        /// Column, 0..4.
        column: u8,
        /// The entry.
        value: f32,
    },
    /// The linear part has no usable inverse (a zero scale, or nearly so).
    Singular {
        /// Its determinant.
        determinant: f32,
    },
}

message!(TransformError, |e, f| {
    match *e {
        TransformError::NotFinite { row, column, value } => out!(
            f,
            "transform entry [{}][{}] = {}; allowed: any finite number",
            row,
            column,
            value
        ),
        TransformError::Singular { determinant } => out!(
            f,
            "transform is singular (determinant {}); allowed: an invertible linear part",
            determinant
        ),
    }
});

impl core::error::Error for TransformError {}
