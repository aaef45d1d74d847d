//! Cortex-M firmware for instruction counts under QEMU: each region between two calls of
//! `bench_marker` evaluates one tier over one scene's 256 points. `run.sh` counts the executed
//! instructions between marker hits in QEMU's single-step trace.
#![no_std]
#![no_main]
#![forbid(unsafe_code)]

use core::hint::black_box;
use core::panic::PanicInfo;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use spotlight::format::I16F16;
use spotlight::{fast, precise, Light, Point, SpotLight, Tier};

/// The soft spot of scene (b).
const SOFT: SpotLight = SpotLight {
    location: [0.0, 0.0, 3.0],
    beam_width: 0.3,
    cut_off_angle: 0.6,
    attenuation: [1.0, 0.1, 0.01],
    radius: 10.0,
    ..SpotLight::VRML97
};

/// The VRML97 default light of scene (a), 3 above the floor.
const DEFAULT: SpotLight = SpotLight {
    location: [0.0, 0.0, 3.0],
    ..SpotLight::VRML97
};

macro_rules! bake {
    ($compiled:expr) => {
        match $compiled {
            Ok(light) => light,
            Err(_) => panic!("invalid light"),
        }
    };
}

static FAST_A: fast::Light = bake!(fast::Light::compile(&DEFAULT));
static FAST_B: fast::Light = bake!(fast::Light::compile(&SOFT));
static PRECISE_A: precise::Light = bake!(precise::Light::compile(&DEFAULT));
static PRECISE_B: precise::Light = bake!(precise::Light::compile(&SOFT));

/// The 16×16 floor grid x, y ∈ {−4, −3.5, …, 3.5}, z = 0, as raw I16F16.
fn grid(i: usize) -> Point {
    let x = -4 * 65536 + (i % 16) as i32 * 32768;
    let y = -4 * 65536 + (i / 16) as i32 * 32768;
    [I16F16::from_bits(x), I16F16::from_bits(y), I16F16::ZERO]
}

/// Separates the measured regions; run.sh finds its address in the trace.
#[inline(never)]
fn bench_marker(region: u32) {
    black_box(region);
}

/// The loop alone, with the evaluation replaced by passing the point through.
#[inline(never)]
fn baseline(points: &[Point; 256]) {
    for p in points {
        black_box(black_box(p)[0]);
    }
}

#[inline(never)]
fn scene<T: Tier>(light: &Light<T>, points: &[Point; 256]) {
    for p in points {
        black_box(light.light(*black_box(p)));
    }
}

#[entry]
fn main() -> ! {
    let points: [Point; 256] = core::array::from_fn(grid);
    let points = black_box(&points);
    bench_marker(0);
    baseline(points);
    bench_marker(1);
    scene(black_box(&FAST_A), points);
    bench_marker(2);
    scene(black_box(&FAST_B), points);
    bench_marker(3);
    scene(black_box(&PRECISE_A), points);
    bench_marker(4);
    scene(black_box(&PRECISE_B), points);
    bench_marker(5);
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        core::hint::spin_loop();
    }
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    debug::exit(debug::EXIT_FAILURE);
    loop {
        core::hint::spin_loop();
    }
}
