#![no_std]
#![no_main]

use panic_halt as _;
use rp2040_hal::{clocks::init_clocks_and_plls, entry, pac, pio::PIOExt};
use rp2040_hal::{gpio::Pins, Clock, Sio, Timer, Watchdog};
use smart_leds_trait::SmartLedsWrite;
use spotlight::output::{Carry, SRGB};
use spotlight::Rig;
use ws2812_pio::Ws2812;

/// The second-stage bootloader, for the board's flash chip.
#[link_section = ".boot2"]
#[used]
static BOOT2_FIRMWARE: [u8; 256] = rp2040_boot2::BOOT_LOADER_W25Q080;

mod stage {
    include!(concat!(env!("OUT_DIR"), "/stage.rs"));
}
static RIG: Rig<stage::Tier, { stage::LIGHTS.len() }> = stage::RIG;

#[entry]
fn main() -> ! {
    let mut pac = pac::Peripherals::take().unwrap();
    let mut watchdog = Watchdog::new(pac.WATCHDOG);
    let Ok(clocks) = init_clocks_and_plls(
        12_000_000, // the crystal
        pac.XOSC,
        pac.CLOCKS,
        pac.PLL_SYS,
        pac.PLL_USB,
        &mut pac.RESETS,
        &mut watchdog,
    ) else {
        panic!("no clocks")
    };
    let sio = Sio::new(pac.SIO);
    let pins = Pins::new(
        pac.IO_BANK0,
        pac.PADS_BANK0,
        sio.gpio_bank0,
        &mut pac.RESETS,
    );
    let timer = Timer::new(pac.TIMER, &mut pac.RESETS, &clocks);
    let (mut pio, sm0, _, _, _) = pac.PIO0.split(&mut pac.RESETS);
    // The strip's data line on GPIO 16.
    let mut ws = Ws2812::new(
        pins.gpio16.into_function(),
        &mut pio,
        sm0,
        clocks.peripheral_clock.freq(),
        timer.count_down(),
    );

    let mut carry = [Carry::START; stage::POINTS.len()];
    loop {
        // Pixels computed as the driver pulls them, a row of the map's equally spaced LEDs at a
        // time (its baked RUNS), gamma-corrected and dithered to 8 bits, with no frame buffer.
        // A frame the driver fails is dropped: the next one redraws it.
        let rows = RIG.pixels_runs(&stage::RUNS);
        ws.write(rows.gamma(&SRGB).dither(&mut carry)).ok();
    }
}
