//! The loader: one walk over the scene graph, placing each SpotLight under its ancestors.
//!
//! Grouping nodes are read in two steps: their own fields first (a Transform's children may come
//! before its translation), then their children from the recorded position, under the composed
//! transform. A DEF'd node that places lights is remembered by its position, and each `USE`
//! walks it again under the USE's ancestors. Everything else is skipped by its brackets.

use super::error::{Expected, FieldType, SceneError, SceneErrorKind};
use super::lex::{Kind, Lexer, Token};
use super::{PlacedLight, Version, MAX_DEPTH};
use crate::{Affine, Field};
use heapless::Vec;

/// A DEF'd node that places lights: its name, where its node starts and ends, and how many
/// lights it places.
struct Definition<'a> {
    name: &'a str,
    start: usize,
    end: usize,
    lights: usize,
}

/// Where the walk is: the composed ancestor transform and what to do with what it finds.
#[derive(Clone, Copy)]
struct Place {
    ancestors: Affine,
    /// Whether lights found here are placed (false inside a Switch's unchosen children).
    emit: bool,
    /// Whether DEFs found here are remembered (false while walking a USE again).
    register: bool,
    depth: usize,
}

/// Which children of a grouping node are placed.
#[derive(Clone, Copy)]
enum Choose {
    All,
    /// Only the child with this index (Switch's whichChoice, LOD's first level); none if negative.
    Only(i32),
}

impl Choose {
    fn includes(self, index: usize) -> bool {
        match self {
            Choose::All => true,
            Choose::Only(i) => i >= 0 && i as usize == index,
        }
    }
}

/// The grouping nodes the loader descends into.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Grouping {
    Transform,
    Group,
    Anchor,
    Billboard,
    Collision,
    Lod,
    Switch,
}

impl Grouping {
    fn from_name(name: &str, version: Version) -> Option<Grouping> {
        Some(match name {
            "Transform" => Grouping::Transform,
            "Group" => Grouping::Group,
            "StaticGroup" if version != Version::Vrml97 => Grouping::Group,
            "Anchor" => Grouping::Anchor,
            "Billboard" => Grouping::Billboard,
            "Collision" => Grouping::Collision,
            "LOD" => Grouping::Lod,
            "Switch" => Grouping::Switch,
            _ => return None,
        })
    }

    fn name(self) -> &'static str {
        match self {
            Grouping::Transform => "Transform",
            Grouping::Group => "Group",
            Grouping::Anchor => "Anchor",
            Grouping::Billboard => "Billboard",
            Grouping::Collision => "Collision",
            Grouping::Lod => "LOD",
            Grouping::Switch => "Switch",
        }
    }

    /// Whether `field` holds this node's children (X3D names them all `children`).
    fn is_children(self, field: &str) -> bool {
        field == "children"
            || (self == Grouping::Switch && field == "choice")
            || (self == Grouping::Lod && field == "level")
    }
}

/// A Transform's fields (ISO/IEC 14772-1 §6.52), with their defaults.
struct TransformFields {
    center: [f32; 3],
    rotation: ([f32; 3], f32),
    scale: [f32; 3],
    scale_orientation: ([f32; 3], f32),
    translation: [f32; 3],
}

impl TransformFields {
    const DEFAULT: TransformFields = TransformFields {
        center: [0.0; 3],
        rotation: ([0.0, 0.0, 1.0], 0.0),
        scale: [1.0; 3],
        scale_orientation: ([0.0, 0.0, 1.0], 0.0),
        translation: [0.0; 3],
    };

    /// T × C × R × SR × S × −SR × −C, the VRML97 order.
    fn compose(&self) -> Affine {
        let neg = |v: [f32; 3]| v.map(|x| -x);
        let (sr_axis, sr_angle) = self.scale_orientation;
        Affine::translation(self.translation)
            .then_apply(&Affine::translation(self.center))
            .then_apply(&Affine::rotation(self.rotation.0, self.rotation.1))
            .then_apply(&Affine::rotation(sr_axis, sr_angle))
            .then_apply(&Affine::scale(self.scale))
            .then_apply(&Affine::rotation(sr_axis, -sr_angle))
            .then_apply(&Affine::translation(neg(self.center)))
    }
}

pub(super) struct Loader<'a, const N: usize, const D: usize> {
    text: &'a str,
    version: Version,
    pub(super) lights: Vec<PlacedLight<'a>, N>,
    definitions: Vec<Definition<'a>, D>,
}

impl<'a, const N: usize, const D: usize> Loader<'a, N, D> {
    pub(super) fn new(text: &'a str, version: Version) -> Self {
        Loader {
            text,
            version,
            lights: Vec::new(),
            definitions: Vec::new(),
        }
    }

    /// The whole file: statements up to the end of the input.
    pub(super) fn file(&mut self) -> Result<(), SceneError> {
        // A byte-order mark is not a token; the header line is a comment.
        let start = if self.text.starts_with('\u{feff}') {
            3
        } else {
            0
        };
        let mut lex = Lexer::at(self.text, start);
        let place = Place {
            ancestors: Affine::IDENTITY,
            emit: true,
            register: true,
            depth: 0,
        };
        loop {
            let t = lex.next()?;
            match t.kind {
                Kind::End => return Ok(()),
                Kind::Word if self.skip_statement(&mut lex, &t)? => {}
                Kind::Word if !t.is("NULL") => {
                    self.node_statement(&mut lex, t, place)?;
                }
                _ => return Err(lex.unexpected(Expected::Statement, &t)),
            }
        }
    }

    /// Skips a ROUTE, PROTO or EXTERNPROTO statement (and X3D's header statements) whose first
    /// word is `t`; returns whether `t` began one.
    fn skip_statement(&self, lex: &mut Lexer<'a>, t: &Token<'a>) -> Result<bool, SceneError> {
        let x3d = self.version != Version::Vrml97;
        match t.text {
            "ROUTE" => {
                lex.word(Expected::Name)?;
                keyword(lex, "TO")?;
                lex.word(Expected::Name)?;
            }
            "PROTO" | "EXTERNPROTO" => {
                lex.word(Expected::Name)?;
                let open = lex.expect(Kind::OpenBracket, Expected::OpenBracket)?;
                lex.skip_balanced(open)?;
                if t.is("PROTO") {
                    let open = lex.expect(Kind::OpenBrace, Expected::OpenBrace)?;
                    lex.skip_balanced(open)?;
                } else {
                    let url = lex.next()?;
                    match url.kind {
                        Kind::Str => {}
                        Kind::OpenBracket => lex.skip_balanced(url)?,
                        _ => return Err(lex.unexpected(Expected::String, &url)),
                    }
                }
            }
            "PROFILE" | "COMPONENT" if x3d => {
                lex.word(Expected::Name)?;
            }
            "META" if x3d => {
                lex.expect(Kind::Str, Expected::String)?;
                lex.expect(Kind::Str, Expected::String)?;
            }
            "UNIT" if x3d => {
                lex.word(Expected::Name)?;
                lex.word(Expected::Name)?;
                sf_float(lex)?;
            }
            "IMPORT" | "EXPORT" if x3d => {
                lex.word(Expected::Name)?;
                keyword(lex, "AS")?;
                lex.word(Expected::Name)?;
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// A node statement starting with the word `t`: `NULL`, `DEF name node`, `USE name` or a
    /// node. Returns how many lights it places.
    fn node_statement(
        &mut self,
        lex: &mut Lexer<'a>,
        t: Token<'a>,
        place: Place,
    ) -> Result<usize, SceneError> {
        if t.is("NULL") {
            return Ok(0);
        }
        if t.is("USE") {
            let name = lex.word(Expected::Name)?;
            return self.use_definition(name, place);
        }
        if !t.is("DEF") {
            return self.node(lex, t, None, place);
        }
        let name = lex.word(Expected::Name)?;
        let node = lex.word(Expected::Node)?;
        let lights = self.node(lex, node, Some(name.text), place)?;
        if place.register && lights > 0 {
            let definition = Definition {
                name: name.text,
                start: node.start,
                end: lex.pos(),
                lights,
            };
            if self.definitions.push(definition).is_err() {
                return Err(lex.error(
                    name.start,
                    SceneErrorKind::TooManyDefinitions { capacity: D },
                ));
            }
        }
        Ok(lights)
    }

    /// `USE name`: walks the most recent DEF of `name` before it again, under `place`.
    fn use_definition(&mut self, name: Token<'a>, place: Place) -> Result<usize, SceneError> {
        let found = self
            .definitions
            .iter()
            .rev()
            .find(|d| d.name == name.text && d.end <= name.start)
            .map(|d| (d.start, d.lights));
        let Some((start, lights)) = found else {
            // Not a node that places lights; it must still be defined.
            return if self.is_defined(name) {
                Ok(0)
            } else {
                Err(Lexer::at(self.text, 0)
                    .error(name.start, SceneErrorKind::UndefinedName(name.found())))
            };
        };
        if !place.emit {
            return Ok(lights);
        }
        let mut lex = Lexer::at(self.text, start);
        let node = lex.word(Expected::Node)?;
        let again = Place {
            register: false,
            ..place
        };
        self.node(&mut lex, node, Some(name.text), again)
    }

    /// Whether a `DEF name` node ends before the `USE` of `name` (a node cannot USE itself).
    fn is_defined(&self, name: Token<'a>) -> bool {
        let mut lex = Lexer::at(self.text, 0);
        let mut after_def = false;
        while let Ok(t) = lex.next() {
            if t.kind == Kind::End || t.start >= name.start {
                return false;
            }
            if after_def && t.is(name.text) && ends_before(lex.clone(), name.start) {
                return true;
            }
            after_def = t.is("DEF");
        }
        false
    }

    /// A node whose type word `t` was just read; `name` is its DEF name.
    fn node(
        &mut self,
        lex: &mut Lexer<'a>,
        t: Token<'a>,
        name: Option<&'a str>,
        place: Place,
    ) -> Result<usize, SceneError> {
        if place.depth >= MAX_DEPTH {
            return Err(lex.error(t.start, SceneErrorKind::TooDeep { limit: MAX_DEPTH }));
        }
        let open = lex.expect(Kind::OpenBrace, Expected::OpenBrace)?;
        let inner = Place {
            depth: place.depth + 1,
            ..place
        };
        if t.is("SpotLight") {
            return self.spot_light(lex, t.start, name, inner);
        }
        match Grouping::from_name(t.text, self.version) {
            Some(group) => self.group(lex, group, inner),
            None => {
                lex.skip_balanced(open)?;
                Ok(0)
            }
        }
    }

    /// A SpotLight's body, after its `{`.
    fn spot_light(
        &mut self,
        lex: &mut Lexer<'a>,
        start: usize,
        name: Option<&'a str>,
        place: Place,
    ) -> Result<usize, SceneError> {
        let mut light = self.version.spot_light_defaults();
        // Where each field's value was written, for validation errors.
        let mut written = [None; 10];
        let x3d = self.version != Version::Vrml97;
        loop {
            let t = lex.next()?;
            if t.kind == Kind::CloseBrace {
                break;
            }
            if t.kind != Kind::Word {
                return Err(lex.unexpected(Expected::FieldOrCloseBrace, &t));
            }
            if self.skip_statement(lex, &t)? {
                continue;
            }
            let at = lex.peek()?.start;
            let field = match t.text {
                "ambientIntensity" => {
                    light.ambient_intensity = sf_float(lex)?;
                    Field::AmbientIntensity
                }
                "attenuation" => {
                    light.attenuation = sf_vec3f(lex)?;
                    Field::Attenuation
                }
                "beamWidth" => {
                    light.beam_width = sf_float(lex)?;
                    Field::BeamWidth
                }
                "color" => {
                    light.color = sf_vec3f(lex)?;
                    Field::Color
                }
                "cutOffAngle" => {
                    light.cut_off_angle = sf_float(lex)?;
                    Field::CutOffAngle
                }
                "direction" => {
                    light.direction = sf_vec3f(lex)?;
                    Field::Direction
                }
                "intensity" => {
                    light.intensity = sf_float(lex)?;
                    Field::Intensity
                }
                "location" => {
                    light.location = sf_vec3f(lex)?;
                    Field::Location
                }
                "on" => {
                    light.on = sf_bool(lex)?;
                    Field::On
                }
                "radius" => {
                    light.radius = sf_float(lex)?;
                    Field::Radius
                }
                "global" | "shadows" if x3d => {
                    sf_bool(lex)?;
                    continue;
                }
                "shadowIntensity" if x3d => {
                    sf_float(lex)?;
                    continue;
                }
                "metadata" if x3d => {
                    skip_value(lex)?;
                    continue;
                }
                _ => return Err(unknown_field(lex, "SpotLight", &t)),
            };
            written[field as usize] = Some(at);
        }
        if let Err(e) = light.validate() {
            let at = written[e.field as usize].unwrap_or(lex.pos());
            return Err(lex.error(at, SceneErrorKind::InvalidLight(e)));
        }
        if place.emit {
            let placed = PlacedLight {
                name,
                light,
                ancestors: place.ancestors,
            };
            if self.lights.push(placed).is_err() {
                return Err(lex.error(start, SceneErrorKind::TooManyLights { capacity: N }));
            }
        }
        Ok(1)
    }

    /// A grouping node's body, after its `{`: its fields, then its children.
    fn group(
        &mut self,
        lex: &mut Lexer<'a>,
        group: Grouping,
        place: Place,
    ) -> Result<usize, SceneError> {
        let mut transform = TransformFields::DEFAULT;
        let mut children = None;
        let mut proxy = None;
        let mut choose = match group {
            Grouping::Switch => Choose::Only(-1),
            // The most detailed level; see the module docs.
            Grouping::Lod => Choose::Only(0),
            _ => Choose::All,
        };
        let x3d = self.version != Version::Vrml97;
        loop {
            let t = lex.next()?;
            if t.kind == Kind::CloseBrace {
                break;
            }
            if t.kind != Kind::Word {
                return Err(lex.unexpected(Expected::FieldOrCloseBrace, &t));
            }
            if self.skip_statement(lex, &t)? {
                continue;
            }
            let f = t.text;
            match group {
                _ if group.is_children(f) => {
                    children = Some(lex.pos());
                    skip_nodes(lex)?;
                }
                _ if matches!(f, "bboxCenter" | "bboxSize") => {
                    sf_vec3f(lex)?;
                }
                _ if x3d && matches!(f, "metadata" | "visible" | "bboxDisplay") => {
                    skip_value(lex)?;
                }
                Grouping::Transform => match f {
                    "center" => transform.center = sf_vec3f(lex)?,
                    "rotation" => transform.rotation = sf_rotation(lex)?,
                    "scale" => transform.scale = sf_vec3f(lex)?,
                    "scaleOrientation" => transform.scale_orientation = sf_rotation(lex)?,
                    "translation" => transform.translation = sf_vec3f(lex)?,
                    _ => return Err(unknown_field(lex, group.name(), &t)),
                },
                Grouping::Anchor => match f {
                    "description" | "parameter" | "url" => skip_value(lex)?,
                    "load" | "autoRefresh" | "autoRefreshTimeLimit" if x3d => skip_value(lex)?,
                    _ => return Err(unknown_field(lex, group.name(), &t)),
                },
                Grouping::Billboard if f == "axisOfRotation" => {
                    sf_vec3f(lex)?;
                }
                Grouping::Collision => match f {
                    "collide" => {
                        sf_bool(lex)?;
                    }
                    "enabled" if x3d => {
                        sf_bool(lex)?;
                    }
                    "proxy" => {
                        proxy = Some(lex.pos());
                        skip_nodes(lex)?;
                    }
                    _ => return Err(unknown_field(lex, group.name(), &t)),
                },
                Grouping::Lod => match f {
                    "center" => {
                        sf_vec3f(lex)?;
                    }
                    "range" => skip_value(lex)?,
                    "forceTransitions" if x3d => {
                        sf_bool(lex)?;
                    }
                    _ => return Err(unknown_field(lex, group.name(), &t)),
                },
                Grouping::Switch if f == "whichChoice" => choose = Choose::Only(sf_int32(lex)?),
                _ => return Err(unknown_field(lex, group.name(), &t)),
            }
        }
        let ancestors = match group {
            Grouping::Transform => place.ancestors.then_apply(&transform.compose()),
            _ => place.ancestors,
        };
        let inner = Place { ancestors, ..place };
        if let Some(at) = proxy {
            // A proxy is never rendered; it is walked only for its DEFs and its errors.
            let unplaced = Place {
                emit: false,
                ..inner
            };
            self.children(&mut Lexer::at(self.text, at), Choose::All, unplaced)?;
        }
        match children {
            Some(at) => self.children(&mut Lexer::at(self.text, at), choose, inner),
            None => Ok(0),
        }
    }

    /// An MFNode value: `[ node… ]` or a single node statement. Returns the lights it places.
    fn children(
        &mut self,
        lex: &mut Lexer<'a>,
        choose: Choose,
        place: Place,
    ) -> Result<usize, SceneError> {
        let first = lex.next()?;
        let list = first.kind == Kind::OpenBracket;
        let mut lights = 0usize;
        let mut index = 0;
        loop {
            let t = if list { lex.next()? } else { first };
            match t.kind {
                Kind::CloseBracket if list => return Ok(lights),
                _ if starts_node(&t) => {
                    let chosen = choose.includes(index);
                    let child = Place {
                        emit: place.emit && chosen,
                        ..place
                    };
                    let n = self.node_statement(lex, t, child)?;
                    if chosen {
                        lights = lights.saturating_add(n);
                    }
                }
                _ if list => return Err(lex.unexpected(Expected::NodeOrCloseBracket, &t)),
                _ => return Err(lex.unexpected(Expected::Node, &t)),
            }
            if !list {
                return Ok(lights);
            }
            index += 1;
        }
    }
}

/// Whether the node that `lex` is at (after a DEF name) ends before byte `limit`.
fn ends_before(mut lex: Lexer<'_>, limit: usize) -> bool {
    let node = lex.word(Expected::Node).and_then(|_| lex.next());
    match node {
        Ok(open) if open.kind == Kind::OpenBrace => {
            lex.skip_balanced(open).is_ok() && lex.pos() <= limit
        }
        _ => false,
    }
}

fn keyword(lex: &mut Lexer<'_>, k: &'static str) -> Result<(), SceneError> {
    let t = lex.next()?;
    if t.is(k) {
        Ok(())
    } else {
        Err(lex.unexpected(Expected::Keyword(k), &t))
    }
}

fn unknown_field(lex: &Lexer<'_>, node: &'static str, t: &Token<'_>) -> SceneError {
    lex.error(
        t.start,
        SceneErrorKind::UnknownField {
            node,
            field: t.found(),
        },
    )
}

/// Skips one field value of any type by its structure: a run of numbers, a boolean, a string, a
/// bracketed list, `NULL`, `USE name` or a node.
fn skip_value(lex: &mut Lexer<'_>) -> Result<(), SceneError> {
    let t = lex.next()?;
    match t.kind {
        Kind::OpenBracket => lex.skip_balanced(t),
        Kind::Str => Ok(()),
        Kind::Word if t.is_numeric() => {
            while lex.peek()?.is_numeric() {
                lex.next()?;
            }
            Ok(())
        }
        Kind::Word if t.is("TRUE") || t.is("FALSE") || t.is("NULL") => Ok(()),
        Kind::Word if t.is("USE") => lex.word(Expected::Name).map(drop),
        Kind::Word => {
            if t.is("DEF") {
                lex.word(Expected::Name)?;
                lex.word(Expected::Node)?;
            }
            let open = lex.expect(Kind::OpenBrace, Expected::OpenBrace)?;
            lex.skip_balanced(open)
        }
        _ => Err(lex.unexpected(Expected::Value(FieldType::Any), &t)),
    }
}

/// Whether `t` can start a node statement (a word that is not a number or a boolean).
fn starts_node(t: &Token<'_>) -> bool {
    t.kind == Kind::Word && !t.is_numeric() && !t.is("TRUE") && !t.is("FALSE")
}

/// Skips an SFNode or MFNode value: a bracketed list or one node statement.
fn skip_nodes(lex: &mut Lexer<'_>) -> Result<(), SceneError> {
    let t = lex.peek()?;
    if t.kind == Kind::OpenBracket || starts_node(&t) {
        skip_value(lex)
    } else {
        Err(lex.unexpected(Expected::Node, &t))
    }
}

/// A number in the VRML97 grammar (`[+-]`, digits, one `.`, an exponent), as f32.
fn number(lex: &mut Lexer<'_>, ty: FieldType) -> Result<f32, SceneError> {
    let t = lex.next()?;
    let valid = t.is_numeric()
        && t.text.bytes().any(|b| b.is_ascii_digit())
        && t.text
            .bytes()
            .all(|b| matches!(b, b'0'..=b'9' | b'+' | b'-' | b'.' | b'e' | b'E'));
    match t.text.parse::<f32>() {
        Ok(x) if valid && x.is_finite() => Ok(x),
        Ok(_) if valid => Err(lex.error(t.start, SceneErrorKind::NumberOutOfRange(t.found()))),
        _ => Err(lex.unexpected(Expected::Value(ty), &t)),
    }
}

fn sf_float(lex: &mut Lexer<'_>) -> Result<f32, SceneError> {
    number(lex, FieldType::SFFloat)
}

fn sf_vec3f(lex: &mut Lexer<'_>) -> Result<[f32; 3], SceneError> {
    Ok([
        number(lex, FieldType::SFVec3f)?,
        number(lex, FieldType::SFVec3f)?,
        number(lex, FieldType::SFVec3f)?,
    ])
}

fn sf_rotation(lex: &mut Lexer<'_>) -> Result<([f32; 3], f32), SceneError> {
    let axis = [
        number(lex, FieldType::SFRotation)?,
        number(lex, FieldType::SFRotation)?,
        number(lex, FieldType::SFRotation)?,
    ];
    Ok((axis, number(lex, FieldType::SFRotation)?))
}

fn sf_bool(lex: &mut Lexer<'_>) -> Result<bool, SceneError> {
    let t = lex.next()?;
    match t.text {
        "TRUE" if t.kind == Kind::Word => Ok(true),
        "FALSE" if t.kind == Kind::Word => Ok(false),
        _ => Err(lex.unexpected(Expected::Value(FieldType::SFBool), &t)),
    }
}

/// An SFInt32: decimal, or `0x` hexadecimal taken as the 32 bits of the value.
fn sf_int32(lex: &mut Lexer<'_>) -> Result<i32, SceneError> {
    let t = lex.next()?;
    let (negative, digits) = match t.text.as_bytes().first() {
        Some(b'-') => (true, &t.text[1..]),
        Some(b'+') => (false, &t.text[1..]),
        _ => (false, t.text),
    };
    let hex = digits
        .strip_prefix("0x")
        .or_else(|| digits.strip_prefix("0X"));
    let magnitude = match hex {
        Some(h) if !h.is_empty() && !h.starts_with('+') => u32::from_str_radix(h, 16)
            .ok()
            .map(|bits| i64::from(bits as i32)),
        None if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) => {
            digits.parse::<i64>().ok()
        }
        _ => None,
    };
    let value = magnitude.map(|m| if negative { -m } else { m });
    match value {
        Some(v) if t.kind == Kind::Word => i32::try_from(v)
            .map_err(|_| lex.error(t.start, SceneErrorKind::NumberOutOfRange(t.found()))),
        _ => Err(lex.unexpected(Expected::Value(FieldType::SFInt32), &t)),
    }
}
