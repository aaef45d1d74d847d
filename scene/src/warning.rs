//! What the loader skipped or could not follow, kept for the caller to read.

use crate::error::SceneError;
use crate::source::Origin;
use heapless::Vec;
use spotlight::__message as message;
use spotlight::{Field, InvalidField};

/// Something a browser would accept or work around, which the loader skipped.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Warning<'a> {
    /// Where it is.
    pub at: Origin<'a>,
    /// What it is.
    pub kind: WarningKind<'a>,
}

/// What a warning is about.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum WarningKind<'a> {
    /// A field the node type does not have (e.g. a shadow-map extension of a SpotLight); its
    /// value was skipped. An error under [`Options::strict`](super::Options::strict).
    UnknownField {
        /// The node type, e.g. `"SpotLight"`, or a PROTO's name.
        node: &'a str,
        /// The field as written.
        field: &'a str,
    },
    /// An Inline or EXTERNPROTO whose urls the resolver did not resolve: what it holds is not
    /// placed.
    Unresolved {
        /// The first url of its list.
        url: &'a str,
    },
    /// An Inline or EXTERNPROTO url that resolved to a file the loader cannot read (another
    /// format such as glTF, VRML 1.0, malformed text): skipped as browsers do, and the next url
    /// tried. An error under [`Options::strict`](super::Options::strict).
    Unreadable {
        /// The url.
        url: &'a str,
        /// Why the file cannot be read, where.
        error: SceneError,
    },
    /// An EXTERNPROTO's file resolved but declares no PROTO of the name it asks for.
    MissingProto {
        /// The url, with its `#Name`.
        url: &'a str,
    },
    /// An Inline or EXTERNPROTO url naming a file that is already being read (it includes
    /// itself, directly or through others): not read again.
    Cycle {
        /// The url.
        url: &'a str,
    },
    /// A SpotLight value above its range that browsers clamp (beamWidth or cutOffAngle above
    /// π/2, an intensity or colour component above 1): read as the range's end. An error under
    /// [`Options::strict`](super::Options::strict).
    Clamped {
        /// The field.
        field: Field,
        /// The value as written.
        value: f32,
        /// The value read.
        to: f32,
    },
    /// An EXTERNPROTO or ExternProtoDeclare url naming a file in the other encoding (a classic
    /// file from an XML one, or the reverse): PROTOs are not shared across encodings, so its
    /// instances are not placed.
    OtherEncoding {
        /// The url, with its `#Name`.
        url: &'a str,
    },
    /// A SpotLight with a value out of range that is not clamped (a negative radius, a zero
    /// direction, …): not placed. An error under [`Options::strict`](super::Options::strict).
    InvalidLight(InvalidField),
    /// A SpotLight inside a node the loader does not descend into (its type is given): not placed
    /// there, though a USE of its DEF elsewhere places it.
    LightNotPlaced {
        /// The enclosing node's type.
        inside: &'a str,
    },
    /// A child holding SpotLights that a Switch does not choose, or an LOD level other than the
    /// first: its lights are not placed there (a USE of a DEF inside it elsewhere places them).
    /// The warning is at its first light.
    LeftOut {
        /// The first light's name, if it has one.
        name: Option<&'a str>,
        /// How many lights the child would place (saturating).
        lights: u32,
        /// Which node left it out, and which child it is.
        by: LeftOutBy,
    },
}

/// Why a child of a Switch or an LOD is left out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum LeftOutBy {
    /// The Switch places only the child its whichChoice names (none for −1 or one beyond its
    /// children).
    Switch {
        /// The child's index among the Switch's children.
        child: usize,
        /// The Switch's whichChoice.
        which: i32,
    },
    /// The LOD places its first, most detailed level: a scene file fixes no viewer distance.
    Lod {
        /// The level's index.
        level: usize,
    },
}

/// `SpotLight `NAME``, or `3 SpotLights (the first `NAME`)`, as a warning names what it is about.
struct Lights<'a> {
    name: Option<&'a str>,
    count: u32,
}

message!(Lights<'_>, |lights, f| {
    match lights.count {
        1 => out!(f, "SpotLight"),
        n => out!(f, "{} SpotLights (the first", n),
    }
    match lights.name {
        Some(name) => out!(f, " `{}`", name),
        None if lights.count == 1 => out!(f, " (no DEF name)"),
        None => out!(f, " with no DEF name"),
    }
    if lights.count != 1 {
        out!(f, ")");
    }
});

message!(WarningKind<'_>, |kind, f| {
    match kind {
        WarningKind::UnknownField { node, field } => {
            out!(f, "{} has no field `{}`; skipped", node, field)
        }
        WarningKind::Unresolved { url } => {
            out!(f, "`{}` was not resolved; what it holds is not placed", url)
        }
        WarningKind::Unreadable { url, error } => out!(
            f,
            "`{}` is not read ({}); what it holds is not placed",
            url,
            error
        ),
        WarningKind::MissingProto { url } => out!(
            f,
            "`{}` declares no such PROTO; its instances are not placed",
            url
        ),
        WarningKind::Cycle { url } => out!(
            f,
            "`{}` is already being read (it includes itself); not read again",
            url
        ),
        WarningKind::Clamped { field, value, to } => out!(
            f,
            "SpotLight {} = {} is above {}, the most the tiers model; read as {}",
            field,
            value,
            to,
            to
        ),
        WarningKind::OtherEncoding { url } => out!(
            f,
            "`{}` is in the other encoding (classic or XML), whose PROTOs this one does \
             not instance; its instances are not placed",
            url
        ),
        WarningKind::InvalidLight(e) => out!(f, "SpotLight {}; not placed", e),
        WarningKind::LightNotPlaced { inside } => out!(
            f,
            "a SpotLight inside {}, which places no lights, is not placed here",
            inside
        ),
        WarningKind::LeftOut { name, lights, by } => {
            let what = Lights {
                name: *name,
                count: *lights,
            };
            match by {
                LeftOutBy::Switch { child, which } => {
                    out!(
                        f,
                        "{} in child {} of a Switch whose whichChoice is {}: not placed (a \
                         Switch places only the child whichChoice names, counted from 0; -1 \
                         places none)",
                        what,
                        child,
                        which
                    )
                }
                LeftOutBy::Lod { level } => out!(
                    f,
                    "{} in level {} of an LOD: not placed (an LOD places only its first, most \
                     detailed level, level 0: a scene file fixes no viewer distance)",
                    what,
                    level
                ),
            }
        }
    }
});

message!(Warning<'_>, |warning, f| {
    out!(f, "{}: warning: {}", warning.at, warning.kind);
});

/// The warnings of a load: the first `W`, and a count of those not kept.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Warnings<'a, const W: usize> {
    kept: Vec<Warning<'a>, W>,
    dropped: usize,
    /// How many of those not kept are [`WarningKind::LeftOut`].
    dropped_left_out: usize,
}

/// The warnings kept, and how many were not.
#[cfg(feature = "defmt")]
impl<const W: usize> defmt::Format for Warnings<'_, W> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(
            f,
            "{} (+{=usize}, {=usize} of them LeftOut)",
            self.kept(),
            self.dropped(),
            self.dropped_left_out()
        );
    }
}

impl<'a, const W: usize> Warnings<'a, W> {
    pub(crate) const fn new() -> Self {
        Warnings {
            kept: Vec::new(),
            dropped: 0,
            dropped_left_out: 0,
        }
    }

    pub(crate) fn push(&mut self, warning: Warning<'a>) {
        if self.kept.push(warning).is_err() {
            self.dropped = self.dropped.saturating_add(1);
            if matches!(warning.kind, WarningKind::LeftOut { .. }) {
                self.dropped_left_out = self.dropped_left_out.saturating_add(1);
            }
        }
    }

    /// The warnings kept, in the order they were found.
    pub fn kept(&self) -> &[Warning<'a>] {
        &self.kept
    }

    /// How many more warnings there were than the `W` kept.
    pub fn dropped(&self) -> usize {
        self.dropped
    }

    /// How many of the warnings not kept are [`WarningKind::LeftOut`]: what a Switch or an LOD
    /// chose, not a fault (a Switch in a PROTO body warns for each instance), so that a caller
    /// can tell whether the others hold anything else.
    pub fn dropped_left_out(&self) -> usize {
        self.dropped_left_out
    }

    /// Every warning, kept or not.
    pub fn total(&self) -> usize {
        self.kept.len().saturating_add(self.dropped)
    }
}
