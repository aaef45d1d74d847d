//! A scene and an LED map loaded as the checker (`spotlight map`) loads them, compiled into
//! every tier, lit, re-aimed, and described for the page.
//!
//! Here the session itself: loaded, compiled and lit. Its other parts each have a file: the
//! dropped files (`files`), re-aiming (`aim`), where things are for drawing (`geometry`), what
//! the page shows (`describe`) and what it hands to the firmware (`export`).

mod aim;
mod describe;
mod export;
mod files;
mod geometry;

pub use files::Files;

use files::DroppedResolver;
use spotlight::float::LibmLight;
use spotlight::output::{Gamma, Pixels, GAMMA_2_2, GAMMA_2_8, SRGB};
use spotlight::{fast, precise, Affine, Placed, Point, Rig, Run, SpotLight, I16F16};
use spotlight_bake::{escape, map, Names, Unit};
use spotlight_scene::{Options, Positions, Source, VecScene, VecWorkspace};
use std::collections::BTreeMap;

/// The most lights the page lights: the checker's `map` rig's (a scene that places more is
/// refused by name, as `spotlight map` refuses it).
pub const LIGHTS: usize = 1024;
/// The most warnings shown (the checker's).
const WARNINGS: usize = 64;

/// The tiers and backends the page lights in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TierChoice {
    Fast,
    Precise,
    /// The `libm` float backend (f32).
    Libm,
    /// The f64 reference.
    Reference,
}

impl TierChoice {
    pub fn from_code(code: u8) -> Option<Self> {
        [Self::Fast, Self::Precise, Self::Libm, Self::Reference]
            .get(usize::from(code))
            .copied()
    }

    /// A level's step q: what the error view counts in.
    pub fn q(self) -> f64 {
        match self {
            TierChoice::Fast => 1.0 / 256.0,
            _ => 1.0 / 65536.0,
        }
    }
}

/// The output curves the page offers.
pub fn gamma(code: u8) -> Option<&'static Gamma> {
    match code {
        1 => Some(&SRGB),
        2 => Some(&GAMMA_2_2),
        3 => Some(&GAMMA_2_8),
        _ => None,
    }
}

/// One light as the scene places it, owned.
#[derive(Clone, Debug)]
pub struct LightInfo {
    pub name: Option<String>,
    pub light: SpotLight,
    pub ancestors: Affine,
    /// `file:line:column` of its node.
    pub origin: String,
    /// Its `stage::lights::IDENT` constant, if the bake names it so (the first light of a name).
    pub ident: Option<String>,
}

/// A loaded scene and map, compiled into every tier.
pub struct Session {
    pub scene_name: String,
    pub map_name: String,
    pub unit: Unit,
    pub scale: f64,
    pub lights: Vec<LightInfo>,
    pub warnings: Vec<String>,
    pub points: Vec<Point>,
    runs: Vec<Run>,
    fast: Box<Rig<fast::Fast, LIGHTS>>,
    precise: Box<Rig<precise::Precise, LIGHTS>>,
    float: Vec<LibmLight>,
    /// The last direction each re-aimed light was given, in its local frame, by light.
    aims: BTreeMap<usize, [I16F16; 3]>,
    /// The f64 reference at every LED, for the error view: computed when the rig changes.
    reference: Vec<[f64; 3]>,
}

/// `m`, `cm`, `mm` or `in`.
pub fn parse_unit(s: &str) -> Result<Unit, String> {
    s.parse::<Unit>().map_err(|e| format!("--unit: {e}"))
}

impl Session {
    /// Loads `scene_name` and `map_name` from `files` as `spotlight map SCENE MAP --unit UNIT
    /// --scale SCALE` does; an error is the message the checker prints (`file:line:column: …`).
    pub fn load(
        files: &Files,
        scene_name: &str,
        map_name: &str,
        unit: Unit,
        scale: f64,
    ) -> Result<Session, String> {
        let bytes = files
            .get(scene_name)
            .ok_or_else(|| format!("{scene_name}: no such file"))?;
        let (lights, warnings) = load_scene(files, scene_name, bytes)?;
        let map_bytes = files
            .get(map_name)
            .ok_or_else(|| format!("{map_name}: no such file"))?;
        let text = std::str::from_utf8(map_bytes).map_err(|_| format!("{map_name}: not UTF-8"))?;
        let points = map::parse(text, unit, scale).map_err(|e| {
            spotlight_bake::MapError {
                file: map_name.to_string(),
                ..e
            }
            .to_string()
        })?;
        Self::compile(scene_name, map_name, unit, scale, lights, warnings, points)
    }

    fn compile(
        scene_name: &str,
        map_name: &str,
        unit: Unit,
        scale: f64,
        lights: Vec<LightInfo>,
        warnings: Vec<String>,
        points: Vec<Point>,
    ) -> Result<Session, String> {
        let mut fast = Box::new(Rig::new());
        let mut precise = Box::new(Rig::new());
        let mut float = Vec::new();
        for l in &lights {
            let describe = match &l.name {
                Some(name) => format!("SpotLight {name}"),
                None => "SpotLight".into(),
            };
            let fail = |e: spotlight::CompileError| format!("{}: {describe}: {e}", l.origin);
            let _ = fast.push(fast::Light::compile_placed(&l.light, &l.ancestors).map_err(fail)?);
            let _ =
                precise.push(precise::Light::compile_placed(&l.light, &l.ancestors).map_err(fail)?);
            float.push(LibmLight::compile_placed(&l.light, &l.ancestors).map_err(fail)?);
        }
        let mut session = Session {
            scene_name: scene_name.into(),
            map_name: map_name.into(),
            unit,
            scale,
            runs: Run::split(&points).collect(),
            lights,
            warnings,
            points,
            fast,
            precise,
            float,
            aims: BTreeMap::new(),
            reference: Vec::new(),
        };
        session.reference = session.compute_reference();
        Ok(session)
    }

    /// Every LED lit in `tier`: its levels in the tier's raw steps (`fast`: 256 is 1.0, else
    /// 65 536; the float and reference levels rounded to 2⁻¹⁶), the bytes the firmware sends
    /// through `curve` (`None`: linear, as `--rgb8` prints them), and |tier − reference| in
    /// steps q of the tier (the largest of the three channels).
    pub fn render(&self, tier: TierChoice, curve: Option<&Gamma>) -> Frame {
        let n = self.points.len();
        let mut frame = Frame {
            raw: Vec::with_capacity(3 * n),
            bytes: Vec::with_capacity(3 * n),
            error: Vec::with_capacity(n),
        };
        let reference = &self.reference;
        let q = tier.q();
        let mut push_error = |levels: [f64; 3], r: &[f64; 3]| {
            let e = (0..3).map(|k| (levels[k] - r[k]).abs()).fold(0.0, f64::max);
            frame.error.push((e / q) as f32);
        };
        match tier {
            TierChoice::Fast => {
                let rows: Vec<_> = self.fast.rows(&self.runs).collect();
                for (c, r) in rows.iter().zip(reference) {
                    frame.raw.extend(c.map(|l| l.raw()));
                    push_error(c.map(|l| f64::from(l.raw()) / 256.0), r);
                }
                frame.bytes = pixels(rows, curve);
            }
            TierChoice::Precise => {
                let rows: Vec<_> = self.precise.rows(&self.runs).collect();
                for (c, r) in rows.iter().zip(reference) {
                    frame.raw.extend(c.map(|l| l.raw()));
                    push_error(c.map(|l| f64::from(l.raw()) / 65536.0), r);
                }
                frame.bytes = pixels(rows, curve);
            }
            TierChoice::Libm | TierChoice::Reference => {
                let mut levels = Vec::with_capacity(n);
                for (i, p) in self.points.iter().enumerate() {
                    let c: [f64; 3] = if tier == TierChoice::Libm {
                        let mut sum = [0f32; 3];
                        for light in &self.float {
                            for (s, c) in sum.iter_mut().zip(light.color(*p)) {
                                *s += c;
                            }
                        }
                        sum.map(|s| f64::from(s.min(1.0)))
                    } else {
                        reference[i]
                    };
                    push_error(c, &reference[i]);
                    let level = c.map(|v| {
                        let raw = (v.clamp(0.0, 1.0) * 65536.0).round() as u32;
                        precise::Level::from_raw(raw.min(65536)).unwrap_or(precise::Level::ZERO)
                    });
                    frame.raw.extend(level.map(|l| l.raw()));
                    levels.push(level);
                }
                frame.bytes = pixels(levels, curve);
            }
        }
        frame
    }

    /// The f64 reference at every LED: each light's reference colour (in its local frame, its
    /// direction as last aimed), summed and saturated at 1 per channel, as a rig sums.
    pub fn reference(&self) -> &[[f64; 3]] {
        &self.reference
    }

    /// [`reference`](Self::reference), computed (when the rig is compiled or re-aimed).
    fn compute_reference(&self) -> Vec<[f64; 3]> {
        let lights: Vec<(SpotLight, Affine)> = self
            .lights
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let mut light = l.light;
                if let Some(d) = self.aims.get(&i) {
                    light.direction = d.map(I16F16::to_num::<f32>);
                }
                (light, l.ancestors)
            })
            .collect();
        self.points
            .iter()
            .map(|p| {
                let p = spotlight::point_to_f64(*p);
                let mut sum = [0.0f64; 3];
                for l in &lights {
                    if let Ok(c) = l.reference_color(p) {
                        for (s, c) in sum.iter_mut().zip(c) {
                            *s += c;
                        }
                    }
                }
                sum.map(|s| s.min(1.0))
            })
            .collect()
    }

    /// How many lights and LEDs the frame lights.
    pub fn size(&self) -> (usize, usize) {
        (self.lights.len(), self.points.len())
    }
}

/// Levels as the bytes a firmware sends: the library's output stage (`Pixels`, with `curve`),
/// rounded to nearest (no dithering: one frame).
fn pixels<T: spotlight::Tier>(
    levels: Vec<[spotlight::Level<T>; 3]>,
    curve: Option<&Gamma>,
) -> Vec<u8> {
    let mut out = Vec::with_capacity(3 * levels.len());
    match curve {
        Some(g) => {
            for p in Pixels::new(levels).gamma(g) {
                out.extend([p.r, p.g, p.b]);
            }
        }
        None => {
            for p in Pixels::new(levels) {
                out.extend([p.r, p.g, p.b]);
            }
        }
    }
    out
}

/// A frame: per LED, three raw levels, three bytes and an error in steps q.
pub struct Frame {
    pub raw: Vec<u32>,
    pub bytes: Vec<u8>,
    pub error: Vec<f32>,
}

/// The scene's lights and warnings, owned, or the checker's error message.
fn load_scene(
    files: &Files,
    name: &str,
    bytes: &[u8],
) -> Result<(Vec<LightInfo>, Vec<String>), String> {
    let (name, _) = files
        .files
        .get_key_value(name)
        .ok_or_else(|| format!("{name}: no such file"))?;
    let source = Source { name, bytes };
    let mut workspace = VecWorkspace::new();
    let mut resolver = DroppedResolver { files };
    let scene =
        VecScene::<WARNINGS>::load_with(source, Options::HOST, &mut resolver, &mut workspace)
            .map_err(|e| escape(&e.to_string()))?;
    let count = scene.lights().len();
    if count > LIGHTS {
        return Err(format!(
            "the scene places {count} lights; the page lights at most {LIGHTS}"
        ));
    }
    let mut warnings: Vec<String> = scene
        .warnings()
        .kept()
        .iter()
        .map(|w| escape(&w.to_string()))
        .collect();
    let names = Names::of(scene.lights());
    for w in names.warnings() {
        warnings.push(format!("warning: {}", escape(w)));
    }
    match scene.warnings().dropped() {
        0 => {}
        1 => warnings.push("1 more warning not shown".into()),
        n => warnings.push(format!("{n} more warnings not shown")),
    }
    // Each file's lines found once, for every light's line and column.
    let positions = Positions::new();
    let lights = scene
        .lights()
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let (line, column) = positions.line_column(&p.origin);
            LightInfo {
                ident: names
                    .constants()
                    .iter()
                    .find(|c| c.index == i)
                    .map(|c| c.ident.clone()),
                name: p.name.map(String::from),
                light: p.light,
                ancestors: p.ancestors,
                origin: escape(&format!("{}:{line}:{column}", p.origin.file)),
            }
        })
        .collect();
    Ok((lights, warnings))
}
