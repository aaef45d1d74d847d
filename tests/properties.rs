//! Property tests: every tier and float backend against the f64 reference, within its
//! contract's bracket.
//!
//! The strategies and the one configuration are the test kit's (`testkit::strategies`): 10 000
//! cases per property (`PROPTEST_CASES` to change it); failing inputs are kept in
//! `proptest-regressions/tests/properties.txt` and replayed first.

use proptest::prelude::*;
use spotlight::float::{LibmLight, MicromathLight};
use spotlight::point_on_line;
use spotlight::{
    fast::Fast, point_from_f64, point_to_f64, precise::Precise, reference, Affine, Evaluate, Light,
    Point, SpotLight, Tier,
};
use std::f64::consts::PI;

use testkit::contract::{bracket_placed, within_bracket, within_contract};
use testkit::geometry::point_at;
use testkit::strategies::{
    ancestors, light, light_and_point, line_near, location, log_uniform, placed_light_and_point,
    row_near, unit_vector, wide_ramp,
};

fn world_contract<E: Evaluate>(light: &SpotLight, p: [f64; 3]) -> Result<(), TestCaseError> {
    let compiled = E::compile_placed(light, &Affine::IDENTITY).expect("a valid light compiles");
    within_contract(&compiled, light, &Affine::IDENTITY, p).map_err(TestCaseError::fail)
}

fn placed_contract<E: Evaluate>(
    light: &SpotLight,
    ancestors: &Affine,
    local: [f64; 3],
) -> Result<(), TestCaseError> {
    let compiled = E::compile_placed(light, ancestors).expect("compiles");
    let world = ancestors.apply(local);
    // Points that the transform carries out of the point format are skipped.
    prop_assume!(world.iter().all(|c| c.abs() < 32767.0));
    // The bracket built apart from `Affine::to_local` and `Affine::inverse`.
    let b = bracket_placed(&E::CONTRACT, light, ancestors, world);
    within_bracket(&compiled, light, &b, point_from_f64(world))
        .map(|_| ())
        .map_err(TestCaseError::fail)
}

proptest! {
    #![proptest_config(testkit::config())]

    #[test]
    fn fast_within_contract((light, p) in light_and_point(1e4)) {
        world_contract::<Light<Fast>>(&light, p)?;
    }

    #[test]
    fn precise_within_contract((light, p) in light_and_point(1e4)) {
        world_contract::<Light<Precise>>(&light, p)?;
    }

    #[test]
    fn f32_within_contract((light, p) in light_and_point(1e4)) {
        world_contract::<LibmLight>(&light, p)?;
    }

    #[test]
    fn micromath_within_contract((light, p) in light_and_point(1e4)) {
        world_contract::<MicromathLight>(&light, p)?;
    }

    #[test]
    fn placed_lights_within_contract((light, a, p) in placed_light_and_point()) {
        placed_contract::<Light<Fast>>(&light, &a, p)?;
        placed_contract::<Light<Precise>>(&light, &a, p)?;
        placed_contract::<LibmLight>(&light, &a, p)?;
        placed_contract::<MicromathLight>(&light, &a, p)?;
    }

    #[test]
    fn reaiming_equals_compiling(
        light in light(),
        a in ancestors(),
        (d, _) in (unit_vector(), Just(())),
        location in location(),
    ) {
        let direction = d.map(|c| c as f32);
        prop_assume!(spotlight::SpotLight { direction, ..light }.validate().is_ok());
        reaim::<Light<Fast>>(&light, &a, direction, location)?;
        reaim::<Light<Precise>>(&light, &a, direction, location)?;
        reaim::<LibmLight>(&light, &a, direction, location)?;
        reaim::<MicromathLight>(&light, &a, direction, location)?;
    }

    /// The reference is monotone: non-increasing in angle at any distance, and in distance at
    /// any angle.
    #[test]
    fn reference_is_monotone(light in light(), t1 in 0.0..PI, t2 in 0.0..PI, d1 in 0.0..1e4f64, d2 in 0.0..1e4f64) {
        let (ta, tb) = (t1.min(t2), t1.max(t2));
        let (da, db) = (d1.min(d2), d1.max(d2));
        prop_assert!(reference::spot_at_angle(&light, tb) <= reference::spot_at_angle(&light, ta));
        prop_assert!(
            reference::attenuation_at_distance(&light, db)
                <= reference::attenuation_at_distance(&light, da)
        );
    }

    /// In angle, each tier and the `f32` backend is monotone to within one output step where
    /// its angle error moves the spot factor by less than half a step (micromath's is not: see
    /// `testkit::fuzz::MONOTONE`).
    #[test]
    fn tiers_are_monotone_in_angle(
        (coarse, fine) in (wide_ramp(0.1), wide_ramp(2e-3)),
        angles in (0.0..PI, 0.0..PI),
        phi in 0.0..2.0 * PI,
        distance in log_uniform(1e-2, 100.0),
    ) {
        angle_monotone::<Light<Fast>>(&coarse, angles, phi, distance)?;
        angle_monotone::<Light<Precise>>(&fine, angles, phi, distance)?;
        angle_monotone::<LibmLight>(&fine, angles, phi, distance)?;
    }

    /// Along any ray from the apex whose points are exact in the point format, each tier's
    /// attenuation never increases with distance.
    #[test]
    fn tier_attenuation_is_monotone_in_distance(
        light in light(),
        step in prop::array::uniform3(-64i32..64),
        k in 1i64..20_000,
    ) {
        prop_assume!(step != [0, 0, 0]);
        let located = SpotLight {
            location: light.location.map(|c| (c * 256.0).round() / 256.0),
            ..light
        };
        ray_monotone::<Light<Fast>>(&located, step, k)?;
        ray_monotone::<Light<Precise>>(&located, step, k)?;
        ray_monotone::<LibmLight>(&located, step, k)?;
        ray_monotone::<MicromathLight>(&located, step, k)?;
    }
}

/// Every point `along` lights is within the contract's bracket at that point (the points of a
/// row are exact in the point format, so the bracket is centred on them).
fn line_within_contract<T: Tier>(
    light: &SpotLight,
    (start, step, n): (Point, Point, usize),
) -> Result<(), TestCaseError> {
    let compiled = Light::<T>::compile(light).expect("a valid light compiles");
    let mut out = vec![spotlight::Level::<T>::ZERO; n];
    compiled.along(start, step, &mut out);
    let q = T::CONTRACT.output_step;
    for (t, got) in out.iter().enumerate() {
        let p = point_to_f64(point_on_line(start, step, t));
        let b = T::CONTRACT.bracket(light, p);
        let value = got.to_f64();
        prop_assert!(
            (0.0..=1.0).contains(&value) && b.light.admits(value, q),
            "{}: t = {} at {:?}: {} outside [{}, {}] ± q (at gives {})",
            T::NAME,
            t,
            p,
            value,
            b.light.lo,
            b.light.hi,
            compiled.at(point_on_line(start, step, t)).to_f64()
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(testkit::config())]

    #[test]
    fn lines_within_the_contract(
        (light, line) in light().prop_flat_map(|l| (Just(l), line_near(l))),
    ) {
        line_within_contract::<Fast>(&light, line)?;
        line_within_contract::<Precise>(&light, line)?;
    }

    /// Rows of 1–1 024 points: across the cone, along its axis, tangent to its edge, through
    /// the apex and at the edge of the point range.
    #[test]
    fn rows_within_the_contract(
        (light, line) in light().prop_flat_map(|l| (Just(l), row_near(l))),
    ) {
        line_within_contract::<Fast>(&light, line)?;
        line_within_contract::<Precise>(&light, line)?;
    }

    /// Cones within the screen's margin (2⁻⁸ rad) of π/2, attenuated or not: the cone a row's
    /// walk certifies dark runs by is then not convex, so those rows settle only their lit
    /// runs. Rows of every kind within the contract.
    #[test]
    fn rows_of_cones_reaching_a_half_space_within_the_contract(
        (light, line) in (light(), 0.0..(1.0 / 256.0), 0.0..1.0f64, any::<bool>())
            .prop_map(|(light, below, beam, attenuates)| {
                let cut = std::f64::consts::FRAC_PI_2 - below;
                SpotLight {
                    cut_off_angle: cut as f32,
                    beam_width: (beam * cut) as f32,
                    attenuation: if attenuates { light.attenuation } else { [1.0, 0.0, 0.0] },
                    ..light
                }
            })
            .prop_flat_map(|l| (Just(l), row_near(l))),
    ) {
        line_within_contract::<Fast>(&light, line)?;
        line_within_contract::<Precise>(&light, line)?;
    }
}

/// The largest |output − reference| over the points of `rows` rows drawn as
/// `rows_within_the_contract` draws them, where the reference's light is in (0, 1) and its
/// bracket narrower than one output step (inside the beam, away from its edges), by `along`
/// and by `at`; both within the contract's q + the bracket's width there.
fn row_and_point_errors<T: Tier>(rows: usize) -> (f64, f64) {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = light().prop_flat_map(|l| (Just(l), row_near(l)));
    let (mut row_worst, mut at_worst) = (0.0f64, 0.0f64);
    for _ in 0..rows {
        let (light, (start, step, n)) = strategy.new_tree(&mut runner).unwrap().current();
        let compiled = Light::<T>::compile(&light).unwrap();
        let mut out = vec![spotlight::Level::<T>::ZERO; n];
        compiled.along(start, step, &mut out);
        for (t, got) in out.iter().enumerate() {
            let p = point_on_line(start, step, t);
            let x = point_to_f64(p);
            let b = T::CONTRACT.bracket(&light, x);
            let exact = reference::light_arriving(&light, x);
            if exact <= 0.0 || exact >= 1.0 || b.light.hi - b.light.lo >= T::CONTRACT.output_step {
                continue;
            }
            row_worst = row_worst.max((got.to_f64() - exact).abs());
            at_worst = at_worst.max((compiled.at(p).to_f64() - exact).abs());
        }
    }
    (row_worst, at_worst)
}

/// Inside the beam, rows are as close to the reference as points are (within the contract's q
/// and the bracket's width): printed, as the README's accuracy column reports them.
#[test]
fn rows_are_as_close_as_points_inside_the_beam() {
    let rows = testkit::strategies::cases() as usize / 10;
    for (name, q, (row, at)) in [
        (
            "fast",
            Fast::CONTRACT.output_step,
            row_and_point_errors::<Fast>(rows),
        ),
        (
            "precise",
            Precise::CONTRACT.output_step,
            row_and_point_errors::<Precise>(rows),
        ),
    ] {
        println!("{name}: inside the beam, |along − reference| ≤ {row:e} ({:.3} q), |at − reference| ≤ {at:e} ({:.3} q)", row / q, at / q);
        assert!(row <= 2.0 * q && at <= 2.0 * q, "{name}: {row} {at}");
    }
}

/// Spot factors at two points the same distance from the apex: the one the reference puts at
/// the larger angle is never brighter by more than one output step.
fn angle_monotone<E: Evaluate>(
    light: &SpotLight,
    angles: (f64, f64),
    phi: f64,
    distance: f64,
) -> Result<(), TestCaseError> {
    let compiled = E::compile_placed(light, &Affine::IDENTITY).unwrap();
    let p = |theta: f64| point_from_f64(point_at(light, theta, phi, distance));
    let (a, b) = (p(angles.0), p(angles.1));
    let angle = |q| reference::geometry(light, point_to_f64(q)).angle;
    let (near, far) = if angle(a) <= angle(b) { (a, b) } else { (b, a) };
    let q = E::CONTRACT.output_step;
    prop_assert!(
        E::to_f64(compiled.spot(far)) <= E::to_f64(compiled.spot(near)) + q,
        "{} spot rose with the angle",
        E::NAME
    );
    Ok(())
}

fn reaim<E: Evaluate>(
    light: &SpotLight,
    a: &Affine,
    direction: [f32; 3],
    location: [f32; 3],
) -> Result<(), TestCaseError> {
    let mut moved = E::compile_placed(light, a).unwrap();
    moved.set_direction(direction).unwrap();
    let expected = E::compile_placed(
        &SpotLight {
            direction,
            ..*light
        },
        a,
    )
    .unwrap();
    prop_assert_eq!(moved, expected);
    moved.set_location(location).unwrap();
    let expected = E::compile_placed(
        &SpotLight {
            direction,
            location,
            ..*light
        },
        a,
    )
    .unwrap();
    prop_assert_eq!(moved, expected);
    Ok(())
}

/// Points location + j·step·2⁻⁸ for j = k, k + 1 (exact in the point format, collinear with the
/// apex) never gain attenuation.
fn ray_monotone<E: Evaluate>(
    light: &SpotLight,
    step: [i32; 3],
    k: i64,
) -> Result<(), TestCaseError> {
    let compiled = E::compile_placed(light, &Affine::IDENTITY).unwrap();
    let at = |j: i64| {
        let p: [f64; 3] =
            std::array::from_fn(|i| light.location[i] as f64 + (j * step[i] as i64) as f64 / 256.0);
        point_from_f64(p)
    };
    let (near, far) = (at(k), at(k + 1));
    prop_assume!(point_to_f64(far).iter().all(|c| c.abs() < 32767.0));
    prop_assert!(
        compiled.attenuation(far) <= compiled.attenuation(near),
        "{} attenuation rose along a ray",
        E::NAME
    );
    Ok(())
}

/// A row along a ray from the apex (exact points: the location on a 2⁻⁸ grid, the step a
/// multiple of 2⁻⁸): the angle is the same at every point and the distance grows, so `along`
/// never brightens by more than one output step from one point to the next (for ramps wide
/// enough that the tier's angle error moves the spot factor by less than half a step).
fn row_from_the_apex<T: Tier>(
    light: &SpotLight,
    step: [i32; 3],
    first: i64,
    n: usize,
) -> Result<(), TestCaseError> {
    let located = SpotLight {
        location: light.location.map(|c| (c * 256.0).round() / 256.0),
        ..*light
    };
    let compiled = Light::<T>::compile(&located).unwrap();
    let point = |j: i64| -> [f64; 3] {
        std::array::from_fn(|i| located.location[i] as f64 + (j * step[i] as i64) as f64 / 256.0)
    };
    prop_assume!(point(first + n as i64).iter().all(|c| c.abs() < 32767.0));
    let start = point_from_f64(point(first));
    let step = point_from_f64(step.map(|c| c as f64 / 256.0));
    let mut out = vec![spotlight::Level::<T>::ZERO; n];
    compiled.along(start, step, &mut out);
    let q = T::CONTRACT.output_step;
    for t in 1..n {
        prop_assert!(
            out[t].to_f64() <= out[t - 1].to_f64() + q,
            "{}: along rose from the apex at t = {} ({} after {})",
            T::NAME,
            t,
            out[t].to_f64(),
            out[t - 1].to_f64()
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(testkit::config())]

    #[test]
    fn rows_from_the_apex_do_not_brighten(
        (coarse, fine) in (wide_ramp(0.1), wide_ramp(2e-3)),
        step in prop::array::uniform3(-64i32..64),
        first in 1i64..20_000,
        n in 1usize..300,
    ) {
        prop_assume!(step != [0, 0, 0]);
        row_from_the_apex::<Fast>(&coarse, step, first, n)?;
        row_from_the_apex::<Precise>(&fine, step, first, n)?;
    }
}

/// A light whose axis passes through points of the format: its location on a 2⁻⁸ grid and an
/// integer direction, with a cone from the narrowest valid cutOffAngle (the least subnormal
/// `f32`) to π/2, hard or with a ramp, unattenuated and reaching far.
fn axis_light() -> impl Strategy<Value = SpotLight> {
    let cut_off = prop_oneof![
        log_uniform(1.4e-45, 1e-3),
        log_uniform(1e-3, std::f64::consts::FRAC_PI_2),
    ]
    .prop_map(|c| (c as f32).max(f32::from_bits(1)));
    (
        cut_off,
        0.0..1.5f64,
        prop::array::uniform3(-4000i32..4000),
        prop::array::uniform3(-20i32..=20),
        0.5..=1.0f32,
    )
        .prop_filter_map("a zero direction", |(cut, beam, grid, d, intensity)| {
            (d != [0; 3]).then(|| SpotLight {
                cut_off_angle: cut,
                // From 0 (a ramp from the axis) to past cutOffAngle (a hard edge).
                beam_width: (beam * cut as f64).min(std::f64::consts::FRAC_PI_2) as f32,
                location: grid.map(|g| g as f32 / 256.0),
                direction: d.map(|c| c as f32),
                intensity,
                radius: 1e30,
                ..SpotLight::VRML97
            })
        })
        .prop_filter("a valid light", |l| l.validate().is_ok())
}

/// The point `k` directions along the axis (exact in the point format) gets light, however
/// narrow the cone.
fn axis_lit<E: Evaluate>(light: &SpotLight, k: i32) -> Result<(), TestCaseError> {
    let compiled = E::compile_placed(light, &Affine::IDENTITY).unwrap();
    let p: [f64; 3] =
        std::array::from_fn(|i| light.location[i] as f64 + k as f64 * light.direction[i] as f64);
    prop_assume!(p.iter().all(|c| c.abs() < 32767.0));
    let level = E::to_f64(compiled.at(point_from_f64(p)));
    prop_assert!(level > 0.0, "{}: dark on the axis at {p:?}", E::NAME);
    Ok(())
}

proptest! {
    #![proptest_config(testkit::config())]

    #[test]
    fn narrow_cones_stay_lit_on_their_axis(light in axis_light(), k in 1i32..400) {
        axis_lit::<Light<Fast>>(&light, k)?;
        axis_lit::<Light<Precise>>(&light, k)?;
        axis_lit::<LibmLight>(&light, k)?;
        axis_lit::<MicromathLight>(&light, k)?;
    }
}

/// A white light's colour is its level in each channel (it multiplies nothing), and a dark
/// point is black whatever the colour.
fn white_is_the_level<T: Tier>(light: &SpotLight, p: [f64; 3]) -> Result<(), TestCaseError> {
    let white = SpotLight {
        color: [1.0; 3],
        ..*light
    };
    let compiled = Light::<T>::compile(&white).unwrap();
    let p = point_from_f64(p);
    prop_assert_eq!(compiled.color(p), [compiled.at(p); 3], "{}", T::NAME);
    let tinted = Light::<T>::compile(light).unwrap();
    if tinted.at(p) == spotlight::Level::ZERO {
        prop_assert_eq!(tinted.color(p), [spotlight::Level::ZERO; 3], "{}", T::NAME);
    }
    Ok(())
}

proptest! {
    #![proptest_config(testkit::config())]

    #[test]
    fn a_white_lights_colour_is_its_level((light, p) in light_and_point(1e4)) {
        white_is_the_level::<Fast>(&light, p)?;
        white_is_the_level::<Precise>(&light, p)?;
    }
}

/// The one configuration finds this file's committed regressions (a failure it saves goes to
/// the same file).
#[test]
fn regressions_are_found() {
    let file = testkit::strategies::Regressions::file(file!());
    let text = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{file}: {e}"));
    assert!(
        text.lines().any(|l| l.starts_with("cc ")),
        "{file}: no seed"
    );
}
