//! Cortex-M0 firmware (BBC micro:bit v1, nRF51822): lights an LED map under the demo stage, both
//! baked at build time.
//!
//! `build.rs` bakes `examples/scenes/stage.wrl` and `leds.json` (the micro:bit's 5 × 5 matrix in
//! millimetres, scaled by 400 onto the stage floor) with `spotlight-bake` into constants that
//! rustc compiles: the `fast` rig of the stage's five lights and the map's 25 points. The image
//! holds no loader, no decimal parser and no float code (the M0 has no FPU). The firmware
//! renders the map into a buffer, logs, with defmt over semihosting, the line
//! `led,red,green,blue` and then one line `i,r,g,b` per LED in raw `fast` levels (256 is full
//! scale), then exits QEMU.
//!
//! ```text
//! bash examples/firmware-microbit/run.sh
//! ```
//!
//! builds it for `thumbv6m-none-eabi`, runs it under `qemu-system-arm -M microbit`, decodes the
//! log with `defmt-print` and diffs it against the host checker (`cargo run --example scene --
//! examples/scenes/stage.wrl --map examples/firmware-microbit/leds.json --unit mm --scale 400`).
#![no_std]
#![no_main]
#![forbid(unsafe_code)]

use core::panic::PanicInfo;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use defmt_semihosting as _;
use spotlight::fast::Level;
use spotlight::rig::Rig;

/// The stage's lights and the map's points, baked by `build.rs`.
mod stage {
    include!(concat!(env!("OUT_DIR"), "/stage.rs"));
}

/// The rig, in flash.
static RIG: Rig<stage::Tier, { stage::LIGHTS.len() }> = stage::RIG;

#[entry]
fn main() -> ! {
    let mut out = [[Level::ZERO; 3]; stage::POINTS.len()];
    RIG.render(&stage::POINTS, &mut out);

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
