//! Intensity as the file's version states it, in the classic encoding: X3D 4's intensity is in
//! [0, ∞) and read as written, and every tier evaluates it saturating at full output
//! (min(1, on × attenuation × spot × intensity), checked against the f64 reference); VRML97's and
//! X3D 3's range is [0, 1], an intensity above it read as 1 with a warning (an error when
//! strict).

mod support;
use spotlight::{Field, Placed};
use spotlight_scene::{NoResolver, Options, Scene, SceneErrorKind, Source, WarningKind, Workspace};
use support::{assert_evaluates, load, position_of};

/// A light 2.5 times as bright as full output, at (1, 0, 0) after its Transform, facing −z,
/// attenuating as 1 / d: its light on the axis is min(1, 2.5 / d).
const BRIGHT: &str = "Transform { translation 1 0 0 children \
                      SpotLight { intensity 2.5 attenuation 0 1 0 cutOffAngle 0.5 beamWidth 0.2 } }\n";

#[test]
fn x3d4_reads_an_intensity_above_1_and_the_tiers_saturate_it() {
    let text = format!("#X3D V4.0 utf8\n{BRIGHT}");
    let scene = load(&text);
    assert!(scene.warnings().kept().is_empty(), "{:?}", scene.warnings());
    let placed = &scene.lights()[0];
    assert_eq!(placed.light.intensity, 2.5);
    assert_eq!(placed.world_location(), [1.0, 0.0, 0.0]);
    // On the axis: saturated up to d = 2.5, then 2.5 / d; on the ramp, half the spot factor.
    let on_axis = |d: f64| ([1.0, 0.0, -d], (2.5 / d).min(1.0));
    let ramp_angle = 0.35_f64; // halfway between beamWidth 0.2 and cutOffAngle 0.5
    let d = 5.0;
    let ramp = (
        [1.0 + d * ramp_angle.sin(), 0.0, -d * ramp_angle.cos()],
        2.5 / d * 0.5,
    );
    assert_evaluates(
        placed,
        &[
            on_axis(0.5),
            on_axis(1.0),
            on_axis(2.0),
            on_axis(4.0),
            on_axis(10.0),
            ramp,
        ],
    );
    // Strict loading takes it as it is.
    let mut ws = Workspace::<64, 64>::new();
    let strict = Scene::<4>::load_with(
        Source::new("", &text),
        Options::new().strict(true),
        &mut NoResolver,
        &mut ws,
    )
    .unwrap();
    assert_eq!(strict.lights()[0].light.intensity, 2.5);
}

#[test]
fn vrml97_and_x3d3_keep_0_to_1_with_a_warning() {
    for header in ["#VRML V2.0 utf8", "#X3D V3.3 utf8"] {
        let text = format!("{header}\n{BRIGHT}");
        let scene = load(&text);
        let placed = &scene.lights()[0];
        assert_eq!(placed.light.intensity, 1.0, "{header}");
        let [w] = scene.warnings().kept() else {
            panic!("{header}: {:?}", scene.warnings())
        };
        assert_eq!(w.at.line_column(), position_of(&text, "2.5"));
        assert!(matches!(
            w.kind,
            WarningKind::Clamped { field: Field::Intensity, value, to } if value == 2.5 && to == 1.0
        ));
        // Read as 1: saturated only where attenuation × spot is 1.
        assert_evaluates(placed, &[([1.0, 0.0, -1.0], 1.0), ([1.0, 0.0, -4.0], 0.25)]);
        let mut ws = Workspace::<64, 64>::new();
        let e = Scene::<4>::load_with(
            Source::new("", &text),
            Options::new().strict(true),
            &mut NoResolver,
            &mut ws,
        )
        .unwrap_err();
        assert_eq!(e.kind(), SceneErrorKind::InvalidLight, "{header}");
        assert_eq!((e.line(), e.column()), position_of(&text, "2.5"));
        assert!(
            e.to_string()
                .ends_with("SpotLight intensity = 2.5 is out of range; allowed: [0, 1]"),
            "{e}"
        );
    }
}
