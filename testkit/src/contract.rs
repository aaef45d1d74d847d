//! The one contract check ([`within_bracket`]): a tier's or backend's outputs at a point
//! against a bracket, and the brackets the tests, the property tests and the fuzz harness build
//! for it.

use crate::geometry::{add, inverse_linear, local_offset, rounded, widen, STEP};
use spotlight::{
    point_from_f64, Affine, Bracket, Contract, Evaluate, Interval, Light, Point, SpotLight, Tier,
};

/// A tier's outputs at one point, as f64.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Out {
    pub light: f64,
    pub spot: f64,
    pub attenuation: f64,
    pub color: [f64; 3],
}

impl Out {
    /// Every output of `compiled` at `point`.
    pub fn of<E: Evaluate>(compiled: &E, point: Point) -> Out {
        Out {
            light: E::to_f64(compiled.at(point)),
            spot: E::to_f64(compiled.spot(point)),
            attenuation: E::to_f64(compiled.attenuation(point)),
            color: compiled.color(point).map(E::to_f64),
        }
    }
}

/// A tier's outputs at `p` rounded to the point format.
pub fn eval<T: Tier>(compiled: &Light<T>, p: [f64; 3]) -> Out {
    Out::of(compiled, point_from_f64(p))
}

pub fn compile<T: Tier>(light: &SpotLight) -> Light<T> {
    Light::<T>::compile(light).unwrap_or_else(|e| panic!("{}: {light:?}: {e}", T::NAME))
}

/// The tolerance of the light arriving (and of its colour) for a tier of output step `q`: q, or
/// q × intensity for an intensity above 1, whose product scales the arithmetic's error with it
/// (the library's `Contract` docs).
pub fn light_tolerance(q: f64, light: &SpotLight) -> f64 {
    q * (light.intensity as f64).max(1.0)
}

/// The contract check: every output of `compiled` at `point` lies in [0, 1] and within the
/// bracket `b` widened by the output step q (colour: `b.light` × each channel of the light's
/// colour); the light and colour by [`light_tolerance`]. Returns the outputs, or what lies
/// outside.
pub fn within_bracket<E: Evaluate>(
    compiled: &E,
    light: &SpotLight,
    b: &Bracket,
    point: Point,
) -> Result<Out, String> {
    let q = E::CONTRACT.output_step;
    let out = Out::of(compiled, point);
    let tolerance = light_tolerance(q, light);
    let mut checks = vec![
        ("light".to_string(), out.light, b.light, tolerance),
        ("spot".to_string(), out.spot, b.spot, q),
        ("attenuation".to_string(), out.attenuation, b.attenuation, q),
    ];
    for (k, value) in out.color.into_iter().enumerate() {
        let c = light.color[k] as f64;
        let interval = Interval {
            lo: b.light.lo * c,
            hi: b.light.hi * c,
        };
        checks.push((format!("color[{k}]"), value, interval, tolerance));
    }
    for (what, value, interval, q) in checks {
        if !(0.0..=1.0).contains(&value) || !interval.admits(value, q) {
            return Err(format!(
                "{}: {what} = {value} is outside [{} - q, {} + q] ∩ [0, 1] (q = {q}, excess {} q)",
                E::NAME,
                interval.lo,
                interval.hi,
                interval.excess(value, q),
            ));
        }
    }
    Ok(out)
}

/// Every output of `compiled` at the world point `world`, rounded to the point format, lies in
/// [0, 1] and within the contract's bracket around `world` (the library's
/// `Contract::bracket_placed`).
pub fn within_contract<E: Evaluate>(
    compiled: &E,
    light: &SpotLight,
    ancestors: &Affine,
    world: [f64; 3],
) -> Result<(), String> {
    let b = E::CONTRACT
        .bracket_placed(light, ancestors, world)
        .map_err(|e| e.to_string())?;
    within_bracket(compiled, light, &b, point_from_f64(world)).map(|_| ())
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

/// The contract's bracket at a world point for a light placed by `ancestors`, built without
/// `Affine::to_local` or `Affine::inverse`: the point's offset from the light is carried into the
/// local frame by [`local_offset`], and δp with it by √(‖A⁻¹‖₁·‖A⁻¹‖∞) ≥ ‖A⁻¹‖₂ (the bound the
/// contract documents).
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
    .bracket(
        light,
        add(
            widen(light.location),
            local_offset(ancestors, light.location, world),
        ),
    )
}

/// Evaluates `compiled` at `p` rounded to the point format and asserts the contract bracket
/// around `p` (δp counted once: it is the rounding) for light(), spot(), attenuation() and
/// color(). Returns the outputs.
pub fn check<T: Tier>(light: &SpotLight, compiled: &Light<T>, p: [f64; 3]) -> Out {
    let at = bracket_centre(p);
    let b = T::CONTRACT.bracket(light, at);
    within_bracket(compiled, light, &b, point_from_f64(p))
        .unwrap_or_else(|e| panic!("{e}\nat {at:?}\nlight: {light:?}"))
}

/// The same for a light placed by `ancestors`, at a world point.
pub fn check_placed<T: Tier>(
    light: &SpotLight,
    ancestors: &Affine,
    compiled: &Light<T>,
    world: [f64; 3],
) -> Out {
    let at = bracket_centre(world);
    let b = bracket_placed(&T::CONTRACT, light, ancestors, at);
    within_bracket(compiled, light, &b, point_from_f64(world))
        .unwrap_or_else(|e| panic!("{e}\nat {at:?}\nlight: {light:?}\nancestors: {ancestors:?}"))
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
