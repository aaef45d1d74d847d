//! Points as the tiers see them, small f64 vector helpers, and the one point at an angle,
//! azimuth and distance from a light ([`point_at_angle`], and [`point_at`] for a `SpotLight`).

use spotlight::I16F16;
use spotlight::{point_from_f64, point_to_f64, Affine, SpotLight};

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
/// (in the light's local frame, not yet rounded), by [`point_at_angle`].
pub fn point_at(light: &SpotLight, angle: f64, phi: f64, distance: f64) -> [f64; 3] {
    point_at_angle(
        widen(light.location),
        widen(light.direction),
        angle,
        phi,
        distance,
    )
}

/// The point at `angle` from the axis `direction` (any non-zero length) of a light at
/// `location`, azimuth `phi` around the axis (from [`basis`]), `distance` from the apex: the one
/// home of this geometry. It takes numbers only, so that the library's own unit tests (which
/// see another instance of the `spotlight` crate) call it too.
pub fn point_at_angle(
    location: [f64; 3],
    direction: [f64; 3],
    angle: f64,
    phi: f64,
    distance: f64,
) -> [f64; 3] {
    let d = unit(direction);
    let (e1, e2) = basis(d);
    let radial = add(scale(e1, phi.cos()), scale(e2, phi.sin()));
    let offset = add(scale(d, angle.cos()), scale(radial, angle.sin()));
    add(location, scale(offset, distance))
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

/// A world point in the light's local frame, by [`inverse3`] (not `Affine::to_local`): within
/// 2⁻⁵³ of the transform's condition number times the local point's magnitude. For a light's
/// offset, [`local_offset`] is exact to the condition number times 2⁻⁵³ of the offset itself.
pub fn local_point(ancestors: &Affine, world: [f64; 3]) -> [f64; 3] {
    let t = ancestors.translation.map(f64::from);
    mul3(
        &inverse_linear(ancestors),
        [world[0] - t[0], world[1] - t[1], world[2] - t[2]],
    )
}

/// The Frobenius norm of `m`: at least its largest stretch ‖m‖₂.
pub fn frobenius(m: [[f64; 3]; 3]) -> f64 {
    m.iter().flatten().map(|x| x * x).sum::<f64>().sqrt()
}

/// `ancestors` applied to the f32 point `p`, each component as `(hi, lo)` with hi + lo within
/// about 2⁻¹⁰⁴ of the largest term: the products of f32 values are exact in f64, and the terms are
/// summed by Knuth's two-sum, keeping every rounding error.
pub fn apply_exactly(ancestors: &Affine, p: [f32; 3]) -> [(f64, f64); 3] {
    let two_sum = |a: f64, b: f64| {
        let s = a + b;
        let v = s - a;
        (s, (a - (s - v)) + (b - v))
    };
    std::array::from_fn(|r| {
        let row = ancestors.linear[r];
        let terms = [
            row[0] as f64 * p[0] as f64,
            row[1] as f64 * p[1] as f64,
            row[2] as f64 * p[2] as f64,
            ancestors.translation[r] as f64,
        ];
        let (mut sum, mut error) = (0.0, 0.0);
        for t in terms {
            let (s, e) = two_sum(sum, t);
            sum = s;
            error += e;
        }
        two_sum(sum, error)
    })
}

/// The offset of the world point `world` from the light at `location` (in its local frame),
/// in the local frame: [`inverse3`] of the linear part applied to `world` minus the light's
/// world location ([`apply_exactly`]), so that a location far out in the local frame costs
/// nothing.
pub fn local_offset(ancestors: &Affine, location: [f32; 3], world: [f64; 3]) -> [f64; 3] {
    let at = apply_exactly(ancestors, location);
    mul3(
        &inverse_linear(ancestors),
        std::array::from_fn(|i| (world[i] - at[i].0) - at[i].1),
    )
}

/// The bits of a point-format value (`bits`, saturated to ±(2³¹ − 1)) kept to 24 significant
/// bits, truncated towards 0: f32 holds the value exactly, so a reference light built from the
/// f32 is the one the fixed-point input names.
pub fn f32_exact(bits: i64) -> i32 {
    let bits = bits.clamp(-(i32::MAX as i64), i32::MAX as i64);
    let m = bits.unsigned_abs();
    let drop = (64 - m.leading_zeros()).saturating_sub(24);
    let m = (m >> drop << drop) as i32;
    if bits < 0 {
        -m
    } else {
        m
    }
}

/// Point-format bits as f32 values (exact for [`f32_exact`]'s output).
pub fn bits_to_f32(bits: [i32; 3]) -> [f32; 3] {
    bits.map(|b| b as f32 / 65536.0)
}
