//! Cortex-M0 firmware (BBC micro:bit v1, nRF51822): lights an LED map under the demo stage, both
//! baked at build time.
//!
//! `build.rs` bakes `examples/scenes/stage.wrl` and `leds.json` (the micro:bit's 5 × 5 matrix in
//! millimetres, scaled by 400 onto the stage floor) with `spotlight-bake` into constants that
//! rustc compiles: the `fast` rig of the stage's five lights and the map's 25 points. The image
//! holds no loader, no decimal parser and no float code (the M0 has no FPU). The firmware
//! writes the rig's pixels (`Rig::pixels`, computed as the driver pulls them) to a smart-leds
//! driver that keeps them in a buffer, as a WS2812 driver would shift them out; then it logs,
//! with defmt over semihosting, the line `led,red,green,blue` and one line `i,r,g,b` per LED,
//! the bytes the driver received, and exits QEMU.
//!
//! ```text
//! bash examples/firmware-microbit/run.sh
//! ```
//!
//! builds it for `thumbv6m-none-eabi`, runs it under `qemu-system-arm -M microbit`, decodes the
//! log with `defmt-print` and diffs it against the host (`spotlight map
//! examples/scenes/stage.wrl examples/firmware-microbit/leds.json --unit mm --scale 400 --rgb8`).
#![no_std]
#![no_main]
#![forbid(unsafe_code)]

use core::panic::PanicInfo;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use defmt_semihosting as _;
use smart_leds_trait::{SmartLedsWrite, RGB8};
use spotlight::Rig;

/// The stage's lights and the map's points, baked by `build.rs`.
mod stage {
    include!(concat!(env!("OUT_DIR"), "/stage.rs"));
}

/// The rig, in flash.
static RIG: Rig<stage::Tier, { stage::LIGHTS.len() }> = stage::RIG;

/// A smart-leds driver that keeps what it is sent: where a WS2812 driver would shift each
/// pixel out, this one stores it for the log.
struct Captured {
    pixels: [RGB8; stage::POINTS.len()],
    count: usize,
}

impl SmartLedsWrite for Captured {
    type Error = ();
    type Color = RGB8;

    fn write<T, I>(&mut self, iterator: T) -> Result<(), ()>
    where
        T: IntoIterator<Item = I>,
        I: Into<RGB8>,
    {
        self.count = 0;
        for pixel in iterator {
            *self.pixels.get_mut(self.count).ok_or(())? = pixel.into();
            self.count += 1;
        }
        Ok(())
    }
}

#[entry]
fn main() -> ! {
    let mut strip = Captured {
        pixels: [RGB8::default(); stage::POINTS.len()],
        count: 0,
    };
    if strip.write(RIG.pixels(&stage::POINTS)).is_err() {
        exit(debug::EXIT_FAILURE)
    }

    defmt::println!("led,red,green,blue");
    for (i, p) in strip.pixels[..strip.count].iter().enumerate() {
        defmt::println!("{=usize},{=u8},{=u8},{=u8}", i, p.r, p.g, p.b);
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
