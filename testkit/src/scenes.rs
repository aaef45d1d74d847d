//! The measured scenes, each a set of lights over 256 points: the one home of every light and
//! point set the firmware evaluates.
//!
//! - (a) [`DEFAULT`], the VRML97 default light 3 above the floor (a hard cone), over [`GRID`];
//! - (b) [`SOFT`], the soft attenuated spot, over [`GRID`];
//! - (c) [`SOFT`] over [`RAMP`]: every point strictly inside the ramp, with every attenuation
//!   term active, inside the radius — the most work per point;
//! - (d) [`rig`], 8 varied lights over [`GRID`], one of them under a rotation.

use spotlight::I16F16;
use spotlight::{Affine, Point, SpotLight};

/// Points per scene.
pub const POINTS: usize = 256;

/// Lights in the rig of scene (d).
pub const RIG_LIGHTS: usize = 8;

/// The VRML97 default light of scene (a), 3 above the floor.
pub const DEFAULT: SpotLight = SpotLight {
    location: [0.0, 0.0, 3.0],
    ..SpotLight::VRML97
};

/// The soft spot of scenes (b) and (c): beamWidth 0.3, cutOffAngle 0.6, attenuation
/// (1, 0.1, 0.01), radius 10, at (0, 0, 3) pointing (0, 0, −1).
pub const SOFT: SpotLight = SpotLight {
    location: [0.0, 0.0, 3.0],
    direction: [0.0, 0.0, -1.0],
    beam_width: 0.3,
    cut_off_angle: 0.6,
    attenuation: [1.0, 0.1, 0.01],
    radius: 10.0,
    ..SpotLight::VRML97
};

/// The flood of scene (h): beamWidth 1.2, cutOffAngle π/2 (as many exported scenes give it),
/// no attenuation, radius 10, at (0, 0, 3) pointing (0, 0, −1): every point of the floor is
/// fully lit, and the cone's margin reaches π/2.
pub const FLOOD: SpotLight = SpotLight {
    beam_width: 1.2,
    cut_off_angle: core::f32::consts::FRAC_PI_2,
    attenuation: [1.0, 0.0, 0.0],
    ..SOFT
};

/// The 16×16 floor grid x, y ∈ {−4, −3.5, …, 3.5}, z = 0 (scenes (a), (b), (d)): 16 rows of
/// [`ROW`] points, row r starting at `GRID[ROW * r]`, stepping by [`ROW_STEP`].
pub static GRID: [Point; POINTS] = grid();

/// Points per row of [`GRID`].
pub const ROW: usize = 16;

/// The step along a row of [`GRID`]: 0.5 in x.
pub const ROW_STEP: Point = [I16F16::from_bits(32768), I16F16::ZERO, I16F16::ZERO];

/// Scene (c): 256 points seen from [`SOFT`]'s apex at 16 angles θ ∈ [0.319, 0.591] off its axis
/// (strictly inside the ramp (0.3, 0.6), by more than any tier's angle tolerance) and 16
/// distances d ∈ [0.75, 9] (inside the radius 10; 1 + 0.1·d + 0.01·d² > 1 at every one), each
/// turned about the axis by its own multiple of the golden angle.
pub static RAMP: [Point; POINTS] = ramp();

const fn grid() -> [Point; POINTS] {
    let mut points = [[I16F16::ZERO; 3]; POINTS];
    let mut i = 0;
    while i < POINTS {
        let x = -4 * 65536 + (i % 16) as i32 * 32768;
        let y = -4 * 65536 + (i / 16) as i32 * 32768;
        points[i] = [I16F16::from_bits(x), I16F16::from_bits(y), I16F16::ZERO];
        i += 1;
    }
    points
}

const fn ramp() -> [Point; POINTS] {
    const GOLDEN_ANGLE: f64 = 2.399_963_229_728_653;
    let mut points = [[I16F16::ZERO; 3]; POINTS];
    let mut k = 0;
    while k < POINTS {
        let theta = 0.31 + 0.28 * ((k / 16) as f64 + 0.5) / 16.0;
        let d = 0.75 + 0.55 * (k % 16) as f64;
        let phi = GOLDEN_ANGLE * k as f64;
        let r = d * sin(theta);
        points[k] = [
            fixed(r * cos(phi)),
            fixed(r * sin(phi)),
            fixed(SOFT.location[2] as f64 - d * cos(theta)),
        ];
        k += 1;
    }
    points
}

/// LEDs per side of scene (e)'s panel.
pub const PANEL_SIDE: usize = 30;

/// LEDs of scene (e)'s panel.
pub const PANEL_POINTS: usize = PANEL_SIDE * PANEL_SIDE;

/// Scene (e): a 30 × 30 LED panel of pitch 0.25 centred at (0.4, −0.3, 0), its rows turned 20°
/// from the x axis and the whole plane tilted 35° about the axis (1, 2, 0)/√5, so that no row,
/// column or normal lies along a world axis; lit by the rig of (d). Row r starts at
/// `PANEL_STARTS[r]` and steps by [`PANEL_STEP`]; `PANEL[r · 30 + k]` is its point k, exactly
/// `start + k·step` (as [`point_on_line`](spotlight::point_on_line) gives it).
pub static PANEL: [Point; PANEL_POINTS] = panel();

/// The first LED of each row of [`PANEL`].
pub static PANEL_STARTS: [Point; PANEL_SIDE] = panel_starts();

/// The step from one LED of a [`PANEL`] row to the next.
pub const PANEL_STEP: Point = panel_axes().0;

/// The panel's row step and column step (pitch 0.25 along its in-plane axes), in the point
/// format.
const fn panel_axes() -> (Point, Point) {
    const PITCH: f64 = 0.25;
    let (turn, tilt) = (
        20.0 * core::f64::consts::PI / 180.0,
        35.0 * core::f64::consts::PI / 180.0,
    );
    let along = [cos(turn), sin(turn), 0.0];
    let across = [-sin(turn), cos(turn), 0.0];
    let root5 = 2.23606797749979;
    let axis = [1.0 / root5, 2.0 / root5, 0.0];
    let (along, across) = (rotate(along, axis, tilt), rotate(across, axis, tilt));
    (
        [
            fixed(PITCH * along[0]),
            fixed(PITCH * along[1]),
            fixed(PITCH * along[2]),
        ],
        [
            fixed(PITCH * across[0]),
            fixed(PITCH * across[1]),
            fixed(PITCH * across[2]),
        ],
    )
}

/// `v` turned by `angle` about the unit `axis` (Rodrigues).
const fn rotate(v: [f64; 3], a: [f64; 3], angle: f64) -> [f64; 3] {
    let (c, s) = (cos(angle), sin(angle));
    let dot = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
    let cross = [
        a[1] * v[2] - a[2] * v[1],
        a[2] * v[0] - a[0] * v[2],
        a[0] * v[1] - a[1] * v[0],
    ];
    let mut out = [0.0; 3];
    let mut i = 0;
    while i < 3 {
        out[i] = v[i] * c + cross[i] * s + a[i] * dot * (1.0 - c);
        i += 1;
    }
    out
}

const fn panel_starts() -> [Point; PANEL_SIDE] {
    const CENTRE: [i32; 3] = [26214, -19661, 0];
    let (along, across) = panel_axes();
    let half = (PANEL_SIDE as i32 - 1) as i64;
    let mut starts = [[I16F16::ZERO; 3]; PANEL_SIDE];
    let mut r = 0;
    while r < PANEL_SIDE {
        let mut i = 0;
        while i < 3 {
            // centre − 14.5·along + (r − 14.5)·across, in units of 2^-17 (halves of the
            // format's step), rounded to the format.
            let twice = 2 * CENTRE[i] as i64 - half * along[i].to_bits() as i64
                + (2 * r as i64 - half) * across[i].to_bits() as i64;
            starts[r][i] = I16F16::from_bits(((twice + 1) >> 1) as i32);
            i += 1;
        }
        r += 1;
    }
    starts
}

const fn panel() -> [Point; PANEL_POINTS] {
    let starts = panel_starts();
    let step = PANEL_STEP;
    let mut points = [[I16F16::ZERO; 3]; PANEL_POINTS];
    let mut n = 0;
    while n < PANEL_POINTS {
        let (r, k) = (n / PANEL_SIDE, n % PANEL_SIDE);
        let mut i = 0;
        while i < 3 {
            points[n][i] = I16F16::from_bits(starts[r][i].to_bits() + k as i32 * step[i].to_bits());
            i += 1;
        }
        n += 1;
    }
    points
}

/// `x` rounded to the nearest I16F16.
const fn fixed(x: f64) -> I16F16 {
    let scaled = x * 65536.0;
    I16F16::from_bits(
        (if scaled < 0.0 {
            scaled - 0.5
        } else {
            scaled + 0.5
        }) as i32,
    )
}

/// sin x by its Taylor series after reduction to [−π, π] (for building [`RAMP`] at compile time;
/// far more accurate than the I16F16 rounding that follows).
const fn sin(x: f64) -> f64 {
    const TAU: f64 = core::f64::consts::TAU;
    let mut x = x - TAU * ((x / TAU) as i64 as f64);
    if x > core::f64::consts::PI {
        x -= TAU;
    } else if x < -core::f64::consts::PI {
        x += TAU;
    }
    let (mut term, mut sum, mut n) = (x, x, 1.0);
    while n < 40.0 {
        term *= -x * x / ((n + 1.0) * (n + 2.0));
        sum += term;
        n += 2.0;
    }
    sum
}

const fn cos(x: f64) -> f64 {
    sin(x + core::f64::consts::FRAC_PI_2)
}

/// Scene (d): 8 lights and their ancestor transforms — soft and hard cones, attenuated and not,
/// coloured, one with a small radius, one placed by a rotation.
pub fn rig() -> [(SpotLight, Affine); RIG_LIGHTS] {
    let at = |light: SpotLight| (light, Affine::IDENTITY);
    [
        at(SOFT),
        at(SpotLight {
            location: [2.0, 2.0, 3.0],
            ..DEFAULT
        }),
        at(SpotLight {
            location: [-2.0, 1.0, 4.0],
            direction: [0.3, -0.2, -1.0],
            beam_width: 0.2,
            cut_off_angle: 0.5,
            attenuation: [1.0, 0.2, 0.05],
            radius: 12.0,
            color: [1.0, 0.5, 0.2],
            ..SpotLight::VRML97
        }),
        at(SpotLight {
            location: [3.0, -3.0, 2.0],
            direction: [-1.0, 1.0, -1.0],
            beam_width: 1.5,
            cut_off_angle: 0.7,
            attenuation: [0.5, 0.3, 0.0],
            color: [0.2, 1.0, 0.4],
            ..SpotLight::VRML97
        }),
        at(SpotLight {
            location: [0.0, -4.0, 5.0],
            direction: [0.0, 1.0, -1.0],
            beam_width: 0.5,
            cut_off_angle: 1.2,
            intensity: 0.6,
            ..SpotLight::VRML97
        }),
        (
            SpotLight {
                location: [0.0, 3.0, 3.0],
                direction: [0.0, 0.0, -1.0],
                beam_width: 0.35,
                cut_off_angle: 0.8,
                attenuation: [1.0, 0.05, 0.02],
                radius: 15.0,
                color: [0.9, 0.9, 1.0],
                ..SpotLight::VRML97
            },
            Affine::rotation([1.0, 0.0, 0.0], -0.4),
        ),
        at(SpotLight {
            location: [-3.0, -3.0, 3.0],
            beam_width: 0.4,
            cut_off_angle: 0.9,
            attenuation: [1.0, 0.0, 0.1],
            intensity: 0.8,
            color: [0.3, 0.3, 1.0],
            ..SpotLight::VRML97
        }),
        at(SpotLight {
            location: [1.0, -1.0, 2.5],
            direction: [0.2, 0.1, -1.0],
            beam_width: 0.25,
            cut_off_angle: 0.45,
            attenuation: [1.0, 0.5, 0.0],
            radius: 4.0,
            color: [1.0, 0.2, 0.8],
            ..SpotLight::VRML97
        }),
    ]
}

/// `light` with its ancestor transform applied to its location and direction, for backends
/// without a transform of their own. Exact for rigid motions (rotations, translations), which
/// leave the radius and attenuation as they are; [`rig`] uses no other.
pub fn world(light: &SpotLight, ancestors: &Affine) -> SpotLight {
    let widen = |v: [f32; 3]| v.map(|c| c as f64);
    let narrow = |v: [f64; 3]| v.map(|c| c as f32);
    SpotLight {
        location: narrow(ancestors.apply(widen(light.location))),
        direction: narrow(ancestors.apply_linear(widen(light.direction))),
        ..*light
    }
}
