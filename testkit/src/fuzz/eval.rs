//! The `eval` target: every tier within its contract, in [0, 1], monotone along rays and in
//! angle, and `along` within the contract at every point of rows of every length.

use super::edge::{edge_lights, Seed, SQUASH};
use super::input::{fields, fold, EvalInput, Where};
use super::layout::{bytes, decode};
use crate::contract::within_contract;
use crate::geometry::{point_at, unit};
use spotlight::float::{LibmLight, MicromathLight};
use spotlight::{
    fast::Fast, point_from_f64, point_to_f64, precise::Precise, reference, Affine, Evaluate, Light,
    Point, SpotLight, Tier,
};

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
    let n = 1 + data
        .iter()
        .fold(0usize, |h, &b| h.wrapping_mul(31) ^ b as usize)
        % 1024;
    line_within_contract::<Fast>(&light, &ancestors, world, n);
    line_within_contract::<Precise>(&light, &ancestors, world, n);
}

/// The line from `world` through the light's apex and beyond, in 32 steps to the apex, of `n`
/// points (1–1 024): each fixed tier's `along` is within its contract's bracket at every point,
/// by [`light_tolerance`](crate::contract::light_tolerance) (the points of a row are exact in
/// the point format, so the bracket is centred on them).
fn line_within_contract<T: Tier>(light: &SpotLight, ancestors: &Affine, world: [f64; 3], n: usize) {
    let compiled = Light::<T>::compile_placed(light, ancestors).expect("compiles");
    let apex = ancestors.apply(light.location.map(f64::from));
    let start = point_from_f64(world);
    let step = point_from_f64(std::array::from_fn(|i| (apex[i] - world[i]) / 32.0));
    let mut out = vec![spotlight::Level::<T>::ZERO; n];
    compiled.along(start, step, &mut out);
    let q = crate::contract::light_tolerance(T::CONTRACT.output_step, light);
    for (t, got) in out.iter().enumerate() {
        let p = point_to_f64(spotlight::point_on_line(start, step, t));
        let b = crate::contract::bracket_placed(&T::CONTRACT, light, ancestors, p);
        let value = got.to_f64();
        assert!(
            (0.0..=1.0).contains(&value) && b.light.admits(value, q),
            "{}: along outside the contract at t = {t} ({p:?}): {value} not in [{}, {}] ± {q} (at gives {})\nlight: {light:?}\nancestors: {ancestors:?}\nstart: {world:?}",
            T::NAME,
            b.light.lo,
            b.light.hi,
            compiled.at(spotlight::point_on_line(start, step, t)).to_f64(),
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
        "{}: spot changed along a ray: {point:?}\nlight: {light:?}\nancestors: {ancestors:?}",
        E::NAME
    );
    assert!(
        farther.1 <= near.1,
        "{}: attenuation rose: {point:?}\nlight: {light:?}\nancestors: {ancestors:?}",
        E::NAME
    );
    assert!(
        farther.2 <= near.2,
        "{}: light rose along a ray: {point:?}\nlight: {light:?}\nancestors: {ancestors:?}",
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

/// Each edge-case light at its cut-off angle, its beam width, inside a non-uniform placement,
/// at its apex and at its radius.
pub(super) fn seeds(out: &mut Vec<Seed>) {
    for (name, light) in edge_lights() {
        let (cut, beam) = (
            light.cut_off_angle,
            light.beam_width.min(light.cut_off_angle),
        );
        for (at, placement, angle, distance) in [
            ("cut-off", None, cut, 2.0),
            ("beam", None, beam, 2.0),
            ("squashed", Some(SQUASH), 0.5 * (cut + beam), 2.0),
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
    }
}
