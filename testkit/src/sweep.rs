//! The dense sweep over the spec's extremes, shared by `tests/sweep.rs` (which asserts the
//! contracts) and `examples/accuracy.rs` (which reports the errors): 19 lights, angles densest
//! in the ramp and at both edges, distances from 1e-4 to beyond the radius, four azimuths.

use crate::contract::bracket_placed;
use crate::geometry::{local_point, point_at};
use core::f32::consts::FRAC_PI_2 as HALF_PI_F32;
use spotlight::{
    point_from_f64, point_on_line, point_to_f64, reference, Affine, Contract, Evaluate,
};
use spotlight::{Level, Light, Point, SpotLight, Tier};
use std::f64::consts::{FRAC_PI_2, PI};

/// A light under test, with the ancestor transform that places it.
pub struct Case {
    pub name: &'static str,
    pub light: SpotLight,
    pub ancestors: Affine,
}

fn case(name: &'static str, light: SpotLight) -> Case {
    Case {
        name,
        light,
        ancestors: Affine::IDENTITY,
    }
}

/// The soft spot of the benchmark scenes.
pub fn soft() -> SpotLight {
    crate::scenes::SOFT
}

pub fn cases() -> Vec<Case> {
    let s = soft();
    vec![
        case("VRML97 default", SpotLight::VRML97),
        case("soft spot", s),
        case(
            "cone 1e-3 hard",
            SpotLight {
                beam_width: 1e-3,
                cut_off_angle: 1e-3,
                radius: 1e4,
                ..s
            },
        ),
        case(
            "cone 1e-3 ramp",
            SpotLight {
                beam_width: 0.5e-3,
                cut_off_angle: 1e-3,
                radius: 1e4,
                ..s
            },
        ),
        case(
            "penumbra 1e-4",
            SpotLight {
                beam_width: 0.5,
                cut_off_angle: 0.5001,
                ..s
            },
        ),
        case(
            "penumbra 1e-4 at 1e-3",
            SpotLight {
                beam_width: 0.9e-3,
                cut_off_angle: 1e-3,
                ..s
            },
        ),
        case(
            "beamWidth == cutOffAngle",
            SpotLight {
                beam_width: 0.6,
                cut_off_angle: 0.6,
                ..s
            },
        ),
        case(
            "hemisphere (pi/2)",
            SpotLight {
                beam_width: 0.5,
                cut_off_angle: HALF_PI_F32,
                ..s
            },
        ),
        case("radius 0", SpotLight { radius: 0.0, ..s }),
        case(
            "huge radius",
            SpotLight {
                radius: 1e30,
                attenuation: [1.0, 1e-6, 0.0],
                ..s
            },
        ),
        case(
            "c2 = 1e6",
            SpotLight {
                attenuation: [0.0, 1e6, 0.0],
                ..s
            },
        ),
        case(
            "c3 = 1e6",
            SpotLight {
                attenuation: [0.0, 0.0, 1e6],
                ..s
            },
        ),
        case(
            "c1 < 1",
            SpotLight {
                attenuation: [0.25, 0.0, 0.0],
                ..s
            },
        ),
        case(
            "tiny coefficients",
            SpotLight {
                attenuation: [1e-30, 1e-30, 1e-30],
                ..s
            },
        ),
        case(
            "tiny direction",
            SpotLight {
                direction: [1e-38, -2e-38, -1e-45],
                ..s
            },
        ),
        case(
            "huge direction",
            SpotLight {
                direction: [3e38, -1e38, -3e38],
                ..s
            },
        ),
        case(
            "at the format's corner",
            SpotLight {
                location: [-32767.0, -32767.0, 0.0],
                direction: [1.0, 1.0, -0.2],
                radius: 1e6,
                ..s
            },
        ),
        Case {
            name: "non-uniform scale",
            light: s,
            ancestors: Affine::translation([1.0, -2.0, 0.5])
                .then_apply(&Affine::rotation([1.0, 2.0, 3.0], 0.7))
                .then_apply(&Affine::scale([2.0, 1.0, 0.5])),
        },
        Case {
            name: "rotated, uniform scale 3",
            light: s,
            ancestors: Affine::rotation([0.0, 1.0, 0.0], 0.3).then_apply(&Affine::scale([3.0; 3])),
        },
    ]
}

/// Local points for `light`: angles densest in the ramp and at both edges, distances from 1e-4 to
/// beyond the radius (and exactly the radius), four azimuths.
pub fn points(light: &SpotLight) -> Vec<[f64; 3]> {
    let cut = (light.cut_off_angle as f64).min(FRAC_PI_2);
    let beam = (light.beam_width as f64).min(cut);
    let mut angles: Vec<f64> = (0..=120).map(|i| PI * i as f64 / 120.0).collect();
    let pen = (cut - beam).max(1e-6);
    angles.extend((0..=200).map(|i| beam - 0.1 * pen + 1.2 * pen * i as f64 / 200.0));
    for edge in [beam, cut] {
        angles.extend((-20..=20).map(|i| edge + i as f64 * 2e-6));
        angles.extend((-20..=20).map(|i| edge + i as f64 * 1e-3));
    }
    angles.retain(|a| (0.0..=PI).contains(a));
    let radius = (light.radius as f64).clamp(1e-3, 2e4);
    let mut distances: Vec<f64> = (0..=48)
        .map(|i| 1e-4 * (1.1 * radius / 1e-4).powf(i as f64 / 48.0))
        .collect();
    distances.push(radius);
    let mut out = vec![light.location.map(f64::from)];
    for &theta in &angles {
        for &dist in &distances {
            for k in 0..4 {
                let phi = 0.4 + k as f64 * FRAC_PI_2;
                out.push(point_at(light, theta, phi, dist));
            }
        }
    }
    out
}

/// The worst cases of one tier or backend over the sweep.
#[derive(Default)]
pub struct Worst {
    pub points: usize,
    pub violations: usize,
    /// max |tier − reference at the rounded point| where the contract's perturbation crosses no
    /// edge or ramp and changes the light by less than q, in output steps.
    pub flat_error: f64,
    pub flat_where: String,
    /// The largest fraction of the contract's angle and distance tolerances (scaled together)
    /// that any point needed, to 1/64.
    pub budget_used: f64,
    pub budget_where: String,
    /// The largest angle perturbation any point needed (with the contract's distance
    /// tolerance), in radians, to 1/64 of δθ.
    pub angle_needed: f64,
    pub angle_where: String,
    /// Σ (tier − reference at the rounded point)² over every point, for the RMS.
    pub squares: f64,
    /// max |tier − reference at the rounded point| over the points [`interior`] admits: the
    /// error a user sees, the same yardstick for every tier and backend.
    pub interior_error: f64,
    pub interior_where: String,
}

/// Whether the local point `p` is away from the light's edges by more than the loosest
/// contract's tolerances: 0.03 rad from beamWidth and cutOffAngle, 7 % from the radius, and far
/// enough from the apex (5·10⁻⁴) that the point format's resolution moves its angle by less.
pub fn interior(light: &SpotLight, p: [f64; 3]) -> bool {
    let g = reference::geometry(light, p);
    let cut = (light.cut_off_angle as f64).min(FRAC_PI_2);
    let beam = (light.beam_width as f64).min(cut);
    let radius = light.radius as f64;
    (g.angle - cut).abs() > 0.03
        && (g.angle - beam).abs() > 0.03
        && (g.distance - radius).abs() > 0.07 * radius
        && g.distance > 5e-4
}

impl Worst {
    /// The RMS of tier − reference over every point (edges included).
    pub fn rms(&self) -> f64 {
        (self.squares / self.points as f64).sqrt()
    }
}

/// The smallest tolerance t in [0, max] with `ok(t)`, to 1/64 of `max` (`ok` is monotone).
fn needed(max: f64, ok: impl Fn(f64) -> bool) -> f64 {
    if ok(0.0) {
        return 0.0;
    }
    let (mut lo, mut hi) = (0.0, max);
    for _ in 0..6 {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// Sweeps every case with `E`.
pub fn sweep<E: Evaluate>() -> Worst {
    let mut w = Worst::default();
    for case in cases() {
        let compiled = E::compile_placed(&case.light, &case.ancestors).expect("compiles");
        for local in points(&case.light) {
            let world = case.ancestors.apply(local);
            if world.iter().any(|x| x.abs() > 32767.0) {
                continue;
            }
            let point = point_from_f64(world);
            let out = E::to_f64(compiled.at(point));
            w.record(E::CONTRACT, &case, point, out, || {
                format!("{}, local point {local:.6?}", case.name)
            });
        }
    }
    w
}

/// Points along each row of [`rows`].
pub const ROW_POINTS: usize = 144;

/// Rows for `light` in its local frame, as (start, end): chords across the cone through its
/// axis in three directions, from 1.3 × cutOffAngle (at most just short of π/2) on one side to
/// the other, at slant distances from 10⁻² to beyond the radius, and one along the axis from
/// next to the apex to beyond the radius.
pub fn rows(light: &SpotLight) -> Vec<([f64; 3], [f64; 3])> {
    let cut = (light.cut_off_angle as f64).min(FRAC_PI_2);
    let wide = (1.3 * cut).min(FRAC_PI_2 - 0.01);
    let radius = (light.radius as f64).clamp(1e-2, 2e4);
    let mut out = vec![(
        point_at(light, 0.0, 0.0, 1e-3),
        point_at(light, 0.0, 0.0, 1.1 * radius),
    )];
    for i in 0..=8 {
        let dist = 1e-2 * (1.1 * radius / 1e-2).powf(i as f64 / 8.0);
        for phi in [0.4, 0.4 + FRAC_PI_2, 1.1] {
            out.push((
                point_at(light, wide, phi, dist),
                point_at(light, wide, phi + PI, dist),
            ));
        }
    }
    out
}

/// Sweeps every case's [`rows`] with tier `T`'s [`Light::along`], each point against the
/// reference as the point sweep checks it.
pub fn row_sweep<T: Tier>() -> Worst {
    let mut w = Worst::default();
    let mut levels = [Level::<T>::ZERO; ROW_POINTS];
    for case in cases() {
        let compiled = Light::<T>::compile_placed(&case.light, &case.ancestors).expect("compiles");
        for (k, (from, to)) in rows(&case.light).into_iter().enumerate() {
            let (a, b) = (case.ancestors.apply(from), case.ancestors.apply(to));
            if a.iter().chain(&b).any(|x| x.abs() > 32767.0) {
                continue;
            }
            let start = point_from_f64(a);
            let step = point_from_f64([0, 1, 2].map(|i| (b[i] - a[i]) / (ROW_POINTS - 1) as f64));
            compiled.along(start, step, &mut levels);
            for (t, level) in levels.iter().enumerate() {
                let point = point_on_line(start, step, t);
                w.record(T::CONTRACT, &case, point, level.to_f64(), || {
                    format!("{}, row {k}, point {t}", case.name)
                });
            }
        }
    }
    w
}

impl Worst {
    /// Records the output `out` at `point` (in the point format, world frame) for `case`, under
    /// `contract`; `here` names the point.
    fn record(
        &mut self,
        c: Contract,
        case: &Case,
        point: Point,
        out: f64,
        here: impl Fn() -> String,
    ) {
        let (light, q) = (&case.light, c.output_step);
        let world = point_to_f64(point);
        let admitted = |contract: Contract| {
            bracket_placed(&contract, light, &case.ancestors, world)
                .light
                .admits(out, q)
        };
        self.points += 1;
        let rounded = local_point(&case.ancestors, world);
        let error = out - reference::light_arriving(light, rounded);
        self.squares += error * error;
        if interior(light, rounded) && error.abs() > self.interior_error {
            (self.interior_error, self.interior_where) = (error.abs(), here());
        }
        if !admitted(c) {
            self.violations += 1;
            eprintln!("{}: {world:?} gives {out}", here());
            return;
        }
        let bracket = bracket_placed(&c, light, &case.ancestors, world);
        if bracket.spot.hi == bracket.spot.lo && bracket.light.hi - bracket.light.lo < q {
            let e = error.abs() / q;
            if e > self.flat_error {
                (self.flat_error, self.flat_where) = (e, here());
            }
        }
        let used = needed(1.0, |t| {
            admitted(Contract {
                angle: t * c.angle,
                distance: t * c.distance,
                ..c
            })
        });
        if used > self.budget_used {
            (self.budget_used, self.budget_where) = (used, here());
        }
        let angle = c.angle
            * needed(1.0, |t| {
                admitted(Contract {
                    angle: t * c.angle,
                    ..c
                })
            });
        if angle > self.angle_needed {
            (self.angle_needed, self.angle_where) = (angle, here());
        }
    }
}
