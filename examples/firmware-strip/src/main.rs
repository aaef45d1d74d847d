//! Cortex-M4F firmware: lights a 32-pixel LED strip from the demo stage scene, baked at build
//! time.
//!
//! `build.rs` bakes `examples/scenes/stage.wrl` with `spotlight-bake` into constants that rustc
//! compiles (the `fast` rig of its five lights), so the image holds no loader, no decimal parser
//! and no f64 code. The firmware renders the strip whose pixel `i` sits at (−4 + 0.25·i, 0, 0),
//! logs, with defmt over semihosting, the line `led,red,green,blue` and then one line `i,r,g,b`
//! per pixel in raw `fast` levels (256 is full scale), then exits QEMU.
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
use spotlight::fast::Level;
use spotlight::Point;
use spotlight::Rig;
use spotlight::I16F16;

/// The stage's lights, baked by `build.rs`.
mod stage {
    include!(concat!(env!("OUT_DIR"), "/stage.rs"));
}

/// The rig, in flash.
static RIG: Rig<stage::Tier, { stage::LIGHTS.len() }> = stage::RIG;

/// The strip's pixel count.
const PIXELS: usize = 32;

/// Pixel `i` at (−4 + 0.25·i, 0, 0), built from raw I16F16 bits (exact, no float rounding).
fn pixel(i: usize) -> Point {
    let x = (-4 << 16) + i as i32 * (1 << 14);
    [I16F16::from_bits(x), I16F16::ZERO, I16F16::ZERO]
}

#[entry]
fn main() -> ! {
    let points: [Point; PIXELS] = core::array::from_fn(pixel);
    let mut out = [[Level::ZERO; 3]; PIXELS];
    RIG.render(&points, &mut out);

    defmt::println!("led,red,green,blue");
    for (i, [r, g, b]) in out.iter().enumerate() {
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
