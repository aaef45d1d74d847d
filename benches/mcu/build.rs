//! Puts the target's memory layout where the runtime's `link.x` (cortex-m-rt's or riscv-rt's)
//! finds it as `memory.x`, and sets `cfg(probe)` when a size-probe feature (`empty`, `only-*`)
//! selects the minimal firmware.

use std::{env, fs, path::PathBuf};

fn main() {
    let target = env::var("TARGET").unwrap();
    let memory = match target.as_str() {
        // BBC micro:bit v1 (nRF51822, Cortex-M0), QEMU -M microbit.
        t if t.starts_with("thumbv6m") => "memory/microbit.x",
        // Arm MPS2 AN386 (Cortex-M4F), QEMU -M mps2-an386.
        t if t.starts_with("thumbv7em") => "memory/mps2-an386.x",
        // QEMU virt (RV32IMC), -bios none.
        t if t.starts_with("riscv32") => "memory/qemu-virt.x",
        t => panic!(
            "no memory layout for target {t}: thumbv6m-none-eabi, thumbv7em-none-eabihf or \
             riscv32imc-unknown-none-elf"
        ),
    };
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    fs::write(out.join("memory.x"), fs::read(memory).unwrap()).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed={memory}");
    println!("cargo:rerun-if-changed=build.rs");

    println!("cargo::rustc-check-cfg=cfg(probe)");
    let probes = [
        "EMPTY",
        "ONLY_FAST",
        "ONLY_PRECISE",
        "ONLY_FLOAT_LIBM",
        "ONLY_FLOAT_MICROMATH",
        "ONLY_LIBM",
        "ONLY_MICROMATH",
        "KIND_HARD",
        "KIND_SOFT",
        "KIND_ATTENUATED",
        "KIND_AFFINE",
    ];
    let chosen = probes
        .iter()
        .filter(|p| env::var_os(format!("CARGO_FEATURE_{p}")).is_some())
        .count();
    assert!(chosen <= 1, "choose at most one size probe feature");
    if chosen == 1 {
        println!("cargo:rustc-cfg=probe");
    }
}
