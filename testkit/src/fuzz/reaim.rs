//! The `reaim` target: moving a compiled light is compiling the moved light.

use super::edge::{edge_lights, Seed, SQUASH};
use super::input::{fields, ReaimInput};
use super::layout::{bytes, decode};
use spotlight::float::{LibmLight, MicromathLight};
use spotlight::{fast::Fast, precise::Precise, Affine, CompileError, Evaluate, Light, SpotLight};

/// Re-aiming or moving a compiled light gives exactly what compiling the moved light gives, and
/// refuses exactly what compiling refuses (leaving the light as it was).
pub fn reaim(data: &[u8]) {
    let Some(input) = decode::<ReaimInput>(data) else {
        return;
    };
    let light = input.fields.valid();
    let ancestors = input.placement.map_or(Affine::IDENTITY, |p| p.affine());
    reaim_tier::<Light<Fast>>(&light, &ancestors, input.direction, input.location);
    reaim_tier::<Light<Precise>>(&light, &ancestors, input.direction, input.location);
    reaim_tier::<LibmLight>(&light, &ancestors, input.direction, input.location);
    reaim_tier::<MicromathLight>(&light, &ancestors, input.direction, input.location);
}

fn reaim_tier<E: Evaluate>(
    light: &SpotLight,
    ancestors: &Affine,
    direction: [f32; 3],
    location: [f32; 3],
) {
    let original = E::compile_placed(light, ancestors).unwrap();
    let mut moved = original;
    let aimed = SpotLight {
        direction,
        ..*light
    };
    match (
        moved.set_direction(direction),
        E::compile_placed(&aimed, ancestors),
    ) {
        (Ok(()), Ok(expected)) => assert_eq!(moved, expected, "{}: set_direction", E::NAME),
        (Err(e), Err(f @ CompileError::Light(_))) => {
            same_error(&e, &f);
            assert_eq!(
                moved,
                original,
                "{}: a refused direction changed the light",
                E::NAME
            );
            return;
        }
        (got, expected) => panic!("{}: set_direction {got:?}, compile {expected:?}", E::NAME),
    }
    let before = moved;
    let placed = SpotLight { location, ..aimed };
    match (
        moved.set_location(location),
        E::compile_placed(&placed, ancestors),
    ) {
        (Ok(()), Ok(expected)) => assert_eq!(moved, expected, "{}: set_location", E::NAME),
        (Err(e), Err(f)) => {
            same_error(&e, &f);
            assert_eq!(
                moved,
                before,
                "{}: a refused location changed the light",
                E::NAME
            );
        }
        (got, expected) => panic!("{}: set_location {got:?}, compile {expected:?}", E::NAME),
    }
}

/// The same error, a NaN value included (its Debug text compares NaN as equal).
fn same_error<E: core::fmt::Debug>(a: &E, b: &E) {
    assert_eq!(format!("{a:?}"), format!("{b:?}"));
}

/// Each edge-case light in a non-uniform placement, re-aimed and moved.
pub(super) fn seeds(out: &mut Vec<Seed>) {
    for (name, light) in edge_lights() {
        let input = ReaimInput {
            fields: fields(light),
            placement: Some(SQUASH),
            direction: [0.3, -1.0, 0.2],
            location: [4.0, 5.0, -6.0],
        };
        out.push(Seed {
            target: "reaim",
            name: name.into(),
            bytes: bytes(&input),
        });
    }
}
