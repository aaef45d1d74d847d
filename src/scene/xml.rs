//! X3D's XML encoding (ISO/IEC 19776-1): the classic encoding's walk, over elements and
//! attributes.
//!
//! Elements are nodes and attributes their fields, read by the same tables
//! ([`NodeType::role`]) and the same value readers (over [`Lexer::xml`], bounded to one
//! attribute value) as the classic encoding; DEF names, grouping, PROTO instances and Inlines
//! build the same light graph. A child element fills the field its `containerField` names, or
//! its type's default ([`default_container`]): `children` for child nodes, which a grouping node
//! places, `proxy` (only when written) for a Collision's proxy, read and not placed.
//!
//! The tokenizer is `xmlparser`'s: allocation-free, its spans byte offsets into the text, and
//! restartable anywhere in it, so a `ProtoDeclare`'s interface and body, a `ProtoInstance`'s
//! `fieldValue`s and an `IS`'s values are read again where they are written, as the classic
//! encoding does. Every position is a byte offset into the file's text.
//!
//! Not supported: a PROTO of the other encoding (an `ExternProtoDeclare` naming a classic file,
//! or an EXTERNPROTO naming an XML one) is skipped with [`WarningKind::OtherEncoding`]; entities
//! declared in a DOCTYPE are not expanded (XML's five and character references are, in urls).

use super::error::{
    Expected, FieldType, Found, SceneError, SceneErrorKind, XmlConstruct, XmlError, XmlProblem,
};
use super::graph::Link;
use super::lex::{Kind, Lexer};
use super::loader::{Ctx, Encoding, File, Frame, Loader, Proto};
use super::nodes::{near_miss, Grouping, NodeType, Role, TransformFields};
use super::source::{Origin, Resolver, Source, Step, StepKind};
use super::values::{check, light_field, sf_bool, sf_int32, strings, transform_field};
use super::warning::WarningKind;
use super::{Version, MAX_DEPTH, MAX_NESTING};
use crate::Affine;
use heapless::Vec;
use xmlparser::{ElementEnd, StrSpan, TextPos, Token, Tokenizer};

/// How deep elements that are skipped (not read as nodes) may nest, as deep as the classic
/// encoding's skipped brackets.
const SKIP_DEPTH: usize = 128;

/// The longest url the loader decodes XML entities in before resolving it (a longer one is
/// resolved as written).
const URL_BUFFER: usize = 256;

/// A byte range of the file's text (an attribute value).
#[derive(Clone, Copy)]
struct Span {
    start: u32,
    end: u32,
}

impl Span {
    fn new(s: StrSpan<'_>) -> Self {
        Span {
            start: s.start() as u32,
            end: s.end() as u32,
        }
    }

    fn text<'a>(&self, text: &'a str) -> &'a str {
        text.get(self.start as usize..self.end as usize)
            .unwrap_or("")
    }

    fn start(&self) -> usize {
        self.start as usize
    }
}

/// An attribute as read.
#[derive(Clone, Copy)]
struct Attr<'a> {
    name: &'a str,
    /// Whether the name has a namespace prefix (`xmlns:xsd`, `xsd:noNamespaceSchemaLocation`).
    prefixed: bool,
    /// Where the attribute starts.
    at: usize,
    value: &'a str,
    span: Span,
}

/// An element's start tag, read.
#[derive(Clone)]
struct Element<'a> {
    name: &'a str,
    /// Where its `<` is.
    at: usize,
    /// After its name, to read its attributes again.
    attrs: Tokenizer<'a>,
    /// Whether content and a close tag follow (`>`, not `/>`).
    open: bool,
    def: Option<Span>,
    use_: Option<Span>,
    container: Option<Span>,
}

/// What follows in an element's content.
enum Item<'a> {
    /// A child element, whose start tag was read.
    Start(Element<'a>),
    /// A close tag.
    Close { name: &'a str, at: usize },
    /// The end of the text.
    End,
}

/// What follows in a start tag.
enum AttrItem<'a> {
    Attr(Attr<'a>),
    /// `>`.
    Open,
    /// `/>`.
    Empty,
}

/// A cursor over one XML file's tokens.
#[derive(Clone)]
struct Cursor<'a> {
    file: File<'a>,
    tok: Tokenizer<'a>,
}

/// A field value: an attribute's (or a `field`'s or `fieldValue`'s `value`), or the child
/// elements of the `field` or `fieldValue` element at this offset (node fields).
#[derive(Clone)]
enum Written<'a> {
    Attr(Lexer<'a>),
    Nodes(usize),
}

/// A field value to read, and the context its nodes are read in.
struct Value<'a> {
    written: Written<'a>,
    ctx: Ctx<'a>,
}

impl<'a> Value<'a> {
    /// A lexer over the value (an empty one for node content, whose value is missing).
    fn lexer(&self) -> Lexer<'a> {
        match &self.written {
            Written::Attr(lex) => lex.clone(),
            Written::Nodes(at) => Lexer::xml(self.ctx.file.name, self.ctx.file.text, *at..*at),
        }
    }

    /// Reads the value with `read`, which must take all of it.
    fn read<T>(
        &self,
        read: impl FnOnce(&mut Lexer<'a>) -> Result<T, SceneError>,
    ) -> Result<T, SceneError> {
        let mut lex = self.lexer();
        let value = read(&mut lex)?;
        let t = lex.next()?;
        if t.kind != Kind::End {
            return Err(lex.unexpected(Expected::EndOfValue, &t));
        }
        Ok(value)
    }

    /// Reads a value of type `ty` and drops it (a value of any type is not read).
    fn check(&self, ty: FieldType) -> Result<(), SceneError> {
        match ty {
            FieldType::Any => Ok(()),
            _ => self.read(|lex| check(lex, ty)),
        }
    }
}

/// Where an instance takes a field's value from: a `fieldValue`, or an `IS` connecting it to a
/// field of the PROTO whose body holds the instance.
enum InstanceField<'a> {
    Value(Written<'a>),
    Connect { field: &'a str, at: usize },
}

fn origin<'a>(file: &File<'a>, at: usize) -> Origin<'a> {
    Origin::new(file.name, file.text, at)
}

fn error(file: &File<'_>, at: usize, kind: SceneErrorKind) -> SceneError {
    SceneError::at_origin(origin(file, at), kind)
}

/// A name as written, with its prefix.
fn qname<'a>(text: &'a str, prefix: StrSpan<'a>, local: StrSpan<'a>) -> &'a str {
    if prefix.is_empty() {
        return local.as_str();
    }
    text.get(prefix.start()..local.end())
        .unwrap_or(local.as_str())
}

/// The byte offset of the tokenizer's 1-based row and column (in characters).
fn offset(text: &str, pos: TextPos) -> usize {
    let mut start = 0;
    for _ in 1..pos.row {
        match text.get(start..).and_then(|rest| rest.find('\n')) {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    let line = text.get(start..).unwrap_or("");
    line.char_indices()
        .nth(pos.col.saturating_sub(1) as usize)
        .map_or(text.len(), |(i, _)| start + i)
}

/// The error for what the tokenizer rejected.
fn malformed(file: &File<'_>, e: xmlparser::Error) -> SceneError {
    use xmlparser::{Error as E, StreamError as S};
    let (construct, cause, pos) = match e {
        E::InvalidDeclaration(c, p) => (XmlConstruct::Declaration, Some(c), p),
        E::InvalidComment(c, p) => (XmlConstruct::Comment, Some(c), p),
        E::InvalidPI(c, p) => (XmlConstruct::ProcessingInstruction, Some(c), p),
        E::InvalidDoctype(c, p) => (XmlConstruct::Doctype, Some(c), p),
        E::InvalidEntity(c, p) => (XmlConstruct::EntityDeclaration, Some(c), p),
        E::InvalidElement(c, p) => (XmlConstruct::Element, Some(c), p),
        E::InvalidAttribute(c, p) => (XmlConstruct::Attribute, Some(c), p),
        E::InvalidCdata(c, p) => (XmlConstruct::Cdata, Some(c), p),
        E::InvalidCharData(c, p) => (XmlConstruct::Text, Some(c), p),
        E::UnknownToken(p) => (XmlConstruct::Markup, None, p),
    };
    // The cause's own position where it has one, else the construct's.
    let (problem, at) = match cause {
        None => (XmlProblem::Unknown, Some(pos)),
        Some(c) => match c {
            S::UnexpectedEndOfStream => (XmlProblem::End, None),
            S::InvalidName => (XmlProblem::Name, Some(pos)),
            S::NonXmlChar(_, p) => (XmlProblem::Character, Some(p)),
            S::InvalidChar(_, b, p) => (XmlProblem::Expected(b), Some(p)),
            S::InvalidCharMultiple(_, bytes, p) => (XmlProblem::ExpectedOneOf(bytes), Some(p)),
            S::InvalidQuote(_, p) => (XmlProblem::Quote, Some(p)),
            S::InvalidSpace(_, p) => (XmlProblem::Space, Some(p)),
            S::InvalidString(t, p) => (XmlProblem::Text(t), Some(p)),
            S::InvalidReference => (XmlProblem::Reference, Some(pos)),
            S::InvalidExternalID => (XmlProblem::ExternalId, Some(pos)),
            S::InvalidCommentData => (XmlProblem::DoubleHyphen, Some(pos)),
            S::InvalidCommentEnd => (XmlProblem::CommentEnd, Some(pos)),
            S::InvalidCharacterData => (XmlProblem::CdataEnd, Some(pos)),
        },
    };
    let at = at.map_or(file.text.len(), |p| offset(file.text, p));
    let found = match file.text.get(at..).and_then(|rest| rest.chars().next()) {
        Some(c) => Found::character(c),
        None => Found::EndOfInput,
    };
    let e = XmlError::Malformed {
        construct,
        problem,
        found,
    };
    error(file, at, SceneErrorKind::Xml(e))
}

/// What cannot stand where it is (a token the tokenizer gives only inside a start tag).
fn stray(file: &File<'_>, at: usize) -> SceneError {
    let found = match file.text.get(at..).and_then(|rest| rest.chars().next()) {
        Some(c) => Found::character(c),
        None => Found::EndOfInput,
    };
    let e = XmlError::Malformed {
        construct: XmlConstruct::Markup,
        problem: XmlProblem::Unknown,
        found,
    };
    error(file, at, SceneErrorKind::Xml(e))
}

/// The input ends inside the element `open`.
fn unclosed(file: &File<'_>, open: &str) -> SceneError {
    let e = XmlError::Unclosed {
        open: Found::text(open),
    };
    error(file, file.text.len(), SceneErrorKind::Xml(e))
}

impl<'a> Cursor<'a> {
    /// At the start of `file`, a document.
    fn document(file: File<'a>) -> Self {
        Cursor {
            file,
            tok: Tokenizer::from(file.text),
        }
    }

    /// At byte `at` of `file` (an element's `<`), inside the document.
    fn at(file: File<'a>, at: usize) -> Self {
        let at = at.min(file.text.len());
        Cursor {
            file,
            tok: Tokenizer::from_fragment(file.text, at..file.text.len()),
        }
    }

    /// The element whose start tag is at byte `at` of `file`, with a cursor after its start tag.
    fn element_at(file: File<'a>, at: usize) -> Result<Option<(Self, Element<'a>)>, SceneError> {
        let mut cur = Cursor::at(file, at);
        match cur.next()? {
            Item::Start(el) => Ok(Some((cur, el))),
            _ => Ok(None),
        }
    }

    fn token(&mut self) -> Result<Option<Token<'a>>, SceneError> {
        match self.tok.next() {
            None => Ok(None),
            Some(Ok(t)) => Ok(Some(t)),
            Some(Err(e)) => Err(malformed(&self.file, e)),
        }
    }

    /// The next element or close tag; text, comments, CDATA, processing instructions and the
    /// DOCTYPE are skipped.
    fn next(&mut self) -> Result<Item<'a>, SceneError> {
        let text = self.file.text;
        loop {
            let Some(t) = self.token()? else {
                return Ok(Item::End);
            };
            match t {
                Token::ElementStart {
                    prefix,
                    local,
                    span,
                } => {
                    return self
                        .start(qname(text, prefix, local), span.start())
                        .map(Item::Start)
                }
                Token::ElementEnd {
                    end: ElementEnd::Close(prefix, local),
                    span,
                } => {
                    return Ok(Item::Close {
                        name: qname(text, prefix, local),
                        at: span.start(),
                    })
                }
                Token::Attribute { span, .. } | Token::ElementEnd { span, .. } => {
                    return Err(stray(&self.file, span.start()));
                }
                _ => {}
            }
        }
    }

    /// The next attribute of the start tag being read, or its end.
    fn attr(&mut self) -> Result<AttrItem<'a>, SceneError> {
        match self.token()? {
            Some(Token::Attribute {
                prefix,
                local,
                value,
                span,
            }) => Ok(AttrItem::Attr(Attr {
                name: local.as_str(),
                prefixed: !prefix.is_empty(),
                at: span.start(),
                value: value.as_str(),
                span: Span::new(value),
            })),
            Some(Token::ElementEnd {
                end: ElementEnd::Open,
                ..
            }) => Ok(AttrItem::Open),
            Some(Token::ElementEnd {
                end: ElementEnd::Empty,
                ..
            }) => Ok(AttrItem::Empty),
            Some(t) => Err(stray(&self.file, t.span().start())),
            None => {
                let e = XmlError::Malformed {
                    construct: XmlConstruct::Element,
                    problem: XmlProblem::End,
                    found: Found::EndOfInput,
                };
                Err(error(
                    &self.file,
                    self.file.text.len(),
                    SceneErrorKind::Xml(e),
                ))
            }
        }
    }

    /// The start tag of the element `name` at `at`, read up to its `>` or `/>`.
    fn start(&mut self, name: &'a str, at: usize) -> Result<Element<'a>, SceneError> {
        let mut el = Element {
            name,
            at,
            attrs: self.tok.clone(),
            open: false,
            def: None,
            use_: None,
            container: None,
        };
        loop {
            match self.attr()? {
                AttrItem::Attr(a) if !a.prefixed => {
                    let slot = match a.name {
                        "DEF" => &mut el.def,
                        "USE" => &mut el.use_,
                        "containerField" => &mut el.container,
                        _ => continue,
                    };
                    *slot = slot.or(Some(a.span));
                }
                AttrItem::Attr(_) => {}
                AttrItem::Open => {
                    el.open = true;
                    return Ok(el);
                }
                AttrItem::Empty => return Ok(el),
            }
        }
    }

    /// Gives each attribute of `el` to `each`.
    fn attributes(
        &self,
        el: &Element<'a>,
        mut each: impl FnMut(Attr<'a>) -> Result<(), SceneError>,
    ) -> Result<(), SceneError> {
        let mut attrs = Cursor {
            file: self.file,
            tok: el.attrs.clone(),
        };
        while let AttrItem::Attr(a) = attrs.attr()? {
            each(a)?;
        }
        Ok(())
    }

    /// The attribute `name` of `el` (its first, if written twice).
    fn attribute(&self, el: &Element<'a>, name: &str) -> Result<Option<Attr<'a>>, SceneError> {
        let mut found = None;
        self.attributes(el, |a| {
            if !a.prefixed && a.name == name && found.is_none() {
                found = Some(a);
            }
            Ok(())
        })?;
        Ok(found)
    }

    /// The attribute `name`, which `el` must have.
    fn required(&self, el: &Element<'a>, name: &'static str) -> Result<Attr<'a>, SceneError> {
        self.attribute(el, name)?.ok_or_else(|| {
            let kind = SceneErrorKind::Unexpected {
                expected: Expected::Attribute(name),
                found: Found::text(el.name),
            };
            error(&self.file, el.at, kind)
        })
    }

    /// A lexer over the value of `a`.
    fn lexer(&self, a: &Attr<'a>) -> Lexer<'a> {
        Lexer::xml(
            self.file.name,
            self.file.text,
            a.span.start()..a.span.end as usize,
        )
    }

    fn origin(&self, at: usize) -> Origin<'a> {
        origin(&self.file, at)
    }
}

/// Gives each child element of `parent` to `each`, which reads it whole, up to `parent`'s close
/// tag.
fn children<'a>(
    cur: &mut Cursor<'a>,
    parent: &Element<'a>,
    mut each: impl FnMut(&mut Cursor<'a>, Element<'a>) -> Result<(), SceneError>,
) -> Result<(), SceneError> {
    if !parent.open {
        return Ok(());
    }
    loop {
        match cur.next()? {
            Item::Start(el) => each(cur, el)?,
            Item::Close { name, .. } if name == parent.name => return Ok(()),
            Item::Close { name, at } => {
                let e = XmlError::Mismatched {
                    open: Found::text(parent.name),
                    close: Found::text(name),
                };
                return Err(error(&cur.file, at, SceneErrorKind::Xml(e)));
            }
            Item::End => return Err(unclosed(&cur.file, parent.name)),
        }
    }
}

/// The name of the element whose `<` is at `at`.
fn name_at(text: &str, at: usize) -> &str {
    let rest = text.get(at + 1..).unwrap_or("");
    let end = rest
        .find(|c: char| c.is_ascii_whitespace() || c == '/' || c == '>')
        .unwrap_or(rest.len());
    rest.get(..end).unwrap_or("")
}

/// Skips the content of `el` up to its close tag, checking that every element closes.
fn skip<'a>(cur: &mut Cursor<'a>, el: &Element<'a>) -> Result<(), SceneError> {
    if !el.open {
        return Ok(());
    }
    let text = cur.file.text;
    // The open elements, by their `<`.
    let mut open: Vec<u32, SKIP_DEPTH> = Vec::new();
    let _ = open.push(el.at as u32);
    while let Some(&last) = open.last() {
        let name = name_at(text, last as usize);
        match cur.next()? {
            Item::Start(child) if child.open => {
                if open.push(child.at as u32).is_err() {
                    let kind = SceneErrorKind::TooDeep { limit: SKIP_DEPTH };
                    return Err(error(&cur.file, child.at, kind));
                }
            }
            Item::Start(_) => {}
            Item::Close { name: close, .. } if close == name => {
                open.pop();
            }
            Item::Close { name: close, at } => {
                let e = XmlError::Mismatched {
                    open: Found::text(name),
                    close: Found::text(close),
                };
                return Err(error(&cur.file, at, SceneErrorKind::Xml(e)));
            }
            Item::End => return Err(unclosed(&cur.file, name)),
        }
    }
    Ok(())
}

/// Attributes of the XML encoding that are not fields.
fn xml_only(a: &Attr<'_>) -> bool {
    a.prefixed
        || matches!(
            a.name,
            "DEF" | "USE" | "containerField" | "class" | "id" | "style" | "xmlns"
        )
}

/// The field a child element of the node type `name` fills when it names none: `children` for
/// X3D's child nodes (and for the node types not listed here), otherwise the field X3D gives
/// its type (Appearance `appearance`, Box `geometry`, …).
pub(super) fn default_container(name: &str) -> &'static str {
    match name {
        "MetadataBoolean" | "MetadataDouble" | "MetadataFloat" | "MetadataInteger"
        | "MetadataSet" | "MetadataString" => "metadata",
        "Appearance" => "appearance",
        "Material" | "TwoSidedMaterial" | "PhysicalMaterial" | "UnlitMaterial" => "material",
        "Arc2D"
        | "ArcClose2D"
        | "Box"
        | "Circle2D"
        | "Cone"
        | "Cylinder"
        | "Disk2D"
        | "ElevationGrid"
        | "Extrusion"
        | "GeoElevationGrid"
        | "IndexedFaceSet"
        | "IndexedLineSet"
        | "IndexedQuadSet"
        | "IndexedTriangleFanSet"
        | "IndexedTriangleSet"
        | "IndexedTriangleStripSet"
        | "LineSet"
        | "NurbsCurve"
        | "NurbsPatchSurface"
        | "NurbsSweptSurface"
        | "NurbsSwungSurface"
        | "NurbsTrimmedSurface"
        | "PointSet"
        | "Polyline2D"
        | "Polypoint2D"
        | "QuadSet"
        | "Rectangle2D"
        | "Sphere"
        | "Text"
        | "TriangleFanSet"
        | "TriangleSet"
        | "TriangleSet2D"
        | "TriangleStripSet" => "geometry",
        "ImageTexture"
        | "PixelTexture"
        | "MovieTexture"
        | "MultiTexture"
        | "ComposedCubeMapTexture"
        | "GeneratedCubeMapTexture"
        | "ImageCubeMapTexture"
        | "ComposedTexture3D"
        | "ImageTexture3D"
        | "PixelTexture3D" => "texture",
        "TextureTransform"
        | "MultiTextureTransform"
        | "TextureTransform3D"
        | "TextureTransformMatrix3D" => "textureTransform",
        "TextureProperties" => "textureProperties",
        "Coordinate" | "CoordinateDouble" | "GeoCoordinate" => "coord",
        "Normal" => "normal",
        "Color" | "ColorRGBA" => "color",
        "TextureCoordinate"
        | "TextureCoordinate3D"
        | "TextureCoordinate4D"
        | "TextureCoordinateGenerator"
        | "MultiTextureCoordinate" => "texCoord",
        "FogCoordinate" => "fogCoord",
        "FontStyle" | "ScreenFontStyle" => "fontStyle",
        "FillProperties" => "fillProperties",
        "LineProperties" => "lineProperties",
        "AcousticProperties" => "acousticProperties",
        "ComposedShader" | "PackagedShader" | "ProgramShader" => "shaders",
        "ShaderPart" => "parts",
        "ShaderProgram" => "programs",
        "FloatVertexAttribute" | "Matrix3VertexAttribute" | "Matrix4VertexAttribute" => "attrib",
        "AudioClip" => "source",
        "GeoOrigin" => "geoOrigin",
        "Contour2D" => "trimmingContour",
        _ => "children",
    }
}

/// Whether an interface field's `accessType` gives it a value (an event has none).
fn has_value(access: Option<&str>) -> bool {
    !matches!(access, Some("inputOnly" | "outputOnly"))
}

/// The `field` elements of the declaration (`ProtoDeclare` or `ExternProtoDeclare`) at byte
/// `at` of `file`, each given to `each` until it returns `true`; otherwise `each` reads the field
/// whole.
fn interface_fields<'a>(
    file: File<'a>,
    at: usize,
    mut each: impl FnMut(&mut Cursor<'a>, Element<'a>) -> Result<bool, SceneError>,
) -> Result<(), SceneError> {
    let Some((mut cur, decl)) = Cursor::element_at(file, at)? else {
        return Ok(());
    };
    if !decl.open {
        return Ok(());
    }
    let mut interface = false;
    loop {
        match cur.next()? {
            Item::Start(el) => match el.name {
                "field" => {
                    if each(&mut cur, el)? {
                        return Ok(());
                    }
                }
                "ProtoInterface" if !interface => interface = el.open,
                // The interface is written before the body.
                "ProtoBody" if !interface => return Ok(()),
                _ => skip(&mut cur, &el)?,
            },
            Item::Close { .. } if interface => interface = false,
            Item::Close { .. } | Item::End => return Ok(()),
        }
    }
}

/// Looks up `name` in the interface of the declaration at byte `at` of `file`: `None` if it
/// declares no such field, `Some(None)` if the field has no value (an event), or its default.
fn interface_field<'a>(
    file: File<'a>,
    at: usize,
    name: &str,
) -> Result<Option<Option<Written<'a>>>, SceneError> {
    let mut found = None;
    interface_fields(file, at, |cur, field| {
        if cur.attribute(&field, "name")?.map(|a| a.value) != Some(name) {
            skip(cur, &field)?;
            return Ok(false);
        }
        let access = cur.attribute(&field, "accessType")?;
        let value = match cur.attribute(&field, "value")? {
            _ if !has_value(access.map(|a| a.value)) => None,
            Some(v) => Some(Written::Attr(cur.lexer(&v))),
            None if field.open => Some(Written::Nodes(field.at)),
            None => None,
        };
        found = Some(value);
        Ok(true)
    })?;
    Ok(found)
}

/// The field of the interface at byte `at` of `file` that `written` nearly spells.
fn interface_suggestion(
    file: File<'_>,
    at: usize,
    written: &str,
) -> Result<Option<Found>, SceneError> {
    let mut found = None;
    interface_fields(file, at, |cur, field| {
        if let Some(name) = cur.attribute(&field, "name")? {
            if near_miss(written, name.value) {
                found = Some(Found::text(name.value));
                return Ok(true);
            }
        }
        skip(cur, &field)?;
        Ok(false)
    })?;
    Ok(found)
}

/// Where the `ProtoInstance` at byte `at` of `file` gives the field `name`.
fn instance_field<'a>(
    file: File<'a>,
    at: usize,
    name: &str,
) -> Result<Option<InstanceField<'a>>, SceneError> {
    let Some((mut cur, instance)) = Cursor::element_at(file, at)? else {
        return Ok(None);
    };
    let mut found = None;
    children(&mut cur, &instance, |cur, el| {
        match el.name {
            _ if found.is_some() => {}
            "fieldValue" if cur.attribute(&el, "name")?.map(|a| a.value) == Some(name) => {
                found = Some(InstanceField::Value(match cur.attribute(&el, "value")? {
                    Some(v) => Written::Attr(cur.lexer(&v)),
                    None => Written::Nodes(el.at),
                }));
            }
            "IS" => {
                return children(cur, &el, |cur, connect| {
                    if connect.name == "connect" && found.is_none() {
                        let field = cur.attribute(&connect, "nodeField")?;
                        let proto = cur.attribute(&connect, "protoField")?;
                        if let (Some(field), Some(proto)) = (field, proto) {
                            if field.value == name {
                                found = Some(InstanceField::Connect {
                                    field: proto.value,
                                    at: proto.span.start(),
                                });
                            }
                        }
                    }
                    skip(cur, &connect)
                });
            }
            _ => {}
        }
        skip(cur, &el)
    })?;
    Ok(found)
}

/// The first `#` of `url` that is not part of a character reference: where its fragment starts.
fn split_fragment(url: &str) -> (&str, &str) {
    let at = url
        .match_indices('#')
        .map(|(i, _)| i)
        .find(|&i| i == 0 || url.as_bytes().get(i - 1) != Some(&b'&'));
    match at {
        Some(i) => (url.get(..i).unwrap_or(url), url.get(i + 1..).unwrap_or("")),
        None => (url, ""),
    }
}

/// `text` with XML's five entities and its character references replaced, in `buffer`; `None`
/// if it does not fit.
fn decode_entities<'b>(text: &str, buffer: &'b mut [u8; URL_BUFFER]) -> Option<&'b str> {
    let mut len = 0;
    let mut rest = text;
    let mut put = |s: &str, len: &mut usize| {
        let end = *len + s.len();
        buffer.get_mut(*len..end)?.copy_from_slice(s.as_bytes());
        *len = end;
        Some(())
    };
    while let Some(amp) = rest.find('&') {
        put(rest.get(..amp)?, &mut len)?;
        let after = rest.get(amp + 1..)?;
        let entity = after
            .find(';')
            .filter(|&semi| semi <= 8)
            .and_then(|semi| Some((semi, entity(after.get(..semi)?)?)));
        match entity {
            Some((semi, c)) => {
                put(c.encode_utf8(&mut [0; 4]), &mut len)?;
                rest = after.get(semi + 1..)?;
            }
            None => {
                put("&", &mut len)?;
                rest = after;
            }
        }
    }
    put(rest, &mut len)?;
    core::str::from_utf8(buffer.get(..len)?).ok()
}

/// The character the entity `name` (between `&` and `;`) stands for.
fn entity(name: &str) -> Option<char> {
    let code = match name {
        "quot" => return Some('"'),
        "amp" => return Some('&'),
        "lt" => return Some('<'),
        "gt" => return Some('>'),
        "apos" => return Some('\''),
        _ => name.strip_prefix('#')?,
    };
    let value = match code.strip_prefix(['x', 'X']) {
        Some(hex) => u32::from_str_radix(hex, 16).ok()?,
        None => code.parse().ok()?,
    };
    char::from_u32(value)
}

impl<'a, R: Resolver<'a>, const NAMES: usize, const NODES: usize, const W: usize>
    Loader<'a, '_, R, NAMES, NODES, W>
{
    /// Reads an XML document's scene into the innermost open node.
    pub(super) fn xml_document(&mut self, file: File<'a>, ctx: Ctx<'a>) -> Result<(), SceneError> {
        let mut cur = Cursor::document(file);
        let root = match cur.next()? {
            Item::Start(root) if root.name == "X3D" => root,
            _ => return Err(error(&file, 0, SceneErrorKind::Header)),
        };
        children(&mut cur, &root, |cur, el| match el.name {
            "Scene" => self.xml_statements(cur, &el, ctx),
            _ => skip(cur, &el),
        })?;
        // Only comments and processing instructions may follow the root.
        match cur.next()? {
            Item::End => Ok(()),
            Item::Start(Element { at, .. }) | Item::Close { at, .. } => Err(stray(&file, at)),
        }
    }

    /// The statements of `parent` (a `Scene` or a `ProtoBody`): each node's link is added to the
    /// innermost open node.
    fn xml_statements(
        &mut self,
        cur: &mut Cursor<'a>,
        parent: &Element<'a>,
        ctx: Ctx<'a>,
    ) -> Result<(), SceneError> {
        self.content(cur, parent, ctx, |this, cur, el, local| {
            let at = cur.origin(el.at);
            let link = this.node_element(cur, el, local)?;
            this.ws.graph.child(link, at)
        })
    }

    /// The child elements of `parent`: statements (ROUTE, ProtoDeclare, …) are read here, each
    /// other element given to `each` with the context the statements before it leave.
    fn content(
        &mut self,
        cur: &mut Cursor<'a>,
        parent: &Element<'a>,
        ctx: Ctx<'a>,
        mut each: impl FnMut(&mut Self, &mut Cursor<'a>, Element<'a>, Ctx<'a>) -> Result<(), SceneError>,
    ) -> Result<(), SceneError> {
        let mut local = ctx;
        children(cur, parent, |cur, el| {
            if self.xml_statement(cur, &el, &mut local)? {
                return Ok(());
            }
            each(self, cur, el, local)
        })
    }

    /// A ROUTE, ProtoDeclare or ExternProtoDeclare element, or X3D's head, IMPORT and EXPORT;
    /// returns whether `el` is one. A PROTO becomes visible in `ctx`.
    fn xml_statement(
        &mut self,
        cur: &mut Cursor<'a>,
        el: &Element<'a>,
        ctx: &mut Ctx<'a>,
    ) -> Result<bool, SceneError> {
        match el.name {
            "ROUTE" | "IMPORT" | "EXPORT" | "head" | "component" | "unit" | "meta" => {
                skip(cur, el)?
            }
            "ProtoDeclare" => self.xml_proto(cur, el, ctx)?,
            "ExternProtoDeclare" => self.xml_extern_proto(cur, el, ctx)?,
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// A node element, a DEF or a USE.
    fn node_element(
        &mut self,
        cur: &mut Cursor<'a>,
        el: Element<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let text = cur.file.text;
        if let Some(name) = el.use_ {
            // A USE element's other attributes and content are not read.
            skip(cur, &el)?;
            let used = name.text(text);
            return match self.ws.names.get(&(ctx.scope, used)) {
                Some(node) => Ok(node.map(|node| Link {
                    node,
                    via: Some(Step {
                        kind: StepKind::Use,
                        name: used,
                        at: cur.origin(el.at),
                    }),
                })),
                None => Err(error(
                    &cur.file,
                    name.start(),
                    SceneErrorKind::UndefinedName(Found::text(used)),
                )),
            };
        }
        let def = el.def;
        let link = self.xml_node(cur, el, ctx)?;
        if let Some(name) = def {
            let entry = self
                .ws
                .names
                .insert((ctx.scope, name.text(text)), link.map(|l| l.node));
            if entry.is_err() {
                let kind = SceneErrorKind::TooManyNames { capacity: NAMES };
                return Err(error(&cur.file, name.start(), kind));
            }
        }
        Ok(link)
    }

    /// A node element of any type.
    fn xml_node(
        &mut self,
        cur: &mut Cursor<'a>,
        el: Element<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        if ctx.depth >= MAX_DEPTH {
            let kind = SceneErrorKind::TooDeep { limit: MAX_DEPTH };
            return Err(error(&cur.file, el.at, kind));
        }
        let inner = Ctx {
            depth: ctx.depth + 1,
            ..ctx
        };
        if el.name == "ProtoInstance" {
            return self.xml_instance(cur, el, inner);
        }
        match NodeType::from_name(el.name, ctx.file.version) {
            Some(NodeType::SpotLight) => self.xml_spot_light(cur, el, inner),
            Some(NodeType::Inline) => self.xml_inline(cur, el, inner),
            Some(NodeType::Grouping(g)) => self.xml_group(cur, el, g, inner),
            None => {
                self.xml_other(cur, &el, inner)?;
                Ok(None)
            }
        }
    }

    /// The fields of `el`, a node of type `ty`: its attributes, then its content (`IS`, and child
    /// nodes by the field they fill), each value given with its role to `apply`. Child nodes of
    /// `children` are added to the innermost open node; others are read, not placed. Unknown
    /// fields follow the classic rule ([`unknown_field_at`](Loader::unknown_field_at)).
    fn xml_fields(
        &mut self,
        cur: &mut Cursor<'a>,
        el: &Element<'a>,
        ty: NodeType,
        ctx: Ctx<'a>,
        mut apply: impl FnMut(&mut Self, Role, Value<'a>) -> Result<(), SceneError>,
    ) -> Result<(), SceneError> {
        let version = ctx.file.version;
        cur.attributes(el, |a| {
            if xml_only(&a) {
                return Ok(());
            }
            match ty.role(a.name, version) {
                Some(role) => {
                    let value = Value {
                        written: Written::Attr(cur.lexer(&a)),
                        ctx,
                    };
                    apply(self, role, value)
                }
                None => {
                    let suggestion = ty.suggestion(a.name, version).map(Found::text);
                    self.unknown_field_at(cur.origin(a.at), ty.name(), a.name, suggestion)
                }
            }
        })?;
        let text = cur.file.text;
        self.content(cur, el, ctx, |this, cur, child, local| {
            if child.name == "IS" {
                return this.xml_connects(cur, &child, ty, local, &mut apply);
            }
            let field = match child.container {
                Some(c) => c.text(text),
                None => default_container(child.name),
            };
            let at = cur.origin(child.at);
            match ty.role(field, version) {
                Some(Role::Children) => {
                    let link = this.node_element(cur, child, local)?;
                    this.ws.graph.child(link, at)
                }
                // Never rendered: read for its DEFs only.
                Some(Role::Proxy) => this.discarded(cur, child, local),
                role => {
                    if role.is_none() {
                        let written = child.container.map_or(child.at, |c| c.start());
                        let suggestion = ty.suggestion(field, version).map(Found::text);
                        let at = cur.origin(written);
                        this.unknown_field_at(at, ty.name(), field, suggestion)?;
                    }
                    // Its lights are not placed: they are inside that field.
                    let inside = Ctx {
                        inside: Some(local.inside.unwrap_or(field)),
                        ..local
                    };
                    this.discarded(cur, child, inside)
                }
            }
        })
    }

    /// A node read for its DEFs, not placed here.
    fn discarded(
        &mut self,
        cur: &mut Cursor<'a>,
        el: Element<'a>,
        ctx: Ctx<'a>,
    ) -> Result<(), SceneError> {
        let open = self.ws.graph.open();
        let at = cur.origin(el.at);
        let link = self.node_element(cur, el, ctx)?;
        self.ws.graph.child(link, at)?;
        self.ws.graph.discard(open);
        Ok(())
    }

    /// The `connect`s of an `IS` element inside a node of type `ty`: each connected field takes
    /// the instance's value or the interface's default ([`xml_resolve_is`](Self::xml_resolve_is)).
    fn xml_connects(
        &mut self,
        cur: &mut Cursor<'a>,
        is: &Element<'a>,
        ty: NodeType,
        ctx: Ctx<'a>,
        apply: &mut impl FnMut(&mut Self, Role, Value<'a>) -> Result<(), SceneError>,
    ) -> Result<(), SceneError> {
        let version = ctx.file.version;
        children(cur, is, |cur, connect| {
            if connect.name != "connect" {
                return skip(cur, &connect);
            }
            let field = cur.required(&connect, "nodeField")?;
            let proto = cur.required(&connect, "protoField")?;
            skip(cur, &connect)?;
            let Some(role) = ty.role(field.value, version) else {
                let suggestion = ty.suggestion(field.value, version).map(Found::text);
                let at = cur.origin(field.span.start());
                return self.unknown_field_at(at, ty.name(), field.value, suggestion);
            };
            let at = cur.origin(proto.span.start());
            match self.xml_resolve_is(proto.value, at, ctx)? {
                Some(value) => apply(self, role, value),
                None => Ok(()),
            }
        })
    }

    /// Where the interface field `name`, connected at `at` in `ctx`, takes its value: the
    /// instance's `fieldValue` (or its own `IS`, followed outwards), or the interface's default.
    fn xml_resolve_is(
        &mut self,
        name: &'a str,
        at: Origin<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Value<'a>>, SceneError> {
        let bad = || SceneError::at_origin(at, SceneErrorKind::BadIs(Found::text(name)));
        let Some(frame) = ctx.frame.and_then(|f| self.frames.get(f)).copied() else {
            return Err(bad());
        };
        let Some(proto) = self.ws.protos.get(frame.proto as usize) else {
            return Err(bad());
        };
        let file = proto.file;
        if file.encoding != Encoding::Xml {
            return Err(bad());
        }
        let Some(default) = interface_field(file, proto.interface, name)? else {
            return Err(bad());
        };
        let instance = frame.outer.file;
        match instance_field(instance, frame.fields, name)? {
            Some(InstanceField::Connect { field, at }) => {
                return self.xml_resolve_is(field, origin(&instance, at), frame.outer);
            }
            // Nodes in the value are read as deep as they are placed, so nesting stays bounded.
            Some(InstanceField::Value(written)) => {
                return Ok(Some(Value {
                    written,
                    ctx: Ctx {
                        depth: ctx.depth,
                        ..frame.outer
                    },
                }));
            }
            None => {}
        }
        Ok(default.map(|written| Value {
            written,
            ctx: Ctx {
                file,
                frame: None,
                ..ctx
            },
        }))
    }

    /// The child elements of the `field` or `fieldValue` element at byte `at` of `ctx`'s file,
    /// read as nodes: each node's link is added to the innermost open node.
    fn value_nodes(&mut self, at: usize, ctx: Ctx<'a>) -> Result<(), SceneError> {
        let Some((mut cur, el)) = Cursor::element_at(ctx.file, at)? else {
            return Ok(());
        };
        self.xml_statements(&mut cur, &el, ctx)
    }

    /// A SpotLight element.
    fn xml_spot_light(
        &mut self,
        cur: &mut Cursor<'a>,
        el: Element<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let at = cur.origin(el.at);
        let def = el.def.map(|d| d.text(cur.file.text));
        let mut light = ctx.file.version.spot_light_defaults();
        // Where each field's value was written, for validation errors.
        let mut written: [Option<Origin<'a>>; 10] = [None; 10];
        self.xml_fields(
            cur,
            &el,
            NodeType::SpotLight,
            ctx,
            |_, role, v| match role {
                Role::Light(field) => {
                    let at = v.lexer();
                    if let Some(w) = written.get_mut(field as usize) {
                        *w = Some(at.origin(at.peek()?.start));
                    }
                    v.read(|lex| light_field(&mut light, field, lex))
                }
                Role::Ignored(ty) => v.check(ty),
                _ => Ok(()),
            },
        )?;
        let link = self.spot_light_node(light, &written, def, at, ctx.inside)?;
        Ok(Some(link))
    }

    /// A grouping node's element: its children are collected as they come, its transform and
    /// choice applied when it closes.
    fn xml_group(
        &mut self,
        cur: &mut Cursor<'a>,
        el: Element<'a>,
        group: Grouping,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let at = cur.origin(el.at);
        let mut transform = TransformFields::DEFAULT;
        let mut choice = match group {
            Grouping::Switch => Some(-1),
            // The most detailed level; see the module docs.
            Grouping::Lod => Some(0),
            _ => None,
        };
        let open = self.ws.graph.open();
        self.xml_fields(cur, &el, NodeType::Grouping(group), ctx, |this, role, v| {
            match role {
                // Node values come from an IS; an attribute cannot give one.
                Role::Children => match v.written {
                    Written::Nodes(at) => {
                        // A field given twice keeps its last value.
                        this.ws.graph.clear(open);
                        this.value_nodes(at, v.ctx)
                    }
                    Written::Attr(_) => Ok(()),
                },
                Role::Proxy => match v.written {
                    Written::Nodes(at) => {
                        let proxy = this.ws.graph.open();
                        this.value_nodes(at, v.ctx)?;
                        this.ws.graph.discard(proxy);
                        Ok(())
                    }
                    Written::Attr(_) => Ok(()),
                },
                Role::WhichChoice => {
                    choice = Some(v.read(sf_int32)?);
                    Ok(())
                }
                Role::Transform(field) => v.read(|lex| transform_field(&mut transform, field, lex)),
                Role::Ignored(ty) => v.check(ty),
                _ => Ok(()),
            }
        })?;
        let affine = match group {
            Grouping::Transform => transform.compose(),
            _ => Affine::IDENTITY,
        };
        let keep = |i: usize| choice.is_none_or(|c| usize::try_from(c) == Ok(i));
        let node = self.ws.graph.close(open, keep, affine, at)?;
        Ok(node.map(|node| Link { node, via: None }))
    }

    /// An element of a node type the loader does not descend into for placement: its child
    /// elements are read as nodes, so that their DEFs are recorded, but not placed here.
    fn xml_other(
        &mut self,
        cur: &mut Cursor<'a>,
        el: &Element<'a>,
        ctx: Ctx<'a>,
    ) -> Result<(), SceneError> {
        let open = self.ws.graph.open();
        let inside = Some(ctx.inside.unwrap_or(el.name));
        self.content(cur, el, ctx, |this, cur, child, local| {
            if child.name == "IS" {
                return skip(cur, &child);
            }
            let at = cur.origin(child.at);
            let link = this.node_element(cur, child, Ctx { inside, ..local })?;
            this.ws.graph.child(link, at)
        })?;
        self.ws.graph.discard(open);
        Ok(())
    }

    /// `<ProtoDeclare name="…">`: recorded, its body read for each instance.
    fn xml_proto(
        &mut self,
        cur: &mut Cursor<'a>,
        el: &Element<'a>,
        ctx: &mut Ctx<'a>,
    ) -> Result<(), SceneError> {
        let name = cur.required(el, "name")?;
        let mut body = None;
        children(cur, el, |cur, child| {
            if child.name == "ProtoBody" {
                body = body.or(Some(child.at));
            }
            skip(cur, &child)
        })?;
        let proto = Proto {
            name: name.value,
            file: ctx.file,
            interface: el.at,
            body,
            prev: ctx.protos,
            sees: ctx.protos,
        };
        ctx.protos = Some(self.declare(&ctx.file.lexer(0), name.span.start(), proto)?);
        Ok(())
    }

    /// `<ExternProtoDeclare name="…" url='"file.x3d#Name"'>`: the first url that resolves to an
    /// XML file declaring the PROTO (`file#Name`, or its first PROTO) stands for it.
    fn xml_extern_proto(
        &mut self,
        cur: &mut Cursor<'a>,
        el: &Element<'a>,
        ctx: &mut Ctx<'a>,
    ) -> Result<(), SceneError> {
        let name = cur.required(el, "name")?;
        let urls = cur.attribute(el, "url")?;
        skip(cur, el)?;
        let mut list: Vec<&'a str, 8> = Vec::new();
        if let Some(urls) = &urls {
            strings(&mut cur.lexer(urls), |url| {
                let _ = list.push(url);
            })?;
        }
        let at = cur.origin(urls.map_or(el.at, |u| u.span.start()));
        let mut found = None;
        let mut missing = None;
        let mut warned = false;
        for &url in &list {
            let (path, fragment) = split_fragment(url);
            let Some(source) = self.resolve_url(ctx.file, path) else {
                continue;
            };
            if self.is_being_read(source.name) {
                self.warn(at, WarningKind::Cycle { url });
                warned = true;
                continue;
            }
            let file = self.open_file(source)?;
            if file.encoding != Encoding::Xml {
                self.warn(at, WarningKind::OtherEncoding { url });
                warned = true;
                continue;
            }
            if self.scanning.push(source.name).is_err() {
                let kind = SceneErrorKind::TooDeep { limit: MAX_NESTING };
                return Err(error(&cur.file, name.span.start(), kind));
            }
            let target = self.xml_declarations(file, ctx.depth + 1, fragment);
            self.scanning.pop();
            match target? {
                Some(target) => {
                    found = Some(target);
                    break;
                }
                None => missing = missing.or(Some(url)),
            }
        }
        let proto = match found.and_then(|t| self.ws.protos.get(t as usize)) {
            Some(t) => Proto {
                name: name.value,
                prev: ctx.protos,
                body: t.body,
                ..*t
            },
            None => {
                let kind = match missing {
                    Some(url) => Some(WarningKind::MissingProto { url }),
                    None if warned => None,
                    None => Some(WarningKind::Unresolved {
                        url: list.first().copied().unwrap_or(""),
                    }),
                };
                if let Some(kind) = kind {
                    self.warn(at, kind);
                }
                Proto {
                    name: name.value,
                    file: ctx.file,
                    interface: el.at,
                    body: None,
                    prev: ctx.protos,
                    sees: ctx.protos,
                }
            }
        };
        ctx.protos = Some(self.declare(&ctx.file.lexer(0), name.span.start(), proto)?);
        Ok(())
    }

    /// The ProtoDeclare and ExternProtoDeclare elements of the scene of `file`; returns the one
    /// named `name` (the first if `name` is empty).
    fn xml_declarations(
        &mut self,
        file: File<'a>,
        depth: usize,
        name: &str,
    ) -> Result<Option<u16>, SceneError> {
        if depth >= MAX_DEPTH {
            return Err(error(
                &file,
                0,
                SceneErrorKind::TooDeep { limit: MAX_DEPTH },
            ));
        }
        let mut ctx = Ctx {
            depth,
            ..self.file_ctx(file, depth)
        };
        let mut first = None;
        let mut cur = Cursor::document(file);
        let Item::Start(root) = cur.next()? else {
            return Ok(None);
        };
        children(&mut cur, &root, |cur, el| {
            if el.name != "Scene" {
                return skip(cur, &el);
            }
            children(cur, &el, |cur, statement| {
                if !self.xml_statement(cur, &statement, &mut ctx)? {
                    return skip(cur, &statement);
                }
                if matches!(statement.name, "ProtoDeclare" | "ExternProtoDeclare") {
                    first = first.or(ctx.protos);
                }
                Ok(())
            })
        })?;
        if name.is_empty() {
            return Ok(first);
        }
        Ok(self.find_proto(name, ctx.protos))
    }

    /// `<ProtoInstance name="…">`: its `fieldValue`s checked against the interface, then the
    /// body read in a scope of its own. The body's first node is the instance.
    fn xml_instance(
        &mut self,
        cur: &mut Cursor<'a>,
        el: Element<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let name = cur.required(&el, "name")?;
        let at = cur.origin(el.at);
        let proto = self.find_proto(name.value, ctx.protos);
        let Some((index, p)) = proto.and_then(|i| Some((i, self.ws.protos.get(i as usize)?)))
        else {
            // An undeclared PROTO: like a node type the loader does not know.
            self.xml_other(cur, &el, ctx)?;
            return Ok(None);
        };
        let (file, interface, sees) = (p.file, p.interface, p.sees);
        // A PROTO of the other encoding cannot be instanced here (see the module docs).
        let body = p.body.filter(|_| file.encoding == Encoding::Xml);
        let check = |this: &mut Self, cur: &Cursor<'a>, field: Attr<'a>| {
            if file.encoding != Encoding::Xml
                || interface_field(file, interface, field.value)?.is_some()
            {
                return Ok(());
            }
            let suggestion = interface_suggestion(file, interface, field.value)?;
            let at = cur.origin(field.span.start());
            this.unknown_field_at(at, name.value, field.value, suggestion)
        };
        children(cur, &el, |cur, child| {
            match child.name {
                "fieldValue" => check(self, cur, cur.required(&child, "name")?)?,
                "IS" => {
                    return children(cur, &child, |cur, connect| {
                        if connect.name == "connect" {
                            check(self, cur, cur.required(&connect, "nodeField")?)?;
                        }
                        skip(cur, &connect)
                    })
                }
                _ => {}
            }
            skip(cur, &child)
        })?;
        let Some(body) = body else {
            return Ok(None);
        };
        self.expand(at)?;
        let frame = Frame {
            proto: index,
            fields: el.at,
            outer: ctx,
        };
        if self.frames.push(frame).is_err() {
            let kind = SceneErrorKind::TooDeep { limit: MAX_NESTING };
            return Err(error(&cur.file, el.at, kind));
        }
        let inner = Ctx {
            file,
            scope: self.fresh_scope(),
            frame: Some(self.frames.len() - 1),
            protos: sees,
            ..ctx
        };
        let (names, protos) = (self.ws.names.len(), self.ws.protos.len());
        let open = self.ws.graph.open();
        if let Some((mut body, el)) = Cursor::element_at(file, body)? {
            self.xml_statements(&mut body, &el, inner)?;
        }
        let first = self.ws.graph.first(open);
        self.ws.graph.discard(open);
        self.leave_scope(inner.scope, names);
        self.ws.protos.truncate(protos);
        self.frames.pop();
        let step = Step {
            kind: StepKind::Proto,
            name: name.value,
            at,
        };
        self.ws.graph.via(first, step, at)
    }

    /// An Inline element: the first of its urls that resolves, read as a file of its own (once,
    /// however often it is inlined), in either encoding.
    fn xml_inline(
        &mut self,
        cur: &mut Cursor<'a>,
        el: Element<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let at = cur.origin(el.at);
        let mut urls = None;
        let mut load = true;
        self.xml_fields(cur, &el, NodeType::Inline, ctx, |_, role, v| match role {
            Role::Url => {
                urls = Some(v.lexer());
                v.check(FieldType::MFString)
            }
            Role::Load => {
                load = v.read(sf_bool)?;
                Ok(())
            }
            Role::Ignored(ty) => v.check(ty),
            _ => Ok(()),
        })?;
        let (Some(mut urls), true) = (urls, load) else {
            return Ok(None);
        };
        let mut list: Vec<&'a str, 8> = Vec::new();
        strings(&mut urls, |url| {
            let _ = list.push(url);
        })?;
        for &url in &list {
            let Some(source) = self.resolve_url(ctx.file, url) else {
                continue;
            };
            let node = self.include(source, ctx, at, url)?;
            let step = Step {
                kind: StepKind::Inline,
                name: url,
                at,
            };
            return self
                .ws
                .graph
                .via(node.map(|node| Link { node, via: None }), step, at);
        }
        let url = list.first().copied().unwrap_or("");
        self.warn(at, WarningKind::Unresolved { url });
        Ok(None)
    }

    /// The file `url`, written in `base`, names: its XML entities replaced before the resolver
    /// sees it.
    fn resolve_url(&mut self, base: File<'a>, url: &str) -> Option<Source<'a>> {
        let mut buffer = [0; URL_BUFFER];
        let url = match url.contains('&') {
            true => decode_entities(url, &mut buffer).unwrap_or(url),
            false => url,
        };
        self.resolver.resolve(base.name, url)
    }
}

/// The file `name` holding the XML document `text`: its version, from the `X3D` element.
pub(super) fn open<'a>(name: &'a str, text: &'a str) -> Result<File<'a>, SceneError> {
    let mut file = File {
        name,
        text,
        version: Version::X3d3 { minor: 0 },
        encoding: Encoding::Xml,
    };
    let mut cur = Cursor::document(file);
    let root = match cur.next()? {
        Item::Start(root) => root,
        Item::Close { at, .. } => return Err(error(&file, at, SceneErrorKind::Header)),
        Item::End => return Err(error(&file, text.len(), SceneErrorKind::Header)),
    };
    if root.name != "X3D" {
        return Err(error(&file, root.at, SceneErrorKind::Header));
    }
    let Some(version) = cur.attribute(&root, "version")? else {
        return Err(error(&file, root.at, SceneErrorKind::Header));
    };
    file.version = Version::x3d(version.value.trim())
        .ok_or_else(|| error(&file, version.span.start(), SceneErrorKind::Header))?;
    Ok(file)
}

#[cfg(test)]
mod tests {
    use super::{decode_entities, default_container, offset, split_fragment, URL_BUFFER};
    use crate::scene::lex::{string_contents, Kind, Lexer};
    use crate::scene::values::{sf_bool, sf_vec3f, strings};
    use xmlparser::TextPos;

    #[test]
    fn entities_are_replaced_in_urls() {
        let mut buffer = [0; URL_BUFFER];
        for (written, decoded) in [
            ("a&amp;b.x3d", "a&b.x3d"),
            ("&lt;&gt;&apos;&quot;", "<>'\""),
            ("caf&#233;&#xE9;&#XE9;.wrl", "cafééé.wrl"),
            (
                "&unknown; & &#xZZ; &#1114112;",
                "&unknown; & &#xZZ; &#1114112;",
            ),
            ("no entity", "no entity"),
        ] {
            assert_eq!(decode_entities(written, &mut buffer), Some(decoded));
        }
        let long = "&amp;".repeat(URL_BUFFER + 1);
        assert_eq!(decode_entities(&long, &mut buffer), None);
    }

    #[test]
    fn a_fragment_starts_at_a_hash_outside_character_references() {
        assert_eq!(split_fragment("lib.x3d#Lamp"), ("lib.x3d", "Lamp"));
        assert_eq!(split_fragment("a&#38;b.x3d#P"), ("a&#38;b.x3d", "P"));
        assert_eq!(split_fragment("lib.x3d"), ("lib.x3d", ""));
        assert_eq!(split_fragment("#P"), ("", "P"));
    }

    #[test]
    fn tokenizer_positions_become_byte_offsets() {
        let text = "ab\nçd\n";
        assert_eq!(offset(text, TextPos::new(1, 1)), 0);
        assert_eq!(offset(text, TextPos::new(2, 2)), 5);
        assert_eq!(offset(text, TextPos::new(3, 1)), text.len());
        assert_eq!(offset(text, TextPos::new(9, 9)), text.len());
        assert_eq!(offset(text, TextPos::new(2, 99)), text.len());
    }

    #[test]
    fn children_fill_children_and_shape_parts_their_own_fields() {
        for name in [
            "SpotLight",
            "Transform",
            "Shape",
            "Inline",
            "ProtoInstance",
            "Unknown",
        ] {
            assert_eq!(default_container(name), "children", "{name}");
        }
        assert_eq!(default_container("MetadataFloat"), "metadata");
        assert_eq!(default_container("Appearance"), "appearance");
        assert_eq!(default_container("Box"), "geometry");
    }

    #[test]
    fn attribute_values_are_lexed_inside_their_bounds() {
        let text =
            "<Inline url='\"a.x3d\" &quot;b # c.wrl&quot;,&#34;\\&quot;d&#x22;' x='1 2 3 4'/>";
        let start = text.find('\'').unwrap() + 1;
        let end = start + text[start..].find('\'').unwrap();
        let mut urls = heapless::Vec::<&str, 4>::new();
        strings(&mut Lexer::xml("", text, start..end), |u| {
            let _ = urls.push(u);
        })
        .unwrap();
        assert_eq!(urls, ["a.x3d", "b # c.wrl", "\\&quot;d"]);
        let start = text.find("'1").unwrap() + 1;
        let mut lex = Lexer::xml("", text, start..start + 5);
        assert_eq!(sf_vec3f(&mut lex).unwrap(), [1.0, 2.0, 3.0]);
        assert_eq!(lex.next().unwrap().kind, Kind::End);
        let mut lex = Lexer::xml("", text, start..start + 3);
        assert!(sf_vec3f(&mut lex).is_err());
        // Booleans: XML's in an attribute, the classic ones in both.
        let bools = "true false TRUE";
        let mut lex = Lexer::xml("", bools, 0..bools.len());
        assert_eq!(
            [sf_bool(&mut lex), sf_bool(&mut lex), sf_bool(&mut lex)].map(Result::unwrap),
            [true, false, true]
        );
        assert!(sf_bool(&mut Lexer::at("", bools, 0)).is_err());
        assert_eq!(string_contents("\"x\""), "x");
        assert_eq!(string_contents("&quot;x&#34;"), "x");
    }
}
