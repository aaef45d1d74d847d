//! The nodes the loader reads, their fields and what each field does, for both encodings.

use crate::error::FieldType;
use crate::units::Units;
use crate::version::Version;
use crate::warning::LeftOutBy;
use spotlight::{Affine, Field};

/// A grouping node type the loader descends into.
#[derive(Debug, PartialEq)]
pub(crate) struct Grouping {
    name: &'static str,
    /// Its fields beyond its children (which [`BOUNDED`] names `children`).
    fields: &'static [FieldDef],
    /// Whether it places its children under a Transform's fields.
    pub transform: bool,
    /// The child placed when the file chooses none (Switch's −1: none; LOD's most detailed
    /// level); `None` if every child is placed.
    pub choice: Option<i32>,
    /// Whether only X3D has it.
    x3d: bool,
    /// Whether its other fields (many, none of them placing anything) are skipped without a
    /// warning.
    quiet: bool,
}

impl Grouping {
    /// Why its child `index` is left out under `choice` (its whichChoice, or an LOD's 0).
    pub(crate) fn left_out_by(&self, index: usize, choice: i32) -> LeftOutBy {
        match self.name {
            "LOD" => LeftOutBy::Lod { level: index },
            _ => LeftOutBy::Switch {
                child: index,
                which: choice,
            },
        }
    }
}

/// A node type the loader reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum NodeType {
    SpotLight,
    Grouping(&'static Grouping),
    Inline,
}

/// A Transform's own fields.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum TransformField {
    Center,
    Rotation,
    Scale,
    ScaleOrientation,
    Translation,
}

/// What a field of a known node does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    /// One of the SpotLight's ten fields.
    Light(Field),
    /// One of the Transform's placement fields (SFVec3f or SFRotation).
    Transform(TransformField),
    /// The grouping node's children (MFNode).
    Children,
    /// Collision's proxy: walked for its DEFs, never placed.
    Proxy,
    /// Switch's whichChoice (SFInt32).
    WhichChoice,
    /// Inline's url (MFString).
    Url,
    /// X3D Inline's `load` (SFBool).
    Load,
    /// A field that does not affect placement: its value is read as its type and dropped.
    Ignored(FieldType),
}

/// A field: its name, what it does, and whether only X3D has it.
#[derive(Debug, PartialEq)]
struct FieldDef {
    name: &'static str,
    role: Role,
    x3d: bool,
}

const fn f(name: &'static str, role: Role) -> FieldDef {
    FieldDef {
        name,
        role,
        x3d: false,
    }
}

const fn x3d(name: &'static str, role: Role) -> FieldDef {
    FieldDef {
        name,
        role,
        x3d: true,
    }
}

const SPOT_LIGHT: &[FieldDef] = &[
    f("ambientIntensity", Role::Light(Field::AmbientIntensity)),
    f("attenuation", Role::Light(Field::Attenuation)),
    f("beamWidth", Role::Light(Field::BeamWidth)),
    f("color", Role::Light(Field::Color)),
    f("cutOffAngle", Role::Light(Field::CutOffAngle)),
    f("direction", Role::Light(Field::Direction)),
    f("intensity", Role::Light(Field::Intensity)),
    f("location", Role::Light(Field::Location)),
    f("on", Role::Light(Field::On)),
    f("radius", Role::Light(Field::Radius)),
    x3d("global", Role::Ignored(FieldType::SFBool)),
    x3d("metadata", Role::Ignored(FieldType::Any)),
    x3d("shadows", Role::Ignored(FieldType::SFBool)),
    x3d("shadowIntensity", Role::Ignored(FieldType::SFFloat)),
];

/// Fields every grouping node has (X3DGroupingNode, X3DBoundedObject).
const BOUNDED: &[FieldDef] = &[
    f("children", Role::Children),
    f("bboxCenter", Role::Ignored(FieldType::SFVec3f)),
    f("bboxSize", Role::Ignored(FieldType::SFVec3f)),
    x3d("metadata", Role::Ignored(FieldType::Any)),
    x3d("visible", Role::Ignored(FieldType::SFBool)),
    x3d("bboxDisplay", Role::Ignored(FieldType::SFBool)),
];

const TRANSFORM: &[FieldDef] = &[
    f("center", Role::Transform(TransformField::Center)),
    f("rotation", Role::Transform(TransformField::Rotation)),
    f("scale", Role::Transform(TransformField::Scale)),
    f(
        "scaleOrientation",
        Role::Transform(TransformField::ScaleOrientation),
    ),
    f("translation", Role::Transform(TransformField::Translation)),
];

const ANCHOR: &[FieldDef] = &[
    f("description", Role::Ignored(FieldType::SFString)),
    f("parameter", Role::Ignored(FieldType::MFString)),
    f("url", Role::Ignored(FieldType::MFString)),
    x3d("load", Role::Ignored(FieldType::SFBool)),
    x3d("autoRefresh", Role::Ignored(FieldType::SFFloat)),
    x3d("autoRefreshTimeLimit", Role::Ignored(FieldType::SFFloat)),
];

const BILLBOARD: &[FieldDef] = &[f("axisOfRotation", Role::Ignored(FieldType::SFVec3f))];

const COLLISION: &[FieldDef] = &[
    f("collide", Role::Ignored(FieldType::SFBool)),
    f("proxy", Role::Proxy),
    x3d("enabled", Role::Ignored(FieldType::SFBool)),
];

const LOD: &[FieldDef] = &[
    // VRML97 names the levels `level`; X3D names them `children`.
    f("level", Role::Children),
    f("center", Role::Ignored(FieldType::SFVec3f)),
    f("range", Role::Ignored(FieldType::Any)),
    x3d("forceTransitions", Role::Ignored(FieldType::SFBool)),
];

const SWITCH: &[FieldDef] = &[
    // VRML97 names the choices `choice`; X3D names them `children`.
    f("choice", Role::Children),
    f("whichChoice", Role::WhichChoice),
];

const INLINE: &[FieldDef] = &[
    f("url", Role::Url),
    f("bboxCenter", Role::Ignored(FieldType::SFVec3f)),
    f("bboxSize", Role::Ignored(FieldType::SFVec3f)),
    x3d("load", Role::Load),
    x3d("metadata", Role::Ignored(FieldType::Any)),
    x3d("visible", Role::Ignored(FieldType::SFBool)),
    x3d("bboxDisplay", Role::Ignored(FieldType::SFBool)),
    // X3D 4's Inline is an X3DUrlObject and a light scope.
    x3d("global", Role::Ignored(FieldType::SFBool)),
    x3d("description", Role::Ignored(FieldType::SFString)),
    x3d("autoRefresh", Role::Ignored(FieldType::SFFloat)),
    x3d("autoRefreshTimeLimit", Role::Ignored(FieldType::SFFloat)),
];

/// X3D's layers (Layering, Layout): each layer is a scene of its own, and its lights are
/// placed as if it were the only one.
const LAYER_SET: &[FieldDef] = &[
    x3d("layers", Role::Children),
    x3d("activeLayer", Role::Ignored(FieldType::SFInt32)),
    x3d("order", Role::Ignored(FieldType::Any)),
];

const LAYER: &[FieldDef] = &[
    x3d("isPickable", Role::Ignored(FieldType::SFBool)),
    x3d("pickable", Role::Ignored(FieldType::SFBool)),
    x3d("objectType", Role::Ignored(FieldType::MFString)),
    x3d("viewport", Role::Ignored(FieldType::Any)),
    x3d("layout", Role::Ignored(FieldType::Any)),
];

const PICKABLE: &[FieldDef] = &[
    x3d("pickable", Role::Ignored(FieldType::SFBool)),
    x3d("objectType", Role::Ignored(FieldType::MFString)),
];

const NAMED: &[FieldDef] = &[
    x3d("name", Role::Ignored(FieldType::SFString)),
    x3d("visible", Role::Ignored(FieldType::Any)),
];

const VIEWPORT: &[FieldDef] = &[x3d("clipBoundary", Role::Ignored(FieldType::Any))];

/// A CADFace holds one shape, in `shape`.
const CAD_FACE: &[FieldDef] = &[
    x3d("shape", Role::Children),
    x3d("name", Role::Ignored(FieldType::SFString)),
];

/// An HAnimHumanoid's joints hang from `skeleton`; its other fields are many and place nothing.
const HUMANOID: &[FieldDef] = &[x3d("skeleton", Role::Children)];

/// The grouping nodes, by name.
const GROUPS: &[Grouping] = &[
    group("Transform", &[], true),
    group("Group", &[], false),
    Grouping {
        x3d: true,
        ..group("StaticGroup", &[], false)
    },
    group("Anchor", ANCHOR, false),
    group("Billboard", BILLBOARD, false),
    group("Collision", COLLISION, false),
    Grouping {
        choice: Some(0),
        ..group("LOD", LOD, false)
    },
    Grouping {
        choice: Some(-1),
        ..group("Switch", SWITCH, false)
    },
    x3d_group("LayerSet", LAYER_SET, false),
    x3d_group("Layer", LAYER, false),
    x3d_group("LayoutLayer", LAYER, false),
    x3d_group("LayoutGroup", LAYER, false),
    x3d_group("Viewport", VIEWPORT, false),
    x3d_group("PickableGroup", PICKABLE, false),
    // A ScreenGroup scales its children to the viewer's pixels; read as a Group.
    x3d_group("ScreenGroup", &[], false),
    x3d_group("CADAssembly", NAMED, false),
    x3d_group("CADLayer", NAMED, false),
    x3d_group("CADPart", NAMED, true),
    x3d_group("CADFace", CAD_FACE, false),
    Grouping {
        quiet: true,
        ..x3d_group("HAnimHumanoid", HUMANOID, true)
    },
    Grouping {
        quiet: true,
        ..x3d_group("HAnimJoint", &[], true)
    },
    Grouping {
        quiet: true,
        ..x3d_group("HAnimSegment", &[], false)
    },
    Grouping {
        quiet: true,
        ..x3d_group("HAnimSite", &[], true)
    },
    Grouping {
        quiet: true,
        ..x3d_group("EspduTransform", &[], true)
    },
];

const fn group(name: &'static str, fields: &'static [FieldDef], transform: bool) -> Grouping {
    Grouping {
        name,
        fields,
        transform,
        choice: None,
        x3d: false,
        quiet: false,
    }
}

const fn x3d_group(name: &'static str, fields: &'static [FieldDef], transform: bool) -> Grouping {
    Grouping {
        x3d: true,
        ..group(name, fields, transform)
    }
}

impl NodeType {
    /// The node type named `name` in a file of `version`, if the loader reads it.
    pub(crate) fn from_name(name: &str, version: Version) -> Option<NodeType> {
        match name {
            "SpotLight" => Some(NodeType::SpotLight),
            "Inline" => Some(NodeType::Inline),
            _ => GROUPS
                .iter()
                .find(|g| g.name == name && (version.is_x3d() || !g.x3d))
                .map(NodeType::Grouping),
        }
    }

    /// The type's name.
    pub(crate) fn name(self) -> &'static str {
        match self {
            NodeType::SpotLight => "SpotLight",
            NodeType::Inline => "Inline",
            NodeType::Grouping(g) => g.name,
        }
    }

    /// The tables of this type's fields.
    fn tables(self) -> [&'static [FieldDef]; 3] {
        match self {
            NodeType::SpotLight => [SPOT_LIGHT, &[], &[]],
            NodeType::Inline => [INLINE, &[], &[]],
            NodeType::Grouping(g) => [BOUNDED, g.fields, if g.transform { TRANSFORM } else { &[] }],
        }
    }

    /// Whether fields this type does not list are skipped without a warning.
    fn is_quiet(self) -> bool {
        matches!(self, NodeType::Grouping(g) if g.quiet)
    }

    fn fields(self, version: Version) -> impl Iterator<Item = &'static FieldDef> {
        self.tables()
            .into_iter()
            .flatten()
            .filter(move |d| version.is_x3d() || !d.x3d)
    }

    /// What the field `name` does in a file of `version`, or `None` if the type has no such
    /// field.
    pub(crate) fn role(self, name: &str, version: Version) -> Option<Role> {
        let listed = self.fields(version).find(|d| d.name == name);
        match listed {
            Some(d) => Some(d.role),
            None if self.is_quiet() => Some(Role::Ignored(FieldType::Any)),
            None => None,
        }
    }

    /// The field of this type that `name` nearly spells (see [`near_miss`]).
    pub(crate) fn suggestion(self, name: &str, version: Version) -> Option<&'static str> {
        self.fields(version)
            .map(|d| d.name)
            .find(|own| near_miss(name, own))
    }
}

/// Whether `written` nearly spells `field`: the same letters in another case, or one edit away
/// (one character inserted, deleted, replaced, or two neighbours swapped) for names of three or
/// more characters.
pub(crate) fn near_miss(written: &str, field: &str) -> bool {
    if written == field {
        return false;
    }
    if written.eq_ignore_ascii_case(field) {
        return true;
    }
    let (a, b) = (written.as_bytes(), field.as_bytes());
    if a.len().min(b.len()) < 3 || a.len().abs_diff(b.len()) > 1 {
        return false;
    }
    let lower = |x: u8| x.to_ascii_lowercase();
    let prefix = a
        .iter()
        .zip(b)
        .take_while(|(x, y)| lower(**x) == lower(**y))
        .count();
    let same = |x: &[u8], y: &[u8]| {
        x.len() == y.len() && x.iter().zip(y).all(|(p, q)| lower(*p) == lower(*q))
    };
    let (ra, rb) = (&a[prefix..], &b[prefix..]);
    match a.len() as isize - b.len() as isize {
        // Replaced, or two neighbours swapped.
        0 => {
            same(&ra[1..], &rb[1..])
                || (ra.len() >= 2
                    && lower(ra[0]) == lower(rb[1])
                    && lower(ra[1]) == lower(rb[0])
                    && same(&ra[2..], &rb[2..]))
        }
        // One inserted in what was written.
        1 => same(&ra[1..], rb),
        // One deleted.
        _ => same(ra, &rb[1..]),
    }
}

/// A Transform's placement fields (ISO/IEC 14772-1 §6.52), with their defaults.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TransformFields {
    pub center: [f32; 3],
    pub rotation: ([f32; 3], f32),
    pub scale: [f32; 3],
    pub scale_orientation: ([f32; 3], f32),
    pub translation: [f32; 3],
}

impl TransformFields {
    pub(crate) const DEFAULT: TransformFields = TransformFields {
        center: [0.0; 3],
        rotation: ([0.0, 0.0, 1.0], 0.0),
        scale: [1.0; 3],
        scale_orientation: ([0.0, 0.0, 1.0], 0.0),
        translation: [0.0; 3],
    };

    /// T × C × R × SR × S × −SR × −C, the VRML97 order, with lengths and angles written in
    /// `units`.
    pub(crate) fn compose(&self, units: Units) -> Affine {
        let length = |v: [f32; 3]| v.map(|x| x * units.length);
        let neg = |v: [f32; 3]| v.map(|x| -x);
        let center = length(self.center);
        let (sr_axis, sr_angle) = self.scale_orientation;
        let sr_angle = sr_angle * units.angle;
        Affine::translation(length(self.translation))
            .then_apply(&Affine::translation(center))
            .then_apply(&Affine::rotation(
                self.rotation.0,
                self.rotation.1 * units.angle,
            ))
            .then_apply(&Affine::rotation(sr_axis, sr_angle))
            .then_apply(&Affine::scale(self.scale))
            .then_apply(&Affine::rotation(sr_axis, -sr_angle))
            .then_apply(&Affine::translation(neg(center)))
    }
}

#[cfg(test)]
mod tests {
    use super::near_miss;

    #[test]
    fn near_misses_are_one_edit_or_another_case() {
        for (written, field) in [
            ("cutoffAngle", "cutOffAngle"),
            ("beamwidth", "beamWidth"),
            ("Location", "location"),
            ("locaton", "location"),
            ("loccation", "location"),
            ("lcoation", "location"),
            ("radiu", "radius"),
            ("ON", "on"),
        ] {
            assert!(near_miss(written, field), "{written} ~ {field}");
        }
        for (written, field) in [
            ("location", "location"),
            ("up", "on"),
            ("shadows", "radius"),
            ("projectionAngle", "cutOffAngle"),
            ("defaultShadowMap", "direction"),
            ("lcoatoin", "location"),
            ("x", "on"),
        ] {
            assert!(!near_miss(written, field), "{written} !~ {field}");
        }
    }
}
