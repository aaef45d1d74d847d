//! What the intensity tests expect in both encodings of a light 2.5 times as bright as full
//! output, at (1, 0, 0) after its Transform, facing −z, attenuating as 1 / d.

use super::{assert_evaluates, load, load_files, position_of, Files};
use spotlight::{Field, Placed};
use spotlight_scene::{SceneErrorKind, WarningKind};

/// Read as written, with no warning, leniently and strictly; lit min(1, 2.5 / d) on the axis at
/// each distance `d` of `on_axis`, and at `also`'s points as they say.
pub fn assert_read_as_written(text: &str, on_axis: &[f64], also: &[([f64; 3], f64)]) {
    let scene = load(text);
    assert!(scene.warnings().kept().is_empty(), "{:?}", scene.warnings());
    let placed = &scene.lights()[0];
    assert_eq!(placed.light.intensity, 2.5);
    assert_eq!(placed.world_location(), [1.0, 0.0, 0.0]);
    let mut points: Vec<_> = on_axis
        .iter()
        .map(|&d| ([1.0, 0.0, -d], (2.5 / d).min(1.0)))
        .collect();
    points.extend_from_slice(also);
    assert_evaluates(placed, &points);
    let strict = load_files(text, &mut Files::default(), true).unwrap();
    assert_eq!(strict.lights()[0].light.intensity, 2.5);
}

/// Read as 1 with a warning at the `2.5` (lit so: saturated only where attenuation × spot is
/// 1), and refused when strict.
pub fn assert_clamped_to_1(text: &str) {
    let scene = load(text);
    let placed = &scene.lights()[0];
    assert_eq!(placed.light.intensity, 1.0, "{text}");
    let [w] = scene.warnings().kept() else {
        panic!("{text}: {:?}", scene.warnings())
    };
    assert_eq!(w.at.line_column(), position_of(text, "2.5"));
    assert!(matches!(
        w.kind,
        WarningKind::Clamped { field: Field::Intensity, value, to } if value == 2.5 && to == 1.0
    ));
    assert_evaluates(placed, &[([1.0, 0.0, -1.0], 1.0), ([1.0, 0.0, -4.0], 0.25)]);
    let e = load_files(text, &mut Files::default(), true).unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::InvalidLight, "{text}");
    assert_eq!((e.line(), e.column()), position_of(text, "2.5"));
    assert!(
        e.to_string()
            .ends_with("SpotLight intensity = 2.5 is out of range; allowed: [0, 1]"),
        "{e}"
    );
}
