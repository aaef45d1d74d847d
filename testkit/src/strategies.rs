//! The proptest strategies of the property tests, and their one configuration ([`config`]):
//! one case count, from `PROPTEST_CASES` (default [`DEFAULT_CASES`]), and one place for the
//! regression files, `proptest-regressions/` at the repository root.

use crate::geometry::{frobenius, local_point, point_at, widen};
use core::f32::consts::FRAC_PI_2 as HALF_PI_F32;
use proptest::prelude::*;
use proptest::test_runner::{Config, FailurePersistence, FileFailurePersistence, PersistedSeed};
use spotlight::{point_from_f64, Affine, Point, SpotLight, CONDITION_LIMIT};
use std::any::Any;
use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt;

/// Cases per property unless `PROPTEST_CASES` says otherwise.
pub const DEFAULT_CASES: u32 = 10_000;

/// The case count: `PROPTEST_CASES` (proptest's own variable, for a deeper or a quicker search),
/// or [`DEFAULT_CASES`].
pub fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(DEFAULT_CASES)
}

/// The one configuration of every property test: [`cases`] cases, failures kept in
/// [`Regressions`] and replayed first, and up to one skipped case (`prop_assume`) in 20 (at
/// least proptest's default 1 024), so that a deep run is not cut short by a rate a short one
/// accepts. The strategies keep skips rare by construction: under 0.3 % of the placed cases
/// leave the point format.
pub fn config() -> Config {
    let cases = cases();
    Config {
        cases,
        failure_persistence: Some(Box::new(Regressions)),
        max_global_rejects: (cases / 20).max(Config::default().max_global_rejects),
        ..Config::default()
    }
}

/// The repository root (the kit's parent folder).
const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

/// Where failures persist: `proptest-regressions/<source path>.txt` at the repository root, the
/// test's source path taken relative to the root without a leading `src/` (so the library's own
/// `src/tier/tests.rs`, under proptest's default, lands beside them as `tier/tests.txt`): for example
/// `proptest-regressions/tests/properties.txt`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Regressions;

impl Regressions {
    /// The file for the test source `source` (as `file!()` gives it).
    pub fn file(source: &str) -> String {
        let relative = source.strip_prefix("src/").unwrap_or(source);
        let file = std::path::Path::new(ROOT)
            .join("proptest-regressions")
            .join(relative)
            .with_extension("txt");
        file.to_string_lossy().into_owned()
    }

    fn direct(source: Option<&'static str>) -> Option<FileFailurePersistence> {
        let file: &'static str = Box::leak(Self::file(source?).into_boxed_str());
        Some(FileFailurePersistence::Direct(file))
    }
}

impl FailurePersistence for Regressions {
    fn load_persisted_failures2(&self, source_file: Option<&'static str>) -> Vec<PersistedSeed> {
        Self::direct(source_file).map_or_else(Vec::new, |f| f.load_persisted_failures2(source_file))
    }

    fn save_persisted_failure2(
        &mut self,
        source_file: Option<&'static str>,
        seed: PersistedSeed,
        shrunken_value: &dyn fmt::Debug,
    ) {
        if let Some(mut f) = Self::direct(source_file) {
            f.save_persisted_failure2(source_file, seed, shrunken_value);
        }
    }

    fn box_clone(&self) -> Box<dyn FailurePersistence> {
        Box::new(*self)
    }

    fn eq(&self, other: &dyn FailurePersistence) -> bool {
        other.as_any().is::<Regressions>()
    }

    fn as_any(&self) -> &dyn Any {
        self
    }
}

/// log-uniform in [lo, hi].
pub fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

/// Cut-off angles from 1e-7 rad (the narrowest cone the tiers resolve) to π/2: log-uniform over
/// [1e-3, π/2] two times in three and over [1e-7, 1e-3] the third.
pub fn cut_off() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => log_uniform(1e-3, FRAC_PI_2),
        1 => log_uniform(1e-7, 1e-3),
    ]
}

/// Cones from [`cut_off`], penumbras from 1e-4 rad (or 1 % of a cone narrower than 1e-2 rad) to
/// the whole cone, and hard edges.
pub fn angles() -> impl Strategy<Value = (f32, f32)> {
    prop_oneof![
        // A ramp: beamWidth = cutOffAngle − penumbra.
        cut_off().prop_flat_map(|cut| {
            log_uniform(1e-4f64.min(0.01 * cut), 0.999 * cut)
                .prop_map(move |pen| ((cut - pen) as f32, cut as f32))
        }),
        // A hard edge: beamWidth ≥ cutOffAngle.
        (cut_off(), 0.0..1.0f64).prop_map(|(cut, t)| {
            let beam = cut + t * (FRAC_PI_2 - cut);
            (beam as f32, cut as f32)
        }),
        Just((HALF_PI_F32, HALF_PI_F32)),
    ]
}

/// How far from the origin [`location`] reaches: 2¹⁴, half the point format's range.
pub const LOCATION_REACH: f32 = 16384.0;

/// A location near the origin (within ±100) seven times in eight, the eighth anywhere within
/// ±[`LOCATION_REACH`].
pub fn location() -> impl Strategy<Value = [f32; 3]> {
    prop_oneof![
        7 => prop::array::uniform3(-100.0..100.0f32),
        1 => prop::array::uniform3(-LOCATION_REACH..=LOCATION_REACH),
    ]
}

/// Radii from 1e-2 to 1e4 (log-uniform) most of the time, and the extremes: tiny (1e-6 to 1e-2),
/// exactly 0 (only the apex is lit) and 1e30 (unbounded).
pub fn radius() -> impl Strategy<Value = f32> {
    prop_oneof![
        8 => log_uniform(1e-2, 1e4).prop_map(|r| r as f32),
        1 => log_uniform(1e-6, 1e-2).prop_map(|r| r as f32),
        1 => Just(0.0f32),
        1 => Just(1e30f32),
    ]
}

pub fn coefficient() -> impl Strategy<Value = f32> {
    prop_oneof![
        Just(0.0f32),
        Just(1.0f32),
        log_uniform(1e-6, 1e6).prop_map(|c| c as f32)
    ]
}

pub fn unit_vector() -> impl Strategy<Value = [f64; 3]> {
    (-1.0..1.0f64, 0.0..2.0 * PI).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).sqrt();
        [r * phi.cos(), r * phi.sin(), z]
    })
}

pub fn light() -> impl Strategy<Value = SpotLight> {
    (
        angles(),
        location(),
        (unit_vector(), -30i32..30),
        radius(),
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

/// A point near `light`: at an angle from its axis drawn densest around the cone's edges (in
/// windows no wider than a narrow cone itself), and at a distance from 1e-6 (or a quarter of a
/// smaller radius) to beyond the radius (at most 1.5 × `reach`), or exactly at the radius; in the
/// light's frame, not clamped to the point format.
pub fn point_near(light: SpotLight, reach: f64) -> impl Strategy<Value = [f64; 3]> {
    let (beam, cut) = (light.beam_width as f64, light.cut_off_angle as f64);
    let radius = (light.radius as f64).min(reach);
    let window = |angle: f64, width: f64| {
        let width = width.min(0.5 * angle);
        (angle - width)..(angle + width)
    };
    let (near, far) = (1e-4f64.min(0.25 * radius).max(1e-6), 1.5 * radius.max(1e-3));
    (
        prop_oneof![
            0.0..PI,
            // The ramp, and a little beyond its ends.
            {
                let inner = beam.min(cut);
                let margin = 1e-3f64.min(0.5 * inner);
                (inner - margin)..(cut + margin)
            },
            window(cut, 1e-5),
            window(beam, 1e-5),
        ],
        0.0..2.0 * PI,
        prop_oneof![log_uniform(near, far), Just(radius)],
    )
        .prop_map(move |(theta, phi, dist)| point_at(&light, theta, phi, dist))
}

/// A light from [`light`] and a point near it from [`point_near`], clamped to the point format.
pub fn light_and_point(reach: f64) -> impl Strategy<Value = (SpotLight, [f64; 3])> {
    light().prop_flat_map(move |l| {
        let point = point_near(l, reach).prop_map(|p| p.map(|c| c.clamp(-32767.0, 32767.0)));
        (Just(l), point)
    })
}

/// A scale factor from 1e-3 to 1e3 (log-uniform), negative (a reflection) one time in four.
pub fn scale_factor() -> impl Strategy<Value = f32> {
    (log_uniform(1e-3, 1e3), prop::bool::weighted(0.25))
        .prop_map(|(s, reflect)| if reflect { -s } else { s } as f32)
}

/// A scale whose condition number ‖S‖_F·‖S⁻¹‖_F (about √2·ρ) reaches up to half of
/// [`CONDITION_LIMIT`]: one or two axes squashed by a ratio ρ from 2¹⁸ to that bound (log-uniform)
/// against the others, at a magnitude from 1e-2 to 1e2, each axis reflected one time in four.
pub fn near_limit_scale() -> impl Strategy<Value = [f32; 3]> {
    let most = CONDITION_LIMIT / (2.0 * std::f64::consts::SQRT_2);
    (
        log_uniform(1e-2, 1e2),
        log_uniform(262144.0, most),
        0..3usize,
        prop::bool::ANY,
        prop::array::uniform3(prop::bool::weighted(0.25)),
    )
        .prop_map(|(s, ratio, axis, two, reflect)| {
            std::array::from_fn(|i| {
                let squashed = i == axis || (two && i == (axis + 1) % 3);
                let c = if squashed { s / ratio } else { s };
                if reflect[i] {
                    -c as f32
                } else {
                    c as f32
                }
            })
        })
}

/// A rotation: about any axis by any angle.
pub fn rotation() -> impl Strategy<Value = Affine> {
    (prop::array::uniform3(-1.0..1.0f32), -PI..PI)
        .prop_map(|(axis, angle)| Affine::rotation(axis, angle as f32))
}

/// A composed ancestor transform, as a VRML Transform composes one: translation · rotation ·
/// scaleOrientation · scale · scaleOrientation⁻¹, the scale uniform or not, mild (0.25 to 4) or
/// extreme ([`scale_factor`]: 1e-3 to 1e3, with reflections), or up to half the condition
/// number a light compiles under ([`near_limit_scale`]), its orientation the axes half the time
/// (a scale along the axes) and any rotation the other half (so that the linear part's inverse
/// sums terms of opposite signs).
pub fn ancestors() -> impl Strategy<Value = Affine> {
    (
        prop::array::uniform3(-50.0..50.0f32),
        rotation(),
        prop_oneof![Just(Affine::IDENTITY), rotation()],
        prop_oneof![
            (0.25..4.0f32).prop_map(|s| [s, s, s]),
            prop::array::uniform3(0.25..4.0f32),
            scale_factor().prop_map(|s| [s, s, s]),
            prop::array::uniform3(scale_factor()),
            near_limit_scale(),
        ],
    )
        .prop_map(|(t, rotation, orientation, s)| {
            let undo = Affine {
                // A rotation's inverse is its transpose.
                linear: std::array::from_fn(|r| std::array::from_fn(|c| orientation.linear[c][r])),
                ..Affine::IDENTITY
            };
            Affine::translation(t)
                .then_apply(&rotation)
                .then_apply(&orientation)
                .then_apply(&Affine::scale(s))
                .then_apply(&undo)
        })
}

/// How far from a placed light's apex, in world units, [`placed_light_and_point`] puts points:
/// beyond the point format's width, so that the largest world offsets are reached.
pub const PLACED_REACH: f64 = 40000.0;

/// A light under [`ancestors`] and a point near it in its local frame ([`point_near`]). The
/// light's location is drawn in the world ([`location`]) and carried into the local frame, so
/// that it lies near the point format whatever the scale; the point's local distance is at most
/// [`PLACED_REACH`] over the transform's largest stretch, so that few world points leave the
/// format.
pub fn placed_light_and_point() -> impl Strategy<Value = (SpotLight, Affine, [f64; 3])> {
    (light(), ancestors(), location()).prop_flat_map(|(light, ancestors, world)| {
        let local = local_point(&ancestors, widen(world)).map(|c| c as f32);
        let light = SpotLight {
            location: local,
            ..light
        };
        let stretch = frobenius(ancestors.linear.map(widen));
        (
            Just(light),
            Just(ancestors),
            point_near(light, PLACED_REACH / stretch),
        )
    })
}

/// A line near `light`: from a point around it, with a step from tiny to beyond one world unit
/// (the stepped path's limit), of up to 300 points; some run through the apex, some leave the
/// point format.
pub fn line_near(light: SpotLight) -> impl Strategy<Value = (Point, Point, usize)> {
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

/// A row near `light` for the row path: 1–1 024 points, from a point around the light in a
/// random direction, along the axis (from the apex side or through it), tangent to the cut-off
/// cone, through the apex, or running to the edge of the point format.
pub fn row_near(light: SpotLight) -> impl Strategy<Value = (Point, Point, usize)> {
    let step = prop_oneof![log_uniform(1e-4, 0.9), log_uniform(0.9, 3e4), Just(0.5),];
    (
        point_near(light, 1e3),
        unit_vector(),
        step,
        0u8..5,
        1usize..=1024,
        -1.0f64..1.0,
    )
        .prop_map(move |(p, u, length, kind, n, x)| {
            let l = light.location.map(f64::from);
            let d = crate::geometry::unit(light.direction.map(f64::from));
            let (start, dir) = match kind {
                // Along the axis, from beside the apex.
                1 => ([0, 1, 2].map(|i| l[i] + d[i] * length * x), d),
                // Tangent to the cut-off cone: along a generator, from near the apex.
                2 => {
                    let (s, c) = (light.cut_off_angle as f64).min(1.5).sin_cos();
                    let w = crate::geometry::unit(crate::geometry::cross(d, u));
                    let g = [0, 1, 2].map(|i| c * d[i] + s * w[i]);
                    ([0, 1, 2].map(|i| l[i] + g[i] * length * x.abs()), g)
                }
                // Through the apex.
                3 => ([0, 1, 2].map(|i| l[i] - u[i] * length * (n / 2) as f64), u),
                // Towards the edge of the point format.
                4 => (p.map(|c| c.signum() * 32767.0 + c * 1e-3), u),
                _ => (p, u),
            };
            (
                point_from_f64(start),
                point_from_f64(dir.map(|c| c * length)),
                n,
            )
        })
}

/// Lights whose ramp is wide enough that each tier's angle error moves the spot factor by less
/// than half an output step: 0.1 rad for `fast`, 2e-3 rad for `precise`.
pub fn wide_ramp(min_penumbra: f64) -> impl Strategy<Value = SpotLight> {
    (light(), 0.2..FRAC_PI_2, 0.0..1.0f64).prop_map(move |(l, cut, t)| {
        let pen = min_penumbra + t * (cut - min_penumbra) * 0.99;
        SpotLight {
            cut_off_angle: cut as f32,
            beam_width: (cut - pen.min(cut * 0.99)) as f32,
            ..l
        }
    })
}

/// A coordinate as I16F16 bits: anywhere in the format, near its limits, or small.
fn coordinate_bits() -> impl Strategy<Value = i32> {
    prop_oneof![
        any::<i32>(),
        prop::sample::select(vec![
            i32::MIN,
            i32::MIN + 1,
            -1,
            0,
            1,
            i32::MAX - 1,
            i32::MAX
        ]),
        -(1i32 << 20)..(1 << 20),
    ]
}

/// A point anywhere in the format, its limits included.
fn any_point() -> impl Strategy<Value = Point> {
    [coordinate_bits(), coordinate_bits(), coordinate_bits()]
        .prop_map(|bits| bits.map(spotlight::I16F16::from_bits))
}

/// A displacement: zero (duplicate points), small, a large part of the format's range (a few
/// steps reach its limits), or any.
fn any_step() -> impl Strategy<Value = Point> {
    let bits = |range: std::ops::Range<i32>| {
        [range.clone(), range.clone(), range].prop_map(|b| b.map(spotlight::I16F16::from_bits))
    };
    prop_oneof![
        Just([spotlight::I16F16::ZERO; 3]),
        bits(-4096..4096),
        bits(-(1 << 30)..(1 << 30)),
        any_point(),
    ]
}

/// An LED map as mapping tools lay them out, in its order: pieces of strips (`start + t·step`,
/// saturating at the format's limits), serpentine and row-by-row matrices, duplicated LEDs,
/// stray single LEDs and LEDs at the format's limits, up to about 300 points.
pub fn led_map() -> impl Strategy<Value = Vec<Point>> {
    let on_line = |start: Point, step: Point, t: usize| spotlight::point_on_line(start, step, t);
    let piece = prop_oneof![
        // A strip.
        (any_point(), any_step(), 0usize..40).prop_map(move |(start, step, n)| {
            (0..n).map(|t| on_line(start, step, t)).collect::<Vec<_>>()
        }),
        // A matrix, its rows alternating in direction or not.
        (
            any_point(),
            any_step(),
            any_step(),
            1usize..9,
            1usize..6,
            any::<bool>()
        )
            .prop_map(move |(origin, across, down, width, height, serpentine)| {
                let mut points = Vec::new();
                for row in 0..height {
                    let first = on_line(origin, down, row);
                    for col in 0..width {
                        let col = if serpentine && row % 2 == 1 {
                            width - 1 - col
                        } else {
                            col
                        };
                        points.push(on_line(first, across, col));
                    }
                }
                points
            }),
        // One LED, repeated.
        (any_point(), 1usize..4).prop_map(|(p, n)| vec![p; n]),
    ];
    prop::collection::vec(piece, 0..8).prop_map(|pieces| pieces.concat())
}
