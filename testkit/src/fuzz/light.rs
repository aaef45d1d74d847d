//! The `light` target: validation never panics and names the right field; accepted lights
//! compile.

use super::edge::{edge_lights, Seed};
use super::input::{fields, Fields};
use super::layout::{bytes, decode};
use core::f32::consts::FRAC_PI_2 as HALF_PI_F32;
use spotlight::{
    fast::Fast, precise::Precise, CompileError, Field, Light, SpotLight, Tier, LOCATION_LIMIT,
};

/// Any field values: `validate` agrees with an independent reading of the spec's ranges, and
/// every accepted light compiles in every tier (or, beyond ±2^30, is refused for its location).
pub fn light(data: &[u8]) {
    let Some(fields) = decode::<Fields>(data) else {
        return;
    };
    let light = fields.at();
    let expected = first_invalid(&light);
    match light.validate() {
        Ok(()) => {
            assert_eq!(expected, None, "validate accepted {light:?}");
            compiles::<Fast>(&light);
            compiles::<Precise>(&light);
        }
        Err(e) => {
            let (field, component) = expected.unwrap_or_else(|| panic!("rejected {light:?}: {e}"));
            assert_eq!((e.field, e.component), (field, component), "{light:?}: {e}");
            let shown = e.to_string();
            assert!(shown.contains(field.vrml_name()), "{shown}");
            assert!(shown.contains("allowed"), "{shown}");
        }
    }
}

/// The first invalid field and component in node order, from the spec's table (intensity as
/// X3D 4 allows it).
fn first_invalid(l: &SpotLight) -> Option<(Field, Option<u8>)> {
    let unit = |x: f32| (0.0..=1.0).contains(&x);
    let non_negative = |x: f32| x >= 0.0 && x.is_finite();
    let angle = |x: f32| x > 0.0 && x <= HALF_PI_F32;
    let finite = |x: f32| x.is_finite();
    let scalar = |field, ok: bool| (!ok).then_some((field, None));
    let vector = |field, v: [f32; 3], ok: &dyn Fn(f32) -> bool| {
        (0..3).find(|&i| !ok(v[i])).map(|i| (field, Some(i as u8)))
    };
    scalar(Field::AmbientIntensity, unit(l.ambient_intensity))
        .or_else(|| vector(Field::Attenuation, l.attenuation, &non_negative))
        .or_else(|| scalar(Field::BeamWidth, angle(l.beam_width)))
        .or_else(|| vector(Field::Color, l.color, &unit))
        .or_else(|| scalar(Field::CutOffAngle, angle(l.cut_off_angle)))
        .or_else(|| vector(Field::Direction, l.direction, &finite))
        .or_else(|| scalar(Field::Direction, l.direction != [0.0; 3]))
        // [0, ∞): X3D 4 allows an intensity above 1 (a VRML97 or X3D 3 file's [0, 1] is the
        // loader's to enforce).
        .or_else(|| scalar(Field::Intensity, non_negative(l.intensity)))
        .or_else(|| vector(Field::Location, l.location, &finite))
        .or_else(|| scalar(Field::Radius, non_negative(l.radius)))
}

fn compiles<T: Tier>(light: &SpotLight) {
    match Light::<T>::compile(light) {
        Ok(_) => assert!(light
            .location
            .iter()
            .all(|c| (*c as f64).abs() <= LOCATION_LIMIT)),
        Err(CompileError::LocationOutOfRange { component, value }) => {
            assert!(value.abs() > LOCATION_LIMIT, "{}: {light:?}", T::NAME);
            assert_eq!(value, light.location[component as usize] as f64);
        }
        Err(e) => panic!(
            "{}: a valid light fails to compile: {light:?}: {e}",
            T::NAME
        ),
    }
}

/// The edge-case lights and invalid ones, each as a `light` input.
pub(super) fn seeds(out: &mut Vec<Seed>) {
    let invalid = [
        (
            "nan-beam",
            SpotLight {
                beam_width: f32::NAN,
                ..SpotLight::VRML97
            },
        ),
        (
            "inf-radius",
            SpotLight {
                radius: f32::INFINITY,
                ..SpotLight::VRML97
            },
        ),
        (
            "neg-zero-angle",
            SpotLight {
                cut_off_angle: -0.0,
                ..SpotLight::VRML97
            },
        ),
        (
            "zero-direction",
            SpotLight {
                direction: [0.0; 3],
                ..SpotLight::VRML97
            },
        ),
        (
            "above-half-pi",
            SpotLight {
                cut_off_angle: HALF_PI_F32.next_up(),
                ..SpotLight::VRML97
            },
        ),
        (
            "subnormal-colour",
            SpotLight {
                color: [1e-45, -1e-45, 0.0],
                ..SpotLight::VRML97
            },
        ),
        (
            "far-location",
            SpotLight {
                location: [3e9, 0.0, 0.0],
                ..SpotLight::VRML97
            },
        ),
    ];
    for (name, light) in edge_lights().into_iter().chain(invalid) {
        out.push(Seed {
            target: "light",
            name: name.into(),
            bytes: bytes(&fields(light)),
        });
    }
}
