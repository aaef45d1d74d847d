//! The measured regions. Each is announced on the semihosting console, then run between a call
//! of [`bench_begin`] and one of [`bench_end`]; run.sh counts the instructions QEMU's trace
//! shows between the two and reads the announcements for the table:
//!
//! `REGION|<index>|<kind>|<backend>|<scene>|<evaluations>`
//!
//! with kind `calibrate` (a fixed instruction sequence, one per architecture, that checks the
//! trace's instruction count and the M0 cycle model), `empty` (the harness alone), `loop` (the
//! per-point loop alone), `scene` (one light over 256 points), `frame` (a rig rendering 256
//! points; evaluations = lights × points) or `reaim` (a light re-aimed or moved in fixed point;
//! evaluations = calls).

use crate::semihosting::hprintln;
use core::hint::black_box;
use spotlight::fast::Fast;
use spotlight::precise::Precise;
use spotlight::Rig;
use spotlight::{Level, Light, Point, Tier};

use crate::backend::{Backend, Colored, Eval, Fixed, Frame};
use crate::naive;
use crate::scenes::{
    self, GRID, PANEL, PANEL_SIDE, PANEL_STARTS, PANEL_STEP, POINTS, RIG_LIGHTS, ROW, ROW_STEP,
};

/// Every row of the table, in order: one line per backend (a new backend's `.text` figure needs
/// a size probe too: a feature here, in Cargo.toml, build.rs and run.sh).
pub fn run() -> Result<(), &'static str> {
    let mut bench = Bench { next: 0 };
    bench.harness();
    if cfg!(feature = "quick") {
        // Scenes (b) and (c) per point in both tiers ((c): every point in the ramp and
        // attenuated, the lit-point kernel alone).
        let light = <Fixed<Fast>>::light(&scenes::SOFT).ok_or("fast: (b) does not compile")?;
        bench.scene("fast", "(b)", &light, &scenes::GRID);
        bench.scene("fast", "(c)", &light, &scenes::RAMP);
        let precise =
            <Fixed<Precise>>::light(&scenes::SOFT).ok_or("precise: (b) does not compile")?;
        bench.scene("precise", "(b)", &precise, &scenes::GRID);
        bench.scene("precise", "(c)", &precise, &scenes::RAMP);
        // And the row paths: spans, guesses and certificates, a light's rows and a rig's.
        bench.lines::<Fast>("fast lines")?;
        // Re-aiming and moving scene (b)'s light in fixed point, per call.
        bench.reaims::<Fast>("fast reaim")?;
        bench.reaims::<Precise>("precise reaim")?;
        bench.moves::<Fast>("fast move")?;
        bench.long_rows("precise lines", "(f)", &precise);
        return Ok(());
    }
    check_ramp::<Fast>()?;
    check_ramp::<Precise>()?;
    bench.backend::<Fixed<Fast>>()?;
    bench.lines::<Fast>("fast lines")?;
    bench.colors::<Fast>("fast color")?;
    bench.reaims::<Fast>("fast reaim")?;
    bench.moves::<Fast>("fast move")?;
    bench.backend::<Fixed<Precise>>()?;
    bench.reaims::<Precise>("precise reaim")?;
    bench.moves::<Precise>("precise move")?;
    bench.lines::<Precise>("precise lines")?;
    bench.colors::<Precise>("precise color")?;
    crate::float_row!(bench, FloatLibm, "libm", spotlight::float::LibmLight)?;
    crate::float_row!(
        bench,
        FloatMicromath,
        "micromath",
        spotlight::float::MicromathLight
    )?;
    crate::float_row!(bench, NaiveLibm, "naive f32 + libm", naive::Libm)?;
    crate::float_row!(
        bench,
        NaiveMicromath,
        "naive f32 + micromath",
        naive::Micromath
    )?;
    Ok(())
}

/// Scene (c)'s promise, checked with tier `T` (outside any region): at every point the spot
/// factor is strictly between 0 and 1 and the attenuation below 1.
fn check_ramp<T: Tier>() -> Result<(), &'static str> {
    let light = Light::<T>::compile(&scenes::SOFT).map_err(|_| "(c) does not compile")?;
    for &p in &scenes::RAMP {
        let spot = light.spot(p);
        if spot == Level::ZERO || spot == Level::ONE || light.attenuation(p) == Level::ONE {
            return Err("scene (c) has a point outside the ramp or unattenuated");
        }
    }
    Ok(())
}

/// The start of a measured region; run.sh finds its address in the trace.
#[inline(never)]
fn bench_begin(region: u32) {
    black_box(region);
}

/// The end of a measured region.
#[inline(never)]
fn bench_end(region: u32) {
    black_box(!region);
}

// SAFETY: a self-contained function in its own section, called only from `Bench::harness`.
#[cfg(target_arch = "arm")]
#[allow(unsafe_code)]
mod calibrate {
    core::arch::global_asm!(
        // A fixed sequence for checking the cycle model (run.sh knows its expected count: 22
        // instructions, 48 Cortex-M0 cycles): pushes and pops with and without PC, a loop whose
        // branch is taken twice and falls through once, LDM/STM, LDR/STR from the stack and from a
        // literal pool, MULS, an unconditional branch, BL and BX.
        ".section .text.bench_calibrate,\"ax\",%progbits",
        ".syntax unified",
        ".thumb",
        ".global bench_calibrate",
        ".type bench_calibrate,%function",
        ".thumb_func",
        "bench_calibrate:",
        "    push {{r4, r5, lr}}",     // 1 + 3
        "    movs r0, #3",             // 1
        "1:  subs r0, #1",             // 1 × 3
        "    bne 1b",                  // 3 + 3 + 1
        "    sub sp, #8",              // 1
        "    mov r1, sp",              // 1
        "    stm r1!, {{r4, r5}}",     // 1 + 2
        "    subs r1, #8",             // 1
        "    ldm r1!, {{r4, r5}}",     // 1 + 2
        "    ldr r2, [sp]",            // 2
        "    str r2, [sp, #4]",        // 2
        "    ldr r3, 3f",              // 2
        "    muls r2, r3, r2",         // 1
        "    add sp, #8",              // 1
        "    b 2f",                    // 3
        "    nop",                     // skipped
        "2:  bl bench_calibrate_leaf", // 4
        "    pop {{r4, r5, pc}}",      // 4 + 2
        "    .p2align 2",
        "3:  .word 0x01234567",
        ".size bench_calibrate, . - bench_calibrate",
        ".global bench_calibrate_leaf",
        ".type bench_calibrate_leaf,%function",
        ".thumb_func",
        "bench_calibrate_leaf:",
        "    bx lr", // 3
        ".size bench_calibrate_leaf, . - bench_calibrate_leaf",
    );

    extern "C" {
        pub fn bench_calibrate();
    }
}
// SAFETY: a self-contained function in its own section, called only from `Bench::harness`.
#[cfg(target_arch = "riscv32")]
#[allow(unsafe_code)]
mod calibrate {
    core::arch::global_asm!(
        // The same check for the RV32IMC trace (no cycle model there: run.sh expects 22
        // instructions, as on the ARM cores): compressed and 32-bit encodings, stores and loads
        // on the stack, a loop whose branch is taken twice and falls through once, MUL and DIVU,
        // an unconditional jump, JAL and the leaf's return.
        ".section .text.bench_calibrate,\"ax\",@progbits",
        ".global bench_calibrate",
        ".type bench_calibrate,@function",
        ".p2align 1",
        "bench_calibrate:",
        "    addi sp, sp, -16",   // 1 (c.addi16sp)
        "    sw ra, 12(sp)",      // 1 (c.swsp)
        "    li a0, 3",           // 1 (c.li)
        "1:  addi a0, a0, -1",    // 1 × 3 (c.addi)
        "    bnez a0, 1b",        // 1 × 3 (c.bnez; taken twice)
        "    sw a0, 4(sp)",       // 1 (c.swsp)
        "    lw a1, 4(sp)",       // 1 (c.lwsp)
        "    lui a2, 0x12345",    // 1 (32-bit)
        "    addi a2, a2, 0x678", // 1 (32-bit)
        "    mul a1, a1, a2",     // 1 (32-bit)
        "    divu a1, a2, a2",    // 1 (32-bit)
        ".option push",
        ".option norvc",
        "    addi a3, a1, 1", // 1 (32-bit)
        "    j 2f",           // 1 (32-bit jal x0)
        ".option pop",
        "    nop",                          // skipped
        "2:  jal ra, bench_calibrate_leaf", // 1 (32-bit)
        "    lw ra, 12(sp)",                // 1 (c.lwsp)
        "    addi sp, sp, 16",              // 1 (c.addi16sp)
        "    ret",                          // 1 (c.jr)
        ".size bench_calibrate, . - bench_calibrate",
        ".global bench_calibrate_leaf",
        ".type bench_calibrate_leaf,@function",
        "bench_calibrate_leaf:",
        "    ret", // 1 (c.jr)
        ".size bench_calibrate_leaf, . - bench_calibrate_leaf",
    );

    extern "C" {
        pub fn bench_calibrate();
    }
}
use calibrate::bench_calibrate;

/// How many calls a re-aim or move region makes.
const REAIMS: usize = 32;

/// A moving head's pan and tilt sweep: directions (or, for a move, locations) in the point
/// format, each component of every magnitude from a step to thousands of units.
const SWEEP: [Point; REAIMS] = {
    let mut sweep = [[spotlight::I16F16::ZERO; 3]; REAIMS];
    let mut k = 0;
    while k < REAIMS {
        let t = k as i32;
        sweep[k] = [
            spotlight::I16F16::from_bits((t - 16) * 4099),
            spotlight::I16F16::from_bits((t * t * 977) % 65536 - 20000),
            spotlight::I16F16::from_bits(-(1 << 16) - t * 123_457),
        ];
        k += 1;
    }
    sweep
};

/// `light` re-aimed along each direction in turn (`Light::aim`).
#[inline(never)]
fn reaim<T: Tier>(light: &mut Light<T>, directions: &[Point; REAIMS]) {
    for d in directions {
        black_box(light.aim(*black_box(d)).is_ok());
    }
}

/// `light` moved to each location in turn (`Light::move_to`).
#[inline(never)]
fn move_to<T: Tier>(light: &mut Light<T>, locations: &[Point; REAIMS]) {
    for p in locations {
        black_box(light.move_to(*black_box(p)).is_ok());
    }
}

/// The per-point loop with the evaluation replaced by passing the point through.
#[inline(never)]
fn baseline(points: &[Point; POINTS]) {
    for p in points {
        black_box(black_box(p)[0]);
    }
}

/// One light over the points.
#[inline(never)]
fn scene<L: Eval>(light: &L, points: &[Point; POINTS]) {
    for p in points {
        black_box(light.eval(*black_box(p)));
    }
}

/// One light over the grid, a row at a time (start and step through `black_box`, as a
/// firmware's map gives them).
#[inline(never)]
fn rows<T: Tier>(light: &Light<T>, out: &mut [spotlight::Level<T>; POINTS]) {
    for (start, row) in GRID.iter().step_by(ROW).zip(out.chunks_exact_mut(ROW)) {
        light.along(black_box(*start), black_box(ROW_STEP), row);
    }
}

/// Points per row of scenes (f) and (g).
const LONG_ROW: usize = 144;

/// Rows of scenes (f) and (g).
const LONG_ROWS: usize = 16;

/// The step of scenes (f) and (g): 8/144 in x, spanning (b)'s floor.
const LONG_STEP: Point = [
    spotlight::I16F16::from_bits(8 * 65536 / LONG_ROW as i32),
    spotlight::I16F16::ZERO,
    spotlight::I16F16::ZERO,
];

/// One light over 16 rows of 144 points spanning the grid's floor (scenes (f), (g)), start
/// and step through `black_box`.
#[inline(never)]
fn long_rows<T: Tier>(light: &Light<T>, out: &mut [spotlight::Level<T>; LONG_ROW]) {
    for r in 0..LONG_ROWS {
        let start = [
            spotlight::I16F16::from_bits(-4 * 65536),
            spotlight::I16F16::from_bits(-4 * 65536 + r as i32 * 32768),
            spotlight::I16F16::ZERO,
        ];
        light.along(black_box(start), black_box(LONG_STEP), out);
        black_box(&*out);
    }
}

/// One frame of a rig over the grid, a row at a time.
#[inline(never)]
fn rig_rows<T: Tier>(rig: &Rig<T, RIG_LIGHTS>, out: &mut [[spotlight::Level<T>; 3]; POINTS]) {
    for (start, row) in GRID.iter().step_by(ROW).zip(out.chunks_exact_mut(ROW)) {
        rig.render_line(black_box(*start), black_box(ROW_STEP), row);
    }
}

/// One frame of a rig.
#[inline(never)]
fn frame<R: Frame>(rig: &R, points: &[Point; POINTS], out: &mut [R::Out; POINTS]) {
    rig.render(points, out);
}

/// One frame of a rig over the panel (e), a row's worth of points at a time into a row's
/// buffer, as a firmware streaming to its LEDs would.
#[inline(never)]
fn panel<R: Frame>(rig: &R, out: &mut [R::Out; PANEL_SIDE]) {
    for row in PANEL.chunks_exact(PANEL_SIDE) {
        rig.render(row, out);
        black_box(&*out);
    }
}

/// One frame of a rig over the panel (e), a row at a time by `render_line`.
#[inline(never)]
fn panel_rows<T: Tier>(rig: &Rig<T, RIG_LIGHTS>, out: &mut [[spotlight::Level<T>; 3]; PANEL_SIDE]) {
    for start in &PANEL_STARTS {
        rig.render_line(black_box(*start), black_box(PANEL_STEP), out);
        black_box(&*out);
    }
}

pub struct Bench {
    next: u32,
}

impl Bench {
    /// Announces a region and runs `f` between the markers.
    fn region(
        &mut self,
        kind: &str,
        backend: &str,
        scene: &str,
        evaluations: usize,
        f: impl FnOnce(),
    ) {
        let index = self.next;
        self.next += 1;
        hprintln!(
            "REGION|{}|{}|{}|{}|{}",
            index,
            kind,
            backend,
            scene,
            evaluations
        );
        bench_begin(index);
        f();
        bench_end(index);
    }

    /// The calibration sequence, the harness alone and the loop alone.
    fn harness(&mut self) {
        // SAFETY: `bench_calibrate` (above) follows the AAPCS, or the RISC-V calling convention:
        // it restores the callee-saved registers it uses (r4, r5; ra) and sp, and touches only
        // its own stack space.
        #[allow(unsafe_code)]
        self.region("calibrate", "-", "-", 1, || unsafe { bench_calibrate() });
        self.region("empty", "-", "-", 1, || {});
        self.region("loop", "-", "-", POINTS, || {
            baseline(black_box(&scenes::GRID))
        });
    }

    fn scene<L: Eval>(&mut self, backend: &str, name: &str, light: &L, points: &[Point; POINTS]) {
        self.region("scene", backend, name, POINTS, || {
            scene(black_box(light), black_box(points))
        });
    }

    /// Scene (b)'s light re-aimed in fixed point ([`Light::aim`]), per call (the loop and its
    /// `black_box` included), as the table's `backend`.
    #[inline(never)]
    pub fn reaims<T: Tier>(&mut self, backend: &str) -> Result<(), &'static str> {
        let mut light = Light::<T>::compile(&scenes::SOFT).map_err(|_| "(b) does not compile")?;
        self.region("reaim", backend, "(b)", REAIMS, || {
            reaim(black_box(&mut light), black_box(&SWEEP))
        });
        black_box(&light);
        Ok(())
    }

    /// Scene (b)'s light moved in fixed point ([`Light::move_to`]), per call.
    #[inline(never)]
    pub fn moves<T: Tier>(&mut self, backend: &str) -> Result<(), &'static str> {
        let mut light = Light::<T>::compile(&scenes::SOFT).map_err(|_| "(b) does not compile")?;
        self.region("reaim", backend, "(b)", REAIMS, || {
            move_to(black_box(&mut light), black_box(&SWEEP))
        });
        black_box(&light);
        Ok(())
    }

    /// Scene (f) or (g): `light` over 16 rows of 144 points, a row at a time.
    fn long_rows<T: Tier>(&mut self, backend: &str, name: &str, light: &Light<T>) {
        let mut out = [spotlight::Level::<T>::ZERO; LONG_ROW];
        self.region("lines", backend, name, LONG_ROW * LONG_ROWS, || {
            long_rows(black_box(light), black_box(&mut out))
        });
        black_box(&out);
    }

    /// Scenes (a), (b), (c), (d) and (e) for backend `B`.
    // Not inlined: each backend's lights and output buffer live in its own frame, popped before
    // the next backend runs (inlined, they add up past the micro:bit's 16 KiB of RAM).
    #[inline(never)]
    pub fn backend<B: Backend>(&mut self) -> Result<(), &'static str> {
        let name = B::NAME;
        let a = B::light(&scenes::DEFAULT).ok_or("(a) does not compile")?;
        let b = B::light(&scenes::SOFT).ok_or("(b) does not compile")?;
        self.scene(name, "(a)", &a, &scenes::GRID);
        self.scene(name, "(b)", &b, &scenes::GRID);
        self.scene(name, "(c)", &b, &scenes::RAMP);
        let rig = B::rig(&scenes::rig()).ok_or("(d) does not compile")?;
        let mut out = [<B::Rig as Frame>::zero(); POINTS];
        self.region("frame", name, "(d)", RIG_LIGHTS * POINTS, || {
            frame(
                black_box(&rig),
                black_box(&scenes::GRID),
                black_box(&mut out),
            )
        });
        black_box(&out);
        let mut row = [<B::Rig as Frame>::zero(); PANEL_SIDE];
        self.region("frame", name, "(e)", RIG_LIGHTS * PANEL.len(), || {
            panel(black_box(&rig), black_box(&mut row))
        });
        Ok(())
    }

    /// Scenes (a) and (b) for tier `T` in colour (`Light::color` per point, as the README's
    /// firmware example calls it), as the table's `backend`; both lights are white, the VRML
    /// default (the rig (d) has tinted ones).
    #[inline(never)]
    pub fn colors<T: Tier>(&mut self, backend: &str) -> Result<(), &'static str> {
        let a = Light::<T>::compile(&scenes::DEFAULT).map_err(|_| "(a) does not compile")?;
        let b = Light::<T>::compile(&scenes::SOFT).map_err(|_| "(b) does not compile")?;
        self.scene(backend, "(a)", &Colored(a), &scenes::GRID);
        self.scene(backend, "(b)", &Colored(b), &scenes::GRID);
        Ok(())
    }

    /// Scenes (a), (b), (d) and (e) for tier `T`, the grid and the panel lit a row at a time (`along`,
    /// `render_line`), as the table's `backend`.
    #[inline(never)]
    pub fn lines<T: Tier>(&mut self, backend: &str) -> Result<(), &'static str> {
        let a = Light::<T>::compile(&scenes::DEFAULT).map_err(|_| "(a) does not compile")?;
        let b = Light::<T>::compile(&scenes::SOFT).map_err(|_| "(b) does not compile")?;
        let mut out = [spotlight::Level::<T>::ZERO; POINTS];
        for (scene, light) in [("(a)", &a), ("(b)", &b)] {
            self.region("lines", backend, scene, POINTS, || {
                rows(black_box(light), black_box(&mut out))
            });
        }
        black_box(&out);
        self.long_rows(backend, "(f)", &b);
        self.long_rows(backend, "(g)", &a);
        let h = Light::<T>::compile(&scenes::FLOOD).map_err(|_| "(h) does not compile")?;
        self.long_rows(backend, "(h)", &h);
        let rig = <Fixed<T>>::rig(&scenes::rig()).ok_or("(d) does not compile")?;
        let mut out = [[spotlight::Level::<T>::ZERO; 3]; POINTS];
        self.region("lines", backend, "(d)", RIG_LIGHTS * POINTS, || {
            rig_rows(black_box(&rig), black_box(&mut out))
        });
        black_box(&out);
        let mut row = [[spotlight::Level::<T>::ZERO; 3]; PANEL_SIDE];
        self.region("lines", backend, "(e)", RIG_LIGHTS * PANEL.len(), || {
            panel_rows(black_box(&rig), black_box(&mut row))
        });
        Ok(())
    }
}
