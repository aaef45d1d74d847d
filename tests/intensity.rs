//! A light brighter than 1 (X3D 4's intensity in [0, ∞)): every tier and float backend gives
//! min(1, on × attenuation × spot × intensity), within its contract (the light's tolerance
//! q × intensity), saturating at full output where the f64 reference reaches 1, and never
//! wrapping, up to `f32::MAX`.

use spotlight::float::{LibmLight, MicromathLight};
use spotlight::{fast::Fast, precise::Precise, reference, Affine, Evaluate, Light, SpotLight};
use testkit::{point_at, within_contract};

fn check<E: Evaluate>(light: &SpotLight) {
    let compiled =
        E::compile_placed(light, &Affine::IDENTITY).unwrap_or_else(|e| panic!("{}: {e}", E::NAME));
    for angle in [0.0, 0.1, 0.3, 0.45, 0.55, 0.7] {
        for distance in [0.01, 0.5, 1.0, 3.0, 9.0, 30.0, 99.0] {
            let p = point_at(light, angle, 0.4, distance);
            within_contract(&compiled, light, &Affine::IDENTITY, p)
                .unwrap_or_else(|why| panic!("{why} at {p:?}, intensity {}", light.intensity));
            let exact = reference::light_arriving(light, p);
            assert!((0.0..=1.0).contains(&exact));
            let got = E::to_f64(compiled.at(spotlight::point_from_f64(p)));
            // Twice over full output, well inside the beam: full output exactly.
            let half = SpotLight {
                intensity: light.intensity / 2.0,
                ..*light
            };
            if angle < 0.15 && reference::light_arriving(&half, p) >= 1.0 {
                assert_eq!(
                    got,
                    1.0,
                    "{} at {p:?}, intensity {}",
                    E::NAME,
                    light.intensity
                );
            }
        }
    }
}

#[test]
fn intensities_above_1_saturate_at_full_output_within_contract() {
    for intensity in [1.0, 1.5, 2.0, 3.999, 4.0, 10.0, 1e4, 1e9, f32::MAX] {
        for attenuation in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.5, 0.2, 0.05]] {
            let light = SpotLight {
                intensity,
                attenuation,
                beam_width: 0.2,
                cut_off_angle: 0.6,
                ..SpotLight::VRML97
            };
            assert!(light.validate().is_ok());
            check::<Light<Fast>>(&light);
            check::<Light<Precise>>(&light);
            check::<LibmLight>(&light);
            check::<MicromathLight>(&light);
        }
    }
}

#[test]
fn a_negative_or_non_finite_intensity_is_still_refused() {
    for intensity in [-1e-30, -1.0, f32::INFINITY, f32::NAN] {
        let light = SpotLight {
            intensity,
            ..SpotLight::VRML97
        };
        assert!(light.validate().is_err(), "{intensity}");
    }
}
