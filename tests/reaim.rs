//! Re-aimed and moved lights within the contract: `Light::aim` and `Light::move_to` (fixed
//! point, integers only) against the f64 reference of the light aimed and placed so, for random
//! lights, placements (uniform, rotated and non-uniform ancestors, the last evaluated in the
//! light's local frame), directions and locations, and at the extremes: directions along the
//! axes, one step long or at the format's corners, and the zero vector, refused as
//! `set_direction` refuses it.

use proptest::prelude::*;
use spotlight::{
    fast::Fast, point_from_f64, precise::Precise, Affine, CompileError, Light, Point, SpotLight,
    Tier, I16F16,
};
use testkit::contract::{bracket_placed, within_bracket};
use testkit::geometry::{
    bits_to_f32 as to_f32, f32_exact, frobenius, local_point, point_at, widen,
};
use testkit::strategies::{ancestors, light, location, point_near, unit_vector, PLACED_REACH};

fn fixed(bits: [i32; 3]) -> Point {
    bits.map(I16F16::from_bits)
}

/// `light` compiled under `ancestors`, re-aimed along `direction` and moved to `location` (bits
/// of the point format), checked at the world point of `local` (a point in the target light's
/// frame) against the bracket of `target`, the light compiled with that direction and location.
fn moved_within_contract<T: Tier>(
    light: &SpotLight,
    target: &SpotLight,
    ancestors: &Affine,
    direction: [i32; 3],
    location: [i32; 3],
    local: [f64; 3],
) -> Result<(), String> {
    let mut moved = Light::<T>::compile_placed(light, ancestors).map_err(|e| e.to_string())?;
    moved.aim(fixed(direction)).map_err(|e| e.to_string())?;
    moved.move_to(fixed(location)).map_err(|e| e.to_string())?;
    let world = ancestors.apply(local);
    if world.iter().any(|c| c.abs() >= 32767.0) {
        return Ok(());
    }
    let b = bracket_placed(&T::CONTRACT, target, ancestors, world);
    within_bracket(&moved, target, &b, point_from_f64(world))
        .map(|_| ())
        .map_err(|e| format!("{}: {e}", T::NAME))
}

/// A light, its placement, a new direction (of length 2^-12 to 2^14 world units, so from a few
/// significant bits to 24) and a new world location, as the bits the fixed-point calls take;
/// the target light (the one they name, in f32 exactly); and a point near the target.
#[allow(clippy::type_complexity)]
fn moved() -> impl Strategy<Value = (SpotLight, SpotLight, Affine, [i32; 3], [i32; 3], [f64; 3])> {
    (light(), ancestors(), unit_vector(), -12i32..15, location())
        .prop_filter_map(
            "the new location is outside the point format in the light's frame",
            |(light, ancestors, d, k, world)| {
                let scale = 65536.0 * 2f64.powi(k);
                let direction = d.map(|c| f32_exact((c * scale).round() as i64));
                let local = local_point(&ancestors, widen(world));
                if direction == [0; 3] || local.iter().any(|c| c.abs() >= 32767.0) {
                    return None;
                }
                let location = local.map(|c| f32_exact((c * 65536.0).round() as i64));
                let target = SpotLight {
                    direction: to_f32(direction),
                    location: to_f32(location),
                    ..light
                };
                target.validate().ok()?;
                Light::<Fast>::compile_placed(&target, &ancestors).ok()?;
                Some((light, target, ancestors, direction, location))
            },
        )
        .prop_flat_map(|(light, target, ancestors, direction, location)| {
            let stretch = frobenius(ancestors.linear.map(widen));
            (
                Just(light),
                Just(target),
                Just(ancestors),
                Just(direction),
                Just(location),
                point_near(target, PLACED_REACH / stretch),
            )
        })
}

proptest! {
    #![proptest_config(testkit::config())]

    #[test]
    fn reaimed_and_moved_lights_are_within_the_contract(
        (light, target, a, direction, location, p) in moved()
    ) {
        moved_within_contract::<Fast>(&light, &target, &a, direction, location, p)
            .map_err(TestCaseError::fail)?;
        moved_within_contract::<Precise>(&light, &target, &a, direction, location, p)
            .map_err(TestCaseError::fail)?;
    }

    /// Without a transform, moving in fixed point is moving from f32, bit for bit (the location
    /// is exact either way).
    #[test]
    fn unplaced_moves_are_exact(light in light(), bits in prop::array::uniform3(any::<i32>())) {
        let bits = bits.map(|b| f32_exact(b as i64));
        unplaced_move::<Fast>(&light, bits);
        unplaced_move::<Precise>(&light, bits);
    }
}

fn unplaced_move<T: Tier>(light: &SpotLight, bits: [i32; 3]) {
    let Ok(compiled) = Light::<T>::compile(light) else {
        return;
    };
    let (mut fixed_move, mut f32_move) = (compiled, compiled);
    fixed_move.move_to(fixed(bits)).unwrap();
    f32_move.set_location(to_f32(bits)).unwrap();
    assert_eq!(fixed_move, f32_move, "{}: {bits:?}", T::NAME);
}

/// Placements: none, a rotation with a uniform scale (folded into the light), a non-uniform
/// scale under a rotation (the light's local frame).
fn placements() -> [Affine; 3] {
    let turn = Affine::rotation([1.0, 2.0, -0.5], 0.7);
    [
        Affine::IDENTITY,
        Affine::translation([3.0, -1.0, 2.0])
            .then_apply(&turn)
            .then_apply(&Affine::scale([1.5; 3])),
        Affine::translation([-2.0, 0.5, 1.0])
            .then_apply(&turn)
            .then_apply(&Affine::scale([0.25, 3.0, 1.0])),
    ]
}

/// Directions at the extremes: along each axis at one step, at 1 and at the format's largest
/// magnitude; one step off an axis; and the format's corners.
fn extreme_directions() -> Vec<[i32; 3]> {
    let mut out = Vec::new();
    for axis in 0..3 {
        for m in [1, -1, 1 << 16, -(1 << 16), i32::MAX, i32::MIN] {
            let mut d = [0; 3];
            d[axis] = m;
            out.push(d);
        }
    }
    out.extend([
        [1, 1, 0],
        [1, -1, 1],
        [i32::MAX, 1, 0],
        [1, 0, i32::MIN],
        [i32::MIN, i32::MIN, i32::MIN],
        [i32::MAX, i32::MIN, i32::MAX],
        [3, -(1 << 30), 7],
    ]);
    out
}

fn extremes<T: Tier>() {
    let light = SpotLight {
        location: [0.5, -1.0, 2.0],
        beam_width: 0.05,
        cut_off_angle: 0.3,
        attenuation: [1.0, 0.2, 0.05],
        radius: 40.0,
        ..SpotLight::VRML97
    };
    let mut checked = 0;
    for a in placements() {
        for direction in extreme_directions() {
            let target = SpotLight {
                direction: to_f32(direction),
                ..light
            };
            // Points at angles around both edges and on the axis, at several distances.
            for theta in [0.0, 0.04, 0.05, 0.06, 0.29, 0.3, 0.31, 0.5] {
                for phi in [0.0, 1.0, 2.5, 4.0] {
                    for distance in [0.01, 1.0, 7.0, 39.0] {
                        let p = point_at(&target, theta, phi, distance);
                        let location = light.location.map(|c| (c * 65536.0) as i32);
                        moved_within_contract::<T>(&light, &target, &a, direction, location, p)
                            .unwrap_or_else(|e| panic!("{direction:?} under {a:?}: {e}"));
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked >= 9_000, "{checked}");
    // Along an axis without a transform the fixed-point axis is the exact one: the light is the
    // one compiled with that direction, bit for bit.
    for direction in extreme_directions().into_iter().take(18) {
        if direction
            .iter()
            .any(|c| c.unsigned_abs() == i32::MAX as u32)
            && T::OPERAND_BITS > 14
        {
            // 2^31 − 1 is no power of two: within one step of Q30 (tier/offset/aim.rs tests it).
            continue;
        }
        let mut aimed = Light::<T>::compile(&light).unwrap();
        aimed.aim(fixed(direction)).unwrap();
        let compiled = Light::<T>::compile(&SpotLight {
            direction: to_f32(direction),
            ..light
        })
        .unwrap();
        assert_eq!(aimed, compiled, "{}: {direction:?}", T::NAME);
    }
}

#[test]
fn extreme_directions_are_within_the_contract() {
    extremes::<Fast>();
    extremes::<Precise>();
}

fn zero_refused<T: Tier>() {
    for a in placements() {
        let light = Light::<T>::compile_placed(&SpotLight::VRML97, &a).unwrap();
        let expected = { light }.set_direction([0.0; 3]).unwrap_err();
        let mut aimed = light;
        assert_eq!(aimed.aim(fixed([0; 3])), Err(expected), "{}", T::NAME);
        assert_eq!(aimed, light, "{}: a refused aim changed the light", T::NAME);
        // A refused move leaves it too, with the error compiling gives (the same component).
        let far = Affine::translation([1073741000.0, 0.0, 0.0]).then_apply(&a);
        let mut light = Light::<T>::compile_placed(&SpotLight::VRML97, &far).unwrap();
        let before = light;
        let location = [32767, 0, 0].map(|c| c << 16);
        let f32_error = { light }.set_location(to_f32(location)).unwrap_err();
        let error = light.move_to(fixed(location)).unwrap_err();
        match (error, f32_error) {
            (
                CompileError::LocationOutOfRange { component, value },
                CompileError::LocationOutOfRange {
                    component: c,
                    value: v,
                },
            ) => {
                assert_eq!(component, c);
                assert!((value - v).abs() <= 1e-9 * v.abs(), "{value} {v}");
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(
            light,
            before,
            "{}: a refused move changed the light",
            T::NAME
        );
    }
}

#[test]
fn a_zero_direction_and_a_far_location_are_refused_as_compiling_refuses_them() {
    zero_refused::<Fast>();
    zero_refused::<Precise>();
}
