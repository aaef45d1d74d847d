//! Firmware measuring the SpotLight evaluators under QEMU: the same source builds for
//! thumbv6m-none-eabi (Cortex-M0, `-M microbit`), thumbv7em-none-eabihf (Cortex-M4F,
//! `-M mps2-an386`) and riscv32imc-unknown-none-elf (RV32IMC, `qemu-system-riscv32 -M virt
//! -bios none`, machine mode). Only the runtime, the semihosting crate and the calibration
//! sequence (bench.rs) differ per architecture.
//!
//! Without features it runs every backend over every scene of [`scenes`] (the test kit's), each in a region that
//! run.sh measures in QEMU's single-step trace ([`bench`]); `quick` runs one region for a smoke
//! test; `empty` and `only-*` build the size probes of [`only`] instead. The firmware exits
//! through semihosting: success, or failure if a light does not compile or it panics.
#![no_std]
#![no_main]
// `unsafe` only for the calibration sequence (bench.rs).
#![deny(unsafe_code)]

use core::panic::PanicInfo;
#[cfg(target_arch = "arm")]
use cortex_m_rt::entry;
#[cfg(target_arch = "riscv32")]
use riscv_rt::entry;
use semihosting::debug;

// The console and the exit: ARM semihosting (BKPT 0xAB) or RISC-V's (EBREAK between the
// SLLI/SRAI markers); the two crates have the same API.
#[cfg(target_arch = "arm")]
use cortex_m_semihosting as semihosting;
#[cfg(target_arch = "riscv32")]
use riscv_semihosting as semihosting;
// Linked for its single-hart `critical-section` implementation, which riscv-semihosting takes.
#[cfg(target_arch = "riscv32")]
use riscv as _;

// The measured scenes: the test kit's, shared with the host benches and the tests.
use testkit::scenes;

#[cfg(any(not(probe), feature = "only-libm", feature = "only-micromath"))]
mod naive;

#[cfg(not(probe))]
mod backend;
#[cfg(not(probe))]
mod bench;
#[cfg(not(probe))]
use bench::run;

#[cfg(probe)]
mod only;
#[cfg(probe)]
use only::run;

#[entry]
fn main() -> ! {
    match run() {
        Ok(()) => debug::exit(debug::EXIT_SUCCESS),
        Err(_) => debug::exit(debug::EXIT_FAILURE),
    }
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
