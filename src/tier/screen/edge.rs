//! The cone's edges as the screen compares them: each in the better conditioned of the cosine
//! and tangent forms ([`Edge`]), and both in the cosine form for the lean look ([`Cosines`]).

use super::super::cone::{tan2, Tan2};
use crate::fixmath;
use crate::math::{self, HALF_PI};

/// A light's dark and lit edges, both in the cosine form: cos²α in Q16 ([`Edge::Cosine`]),
/// as [`Screen::classify`] compares them: θ ≥ α (dark) when x² ≤ ⌊|c|² / 2^16⌋·cos²α and
/// θ < α (lit) when x² > (⌊|c|² / 2^16⌋ + 1)·cos²α, x = (c·d) ≫ 14, c the offset scaled so
/// that its largest component has 15 bits. The floor makes each test stricter than the exact
/// x² against |c|²·cos²α (never looser), at most 2⁻¹² relative in cos²α (2⁻¹³·cot θ in angle);
/// c's rounding and x's truncation are half what [`Screen::decide`] allows (|c| ≥ 2^14), so
/// the look's angle stays within the 10⁻³ rad of the cosine form.
///
/// [`Screen::classify`]: super::Screen::classify
/// [`Screen::decide`]: super::Screen::decide
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Cosines {
    /// cos² of the dark edge in Q16, in (0, 2^16) (`Edge::Cosine` angles); 0 for a light
    /// without the cosine form.
    pub(super) dark: u32,
    /// cos² of the lit edge in Q16, if any.
    pub(super) lit: Option<u32>,
}

impl Cosines {
    /// From the screen's edges: `dark` 0 (take [`Screen::classify_general`]) unless the dark
    /// edge is in the cosine form and the lit one is too or absent.
    ///
    /// [`Screen::classify_general`]: super::Screen::classify_general
    pub(super) const fn new(dark: Option<Edge>, lit: Option<Edge>) -> Cosines {
        match (dark, lit) {
            (Some(Edge::Cosine(dark)), None) => Cosines { dark, lit: None },
            (Some(Edge::Cosine(dark)), Some(Edge::Cosine(lit))) => Cosines {
                dark,
                lit: Some(lit),
            },
            _ => Cosines { dark: 0, lit: None },
        }
    }
}

/// An angle α to compare θ with, in the better conditioned of two forms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Edge {
    /// cos²α in Q16 (`COSINE_FORM` angles): θ < α when (c·d)² > cos²α·|c|², squared products only.
    Cosine(u32),
    /// The kernel's form, |c × d|² against (c·d)²·tan²α: for angles near 0 or π/2.
    Tangent(Tan2),
}

/// The angles for which [`Edge::Cosine`] is used: there, the look's angle stays within
/// 2⁻¹³ / sin θ (the truncation of c·d) + 2⁻¹⁴·cot θ (|d|² taken as 1) of c's.
pub(super) const COSINE_FORM: (f64, f64) = (0.25, 1.3);

impl Edge {
    /// The edge at `angle`, or `None` outside (0, π/2).
    pub(super) const fn new(angle: f64) -> Option<Edge> {
        if angle <= 0.0 || angle >= HALF_PI {
            None
        } else if angle >= COSINE_FORM.0 && angle <= COSINE_FORM.1 {
            Some(Edge::Cosine(cos2_q16(angle)))
        } else {
            Some(Edge::Tangent(tan2(angle)))
        }
    }

    /// θ < α, from s2 = (c·d)² and n2 = |c|² (scaled alike), c·d > 0, and the cross products'
    /// squares `w2` (computed only for the tangent form).
    #[inline(always)]
    pub(super) fn below(self, s2: u32, n2: u32, w2: impl FnOnce() -> u32) -> bool {
        match self {
            Edge::Cosine(cos2) => s2 > fixmath::mul_hi16(n2, cos2),
            Edge::Tangent(tan2) => tan2.below(w2(), s2),
        }
    }
}

/// cos²α in Q16.
pub(super) const fn cos2_q16(angle: f64) -> u32 {
    let (_, c) = math::sin_cos(angle);
    math::round(math::ldexp(c * c, 16)) as u32
}
