//! PROTOs in the classic encoding: PROTO and EXTERNPROTO declarations, their instances, `IS`
//! resolved through them, and the readers of an interface and an instance's fields.

use crate::error::{Detail, Expected, Found, SceneError};
use crate::file::File;
use crate::graph::Link;
use crate::lex::{Kind, Lexer, Token};
use crate::loader::{Ctx, Frame, Loader, Value};
use crate::nodes::near_miss;
use crate::source::{Resolver, Step, StepKind};
use crate::store::{Buf, Names, Storage};
use crate::values::{skip_value, starts_node, strings};
use crate::workspace::Proto;
use heapless::Vec;

impl<'a, 'w, R: Resolver<'a>, S: Storage<'a>, const W: usize> Loader<'a, 'w, R, S, W> {
    /// Where `IS name` in `ctx` takes its value: the instance's field, or the interface's default.
    #[inline(never)]
    pub(super) fn resolve_is(
        &mut self,
        lex: &Lexer<'a>,
        name: Token<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Value<'a>>, SceneError> {
        let bad = || lex.error(name.start, Detail::BadIs(name.found()));
        let Some(frame) = ctx.frame.map(|f| self.frames[f]) else {
            return Err(bad());
        };
        let proto = &self.ws.protos[frame.proto as usize];
        let file = proto.file;
        let Some(default) = interface_field(file.lexer(proto.interface), name.text)? else {
            return Err(bad());
        };
        let instance = frame.outer.file;
        if let Some(at) = instance_field(instance.lexer(frame.fields), name.text)? {
            let mut there = instance.lexer(at);
            if there.peek()?.is("IS") {
                there.next()?;
                let outer = there.word(Expected::Name)?;
                return self.resolve_is(&there, outer, frame.outer);
            }
            // Nodes in the value are read as deep as they are placed, so nesting stays bounded.
            return Ok(Some(Value {
                lex: there,
                ctx: Ctx {
                    depth: ctx.depth,
                    ..frame.outer
                },
                here: false,
            }));
        }
        Ok(default.map(|at| Value {
            lex: file.lexer(at),
            ctx: Ctx {
                file,
                frame: None,
                ..ctx
            },
            here: false,
        }))
    }

    /// `PROTO name [ interface ] { body }`, after `PROTO`: recorded, its body read for each
    /// instance.
    #[inline(never)]
    pub(super) fn proto(
        &mut self,
        lex: &mut Lexer<'a>,
        ctx: &mut Ctx<'a>,
    ) -> Result<(), SceneError> {
        let name = lex.word(Expected::Name)?;
        let open = lex.expect(Kind::OpenBracket, Expected::OpenBracket)?;
        let interface = lex.pos();
        lex.skip_balanced(open)?;
        let open = lex.expect(Kind::OpenBrace, Expected::OpenBrace)?;
        let body = lex.pos();
        lex.skip_balanced(open)?;
        let proto = Proto {
            name: name.text,
            file: ctx.file,
            interface,
            body: Some(body),
            prev: ctx.protos,
            sees: ctx.protos,
        };
        ctx.protos = Some(self.declare(lex.origin(name.start), proto)?);
        Ok(())
    }

    /// `EXTERNPROTO name [ interface ] urls`, after `EXTERNPROTO`: the first url that resolves
    /// to a file declaring the PROTO (`file#Name`, or its first PROTO) stands for it.
    #[inline(never)]
    pub(super) fn extern_proto(
        &mut self,
        lex: &mut Lexer<'a>,
        ctx: &mut Ctx<'a>,
    ) -> Result<(), SceneError> {
        let name = lex.word(Expected::Name)?;
        let open = lex.expect(Kind::OpenBracket, Expected::OpenBracket)?;
        let interface = lex.pos();
        lex.skip_balanced(open)?;
        let at = lex.origin(lex.peek()?.start);
        let mut list: Vec<&'a str, 8> = Vec::new();
        strings(lex, |url| {
            let _ = list.push(url);
        })?;
        let name_at = lex.origin(name.start);
        self.extern_proto_urls(name.text, name_at, &list, at, interface, ctx)
    }

    /// The PROTO and EXTERNPROTO declarations at the top of `file`; returns the one named
    /// `name` (the first if `name` is empty).
    pub(crate) fn declarations(
        &mut self,
        file: File<'a>,
        depth: usize,
        name: &str,
    ) -> Result<Option<u32>, SceneError> {
        let mut lex = file.lexer(0);
        let limit = self.depth_limit();
        if depth >= limit {
            return Err(lex.error(0, Detail::TooDeep { limit }));
        }
        let mut ctx = Ctx {
            depth,
            ..self.file_ctx(file, depth)
        };
        let mut first = None;
        loop {
            let t = lex.next()?;
            match t.kind {
                Kind::End => break,
                Kind::Word if self.statement(&mut lex, &t, &mut ctx)? => {
                    if t.is("PROTO") || t.is("EXTERNPROTO") {
                        first = first.or(ctx.protos);
                    }
                }
                _ if starts_node(&t) => skip_node(&mut lex, &t)?,
                _ => return Err(lex.unexpected(Expected::Statement, &t)),
            }
        }
        if name.is_empty() {
            return Ok(first);
        }
        Ok(self.find_proto(name, ctx.protos))
    }

    /// An instance of the PROTO `proto` (DEF'd as `def`), after its `{`: its fields checked
    /// against the interface, then the body read in a scope of its own. The body's first node
    /// is the instance ([`Loader::instanced`]).
    pub(super) fn instance(
        &mut self,
        lex: &mut Lexer<'a>,
        proto: u32,
        ty: Token<'a>,
        def: Option<&'a str>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let fields = lex.pos();
        let p = &self.ws.protos[proto as usize];
        let (file, interface, body) = (p.file, p.interface, p.body);
        let sees = p.sees;
        loop {
            let t = lex.next()?;
            if t.kind == Kind::CloseBrace {
                break;
            }
            if t.kind != Kind::Word {
                return Err(lex.unexpected(Expected::FieldOrCloseBrace, &t));
            }
            if interface_field(file.lexer(interface), t.text)?.is_some() {
                skip_value(lex)?;
                continue;
            }
            let suggestion = interface_suggestion(file.lexer(interface), t.text)?;
            self.unknown_field(lex, ty.text, &t, suggestion)?;
        }
        let Some(body) = body else {
            return Ok(None);
        };
        self.expand(lex.origin(ty.start))?;
        let frame = Frame {
            proto,
            fields,
            outer: ctx,
        };
        if self.frames.push(frame).is_err() {
            return Err(lex.error(
                ty.start,
                Detail::TooDeep {
                    limit: <S::Nesting<Frame<'a>> as Buf<_>>::CAPACITY,
                },
            ));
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
        self.statements(file.lexer(body), inner, Kind::CloseBrace)?;
        self.leave_scope(inner.scope, names);
        self.ws.protos.truncate(protos);
        let step = Step {
            kind: StepKind::Proto,
            name: ty.text,
            def,
            at: lex.origin(ty.start),
        };
        self.instanced(open, step)
    }
}

/// Whether `t` begins an interface declaration, and whether that declaration has a value:
/// `field`, `exposedField`, `initializeOnly` and `inputOutput` do; `eventIn`, `eventOut`,
/// `inputOnly` and `outputOnly` do not.
pub(super) fn declaration(t: &Token<'_>) -> Option<bool> {
    match t.text {
        "field" | "exposedField" | "initializeOnly" | "inputOutput" => Some(true),
        "eventIn" | "eventOut" | "inputOnly" | "outputOnly" => Some(false),
        _ => None,
    }
}

/// Skips a node statement whose first word `t` was just read.
fn skip_node(lex: &mut Lexer<'_>, t: &Token<'_>) -> Result<(), SceneError> {
    if t.is("NULL") {
        return Ok(());
    }
    if t.is("USE") {
        return lex.word(Expected::Name).map(drop);
    }
    if t.is("DEF") {
        lex.word(Expected::Name)?;
        lex.word(Expected::Node)?;
    }
    let open = lex.expect(Kind::OpenBrace, Expected::OpenBrace)?;
    lex.skip_balanced(open)
}

/// Looks up `name` in the interface that `lex` is at (after its `[`): `None` if it declares no
/// such field, `Some(None)` if the field has no value (an event), or where its default is.
fn interface_field(mut lex: Lexer<'_>, name: &str) -> Result<Option<Option<usize>>, SceneError> {
    loop {
        let t = lex.next()?;
        if t.kind == Kind::CloseBracket {
            return Ok(None);
        }
        let Some(has_value) = declaration(&t) else {
            return Err(lex.unexpected(Expected::Keyword("field"), &t));
        };
        lex.word(Expected::Name)?;
        let field = lex.word(Expected::Name)?;
        let at = lex.peek()?.start;
        let value = match (has_value, lex.peek()?.kind) {
            // An EXTERNPROTO's interface gives no values.
            (true, Kind::Word | Kind::Str | Kind::OpenBracket) if !is_declaration(&lex)? => {
                skip_value(&mut lex)?;
                Some(at)
            }
            _ => None,
        };
        if field.text == name {
            return Ok(Some(value));
        }
    }
}

/// Whether the next token begins another interface declaration.
fn is_declaration(lex: &Lexer<'_>) -> Result<bool, SceneError> {
    Ok(declaration(&lex.peek()?).is_some())
}

/// The field of the interface that `lex` is at (after its `[`) that `written` nearly spells.
fn interface_suggestion(mut lex: Lexer<'_>, written: &str) -> Result<Option<Found>, SceneError> {
    loop {
        let t = lex.next()?;
        if t.kind == Kind::CloseBracket {
            return Ok(None);
        }
        let has_value = declaration(&t) == Some(true);
        lex.word(Expected::Name)?;
        let field = lex.word(Expected::Name)?;
        if near_miss(written, field.text) {
            return Ok(Some(field.found()));
        }
        if has_value && !matches!(lex.peek()?.kind, Kind::CloseBracket) && !is_declaration(&lex)? {
            skip_value(&mut lex)?;
        }
    }
}

/// Where the instance's value of field `name` starts, in the instance that `lex` is at (after
/// its `{`).
fn instance_field(mut lex: Lexer<'_>, name: &str) -> Result<Option<usize>, SceneError> {
    loop {
        let t = lex.next()?;
        if t.kind != Kind::Word {
            return Ok(None);
        }
        if t.text == name {
            return Ok(Some(lex.peek()?.start));
        }
        skip_value(&mut lex)?;
    }
}
