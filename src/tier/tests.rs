//! The tiers' compiled lights, tested: the screen against the kernel, and rows (`along`)
//! against points.
//!
//! The strategies are this file's own (they use the crate's types and the screen's margin,
//! which the test kit cannot see: it links another instance of this crate); the point geometry
//! ([`point_at_angle`]), `log_uniform` and the one configuration ([`config`]: `PROPTEST_CASES`
//! cases, 10 000 by default, failures kept in `proptest-regressions/tier/tests.txt`) are the
//! kit's. The rows over the bench grid: each point of each row visited once with its per-point
//! value, never more looks than points; and the half-space certificates.

extern crate std;
use super::*;
use crate::math::HALF_PI;
use crate::{fast::Fast, format, precise::Precise};
use core::f64::consts::PI;
use proptest::prelude::*;
use testkit::geometry::point_at_angle;
use testkit::strategies::{config, log_uniform};

/// A light whose cone, radius and attenuation put every threshold of the screen in play.
fn light() -> impl Strategy<Value = SpotLight> {
    (
        log_uniform(1e-3, HALF_PI),
        0.0..1.2f64,
        prop::array::uniform3(-200.0..200.0f32),
        prop::array::uniform3(-1.0..1.0f32),
        prop_oneof![log_uniform(0.1, 1e4).prop_map(|r| r as f32), Just(1e30)],
        prop_oneof![
            Just([1.0, 0.0, 0.0]),
            Just([0.0, 0.0, 0.0]),
            Just([1.0, 0.1, 0.01])
        ],
    )
        .prop_map(
            |(cut, beam, location, direction, radius, attenuation)| SpotLight {
                cut_off_angle: cut as f32,
                beam_width: (beam * cut) as f32,
                location,
                direction,
                radius,
                attenuation,
                ..SpotLight::VRML97
            },
        )
        .prop_filter("a valid light", |l| l.validate().is_ok())
}

/// A point within twice the screen's margin of one of `light`'s thresholds (or anywhere).
fn point(light: SpotLight) -> impl Strategy<Value = Point> {
    let (cut, beam) = (light.cut_off_angle as f64, light.beam_width as f64);
    let radius = (light.radius as f64).min(3e4);
    let m = 2.0 * screen::MARGIN;
    (
        prop_oneof![
            0.0..PI,
            (cut - m).max(0.0)..cut + m,
            (beam - m).max(0.0)..beam + m,
        ],
        0.0..2.0 * PI,
        prop_oneof![
            log_uniform(1e-3, 2.0 * radius),
            radius * (1.0 - m)..radius * (1.0 + m),
        ],
    )
        .prop_map(move |(theta, phi, dist)| {
            format::point_from_f64(point_at_angle(
                math::widen(light.location),
                math::widen(light.direction),
                theta,
                phi,
                dist,
            ))
        })
}

/// The screen settles a point only where the kernel gives the same value.
fn screened_equals_kernel<T: Tier>(light: &SpotLight, p: Point) -> Result<(), TestCaseError> {
    let compiled = Light::<T>::compile(light).expect("a valid light compiles");
    prop_assert_eq!(compiled.light_frac(p), compiled.kernel_light_frac(p));
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn fast_screen_equals_kernel((light, p) in light().prop_flat_map(|l| (Just(l), point(l)))) {
        screened_equals_kernel::<Fast>(&light, p)?;
    }

    #[test]
    fn precise_screen_equals_kernel((light, p) in light().prop_flat_map(|l| (Just(l), point(l)))) {
        screened_equals_kernel::<Precise>(&light, p)?;
    }
}

/// What the row path gives point `t` of the row `start + t·step` of `n` points from its
/// offset, or `None` for a row outside its range (or a tier without one).
fn row_value<T: Tier>(
    compiled: &Light<T>,
    start: Point,
    step: Point,
    n: usize,
    t: usize,
) -> Option<u64> {
    let apex = compiled.near.rounded()?;
    let steps = row::Steps::new(&apex, start, step, n)?;
    (T::OPERAND_BITS <= row::OPERAND_BITS).then(|| compiled.row_light_frac(&steps, t, start, step))
}

/// Whether the light `x` (Q`FRAC_BITS`), as a level, is within `T`'s contract at `p`.
fn admitted<T: Tier>(light: &SpotLight, p: Point, x: u64) -> bool {
    let level = Level::<T>::new(level_bits::<T>(x)).to_f64();
    T::CONTRACT
        .bracket(light, format::point_to_f64(p))
        .light
        .admits(level, T::CONTRACT.output_step)
}

/// A row through a point near one of `light`'s edges (or anywhere), in any direction, with
/// the point at any index: every point of the row visited once, with its per-point value or,
/// where the walk evaluates it, its row value within the contract.
fn row_equals_points<T: Tier>(
    light: &SpotLight,
    p: Point,
    direction: [f64; 3],
    length: f64,
    (n, at): (usize, usize),
) -> Result<(), TestCaseError> {
    let compiled = Light::<T>::compile(light).expect("a valid light compiles");
    let step = format::point_from_f64(direction.map(|c| c * length));
    let start = format::point_from_f64(
        [0, 1, 2].map(|i| format::point_to_f64(p)[i] - (at as f64) * format::point_to_f64(step)[i]),
    );
    let mut seen = std::vec![0u32; n];
    compiled.line_frac(start, step, n, |t, x| {
        seen[t] += 1;
        let p = point_on_line(start, step, t);
        assert!(
            x == compiled.light_frac(p)
                || (Some(x) == row_value(&compiled, start, step, n, t)
                    && admitted::<T>(light, p, x)),
            "t = {t}: {x} (at gives {})",
            compiled.light_frac(p)
        );
    });
    prop_assert!(seen.iter().all(|&c| c == 1), "{:?}", seen);
    Ok(())
}

fn row_strategy() -> impl Strategy<Value = (SpotLight, Point, [f64; 3], f64, (usize, usize))> {
    light().prop_flat_map(|l| {
        (
            Just(l),
            point(l),
            prop::array::uniform3(-1.0..1.0f64).prop_filter("a direction", |d| {
                d.iter().map(|c| c * c).sum::<f64>() > 1e-3
            }),
            log_uniform(1e-4, 0.9),
            (1usize..400).prop_flat_map(|n| (Just(n), 0..n)),
        )
    })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn rows_through_edges_equal_points((light, p, d, length, n) in row_strategy()) {
        row_equals_points::<Fast>(&light, p, d, length, n)?;
        row_equals_points::<Precise>(&light, p, d, length, n)?;
    }
}

/// The two failures kept in `proptest-regressions/tier/tests.txt`, as they shrank: the seeds
/// replay first, but they were drawn before the azimuth's origin became the kit's.
#[test]
fn screen_regressions() {
    for (beam_width, direction, p) in [
        (
            0.95626307,
            [0.0, 0.0, 0.4220362],
            [0.2179, -0.81276, 0.54031],
        ),
        (0.90919274, [0.0, 0.0, 0.247419], [0.0, -0.78902, 0.61438]),
    ] {
        let light = SpotLight {
            beam_width,
            cut_off_angle: 1.0,
            direction,
            radius: 1.0,
            ..SpotLight::VRML97
        };
        let p = format::point_from_f64(p);
        screened_equals_kernel::<Fast>(&light, p).unwrap();
        screened_equals_kernel::<Precise>(&light, p).unwrap();
    }
}

/// The kit's configuration keeps this file's failures where they have always been.
#[test]
fn regressions_are_found() {
    let file = testkit::strategies::Regressions::file(file!());
    assert!(
        file.ends_with("proptest-regressions/tier/tests.txt"),
        "{file}"
    );
    let text = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{file}: {e}"));
    assert!(
        text.lines().any(|l| l.starts_with("cc ")),
        "{file}: no seed"
    );
}

/// Each row of the bench grid (16 rows of 16 points, x, y ∈ {−4, −3.5, …, 3.5}, z = 0) as
/// (y, whether its plan is dark, its looks), each point of each row visited once with its
/// per-point value.
fn grid_rows<T: Tier>(light: &SpotLight) -> std::vec::Vec<(f64, bool, usize)> {
    let compiled = Light::<T>::compile(light).unwrap();
    let screen = compiled.screen.as_ref().unwrap();
    let step = format::point_from_f64([0.5, 0.0, 0.0]);
    (0..16)
        .map(|j| {
            let y = -4.0 + 0.5 * j as f64;
            let start = format::point_from_f64([-4.0, y, 0.0]);
            let row = screen.row(start, step, 16).unwrap();
            let (looks, mut seen) = (core::cell::Cell::new(0), [0u8; 16]);
            let look = |t| {
                looks.set(looks.get() + 1);
                let (v, p) = screen.look(&row, t);
                (v, compiled.settle(v, p))
            };
            let value = |t| look(t).1;
            let mut visit = |t: usize, x: u64| {
                seen[t] += 1;
                assert_eq!(x, compiled.light_frac(point_on_line(start, step, t)));
            };
            let plan = screen.plan(&row, 16);
            match plan {
                span::Plan::Walk(spans) => {
                    span::walk(16, spans, compiled.intensity, &look, &value, &mut visit)
                }
                span::Plan::Dark => (0..16).for_each(|t| visit(t, 0)),
                span::Plan::Each => {
                    looks.set(looks.get() + 16);
                    (0..16)
                        .for_each(|t| visit(t, compiled.light_frac(point_on_line(start, step, t))));
                }
            }
            assert_eq!(seen, [1; 16], "row {j}");
            (y, plan == span::Plan::Dark, looks.get())
        })
        .collect()
}

/// Rows one point unit in front of and behind the plane of a cone that opens almost to
/// π/2, next to its apex, and rows beyond its radius on one axis: `along` is within the
/// contract point by point, and the rows behind the plane and beyond the radius are certified dark whole.
#[test]
fn rows_at_the_half_spaces() {
    let light = SpotLight {
        location: [0.0; 3],
        direction: [0.0, 0.0, 1.0],
        cut_off_angle: 1.56,
        beam_width: 1.56,
        radius: 2.0,
        ..SpotLight::VRML97
    };
    let unit = crate::format::POINT_RESOLUTION;
    let check = |z: f64, y: f64, dark: bool| {
        for_each_tier(
            &light,
            |plan| {
                assert_eq!(plan == span::Plan::Dark, dark, "z = {z}, y = {y}");
            },
            [-8.0 * unit, y, z],
            [unit, 0.0, 0.0],
            17,
        );
    };
    check(unit, 0.0, false);
    check(-3.0 * unit, 0.0, true);
    check(0.5, 0.0, false);
    check(0.5, 2.01, true);
}

/// For each tier: the row's levels by `along` and by `at`, and the plan.
fn for_each_tier(
    light: &SpotLight,
    check: impl Fn(span::Plan),
    start: [f64; 3],
    step: [f64; 3],
    n: usize,
) {
    fn one<T: Tier>(
        light: &SpotLight,
        check: &impl Fn(span::Plan),
        start: Point,
        step: Point,
        n: usize,
    ) {
        let compiled = Light::<T>::compile(light).unwrap();
        compiled.line_frac(start, step, n, |t, x| {
            let p = point_on_line(start, step, t);
            assert!(
                x == compiled.light_frac(p) || admitted::<T>(light, p, x),
                "{}: t = {t}",
                T::NAME
            );
        });
        let screen = compiled.screen.as_ref().unwrap();
        let plan = screen.plan(&screen.row(start, step, n).unwrap(), n);
        check(plan);
    }
    let (start, step) = (format::point_from_f64(start), format::point_from_f64(step));
    one::<Fast>(light, &check, start, step, n);
    one::<Precise>(light, &check, start, step, n);
}

/// Over the bench grid, for the hard cone (a) and the soft spot (b) 3 units above it: a row's
/// spans never cost more looks than it has points, and a row whose plane through the apex
/// misses the cone by more than the margin is certified dark whole.
#[test]
fn spans_never_look_more_than_points() {
    let hard = SpotLight {
        location: [0.0, 0.0, 3.0],
        ..SpotLight::VRML97
    };
    let soft = SpotLight {
        beam_width: 0.3,
        cut_off_angle: 0.6,
        attenuation: [1.0, 0.1, 0.01],
        radius: 10.0,
        ..hard
    };
    for light in [hard, soft] {
        let misses =
            |y: f64| (y.abs() / 3.0).atan() > light.cut_off_angle as f64 + 4.0 * screen::MARGIN;
        for rows in [grid_rows::<Fast>(&light), grid_rows::<Precise>(&light)] {
            for (y, dark, looks) in rows {
                assert!(looks <= 16, "y = {y}: {looks} looks");
                assert!(dark || !misses(y), "y = {y}: not certified dark");
            }
        }
    }
}
