//! The boundary cases of the SpotLight (ISO/IEC 14772-1 §6.45, lighting model §4.14), for the
//! reference and both tiers.
//!
//! Exact cases (0 and full scale where the spec says 0 and 1, powers of two) are asserted with
//! `==`; every other tier value is asserted against the tier's contract bracket. Every scenario is
//! one generic function run for `Fast` and `Precise`.

// The spec's literal default angles 1.570796 and 0.785398 are used on purpose.
#![allow(clippy::approx_constant)]

use core::f32::consts::FRAC_PI_2 as HALF_PI_F32;
use spotlight::fast::Fast;
use spotlight::precise::Precise;
use spotlight::{point_from_f64, reference, SpotLight, Tier};

use testkit::*;

// ---------------------------------------------------------------------------------------------
// The spot factor's edges (Table 4.7)
// ---------------------------------------------------------------------------------------------

#[test]
fn reference_spot_at_angle_edges() {
    for (bw, co) in [(0.3f32, 0.6f32), (1e-3, 2e-3), (0.5, HALF_PI_F32)] {
        let light = SpotLight {
            beam_width: bw,
            cut_off_angle: co,
            ..SpotLight::VRML97
        };
        let (bw, co) = (bw as f64, (co as f64).min(core::f64::consts::FRAC_PI_2));
        // Exactly at the cut-off: 0. Exactly at beamWidth: 1. Midway: 0.5.
        assert_eq!(reference::spot_at_angle(&light, co), 0.0, "{light:?}");
        assert_eq!(reference::spot_at_angle(&light, bw), 1.0, "{light:?}");
        let mid = reference::spot_at_angle(&light, (bw + co) / 2.0);
        assert!((mid - 0.5).abs() <= 1e-12, "midway {mid}, {light:?}");
        // A quarter of the way from beamWidth: 0.75 (linear in the angle, not its cosine).
        let quarter = reference::spot_at_angle(&light, bw + (co - bw) / 4.0);
        assert!((quarter - 0.75).abs() <= 1e-12, "quarter {quarter}");
        assert_eq!(reference::spot_at_angle(&light, 0.0), 1.0);
        assert_eq!(reference::spot_at_angle(&light, core::f64::consts::PI), 0.0);
        assert_eq!(reference::spot_at_angle(&light, co + 1e-15), 0.0);
    }
    // cutOffAngle as the f32 nearest π/2 means exactly π/2: a point at π/2 gets 0.
    let light = SpotLight {
        beam_width: HALF_PI_F32,
        cut_off_angle: HALF_PI_F32,
        ..SpotLight::VRML97
    };
    assert_eq!(
        reference::spot_at_angle(&light, core::f64::consts::FRAC_PI_2),
        0.0
    );
    assert_eq!(
        reference::spot_at_angle(&light, core::f64::consts::FRAC_PI_2 - 1e-12),
        1.0
    );
}

/// A hard edge: angles ≤ CO − 1e-3 give exactly 1 and ≥ CO + 1e-3 exactly 0, in the reference
/// and in tier `T`, at several distances, azimuths and directions.
fn hard_edge<T: Tier>(beam_width: f32, cut_off_angle: f32) {
    for direction in [[0.0, 0.0, -1.0], [1.0, 2.0, -3.0], [-0.25, 1.0, 0.5]] {
        let light = SpotLight {
            beam_width,
            cut_off_angle,
            direction,
            location: [1.25, -3.5, 2.0],
            radius: 1e4,
            ..SpotLight::VRML97
        };
        let compiled = compile::<T>(&light);
        assert!(!compiled.kernel().ramp, "{}: {light:?}", T::NAME);
        let co = cut_off_angle as f64;
        let margin = 1.1e-3;
        let inside: Vec<f64> = [0.0, 0.1, co / 2.0, co - 0.01, co - margin]
            .into_iter()
            .filter(|&a| a >= 0.0 && a <= co - margin)
            .collect();
        let outside: Vec<f64> = [
            co + margin,
            co + 0.01,
            co + 0.3,
            core::f64::consts::FRAC_PI_2,
            2.0,
            core::f64::consts::PI,
        ]
        .into_iter()
        .filter(|&a| a >= co + margin)
        .collect();
        for distance in [4.0, 37.5, 1000.0] {
            for k in 0..8 {
                let phi = k as f64 * core::f64::consts::FRAC_PI_4 + 0.1;
                for (angles, expected) in [(&inside[..], 1.0), (&outside[..], 0.0)] {
                    for &angle in angles {
                        let p = rounded(point_at(&light, angle, phi, distance));
                        // The rounded point is still clearly inside / outside.
                        let actual = reference::geometry(&light, p).angle;
                        if expected == 1.0 {
                            assert!(actual <= co - 1e-3, "{actual}");
                        } else {
                            assert!(actual >= co + 1e-3, "{actual}");
                        }
                        let (r_light, r_spot, _) = reference_at(&light, p);
                        assert_eq!(r_spot, expected, "reference spot at {p:?}, {light:?}");
                        assert_eq!(r_light, expected, "reference light at {p:?}");
                        let out = check::<T>(&light, &compiled, p);
                        assert_eq!(
                            out.spot,
                            expected,
                            "{}: spot at {p:?} (angle {actual}), {light:?}",
                            T::NAME
                        );
                        assert_eq!(
                            out.light,
                            expected,
                            "{}: light at {p:?} (angle {actual}), {light:?}",
                            T::NAME
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn hard_edge_when_beam_width_exceeds_cut_off() {
    for (bw, co) in [(1.0, 0.5), (HALF_PI_F32, 0.785398), (0.3, 0.05)] {
        hard_edge::<Fast>(bw, co);
        hard_edge::<Precise>(bw, co);
    }
}

#[test]
fn hard_edge_when_beam_width_equals_cut_off() {
    for a in [0.5, 0.05, 1.2] {
        hard_edge::<Fast>(a, a);
        hard_edge::<Precise>(a, a);
    }
}

fn default_light<T: Tier>() {
    let light = SpotLight::VRML97;
    let compiled = compile::<T>(&light);
    let k = compiled.kernel();
    assert!(!k.ramp, "{}: {k:?}", T::NAME);
    assert!(!k.attenuation, "{}: {k:?}", T::NAME);
    assert!(!k.affine, "{}: {k:?}", T::NAME);
    assert!(!k.dark, "{}: {k:?}", T::NAME);
    // radius 100 can exclude points of the format.
    assert!(k.radius, "{}: {k:?}", T::NAME);
    for z in [-STEP, -0.5, -1.0, -7.25, -99.0, -100.0] {
        let out = eval(&compiled, [0.0, 0.0, z]);
        assert_eq!(out.light, 1.0, "{}: on axis at z = {z}", T::NAME);
        assert_eq!(out.spot, 1.0);
        assert_eq!(out.attenuation, 1.0);
        assert_eq!(out.color, [1.0; 3]);
        assert_eq!(reference::light_arriving(&light, [0.0, 0.0, z]), 1.0);
    }
    // Beyond the radius on the axis, behind, and outside the π/4 cone.
    for p in [
        [0.0, 0.0, -100.0 - STEP],
        [0.0, 0.0, 1.0],
        [2.0, 0.0, -1.0],
        [0.0, -1.0, -0.9],
    ] {
        assert_eq!(eval(&compiled, p).light, 0.0, "{}: {p:?}", T::NAME);
        assert_eq!(reference::light_arriving(&light, p), 0.0);
    }
    for p in grid([0.0, 0.0, -50.0], 60.0, 4) {
        check::<T>(&light, &compiled, p);
    }
}

#[test]
fn vrml97_default_light() {
    default_light::<Fast>();
    default_light::<Precise>();
}

/// cutOffAngle π/2: points in the light's plane (v·d = 0) and behind get exactly 0.
fn half_pi_cut_off<T: Tier>(beam_width: f32) {
    for (direction, plane) in [
        (
            [0.0f32, 0.0, -1.0],
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.75, -0.5, 0.0]],
        ),
        (
            // d = (1, 1, 0)/√2: (a, −a, b) is in the plane, exactly, in f64 and in the tiers.
            [1.0, 1.0, 0.0],
            [[1.0, -1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 1.0, 3.0]],
        ),
    ] {
        let light = SpotLight {
            beam_width,
            cut_off_angle: HALF_PI_F32,
            direction,
            location: [0.5, -1.0, 2.0],
            radius: 1e4,
            ..SpotLight::VRML97
        };
        let compiled = compile::<T>(&light);
        let loc = widen(light.location);
        let d = unit(widen(direction));
        for v in plane {
            for s in [4.0 * STEP, 0.25, 1.0, 30.0, -7.0, 1000.0] {
                let p = add(loc, scale(v, s));
                assert_eq!(rounded(p), p, "the plane point must be exact");
                let (r_light, r_spot, _) = reference_at(&light, p);
                assert_eq!((r_light, r_spot), (0.0, 0.0), "reference in plane {p:?}");
                let out = check::<T>(&light, &compiled, p);
                assert_eq!(out.light, 0.0, "{}: in plane {p:?}, {light:?}", T::NAME);
                assert_eq!(out.spot, 0.0, "{}: in plane {p:?}", T::NAME);
                // Behind: the plane point moved back along the axis.
                for back in [STEP, 0.5, 10.0] {
                    let p = add(p, scale(d, -back));
                    let (r_light, r_spot, _) = reference_at(&light, p);
                    assert_eq!((r_light, r_spot), (0.0, 0.0), "reference behind {p:?}");
                    let out = check::<T>(&light, &compiled, p);
                    assert_eq!(out.light, 0.0, "{}: behind {p:?}, {light:?}", T::NAME);
                    assert_eq!(out.spot, 0.0, "{}: behind {p:?}", T::NAME);
                }
            }
        }
        // Just in front of the plane: lit.
        for distance in [2.0, 50.0, 900.0] {
            for k in 0..6 {
                let p = point_at(
                    &light,
                    core::f64::consts::FRAC_PI_2 - 0.01,
                    k as f64,
                    distance,
                );
                let (r_light, _, _) = reference_at(&light, p);
                assert!(r_light > 0.0, "reference at {p:?}");
                let out = check::<T>(&light, &compiled, p);
                assert!(out.light > 0.0, "{}: not lit at {p:?}, {light:?}", T::NAME);
                assert!(out.spot > 0.0, "{}: spot 0 at {p:?}", T::NAME);
            }
        }
    }
}

#[test]
fn cut_off_half_pi_plane_and_behind_are_dark() {
    for bw in [HALF_PI_F32, 0.5] {
        half_pi_cut_off::<Fast>(bw);
        half_pi_cut_off::<Precise>(bw);
    }
}

// ---------------------------------------------------------------------------------------------
// Radius (inclusive)
// ---------------------------------------------------------------------------------------------

/// A radius exact in the point format: dL == radius is lit, one step beyond is not.
fn radius_inclusive<T: Tier>(radius: f32) {
    let r = radius as f64;
    assert_eq!(rounded([0.0, 0.0, -r]), [0.0, 0.0, -r]);
    let light = SpotLight {
        radius,
        ..SpotLight::VRML97
    };
    let compiled = compile::<T>(&light);
    assert!(compiled.kernel().radius);
    let at = [0.0, 0.0, -r];
    let beyond = [0.0, 0.0, -r - STEP];
    assert_eq!(reference::light_arriving(&light, at), 1.0);
    assert_eq!(reference::light_arriving(&light, beyond), 0.0);
    assert_eq!(eval(&compiled, at).light, 1.0, "{}: at radius {r}", T::NAME);
    let out = eval(&compiled, beyond);
    assert_eq!(out.light, 0.0, "{}: beyond radius {r}", T::NAME);
    assert_eq!(out.color, [0.0; 3], "{}: beyond radius {r}", T::NAME);
    // spot() and attenuation() ignore the radius.
    assert_eq!(out.spot, 1.0, "{}: spot beyond radius", T::NAME);
    assert_eq!(
        out.attenuation,
        1.0,
        "{}: attenuation beyond radius",
        T::NAME
    );
    // Off the axis at distance exactly r (3-4-5 triangles), inside the π/4 cone: lit.
    for p in [[0.6 * r, 0.0, -0.8 * r], [0.0, -0.6 * r, -0.8 * r]] {
        if rounded(p) != p {
            continue;
        }
        assert_eq!(reference::geometry(&light, p).distance, r, "{p:?}");
        assert_eq!(reference::light_arriving(&light, p), 1.0, "{p:?}");
        assert_eq!(
            check::<T>(&light, &compiled, p).light,
            1.0,
            "{}: {p:?}",
            T::NAME
        );
        // One step farther out: unlit exactly in the reference, within the bracket in the tier.
        let q = add(p, [0.0, 0.0, -STEP]);
        assert_eq!(reference::light_arriving(&light, q), 0.0, "{q:?}");
        check::<T>(&light, &compiled, q);
    }
    // With attenuation: at the radius the light equals attenuation × intensity.
    let light = SpotLight {
        radius,
        attenuation: [1.0, 0.1, 0.0],
        intensity: 0.75,
        ..SpotLight::VRML97
    };
    let compiled = compile::<T>(&light);
    let out = check::<T>(&light, &compiled, at);
    assert!(out.light > 0.0, "{}: at radius {r} not lit", T::NAME);
    // Lit: the reference's attenuation bracket × intensity (not the tier's own attenuation).
    let q = T::CONTRACT.output_step;
    let a = T::CONTRACT.bracket(&light, at).attenuation;
    let (lo, hi) = (a.lo * 0.75f32 as f64 - q, a.hi * 0.75f32 as f64 + q);
    assert!(
        (lo..=hi).contains(&out.light),
        "{}: light {} vs the reference's attenuation × intensity [{lo}, {hi}]",
        T::NAME,
        out.light
    );
    assert_eq!(
        reference::light_arriving(&light, at),
        reference::attenuation(&light, at) * 0.75
    );
    assert_eq!(eval(&compiled, beyond).light, 0.0, "{}: beyond", T::NAME);
}

#[test]
fn radius_is_inclusive() {
    for r in [10.0, 2.5, 1.0, 1000.0, STEP as f32] {
        radius_inclusive::<Fast>(r);
        radius_inclusive::<Precise>(r);
    }
}

/// radius 0.1 is not exact in f32 nor in the point format: the points around it are checked with
/// the contract; well inside is exactly 1, well outside exactly 0.
fn radius_not_representable<T: Tier>() {
    let light = SpotLight {
        radius: 0.1,
        ..SpotLight::VRML97
    };
    let compiled = compile::<T>(&light);
    let r = 0.1f32 as f64;
    // The f32 radius rounded to the format, and its neighbours.
    let at = rounded([0.0, 0.0, -r]);
    for k in -4..=4 {
        let p = [0.0, 0.0, at[2] + k as f64 * STEP];
        check::<T>(&light, &compiled, p);
        let q = [0.6 * (-p[2]), 0.0, 0.8 * p[2]];
        check::<T>(&light, &compiled, q);
    }
    assert_eq!(eval(&compiled, [0.0, 0.0, -0.09]).light, 1.0, "{}", T::NAME);
    assert_eq!(eval(&compiled, [0.0, 0.0, -0.11]).light, 0.0, "{}", T::NAME);
    assert_eq!(
        reference::light_arriving(&light, rounded([0.0, 0.0, -0.09])),
        1.0
    );
    assert_eq!(
        reference::light_arriving(&light, rounded([0.0, 0.0, -0.11])),
        0.0
    );
}

#[test]
fn radius_not_representable_is_within_the_contract() {
    radius_not_representable::<Fast>();
    radius_not_representable::<Precise>();
}

/// radius 0 lights exactly the apex: intensity × 1/max(c1, 1) there, 0 everywhere else.
fn radius_zero<T: Tier>() {
    for (c1, intensity, expected) in [
        (2.0f32, 0.5f32, 0.25),
        (1.0, 1.0, 1.0),
        (0.0, 0.5, 0.5),
        (4.0, 1.0, 0.25),
    ] {
        let light = SpotLight {
            radius: 0.0,
            location: [1.0, 2.0, 3.0],
            attenuation: [c1, 0.0, 0.0],
            intensity,
            ..SpotLight::VRML97
        };
        let compiled = compile::<T>(&light);
        let apex = [1.0, 2.0, 3.0];
        assert_eq!(reference::light_arriving(&light, apex), expected);
        assert_eq!(
            eval(&compiled, apex).light,
            expected,
            "{}: apex, {light:?}",
            T::NAME
        );
        for offset in [
            [0.0, 0.0, -STEP],
            [0.0, 0.0, STEP],
            [STEP, 0.0, 0.0],
            [-STEP, 0.0, 0.0],
            [0.0, STEP, 0.0],
            [0.0, -STEP, 0.0],
            [STEP, STEP, -STEP],
            [0.0, 0.0, -1.0],
            [0.0, 0.0, -1000.0],
        ] {
            let p = add(apex, offset);
            assert_eq!(reference::light_arriving(&light, p), 0.0, "reference {p:?}");
            let out = check::<T>(&light, &compiled, p);
            assert_eq!(out.light, 0.0, "{}: {p:?} lit with radius 0", T::NAME);
        }
    }
}

#[test]
fn radius_zero_lights_only_the_apex() {
    radius_zero::<Fast>();
    radius_zero::<Precise>();
}

// ---------------------------------------------------------------------------------------------
// The apex
// ---------------------------------------------------------------------------------------------

/// The crate's documented apex choice: θ = 0 (spot 1), dL = 0 (attenuation 1/max(c1, 1)),
/// L = −direction; the same in the reference and every tier.
fn apex<T: Tier>() {
    for (c1, exact) in [
        (0.0f32, Some(1.0)),
        (0.5, Some(1.0)),
        (1.0, Some(1.0)),
        (2.0, Some(0.5)),
        (4.0, Some(0.25)),
        (3.0, None),
        (1000.0, None),
    ] {
        for on in [true, false] {
            let light = SpotLight {
                location: [0.5, -0.25, 2.0],
                direction: [1.0, 2.0, -3.0],
                beam_width: 0.1,
                cut_off_angle: 0.2,
                attenuation: [c1, 0.5, 0.25],
                intensity: 0.5,
                on,
                ..SpotLight::VRML97
            };
            let compiled = compile::<T>(&light);
            let p = widen(light.location);
            let g = reference::geometry(&light, p);
            assert_eq!((g.angle, g.distance), (0.0, 0.0));
            let expected_attenuation = 1.0 / (c1 as f64).max(1.0);
            assert_eq!(reference::spot_factor(&light, p), 1.0);
            assert_eq!(reference::attenuation(&light, p), expected_attenuation);
            let expected_light = if on { 0.5 * expected_attenuation } else { 0.0 };
            assert_eq!(reference::light_arriving(&light, p), expected_light);
            let out = check::<T>(&light, &compiled, p);
            assert_eq!(out.spot, 1.0, "{}: apex spot, {light:?}", T::NAME);
            if let Some(a) = exact {
                assert_eq!(out.attenuation, a, "{}: apex attenuation, c1 {c1}", T::NAME);
                let l = if on { 0.5 * a } else { 0.0 };
                assert_eq!(out.light, l, "{}: apex light, {light:?}", T::NAME);
            }
            if !on {
                assert_eq!(out.light, 0.0);
            }
        }
    }
}

#[test]
fn apex_is_spot_one_distance_zero() {
    apex::<Fast>();
    apex::<Precise>();
}

// ---------------------------------------------------------------------------------------------
// Attenuation
// ---------------------------------------------------------------------------------------------

/// A light with a ramp, away from the origin, for grids.
fn ramp_light(attenuation: [f32; 3]) -> SpotLight {
    SpotLight {
        location: [0.5, 0.5, 1.0],
        direction: [0.1, -0.2, -1.0],
        beam_width: 0.3,
        cut_off_angle: 0.9,
        attenuation,
        color: [1.0, 0.5, 0.25],
        ..SpotLight::VRML97
    }
}

fn attenuation_zero_is_one<T: Tier>() {
    let zero = ramp_light([0.0, 0.0, 0.0]);
    let one = ramp_light([1.0, 0.0, 0.0]);
    let half = ramp_light([0.5, 0.0, 0.0]);
    let (cz, co, ch) = (compile::<T>(&zero), compile::<T>(&one), compile::<T>(&half));
    for c in [&cz, &co, &ch] {
        assert!(!c.kernel().attenuation, "{}: {:?}", T::NAME, c.kernel());
        assert!(c.kernel().ramp);
    }
    for p in grid([0.5, 0.5, -5.0], 6.0, 5) {
        let q = point_from_f64(p);
        let p = rounded(p);
        for (l, c) in [(&zero, &cz), (&half, &ch)] {
            assert_eq!(c.at(q), co.at(q), "{}: light at {p:?}, {l:?}", T::NAME);
            assert_eq!(c.spot(q), co.spot(q), "{}: spot at {p:?}", T::NAME);
            assert_eq!(c.attenuation(q), co.attenuation(q), "{}: at {p:?}", T::NAME);
            assert_eq!(c.color(q), co.color(q), "{}: colour at {p:?}", T::NAME);
            assert_eq!(c.attenuation(q).to_f64(), 1.0, "{}: {p:?}", T::NAME);
            assert_eq!(
                reference::light_arriving(l, p),
                reference::light_arriving(&one, p)
            );
            assert_eq!(reference::attenuation(l, p), 1.0);
        }
        check::<T>(&zero, &cz, p);
        check::<T>(&half, &ch, p);
    }
}

#[test]
fn attenuation_zero_and_below_one_never_amplify() {
    attenuation_zero_is_one::<Fast>();
    attenuation_zero_is_one::<Precise>();
}

/// attenuation() is "the attenuation factor at point, whatever the radius": c1 + c2·r ≤ 1 (here
/// 0.5 + 0.01·40 = 0.9) makes it 1 inside the radius, but not beyond it (1/1.1 at dL = 60).
fn attenuation_beyond_radius<T: Tier>() {
    let light = SpotLight {
        attenuation: [0.5, 0.01, 0.0],
        radius: 40.0,
        ..SpotLight::VRML97
    };
    let compiled = compile::<T>(&light);
    for z in [-10.0, -40.0] {
        let out = check::<T>(&light, &compiled, [0.0, 0.0, z]);
        assert_eq!(out.attenuation, 1.0, "{}: z {z}", T::NAME);
        assert_eq!(out.light, 1.0, "{}: z {z}", T::NAME);
    }
    for z in [-60.0, -100.0, -1000.0] {
        // Reference: 1 / (0.5 + 0.01·|z|) < 1.
        let p = [0.0, 0.0, z];
        assert!(reference::attenuation(&light, p) < 0.91);
        let out = check::<T>(&light, &compiled, p);
        assert_eq!(out.light, 0.0, "{}: z {z}", T::NAME);
    }
}

#[test]
fn attenuation_factor_beyond_the_radius() {
    attenuation_beyond_radius::<Fast>();
    attenuation_beyond_radius::<Precise>();
}

fn attenuation_exact<T: Tier>() {
    // c1 = 4: exactly 0.25 everywhere (c2 = c3 = 0), in both tiers.
    let light = SpotLight {
        attenuation: [4.0, 0.0, 0.0],
        ..SpotLight::VRML97
    };
    let compiled = compile::<T>(&light);
    assert!(compiled.kernel().attenuation);
    for z in [-STEP, -1.0, -3.5, -99.0] {
        let out = check::<T>(&light, &compiled, [0.0, 0.0, z]);
        assert_eq!(out.attenuation, 0.25, "{}: z {z}", T::NAME);
        assert_eq!(out.light, 0.25, "{}: z {z}", T::NAME);
        assert_eq!(reference::light_arriving(&light, [0.0, 0.0, z]), 0.25);
    }
    // c2 = 1 at distance 1, c3 = 1 at distance 1: 1/2; c2 = 1, c3 = 2 at 2: 1/(1+2+8) → bracket.
    for (attenuation, z, exact) in [
        ([1.0f32, 1.0, 0.0], -1.0, Some(0.5)),
        ([1.0, 0.0, 1.0], -1.0, Some(0.5)),
        ([0.0, 0.0, 1.0], -4.0, Some(0.0625)),
        ([0.0, 1.0, 0.0], -8.0, Some(0.125)),
        ([1.0, 1.0, 2.0], -2.0, None),
    ] {
        let light = SpotLight {
            attenuation,
            ..SpotLight::VRML97
        };
        let compiled = compile::<T>(&light);
        let out = check::<T>(&light, &compiled, [0.0, 0.0, z]);
        if let Some(a) = exact {
            assert_eq!(reference::attenuation(&light, [0.0, 0.0, z]), a);
            assert_eq!(out.attenuation, a, "{}: {attenuation:?} at z {z}", T::NAME);
            assert_eq!(out.light, a, "{}: {attenuation:?} at z {z}", T::NAME);
        }
    }
}

#[test]
fn attenuation_exact_values() {
    attenuation_exact::<Fast>();
    attenuation_exact::<Precise>();
}

/// c2 or c3 = 1e6: at distance 1 the attenuation is ~1e-6, 0 in fast, within the bracket in
/// precise (and everywhere).
fn attenuation_huge_coefficient<T: Tier>(attenuation: [f32; 3]) {
    let light = SpotLight {
        attenuation,
        ..SpotLight::VRML97
    };
    let compiled = compile::<T>(&light);
    assert!(compiled.kernel().attenuation);
    assert!(!compiled.kernel().dark);
    let p = [0.0, 0.0, -1.0];
    let a = reference::attenuation(&light, p);
    let sum: f64 = attenuation.iter().map(|&c| c as f64).sum();
    assert_eq!(a, 1.0 / sum, "{attenuation:?}");
    assert!(a < 1.1e-6);
    let out = check::<T>(&light, &compiled, p);
    if T::NAME == "fast" {
        assert_eq!(out.attenuation, 0.0, "fast: {attenuation:?}");
        assert_eq!(out.light, 0.0, "fast: {attenuation:?}");
    }
    for z in [-STEP, -1e-4, -1e-3, -0.01, -0.1, -0.5, -2.0, -50.0] {
        check::<T>(&light, &compiled, [0.0, 0.0, z]);
        check::<T>(&light, &compiled, [0.3 * z, 0.2 * z, z]);
    }
}

#[test]
fn attenuation_huge_c2_and_c3() {
    for attenuation in [[1.0, 1e6, 0.0], [1.0, 0.0, 1e6], [0.0, 1e6, 0.0]] {
        attenuation_huge_coefficient::<Fast>(attenuation);
        attenuation_huge_coefficient::<Precise>(attenuation);
    }
}

/// Coefficients of 1e-30 behave as 0: attenuation 1 within q (and the same light as c = 0).
fn attenuation_tiny<T: Tier>() {
    for radius in [100.0, 1e30] {
        for attenuation in [
            [1e-30f32, 1e-30, 1e-30],
            [1.0, 1e-30, 0.0],
            [1.0, 0.0, 1e-30],
            [1e-30, 0.0, 0.0],
        ] {
            let light = SpotLight {
                attenuation,
                radius,
                ..ramp_light(attenuation)
            };
            let compiled = compile::<T>(&light);
            let plain = compile::<T>(&SpotLight {
                attenuation: [0.0; 3],
                ..light
            });
            for p in grid([0.5, 0.5, -20.0], 20.0, 3) {
                let out = check::<T>(&light, &compiled, p);
                assert!(
                    (out.attenuation - 1.0).abs() <= T::CONTRACT.output_step,
                    "{}: attenuation {} at {p:?}, {light:?}",
                    T::NAME,
                    out.attenuation
                );
                let base = eval(&plain, rounded(p));
                assert!(
                    (out.light - base.light).abs() <= T::CONTRACT.output_step,
                    "{}: light {} vs {} without attenuation at {p:?}",
                    T::NAME,
                    out.light,
                    base.light
                );
            }
        }
    }
}

#[test]
fn attenuation_tiny_coefficients_behave_as_zero() {
    attenuation_tiny::<Fast>();
    attenuation_tiny::<Precise>();
}

/// c1 = 1e6: below half a level everywhere in both tiers, so the light is dark.
fn attenuation_dark<T: Tier>() {
    for attenuation in [[1e6f32, 0.0, 0.0], [1e6, 1.0, 1.0]] {
        let light = SpotLight {
            attenuation,
            ..SpotLight::VRML97
        };
        let compiled = compile::<T>(&light);
        assert!(compiled.kernel().dark, "{}: {light:?}", T::NAME);
        for p in grid([0.0, 0.0, -5.0], 5.0, 4)
            .into_iter()
            .chain([[0.0; 3], [0.0, 0.0, -STEP]])
        {
            let out = check::<T>(&light, &compiled, p);
            assert_eq!(out.light, 0.0, "{}: {p:?}", T::NAME);
            assert_eq!(out.color, [0.0; 3], "{}: {p:?}", T::NAME);
        }
    }
}

#[test]
fn attenuation_c1_huge_is_dark() {
    attenuation_dark::<Fast>();
    attenuation_dark::<Precise>();
}

// ---------------------------------------------------------------------------------------------
// on, intensity, colour
// ---------------------------------------------------------------------------------------------

fn off_and_zero_intensity<T: Tier>() {
    for light in [
        SpotLight {
            on: false,
            ..ramp_light([1.0, 0.1, 0.0])
        },
        SpotLight {
            intensity: 0.0,
            ..ramp_light([1.0, 0.1, 0.0])
        },
        SpotLight {
            on: false,
            ..SpotLight::VRML97
        },
        SpotLight {
            intensity: 0.0,
            ..SpotLight::VRML97
        },
    ] {
        let compiled = compile::<T>(&light);
        assert!(compiled.kernel().dark, "{}: {light:?}", T::NAME);
        for p in grid([0.5, 0.5, -5.0], 6.0, 4)
            .into_iter()
            .chain([widen(light.location)])
        {
            let out = check::<T>(&light, &compiled, p);
            assert_eq!(out.light, 0.0, "{}: {p:?}, {light:?}", T::NAME);
            assert_eq!(out.color, [0.0; 3], "{}: {p:?}", T::NAME);
            assert_eq!(reference::light_arriving(&light, rounded(p)), 0.0);
            assert_eq!(reference::color(&light, rounded(p)), [0.0; 3]);
        }
    }
}

#[test]
fn off_or_zero_intensity_is_dark() {
    off_and_zero_intensity::<Fast>();
    off_and_zero_intensity::<Precise>();
}

fn half_intensity<T: Tier>() {
    let light = SpotLight {
        intensity: 0.5,
        ..SpotLight::VRML97
    };
    let compiled = compile::<T>(&light);
    assert!(!compiled.kernel().dark);
    for z in [-STEP, -1.0, -42.0, -100.0] {
        let p = [0.0, 0.0, z];
        assert_eq!(reference::light_arriving(&light, p), 0.5);
        let out = eval(&compiled, p);
        assert_eq!(out.light, 0.5, "{}: z {z}", T::NAME);
        assert_eq!(out.color, [0.5; 3], "{}: z {z}", T::NAME);
    }
    for p in grid([0.0, 0.0, -5.0], 6.0, 3) {
        check::<T>(&light, &compiled, p);
    }
}

#[test]
fn intensity_half_on_axis_is_exact() {
    half_intensity::<Fast>();
    half_intensity::<Precise>();
}

fn colour<T: Tier>() {
    let light = SpotLight {
        color: [1.0, 0.5, 0.0],
        ..ramp_light([1.0, 0.05, 0.01])
    };
    let compiled = compile::<T>(&light);
    let q = T::CONTRACT.output_step;
    for p in grid([0.5, 0.5, -5.0], 6.0, 5) {
        // `check` brackets each colour channel by the reference's light × colour.
        let out = check::<T>(&light, &compiled, p);
        let p = rounded(p);
        let b = T::CONTRACT.bracket(&light, p);
        for (i, c) in [1.0, 0.5, 0.0].into_iter().enumerate() {
            let (lo, hi) = (b.light.lo * c - q, b.light.hi * c + q);
            assert!(
                (lo..=hi).contains(&out.color[i]),
                "{}: colour[{i}] = {} vs the reference's light × {c} in [{lo}, {hi}] at {p:?}",
                T::NAME,
                out.color[i],
            );
        }
        assert_eq!(out.color[0], out.light, "{}: colour 1 at {p:?}", T::NAME);
        assert_eq!(out.color[2], 0.0, "{}: colour 0 at {p:?}", T::NAME);
        let r = reference::color(&light, p);
        let a = reference::light_arriving(&light, p);
        assert_eq!(r, [a, a * 0.5, 0.0]);
    }
}

#[test]
fn colour_scales_the_light() {
    colour::<Fast>();
    colour::<Precise>();
}

// ---------------------------------------------------------------------------------------------
// The reference's diffuse and ambient terms
// ---------------------------------------------------------------------------------------------

/// Light at the origin along −z, BW 0.3, CO 0.6, attenuation (1, 0.5, 0.25), intensity 0.8,
/// colour (1, 0.5, 0.25), ambientIntensity 0.5, radius 10.
fn surface_light() -> SpotLight {
    SpotLight {
        ambient_intensity: 0.5,
        attenuation: [1.0, 0.5, 0.25],
        beam_width: 0.3,
        color: [1.0, 0.5, 0.25],
        cut_off_angle: 0.6,
        intensity: 0.8,
        radius: 10.0,
        ..SpotLight::VRML97
    }
}

fn assert_close3(a: [f64; 3], b: [f64; 3], what: &str) {
    for i in 0..3 {
        assert!(
            (a[i] - b[i]).abs() <= 1e-12,
            "{what}: [{i}] {} vs expected {}",
            a[i],
            b[i]
        );
    }
}

#[test]
fn reference_diffuse_hand_computed() {
    let light = surface_light();
    let material = [1.0, 1.0, 0.5];
    let p = [0.0, 0.0, -2.0];
    // dL = 2: attenuation 1/(1 + 1 + 1) = 1/3; on the axis: spot 1; L = (0, 0, 1).
    let k = 0.8f32 as f64 / 3.0;
    let colour = [1.0, 0.5, 0.25];
    let expected = |n_dot_l: f64| {
        [
            k * colour[0] * material[0] * n_dot_l,
            k * colour[1] * material[1] * n_dot_l,
            k * colour[2] * material[2] * n_dot_l,
        ]
    };
    assert_close3(
        reference::diffuse(&light, p, [0.0, 0.0, 1.0], material),
        expected(1.0),
        "N = L",
    );
    assert_close3(
        reference::diffuse(&light, p, [0.0, 0.6, 0.8], material),
        expected(0.8),
        "N·L = 0.8",
    );
    // N·L clipped at 0: a normal facing away, or perpendicular.
    for n in [[0.0, 0.0, -1.0], [0.0, 0.6, -0.8], [1.0, 0.0, 0.0]] {
        assert_eq!(
            reference::diffuse(&light, p, n, material),
            [0.0; 3],
            "normal {n:?}"
        );
    }
    // In the ramp, midway between BW and CO: spot 0.5; L = −(sin a, 0, −cos a).
    let a = (0.3f32 as f64 + 0.6f32 as f64) / 2.0;
    let q = [2.0 * a.sin(), 0.0, -2.0 * a.cos()];
    assert!((reference::spot_factor(&light, q) - 0.5).abs() <= 1e-12);
    let to_light = [-a.sin(), 0.0, a.cos()];
    let d = reference::diffuse(&light, q, to_light, material);
    let e = expected(1.0).map(|x| x * 0.5);
    assert_close3(d, e, "ramp midway, N = L");
    let d = reference::diffuse(&light, q, [0.0, 0.0, 1.0], material);
    assert_close3(d, e.map(|x| x * a.cos()), "ramp midway, N = +z");
    // Outside the cone or beyond the radius: 0 whatever the normal.
    for p in [[2.0, 0.0, -2.0], [0.0, 0.0, -10.5], [0.0, 0.0, 1.0]] {
        let to_light = unit(scale(p, -1.0));
        assert_eq!(reference::diffuse(&light, p, to_light, material), [0.0; 3]);
    }
    // At the apex L = −direction = (0, 0, 1), dL = 0, spot 1.
    let apex = [0.0; 3];
    assert_close3(
        reference::diffuse(&light, apex, [0.0, 0.0, 1.0], material),
        [
            0.8f32 as f64,
            0.8f32 as f64 * 0.5,
            0.8f32 as f64 * 0.25 * 0.5,
        ],
        "apex, N = −direction",
    );
    assert_eq!(
        reference::diffuse(&light, apex, [0.0, 0.0, -1.0], material),
        [0.0; 3]
    );
}

#[test]
fn reference_ambient_only_inside_the_cone() {
    let light = surface_light();
    let material = [1.0, 0.8, 0.5];
    let k_material = 0.2;
    let p = [0.0, 0.0, -2.0];
    // attenuation 1/3 × spot 1 × ambientIntensity 0.5 × colour × material × 0.2.
    let expected = [
        0.5 / 3.0 * material[0] * k_material,
        0.5 / 3.0 * 0.5 * material[1] * k_material,
        0.5 / 3.0 * 0.25 * material[2] * k_material,
    ];
    assert_close3(
        reference::ambient(&light, p, material, k_material),
        expected,
        "on axis",
    );
    // In the ramp midway: half of it.
    let a = (0.3f32 as f64 + 0.6f32 as f64) / 2.0;
    let q = [0.0, 2.0 * a.sin(), -2.0 * a.cos()];
    assert_close3(
        reference::ambient(&light, q, material, k_material),
        expected.map(|x| x * 0.5),
        "ramp midway",
    );
    // Outside the cone, behind, in the plane, beyond the radius, and off: no ambient at all.
    for p in [
        [2.0, 0.0, -2.0],
        [0.0, 0.0, 3.0],
        [1.0, 1.0, 0.0],
        [0.0, 0.0, -10.0 - STEP],
    ] {
        assert_eq!(
            reference::ambient(&light, p, material, k_material),
            [0.0; 3],
            "{p:?}"
        );
    }
    let off = SpotLight { on: false, ..light };
    assert_eq!(reference::ambient(&off, p, material, k_material), [0.0; 3]);
    // ambientIntensity 0: none anywhere.
    let none = SpotLight {
        ambient_intensity: 0.0,
        ..light
    };
    assert_eq!(reference::ambient(&none, p, material, k_material), [0.0; 3]);
    // At the radius (inclusive): present.
    let at = [0.0, 0.0, -10.0];
    let atten = 1.0 / (1.0 + 5.0 + 25.0);
    assert_close3(
        reference::ambient(&light, at, [1.0; 3], 1.0),
        [0.5 * atten, 0.25 * atten, 0.125 * atten],
        "at the radius",
    );
}
