//! Helpers shared by the integration tests: tier outputs as f64, the contract check, and
//! points placed by angle and distance around a light.

// Each test crate uses a different subset.
#![allow(dead_code)]

/// The benchmark scenes (their one home is the MCU bench).
#[path = "../../benches/mcu/src/scenes.rs"]
pub mod scenes;
pub mod sweep;

use spotlight::format::I16F16;
use spotlight::{point_from_f64, point_to_f64, Affine, Bracket, Contract, Light, SpotLight, Tier};

/// 2^-16, the point format's resolution.
pub const STEP: f64 = 1.0 / 65536.0;

/// A point as the tiers see it: rounded to the point format (and saturated at its limits).
pub fn rounded(p: [f64; 3]) -> [f64; 3] {
    point_to_f64(point_from_f64(p))
}

/// The format's limits: −32768 and 32768 − 2^-16.
pub fn format_min() -> f64 {
    I16F16::MIN.to_num::<f64>()
}

pub fn format_max() -> f64 {
    I16F16::MAX.to_num::<f64>()
}

/// A tier's outputs at one point, as f64.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Out {
    pub light: f64,
    pub spot: f64,
    pub attenuation: f64,
    pub color: [f64; 3],
}

pub fn eval<T: Tier>(compiled: &Light<T>, p: [f64; 3]) -> Out {
    let q = point_from_f64(p);
    Out {
        light: T::level_to_f64(compiled.light(q)),
        spot: T::level_to_f64(compiled.spot(q)),
        attenuation: T::level_to_f64(compiled.attenuation(q)),
        color: compiled.color(q).map(T::level_to_f64),
    }
}

pub fn compile<T: Tier>(light: &SpotLight) -> Light<T> {
    Light::<T>::compile(light).unwrap_or_else(|e| panic!("{}: {light:?}: {e}", T::NAME))
}

pub fn assert_admits<T: Tier>(b: &Bracket, out: &Out, light: &SpotLight, p: [f64; 3], extra: &str) {
    let q = T::CONTRACT.output_step;
    for (name, interval, value) in [
        ("light", b.light, out.light),
        ("spot", b.spot, out.spot),
        ("attenuation", b.attenuation, out.attenuation),
    ] {
        assert!(
            interval.admits(value, q),
            "{}: {name} = {value} at {p:?} is outside [{} - q, {} + q] (q = {q}, excess {} q)\n\
             light: {light:?}{extra}",
            T::NAME,
            interval.lo,
            interval.hi,
            interval.excess(value, q),
        );
    }
    // Colour: the light's bracket times each channel of the light's colour.
    for (k, value) in out.color.into_iter().enumerate() {
        let c = light.color[k] as f64;
        let interval = spotlight::Interval {
            lo: b.light.lo * c,
            hi: b.light.hi * c,
        };
        assert!(
            interval.admits(value, q),
            "{}: color[{k}] = {value} at {p:?} is outside [{} - q, {} + q] (q = {q}, excess {} q)\n\
             light: {light:?}{extra}",
            T::NAME,
            interval.lo,
            interval.hi,
            interval.excess(value, q),
        );
    }
}

/// Where the contract's bracket is centred for a point `p` the tier sees rounded: `p` itself,
/// since δp is the point format's resolution and so already covers the rounding (counting it once);
/// the saturated point when `p` lies beyond the format, which the tier sees instead.
pub fn bracket_centre(p: [f64; 3]) -> [f64; 3] {
    let r = rounded(p);
    if (0..3).all(|i| (r[i] - p[i]).abs() <= STEP / 2.0) {
        p
    } else {
        r
    }
}

/// The inverse of a 3×3 matrix by Gauss–Jordan elimination with partial pivoting: written apart
/// from `Affine::inverse` (cofactors), so that a placement error there cannot hide in a bracket.
pub fn inverse3(m: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut a = [[0.0; 6]; 3];
    for r in 0..3 {
        a[r][..3].copy_from_slice(&m[r]);
        a[r][3 + r] = 1.0;
    }
    for col in 0..3 {
        let pivot = (col..3)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap();
        a.swap(col, pivot);
        let p = a[col][col];
        assert!(p != 0.0 && p.is_finite(), "singular matrix {m:?}");
        a[col].iter_mut().for_each(|x| *x /= p);
        let pivot_row = a[col];
        for (r, row) in a.iter_mut().enumerate() {
            if r != col {
                let f = row[col];
                for (x, y) in row.iter_mut().zip(pivot_row) {
                    *x -= f * y;
                }
            }
        }
    }
    std::array::from_fn(|r| std::array::from_fn(|c| a[r][3 + c]))
}

/// `m · v`.
pub fn mul3(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|r| m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2])
}

/// The inverse of `ancestors`' linear part, from its entries by [`inverse3`].
pub fn inverse_linear(ancestors: &Affine) -> [[f64; 3]; 3] {
    inverse3(ancestors.linear.map(|row| row.map(f64::from)))
}

/// A world point in the light's local frame, by [`inverse3`] (not `Affine::to_local`).
pub fn local_point(ancestors: &Affine, world: [f64; 3]) -> [f64; 3] {
    let t = ancestors.translation.map(f64::from);
    mul3(
        &inverse_linear(ancestors),
        [world[0] - t[0], world[1] - t[1], world[2] - t[2]],
    )
}

/// The contract's bracket at a world point for a light placed by `ancestors`, built without
/// `Affine::to_local` or `Affine::inverse`: the point is carried into the local frame by
/// [`local_point`], and δp with it by √(‖A⁻¹‖₁·‖A⁻¹‖∞) ≥ ‖A⁻¹‖₂ (the bound the contract documents).
pub fn bracket_placed(
    contract: &Contract,
    light: &SpotLight,
    ancestors: &Affine,
    world: [f64; 3],
) -> Bracket {
    let inv = inverse_linear(ancestors);
    let column = |c: usize| inv[0][c].abs() + inv[1][c].abs() + inv[2][c].abs();
    let row = |r: usize| inv[r][0].abs() + inv[r][1].abs() + inv[r][2].abs();
    let one = column(0).max(column(1)).max(column(2));
    let infinity = row(0).max(row(1)).max(row(2));
    Contract {
        position: contract.position * (one * infinity).sqrt(),
        ..*contract
    }
    .bracket(light, local_point(ancestors, world))
}

/// Evaluates `compiled` at `p` rounded to the point format and asserts the contract bracket
/// around `p` (δp counted once: it is the rounding) for light(), spot(), attenuation() and
/// color(). Returns the outputs.
pub fn check<T: Tier>(light: &SpotLight, compiled: &Light<T>, p: [f64; 3]) -> Out {
    let out = eval(compiled, rounded(p));
    let at = bracket_centre(p);
    let b = T::CONTRACT.bracket(light, at);
    assert_admits::<T>(&b, &out, light, at, "");
    out
}

/// The same for a light placed by `ancestors`, at a world point.
pub fn check_placed<T: Tier>(
    light: &SpotLight,
    ancestors: &Affine,
    compiled: &Light<T>,
    world: [f64; 3],
) -> Out {
    let out = eval(compiled, rounded(world));
    let at = bracket_centre(world);
    let b = bracket_placed(&T::CONTRACT, light, ancestors, at);
    assert_admits::<T>(&b, &out, light, at, &format!("\nancestors: {ancestors:?}"));
    out
}

/// The reference's light, spot and attenuation at `p` (rounded to the point format).
pub fn reference_at(light: &SpotLight, p: [f64; 3]) -> (f64, f64, f64) {
    let p = rounded(p);
    (
        spotlight::reference::light_arriving(light, p),
        spotlight::reference::spot_factor(light, p),
        spotlight::reference::attenuation(light, p),
    )
}

/// Two unit vectors completing the unit vector `d` to an orthonormal basis.
pub fn basis(d: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let helper = if d[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = unit(cross(d, helper));
    (e1, cross(d, e1))
}

pub fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    scale(a, 1.0 / n)
}

pub fn widen(v: [f32; 3]) -> [f64; 3] {
    v.map(|c| c as f64)
}

/// The point at `angle` from the light's axis, azimuth `phi` around it, `distance` from its apex
/// (in the light's local frame, not yet rounded).
pub fn point_at(light: &SpotLight, angle: f64, phi: f64, distance: f64) -> [f64; 3] {
    let d = unit(widen(light.direction));
    let (e1, e2) = basis(d);
    let radial = add(scale(e1, phi.cos()), scale(e2, phi.sin()));
    let offset = add(scale(d, angle.cos()), scale(radial, angle.sin()));
    add(widen(light.location), scale(offset, distance))
}

/// A regular grid of points around `centre`.
pub fn grid(centre: [f64; 3], half: f64, n: i32) -> Vec<[f64; 3]> {
    let mut points = Vec::new();
    let s = half / n as f64;
    for i in -n..=n {
        for j in -n..=n {
            for k in -n..=n {
                points.push(add(centre, [i as f64 * s, j as f64 * s, k as f64 * s]));
            }
        }
    }
    points
}
