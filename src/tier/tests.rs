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
use crate::format::{point_on_line, I16F16};
use crate::math::{self, HALF_PI};
use crate::SpotLight;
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
    compiled.line_frac(start, step, n, &mut |t: usize, x: u64| {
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
        compiled.line_frac(start, step, n, &mut |t: usize, x: u64| {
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

/// Lights whose edges are all in the screen's cosine form (cutOffAngle + margin and the lit
/// edge − margin in [0.25, 1.3]), so that `classify` takes its lean path: hard and soft cones,
/// bounded and not, attenuated and not, aimed along an axis and obliquely, near the origin and
/// near the location limit.
fn cosine_form_lights() -> std::vec::Vec<SpotLight> {
    let mut lights = std::vec::Vec::new();
    let default_cut_off = SpotLight::VRML97.cut_off_angle;
    for (beam_width, cut_off_angle) in
        [(1.5, default_cut_off), (0.3, 0.6), (0.9, 1.2), (0.27, 0.28)]
    {
        for (location, direction) in [
            ([0.0, 0.0, 3.0], [0.0, 0.0, -1.0]),
            ([-1.3, 2.7, 0.4], [0.3, -0.5, 0.8]),
            ([30000.5, -30000.25, 7.0], [-1.0, 0.2, 0.1]),
        ] {
            for (radius, attenuation) in [
                (100.0, [1.0, 0.0, 0.0]),
                (10.0, [1.0, 0.1, 0.01]),
                (0.7, [0.0, 0.0, 0.0]),
                (1e30, [1.0, 0.0, 0.0]),
            ] {
                lights.push(SpotLight {
                    beam_width,
                    cut_off_angle,
                    location,
                    direction,
                    radius,
                    attenuation,
                    ..SpotLight::VRML97
                });
            }
        }
    }
    lights
}

/// On a sweep of every cosine-form light: at angles stepping across both edges (and behind the
/// light), at distances stepping across the radius, every settled point gets the kernel's
/// value; and the look settles what it is for: points clearly outside the cone or beyond the
/// radius are dark, and those clearly inside the beam of a light that does not attenuate are
/// lit (a `classify` that left every point to the kernel would fail here).
#[test]
fn cosine_look_settles_clear_points_as_the_kernel() {
    for light in cosine_form_lights() {
        cosine_sweep::<Fast>(&light);
        cosine_sweep::<Precise>(&light);
    }
}

fn cosine_sweep<T: Tier>(light: &SpotLight) {
    let m = screen::MARGIN;
    let compiled = Light::<T>::compile(light).unwrap();
    let screen = compiled.screen.as_ref().unwrap();
    assert!(screen.is_cosine_form(), "{light:?}: not the cosine form");
    let (cut, beam) = (light.cut_off_angle as f64, light.beam_width as f64);
    let lit_edge = if beam < cut { beam } else { cut };
    let attenuates = compiled.falloff.within_radius;
    let radius = light.radius as f64;
    let (location, direction) = (math::widen(light.location), math::widen(light.direction));
    let mut angles: std::vec::Vec<f64> = (0..=64).map(|i| PI * i as f64 / 64.0).collect();
    for edge in [cut, lit_edge, HALF_PI] {
        angles.extend((-8..=8).map(|i| edge + 0.5 * m * i as f64));
    }
    let mut distances = std::vec![0.2, 0.3, 0.5, 1.0, 2.5, 6.0, 40.0, 3e3];
    if radius < 1e4 {
        distances.extend((-8..=8).map(|i| radius * (1.0 + 0.5 * m * i as f64)));
    }
    let mut settled = [0usize; 2];
    for &theta in &angles {
        for &dist in &distances {
            for phi in [0.3, 2.0, 4.4] {
                let exact = point_at_angle(location, direction, theta, phi, dist);
                if exact.iter().any(|c| c.abs() >= 32767.0) {
                    continue;
                }
                let p = format::point_from_f64(exact);
                let verdict = screen.classify(&p);
                let kernel = compiled.kernel_light_frac(p);
                assert_eq!(compiled.light_frac(p), kernel, "{light:?} at {p:?}");
                match verdict {
                    Verdict::Dark => assert_eq!(kernel, 0, "{light:?} at {p:?}"),
                    Verdict::Lit => assert_eq!(kernel, compiled.intensity, "{light:?} at {p:?}"),
                    Verdict::Unknown => {}
                }
                // Clear of every edge by twice the margin, and a quarter unit from the apex
                // on some axis (dist/√3 on the largest, with room for rounding).
                let near = dist * 0.57 <= 0.26;
                let clear_dark = theta >= cut + 2.0 * m || dist > radius * (1.0 + 2.0 * m);
                let clear_lit =
                    !attenuates && theta <= lit_edge - 2.0 * m && dist < radius * (1.0 - 2.0 * m);
                if !near && clear_dark {
                    assert_eq!(verdict, Verdict::Dark, "{light:?}: θ {theta}, d {dist}");
                    settled[0] += 1;
                }
                if !near && clear_lit {
                    assert_eq!(verdict, Verdict::Lit, "{light:?}: θ {theta}, d {dist}");
                    settled[1] += 1;
                }
            }
        }
    }
    assert!(settled[0] > 0, "{light:?}: nothing clearly dark");
    assert!(
        attenuates || settled[1] > 0,
        "{light:?}: nothing clearly lit"
    );
}

/// Points at the point format's corners and next to the apex, for cosine-form lights near
/// the location limit and at the origin: the look never settles them differently from the
/// kernel (offsets that leave an i32 and the apex's neighbourhood are the kernel's).
#[test]
fn cosine_look_at_format_limits_and_apex() {
    for light in cosine_form_lights() {
        cosine_limits::<Fast>(&light);
        cosine_limits::<Precise>(&light);
    }
}

fn cosine_limits<T: Tier>(light: &SpotLight) {
    let (lo, hi) = (i32::MIN, i32::MAX);
    let compiled = Light::<T>::compile(light).unwrap();
    let floor = compiled.screen.as_ref().unwrap().floor;
    let mut points = std::vec::Vec::new();
    for x in [lo, lo + 1, -1, 0, 1, hi - 1, hi] {
        for y in [lo, 0, hi] {
            points.push([x, y, x.saturating_mul(3)]);
        }
    }
    for o in [0, 1, -1, (1 << 14) - 1, 1 << 14, -(1 << 14), -(1 << 14) - 1] {
        for axis in 0..3 {
            let mut p = floor;
            p[axis] = p[axis].saturating_add(o);
            points.push(p);
            p[(axis + 1) % 3] = p[(axis + 1) % 3].saturating_add(o);
            points.push(p);
        }
    }
    for p in points {
        let p = p.map(I16F16::from_bits);
        assert_eq!(
            compiled.light_frac(p),
            compiled.kernel_light_frac(p),
            "{light:?} at {p:?}"
        );
    }
}

/// The angle between `c` and a Q14 direction `d`, radians.
fn angle_to(c: &[i32; 3], d: &[i32; 3]) -> f64 {
    let dot: f64 = (0..3).map(|i| c[i] as f64 * d[i] as f64).sum();
    let norm = |v: &[i32; 3]| {
        v.iter()
            .map(|&x| (x as f64) * (x as f64))
            .sum::<f64>()
            .sqrt()
    };
    (dot / (norm(c) * norm(d))).clamp(-1.0, 1.0).acos()
}

proptest! {
    #![proptest_config(config())]

    /// A ramp light's row points (`ramp_frac`) get the kernel's own value from their scaled
    /// offsets, at every scale a row can take and for any attenuation, the edges aside: within
    /// 10⁻³ rad of an edge the ramp's clamp may decide a point the tangent form decides the
    /// other way (within the contract). A light without a ramp is left to the kernel.
    #[test]
    fn ramp_rows_are_the_kernel(
        light in light(),
        attenuation in prop_oneof![
            Just(None),
            (0.0..3.0f32, log_uniform(1e-5, 1e3), log_uniform(1e-6, 1e3))
                .prop_map(|(a, b, c)| Some([a, b as f32, c as f32])),
        ],
        c in prop::array::uniform3(-(1i32 << 14)..=1 << 14).prop_map(|mut c| {
            // At least 2^13 long, as a row's evaluated offsets are.
            if crate::fixmath::norm2_32(&c) < row::NEAR {
                c[0] = if c[0] < 0 { -(1 << 14) } else { 1 << 14 };
            }
            c
        }),
        k in 0i32..17,
    ) {
        let light = SpotLight { attenuation: attenuation.unwrap_or(light.attenuation), ..light };
        let compiled = Light::<Fast>::compile(&light).unwrap();
        let exp = k + crate::placement::RAW_BITS - 16;
        let n2 = crate::fixmath::norm2_32(&c);
        let Some(row) = compiled.ramp_frac(&c, n2, exp) else {
            prop_assert!(!compiled.cone.is_ramp());
            return Ok(());
        };
        prop_assert!(compiled.cone.is_ramp());
        let theta = angle_to(&c, &compiled.direction);
        let (beam, cut) = (light.beam_width as f64, light.cut_off_angle as f64);
        prop_assume!((theta - beam).abs() > 1e-3 && (theta - cut).abs() > 1e-3);
        let kernel = compiled.normalised_light_frac(&offset::Normalised::new(c, exp));
        prop_assert_eq!(row, kernel, "θ = {}", theta);
    }
}

/// A point exactly at the radius, on the axis: a ramp row keeps it, as the kernel does (|c|²
/// equal to the radius's limit at both scales where such a c fits the operands).
#[test]
fn ramp_rows_keep_a_point_at_the_radius() {
    let light = SpotLight {
        location: [0.0; 3],
        direction: [1.0, 0.0, 0.0],
        beam_width: 0.3,
        cut_off_angle: 0.6,
        radius: 1.0,
        ..SpotLight::VRML97
    };
    let compiled = Light::<Fast>::compile(&light).unwrap();
    for k in [2, 3] {
        let exp = k + crate::placement::RAW_BITS - 16;
        let c = [1 << (16 - k), 0, 0];
        let n2 = crate::fixmath::norm2_32(&c);
        let kernel = compiled.normalised_light_frac(&offset::Normalised::new(c, exp));
        assert!(kernel > 0, "k = {k}");
        assert_eq!(compiled.ramp_frac(&c, n2, exp), Some(kernel), "k = {k}");
    }
}
