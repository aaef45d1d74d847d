//! PROTOs in the XML encoding: `ProtoDeclare`, `ExternProtoDeclare` and `ProtoInstance`, the
//! interface's `field`s and an instance's `fieldValue`s, and `IS`/`connect` resolved through
//! them.

use super::cursor::{children, error, origin, skip, Attr, Cursor, Element, Item};
use super::value::{Value, Written};
use crate::error::{Detail, Found, SceneError};
use crate::file::{Encoding, File};
use crate::graph::Link;
use crate::loader::{Ctx, Frame, Loader};
use crate::nodes::{near_miss, NodeType, Role};
use crate::source::{Origin, Resolver, Step, StepKind};
use crate::store::{Buf, Names, Storage};
use crate::values::strings;
use crate::workspace::Proto;
use heapless::Vec;

/// Where an instance takes a field's value from: a `fieldValue`, or an `IS` connecting it to a
/// field of the PROTO whose body holds the instance.
enum InstanceField<'a> {
    Value(Written<'a>),
    Connect { field: &'a str, at: usize },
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

impl<'a, R: Resolver<'a>, S: Storage<'a>, const W: usize> Loader<'a, '_, R, S, W> {
    /// The `connect`s of an `IS` element inside a node of type `ty`: each connected field takes
    /// the instance's value or the interface's default ([`xml_resolve_is`](Self::xml_resolve_is)).
    pub(super) fn xml_connects(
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
    #[inline(never)]
    fn xml_resolve_is(
        &mut self,
        name: &'a str,
        at: Origin<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Value<'a>>, SceneError> {
        let bad = || SceneError::at_origin(at, Detail::BadIs(Found::text(name)));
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

    /// `<ProtoDeclare name="…">`: recorded, its body read for each instance.
    #[inline(never)]
    pub(super) fn xml_proto(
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
        ctx.protos = Some(self.declare(cur.origin(name.span.start()), proto)?);
        Ok(())
    }

    /// `<ExternProtoDeclare name="…" url='"file.x3d#Name"'>`: the first url that resolves to an
    /// XML file declaring the PROTO (`file#Name`, or its first PROTO) stands for it.
    #[inline(never)]
    pub(super) fn xml_extern_proto(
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
        let name_at = cur.origin(name.span.start());
        self.extern_proto_urls(name.value, name_at, &list, at, el.at, ctx)
    }

    /// The ProtoDeclare and ExternProtoDeclare elements of the scene of `file`; returns the one
    /// named `name` (the first if `name` is empty).
    pub(crate) fn xml_declarations(
        &mut self,
        file: File<'a>,
        depth: usize,
        name: &str,
    ) -> Result<Option<u32>, SceneError> {
        let limit = self.depth_limit();
        if depth >= limit {
            return Err(error(&file, 0, Detail::TooDeep { limit }));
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
    /// body read in a scope of its own. The body's first node is the instance
    /// ([`Loader::instanced`]).
    pub(super) fn xml_instance(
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
        // A PROTO of the other encoding cannot be instanced here (see the xml module docs).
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
            let kind = Detail::TooDeep {
                limit: <S::Nesting<Frame<'a>> as Buf<_>>::CAPACITY,
            };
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
        self.leave_scope(inner.scope, names);
        self.ws.protos.truncate(protos);
        let step = Step {
            kind: StepKind::Proto,
            name: name.value,
            def: el.def.map(|d| d.text(cur.file.text)),
            at,
        };
        self.instanced(open, step)
    }
}
