//! Cortex-M0 firmware (BBC micro:bit v1, nRF51822): lights an LED map under the demo stage, both
//! baked at build time.
//!
//! `build.rs` bakes `examples/scenes/stage.wrl` and `leds.json` (the micro:bit's 5 × 5 matrix in
//! millimetres, scaled by 400 onto the stage floor) with `spotlight-bake` into constants that
//! rustc compiles: the `fast` rig of the stage's five lights and the map's 25 points. The image
//! holds no loader, no decimal parser and no float code (the M0 has no FPU). The firmware
//! writes the rig's pixels to a smart-leds driver that keeps them in a buffer, as a WS2812
//! driver would shift them out: `Rig::pixels_runs` over the map's baked `RUNS` (its five rows of
//! five equally spaced LEDs), each row lit by one `render_line` as the driver pulls its first
//! pixel. Then it logs, with defmt over semihosting, the line `led,red,green,blue` and one line
//! `i,r,g,b` per LED, the bytes the driver received. Then it sweeps one light, a moving head:
//! for each of four frames it re-aims the truss's left spot with `Light::aim` (fixed point, no
//! float code), logs the aim as `aim,LIGHT,X,Y,Z` (the direction's I16F16 bits) and the frame's
//! LEDs as before, and exits QEMU.
//!
//! ```text
//! bash examples/firmware-microbit/run.sh
//! ```
//!
//! builds it for `thumbv6m-none-eabi`, runs it under `qemu-system-arm -M microbit`, decodes the
//! log with `defmt-print` and diffs it against the host (`spotlight map
//! examples/scenes/stage.wrl examples/firmware-microbit/leds.json --unit mm --scale 400 --rgb8`,
//! which lights the map by the same runs, for frame 0, and for each swept frame the same with
//! `--aim LIGHT,X,Y,Z`: the host re-aims its rig with the same library code, so the bytes must
//! match exactly).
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

/// The light the sweep moves (the truss's left spot, placed by a rotation) and how many frames
/// it is re-aimed for after the first.
const SWEPT: usize = 0;
const SWEEP_FRAMES: i32 = 4;

#[entry]
fn main() -> ! {
    let mut strip = Captured {
        pixels: [RGB8::default(); stage::POINTS.len()],
        count: 0,
    };
    // Frame 0: the rig as baked.
    let mut rig = RIG.clone();
    frame(&rig, &mut strip);
    // A moving head: each frame the spot pans a little further along x (its local frame),
    // re-aimed in fixed point, and the frame is lit again. Each frame's aim is logged as
    // `aim,LIGHT,X,Y,Z` (I16F16 bits) for run.sh to re-aim the host's rig the same way.
    for k in 1..=SWEEP_FRAMES {
        let bits = [k << 13, 0, -(1 << 16)];
        let Some(light) = rig.light_mut(SWEPT) else {
            exit(debug::EXIT_FAILURE)
        };
        #[cfg(not(feature = "f32-sweep"))]
        let aimed = light.aim(core::hint::black_box(
            bits.map(spotlight::I16F16::from_bits),
        ));
        // The f32 re-aim, for comparison of what it links (run.sh never builds it).
        #[cfg(feature = "f32-sweep")]
        let aimed = light.set_direction(core::hint::black_box(bits.map(|b| b as f32 / 65536.0)));
        if aimed.is_err() {
            exit(debug::EXIT_FAILURE)
        }
        defmt::println!(
            "aim,{=usize},{=i32},{=i32},{=i32}",
            SWEPT,
            bits[0],
            bits[1],
            bits[2]
        );
        frame(&rig, &mut strip);
    }
    exit(debug::EXIT_SUCCESS)
}

/// Lights the LEDs under `rig` through the driver and logs what it received: the line
/// `led,red,green,blue`, then `i,r,g,b` per LED.
fn frame(rig: &Rig<stage::Tier, { stage::LIGHTS.len() }>, strip: &mut Captured) {
    // By rows: the map's runs of equally spaced LEDs, baked as RUNS.
    if strip.write(rig.pixels_runs(&stage::RUNS)).is_err() {
        exit(debug::EXIT_FAILURE)
    }
    defmt::println!("led,red,green,blue");
    for (i, p) in strip.pixels[..strip.count].iter().enumerate() {
        defmt::println!("{=usize},{=u8},{=u8},{=u8}", i, p.r, p.g, p.b);
    }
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
