//! The fuzz harness: one function per cargo-fuzz target, each taking the raw input and panicking
//! on a finding. The fuzz targets (`fuzz/fuzz_targets/`) call it, and so does
//! `tests/fuzz_replay.rs`, which replays the committed seeds and regressions in `cargo test`: one
//! harness, not a copy.
//!
//! Inputs are structured with `arbitrary`; [`Encode`] writes the same layout, so that the seeds
//! (the spec's edge cases, [`seeds`]) are built from readable values.

use crate::contract::within_contract;
use crate::geometry::{point_at, unit};
use crate::scenes::SOFT;
use arbitrary::{Arbitrary, Unstructured};
use core::f32::consts::FRAC_PI_2;
use spotlight::float::{LibmLight, MicromathLight};
use spotlight::Placed;
use spotlight::{
    fast::Fast, point_from_f64, point_to_f64, precise::Precise, reference, Affine, CompileError,
    Evaluate, Field, Light, Point, SpotLight, Tier, LOCATION_LIMIT,
};
use spotlight_scene::{Options, PlacedLight, Resolver, Scene, SceneError, Source, Workspace};

/// The ten SpotLight fields, any bit pattern.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq)]
pub struct Fields {
    pub ambient_intensity: f32,
    pub attenuation: [f32; 3],
    pub beam_width: f32,
    pub color: [f32; 3],
    pub cut_off_angle: f32,
    pub direction: [f32; 3],
    pub intensity: f32,
    pub location: [f32; 3],
    pub on: bool,
    pub radius: f32,
}

/// Where the point is: near the light (by angle and distance in its local frame) or anywhere
/// in the point format (raw bits).
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq)]
pub struct Where {
    pub near: bool,
    pub bits: [i32; 3],
    pub angle: f32,
    pub azimuth: f32,
    pub distance: f32,
}

/// An ancestor transform: translation · rotation · scale.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    pub translation: [f32; 3],
    pub axis: [f32; 3],
    pub angle: f32,
    pub scale: [f32; 3],
    pub uniform: bool,
}

/// The `eval` target's input.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq)]
pub struct EvalInput {
    pub fields: Fields,
    pub at: Where,
    pub placement: Option<Placement>,
}

/// The `reaim` target's input.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq)]
pub struct ReaimInput {
    pub fields: Fields,
    pub placement: Option<Placement>,
    pub direction: [f32; 3],
    pub location: [f32; 3],
}

fn decode<'a, T: Arbitrary<'a>>(data: &'a [u8]) -> Option<T> {
    T::arbitrary(&mut Unstructured::new(data)).ok()
}

// ---------------------------------------------------------------------------------------------
// light: validation never panics and names the right field; accepted lights compile
// ---------------------------------------------------------------------------------------------

/// Any field values: `validate` agrees with an independent reading of the spec's ranges, and
/// every accepted light compiles in every tier (or, beyond ±2^30, is refused for its location).
pub fn light(data: &[u8]) {
    let Some(fields) = decode::<Fields>(data) else {
        return;
    };
    let light = fields.at();
    let expected = first_invalid(&light);
    match light.validate() {
        Ok(()) => {
            assert_eq!(expected, None, "validate accepted {light:?}");
            compiles::<Fast>(&light);
            compiles::<Precise>(&light);
        }
        Err(e) => {
            let (field, component) = expected.unwrap_or_else(|| panic!("rejected {light:?}: {e}"));
            assert_eq!((e.field, e.component), (field, component), "{light:?}: {e}");
            let shown = e.to_string();
            assert!(shown.contains(field.vrml_name()), "{shown}");
            assert!(shown.contains("allowed"), "{shown}");
        }
    }
}

/// The first invalid field and component in node order, from the spec's table.
fn first_invalid(l: &SpotLight) -> Option<(Field, Option<u8>)> {
    let unit = |x: f32| (0.0..=1.0).contains(&x);
    let non_negative = |x: f32| x >= 0.0 && x.is_finite();
    let angle = |x: f32| x > 0.0 && x <= FRAC_PI_2;
    let finite = |x: f32| x.is_finite();
    let scalar = |field, ok: bool| (!ok).then_some((field, None));
    let vector = |field, v: [f32; 3], ok: &dyn Fn(f32) -> bool| {
        (0..3).find(|&i| !ok(v[i])).map(|i| (field, Some(i as u8)))
    };
    scalar(Field::AmbientIntensity, unit(l.ambient_intensity))
        .or_else(|| vector(Field::Attenuation, l.attenuation, &non_negative))
        .or_else(|| scalar(Field::BeamWidth, angle(l.beam_width)))
        .or_else(|| vector(Field::Color, l.color, &unit))
        .or_else(|| scalar(Field::CutOffAngle, angle(l.cut_off_angle)))
        .or_else(|| vector(Field::Direction, l.direction, &finite))
        .or_else(|| scalar(Field::Direction, l.direction != [0.0; 3]))
        .or_else(|| scalar(Field::Intensity, unit(l.intensity)))
        .or_else(|| vector(Field::Location, l.location, &finite))
        .or_else(|| scalar(Field::Radius, non_negative(l.radius)))
}

fn compiles<T: Tier>(light: &SpotLight) {
    match Light::<T>::compile(light) {
        Ok(_) => assert!(light
            .location
            .iter()
            .all(|c| (*c as f64).abs() <= LOCATION_LIMIT)),
        Err(CompileError::LocationOutOfRange { component, value }) => {
            assert!(value.abs() > LOCATION_LIMIT, "{}: {light:?}", T::NAME);
            assert_eq!(value, light.location[component as usize] as f64);
        }
        Err(e) => panic!(
            "{}: a valid light fails to compile: {light:?}: {e}",
            T::NAME
        ),
    }
}

impl Fields {
    /// The fields as authored, unchanged.
    pub fn at(&self) -> SpotLight {
        SpotLight {
            ambient_intensity: self.ambient_intensity,
            attenuation: self.attenuation,
            beam_width: self.beam_width,
            color: self.color,
            cut_off_angle: self.cut_off_angle,
            direction: self.direction,
            intensity: self.intensity,
            location: self.location,
            on: self.on,
            radius: self.radius,
        }
    }

    /// A valid light: every field folded into its range (a valid value is kept as it is), the
    /// location within the point format and, below 256, on its 2⁻¹⁶ grid.
    pub fn valid(&self) -> SpotLight {
        let unit = |x: f32| fold(x, 0.0, 1.0);
        let angle = |x: f32| fold(x, f32::MIN_POSITIVE, FRAC_PI_2);
        let on_grid = |x: f32| {
            let x = fold(x, -30000.0, 30000.0);
            if x.abs() < 256.0 {
                (x * 65536.0).round() / 65536.0
            } else {
                x
            }
        };
        let direction =
            if self.direction.iter().all(|c| c.is_finite()) && self.direction != [0.0; 3] {
                self.direction
            } else {
                [0.0, 0.0, -1.0]
            };
        SpotLight {
            ambient_intensity: unit(self.ambient_intensity),
            attenuation: self.attenuation.map(|c| fold(c, 0.0, f32::MAX)),
            beam_width: angle(self.beam_width),
            color: self.color.map(unit),
            cut_off_angle: angle(self.cut_off_angle),
            direction,
            intensity: unit(self.intensity),
            location: self.location.map(on_grid),
            on: self.on,
            radius: fold(self.radius, 0.0, f32::MAX),
        }
    }
}

/// `x` if it lies in [lo, hi]; otherwise |x| clamped into it (NaN → lo).
fn fold(x: f32, lo: f32, hi: f32) -> f32 {
    if (lo..=hi).contains(&x) {
        x
    } else if x.is_nan() {
        lo
    } else {
        x.abs().clamp(lo, hi)
    }
}

impl Placement {
    /// The transform, with scales folded into ±[1/16, 16] (signs kept: reflections) and the
    /// translation into ±1000.
    pub fn affine(&self) -> Affine {
        let scale = |s: f32| {
            let m = fold(s, 1.0 / 16.0, 16.0);
            if s.is_sign_negative() {
                -m
            } else {
                m
            }
        };
        let s = if self.uniform {
            [scale(self.scale[0]); 3]
        } else {
            self.scale.map(scale)
        };
        let finite = |v: [f32; 3]| v.map(|c| if c.is_finite() { c } else { 0.0 });
        Affine::translation(
            self.translation
                .map(|t| fold(t, -1000.0, 1000.0).copysign(t)),
        )
        .then_apply(&Affine::rotation(
            finite(self.axis),
            fold(self.angle, 0.0, 7.0),
        ))
        .then_apply(&Affine::scale(s))
    }
}

// ---------------------------------------------------------------------------------------------
// eval: every tier within its contract, in [0, 1], monotone along rays and in angle
// ---------------------------------------------------------------------------------------------

/// World distance from the apex below which the point format's resolution (2⁻¹⁶) moves the
/// angle by more than the monotonicity check's resolution: 10⁴ · 2⁻¹⁶.
const NEAR_APEX: f64 = 10_000.0 / 65536.0;

/// Monotonicity in angle, per tier and backend (`fast`, `precise`, `f32`, `micromath`): the
/// penumbra from which its angle error moves the spot factor by less than half an output step,
/// and how much the spot factor may then rise between two points 0.01 rad apart (one output
/// step). `micromath` makes no such promise: its square root's error depends on the magnitude,
/// so two points at nearly the same angle can differ by up to δθ / penumbra (findings kept in
/// `fuzz/regressions/eval/micromath-not-monotone*`).
pub const MONOTONE: [(f64, f64); 4] = [
    (0.1, 1.0 / 256.0),
    (2e-3, 1.0 / 65536.0),
    (2e-3, 1.0 / 1048576.0),
    (f64::INFINITY, 0.0),
];

/// A valid light, a point and (maybe) an ancestor transform: every tier evaluates without
/// panic or overflow, within its contract, in [0, 1], and monotone.
pub fn eval(data: &[u8]) {
    let Some(input) = decode::<EvalInput>(data) else {
        return;
    };
    let light = input.fields.valid();
    let ancestors = input.placement.map_or(Affine::IDENTITY, |p| p.affine());
    let Some(world) = input.at.point(&light, &ancestors) else {
        return;
    };
    eval_tier::<Light<Fast>>(&light, &ancestors, world, MONOTONE[0]);
    eval_tier::<Light<Precise>>(&light, &ancestors, world, MONOTONE[1]);
    eval_tier::<LibmLight>(&light, &ancestors, world, MONOTONE[2]);
    eval_tier::<MicromathLight>(&light, &ancestors, world, MONOTONE[3]);
    line_equals_points::<Fast>(&light, &ancestors, world);
    line_equals_points::<Precise>(&light, &ancestors, world);
}

/// The line from `world` through the light's apex and beyond, in 32 steps to the apex: each
/// fixed tier's `along` is its `light` at every point.
fn line_equals_points<T: Tier>(light: &SpotLight, ancestors: &Affine, world: [f64; 3]) {
    let compiled = Light::<T>::compile_placed(light, ancestors).expect("compiles");
    let apex = ancestors.apply(light.location.map(f64::from));
    let start = point_from_f64(world);
    let step = point_from_f64(std::array::from_fn(|i| (apex[i] - world[i]) / 32.0));
    let mut out = [spotlight::Level::<T>::ZERO; 48];
    compiled.along(start, step, &mut out);
    for (t, got) in out.iter().enumerate() {
        let p = spotlight::point_on_line(start, step, t);
        assert_eq!(
            *got,
            compiled.at(p),
            "{}: along differs from light at t = {t} ({:?})\nlight: {light:?}\nancestors: {ancestors:?}\nstart: {world:?}",
            T::NAME,
            point_to_f64(p),
        );
    }
}

impl Where {
    /// The world point, or `None` when it falls outside the point format.
    fn point(&self, light: &SpotLight, ancestors: &Affine) -> Option<[f64; 3]> {
        if !self.near {
            return Some(point_to_f64(self.bits.map(spotlight::I16F16::from_bits)));
        }
        let angle = fold(self.angle, 0.0, core::f32::consts::PI) as f64;
        let azimuth = fold(self.azimuth, 0.0, 7.0) as f64;
        let distance = fold(self.distance, 0.0, 1e4) as f64;
        let world = ancestors.apply(point_at(light, angle, azimuth, distance));
        spotlight::try_point_from_f64(world).map(|_| world)
    }
}

fn eval_tier<E: Evaluate>(
    light: &SpotLight,
    ancestors: &Affine,
    world: [f64; 3],
    (monotone_penumbra, monotone_slack): (f64, f64),
) {
    let compiled = E::compile_placed(light, ancestors)
        .unwrap_or_else(|e| panic!("{}: {light:?} under {ancestors:?}: {e}", E::NAME));
    if let Err(finding) = within_contract(&compiled, light, ancestors, world) {
        panic!("{finding}\nlight: {light:?}\nancestors: {ancestors:?}\npoint: {world:?}");
    }
    let point = point_from_f64(world);
    doubling_never_brightens(&compiled, ancestors, light, point);
    let (cut, beam) = (light.cut_off_angle as f64, light.beam_width as f64);
    if cut - beam >= monotone_penumbra {
        monotone_in_angle(&compiled, light, ancestors, point, monotone_slack);
    }
}

/// The point twice as far from the apex along the same ray (exact when the world location is
/// on the point grid) has the same spot factor and no more attenuation or light.
fn doubling_never_brightens<E: Evaluate>(
    compiled: &E,
    ancestors: &Affine,
    light: &SpotLight,
    point: Point,
) {
    let location = ancestors.apply(light.location.map(f64::from));
    if location.iter().any(|c| (c * 65536.0).fract() != 0.0) {
        return;
    }
    let far: Option<Vec<_>> = (0..3)
        .map(|i| {
            let apex = (location[i] * 65536.0) as i64;
            let p = 2 * point[i].to_bits() as i64 - apex;
            i32::try_from(p).ok().map(spotlight::I16F16::from_bits)
        })
        .collect();
    let Some(far) = far else { return };
    let far: Point = [far[0], far[1], far[2]];
    let sample = |p: Point| (compiled.spot(p), compiled.attenuation(p), compiled.at(p));
    let (near, farther) = (sample(point), sample(far));
    assert_eq!(
        near.0,
        farther.0,
        "{}: spot changed along a ray: {point:?}",
        E::NAME
    );
    assert!(
        farther.1 <= near.1,
        "{}: attenuation rose: {point:?}",
        E::NAME
    );
    assert!(
        farther.2 <= near.2,
        "{}: light rose along a ray: {point:?}",
        E::NAME
    );
}

/// A point 0.01 rad farther from the axis, at the same distance: whichever the reference puts
/// at the larger angle is not brighter by more than `slack`.
fn monotone_in_angle<E: Evaluate>(
    compiled: &E,
    light: &SpotLight,
    ancestors: &Affine,
    point: Point,
    slack: f64,
) {
    let Ok(local) = ancestors.to_local(point_to_f64(point)) else {
        return;
    };
    let g = reference::geometry(light, local);
    // Next to the apex the point format's resolution, not the tier, decides the angle (the
    // contract's position tolerance covers any value there): no monotonicity to check.
    let apex = ancestors.apply(light.location.map(f64::from));
    let world = point_to_f64(point);
    let from_apex = (0..3)
        .map(|i| (world[i] - apex[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    if g.distance == 0.0 || from_apex < NEAR_APEX {
        return;
    }
    let l = light.location.map(f64::from);
    let d = unit(light.direction.map(f64::from));
    let v: [f64; 3] = std::array::from_fn(|i| local[i] - l[i]);
    // Rotate v away from the axis by 0.01 rad in the plane of v and d.
    let along: f64 = (0..3).map(|i| v[i] * d[i]).sum();
    let radial: [f64; 3] = std::array::from_fn(|i| v[i] - along * d[i]);
    let r = (radial.iter().map(|c| c * c).sum::<f64>()).sqrt();
    if r == 0.0 {
        return;
    }
    let turned = g.angle + 0.01;
    let other: [f64; 3] = std::array::from_fn(|i| {
        l[i] + g.distance * (turned.cos() * d[i] + turned.sin() * radial[i] / r)
    });
    let Some(other) = spotlight::try_point_from_f64(ancestors.apply(other)) else {
        return;
    };
    let angle = |p: Point| {
        let local = ancestors.to_local(point_to_f64(p)).unwrap();
        reference::geometry(light, local).angle
    };
    let (a, b) = if angle(point) <= angle(other) {
        (point, other)
    } else {
        (other, point)
    };
    let (spot_a, spot_b) = (E::to_f64(compiled.spot(a)), E::to_f64(compiled.spot(b)));
    assert!(
        spot_b <= spot_a + slack,
        "{}: spot rose with the angle: {a:?} → {b:?}",
        E::NAME
    );
}

// ---------------------------------------------------------------------------------------------
// reaim: moving a compiled light is compiling the moved light
// ---------------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------------
// Seeds: the spec's edge cases, written in the inputs' byte layout
// ---------------------------------------------------------------------------------------------

/// Writes a value the way `arbitrary` reads it (little-endian integers, f32 by its bits, a
/// bool as one byte, an `Option` as a bool then the value, fields in order).
pub trait Encode {
    fn encode(&self, out: &mut Vec<u8>);
}

impl Encode for f32 {
    fn encode(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_bits().to_le_bytes());
    }
}

impl Encode for i32 {
    fn encode(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}

impl Encode for bool {
    fn encode(&self, out: &mut Vec<u8>) {
        out.push(*self as u8);
    }
}

impl<T: Encode, const N: usize> Encode for [T; N] {
    fn encode(&self, out: &mut Vec<u8>) {
        self.iter().for_each(|x| x.encode(out));
    }
}

impl<T: Encode> Encode for Option<T> {
    fn encode(&self, out: &mut Vec<u8>) {
        self.is_some().encode(out);
        if let Some(x) = self {
            x.encode(out);
        }
    }
}

impl Encode for Fields {
    fn encode(&self, out: &mut Vec<u8>) {
        self.ambient_intensity.encode(out);
        self.attenuation.encode(out);
        self.beam_width.encode(out);
        self.color.encode(out);
        self.cut_off_angle.encode(out);
        self.direction.encode(out);
        self.intensity.encode(out);
        self.location.encode(out);
        self.on.encode(out);
        self.radius.encode(out);
    }
}

impl Encode for Where {
    fn encode(&self, out: &mut Vec<u8>) {
        self.near.encode(out);
        self.bits.encode(out);
        self.angle.encode(out);
        self.azimuth.encode(out);
        self.distance.encode(out);
    }
}

impl Encode for Placement {
    fn encode(&self, out: &mut Vec<u8>) {
        self.translation.encode(out);
        self.axis.encode(out);
        self.angle.encode(out);
        self.scale.encode(out);
        self.uniform.encode(out);
    }
}

impl Encode for EvalInput {
    fn encode(&self, out: &mut Vec<u8>) {
        self.fields.encode(out);
        self.at.encode(out);
        self.placement.encode(out);
    }
}

impl Encode for ReaimInput {
    fn encode(&self, out: &mut Vec<u8>) {
        self.fields.encode(out);
        self.placement.encode(out);
        self.direction.encode(out);
        self.location.encode(out);
    }
}

fn bytes(x: &impl Encode) -> Vec<u8> {
    let mut out = Vec::new();
    x.encode(&mut out);
    out
}

fn fields(light: SpotLight) -> Fields {
    Fields {
        ambient_intensity: light.ambient_intensity,
        attenuation: light.attenuation,
        beam_width: light.beam_width,
        color: light.color,
        cut_off_angle: light.cut_off_angle,
        direction: light.direction,
        intensity: light.intensity,
        location: light.location,
        on: light.on,
        radius: light.radius,
    }
}

/// A seed: target, file name, bytes.
pub struct Seed {
    pub target: &'static str,
    pub name: String,
    pub bytes: Vec<u8>,
}

/// The edge-case lights of the spec, by name.
fn edge_lights() -> Vec<(&'static str, SpotLight)> {
    vec![
        ("default", SpotLight::VRML97),
        ("soft", SOFT),
        (
            "equal-angles",
            SpotLight {
                beam_width: 0.6,
                ..SOFT
            },
        ),
        (
            "half-pi",
            SpotLight {
                beam_width: 0.5,
                cut_off_angle: FRAC_PI_2,
                ..SOFT
            },
        ),
        (
            "cone-1e-3",
            SpotLight {
                beam_width: 0.5e-3,
                cut_off_angle: 1e-3,
                ..SOFT
            },
        ),
        (
            "penumbra-1e-4",
            SpotLight {
                beam_width: 0.5,
                cut_off_angle: 0.5001,
                ..SOFT
            },
        ),
        (
            "radius-0",
            SpotLight {
                radius: 0.0,
                ..SOFT
            },
        ),
        (
            "attenuation-0",
            SpotLight {
                attenuation: [0.0; 3],
                ..SOFT
            },
        ),
        (
            "c2-1e6",
            SpotLight {
                attenuation: [0.0, 1e6, 0.0],
                ..SOFT
            },
        ),
        (
            "c3-1e6",
            SpotLight {
                attenuation: [1.0, 0.0, 1e6],
                ..SOFT
            },
        ),
        (
            "tiny-direction",
            SpotLight {
                direction: [1e-45, 0.0, -1e-45],
                ..SOFT
            },
        ),
        (
            "huge-radius",
            SpotLight {
                radius: f32::MAX,
                ..SOFT
            },
        ),
    ]
}

// ---------------------------------------------------------------------------------------------
// scene: any bytes into the loader; an error inside the input, or lights that evaluate
// ---------------------------------------------------------------------------------------------

/// The scene capacity the `scene` target loads with.
pub const SCENE_LIGHTS: usize = 8;

/// Any bytes: the loader never panics; it returns either an error whose line and column lie
/// inside the input (its Display works), or lights that compile in every tier (unless their
/// transform is singular or puts them beyond ±2^30) and evaluate within contract near them.
pub fn scene(data: &[u8]) {
    // Every url resolves to the input itself, so that Inline, EXTERNPROTO and their cycles run.
    struct Itself<'a>(&'a [u8]);
    impl<'a> Resolver<'a> for Itself<'a> {
        fn resolve(&mut self, _base: &str, url: &str) -> Option<Source<'a>> {
            (!url.is_empty()).then_some(Source {
                name: "input",
                bytes: self.0,
            })
        }
    }
    let mut workspace = Workspace::<32, 64>::new();
    let source = Source {
        name: "input",
        bytes: data,
    };
    let loaded =
        Scene::<SCENE_LIGHTS>::load_with(source, Options::new(), &mut Itself(data), &mut workspace);
    match loaded {
        Err(e) => error_inside(data, &e),
        Ok(scene) => {
            for placed in scene.lights() {
                evaluates::<Light<Fast>>(placed);
                evaluates::<Light<Precise>>(placed);
                evaluates::<LibmLight>(placed);
                evaluates::<MicromathLight>(placed);
            }
        }
    }
}

fn error_inside(data: &[u8], e: &SceneError) {
    let text = match core::str::from_utf8(data) {
        Ok(text) => text,
        Err(u) => core::str::from_utf8(&data[..u.valid_up_to()]).unwrap(),
    };
    let line = text.split('\n').nth(e.line() as usize - 1);
    let Some(line) = line else {
        panic!(
            "{e}: line {} beyond the input's {}",
            e.line(),
            text.split('\n').count()
        );
    };
    let columns = line.chars().count() + 1;
    assert!(
        e.column() >= 1 && e.column() as usize <= columns,
        "{e}: column beyond the line's {columns}"
    );
    assert!(!e.to_string().is_empty());
}

fn evaluates<E: Evaluate>(placed: &PlacedLight<'_>) {
    let compiled = match E::compile_placed(&placed.light, &placed.ancestors) {
        Ok(compiled) => compiled,
        Err(
            CompileError::Transform(_)
            | CompileError::IllConditioned { .. }
            | CompileError::LocationOutOfRange { .. },
        ) => return,
        Err(e) => panic!("{}: a loaded light does not compile: {e}", E::NAME),
    };
    let apex = placed.world_location();
    let axis = placed.world_direction();
    let reach = (placed.light.radius as f64).min(100.0);
    for k in [0.0, 1.0, reach] {
        let p = [0, 1, 2].map(|i| apex[i] + k * axis[i]);
        if p.iter().any(|x| !x.is_finite() || x.abs() > 30_000.0) {
            continue;
        }
        if let Err(why) = within_contract(&compiled, &placed.light, &placed.ancestors, p) {
            panic!("{why} at {p:?} for {placed:?}");
        }
    }
}

/// The committed seeds of every target.
pub fn seeds() -> Vec<Seed> {
    let mut out = Vec::new();
    let invalid = [
        (
            "nan-beam",
            SpotLight {
                beam_width: f32::NAN,
                ..SpotLight::VRML97
            },
        ),
        (
            "inf-radius",
            SpotLight {
                radius: f32::INFINITY,
                ..SpotLight::VRML97
            },
        ),
        (
            "neg-zero-angle",
            SpotLight {
                cut_off_angle: -0.0,
                ..SpotLight::VRML97
            },
        ),
        (
            "zero-direction",
            SpotLight {
                direction: [0.0; 3],
                ..SpotLight::VRML97
            },
        ),
        (
            "above-half-pi",
            SpotLight {
                cut_off_angle: FRAC_PI_2.next_up(),
                ..SpotLight::VRML97
            },
        ),
        (
            "subnormal-colour",
            SpotLight {
                color: [1e-45, -1e-45, 0.0],
                ..SpotLight::VRML97
            },
        ),
        (
            "far-location",
            SpotLight {
                location: [3e9, 0.0, 0.0],
                ..SpotLight::VRML97
            },
        ),
    ];
    for (name, light) in edge_lights().into_iter().chain(invalid) {
        out.push(Seed {
            target: "light",
            name: name.into(),
            bytes: bytes(&fields(light)),
        });
    }
    let squash = Placement {
        translation: [1.0, -2.0, 0.5],
        axis: [1.0, 2.0, 3.0],
        angle: 0.7,
        scale: [2.0, 1.0, 0.5],
        uniform: false,
    };
    for (name, light) in edge_lights() {
        let (cut, beam) = (
            light.cut_off_angle,
            light.beam_width.min(light.cut_off_angle),
        );
        for (at, placement, angle, distance) in [
            ("cut-off", None, cut, 2.0),
            ("beam", None, beam, 2.0),
            ("squashed", Some(squash), 0.5 * (cut + beam), 2.0),
            ("apex", None, 0.0, 0.0),
            ("radius", None, 0.0, light.radius),
        ] {
            let point = Where {
                near: true,
                bits: [0; 3],
                angle,
                azimuth: 0.4,
                distance,
            };
            let input = EvalInput {
                fields: fields(light),
                at: point,
                placement,
            };
            out.push(Seed {
                target: "eval",
                name: format!("{name}-{at}"),
                bytes: bytes(&input),
            });
        }
        let input = ReaimInput {
            fields: fields(light),
            placement: Some(squash),
            direction: [0.3, -1.0, 0.2],
            location: [4.0, 5.0, -6.0],
        };
        out.push(Seed {
            target: "reaim",
            name: name.into(),
            bytes: bytes(&input),
        });
    }
    let scenes: [(&str, &str); 16] = [
        ("stage.wrl", include_str!("../../examples/scenes/stage.wrl")),
        ("default.wrl", "#VRML V2.0 utf8\nSpotLight { }\n"),
        (
            "fields.wrl",
            "#VRML V2.0 utf8\nDEF K SpotLight { ambientIntensity 0.5 attenuation 0 1e6 0 beamWidth 1e-4 \
             color 1 0 1 cutOffAngle 1e-3 direction 0 0 1e-30 intensity 1 location -1 2 -3 on TRUE \
             radius 0 }\n",
        ),
        (
            "transforms.wrl",
            "#VRML V2.0 utf8\nTransform { translation 1 2 3 rotation 0 1 0 1.57 scale 2 0.5 1 \
             scaleOrientation 1 0 0 0.3 center 0 0 1 children [ SpotLight { cutOffAngle 1.5707964 } \
             Transform { scale 1e-3 1e-3 1e-3 children SpotLight { radius 1e4 } } ] }\n",
        ),
        (
            "def-use.wrl",
            "#VRML V2.0 utf8\nDEF A Transform { translation 0 0 1 children DEF L SpotLight { } }\n\
             Transform { translation 0 5 0 children [ USE A USE L ] }\nGroup { children USE A }\n",
        ),
        (
            "switch-lod.wrl",
            "#VRML V2.0 utf8\nSwitch { whichChoice 1 choice [ SpotLight { } DEF S SpotLight { on FALSE } ] }\n\
             LOD { range [ 10 ] level [ Billboard { children SpotLight { } } Group { } ] }\n\
             Collision { proxy SpotLight { } children Anchor { url \"x\" children SpotLight { } } }\n",
        ),
        (
            "skipped.wrl",
            "#VRML V2.0 utf8\nPROTO P [ field SFFloat f 1 ] { SpotLight { intensity IS f } }\n\
             EXTERNPROTO E [ ] \"e.wrl\"\nP { f 0.5 } Shape { geometry Box { } }\n\
             Script { field SFNode n NULL url \"javascript: f() { }\" }\nROUTE a.b TO c.d\n",
        ),
        (
            "x3d.wrl",
            "#X3D V4.0 utf8\nPROFILE Immersive\nCOMPONENT Lighting:3\nMETA \"a\" \"b\"\n\
             UNIT length m 1\nStaticGroup { children SpotLight { global FALSE } }\nIMPORT i.L AS L\n",
        ),
        ("x3d3.wrl", "#X3D V3.3 utf8\nSwitch { whichChoice 0 children SpotLight { } }\n"),
        ("unbalanced.wrl", "#VRML V2.0 utf8\nGroup { children [ SpotLight { ] }\n"),
        (
            "numbers.wrl",
            "#VRML V2.0 utf8\nSpotLight { location +1. -.5 1e-3 radius 0x10 }\nSwitch { whichChoice 0x7fffffff }\n",
        ),
        ("truncated.wrl", "#VRML V2.0 utf8\n# comment\nSpotLight { color 1, 0.5,"),
        (
            "proto.wrl",
            "#VRML V2.0 utf8\nPROTO Lamp [ field SFVec3f at 0 0 0 field SFFloat cut 0.5 field MFNode kids [ ] ] \
             { Transform { translation IS at children [ SpotLight { cutOffAngle IS cut } Group { children IS kids } ] } }\n\
             PROTO Outer [ field SFVec3f p 1 2 3 ] { Lamp { at IS p kids [ DEF X SpotLight { } ] } }\n\
             DEF O Outer { } Lamp { at 4 5 6 cut 0.25 } Transform { scale 2 2 2 children USE O }\n",
        ),
        (
            "inline.wrl",
            "#VRML V2.0 utf8\nEXTERNPROTO Lamp [ field SFVec3f at ] [ \"input#Lamp\" ]\n\
             PROTO Lamp [ field SFVec3f at 0 0 0 ] { Transform { translation IS at children SpotLight { } } }\n\
             DEF R Transform { translation 1 0 0 children Inline { url [ \"\" \"input\" ] } }\n\
             Lamp { at 0 1 0 } USE R\n",
        ),
        (
            "unknown.wrl",
            "#VRML V2.0 utf8\nSpotLight { defaultShadowMap NULL projectionNear 0.1 projectionFar 10 \
             projectionAngle 0.5 up 0 1 0 effects [ ] shadows TRUE }\n\
             Shape { appearance Appearance { material DEF L SpotLight { radius 3 } } }\n\
             Transform { translation 1 0 0 children USE L }\n",
        ),
        (
            "x3d32.x3dv",
            "#X3D V3.2 utf8\nIMPORT inline.Lamp\nEXPORT Lamp\nDEF Lamp SpotLight { }\nEXPORT Lamp AS Other\n",
        ),
    ];
    // The XML encoding (.x3d).
    let xml: [(&str, &str); 6] = [
        (
            "transforms.x3d",
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
             <!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 3.3//EN\" \"x3d-3.3.dtd\">\n\
             <X3D profile='Immersive' version='3.3' xmlns:xsd='http://www.w3.org/2001/XMLSchema-instance'>\n\
             <head><meta name='title' content='t'/></head>\n<Scene>\n\
             <Transform DEF='T' translation='1 2 3' rotation='0 0 1 1.5707963' scale='2 1 1'>\n\
             <SpotLight DEF='L' location='1 0 0' on='true' beamWidth='0.3' cutOffAngle='0.6'/>\n\
             </Transform>\n<Group><Transform USE='T'/><SpotLight USE='L'/></Group>\n</Scene>\n</X3D>\n",
        ),
        (
            "containers.x3d",
            "<X3D version='3.2'><Scene><Switch whichChoice='1'><MetadataString value='\"m\"'/>\
             <Shape><Appearance><Material/></Appearance><Box/></Shape><SpotLight/></Switch>\
             <LOD><Group><SpotLight radius='5'/></Group><SpotLight/></LOD>\
             <Collision><SpotLight containerField='proxy'/><SpotLight on='FALSE'/></Collision>\
             </Scene></X3D>",
        ),
        (
            "proto.x3d",
            "<X3D version='4.0'><Scene><ProtoDeclare name='Lamp'><ProtoInterface>\
             <field name='at' type='SFVec3f' accessType='initializeOnly' value='0 0 1'/>\
             <field name='kids' type='MFNode' accessType='inputOutput'><SpotLight/></field>\
             </ProtoInterface><ProtoBody><Transform><IS><connect nodeField='translation' protoField='at'/>\
             <connect nodeField='children' protoField='kids'/></IS></Transform></ProtoBody></ProtoDeclare>\
             <ProtoDeclare name='Two'><ProtoInterface><field name='w' type='SFVec3f' accessType='initializeOnly' value='1 0 0'/>\
             </ProtoInterface><ProtoBody><ProtoInstance name='Lamp'><IS><connect nodeField='at' protoField='w'/></IS>\
             </ProtoInstance></ProtoBody></ProtoDeclare>\
             <ProtoInstance name='Lamp' DEF='A'><fieldValue name='at' value='1 2 3'/></ProtoInstance>\
             <ProtoInstance name='Two'/><Transform><ProtoInstance USE='A'/></Transform></Scene></X3D>",
        ),
        (
            "skipped.x3d",
            "<X3D version='3.3'><Scene><!-- c --><?pi x?>\
             <ExternProtoDeclare name='E' url='\"lib.x3d#E\" &quot;lib.wrl&quot;'/>\
             <Inline url='&quot;a&amp;b.x3d&quot;' load='true'/>\
             <Script><field name='n' type='SFNode' accessType='initializeOnly'><SpotLight DEF='S'/></field>\
             <![CDATA[ecmascript: function f() { return 1 < 2; }]]></Script>\
             <ROUTE fromNode='a' fromField='b' toNode='c' toField='d'/>\
             <SpotLight USE='S' shadows='true' defaultShadowMap='x'/></Scene></X3D>",
        ),
        (
            "mismatched.x3d",
            "<X3D version='3.3'><Scene><Group><SpotLight intensity='0.5'/></Transform></Scene></X3D>",
        ),
        (
            "truncated.x3d",
            "<X3D version='3.3'><Scene><Transform translation='1 2",
        ),
    ];
    for (name, text) in scenes.into_iter().chain(xml) {
        out.push(Seed {
            target: "scene",
            name: name.into(),
            bytes: text.as_bytes().to_vec(),
        });
    }
    out
}

/// Whether `seed` decodes to an input that encodes back to the same bytes (so [`Encode`]
/// matches `arbitrary`'s layout).
pub fn round_trips(seed: &Seed) -> bool {
    fn again<T: for<'a> Arbitrary<'a> + Encode>(data: &[u8]) -> Vec<u8> {
        decode::<T>(data).map(|x| bytes(&x)).unwrap_or_default()
    }
    let back = match seed.target {
        "scene" => seed.bytes.clone(),
        "light" => again::<Fields>(&seed.bytes),
        "eval" => again::<EvalInput>(&seed.bytes),
        _ => again::<ReaimInput>(&seed.bytes),
    };
    // NaN payloads survive: bytes compare exactly.
    back == seed.bytes
}
