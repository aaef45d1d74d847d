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
//! or an EXTERNPROTO naming an XML one) is skipped with [`WarningKind::OtherEncoding`](crate::WarningKind::OtherEncoding); entities
//! declared in a DOCTYPE are not expanded (XML's five and character references are, in urls).
//!
//! [`Lexer::xml`]: crate::lex::Lexer::xml

mod container;
mod cursor;
mod proto;
mod value;

use crate::error::{Detail, FieldType, Found, SceneError};
use crate::file::{Encoding, File};
use crate::graph::Link;
use crate::loader::{Ctx, Loader};
use crate::nodes::{Grouping, NodeType, Role, TransformFields};
use crate::source::{Origin, Resolver};
use crate::store::Storage;
use crate::units::Units;
use crate::values::{light_field, sf_bool, sf_int32, strings, transform_field, unit_factor};
use crate::version::Version;
use container::default_container;
use cursor::{children, error, skip, stray, Attr, Cursor, Element, Item};
use heapless::Vec;
use value::{Value, Written};

/// Attributes of the XML encoding that are not fields.
fn xml_only(a: &Attr<'_>) -> bool {
    a.prefixed
        || matches!(
            a.name,
            "DEF" | "USE" | "containerField" | "class" | "id" | "style" | "xmlns"
        )
}

impl<'a, R: Resolver<'a>, S: Storage<'a>, const W: usize> Loader<'a, '_, R, S, W> {
    /// Reads an XML document's scene into the innermost open node.
    pub(super) fn xml_document(&mut self, file: File<'a>, ctx: Ctx<'a>) -> Result<(), SceneError> {
        let mut cur = Cursor::document(file);
        let root = match cur.next()? {
            Item::Start(root) if root.name == "X3D" => root,
            _ => return Err(error(&file, 0, Detail::Header)),
        };
        let mut ctx = ctx;
        children(&mut cur, &root, |cur, el| match el.name {
            "head" => children(cur, &el, |cur, el| {
                if el.name == "unit" {
                    let category = cur.required(&el, "category")?;
                    let factor = cur.required(&el, "conversionFactor")?;
                    let factor = unit_factor(&mut cur.lexer(&factor))?;
                    ctx.file.units.set(category.value, factor);
                }
                skip(cur, &el)
            }),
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
    #[inline(never)]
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
            let (at, name_at) = (cur.origin(el.at), cur.origin(name.start()));
            return self.use_name(ctx.scope, name.text(text), at, name_at);
        }
        let def = el.def;
        if let Some(name) = def {
            self.open_def(ctx.scope, name.text(text), cur.origin(name.start()))?;
        }
        let link = self.xml_node(cur, el, ctx)?;
        if let Some(name) = def {
            let at = cur.origin(name.start());
            self.define(ctx.scope, name.text(text), link, at)?;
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
        let limit = self.depth_limit();
        if ctx.depth >= limit {
            let kind = Detail::TooDeep { limit };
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

    /// The child elements of the `field` or `fieldValue` element at byte `at` of `ctx`'s file,
    /// read as nodes: each node's link is added to the innermost open node.
    fn value_nodes(&mut self, at: usize, ctx: Ctx<'a>) -> Result<(), SceneError> {
        let Some((mut cur, el)) = Cursor::element_at(ctx.file, at)? else {
            return Ok(());
        };
        self.xml_statements(&mut cur, &el, ctx)
    }

    /// A SpotLight element.
    #[inline(never)]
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
        let link = self.spot_light_node(light, &written, def, at, ctx)?;
        Ok(link)
    }

    /// A grouping node's element: its children are collected as they come, its transform and
    /// choice applied when it closes.
    fn xml_group(
        &mut self,
        cur: &mut Cursor<'a>,
        el: Element<'a>,
        group: &'static Grouping,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let at = cur.origin(el.at);
        let mut transform = TransformFields::DEFAULT;
        let mut choice = group.choice;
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
        self.close_group(open, group, choice, &transform, ctx, at)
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

    /// An Inline element: the first of its urls that resolves, read as a file of its own (once,
    /// however often it is inlined), in either encoding.
    #[inline(never)]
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
        self.inline_urls(&list, ctx, at)
    }
}

/// The file `name` holding the XML document `text`: its version, from the `X3D` element.
pub(crate) fn open<'a>(name: &'a str, text: &'a str, depth: usize) -> Result<File<'a>, SceneError> {
    let mut file = File {
        depth,
        name,
        text,
        version: Version::X3d3 { minor: 0 },
        encoding: Encoding::Xml,
        units: Units::BASE,
    };
    let mut cur = Cursor::document(file);
    let root = match cur.next()? {
        Item::Start(root) => root,
        Item::Close { at, .. } => return Err(error(&file, at, Detail::Header)),
        Item::End => return Err(error(&file, text.len(), Detail::Header)),
    };
    if root.name != "X3D" {
        return Err(error(&file, root.at, Detail::Header));
    }
    let Some(version) = cur.attribute(&root, "version")? else {
        return Err(error(&file, root.at, Detail::Header));
    };
    file.version = Version::x3d(version.value.trim())
        .ok_or_else(|| error(&file, version.span.start(), Detail::Header))?;
    Ok(file)
}

#[cfg(test)]
mod tests {
    use crate::lex::{string_contents, Kind, Lexer};
    use crate::values::{sf_bool, sf_vec3f, strings};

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
