//! The `reaim` target: moving a compiled light is compiling the moved light (`set_direction`,
//! `set_location`), and moving it in fixed point (`aim`, `move_to`) is within the contract of
//! the light compiled so.

use super::edge::{edge_lights, Seed, SQUASH};
use super::input::{fields, ReaimInput};
use super::layout::{bytes, decode};
use crate::contract::within_contract;
use crate::geometry::{bits_to_f32, f32_exact, point_at};
use spotlight::float::{LibmLight, MicromathLight};
use spotlight::{
    fast::Fast, precise::Precise, Affine, CompileError, Evaluate, Light, SpotLight, Tier, I16F16,
    LOCATION_LIMIT,
};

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
    let direction = input.direction.map(fixed_bits);
    let location = input.location.map(fixed_bits);
    fixed_tier::<Fast>(&light, &ancestors, direction, location);
    fixed_tier::<Precise>(&light, &ancestors, direction, location);
}

/// `x` in the point format's bits, saturating (NaN as 0), kept to 24 significant bits.
fn fixed_bits(x: f32) -> i32 {
    if x.is_nan() {
        return 0;
    }
    f32_exact(I16F16::saturating_from_num(x).to_bits().into())
}

/// `light` re-aimed and moved in fixed point: a zero direction refused as `set_direction`
/// refuses it (the light unchanged), a location refused as compiling refuses it (near the
/// limit, either may refuse), and otherwise within the contract of the light compiled with
/// that direction and location, at points on its axis, in its ramp and around its edges.
fn fixed_tier<T: Tier>(
    light: &SpotLight,
    ancestors: &Affine,
    direction: [i32; 3],
    location: [i32; 3],
) {
    let original = Light::<T>::compile_placed(light, ancestors).unwrap();
    let mut moved = original;
    let fixed = |bits: [i32; 3]| bits.map(I16F16::from_bits);
    if direction == [0; 3] {
        let expected = { original }.set_direction([0.0; 3]).unwrap_err();
        assert_eq!(
            moved.aim(fixed(direction)),
            Err(expected),
            "{}: aim",
            T::NAME
        );
        assert_eq!(
            moved,
            original,
            "{}: a refused aim changed the light",
            T::NAME
        );
        return;
    }
    moved.aim(fixed(direction)).unwrap();
    let target = SpotLight {
        direction: bits_to_f32(direction),
        location: bits_to_f32(location),
        ..*light
    };
    let near_limit = |e: &CompileError| match e {
        CompileError::LocationOutOfRange { value, .. } => {
            value.abs() <= LOCATION_LIMIT * (1.0 + 1e-9)
        }
        _ => false,
    };
    let aimed = moved;
    match (
        moved.move_to(fixed(location)),
        Light::<T>::compile_placed(&target, ancestors),
    ) {
        (Ok(()), Ok(_)) => {}
        (Err(e), Err(f)) => {
            match (e, f) {
                (
                    CompileError::LocationOutOfRange { component, .. },
                    CompileError::LocationOutOfRange { component: c, .. },
                ) => assert!(component == c || near_limit(&e), "{e:?} {f:?}"),
                other => panic!(
                    "{}: move_to and compiling refuse differently: {other:?}",
                    T::NAME
                ),
            }
            assert_eq!(
                moved,
                aimed,
                "{}: a refused move changed the light",
                T::NAME
            );
            return;
        }
        (Err(e), Ok(_)) => {
            assert!(near_limit(&e), "{}: move_to refused {e:?}", T::NAME);
            return;
        }
        (Ok(()), Err(f)) => {
            assert!(
                near_limit(&f),
                "{}: move_to took what compiling refuses: {f:?}",
                T::NAME
            );
            return;
        }
    }
    let (beam, cut) = (target.beam_width as f64, target.cut_off_angle as f64);
    for theta in [0.0, 0.5 * beam, beam, 0.5 * (beam + cut), cut, 1.01 * cut] {
        for (phi, distance) in [(0.3, 0.5), (2.0, 3.0), (4.5, 0.05)] {
            let world = ancestors.apply(point_at(&target, theta, phi, distance));
            if world.iter().all(|c| c.abs() < 32767.0) {
                within_contract(&moved, &target, ancestors, world)
                    .unwrap_or_else(|e| panic!("{}: aim/move_to: {e}\n{target:?}", T::NAME));
            }
        }
    }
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
