//! The SpotLights of a VRML97 or X3D file, placed by their ancestors: `no_std`, no allocator.
//!
//! [`Scene::load`] reads a scene without allocating: it keeps each SpotLight with its DEF name,
//! its composed ancestor transform and where it came from ([`PlacedLight::origin`] and
//! [`PlacedLight::chain`]), up to the scene's capacity, and nothing else.
//! [`Scene::load_with`] adds strict loading ([`Options`]), a [`Resolver`] for Inline and
//! EXTERNPROTO urls, and a caller-sized [`Workspace`].
//!
//! On a host, feature `alloc` adds `VecScene` and `VecWorkspace`: the same reader, in storage that
//! grows, so a scene of any size that fits memory loads (the bake and the checker load 10⁵
//! lights in about a second). Nesting is bounded by [`Options::depth`] alone, whatever the
//! storage; [`Options::HOST`] allows 1 024 levels.
//!
//! # How a file is read
//!
//! The loader walks each file once and builds a graph of the nodes that hold lights: each
//! SpotLight, and each grouping node, PROTO instance and Inline with a light below it. A `USE`
//! links to a node already built, so any number of USEs costs one link each, and a node that holds
//! no light is never stored. The lights are then placed by one walk of the graph, composing
//! transforms on the way down, in the order a browser meets them.
//!
//! # What is read
//!
//! - **Headers:** `#VRML V2.0 utf8` (VRML97), `#X3D V3.x utf8` and `#X3D V4.x utf8`, which
//!   decide the SpotLight defaults by each version's own text
//!   ([`Version::spot_light_defaults`]): VRML97 and X3D 3.0–3.2 a hard cone (beamWidth π/2,
//!   cutOffAngle π/4), X3D 3.3 beamWidth π/4 and cutOffAngle π/2, X3D 4 beamWidth 3π/16 and
//!   cutOffAngle π/2. An inlined file's own header decides its lights' defaults.
//! - **SpotLight** with all its fields; **Transform** (translation, rotation, scale,
//!   scaleOrientation and center, composed in the VRML97 order T·C·R·SR·S·−SR·−C); **Group**,
//!   **Anchor**, **Collision**, **Switch** (only the chosen child), **Billboard**, **LOD** (its
//!   first level; each child holding lights that a Switch or an LOD leaves out is a
//!   [`WarningKind::LeftOut`] naming its first light and why) and,
//!   in X3D, **StaticGroup**, the layers (**LayerSet**, **Layer**, **LayoutLayer**,
//!   **LayoutGroup**, **Viewport**: each layer's lights placed as if it were the only one),
//!   **PickableGroup**, **ScreenGroup** (read as a Group), the CAD nodes (**CADAssembly**,
//!   **CADLayer**, **CADFace**, and **CADPart** with a Transform's fields) and the H-Anim and DIS
//!   nodes that place children under a Transform's fields (**HAnimHumanoid**'s skeleton,
//!   **HAnimJoint**, **HAnimSegment**, **HAnimSite**, **EspduTransform**; their other fields are
//!   skipped quietly).
//! - **DEF and USE:** every DEF is recorded where it stands, inside nodes that place nothing
//!   (a Shape's Appearance, a Script's field, an unchosen Switch child) too; a USE refers to the
//!   most recent DEF of its name before it and places that node again under the USE's ancestors.
//! - **Names:** a light's name ([`PlacedLight::name`]) is the DEF of the PROTO instance
//!   whose body's first node it is (for nested instances the outermost instance's DEF), else
//!   its own DEF; each instance step of [`PlacedLight::chain`] carries the instance's DEF
//!   ([`Step::def`]).
//! - **PROTO** (VRML97 §4.8): an instance is its body's first node; `IS` takes the instance's
//!   value or the interface's default (for SpotLight and Transform fields and for children);
//!   PROTOs nest, a body sees the PROTOs declared before its own, and DEF names in a body are
//!   local to each instance. The other nodes of a body are read for their DEFs, not placed.
//! - **EXTERNPROTO and Inline**, through the [`Resolver`]: a url list is tried in order; an
//!   EXTERNPROTO url names its PROTO with `#Name` (or means the file's first PROTO); an Inline's
//!   file is read once, however often it is placed, with DEF names of its own. X3D's `load FALSE`
//!   is honoured.
//! - **X3D statements:** PROFILE, COMPONENT (`Name:1` or `Name : 1`), META, IMPORT and EXPORT
//!   with or without `AS`, and UNIT (and XML's `<unit>`): lengths and angles written in a
//!   file with UNITs are converted to metres and radians as they are read (a light's location,
//!   radius, beamWidth, cutOffAngle and attenuation; a Transform's translation, center and
//!   rotation angles); X3D's fields `global`, `shadows`, `shadowIntensity`, `metadata`, `visible` and
//!   `bboxDisplay`. Every light lights every point (the VRML97 rule), whatever `global` says.
//! - **Syntax:** comments, commas, strings with `\"` and `\\` escapes, every VRML number form
//!   (`1`, `-.5`, `1.`, `2e-3`, `0x1F` for integers), a UTF-8 byte-order mark.
//!
//! # What is skipped, with a [`Warning`]
//!
//! - **Unknown fields of known nodes** (a SpotLight's shadow-map extensions `defaultShadowMap`,
//!   `projectionNear`, …, or `shadows` in a VRML97 file): the value is skipped. Under
//!   [`Options::strict`] they are errors.
//! - **Urls that do not resolve**, EXTERNPROTO files without the PROTO they name, and Inlines
//!   that include themselves: what they hold is not placed.
//! - **Files that resolve but cannot be read** (glTF, VRML 1.0, a malformed file: the inner
//!   error is in [`WarningKind::Unreadable`]): skipped as browsers skip them, and the url list's
//!   next entry is tried. Under [`Options::strict`] they are errors.
//! - **SpotLight values above a range that browsers clamp** (beamWidth or cutOffAngle above π/2;
//!   ambientIntensity or a colour component above 1, and in VRML97 and X3D 3 intensity above
//!   1): read as the range's end. Under [`Options::strict`] they are errors. X3D 4's
//!   intensity is in [0, ∞) and read as written (the tiers saturate a light brighter than 1 at
//!   full output). An angle written as π/2 rounded (up to 1e-4 above it, as in `1.5708`) is
//!   π/2, without a warning.
//! - **A SpotLight with any other value out of range** (a negative radius or attenuation, a
//!   zero angle or direction): not placed, as a browser renders the rest of the scene. Under
//!   [`Options::strict`] it is an error at the value.
//! - **A SpotLight inside a node that places nothing** (a Script's field, a geometry node): not
//!   placed there, though a USE of its DEF elsewhere places it.
//!
//! # Documented choices
//!
//! A Billboard's rotation depends on the viewer, which a scene file does not fix, so Billboard
//! is read as a Group; an LOD places its first (most detailed) level; a Collision's proxy is
//! never rendered and places nothing; ROUTEs and Scripts do not run, so lights are placed as the
//! file is written.
//!
//! # The XML encoding (`.x3d`)
//!
//! A text whose first character (after a byte-order mark and whitespace) is `<` is an X3D XML
//! document (ISO/IEC 19776-1), read on the same rules as the classic encoding; an XML file may
//! inline a classic one and the reverse.
//!
//! - **Read:** the `X3D` root's `version` (3.x or 4.x, deciding the defaults as a header does);
//!   the `Scene`'s elements as nodes and their attributes as fields, each value in the classic
//!   syntax (`translation="1 2 3"`, `on="true"`, XML's `true`/`false` or `TRUE`/`FALSE`; an
//!   MFString as quoted strings, `url='"a.x3d" "b.wrl"'` or with `&quot;`, whose entities are
//!   replaced before the [`Resolver`] sees the url); `DEF` and `USE` (a USE element's other
//!   attributes and content are not read); `containerField`, which decides the field a child
//!   element fills: absent, the type's default (`children` for child nodes such as SpotLight,
//!   Transform, Shape, Inline and ProtoInstance; `metadata` for Metadata nodes; `appearance`,
//!   `geometry`, … for the nodes a Shape holds), so a Switch's and an LOD's children are its
//!   child nodes, and `containerField="proxy"` in a Collision is read, not placed.
//!   `ProtoDeclare` (its `ProtoInterface` `field`s, with a `value` or, for node fields, child
//!   elements, and its `ProtoBody`), `ProtoInstance` with `fieldValue`s, `IS`/`connect` in a
//!   body (nested instances pass it on), `ExternProtoDeclare` and `Inline` through the
//!   [`Resolver`].
//! - **Skipped:** the `head`, `ROUTE`, `IMPORT` and `EXPORT`; comments, CDATA, processing
//!   instructions, the DOCTYPE and text; XML's own attributes (`containerField`, `DEF`, `USE`,
//!   `class`, `id`, `style`, `xmlns` and prefixed ones such as `xsd:…`). With a [`Warning`]: an
//!   unknown attribute, or a child filling a field its parent does not have, as an unknown
//!   field; an `ExternProtoDeclare` naming a classic file, or an EXTERNPROTO naming an XML one
//!   ([`WarningKind::OtherEncoding`]: PROTOs are not shared across encodings).
//! - **Refused:** a document that is not well-formed XML ([`SceneErrorKind::Xml`], where it
//!   breaks: a bad attribute, a close tag that closes another element, the input ending inside
//!   an element), a root that is not `X3D` or a missing or unsupported `version`
//!   ([`SceneErrorKind::Header`], at the root or the value), a `ProtoDeclare`, `ProtoInstance`,
//!   `fieldValue` or `connect` without the attribute it needs, a value that does not fill its
//!   attribute exactly (`location="1 2 3 4"`), and elements nested deeper than the loader follows.
//!   Entities declared in a DOCTYPE are not expanded; in a field value only the quotes of
//!   strings may be written as entities.
//!
//! # What is refused, with file, line and column
//!
//! A missing header, a VRML 1.0 file ([`SceneErrorKind::Vrml1`]), gzip-compressed bytes
//! ([`SceneErrorKind::Gzip`]: decompress them first), bytes that are not UTF-8, unbalanced
//! brackets, truncated input, malformed numbers, values of the wrong type, a field name one edit
//! away from a field of its node (`cutoffAngle`: "did you mean `cutOffAngle`?", in both modes),
//! `USE` of an undefined name, `USE` of a name inside its own DEF's node
//! ([`SceneErrorKind::UseCycle`]), `IS` outside a PROTO body, a UNIT factor that is not above 0, a
//! Transform whose composition overflows `f32` ([`SceneErrorKind::TransformOverflow`]), and
//! capacities exceeded: lights
//! ([`SceneErrorKind::TooManyLights`]), DEF names and graph nodes ([`Workspace`]), PROTOs in
//! scope ([`MAX_PROTOS`]), PROTO instances ([`Options::instances`]), included files
//! ([`MAX_FILES`]) and nesting ([`Options::depth`], [`MAX_NESTING`]). These hold in the main file;
//! in an included file (an Inline's, an EXTERNPROTO's) all but the capacities make it
//! [unreadable](WarningKind::Unreadable), as browsers skip a broken Inline.

// A `SceneError` carries its file name and the excerpts it names (no allocation); it is returned
// once per load, never per point.
#![allow(clippy::result_large_err)]
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;

/// The README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

mod classic;
mod encoding;
mod error;
mod file;
mod graph;
mod lex;
mod limits;
mod loader;
mod nodes;
mod options;
mod placed;
#[cfg(feature = "alloc")]
mod positions;
mod scene;
mod source;
mod store;
mod units;
mod url;
mod values;
mod version;
mod warning;
mod workspace;
#[cfg(feature = "xml")]
mod xml;

pub use error::{SceneError, SceneErrorKind};
pub use limits::{MAX_DEPTH, MAX_FILES, MAX_INSTANCES, MAX_NESTING, MAX_PROTOS};
pub use options::Options;
pub use placed::PlacedLight;
#[cfg(feature = "alloc")]
pub use positions::Positions;
pub use scene::Scene;
#[cfg(feature = "alloc")]
pub use scene::VecScene;
pub use source::{Chain, NoResolver, Origin, Resolver, Source, Step, StepKind};
pub use version::Version;
pub use warning::{LeftOutBy, Warning, WarningKind, Warnings};
#[cfg(feature = "alloc")]
pub use workspace::VecWorkspace;
pub use workspace::{DefaultWorkspace, Workspace};
