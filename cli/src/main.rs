//! `spotlight`: a lighting designer's check of a VRML97 or X3D scene, before it is baked into
//! firmware.
//!
//! ```text
//! spotlight check FILE [--strict] [--allow DIR]…
//! spotlight strip FILE X,Y,Z DX,DY,DZ COUNT [--strict] [--allow DIR]… [--rgb8] [--aim LIGHT,X,Y,Z]…
//! spotlight map FILE MAP [--unit m|cm|mm|in] [--scale S] [--strict] [--allow DIR]… [--rgb8] [--aim LIGHT,X,Y,Z]…
//! ```
//!
//! FILE is a `.wrl`, `.x3dv` or `.x3d` file, gzip-compressed or not (`.wrz`, `.x3dz`), read by
//! `spotlight_bake::Files` as a firmware's build script bakes it: Inline and EXTERNPROTO urls
//! relative to the file that names them, inside FILE's folder or a folder given with
//! `--allow DIR` only; network urls and files elsewhere are not read (a note and the loader's
//! warning); files above `spotlight_bake::SIZE_LIMIT` refused. `--strict` makes unknown fields
//! of known nodes errors.
//!
//! - `check` prints one CSV row per placed SpotLight: DEF name, fields as read (the version's
//!   defaults filled in), the composed ancestor transform (row-major 3×4), world location and
//!   unit direction, `file,line,column` of its node and `placed_by` (the USEs, PROTO instances
//!   and Inlines that placed it).
//! - `strip` prints what COUNT LEDs at `X,Y,Z + i·(DX,DY,DZ)` show under the scene's `fast` rig,
//!   `led,red,green,blue` in raw levels (256 is full scale), as firmware computes them.
//! - `map` prints the same for the LEDs of an LED map (a JSON array of `[x, y, z]` or a CSV with
//!   columns `x,y,z`, as `spotlight_bake::LedMap` reads it), in `--unit` (metres by default)
//!   times `--scale`, in the map's order.
//! - Both light the LEDs as a firmware lights a baked map: by the runs of equally spaced points
//!   `spotlight::Run::split` finds in them (the bake's `RUNS`), through `Rig::rows` and
//!   `Rig::pixels_runs` (`RIG.pixels_runs(&RUNS)`), a row of up to `ROW_CHUNK` points at a time.
//! - `--rgb8` prints each channel as the byte a smart-leds driver receives (1.0 is 255).
//! - `--aim LIGHT,X,Y,Z` re-aims the rig's light LIGHT (0-based, in scene order) along (X, Y, Z)
//!   in its local frame, in the point format, with `Light::aim` as a firmware does each frame
//!   (the micro:bit example's sweep is checked this way); repeatable, applied in order.
//!
//! Warnings go to stderr, one a line. An error prints `FILE:line:column: message` where it has
//! a position, and exits 1.

mod args;
mod leds;
mod lights;

use args::{Command, Leds};
use spotlight_bake::Files;
use spotlight_scene::{Options, Scene, Workspace};
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

/// The most lights a scene may place: the bake's limit.
const LIGHTS: usize = spotlight_bake::MAX_LIGHTS;

/// The most warnings shown (the rest are counted).
const WARNINGS: usize = 64;

/// The most DEF names in scope at once (a power of two), and nodes of the light graph.
const NAMES: usize = 4096;
const NODES: usize = 8192;

/// The worker thread's stack: the scene lives on it, and the workspace and the rig pass through
/// it on their way into a `Box`.
const STACK: usize = 256 << 20;

/// The scene as the command loads it, borrowing its files.
type Loaded<'a> = Scene<'a, LIGHTS, WARNINGS>;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let outcome = std::thread::Builder::new()
        .stack_size(STACK)
        .spawn(move || run(&args))
        .map_err(|e| format!("cannot start the worker thread: {e}"))
        .and_then(|worker| {
            worker
                .join()
                .unwrap_or_else(|_| Err("spotlight panicked".into()))
        });
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let command = Command::parse(args)?;
    let files = command.allow.iter().fold(Files::new(), Files::allow);
    let source = files.read(&command.file)?;
    let options = Options::new().strict(command.strict);
    let mut workspace = Box::new(Workspace::<NAMES, NODES>::new());
    let loaded = Loaded::load_with(source, options, &mut files.resolver(), &mut *workspace);
    // On None the loader warns that the url was not resolved, with its position.
    for note in files.notes() {
        eprintln!("note: {note}");
    }
    let scene = loaded.map_err(|e| e.to_string())?;
    print_warnings(&scene);
    let mut out = BufWriter::new(io::stdout().lock());
    match &command.leds {
        None => lights::print(&mut out, &scene),
        Some(Leds::Strip(strip)) => {
            let rig = aimed(leds::compile(&scene)?, &command.aims)?;
            let points: Vec<_> = strip.points().collect();
            leds::print(&mut out, &rig, &points, command.rgb8)
        }
        Some(Leds::Map(map)) => {
            let points = map.read().map_err(|e| e.to_string())?;
            let rig = aimed(leds::compile(&scene)?, &command.aims)?;
            leds::print(&mut out, &rig, &points, command.rgb8)
        }
    }
    .and_then(|()| out.flush())
    .map_err(|e| format!("writing stdout: {e}"))
}

/// The rig with `--aim`'s lights re-aimed, in order.
fn aimed(
    mut rig: Box<spotlight::Rig<spotlight::fast::Fast, LIGHTS>>,
    aims: &[(usize, [spotlight::I16F16; 3])],
) -> Result<Box<spotlight::Rig<spotlight::fast::Fast, LIGHTS>>, String> {
    for &(i, direction) in aims {
        let count = rig.lights().len();
        let light = rig
            .light_mut(i)
            .ok_or_else(|| format!("--aim: no light {i} (the rig has {count})"))?;
        light
            .aim(direction)
            .map_err(|e| format!("--aim: light {i}: {e}"))?;
    }
    Ok(rig)
}

/// The load's warnings on stderr, one a line, and how many were not kept.
fn print_warnings(scene: &Loaded) {
    let warnings = scene.warnings();
    for warning in warnings.kept() {
        eprintln!("{warning}");
    }
    match warnings.dropped() {
        0 => {}
        1 => eprintln!("1 more warning not shown"),
        n => eprintln!("{n} more warnings not shown"),
    }
}
