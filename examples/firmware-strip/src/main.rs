//! Cortex-M4F firmware: lights a 32-pixel LED strip from the demo stage scene, baked at build
//! time.
//!
//! `build.rs` bakes `examples/scenes/stage.wrl` with `spotlight-bake` into constants that rustc
//! compiles (the `fast` rig of its five lights), so the image holds no loader, no decimal parser
//! and no f64 code. The firmware lights the strip whose pixel `i` sits at (−4 + 0.25·i, 0, 0),
//! one run of equally spaced points (`Rig::rows`, a row of up to `ROW_CHUNK` pixels at a time,
//! with no buffer the size of the strip). It logs, with defmt over semihosting, the line
//! `led,red,green,blue` and then one line `i,r,g,b` per pixel in raw `fast` levels (256 is full
//! scale), then exits QEMU.
//!
//! ```text
//! bash examples/firmware-strip/run.sh
//! ```
//!
//! builds it for `thumbv7em-none-eabihf`, runs it under `qemu-system-arm -M mps2-an386`, decodes
//! the log with `defmt-print` and diffs it against the host checker
//! (`spotlight strip examples/scenes/stage.wrl -4,0,0 0.25,0,0 32`).
#![no_std]
#![no_main]
#![forbid(unsafe_code)]

use core::panic::PanicInfo;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use defmt_semihosting as _;
use spotlight::{Rig, Run, I16F16};

/// The stage's lights, baked by `build.rs`.
mod stage {
    include!(concat!(env!("OUT_DIR"), "/stage.rs"));
}

/// The rig, in flash.
static RIG: Rig<stage::Tier, { stage::LIGHTS.len() }> = stage::RIG;

/// The strip's pixel count.
const PIXELS: usize = 32;

/// The strip: pixel `i` at (−4 + 0.25·i, 0, 0), from raw I16F16 bits (exact, no float rounding).
const STRIP: Run = Run {
    start: [I16F16::from_bits(-4 << 16), I16F16::ZERO, I16F16::ZERO],
    step: [I16F16::from_bits(1 << 14), I16F16::ZERO, I16F16::ZERO],
    len: PIXELS,
};

#[entry]
fn main() -> ! {
    defmt::println!("led,red,green,blue");
    for (i, [r, g, b]) in RIG.rows([STRIP]).enumerate() {
        let (r, g, b) = (r.raw(), g.raw(), b.raw());
        defmt::println!("{=usize},{=u32},{=u32},{=u32}", i, r, g, b);
    }
    exit(debug::EXIT_SUCCESS)
}

/// Ends the QEMU run with `status`; spins if no debugger answers (on real hardware).
fn exit(status: debug::ExitStatus) -> ! {
    debug::exit(status);
    loop {
        core::hint::spin_loop();
    }
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    exit(debug::EXIT_FAILURE)
}
