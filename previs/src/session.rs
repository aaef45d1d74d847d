//! A scene and an LED map loaded as the checker (`spotlight map`) loads them, compiled into
//! every tier, lit, re-aimed, and described for the page.

use crate::json::Json;
use spotlight::float::LibmLight;
use spotlight::output::{Gamma, Pixels, GAMMA_2_2, GAMMA_2_8, SRGB};
use spotlight::{fast, precise, Affine, Placed, Point, Rig, Run, SpotLight, I16F16};
use spotlight_bake::{escape, map, Names, Unit};
use spotlight_scene::{Options, Positions, Resolver, Source, VecScene, VecWorkspace};
use std::collections::BTreeMap;
use std::io::Read;

/// The most lights the page lights: the checker's `map` rig's (a scene that places more is
/// refused by name, as `spotlight map` refuses it).
pub const LIGHTS: usize = 1024;
/// The most warnings shown (the checker's).
const WARNINGS: usize = 64;
/// The largest file taken (the bake's limit), compressed or not.
const SIZE_LIMIT: u64 = spotlight_bake::SIZE_LIMIT;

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

/// Files dropped on the page, by name.
#[derive(Default)]
pub struct Files {
    files: BTreeMap<String, Vec<u8>>,
}

impl Files {
    /// Adds (or replaces) a file, gunzipped and decoded to UTF-8 as the bake reads files; a
    /// note if it was decoded.
    pub fn add(&mut self, name: &str, bytes: Vec<u8>) -> Result<Option<String>, String> {
        if bytes.len() as u64 > SIZE_LIMIT {
            return Err(format!(
                "{name}: larger than the limit of {} MiB",
                SIZE_LIMIT >> 20
            ));
        }
        let bytes = if bytes.starts_with(&[0x1f, 0x8b]) {
            let mut out = Vec::new();
            flate2::read::MultiGzDecoder::new(&bytes[..])
                .take(SIZE_LIMIT + 1)
                .read_to_end(&mut out)
                .map_err(|e| format!("{name}: not valid gzip: {e}"))?;
            if out.len() as u64 > SIZE_LIMIT {
                return Err(format!(
                    "{name}: decompresses to more than {} MiB",
                    SIZE_LIMIT >> 20
                ));
            }
            out
        } else {
            bytes
        };
        let (bytes, note) = utf8(name, bytes);
        self.files.insert(name.to_string(), bytes);
        Ok(note)
    }

    pub fn get(&self, name: &str) -> Option<&[u8]> {
        self.files.get(name).map(Vec::as_slice)
    }
}

/// `bytes` as UTF-8: as they are, or decoded from UTF-16 (with its byte-order mark) or Latin-1,
/// with a note, as `spotlight_bake::Files` reads them.
fn utf8(name: &str, bytes: Vec<u8>) -> (Vec<u8>, Option<String>) {
    if std::str::from_utf8(&bytes).is_ok() {
        return (bytes, None);
    }
    let units = |be: bool| -> Vec<u16> {
        bytes[2..]
            .chunks_exact(2)
            .map(|c| u16::from_be_bytes(if be { [c[0], c[1]] } else { [c[1], c[0]] }))
            .collect()
    };
    let utf16 = match bytes.get(..2) {
        Some([0xff, 0xfe]) => String::from_utf16(&units(false)).ok(),
        Some([0xfe, 0xff]) => String::from_utf16(&units(true)).ok(),
        _ => None,
    };
    if let Some(text) = utf16 {
        return (
            text.into_bytes(),
            Some(format!("{name} is UTF-16; read as such")),
        );
    }
    let text: String = bytes.iter().map(|&b| char::from(b)).collect();
    (
        text.into_bytes(),
        Some(format!("{name} is not UTF-8; read as Latin-1 (ISO 8859-1)")),
    )
}

/// Serves Inline and EXTERNPROTO urls from the dropped files: a relative url names a file by
/// its last path segment (the page has no folders); network urls are not fetched.
struct DroppedResolver<'a> {
    files: &'a Files,
}

impl<'a> Resolver<'a> for DroppedResolver<'a> {
    fn resolve(&mut self, _base: &str, url: &str) -> Option<Source<'a>> {
        if url.contains("://") {
            return None;
        }
        let file = url.rsplit('/').next()?;
        let (name, bytes) = self.files.files.get_key_value(file)?;
        Some(Source { name, bytes })
    }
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

    /// Re-aims light `index` at the world point `target`: the direction from its world location
    /// to `target`, taken into its local frame and rounded to the point format (a unit vector),
    /// applied with `Light::aim` to both fixed tiers (as the checker's `--aim` does) and to the
    /// float backend and the reference as that direction.
    pub fn aim_at(&mut self, index: usize, target: [f64; 3]) -> Result<[I16F16; 3], String> {
        let l = self
            .lights
            .get(index)
            .ok_or_else(|| format!("no light {index}"))?;
        let from = (l.light, l.ancestors).world_location();
        let world: [f64; 3] = [0, 1, 2].map(|k| target[k] - from[k]);
        let inverse = l.ancestors.inverse().map_err(|e| e.to_string())?;
        let local: [f64; 3] =
            [0, 1, 2].map(|r| (0..3).map(|c| inverse[r][c] * world[c]).sum::<f64>());
        let norm = local.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(norm > 1e-9 && norm.is_finite()) {
            return Err("the aim point is at the light".into());
        }
        let direction = local.map(|v| I16F16::from_num(v / norm));
        self.aim(index, direction)?;
        Ok(direction)
    }

    /// Re-aims light `index` along `direction` in its local frame (`--aim INDEX,X,Y,Z`).
    pub fn aim(&mut self, index: usize, direction: [I16F16; 3]) -> Result<(), String> {
        let fail = |e: spotlight::CompileError| format!("light {index}: {e}");
        let f32s = direction.map(I16F16::to_num::<f32>);
        // Checked on a copy first, so that no tier is left re-aimed while another refused it.
        let mut fast = *self.fast.lights().get(index).ok_or("no such light")?;
        fast.aim(direction).map_err(fail)?;
        let mut float = self.float[index];
        float.set_direction(f32s).map_err(fail)?;
        if let Some(l) = self.fast.light_mut(index) {
            *l = fast;
        }
        if let Some(l) = self.precise.light_mut(index) {
            l.aim(direction).map_err(fail)?;
        }
        self.float[index] = float;
        self.aims.insert(index, direction);
        self.reference = self.compute_reference();
        Ok(())
    }

    /// The checker's `--aim` arguments that give this rig: `INDEX,X,Y,Z` per re-aimed light.
    pub fn aim_args(&self) -> Vec<String> {
        self.aims
            .iter()
            .map(|(i, d)| format!("{i},{},{},{}", d[0], d[1], d[2]))
            .collect()
    }

    /// Where each light is and points in the world (its direction as last aimed), for drawing.
    pub fn world(&self, index: usize) -> ([f64; 3], [f64; 3]) {
        let l = &self.lights[index];
        let mut light = l.light;
        if let Some(d) = self.aims.get(&index) {
            light.direction = d.map(I16F16::to_num::<f32>);
        }
        let placed = (light, l.ancestors);
        (placed.world_location(), placed.world_direction())
    }

    /// The map as the bake reads it: a JSON array of `[x, y, z]` in metres, each coordinate
    /// the point format's value written exactly, so that `LedMap::new(..)` (unit m) reads
    /// these very points.
    pub fn saved_map(&self) -> String {
        let mut out = String::from("[\n");
        for (i, p) in self.points.iter().enumerate() {
            let [x, y, z] = spotlight::point_to_f64(*p);
            let comma = if i + 1 < self.points.len() { "," } else { "" };
            out.push_str(&format!("  [{x}, {y}, {z}]{comma}\n"));
        }
        out.push_str("]\n");
        out
    }

    /// The firmware's `build.rs` and the lines that use what it bakes, for this scene, map,
    /// unit and tier, with the re-aims as `Light::aim` calls.
    pub fn build_rs(&self, tier: TierChoice) -> String {
        let (tier_name, level) = match tier {
            TierChoice::Precise => ("Precise", "precise"),
            _ => ("Fast", "fast"),
        };
        let unit = match self.unit {
            Unit::Centimetre => ".unit(Unit::Centimetre)",
            Unit::Millimetre => ".unit(Unit::Millimetre)",
            Unit::Inch => ".unit(Unit::Inch)",
            _ => "",
        };
        let scale = if self.scale == 1.0 {
            String::new()
        } else {
            format!(".scale({:?})", self.scale)
        };
        let mut s = format!(
            "// build.rs (spotlight-bake as a build dependency)\n\
             use spotlight_bake::{{Bake, LedMap, Tier, Unit}};\n\n\
             fn main() -> Result<(), spotlight_bake::Error> {{\n    \
             Bake::new({:?})\n        \
             .map(LedMap::new({:?}){unit}{scale})\n        \
             .tier(Tier::{tier_name})\n        \
             .write(\"stage.rs\")\n}}\n\n\
             // src/main.rs\n\
             mod stage {{\n    include!(concat!(env!(\"OUT_DIR\"), \"/stage.rs\"));\n}}\n\n",
            escape(&self.scene_name),
            escape(&self.map_name),
        );
        if tier != TierChoice::Fast && tier != TierChoice::Precise {
            s.push_str(
                "// (the float backend and the reference are not baked: Tier::Fast shown)\n",
            );
        }
        if self.aims.is_empty() {
            s.push_str(&format!(
                "static RIG: spotlight::Rig<stage::Tier, {{ stage::LIGHTS.len() }}> = stage::RIG;\n\
                 let mut out = [[spotlight::{level}::Level::ZERO; 3]; stage::POINTS.len()];\n\
                 RIG.render(&stage::POINTS, &mut out);\n"
            ));
        } else {
            s.push_str("let mut rig = stage::RIG;\n");
            for (i, d) in &self.aims {
                let light = match self.lights.get(*i).and_then(|l| l.ident.as_ref()) {
                    Some(id) => format!("stage::lights::{id}"),
                    None => i.to_string(),
                };
                s.push_str(&format!(
                    "rig.light_mut({light}).map(|l| l.aim([I16F16::from_bits({}), I16F16::from_bits({}), I16F16::from_bits({})]));\n",
                    d[0].to_bits(),
                    d[1].to_bits(),
                    d[2].to_bits()
                ));
            }
            s.push_str(&format!(
                "let mut out = [[spotlight::{level}::Level::ZERO; 3]; stage::POINTS.len()];\n\
                 rig.render(&stage::POINTS, &mut out);\n"
            ));
        }
        s
    }

    /// What the page shows of the scene: its lights (names, where they are and point, their
    /// cones), the warnings, the map's size and bounds.
    pub fn describe(&self) -> String {
        let mut j = Json::object();
        j.field_str("scene", &self.scene_name);
        j.field_str("map", &self.map_name);
        j.field_str("unit", self.unit.symbol());
        j.field_num("leds", self.points.len() as f64);
        j.field_num("runs", self.runs.len() as f64);
        let mut lights = Json::array();
        for (i, l) in self.lights.iter().enumerate() {
            let (location, direction) = self.world(i);
            let mut o = Json::object();
            match &l.name {
                Some(name) => o.field_str("name", name),
                None => o.field_raw("name", "null"),
            }
            o.field_str("origin", &l.origin);
            o.field_nums("location", &location);
            o.field_nums("direction", &direction);
            let (aim, outline) = self.cone(i);
            o.field_nums("aim", &aim);
            o.field_nums("outline", &outline.concat());
            o.field_num("cutOffAngle", f64::from(l.light.cut_off_angle));
            o.field_num("beamWidth", f64::from(l.light.beam_width));
            o.field_nums("color", &l.light.color.map(f64::from));
            o.field_num("radius", f64::from(l.light.radius));
            o.field_raw("on", if l.light.on { "true" } else { "false" });
            lights.push_raw(&o.finish());
        }
        j.field_raw("lights", &lights.finish());
        let mut warnings = Json::array();
        for w in &self.warnings {
            warnings.push_str(w);
        }
        j.field_raw("warnings", &warnings.finish());
        j.field_raw("aims", &{
            let mut a = Json::array();
            for s in self.aim_args() {
                a.push_str(&s);
            }
            a.finish()
        });
        j.finish()
    }

    /// Light `index`'s aim point (where its axis meets the floor z = 0, or 3 units along it)
    /// and its cone's rim there: the local cone of half-angle `cutOffAngle` mapped to the world
    /// by its ancestors, so a non-uniform scale draws the ellipse it lights.
    pub fn cone(&self, index: usize) -> ([f64; 3], Vec<[f64; 3]>) {
        let l = &self.lights[index];
        let (apex, axis) = self.world(index);
        let t = if axis[2] < -1e-6 {
            -apex[2] / axis[2]
        } else {
            3.0
        };
        let t = if t.is_finite() && t > 0.05 {
            t.min(50.0)
        } else {
            3.0
        };
        let aim = [0, 1, 2].map(|k| apex[k] + t * axis[k]);
        let mut d = l.light.direction.map(f64::from);
        if let Some(a) = self.aims.get(&index) {
            d = a.map(I16F16::to_num::<f64>);
        }
        let n = d.iter().map(|v| v * v).sum::<f64>().sqrt();
        let d = d.map(|v| v / n);
        let linear = |v: [f64; 3]| l.ancestors.apply_linear(v);
        let world_len = linear(d).iter().map(|v| v * v).sum::<f64>().sqrt();
        let len = if world_len > 0.0 { t / world_len } else { t };
        // Two unit vectors across the local axis.
        let pick = if d[0].abs() < 0.9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let e1 = cross(d, pick);
        let m = e1.iter().map(|v| v * v).sum::<f64>().sqrt();
        let e1 = e1.map(|v| v / m);
        let e2 = cross(d, e1);
        let tan = f64::from(l.light.cut_off_angle).tan().min(20.0);
        let location = l.light.location.map(f64::from);
        let rim = (0..24)
            .map(|k| {
                let u = k as f64 * core::f64::consts::TAU / 24.0;
                let local: [f64; 3] = [0, 1, 2].map(|c| {
                    location[c] + len * (d[c] + tan * (u.cos() * e1[c] + u.sin() * e2[c]))
                });
                l.ancestors.apply(local)
            })
            .collect();
        (aim, rim)
    }

    /// The LEDs' positions in metres, as f32 triples, for drawing.
    pub fn positions(&self) -> Vec<f32> {
        self.points
            .iter()
            .flat_map(|p| spotlight::point_to_f64(*p).map(|v| v as f32))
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
