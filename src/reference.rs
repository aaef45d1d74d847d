//! The f64 reference: ISO/IEC 14772-1 §4.14 and §6.45 transcribed for one SpotLight.
//!
//! Every point is in the light's local frame (use [`Affine::to_local`](crate::Affine::to_local)
//! for a light under a transform). This is the oracle every tier is tested and fuzzed against;
//! host-side tests of firmware can call it the same way.
//!
//! **The apex** (point == location) has no direction. This crate gives it θ = 0 (spot factor 1),
//! dL = 0 and L = −direction, in the reference and in every tier, so that radius 0 lights exactly
//! the apex, as the spec says.

use crate::math::{self, HALF_PI};
use crate::SpotLight;

/// Where a point sits relative to a light.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Geometry {
    /// The true angle between the cone's axis and the vector to the point, in [0, π] radians
    /// (0 at the apex). The spec's modified dot product makes every angle ≥ π/2 count as π/2,
    /// which the spot factor treats the same way (cutOffAngle ≤ π/2).
    pub angle: f64,
    /// The distance dL from `location`, in the light's local units.
    pub distance: f64,
}

/// The angle and distance of `point`, computed as atan2(|v × d|, v · d), which is exact to a few
/// ulps at every angle (acos of the cosine loses half the digits near the axis).
pub fn geometry(light: &SpotLight, point: [f64; 3]) -> Geometry {
    let l = math::widen(light.location);
    let v = [point[0] - l[0], point[1] - l[1], point[2] - l[2]];
    let distance = math::norm(v);
    if distance == 0.0 {
        return Geometry {
            angle: 0.0,
            distance,
        };
    }
    let d = math::normalise(math::widen(light.direction));
    let dot = v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
    let cross = [
        v[1] * d[2] - v[2] * d[1],
        v[2] * d[0] - v[0] * d[2],
        v[0] * d[1] - v[1] * d[0],
    ];
    Geometry {
        angle: libm::atan2(math::norm(cross), dot),
        distance,
    }
}

/// The spot factor at `angle` radians from the axis: Table 4.7, tested in the spec's order.
///
/// Both angles are taken as min(angle, π/2), so the `f32` nearest π/2 means π/2 and every point
/// in the light's plane or behind it (angle ≥ π/2) gets 0.
pub fn spot_at_angle(light: &SpotLight, angle: f64) -> f64 {
    let cut_off = (light.cut_off_angle as f64).min(HALF_PI);
    let beam_width = (light.beam_width as f64).min(HALF_PI);
    if angle >= cut_off {
        0.0
    } else if angle <= beam_width {
        1.0
    } else {
        (angle - cut_off) / (beam_width - cut_off)
    }
}

/// The attenuation factor 1 / max(c1 + c2·dL + c3·dL², 1) at `distance` dL.
pub fn attenuation_at_distance(light: &SpotLight, distance: f64) -> f64 {
    let [c1, c2, c3] = math::widen(light.attenuation);
    1.0 / (c1 + c2 * distance + c3 * distance * distance).max(1.0)
}

/// The spec's `on` at `distance`: the field, and dL ≤ radius (inclusive).
pub fn on_at_distance(light: &SpotLight, distance: f64) -> bool {
    light.on && distance <= light.radius as f64
}

/// The spot factor at `point`, with the modified dot product cosθ = max(0, v·d / |v|).
pub fn spot_factor(light: &SpotLight, point: [f64; 3]) -> f64 {
    let g = geometry(light, point);
    let modified = if g.angle >= HALF_PI { HALF_PI } else { g.angle };
    spot_at_angle(light, modified)
}

/// The attenuation factor at `point`.
pub fn attenuation(light: &SpotLight, point: [f64; 3]) -> f64 {
    attenuation_at_distance(light, geometry(light, point).distance)
}

/// The light arriving at `point`: on × attenuation × spot × intensity, in [0, 1] (saturating
/// at 1, full output, for an intensity above 1).
pub fn light_arriving(light: &SpotLight, point: [f64; 3]) -> f64 {
    let g = geometry(light, point);
    if !on_at_distance(light, g.distance) {
        return 0.0;
    }
    let lit = attenuation_at_distance(light, g.distance) * spot_factor(light, point);
    (lit * light.intensity as f64).min(1.0)
}

/// The light arriving at `point` in colour: [`light_arriving`] × color.
pub fn color(light: &SpotLight, point: [f64; 3]) -> [f64; 3] {
    let a = light_arriving(light, point);
    let c = math::widen(light.color);
    [a * c[0], a * c[1], a * c[2]]
}

/// The diffuse term at a surface point with unit `normal` and the material's diffuse colour:
/// on × attenuation × spot × color × intensity × diffuse × max(0, N·L), L the unit vector to the light.
pub fn diffuse(
    light: &SpotLight,
    point: [f64; 3],
    normal: [f64; 3],
    material_diffuse: [f64; 3],
) -> [f64; 3] {
    let l = math::widen(light.location);
    let to_light = [l[0] - point[0], l[1] - point[1], l[2] - point[2]];
    let unit = if math::norm(to_light) == 0.0 {
        let d = math::normalise(math::widen(light.direction));
        [-d[0], -d[1], -d[2]]
    } else {
        math::normalise(to_light)
    };
    let n_dot_l = (normal[0] * unit[0] + normal[1] * unit[1] + normal[2] * unit[2]).max(0.0);
    scale_by_material(color(light, point), material_diffuse, n_dot_l)
}

/// The ambient term at a surface point: on × attenuation × spot × color × ambientIntensity ×
/// material diffuse colour × material ambientIntensity (it exists only inside the cone).
pub fn ambient(
    light: &SpotLight,
    point: [f64; 3],
    material_diffuse: [f64; 3],
    material_ambient_intensity: f64,
) -> [f64; 3] {
    let g = geometry(light, point);
    if !on_at_distance(light, g.distance) {
        return [0.0; 3];
    }
    let factor = attenuation_at_distance(light, g.distance)
        * spot_factor(light, point)
        * light.ambient_intensity as f64;
    let c = math::widen(light.color);
    let lit = [factor * c[0], factor * c[1], factor * c[2]];
    scale_by_material(lit, material_diffuse, material_ambient_intensity)
}

fn scale_by_material(lit: [f64; 3], material: [f64; 3], k: f64) -> [f64; 3] {
    [
        lit[0] * material[0] * k,
        lit[1] * material[1] * k,
        lit[2] * material[2] * k,
    ]
}
