//! Property tests: every tier and float backend against the f64 reference, within its
//! contract's bracket.
//!
//! 10 000 cases per property (more with `PROPTEST_CASES`). Failing inputs are kept in
//! `tests/properties.proptest-regressions` and replayed first.

use proptest::prelude::*;
use spotlight::float::{MicromathLight, F32};
use spotlight::format::point_on_line;
use spotlight::{
    fast::Fast, point_from_f64, point_to_f64, precise::Precise, reference, Affine, Evaluate, Light,
    Point, SpotLight, Tier,
};
use std::f64::consts::{FRAC_PI_2, PI};

mod common;
use common::{basis, unit};

// The harness and the common helpers both load the benchmark scenes (`benches/mcu/src/scenes.rs`).
#[allow(clippy::duplicate_mod)]
#[path = "../fuzz/harness.rs"]
mod harness;

const CASES: u32 = 10_000;

/// log-uniform in [lo, hi].
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

/// Cones from 1e-3 rad to π/2, penumbras from 1e-4 rad to the whole cone, and hard edges.
fn angles() -> impl Strategy<Value = (f32, f32)> {
    prop_oneof![
        // A ramp: beamWidth = cutOffAngle − penumbra.
        log_uniform(1e-3, FRAC_PI_2).prop_flat_map(|cut| {
            log_uniform(1e-4, 0.999 * cut).prop_map(move |pen| ((cut - pen) as f32, cut as f32))
        }),
        // A hard edge: beamWidth ≥ cutOffAngle.
        (log_uniform(1e-3, FRAC_PI_2), 0.0..1.0f64).prop_map(|(cut, t)| {
            let beam = cut + t * (FRAC_PI_2 - cut);
            (beam as f32, cut as f32)
        }),
        Just((spotlight::HALF_PI_F32, spotlight::HALF_PI_F32)),
    ]
}

fn coefficient() -> impl Strategy<Value = f32> {
    prop_oneof![
        Just(0.0f32),
        Just(1.0f32),
        log_uniform(1e-6, 1e6).prop_map(|c| c as f32)
    ]
}

fn unit_vector() -> impl Strategy<Value = [f64; 3]> {
    (-1.0..1.0f64, 0.0..2.0 * PI).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).sqrt();
        [r * phi.cos(), r * phi.sin(), z]
    })
}

fn light() -> impl Strategy<Value = SpotLight> {
    (
        angles(),
        prop::array::uniform3(-100.0..100.0f32),
        (unit_vector(), -30i32..30),
        prop_oneof![log_uniform(1e-2, 1e4).prop_map(|r| r as f32), Just(1e30f32)],
        prop::array::uniform3(coefficient()),
        (
            0.0..=1.0f32,
            prop::array::uniform3(0.0..=1.0f32),
            prop::bool::weighted(0.95),
        ),
    )
        .prop_map(
            |((beam, cut), location, (d, exp), radius, attenuation, (intensity, color, on))| {
                let scale = 10f64.powi(exp);
                SpotLight {
                    beam_width: beam,
                    cut_off_angle: cut,
                    location,
                    direction: d.map(|c| (c * scale) as f32),
                    radius,
                    attenuation,
                    intensity,
                    color,
                    on,
                    ..SpotLight::VRML97
                }
            },
        )
        .prop_filter("direction rounds to zero", |l| l.validate().is_ok())
}

/// A point near `light`: at an angle from its axis drawn densest around the cone's edges, and at
/// a distance from 1e-4 to beyond the radius (at most 1.5 × `reach`).
fn point_near(light: SpotLight, reach: f64) -> impl Strategy<Value = [f64; 3]> {
    let (beam, cut) = (light.beam_width as f64, light.cut_off_angle as f64);
    let radius = (light.radius as f64).min(reach);
    (
        prop_oneof![
            0.0..PI,
            (beam.min(cut) - 1e-3).max(0.0)..(cut + 1e-3),
            (cut - 1e-5).max(0.0)..(cut + 1e-5),
            (beam - 1e-5).max(0.0)..(beam + 1e-5),
        ],
        0.0..2.0 * PI,
        prop_oneof![log_uniform(1e-4, 1.5 * radius.max(1e-3)), Just(radius)],
    )
        .prop_map(move |(theta, phi, dist)| {
            let d = unit(light.direction.map(f64::from));
            let (e1, e2) = basis(d);
            let l = light.location.map(f64::from);
            let mut p = [0.0; 3];
            for i in 0..3 {
                p[i] = l[i]
                    + dist
                        * (theta.cos() * d[i]
                            + theta.sin() * (phi.cos() * e1[i] + phi.sin() * e2[i]));
            }
            p.map(|c| c.clamp(-32767.0, 32767.0))
        })
}

fn light_and_point(reach: f64) -> impl Strategy<Value = (SpotLight, [f64; 3])> {
    light().prop_flat_map(move |l| (Just(l), point_near(l, reach)))
}

fn world_contract<E: Evaluate>(light: &SpotLight, p: [f64; 3]) -> Result<(), TestCaseError> {
    let compiled = E::compile_placed(light, &Affine::IDENTITY).expect("a valid light compiles");
    harness::within_contract(&compiled, light, &Affine::IDENTITY, p).map_err(TestCaseError::fail)
}

/// A composed ancestor transform: translation · rotation · scale (uniform or not).
fn ancestors() -> impl Strategy<Value = Affine> {
    (
        prop::array::uniform3(-50.0..50.0f32),
        (prop::array::uniform3(-1.0..1.0f32), -PI..PI),
        prop_oneof![
            (0.25..4.0f32).prop_map(|s| [s, s, s]),
            prop::array::uniform3(0.25..4.0f32),
        ],
    )
        .prop_map(|(t, (axis, angle), s)| {
            Affine::translation(t)
                .then_apply(&Affine::rotation(axis, angle as f32))
                .then_apply(&Affine::scale(s))
        })
}

fn placed_contract<E: Evaluate>(
    light: &SpotLight,
    ancestors: &Affine,
    local: [f64; 3],
) -> Result<(), TestCaseError> {
    let compiled = E::compile_placed(light, ancestors).expect("compiles");
    let world = ancestors.apply(local);
    prop_assume!(world.iter().all(|c| c.abs() < 32767.0));
    harness::within_contract(&compiled, light, ancestors, world).map_err(TestCaseError::fail)
}

fn config() -> ProptestConfig {
    ProptestConfig {
        // PROPTEST_CASES raises the count for a deeper search.
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(CASES),
        failure_persistence: Some(Box::new(
            proptest::test_runner::FileFailurePersistence::WithSource("proptest-regressions"),
        )),
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config())]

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
        world_contract::<F32>(&light, p)?;
    }

    #[test]
    fn micromath_within_contract((light, p) in light_and_point(1e4)) {
        world_contract::<MicromathLight>(&light, p)?;
    }

    #[test]
    fn placed_lights_within_contract((light, p) in light_and_point(3e3), a in ancestors()) {
        placed_contract::<Light<Fast>>(&light, &a, p)?;
        placed_contract::<Light<Precise>>(&light, &a, p)?;
        placed_contract::<F32>(&light, &a, p)?;
        placed_contract::<MicromathLight>(&light, &a, p)?;
    }

    #[test]
    fn reaiming_equals_compiling(
        light in light(),
        a in ancestors(),
        (d, _) in (unit_vector(), Just(())),
        location in prop::array::uniform3(-100.0..100.0f32),
    ) {
        let direction = d.map(|c| c as f32);
        prop_assume!(spotlight::SpotLight { direction, ..light }.validate().is_ok());
        reaim::<Light<Fast>>(&light, &a, direction, location)?;
        reaim::<Light<Precise>>(&light, &a, direction, location)?;
        reaim::<F32>(&light, &a, direction, location)?;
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
    /// `harness::MONOTONE`).
    #[test]
    fn tiers_are_monotone_in_angle(
        (coarse, fine) in (wide_ramp(0.1), wide_ramp(2e-3)),
        angles in (0.0..PI, 0.0..PI),
        phi in 0.0..2.0 * PI,
        distance in log_uniform(1e-2, 100.0),
    ) {
        angle_monotone::<Light<Fast>>(&coarse, angles, phi, distance)?;
        angle_monotone::<Light<Precise>>(&fine, angles, phi, distance)?;
        angle_monotone::<F32>(&fine, angles, phi, distance)?;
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
        ray_monotone::<F32>(&located, step, k)?;
        ray_monotone::<MicromathLight>(&located, step, k)?;
    }
}

/// A line near `light`: from a point around it, with a step from tiny to beyond one world unit
/// (the stepped path's limit), of up to 300 points; some run through the apex, some leave the
/// point format.
fn line_near(light: SpotLight) -> impl Strategy<Value = (Point, Point, usize)> {
    let step = prop_oneof![log_uniform(1e-4, 0.9), log_uniform(0.9, 3e4), Just(0.5),];
    (
        point_near(light, 1e3),
        unit_vector(),
        step,
        prop::bool::weighted(0.2),
        0usize..300,
    )
        .prop_map(move |(p, u, length, through_apex, n)| {
            let step = point_from_f64(u.map(|c| c * length));
            let start = if through_apex {
                // Start before the apex, so that the line passes next to it.
                let l = light.location.map(f64::from);
                point_from_f64([0, 1, 2].map(|i| l[i] - u[i] * length * (n / 2) as f64))
            } else {
                point_from_f64(p)
            };
            (start, step, n)
        })
}

/// `light_line` gives what `light` gives at each point of the line.
fn line_equals_points<T: Tier>(
    light: &SpotLight,
    (start, step, n): (Point, Point, usize),
) -> Result<(), TestCaseError> {
    let compiled = Light::<T>::compile(light).expect("a valid light compiles");
    let mut out = vec![T::level(0); n];
    compiled.light_line(start, step, &mut out);
    for (t, got) in out.iter().enumerate() {
        let p = point_on_line(start, step, t);
        prop_assert_eq!(
            *got,
            compiled.light(p),
            "t = {} at {:?}",
            t,
            point_to_f64(p)
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: CASES / 10, ..config() })]

    #[test]
    fn lines_equal_points(
        (light, line) in light().prop_flat_map(|l| (Just(l), line_near(l))),
    ) {
        line_equals_points::<Fast>(&light, line)?;
        line_equals_points::<Precise>(&light, line)?;
    }
}

/// Lights whose ramp is wide enough that each tier's angle error moves the spot factor by less
/// than half an output step: 0.1 rad for `fast`, 2e-3 rad for `precise`.
fn wide_ramp(min_penumbra: f64) -> impl Strategy<Value = SpotLight> {
    (light(), 0.2..FRAC_PI_2, 0.0..1.0f64).prop_map(move |(l, cut, t)| {
        let pen = min_penumbra + t * (cut - min_penumbra) * 0.99;
        SpotLight {
            cut_off_angle: cut as f32,
            beam_width: (cut - pen.min(cut * 0.99)) as f32,
            ..l
        }
    })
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
    let p = |theta: f64| {
        let (e1, e2) = basis(unit(light.direction.map(f64::from)));
        let d = unit(light.direction.map(f64::from));
        let l = light.location.map(f64::from);
        point_from_f64(std::array::from_fn(|i| {
            l[i] + distance
                * (theta.cos() * d[i] + theta.sin() * (phi.cos() * e1[i] + phi.sin() * e2[i]))
        }))
    };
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
