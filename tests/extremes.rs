//! Numerical extremes, checked against each tier's contract bracket.
//!
//! Narrow cones and penumbras, points next to the apex, coordinates at the point format's limits,
//! lights at the location limit, tiny and huge directions, radii and attenuation coefficients, and
//! lights under ancestor transforms. Every scenario is one generic function run for `Fast` and
//! `Precise`; the loops are deterministic. The tests run with overflow checks on, so an overflow
//! anywhere on a tier's per-point path is a failure too.

// The spec's literal default angles 1.570796 and 0.785398 are used on purpose.
#![allow(clippy::approx_constant)]

use core::f32::consts::FRAC_PI_2;
use spotlight::fast::Fast;
use spotlight::float::{LibmLight, MicromathLight};
use spotlight::precise::Precise;
use spotlight::{
    point_from_f64, reference, Affine, Evaluate, Light, SpotLight, Tier, LOCATION_LIMIT,
};

use testkit::*;

// ---------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------

/// Every point whose coordinates are all taken from `coords`.
fn lattice(coords: &[f64]) -> Vec<[f64; 3]> {
    let mut points = Vec::new();
    for &x in coords {
        for &y in coords {
            for &z in coords {
                points.push([x, y, z]);
            }
        }
    }
    points
}

/// 2^e as f32 (exact, including subnormal powers).
fn pow2(e: i32) -> f32 {
    let x = 2f64.powi(e) as f32;
    assert_eq!(x as f64, 2f64.powi(e));
    x
}

// ---------------------------------------------------------------------------------------------
// Narrow cones and penumbras
// ---------------------------------------------------------------------------------------------

/// A cone of 1e-3 rad: points at angles 0 … 2e-3 at distances 1, 100, 10000.
fn narrow_cone<T: Tier>(beam_width: f32) {
    for direction in [[0.0, 0.0, -1.0], [1.0, 2.0, -3.0], [0.3, -1.0, 0.2]] {
        for attenuation in [[1.0, 0.0, 0.0], [1.0, 1e-3, 1e-7]] {
            let light = SpotLight {
                beam_width,
                cut_off_angle: 1e-3,
                direction,
                location: [3.0, -2.0, 1.0],
                attenuation,
                radius: 2e4,
                ..SpotLight::VRML97
            };
            let compiled = compile::<T>(&light);
            for distance in [1.0, 100.0, 10000.0] {
                for angle in [0.0, 0.5e-3, 0.99e-3, 1.01e-3, 2e-3] {
                    for k in 0..6 {
                        let p = point_at(&light, angle, k as f64 + 0.25, distance);
                        check::<T>(&light, &compiled, p);
                    }
                }
            }
        }
    }
}

#[test]
fn narrow_cone_hard() {
    for bw in [1e-3, FRAC_PI_2] {
        narrow_cone::<Fast>(bw);
        narrow_cone::<Precise>(bw);
    }
}

#[test]
fn narrow_cone_with_penumbra() {
    narrow_cone::<Fast>(0.5e-3);
    narrow_cone::<Precise>(0.5e-3);
}

/// Cones and beams below the `libm` backend's floor of half its angle tolerance (2⁻²¹ rad): a
/// cutOffAngle of 1e-7 lights its axis, and neither the floored cone nor the floored ramp reaches
/// a point 1.5 tolerances off the axis. Distance 1 000, so 2⁻²⁰ rad is 61 point units.
#[test]
fn cones_below_the_float_floor() {
    let tolerance = spotlight::float::LIBM.angle;
    for (beam_width, cut_off_angle) in [(FRAC_PI_2, 1e-7), (1e-38, 1e-7), (1e-38, 1.2e-6)] {
        let light = SpotLight {
            beam_width,
            cut_off_angle,
            direction: [0.3, -1.0, 0.2],
            location: [3.0, -2.0, 1.0],
            radius: 2e4,
            ..SpotLight::VRML97
        };
        let compiled = LibmLight::compile(&light).unwrap();
        for angle in [0.0, 0.5, 1.5, 3.0].map(|k| k * tolerance) {
            for k in 0..6 {
                let p = point_at(&light, angle, k as f64 + 0.25, 1000.0);
                if let Err(e) = within_contract(&compiled, &light, &Affine::IDENTITY, p) {
                    panic!("{e}\nlight: {light:?}\nangle: {angle}");
                }
            }
        }
        let axis = point_at(&light, 0.0, 0.0, 1000.0);
        assert_eq!(compiled.at(point_from_f64(axis)), 1.0, "{light:?}");
    }
}

/// A penumbra of 1e-4 rad (beamWidth 0.5, cutOffAngle 0.5001), swept at 2e-6 rad steps.
fn narrow_penumbra<T: Tier>() {
    for direction in [[0.0, 0.0, -1.0], [-2.0, 1.0, 0.5]] {
        let light = SpotLight {
            beam_width: 0.5,
            cut_off_angle: 0.5001,
            direction,
            location: [-1.5, 0.25, 4.0],
            radius: 1e4,
            ..SpotLight::VRML97
        };
        let compiled = compile::<T>(&light);
        for distance in [1.5, 60.0, 5000.0] {
            for k in 0..4 {
                let phi = k as f64 * 1.3;
                for i in 0..=550 {
                    let angle = 0.4995 + i as f64 * 2e-6;
                    check::<T>(&light, &compiled, point_at(&light, angle, phi, distance));
                }
            }
        }
    }
}

#[test]
fn narrow_penumbra_sweep() {
    narrow_penumbra::<Fast>();
    narrow_penumbra::<Precise>();
}

/// Hard edges swept at 2e-6 rad steps from cutOffAngle − 1e-4 to cutOffAngle + 1e-4: where the
/// bracket is [1, 1] or [0, 0] (the angle tolerance is 2^-16 rad in precise), the edge must be
/// exactly where the spec puts it.
fn sweep_hard_edge<T: Tier>() {
    for (beam_width, cut_off_angle) in [
        (0.5, 0.5),
        (1.0, 0.5),
        (FRAC_PI_2, 1e-3),
        (1.570796, 0.785398),
        (1.2, 1.2),
    ] {
        for direction in [[0.0, 0.0, -1.0], [1.0, -2.0, 0.5]] {
            let light = SpotLight {
                beam_width,
                cut_off_angle,
                direction,
                location: [0.75, 2.5, -1.0],
                radius: 1e4,
                ..SpotLight::VRML97
            };
            let compiled = compile::<T>(&light);
            assert!(!compiled.kernel().ramp, "{}: {light:?}", T::NAME);
            let co = cut_off_angle as f64;
            for distance in [3.0, 200.0, 8000.0] {
                for k in 0..4 {
                    let phi = k as f64 * 1.7 + 0.2;
                    for i in -50..=50 {
                        let angle = co + i as f64 * 2e-6;
                        check::<T>(&light, &compiled, point_at(&light, angle, phi, distance));
                    }
                }
            }
        }
    }
}

#[test]
fn hard_edge_sweep() {
    sweep_hard_edge::<Fast>();
    sweep_hard_edge::<Precise>();
}

// ---------------------------------------------------------------------------------------------
// Next to the apex
// ---------------------------------------------------------------------------------------------

fn near_apex<T: Tier>() {
    for location in [[1.5, -2.25, 3.0], [0.1, -0.3, 7.7]] {
        for (beam_width, cut_off_angle) in [(0.3, 0.6), (0.7, 0.7)] {
            for radius in [100.0, 1e-4, 0.0] {
                let light = SpotLight {
                    location,
                    direction: [0.3, -0.4, -1.0],
                    beam_width,
                    cut_off_angle,
                    attenuation: [1.0, 0.5, 0.25],
                    radius,
                    ..SpotLight::VRML97
                };
                let compiled = compile::<T>(&light);
                for distance in [1e-4, STEP, 3.0 * STEP, 1e-3] {
                    for i in 0..=24 {
                        let angle = i as f64 * core::f64::consts::PI / 24.0;
                        for k in 0..12 {
                            let phi = k as f64 * core::f64::consts::PI / 6.0;
                            check::<T>(&light, &compiled, point_at(&light, angle, phi, distance));
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn points_next_to_the_apex() {
    near_apex::<Fast>();
    near_apex::<Precise>();
}

// ---------------------------------------------------------------------------------------------
// The point format's limits
// ---------------------------------------------------------------------------------------------

fn format_limits<T: Tier>() {
    let (lo, hi) = (format_min(), format_max());
    assert_eq!(lo, -32768.0);
    assert_eq!(hi, 32768.0 - STEP);
    let coords = [lo, lo + STEP, -1000.25, 0.0, 1000.25, hi - STEP, hi];
    let points = lattice(&coords);
    let lights = [
        SpotLight {
            direction: [1.0, 1.0, 1.0],
            beam_width: 0.5,
            cut_off_angle: FRAC_PI_2,
            attenuation: [1.0, 1e-3, 1e-7],
            radius: 1e6,
            ..SpotLight::VRML97
        },
        SpotLight {
            location: [-32768.0, -32768.0, 0.0],
            direction: [1.0, 1.0, 0.0],
            radius: 1e6,
            ..SpotLight::VRML97
        },
        SpotLight {
            location: [-32768.0, -32768.0, 0.0],
            direction: [1.0, 1.0, 0.0],
            ..SpotLight::VRML97
        },
        SpotLight {
            location: [32767.5, 32767.5, 32767.5],
            direction: [-1.0, -1.0, -1.0],
            beam_width: 0.1,
            cut_off_angle: 0.3,
            radius: 1e6,
            ..SpotLight::VRML97
        },
        SpotLight {
            location: [-32768.0, 32767.0, -32768.0],
            direction: [1.0, -1.0, 1.0],
            beam_width: 0.2,
            cut_off_angle: 0.25,
            attenuation: [0.0, 0.0, 1e-9],
            radius: 60000.0,
            ..SpotLight::VRML97
        },
        SpotLight {
            direction: [0.0, 0.0, 1.0],
            beam_width: FRAC_PI_2,
            cut_off_angle: FRAC_PI_2,
            radius: 32768.0,
            ..SpotLight::VRML97
        },
    ];
    for light in &lights {
        let compiled = compile::<T>(light);
        for &p in &points {
            check::<T>(light, &compiled, p);
        }
        // Along the axis, out to the edge of the format.
        let d = unit(widen(light.direction));
        let mut t = 0.0;
        while t < 120000.0 {
            let p = add(widen(light.location), scale(d, t));
            if p.iter().all(|&c| (lo..=hi).contains(&c)) {
                check::<T>(light, &compiled, p);
            }
            t += 1024.5;
        }
        // Beyond the format: saturated to its limits (the bracket is taken there).
        for p in [
            [1e9, -1e9, 40000.0],
            [-1e30, 0.0, 0.0],
            [f64::MAX, f64::MIN, 0.5],
            [f64::INFINITY, f64::NEG_INFINITY, f64::NAN],
        ] {
            check::<T>(light, &compiled, p);
        }
    }
}

#[test]
fn coordinates_at_the_format_limits() {
    format_limits::<Fast>();
    format_limits::<Precise>();
}

/// Lights at the location limit, ±2^30, far from every point of the format.
fn location_limit<T: Tier>() {
    let l = LOCATION_LIMIT as f32;
    assert_eq!(l as f64, LOCATION_LIMIT);
    let (lo, hi) = (format_min(), format_max());
    let points = lattice(&[lo, -1000.25, 0.0, 1000.25, hi]);
    let lights = [
        SpotLight {
            location: [l, l, l],
            direction: [-1.0, -1.0, -1.0],
            beam_width: 0.05,
            cut_off_angle: 0.1,
            attenuation: [1.0, 1e-9, 0.0],
            radius: 1e10,
            ..SpotLight::VRML97
        },
        SpotLight {
            location: [l, l, l],
            direction: [-1.0, -1.0, -1.0],
            radius: 1.8e9,
            ..SpotLight::VRML97
        },
        SpotLight {
            location: [-l, 0.0, 0.0],
            direction: [1.0, 0.0, 0.0],
            cut_off_angle: 0.01,
            radius: f32::MAX,
            ..SpotLight::VRML97
        },
        SpotLight {
            location: [l, -l, l],
            direction: [-1.0, 1.0, -1.0],
            attenuation: [1.0, 0.0, 1e-18],
            radius: 2e9,
            ..SpotLight::VRML97
        },
        SpotLight {
            location: [0.0, 0.0, -l],
            direction: [0.0, 0.0, 1.0],
            beam_width: FRAC_PI_2,
            cut_off_angle: FRAC_PI_2,
            attenuation: [1.0, 1e-9, 0.0],
            radius: 1e30,
            ..SpotLight::VRML97
        },
        // Pointing away: every point is behind.
        SpotLight {
            location: [0.0, -l, 0.0],
            direction: [0.0, -1.0, 0.0],
            radius: f32::MAX,
            ..SpotLight::VRML97
        },
    ];
    for light in &lights {
        let compiled = compile::<T>(light);
        for &p in &points {
            check::<T>(light, &compiled, p);
        }
    }
    // Beyond the radius everywhere: exactly 0 (the nearest point is 1.8597e9 away).
    let compiled = compile::<T>(&lights[1]);
    for &p in &points {
        assert_eq!(eval(&compiled, p).light, 0.0, "{}: {p:?}", T::NAME);
    }
    // Inside the cone and the radius everywhere, without attenuation: full scale.
    let compiled = compile::<T>(&lights[2]);
    for &p in &points {
        assert_eq!(eval(&compiled, p).light, 1.0, "{}: {p:?}", T::NAME);
    }
    // Behind everywhere: 0.
    let compiled = compile::<T>(&lights[5]);
    for &p in &points {
        assert_eq!(eval(&compiled, p).light, 0.0, "{}: {p:?}", T::NAME);
    }
}

#[test]
fn lights_at_the_location_limit() {
    location_limit::<Fast>();
    location_limit::<Precise>();
}

// ---------------------------------------------------------------------------------------------
// Unnormalised directions
// ---------------------------------------------------------------------------------------------

/// A direction of any magnitude gives exactly the light of the same direction at magnitude 1.
fn unnormalised_directions<T: Tier>() {
    let tiny = f32::from_bits(1);
    let mut cases: Vec<([f32; 3], [f32; 3])> = Vec::new();
    for s in [1e-30f32, 1e-38, tiny, 1e30, f32::MAX] {
        cases.push(([0.0, 0.0, -1.0], [0.0, 0.0, -s]));
        cases.push(([1.0, 0.0, 0.0], [s, 0.0, 0.0]));
        cases.push(([0.0, -1.0, 0.0], [-0.0, -s, 0.0]));
    }
    // Exactly parallel (power-of-two scales), down into the subnormals.
    for e in [-100, -126, -140, 60, 100, 125] {
        let s = pow2(e);
        cases.push(([1.0, 2.0, -3.0], [s, 2.0 * s, -3.0 * s]));
        cases.push(([-0.25, 1.0, 0.5], [-0.25 * s, s, 0.5 * s]));
    }
    for s in [1e-30f32, 1e-38, tiny, f32::MAX] {
        cases.push(([1.0, 1.0, -1.0], [s, s, -s]));
    }
    for (base, scaled) in cases {
        let light = SpotLight {
            location: [0.5, -1.0, 2.0],
            direction: base,
            beam_width: 0.3,
            cut_off_angle: 0.6,
            attenuation: [1.0, 0.1, 0.01],
            ..SpotLight::VRML97
        };
        let other = SpotLight {
            direction: scaled,
            ..light
        };
        let (a, b) = (compile::<T>(&light), compile::<T>(&other));
        let d = unit(widen(base));
        let centre = add(widen(light.location), scale(d, 5.0));
        for p in grid(centre, 5.0, 5) {
            let q = point_from_f64(p);
            assert_eq!(
                (a.at(q), a.spot(q), a.attenuation(q), a.color(q)),
                (b.at(q), b.spot(q), b.attenuation(q), b.color(q)),
                "{}: direction {scaled:?} vs {base:?} at {p:?}",
                T::NAME
            );
            let rp = rounded(p);
            let (r1, r2) = (
                reference::light_arriving(&light, rp),
                reference::light_arriving(&other, rp),
            );
            assert!(
                (r1 - r2).abs() <= 1e-12,
                "reference: {r1} vs {r2} at {rp:?} for {scaled:?}"
            );
            check::<T>(&other, &b, p);
        }
    }
}

#[test]
fn tiny_and_huge_directions_equal_the_unit_direction() {
    unnormalised_directions::<Fast>();
    unnormalised_directions::<Precise>();
}

// ---------------------------------------------------------------------------------------------
// Huge radii, extreme attenuation coefficients
// ---------------------------------------------------------------------------------------------

fn huge_radius<T: Tier>() {
    let (lo, hi) = (format_min(), format_max());
    let points: Vec<[f64; 3]> = lattice(&[lo, -1000.25, -3.5, 0.0, 2.0, 1000.25, hi])
        .into_iter()
        .chain(grid([0.0, 0.0, -10.0], 10.0, 4))
        .collect();
    for radius in [1e30, f32::MAX] {
        for attenuation in [[1.0, 0.0, 0.0], [1.0, 1e-6, 0.0], [1.0, 0.0, 1e-12]] {
            let light = SpotLight {
                location: [0.25, -0.5, 0.0],
                direction: [0.1, 0.2, -1.0],
                beam_width: 0.4,
                cut_off_angle: 1.2,
                attenuation,
                radius,
                ..SpotLight::VRML97
            };
            let compiled = compile::<T>(&light);
            let k = compiled.kernel();
            assert!(!k.radius, "{}: radius {radius}: {k:?}", T::NAME);
            assert_eq!(
                k.attenuation,
                attenuation != [1.0, 0.0, 0.0],
                "{}: {attenuation:?}: {k:?}",
                T::NAME
            );
            for &p in &points {
                check::<T>(&light, &compiled, p);
            }
            if attenuation == [1.0, 0.0, 0.0] {
                // On the axis as far as the format goes: full scale.
                for t in [1.0, 100.0, 10000.0, 32000.0] {
                    let p = add(
                        widen(light.location),
                        scale(unit(widen(light.direction)), t),
                    );
                    assert_eq!(check::<T>(&light, &compiled, p).light, 1.0, "{}", T::NAME);
                }
            }
        }
    }
}

#[test]
fn huge_radii() {
    huge_radius::<Fast>();
    huge_radius::<Precise>();
}

fn extreme_attenuation<T: Tier>() {
    let distances = [
        STEP,
        2.0 * STEP,
        3.0 * STEP,
        7.0 * STEP,
        1e-4,
        1e-3,
        0.01,
        0.1,
        1.0,
        10.0,
        99.0,
        1000.0,
        30000.0,
    ];
    for attenuation in [
        [1e6, 0.0, 0.0],
        [0.0, 1e6, 0.0],
        [0.0, 0.0, 1e6],
        [1e6, 1e6, 1e6],
        [0.0, 0.0, 0.0],
        [1.0, 1e6, 0.0],
        [1.0, 0.0, 1e6],
        [0.0, 1e6, 1e6],
        [f32::MAX, 0.0, 0.0],
        [0.0, f32::MAX, 0.0],
        [0.0, 0.0, f32::MAX],
    ] {
        for radius in [100.0, f32::MAX] {
            let light = SpotLight {
                location: [0.0, 0.0, 1000.0],
                direction: [0.0, 0.0, -1.0],
                beam_width: 0.2,
                cut_off_angle: 0.4,
                attenuation,
                radius,
                ..SpotLight::VRML97
            };
            let compiled = compile::<T>(&light);
            if attenuation[0] >= 1e6 {
                assert!(compiled.kernel().dark, "{}: {attenuation:?}", T::NAME);
            }
            for &t in &distances {
                for angle in [0.0, 0.1, 0.3, 0.5] {
                    for k in 0..3 {
                        let p = point_at(&light, angle, k as f64 * 2.0, t);
                        let out = check::<T>(&light, &compiled, p);
                        if compiled.kernel().dark {
                            assert_eq!(out.light, 0.0, "{}: dark light at {p:?}", T::NAME);
                        }
                    }
                }
            }
            check::<T>(&light, &compiled, widen(light.location));
        }
    }
}

#[test]
fn extreme_attenuation_coefficients() {
    extreme_attenuation::<Fast>();
    extreme_attenuation::<Precise>();
}

// ---------------------------------------------------------------------------------------------
// Ancestor transforms
// ---------------------------------------------------------------------------------------------

fn placed<T: Tier>(ancestors: &Affine, affine: bool) {
    for light in [
        SpotLight {
            location: [0.5, -1.0, 2.0],
            direction: [0.2, -0.3, -1.0],
            beam_width: 0.3,
            cut_off_angle: 0.6,
            attenuation: [1.0, 0.2, 0.05],
            radius: 20.0,
            ..SpotLight::VRML97
        },
        SpotLight {
            location: [-3.0, 0.0, 1.0],
            direction: [1.0, 1.0, 0.0],
            radius: 15.0,
            ..SpotLight::VRML97
        },
    ] {
        let compiled = Light::<T>::compile_placed(&light, ancestors)
            .unwrap_or_else(|e| panic!("{}: {ancestors:?}: {e}", T::NAME));
        assert_eq!(
            compiled.kernel().affine,
            affine,
            "{}: {ancestors:?}: {:?}",
            T::NAME,
            compiled.kernel()
        );
        let r = light.radius as f64;
        for distance in [0.01, 0.5, 3.0, 10.0, r - 0.1, r + 0.1, r + 5.0] {
            for angle in [
                0.0, 0.2, 0.29, 0.31, 0.45, 0.59, 0.61, 0.78, 0.79, 1.0, 1.6, 2.5, 3.1,
            ] {
                for k in 0..6 {
                    let local = point_at(&light, angle, k as f64 * 1.05, distance);
                    check_placed::<T>(&light, ancestors, &compiled, ancestors.apply(local));
                }
            }
        }
        let centre = ancestors.apply(widen(light.location));
        for p in grid(centre, 30.0, 6) {
            check_placed::<T>(&light, ancestors, &compiled, p);
        }
        // The apex, mapped into the world.
        check_placed::<T>(&light, ancestors, &compiled, centre);
    }
}

fn transforms() -> Vec<(&'static str, Affine, bool)> {
    let rotation = Affine::rotation([0.3, -0.5, 0.8], 1.1);
    vec![
        ("rotation", rotation, false),
        (
            "quarter turn",
            Affine::rotation([0.0, 0.0, 1.0], core::f32::consts::FRAC_PI_2),
            false,
        ),
        ("uniform scale 3", Affine::scale([3.0, 3.0, 3.0]), false),
        (
            "uniform scale 0.25",
            Affine::scale([0.25, 0.25, 0.25]),
            false,
        ),
        ("reflection", Affine::scale([-1.0, 1.0, 1.0]), false),
        (
            "translate · rotate · scale 3",
            Affine::translation([10.0, -5.0, 2.0])
                .then_apply(&rotation)
                .then_apply(&Affine::scale([3.0, 3.0, 3.0])),
            false,
        ),
        ("non-uniform scale", Affine::scale([2.0, 1.0, 0.5]), true),
        (
            "translate · rotate · non-uniform scale",
            Affine::translation([1.0, 2.0, 3.0])
                .then_apply(&rotation)
                .then_apply(&Affine::scale([2.0, 1.0, 0.5])),
            true,
        ),
        (
            "rotate · non-uniform scale · rotate",
            Affine::rotation([1.0, 0.0, 0.0], 0.4)
                .then_apply(&Affine::scale([0.5, 4.0, 1.0]))
                .then_apply(&rotation),
            true,
        ),
        (
            // Strongly anisotropic: scales 2^10 apart.
            "rotate · scale (32, 1, 1/32) · rotate",
            Affine::rotation([0.2, 1.0, 0.0], 0.9)
                .then_apply(&Affine::scale([32.0, 1.0, 1.0 / 32.0]))
                .then_apply(&rotation),
            true,
        ),
    ]
}

#[test]
fn lights_under_transforms() {
    for (name, ancestors, affine) in transforms() {
        assert!(ancestors.inverse().is_ok(), "{name}");
        placed::<Fast>(&ancestors, affine);
        placed::<Precise>(&ancestors, affine);
    }
}

/// Lights under transforms with condition numbers near 3·10⁵ and 6·10⁵ (scales 10⁵ to 10⁶ apart,
/// rotated; the property tests' extremes), lit at world offsets out to the point format's edge,
/// where the local offset is up to 600 times shorter than the products it is summed from.
/// Holding the world offset and the inverse to 30 bits lost 2.1e-4 and 2.3e-4 rad at the two
/// points the property tests found (the first and last points below), beyond `precise`'s
/// bracket.
fn ill_conditioned<E: Evaluate>() {
    let cases = [
        (
            SpotLight {
                cut_off_angle: 1.0,
                beam_width: 0.001,
                direction: [1.0, 0.0, 0.0],
                radius: 1e30,
                ..SpotLight::VRML97
            },
            Affine {
                linear: [
                    [-37.43, 0.001017, -0.06956],
                    [157.8, 2.382e-5, -0.9191],
                    [229.7, 0.0001494, 0.6202],
                ],
                translation: [11.70, 5.856, -2.460],
            },
            [104.338, 62.335, 18.718],
        ),
        (
            SpotLight {
                attenuation: [0.0; 3],
                beam_width: 0.001,
                cut_off_angle: 1.0,
                direction: [1e10, 0.0, 0.0],
                intensity: 0.2028689,
                location: [-562.0049, -81745.85, -0.005523277],
                radius: 1672.9135,
                ..SpotLight::VRML97
            },
            Affine {
                linear: [
                    [0.011407063, 0.00018322801, -60.27811],
                    [-0.0014747198, 0.001350759, 76.03173],
                    [-0.000925186, 0.000106035324, -864.39026],
                ],
                translation: [30.288399, 33.152527, 30.383036],
            },
            [-528.3422818150873, -81721.67235599642, 19.918370230270046],
        ),
    ];
    for (light, ancestors, found) in cases {
        let compiled = E::compile_placed(&light, &ancestors).unwrap();
        let apex = widen(light.location);
        let towards = [0, 1, 2].map(|i| found[i] - apex[i]);
        // Along the found point's ray from the apex (out to it and a little beyond), and at
        // angles across the ramp around it.
        for k in 0..=400 {
            let t = 1e-3f64.powf(1.0 - k as f64 / 360.0);
            for (axis, turn) in [(0, 0.0), (1, 0.2), (2, -0.2), (1, -0.6)] {
                let mut offset = scale(towards, t);
                offset[axis] += turn * t * towards[0].abs().max(towards[1].abs());
                let world = ancestors.apply(add(apex, offset));
                if world.iter().any(|c| c.abs() >= 32767.0) {
                    continue;
                }
                let b = bracket_placed(&E::CONTRACT, &light, &ancestors, world);
                within_bracket(&compiled, &light, &b, point_from_f64(world)).unwrap_or_else(|e| {
                    panic!("{e}\nat {world:?}\nlight: {light:?}\nancestors: {ancestors:?}")
                });
            }
        }
    }
}

#[test]
fn ill_conditioned_transforms() {
    ill_conditioned::<Light<Fast>>();
    ill_conditioned::<Light<Precise>>();
    ill_conditioned::<LibmLight>();
    ill_conditioned::<MicromathLight>();
}

/// A light just inside the condition limit (κ_F = 1.5·10⁷ of 1.7·10⁷, a squashed axis under
/// two rotations) whose location, 2·10¹¹ out in its own frame, the transform brings to
/// (3.1·10⁴, 1.8·10³, 1.1·10⁴) near the point format's edge (where a plain f64 sum of
/// `linear · location` misplaces the apex by 2⁻¹⁶), lit across its ramp at distances from the
/// local distances from 2⁻¹⁵ to 10⁶ times the position tolerance (world distances from 7·10⁻⁴
/// to the format's edge), along several directions.
fn at_the_condition_limit<E: Evaluate>() {
    let ancestors = Affine {
        linear: [
            [0.35806665, 0.034871273, 0.09789872],
            [-0.92395025, 0.14911745, -0.010829459],
            [0.056577314, 0.6917312, 0.7094065],
        ],
        translation: [0.0; 3],
    };
    let condition = frobenius(ancestors.linear.map(widen)) * frobenius(inverse_linear(&ancestors));
    assert!(
        (1.5e7..spotlight::CONDITION_LIMIT).contains(&condition),
        "{condition}"
    );
    let tolerance = frobenius(inverse_linear(&ancestors)) / 65536.0;
    for direction in [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.3, -0.5, 0.8]] {
        let light = SpotLight {
            location: [36228264000.0, 209434080000.0, -207105210000.0],
            direction,
            cut_off_angle: 1.0,
            beam_width: 0.001,
            radius: 1e30,
            ..SpotLight::VRML97
        };
        let compiled = E::compile_placed(&light, &ancestors).unwrap();
        let apex = apply_exactly(&ancestors, light.location).map(|(hi, _)| hi);
        for k in -90..120 {
            let distance = tolerance * 2f64.powf(k as f64 / 6.0);
            for j in 0..32 {
                let angle = 0.3 + 0.01 * (j % 7) as f64;
                let local = point_at(&light, angle, j as f64 * 0.196, distance);
                let offset = [0, 1, 2].map(|i| local[i] - light.location[i] as f64);
                let world = add(apex, mul3(&ancestors.linear.map(widen), offset));
                if world.iter().any(|c| c.abs() >= 32767.0) {
                    continue;
                }
                let b = bracket_placed(&E::CONTRACT, &light, &ancestors, world);
                within_bracket(&compiled, &light, &b, point_from_f64(world)).unwrap_or_else(|e| {
                    panic!("{e}\nat {world:?}\nlight: {light:?}\nancestors: {ancestors:?}")
                });
            }
        }
    }
}

#[test]
fn lights_at_the_condition_limit() {
    at_the_condition_limit::<Light<Fast>>();
    at_the_condition_limit::<Light<Precise>>();
    at_the_condition_limit::<LibmLight>();
    at_the_condition_limit::<MicromathLight>();
}
