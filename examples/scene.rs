//! A scene checker for lighting designers: which SpotLights a VRML97 or X3D file places, and
//! where.
//!
//! ```text
//! cargo run --example scene -- FILE [--strict]
//! cargo run --example scene -- FILE [--strict] --strip X,Y,Z DX,DY,DZ COUNT
//! ```
//!
//! FILE is a `.wrl`, `.x3dv` or `.x3d` file, gzip-compressed or not (`.wrz`, `.x3dz`), in
//! UTF-8 (or UTF-16 with its byte-order mark, or Latin-1, decoded with a note). Inline and
//! EXTERNPROTO urls are read from disk relative to the file that names them: plain paths and
//! `file:` urls, percent-decoded; network urls are not fetched (a note on stderr, and the
//! loader's warning). A file larger than 64 MiB, or decompressing to more, is refused.
//! `--strict` makes unknown fields of known nodes errors instead of warnings.
//!
//! The first form prints one CSV row per placed SpotLight: its DEF name, its fields as read (the
//! version's defaults filled in), the composed ancestor transform as 12 numbers (row-major 3×4:
//! each row is three linear entries and the translation), the world location and unit world
//! direction, then `file,line,column` of its SpotLight node and `placed_by`, the USEs, PROTO
//! instances and Inlines that placed it (empty when it is written in place). With `--strip`, it
//! prints instead what an LED strip of COUNT pixels at `X,Y,Z + i·(DX,DY,DZ)` shows under the
//! scene's rig in the `fast` tier: `led,red,green,blue` as raw levels (256 is full scale),
//! exactly what firmware computes.
//!
//! Warnings go to stderr, one a line. An error prints one line, `FILE:line:column: message`
//! where it has a position, and exits 1.

use flate2::read::MultiGzDecoder;
use spotlight::format::{POINT_MAX, POINT_MIN};
use spotlight::rig::Rig;
use spotlight::scene::{Options, PlacedLight, Resolver, Scene, Source, Workspace};
use spotlight::{fast, point_from_f64, try_point_from_f64};
use std::borrow::Cow;
use std::collections::HashMap;
use std::fs::File;
use std::io::{self, BufWriter, Read, Write};
use std::path::{Component, Path, PathBuf};
use std::process::ExitCode;

/// The most lights the checker loads: a rig of hundreds of fixtures.
const LIGHTS: usize = 1024;

/// The most warnings it shows (it counts the rest).
const WARNINGS: usize = 64;

/// The most DEF names in scope at once (a power of two), and nodes of the light graph.
const NAMES: usize = 4096;
const NODES: usize = 8192;

/// The largest file the checker reads, and the most a gzip-compressed file may decompress to.
const SIZE_LIMIT: u64 = 64 << 20;

/// The worker thread's stack: the scene (0.7 MB) lives on it, and the workspace (2.4 MB) and the
/// rig (0.4 MB) pass through it on their way into a `Box`.
const STACK: usize = 256 << 20;

/// The first two bytes of every gzip stream.
const GZIP_MAGIC: [u8; 2] = [0x1f, 0x8b];

const USAGE: &str = "usage: scene FILE [--strict] [--strip X,Y,Z DX,DY,DZ COUNT]";

/// The scene as the checker loads it: borrowing files read for the rest of the run.
type CheckedScene = Scene<'static, LIGHTS, WARNINGS>;

/// What the command line asks for.
struct Command {
    file: String,
    strict: bool,
    strip: Option<Strip>,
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
    let source = read_source(command.file)?;
    let options = Options::new().strict(command.strict);
    let mut workspace = Box::new(Workspace::<NAMES, NODES>::new());
    let scene = CheckedScene::load_with(source, options, &mut Files::default(), &mut *workspace)
        .map_err(|e| e.to_string())?;
    print_warnings(&scene);
    let mut out = BufWriter::new(io::stdout().lock());
    match command.strip {
        None => print_lights(&mut out, &scene),
        Some(strip) => {
            let rig = compile_rig(&scene)?;
            print_strip(&mut out, &rig, &strip)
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
        strip: None,
    };
    loop {
        rest = match rest {
            [] => return Ok(command),
            [flag, tail @ ..] if flag == "--strict" => {
                command.strict = true;
                tail
            }
            [flag, start, step, count, tail @ ..] if flag == "--strip" => {
                if command.strip.is_some() {
                    return Err("--strip is given twice".into());
                }
                command.strip = Some(parse_strip(start, step, count)?);
                tail
            }
            [flag, ..] if flag == "--strip" => {
                return Err("--strip takes three arguments: X,Y,Z DX,DY,DZ COUNT".into())
            }
            [other, ..] => return Err(format!("unexpected argument {other:?}; {USAGE}")),
        }
    }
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

/// Serves Inline and EXTERNPROTO urls from disk, relative to the file that names them.
///
/// The loader asks again for every Inline of a file; each distinct file (or refused url) is read
/// or refused once, keyed by what [`local_path`] makes of the url, so its note is printed once.
#[derive(Default)]
struct Files {
    seen: HashMap<Result<String, String>, Option<Source<'static>>>,
}

impl Resolver<'static> for Files {
    fn resolve(&mut self, base: &str, url: &str) -> Option<Source<'static>> {
        *self
            .seen
            .entry(local_path(base, url))
            .or_insert_with_key(|path| {
                // On None the loader warns that the url was not resolved, with its position.
                let read = path.clone().and_then(read_source);
                read.map_err(|why| eprintln!("note: {why}")).ok()
            })
    }
}

/// The file `url` names, relative to the directory of the file `base`: a plain path or a `file:`
/// url, percent-decoded, with `.` and `..` segments folded as a browser resolves a relative url
/// (RFC 3986), so that one file has one name.
fn local_path(base: &str, url: &str) -> Result<String, String> {
    let path = match split_scheme(url) {
        None => url,
        Some((scheme, rest)) if scheme.eq_ignore_ascii_case("file") => file_url_path(url, rest)?,
        Some(_) => return Err(format!("{url} is not a local file")),
    };
    let path = percent_decode(path)
        .ok_or_else(|| format!("{url}: not UTF-8 once its %-escapes are decoded"))?;
    let joined = Path::new(base).parent().unwrap_or(Path::new("")).join(path);
    let mut folded = PathBuf::new();
    for part in joined.components() {
        match part {
            Component::CurDir => {}
            Component::ParentDir => match folded.components().next_back() {
                Some(Component::Normal(_)) => {
                    folded.pop();
                }
                // `/..` is `/`.
                Some(Component::RootDir | Component::Prefix(_)) => {}
                _ => folded.push(".."),
            },
            part => folded.push(part),
        }
    }
    // Both parts are UTF-8, so their join is.
    Ok(folded.to_string_lossy().into_owned())
}

/// The url's scheme (`http`, `file`, …) and what follows its colon, if it has one. A single
/// letter before the colon is a Windows drive, not a scheme.
fn split_scheme(url: &str) -> Option<(&str, &str)> {
    let (scheme, rest) = url.split_once(':')?;
    let mut chars = scheme.chars();
    let is_scheme = scheme.len() > 1
        && chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c));
    is_scheme.then_some((scheme, rest))
}

/// The path of a `file:` url, given what follows `file:`: `///p` and `//localhost/p` are `/p`;
/// `/p` is `/p` and `p` is relative. Another host is not this machine.
fn file_url_path<'u>(url: &str, rest: &'u str) -> Result<&'u str, String> {
    let Some(authority) = rest.strip_prefix("//") else {
        return Ok(rest);
    };
    let (host, path) = authority.split_at(authority.find('/').unwrap_or(authority.len()));
    if host.is_empty() || host.eq_ignore_ascii_case("localhost") {
        Ok(path)
    } else {
        Err(format!("{url} names the host {host:?}, not this machine"))
    }
}

/// `s` with its `%XX` escapes decoded (a `%` not followed by two hex digits is kept as written),
/// if the result is UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let hex = |b: u8| char::from(b).to_digit(16).map(|d| d as u8);
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let escaped = match bytes[i..] {
            [b'%', high, low, ..] => hex(high).zip(hex(low)).map(|(h, l)| h << 4 | l),
            _ => None,
        };
        match escaped {
            Some(byte) => {
                out.push(byte);
                i += 3;
            }
            None => {
                out.push(bytes[i]);
                i += 1;
            }
        }
    }
    String::from_utf8(out).ok()
}

/// The file at `path`, decompressed if it is gzip, named by its path.
///
/// Its name and bytes are leaked: the scene borrows them until it is printed, which is the rest
/// of the run (a CLI program; the process's exit frees them).
fn read_source(path: String) -> Result<Source<'static>, String> {
    let file = File::open(&path).map_err(|e| format!("{path}: {e}"))?;
    let limit = SIZE_LIMIT >> 20;
    let mut bytes = read_limited(file)
        .map_err(|e| format!("{path}: {e}"))?
        .ok_or_else(|| format!("{path}: larger than the checker's limit of {limit} MiB"))?;
    if bytes.starts_with(&GZIP_MAGIC) {
        bytes = read_limited(MultiGzDecoder::new(&bytes[..]))
            .map_err(|e| format!("{path}: not valid gzip: {e}"))?
            .ok_or_else(|| {
                format!("{path}: decompresses to more than the checker's limit of {limit} MiB")
            })?;
    }
    let bytes = utf8(&path, bytes);
    Ok(Source {
        name: Box::leak(path.into_boxed_str()),
        bytes: Box::leak(bytes.into_boxed_slice()),
    })
}

/// `bytes` as UTF-8, which the loader reads: as they are if they are UTF-8, else decoded from
/// UTF-16 (after its byte-order mark) or Latin-1 (ISO 8859-1, which older tools write), with a
/// note on stderr.
fn utf8(path: &str, bytes: Vec<u8>) -> Vec<u8> {
    if std::str::from_utf8(&bytes).is_ok() {
        return bytes;
    }
    let units = |be: bool| {
        bytes[2..]
            .chunks_exact(2)
            .map(|c| u16::from_be_bytes(if be { [c[0], c[1]] } else { [c[1], c[0]] }))
            .collect::<Vec<u16>>()
    };
    let utf16 = match bytes.get(..2) {
        Some([0xff, 0xfe]) => String::from_utf16(&units(false)).ok(),
        Some([0xfe, 0xff]) => String::from_utf16(&units(true)).ok(),
        _ => None,
    };
    if let Some(text) = utf16 {
        eprintln!("note: {path} is UTF-16; read as such");
        return text.into_bytes();
    }
    eprintln!("note: {path} is not UTF-8; read as Latin-1 (ISO 8859-1)");
    bytes
        .iter()
        .map(|&b| char::from(b))
        .collect::<String>()
        .into_bytes()
}

/// Everything `reader` holds, or `None` if that is more than [`SIZE_LIMIT`] bytes; it stops
/// reading there, so an endless input (`/dev/zero`, a gzip bomb) costs no more.
fn read_limited(reader: impl Read) -> io::Result<Option<Vec<u8>>> {
    let mut bytes = Vec::new();
    reader.take(SIZE_LIMIT + 1).read_to_end(&mut bytes)?;
    Ok((bytes.len() as u64 <= SIZE_LIMIT).then_some(bytes))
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

/// `led,red,green,blue`: what each pixel of the strip shows, as raw levels.
fn print_strip(
    out: &mut impl Write,
    rig: &Rig<fast::Fast, LIGHTS>,
    strip: &Strip,
) -> io::Result<()> {
    writeln!(out, "led,red,green,blue")?;
    for i in 0..strip.count {
        let [r, g, b] = rig.color(point_from_f64(strip.pixel(i))).map(|c| c.raw());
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
