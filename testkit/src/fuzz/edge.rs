//! What the targets' seeds share: the seed itself, the spec's edge-case lights and a
//! non-uniform placement.

use super::input::Placement;
use crate::scenes::SOFT;
use core::f32::consts::FRAC_PI_2 as HALF_PI_F32;
use spotlight::SpotLight;

/// A seed: target, file name, bytes.
pub struct Seed {
    pub target: &'static str,
    pub name: String,
    pub bytes: Vec<u8>,
}

/// The edge-case lights of the spec, by name.
pub(super) fn edge_lights() -> Vec<(&'static str, SpotLight)> {
    vec![
        ("default", SpotLight::VRML97),
        ("soft", SOFT),
        (
            "equal-angles",
            SpotLight {
                beam_width: 0.6,
                ..SOFT
            },
        ),
        (
            "half-pi",
            SpotLight {
                beam_width: 0.5,
                cut_off_angle: HALF_PI_F32,
                ..SOFT
            },
        ),
        (
            "cone-1e-3",
            SpotLight {
                beam_width: 0.5e-3,
                cut_off_angle: 1e-3,
                ..SOFT
            },
        ),
        (
            "penumbra-1e-4",
            SpotLight {
                beam_width: 0.5,
                cut_off_angle: 0.5001,
                ..SOFT
            },
        ),
        (
            "radius-0",
            SpotLight {
                radius: 0.0,
                ..SOFT
            },
        ),
        (
            "attenuation-0",
            SpotLight {
                attenuation: [0.0; 3],
                ..SOFT
            },
        ),
        (
            "c2-1e6",
            SpotLight {
                attenuation: [0.0, 1e6, 0.0],
                ..SOFT
            },
        ),
        (
            "c3-1e6",
            SpotLight {
                attenuation: [1.0, 0.0, 1e6],
                ..SOFT
            },
        ),
        (
            "tiny-direction",
            SpotLight {
                direction: [1e-45, 0.0, -1e-45],
                ..SOFT
            },
        ),
        (
            "huge-radius",
            SpotLight {
                radius: f32::MAX,
                ..SOFT
            },
        ),
    ]
}

/// A rotated, translated, non-uniformly scaled placement.
pub(super) const SQUASH: Placement = Placement {
    translation: [1.0, -2.0, 0.5],
    axis: [1.0, 2.0, 3.0],
    angle: 0.7,
    scale: [2.0, 1.0, 0.5],
    uniform: false,
};
