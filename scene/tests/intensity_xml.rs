//! Intensity as the file's version states it, in the XML encoding: an `X3D` root of version 4.x
//! reads an intensity above 1 as written, and every tier evaluates it saturating at full output
//! (checked against the f64 reference); version 3.x keeps [0, 1], an intensity above it read as
//! 1 with a warning (an error when strict). (The classic rules: `intensity.rs`.)
#![cfg(feature = "xml")]

mod support;
use spotlight::{Field, Placed};
use spotlight_scene::{NoResolver, Options, Scene, SceneErrorKind, Source, WarningKind, Workspace};
use support::{assert_evaluates, load, position_of, x3d};

/// A light 2.5 times as bright as full output, at (1, 0, 0) after its Transform, facing −z,
/// attenuating as 1 / d: its light on the axis is min(1, 2.5 / d).
const BRIGHT: &str =
    "<Transform translation='1 0 0'><SpotLight intensity='2.5' attenuation='0 1 0' \
                      cutOffAngle='0.5' beamWidth='0.2'/></Transform>";

#[allow(clippy::result_large_err)] // SceneError is the crate's
fn strict(text: &str) -> Result<Scene<'_, 4>, spotlight_scene::SceneError> {
    let mut ws = Workspace::<64, 64>::new();
    Scene::load_with(
        Source::new("", text),
        Options::new().strict(true),
        &mut NoResolver,
        &mut ws,
    )
}

#[test]
fn x3d4_reads_an_intensity_above_1_and_the_tiers_saturate_it() {
    let text = x3d("4.0", BRIGHT);
    let scene = load(&text);
    assert!(scene.warnings().kept().is_empty(), "{:?}", scene.warnings());
    let placed = &scene.lights()[0];
    assert_eq!(placed.light.intensity, 2.5);
    assert_eq!(placed.world_location(), [1.0, 0.0, 0.0]);
    let on_axis = |d: f64| ([1.0, 0.0, -d], (2.5 / d).min(1.0));
    assert_evaluates(
        placed,
        &[
            on_axis(0.5),
            on_axis(2.0),
            on_axis(2.5),
            on_axis(5.0),
            on_axis(20.0),
        ],
    );
    assert_eq!(strict(&text).unwrap().lights()[0].light.intensity, 2.5);
}

#[test]
fn x3d3_keeps_0_to_1_with_a_warning() {
    let text = x3d("3.3", BRIGHT);
    let scene = load(&text);
    let placed = &scene.lights()[0];
    assert_eq!(placed.light.intensity, 1.0);
    let [w] = scene.warnings().kept() else {
        panic!("{:?}", scene.warnings())
    };
    assert_eq!(w.at.line_column(), position_of(&text, "2.5"));
    assert!(matches!(
        w.kind,
        WarningKind::Clamped { field: Field::Intensity, value, to } if value == 2.5 && to == 1.0
    ));
    assert_evaluates(placed, &[([1.0, 0.0, -1.0], 1.0), ([1.0, 0.0, -4.0], 0.25)]);
    let e = strict(&text).unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::InvalidLight);
    assert_eq!((e.line(), e.column()), position_of(&text, "2.5"));
    assert!(
        e.to_string()
            .ends_with("SpotLight intensity = 2.5 is out of range; allowed: [0, 1]"),
        "{e}"
    );
}
