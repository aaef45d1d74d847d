//! A scene checker for lighting designers: which SpotLights a VRML97 or X3D file places, and
//! where.
//!
//! ```text
//! cargo run --example scene -- FILE [--strict]
//! cargo run --example scene -- FILE [--strict] --strip X,Y,Z DX,DY,DZ COUNT
//! cargo run --example scene -- FILE [--strict] --map MAP [--unit m|cm|mm|in] [--scale S]
//! cargo run --example scene -- FILE … (--strip … | --map …) --rgb8
//! ```
//!
//! FILE is a `.wrl`, `.x3dv` or `.x3d` file, gzip-compressed or not (`.wrz`, `.x3dz`), in
//! UTF-8 (or UTF-16 with its byte-order mark, or Latin-1, decoded with a note). Inline and
//! EXTERNPROTO urls are read from disk relative to the file that names them: plain paths and
//! `file:` urls, percent-decoded, inside FILE's folder or a folder given with `--allow DIR`
//! (any number of times) only; network urls and files elsewhere are not read (a note on stderr,
//! and the loader's warning). A file larger than 64 MiB, or decompressing to more, is refused. Files are
//! read and resolved by `spotlight_bake::Files`, as a firmware's build script bakes them.
//! `--strict` makes unknown fields of known nodes errors instead of warnings.
//!
//! The first form prints one CSV row per placed SpotLight: its DEF name, its fields as read (the
//! version's defaults filled in), the composed ancestor transform as 12 numbers (row-major 3×4:
//! each row is three linear entries and the translation), the world location and unit world
//! direction, then `file,line,column` of its SpotLight node and `placed_by`, the USEs, PROTO
//! instances and Inlines that placed it (empty when it is written in place). With `--strip`, it
//! prints instead what an LED strip of COUNT pixels at `X,Y,Z + i·(DX,DY,DZ)` shows under the
//! scene's rig in the `fast` tier: `led,red,green,blue` as raw levels (256 is full scale),
//! exactly what firmware computes. With `--map`, it prints the same for the LEDs of an LED map
//! (a JSON array of `[x, y, z]` or a CSV with columns `x,y,z`, read as `spotlight-bake` reads
//! it: see `spotlight_bake::map`), in `--unit` (metres by default) times `--scale`, one row per
//! LED in the map's order; a bad map is an error naming the LED and its line. `--rgb8` prints
//! each channel as the byte a smart-leds driver receives (`Level::to_u8`: 1.0 is 255).
//!
//! Warnings go to stderr, one a line. An error prints one line, `FILE:line:column: message`
//! where it has a position, and exits 1.

use spotlight::format::{POINT_MAX, POINT_MIN};
use spotlight::rig::Rig;
use spotlight::scene::{Options, PlacedLight, Scene, Workspace};
use spotlight::{fast, point_from_f64, try_point_from_f64, Point};
use spotlight_bake::{Files, LedMap, Unit};
use std::borrow::Cow;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

/// The most lights the checker loads: a rig of hundreds of fixtures.
const LIGHTS: usize = 1024;

/// The most warnings it shows (it counts the rest).
const WARNINGS: usize = 64;

/// The most DEF names in scope at once (a power of two), and nodes of the light graph.
const NAMES: usize = 4096;
const NODES: usize = 8192;

/// The worker thread's stack: the scene (0.7 MB) lives on it, and the workspace (2.4 MB) and the
/// rig (0.4 MB) pass through it on their way into a `Box`.
const STACK: usize = 256 << 20;

const USAGE: &str = "usage: scene FILE [--strict] [--allow DIR]… \
    [--strip X,Y,Z DX,DY,DZ COUNT | --map MAP [--unit m|cm|mm|in] [--scale S]] [--rgb8]";

/// The scene as the checker loads it, borrowing its files.
type CheckedScene<'a> = Scene<'a, LIGHTS, WARNINGS>;

/// What the command line asks for.
struct Command {
    file: String,
    strict: bool,
    /// `--allow DIR`: folders besides FILE's whose files urls may name.
    allow: Vec<String>,
    leds: Option<Leds>,
    /// `--rgb8`: each channel as the byte a smart-leds driver receives (`Level::to_u8`, 1.0 →
    /// 255) instead of the raw level.
    rgb8: bool,
}

/// Which LEDs to light: a strip, or a map file.
enum Leds {
    Strip(Strip),
    Map(LedMap),
}

/// An LED strip: `count` pixels at `start + i·step`.
struct Strip {
    start: [f64; 3],
    step: [f64; 3],
    count: usize,
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let outcome = std::thread::Builder::new()
        .stack_size(STACK)
        .spawn(move || run(&args))
        .map_err(|e| format!("cannot start the checker's thread: {e}"))
        .and_then(|worker| {
            worker
                .join()
                .unwrap_or_else(|_| Err("the checker panicked".into()))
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
    let command = parse_args(args)?;
    let files = command.allow.iter().fold(Files::new(), Files::allow);
    let source = files.read(&command.file)?;
    let options = Options::new().strict(command.strict);
    let mut workspace = Box::new(Workspace::<NAMES, NODES>::new());
    let loaded = CheckedScene::load_with(source, options, &mut files.resolver(), &mut *workspace);
    // On None the loader warns that the url was not resolved, with its position.
    for note in files.notes() {
        eprintln!("note: {note}");
    }
    let scene = loaded.map_err(|e| e.to_string())?;
    print_warnings(&scene);
    let mut out = BufWriter::new(io::stdout().lock());
    match &command.leds {
        None => print_lights(&mut out, &scene),
        Some(Leds::Strip(strip)) => {
            let rig = compile_rig(&scene)?;
            let points = (0..strip.count).map(|i| point_from_f64(strip.pixel(i)));
            print_leds(&mut out, &rig, points, command.rgb8)
        }
        Some(Leds::Map(map)) => {
            let points = map.read().map_err(|e| e.to_string())?;
            let rig = compile_rig(&scene)?;
            print_leds(&mut out, &rig, points.into_iter(), command.rgb8)
        }
    }
    .and_then(|()| out.flush())
    .map_err(|e| format!("writing stdout: {e}"))
}

/// The command: FILE first, then `--strict` and `--strip …` in any order.
fn parse_args(args: &[String]) -> Result<Command, String> {
    let Some((file, mut rest)) = args.split_first() else {
        return Err(USAGE.into());
    };
    if file.starts_with("--") {
        return Err(USAGE.into());
    }
    let mut command = Command {
        file: file.clone(),
        strict: false,
        allow: Vec::new(),
        leds: None,
        rgb8: false,
    };
    let (mut unit, mut scale) = (None, None);
    loop {
        rest = match rest {
            [] => break,
            [flag, tail @ ..] if flag == "--strict" => {
                command.strict = true;
                tail
            }
            [flag, folder, tail @ ..] if flag == "--allow" => {
                command.allow.push(folder.clone());
                tail
            }
            [flag, tail @ ..] if flag == "--rgb8" => {
                command.rgb8 = true;
                tail
            }
            [flag, start, step, count, tail @ ..] if flag == "--strip" => {
                if command.leds.is_some() {
                    return Err("--strip or --map is given twice".into());
                }
                command.leds = Some(Leds::Strip(parse_strip(start, step, count)?));
                tail
            }
            [flag, ..] if flag == "--strip" => {
                return Err("--strip takes three arguments: X,Y,Z DX,DY,DZ COUNT".into())
            }
            [flag, map, tail @ ..] if flag == "--map" => {
                if command.leds.is_some() {
                    return Err("--strip or --map is given twice".into());
                }
                command.leds = Some(Leds::Map(LedMap::new(map)));
                tail
            }
            [flag, value, tail @ ..] if flag == "--unit" => {
                unit = Some(value.parse::<Unit>().map_err(|e| format!("--unit: {e}"))?);
                tail
            }
            [flag, value, tail @ ..] if flag == "--scale" => {
                scale = Some(match value.parse::<f64>() {
                    Ok(s) if s.is_finite() && s != 0.0 => s,
                    _ => {
                        return Err(format!(
                            "--scale: {value:?} is not allowed; allowed: a finite number, not 0"
                        ))
                    }
                });
                tail
            }
            [flag] if ["--map", "--unit", "--scale", "--allow"].contains(&flag.as_str()) => {
                return Err(format!("{flag} takes a value; {USAGE}"))
            }
            [other, ..] => return Err(format!("unexpected argument {other:?}; {USAGE}")),
        }
    }
    match &mut command.leds {
        Some(Leds::Map(map)) => {
            *map = map
                .clone()
                .unit(unit.unwrap_or_default())
                .scale(scale.unwrap_or(1.0));
        }
        _ if unit.is_some() || scale.is_some() => {
            return Err("--unit and --scale go with --map".into())
        }
        None if command.rgb8 => return Err("--rgb8 goes with --strip or --map".into()),
        _ => {}
    }
    Ok(command)
}

/// The strip, if every pixel lies in the point format's range.
fn parse_strip(start: &str, step: &str, count: &str) -> Result<Strip, String> {
    let strip = Strip {
        start: vector("X,Y,Z", start)?,
        step: vector("DX,DY,DZ", step)?,
        count: count
            .parse()
            .map_err(|_| format!("--strip: COUNT must be a whole number, not {count:?}"))?,
    };
    // The pixels lie on a segment: if both ends are in range, every pixel is.
    for i in [0, strip.count.saturating_sub(1)] {
        let p = strip.pixel(i);
        if try_point_from_f64(p).is_none() {
            return Err(format!(
                "--strip: LED {i} at {p:?} is outside the point format's range \
                 [{POINT_MIN}, {POINT_MAX}]"
            ));
        }
    }
    Ok(strip)
}

impl Strip {
    /// Where pixel `i` is.
    fn pixel(&self, i: usize) -> [f64; 3] {
        [0, 1, 2].map(|k| self.start[k] + i as f64 * self.step[k])
    }
}

/// Three finite numbers `x,y,z`; `what` names them in errors.
fn vector(what: &str, s: &str) -> Result<[f64; 3], String> {
    let numbers = s
        .split(',')
        .map(|x| match x.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            Ok(_) => Err(format!("--strip: {what}: {x:?} is not a finite number")),
            Err(_) => Err(format!("--strip: {what}: {x:?} is not a number")),
        })
        .collect::<Result<Vec<_>, _>>()?;
    numbers
        .try_into()
        .map_err(|_| format!("--strip: expected three numbers {what}, not {s:?}"))
}

/// The load's warnings on stderr, one a line, and how many were not kept.
fn print_warnings(scene: &CheckedScene) {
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

/// The scene's lights compiled for the `fast` tier, or the first that does not compile, named by
/// where it is written.
fn compile_rig(scene: &CheckedScene) -> Result<Box<Rig<fast::Fast, LIGHTS>>, String> {
    let mut rig = Box::new(Rig::new());
    for placed in scene.lights() {
        let light = fast::Light::compile_placed(&placed.light, &placed.ancestors)
            .map_err(|e| format!("{}: {}: {e}", placed.origin, describe(placed)))?;
        // The scene holds at most LIGHTS lights, as the rig does.
        let _ = rig.push(light);
    }
    Ok(rig)
}

/// `SpotLight Name`, or `SpotLight` for one without a DEF name.
fn describe(placed: &PlacedLight<'_>) -> String {
    match placed.name {
        Some(name) => format!("SpotLight {name}"),
        None => "SpotLight".into(),
    }
}

/// `led,red,green,blue`: what each LED shows, as raw levels or (`rgb8`) as bytes.
fn print_leds(
    out: &mut impl Write,
    rig: &Rig<fast::Fast, LIGHTS>,
    points: impl Iterator<Item = Point>,
    rgb8: bool,
) -> io::Result<()> {
    writeln!(out, "led,red,green,blue")?;
    for (i, point) in points.enumerate() {
        let [r, g, b] = rig
            .color(point)
            .map(|c| if rgb8 { c.to_u8().into() } else { c.raw() });
        writeln!(out, "{i},{r},{g},{b}")?;
    }
    Ok(())
}

/// One CSV row per placed light, under a header.
fn print_lights(out: &mut impl Write, scene: &CheckedScene) -> io::Result<()> {
    let mut header = String::from(
        "name,ambientIntensity,attenuation_0,attenuation_1,attenuation_2,beamWidth,\
         color_r,color_g,color_b,cutOffAngle,direction_x,direction_y,direction_z,intensity,\
         location_x,location_y,location_z,on,radius",
    );
    for r in 0..3 {
        for c in 0..4 {
            header += &format!(",m{r}{c}");
        }
    }
    header += ",world_x,world_y,world_z,world_direction_x,world_direction_y,world_direction_z";
    header += ",file,line,column,placed_by";
    writeln!(out, "{header}")?;
    for placed in scene.lights() {
        let row = fields(placed);
        let quoted: Vec<Cow<str>> = row.iter().map(|f| csv_field(f)).collect();
        writeln!(out, "{}", quoted.join(","))?;
    }
    Ok(())
}

/// A light's CSV fields, unquoted.
fn fields(placed: &PlacedLight<'_>) -> Vec<String> {
    let l = &placed.light;
    let mut row = vec![placed.name.unwrap_or("").to_string()];
    let mut push = |xs: &[f32]| row.extend(xs.iter().map(|x| x.to_string()));
    push(&[l.ambient_intensity]);
    push(&l.attenuation);
    push(&[l.beam_width]);
    push(&l.color);
    push(&[l.cut_off_angle]);
    push(&l.direction);
    push(&[l.intensity]);
    push(&l.location);
    row.push(if l.on { "TRUE" } else { "FALSE" }.into());
    row.push(l.radius.to_string());
    let a = &placed.ancestors;
    for r in 0..3 {
        row.extend(a.linear[r].iter().map(|x| x.to_string()));
        row.push(a.translation[r].to_string());
    }
    let world = placed.world_location();
    let direction = placed.world_direction();
    row.extend(world.iter().chain(&direction).map(|x| format!("{x:.6}")));
    let (line, column) = placed.origin.line_column();
    row.push(placed.origin.file.to_string());
    row.push(line.to_string());
    row.push(column.to_string());
    row.push(placed.chain.to_string());
    row
}

/// A CSV field as RFC 4180 writes it: in quotes, its quotes doubled, if it holds a comma, a
/// quote or a line break.
fn csv_field(field: &str) -> Cow<'_, str> {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\"")).into()
    } else {
        field.into()
    }
}
