//! A tier's accuracy contract and the bracket that checks it against the reference.
//!
//! A forward error bound cannot hold at a hard edge (a hair's-breadth angle error flips 0 ↔ 1), so
//! each tier promises a mixed bound: *its output is within `output_step` of the exact value at
//! some point whose angle is within `angle` radians, whose distance is within `distance`
//! (relative) and whose position is within `position` units of the true ones*. The spot factor is
//! monotone in angle and the attenuation (with `on`) monotone in distance, so the exact values at
//! the ends of the perturbation bracket every value in between.
//!
//! A light brighter than 1 (X3D 4's intensity in [0, ∞)) saturates at full output: the exact
//! light arriving is min(1, on × attenuation × spot × intensity), and the tolerance of the light
//! arriving (and of its colour) is `output_step` × intensity, as the product carries the
//! arithmetic's error of spot × attenuation up with it; spot and attenuation keep theirs. The
//! bound so weakens with the intensity (from 1/`output_step` on it bounds nothing beyond [0, 1]);
//! where the exact product is at least twice full output, every tier gives full output exactly
//! (`tests/intensity.rs`).
//!
//! For a light under an ancestor transform A the angle and distance are the light's own (in its
//! local frame) and the position tolerance is the world one carried into that frame by A⁻¹
//! ([`Contract::bracket_placed`]). The contracts hold under every transform a light compiles
//! under: a singular one, or one whose condition number ‖A‖_F·‖A⁻¹‖_F is above
//! [`CONDITION_LIMIT`](crate::CONDITION_LIMIT) (2²⁴), is refused by compiling.

use crate::reference::{self, Geometry};
use crate::{Affine, SpotLight, TransformError};

/// The tolerances a tier promises.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Contract {
    /// q: the output step, and the output error allowed beyond the perturbation.
    pub output_step: f64,
    /// δθ: angle perturbation, radians.
    pub angle: f64,
    /// δd: distance perturbation, relative to dL.
    pub distance: f64,
    /// δp: position perturbation (the point format's resolution), in world units.
    pub position: f64,
}

/// A closed interval of exact values.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Interval {
    /// The smallest exact value in the perturbation.
    pub lo: f64,
    /// The largest exact value in the perturbation.
    pub hi: f64,
}

impl Interval {
    /// How far `value` lies outside [lo − q, hi + q] (0 when inside), in units of `q`.
    pub fn excess(&self, value: f64, q: f64) -> f64 {
        ((self.lo - value).max(value - self.hi) / q - 1.0).max(0.0)
    }

    /// Whether `value` lies in [lo − q, hi + q].
    pub fn admits(&self, value: f64, q: f64) -> bool {
        self.excess(value, q) == 0.0
    }
}

/// The exact values a tier's outputs must lie near, at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Bracket {
    /// Spot factor.
    pub spot: Interval,
    /// Attenuation factor.
    pub attenuation: Interval,
    /// Light arriving (on × attenuation × spot × intensity, saturating at 1).
    pub light: Interval,
}

impl Contract {
    /// The bracket at `point` for a light without an ancestor transform.
    pub fn bracket(&self, light: &SpotLight, point: [f64; 3]) -> Bracket {
        self.bracket_local(light, point, 1.0)
    }

    /// The bracket at `point` in the light's local frame; `position_scale` converts the world
    /// position tolerance into local units.
    fn bracket_local(&self, light: &SpotLight, point: [f64; 3], position_scale: f64) -> Bracket {
        let Geometry { angle, distance } = reference::geometry(light, point);
        let eps = self.position * position_scale;
        let from_position = if eps >= distance {
            core::f64::consts::PI
        } else {
            libm::asin(eps / distance)
        };
        let angle_lo = (angle - self.angle - from_position).max(0.0);
        let angle_hi = angle + self.angle + from_position;
        let distance_lo = (distance * (1.0 - self.distance) - eps).max(0.0);
        let distance_hi = distance * (1.0 + self.distance) + eps;
        let spot = Interval {
            lo: reference::spot_at_angle(light, angle_hi),
            hi: reference::spot_at_angle(light, angle_lo),
        };
        let attenuation = Interval {
            lo: reference::attenuation_at_distance(light, distance_hi),
            hi: reference::attenuation_at_distance(light, distance_lo),
        };
        let arriving = |d: f64, s: f64, a: f64| {
            if reference::on_at_distance(light, d) {
                (a * s * light.intensity as f64).min(1.0)
            } else {
                0.0
            }
        };
        Bracket {
            spot,
            attenuation,
            light: Interval {
                lo: arriving(distance_hi, spot.lo, attenuation.lo),
                hi: arriving(distance_lo, spot.hi, attenuation.hi),
            },
        }
    }

    /// The bracket at a world `point` for a light placed by `ancestors`.
    pub fn bracket_placed(
        &self,
        light: &SpotLight,
        ancestors: &Affine,
        point: [f64; 3],
    ) -> Result<Bracket, TransformError> {
        let inv = ancestors.inverse()?;
        // The offset from the light's world location (summed without losing its rounding), so
        // that a location far out in the local frame that an ill-conditioned transform brings
        // near the point costs nothing: mapping the whole point loses 2⁻⁵³ of the condition
        // number times the local point's magnitude.
        let at = crate::placement::apply_compensated(ancestors, light.location);
        let offset: [f64; 3] = [0, 1, 2].map(|i| (point[i] - at[i].0) - at[i].1);
        let location = crate::math::widen(light.location);
        let local = [0, 1, 2].map(|r| {
            location[r] + inv[r][0] * offset[0] + inv[r][1] * offset[1] + inv[r][2] * offset[2]
        });
        // How far a world displacement can move the local point: ‖A⁻¹‖₂ ≤ √(‖A⁻¹‖₁·‖A⁻¹‖∞),
        // exact for the identity and for scales along the axes.
        let column = |c: usize| inv[0][c].abs() + inv[1][c].abs() + inv[2][c].abs();
        let row = |r: usize| inv[r][0].abs() + inv[r][1].abs() + inv[r][2].abs();
        let one = column(0).max(column(1)).max(column(2));
        let infinity = row(0).max(row(1)).max(row(2));
        let scale = crate::math::sqrt(one * infinity);
        Ok(self.bracket_local(light, local, scale))
    }
}
