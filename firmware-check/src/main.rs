//! A Cortex-M0 firmware (nRF51, micro:bit v1) that evaluates both tiers per point, re-aims and
//! moves lights in fixed point (`aim`, `move_to`) and runs the output stage per pixel (gamma,
//! dithering, the smart-leds iterators), for `check.sh` to inspect: the linked ELF must contain
//! no soft-float routine and no panic path.
//!
//! The lights are compiled at build time (`static` initialisers are const-evaluated, so the f64
//! compile code is never linked). Points are read through `black_box` and every light is
//! passed through `black_box`, so the linked code is the general per-point path, for any light and
//! any point, with nothing constant-folded away.
#![no_std]
#![no_main]
#![forbid(unsafe_code)]

use core::hint::black_box;
use core::panic::PanicInfo;
use core::sync::atomic::{compiler_fence, Ordering};
use cortex_m_rt::entry;
use spotlight::output::{Carry, Gamma, SRGB};
use spotlight::Rig;
use spotlight::I16F16;
use spotlight::{fast, precise, Affine, Light, Point, SpotLight, Tier};

/// A soft-edged, attenuated light 3 units up, pointing down.
const SOFT: SpotLight = SpotLight {
    location: [0.0, 0.0, 3.0],
    beam_width: 0.3,
    cut_off_angle: 0.6,
    attenuation: [1.0, 0.1, 0.01],
    radius: 10.0,
    ..SpotLight::VRML97
};

/// A non-uniform scale: the light evaluates every point in its local frame.
const SQUASH: Affine = Affine::scale([2.0, 1.0, 0.5]);

/// A rotation by a quarter turn about z with a uniform scale and a translation: folded into the
/// light (its world frame), so re-aiming applies the linear part.
const TURN: Affine = Affine {
    linear: [[0.0, -2.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 2.0]],
    translation: [1.0, -3.0, 0.5],
};

/// A light compiled during const evaluation: an invalid one fails the build.
macro_rules! bake {
    ($compiled:expr) => {
        match $compiled {
            Ok(light) => light,
            Err(_) => panic!("invalid light"),
        }
    };
}

static FAST_HARD: fast::Light = bake!(fast::Light::compile(&SpotLight::VRML97));
static FAST_SOFT: fast::Light = bake!(fast::Light::compile(&SOFT));
static FAST_SQUASHED: fast::Light = bake!(fast::Light::compile_placed(&SOFT, &SQUASH));
static FAST_TURNED: fast::Light = bake!(fast::Light::compile_placed(&SOFT, &TURN));
static PRECISE_TURNED: precise::Light = bake!(precise::Light::compile_placed(&SOFT, &TURN));
static PRECISE_HARD: precise::Light = bake!(precise::Light::compile(&SpotLight::VRML97));
static PRECISE_SOFT: precise::Light = bake!(precise::Light::compile(&SOFT));
static PRECISE_SQUASHED: precise::Light = bake!(precise::Light::compile_placed(&SOFT, &SQUASH));

const POINT_COUNT: usize = 8;

/// Points as raw I16F16 bits (x, y, z); read through `black_box`, so the compiler knows none.
static POINTS: [[i32; 3]; POINT_COUNT] = [
    [0, 0, -65536],                 // on the default light's axis
    [32768, 0, 0],                  // in the soft light's ramp
    [0, 0, 3 << 16],                // the soft light's apex
    [0, 0, 5 << 16],                // behind the soft light
    [0, 11 << 16, 3 << 16],         // beyond its radius
    [65536, 65536, -65536],         // off-axis
    [i32::MIN, i32::MIN, i32::MIN], // the format's corners
    [i32::MAX, i32::MIN, i32::MAX],
];

/// A point's bits as a point.
fn point(bits: &[i32; 3]) -> Point {
    bits.map(I16F16::from_bits)
}

/// Every per-point entry of a light, and a line from `p` in steps of `step`.
#[inline(never)]
fn shade<T: Tier>(light: &Light<T>, p: Point, step: Point) {
    let mut line = [spotlight::Level::<T>::ZERO; 4];
    light.along(p, step, &mut line);
    black_box(&line);
    black_box(light.at(p));
    black_box(light.color(p));
    black_box(light.spot(p));
    black_box(light.attenuation(p));
    black_box(light.evaluate(p));
}

/// The output stage per pixel, as a smart-leds driver pulls it: a rig's pixels at points and
/// along a line, linear and through a gamma table, rounded, dithered and at 16 bits.
#[inline(never)]
fn output<T: Tier>(
    rig: &Rig<T, 2>,
    points: &[Point],
    start: Point,
    step: Point,
    carry: &mut [Carry],
) {
    // Any table: the curve is read through `black_box`.
    let gamma: &Gamma = black_box(&SRGB);
    rig.pixels(points).for_each(|p| {
        black_box(p);
    });
    rig.pixels(points).gamma(gamma).for_each(|p| {
        black_box(p);
    });
    rig.pixels(points).dither(carry).for_each(|p| {
        black_box(p);
    });
    rig.pixels(points).gamma(gamma).dither(carry).for_each(|p| {
        black_box(p);
    });
    rig.pixels(points).rgb16().for_each(|p| {
        black_box(p);
    });
    let line = rig.pixels_line(start, step, black_box(4usize));
    line.gamma(gamma).rgb16().for_each(|p| {
        black_box(p);
    });
}

/// Rigs of two lights each, pushed at run time (no f64: the lights are baked).
fn rigs() -> (Rig<fast::Fast, 2>, Rig<precise::Precise, 2>) {
    let (mut fast, mut precise) = (Rig::new(), Rig::new());
    let _ = fast.push(black_box(FAST_SOFT));
    let _ = fast.push(black_box(FAST_SQUASHED));
    let _ = precise.push(black_box(PRECISE_SOFT));
    let _ = precise.push(black_box(PRECISE_SQUASHED));
    (fast, precise)
}

/// Moving lights, as a firmware does every frame: each light re-aimed and moved in fixed point
/// (`aim`, `move_to`) from run-time input, under no transform, a rotation's folded frame (the
/// ancestors' linear part applied from its bits) and a non-uniform scale's local frame.
#[inline(never)]
fn moving<T: Tier>(light: &Light<T>, direction: Point, location: Point) {
    let mut moved = *light;
    black_box(moved.aim(black_box(direction)).is_ok());
    black_box(moved.move_to(black_box(location)).is_ok());
    black_box(&moved);
}

#[entry]
fn main() -> ! {
    let (fast_rig, precise_rig) = rigs();
    let mut carry = [Carry::START; POINT_COUNT];
    loop {
        // The points, opaque to the optimiser; each line steps by the next point.
        let points = black_box(&POINTS);
        for (i, bits) in points.iter().enumerate() {
            let (p, step) = (point(bits), point(points.get(i + 1).unwrap_or(&points[0])));
            shade(black_box(&FAST_HARD), p, step);
            shade(black_box(&FAST_SOFT), p, step);
            shade(black_box(&FAST_SQUASHED), p, step);
            shade(black_box(&PRECISE_HARD), p, step);
            shade(black_box(&PRECISE_SOFT), p, step);
            shade(black_box(&PRECISE_SQUASHED), p, step);
        }
        for (i, bits) in points.iter().enumerate() {
            let (direction, location) =
                (point(bits), point(points.get(i + 1).unwrap_or(&points[0])));
            moving(black_box(&FAST_SOFT), direction, location);
            moving(black_box(&FAST_TURNED), direction, location);
            moving(black_box(&FAST_SQUASHED), direction, location);
            moving(black_box(&PRECISE_SOFT), direction, location);
            moving(black_box(&PRECISE_TURNED), direction, location);
            moving(black_box(&PRECISE_SQUASHED), direction, location);
        }
        let all: [Point; POINT_COUNT] = points.each_ref().map(point);
        let (start, step) = (point(&points[0]), point(&points[1]));
        output(black_box(&fast_rig), &all, start, step, &mut carry);
        output(black_box(&precise_rig), &all, start, step, &mut carry);
        #[cfg(feature = "canary")]
        canary();
    }
}

/// Links what check.sh must catch: f64 arithmetic (re-aiming at run time), a bounds check and a
/// 64-bit division.
#[cfg(feature = "canary")]
#[inline(never)]
fn canary() {
    let mut light = black_box(FAST_SOFT);
    let aimed = light.set_direction(black_box([0.0, 1.0, -1.0]));
    black_box(aimed.is_ok());
    black_box(&light);
    let table = [1u8, 2, 3];
    black_box(table[black_box(7usize)]);
    black_box(black_box(7u64) / black_box(3u64).max(1));
}

/// Nothing may call this: check.sh fails if it is linked at all.
#[inline(never)]
#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {
        compiler_fence(Ordering::SeqCst);
    }
}
