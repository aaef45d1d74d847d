//! The classic encoding (VRML97 §5, X3D ISO/IEC 19776-2): one walk over each file, building
//! the light graph as it goes.
//!
//! Every node is read where it stands, skipped nodes included, so that every DEF is recorded
//! in file order. PROTO bodies are read again for each instance, in a scope of their own, with
//! `IS` taking the instance's value or the interface's default; EXTERNPROTO and Inline bring in
//! other files through the caller's [`Resolver`].

mod proto;

use crate::error::{Detail, Expected, Found, SceneError};
use crate::file::{Encoding, File};
use crate::graph::Link;
use crate::lex::{Kind, Lexer, Token};
use crate::loader::{Ctx, Loader, Value};
use crate::nodes::{Grouping, NodeType, Role, TransformFields};
use crate::source::{Origin, Resolver};
use crate::store::Storage;
use crate::units::Units;
use crate::values::{
    check, keyword, light_field, sf_bool, sf_int32, skip_value, starts_node, strings,
    transform_field, unit_factor,
};
use crate::version::Version;
use heapless::Vec;
use proto::declaration;

impl<'a, 'w, R: Resolver<'a>, S: Storage<'a>, const W: usize> Loader<'a, 'w, R, S, W> {
    /// Statements up to `end` (the end of the file, or a PROTO body's `}`): each node's link is
    /// added to the innermost open node.
    pub(super) fn statements(
        &mut self,
        mut lex: Lexer<'a>,
        mut ctx: Ctx<'a>,
        end: Kind,
    ) -> Result<(), SceneError> {
        loop {
            let t = lex.next()?;
            if t.kind == end {
                return Ok(());
            }
            match t.kind {
                Kind::Word if self.statement(&mut lex, &t, &mut ctx)? => {}
                _ if starts_node(&t) => {
                    let link = self.node_statement(&mut lex, t, ctx)?;
                    self.ws.graph.child(link, lex.origin(t.start))?;
                }
                _ => return Err(lex.unexpected(Expected::Statement, &t)),
            }
        }
    }

    /// A ROUTE, PROTO or EXTERNPROTO statement, or X3D's header statements, IMPORT and EXPORT,
    /// whose first word is `t`; returns whether `t` began one. A PROTO becomes visible in `ctx`.
    #[inline(never)]
    fn statement(
        &mut self,
        lex: &mut Lexer<'a>,
        t: &Token<'a>,
        ctx: &mut Ctx<'a>,
    ) -> Result<bool, SceneError> {
        let x3d = ctx.file.version.is_x3d();
        match t.text {
            "ROUTE" => {
                lex.word(Expected::Name)?;
                keyword(lex, "TO")?;
                lex.word(Expected::Name)?;
            }
            "PROTO" => self.proto(lex, ctx)?,
            "EXTERNPROTO" => self.extern_proto(lex, ctx)?,
            "PROFILE" if x3d => {
                lex.word(Expected::Name)?;
            }
            // `COMPONENT name : level`, the colon glued to either side or spaced.
            "COMPONENT" if x3d => {
                let name = lex.word(Expected::Name)?.text;
                let rest = match name.split_once(':') {
                    Some((_, level)) => level,
                    None => {
                        let colon = lex.word(Expected::Keyword(":"))?;
                        match colon.text.strip_prefix(':') {
                            Some(level) => level,
                            None => return Err(lex.unexpected(Expected::Keyword(":"), &colon)),
                        }
                    }
                };
                if rest.is_empty() {
                    sf_int32(lex)?;
                }
            }
            "META" if x3d => {
                lex.expect(Kind::Str, Expected::String)?;
                lex.expect(Kind::Str, Expected::String)?;
            }
            "UNIT" if x3d => {
                let category = lex.word(Expected::Name)?;
                lex.word(Expected::Name)?;
                ctx.file.units.set(category.text, unit_factor(lex)?);
            }
            // `AS name` is optional (X3D 4.4.6.2, 4.4.6.3).
            "IMPORT" | "EXPORT" if x3d => {
                lex.word(Expected::Name)?;
                if lex.peek()?.is("AS") {
                    lex.next()?;
                    lex.word(Expected::Name)?;
                }
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// A node statement starting with `t`: `NULL`, `USE name`, `DEF name node` or a node.
    fn node_statement(
        &mut self,
        lex: &mut Lexer<'a>,
        t: Token<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        if t.is("NULL") {
            return Ok(None);
        }
        if t.is("USE") {
            let name = lex.word(Expected::Name)?;
            let (at, name_at) = (lex.origin(t.start), lex.origin(name.start));
            return self.use_name(ctx.scope, name.text, at, name_at);
        }
        let (def, ty) = if t.is("DEF") {
            (Some(lex.word(Expected::Name)?), lex.word(Expected::Node)?)
        } else {
            (None, t)
        };
        if let Some(name) = def {
            self.open_def(ctx.scope, name.text, lex.origin(name.start))?;
        }
        let link = self.node(lex, ty, def.map(|d| d.text), ctx)?;
        if let Some(name) = def {
            self.define(ctx.scope, name.text, link, lex.origin(name.start))?;
        }
        Ok(link)
    }

    /// A node whose type word `ty` was just read; `def` is its DEF name.
    fn node(
        &mut self,
        lex: &mut Lexer<'a>,
        ty: Token<'a>,
        def: Option<&'a str>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let limit = self.depth_limit();
        if ctx.depth >= limit {
            return Err(lex.error(ty.start, Detail::TooDeep { limit }));
        }
        lex.expect(Kind::OpenBrace, Expected::OpenBrace)?;
        let inner = Ctx {
            depth: ctx.depth + 1,
            ..ctx
        };
        let at = lex.origin(ty.start);
        if let Some(proto) = self.find_proto(ty.text, ctx.protos) {
            return self.instance(lex, proto, ty, def, inner);
        }
        match NodeType::from_name(ty.text, ctx.file.version) {
            Some(NodeType::SpotLight) => self.spot_light(lex, def, inner, at),
            Some(NodeType::Inline) => self.inline(lex, inner, at),
            Some(NodeType::Grouping(g)) => self.group(lex, g, inner, at),
            None => {
                self.other(lex, ty.text, inner)?;
                Ok(None)
            }
        }
    }

    /// The fields of a node of type `ty` up to its `}`, each given with its role to `apply`.
    /// Unknown fields are warnings (errors when strict, or when they nearly spell a field).
    fn fields(
        &mut self,
        lex: &mut Lexer<'a>,
        ty: NodeType,
        ctx: Ctx<'a>,
        mut apply: impl FnMut(&mut Self, Role, &mut Value<'a>) -> Result<(), SceneError>,
    ) -> Result<(), SceneError> {
        let version = ctx.file.version;
        let mut local = ctx;
        loop {
            let t = lex.next()?;
            if t.kind == Kind::CloseBrace {
                return Ok(());
            }
            if t.kind != Kind::Word {
                return Err(lex.unexpected(Expected::FieldOrCloseBrace, &t));
            }
            if self.statement(lex, &t, &mut local)? {
                continue;
            }
            let Some(role) = ty.role(t.text, version) else {
                let suggestion = ty.suggestion(t.text, version).map(Found::text);
                self.unknown_field(lex, ty.name(), &t, suggestion)?;
                continue;
            };
            if let Some(mut value) = self.value(lex, local)? {
                apply(self, role, &mut value)?;
                if value.here {
                    *lex = value.lex;
                }
            }
        }
    }

    /// An unknown field `t` of a node of type `node`: an error if it nearly spells one of the
    /// node's fields or loading is strict, otherwise a warning and its value skipped.
    #[inline(never)]
    fn unknown_field(
        &mut self,
        lex: &mut Lexer<'a>,
        node: &'a str,
        t: &Token<'a>,
        suggestion: Option<Found>,
    ) -> Result<(), SceneError> {
        self.unknown_field_at(lex.origin(t.start), node, t.text, suggestion)?;
        skip_value(lex)
    }

    /// The value of the field just named: here, or through `IS` (`None` if the IS'd field has
    /// no value).
    #[inline(never)]
    fn value(
        &mut self,
        lex: &mut Lexer<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Value<'a>>, SceneError> {
        if !lex.peek()?.is("IS") {
            return Ok(Some(Value {
                lex: lex.clone(),
                ctx,
                here: true,
            }));
        }
        lex.next()?;
        let name = lex.word(Expected::Name)?;
        self.resolve_is(lex, name, ctx)
    }

    /// A SpotLight's body, after its `{`.
    #[inline(never)]
    fn spot_light(
        &mut self,
        lex: &mut Lexer<'a>,
        def: Option<&'a str>,
        ctx: Ctx<'a>,
        at: Origin<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let mut light = ctx.file.version.spot_light_defaults();
        // Where each field's value was written, for validation errors.
        let mut written: [Option<Origin<'a>>; 10] = [None; 10];
        self.fields(lex, NodeType::SpotLight, ctx, |_, role, v| {
            let field = match role {
                Role::Light(field) => field,
                Role::Ignored(ty) => return check(&mut v.lex, ty),
                _ => return skip_value(&mut v.lex),
            };
            written[field as usize] = Some(v.lex.origin(v.lex.peek()?.start));
            light_field(&mut light, field, &mut v.lex)
        })?;
        let link = self.spot_light_node(light, &written, def, at, ctx)?;
        Ok(link)
    }

    /// A grouping node's body, after its `{`: its children are collected as they come, its
    /// transform and choice applied when it closes.
    fn group(
        &mut self,
        lex: &mut Lexer<'a>,
        group: &'static Grouping,
        ctx: Ctx<'a>,
        at: Origin<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let mut transform = TransformFields::DEFAULT;
        let mut choice = group.choice;
        let open = self.ws.graph.open();
        self.fields(lex, NodeType::Grouping(group), ctx, |this, role, v| {
            let lex = &mut v.lex;
            match role {
                Role::Children => {
                    // A field given twice keeps its last value.
                    this.ws.graph.clear(open);
                    this.children(lex, v.ctx)
                }
                Role::Proxy => {
                    // Never rendered: walked for its DEFs only.
                    let proxy = this.ws.graph.open();
                    this.children(lex, v.ctx)?;
                    this.ws.graph.discard(proxy);
                    Ok(())
                }
                Role::WhichChoice => {
                    choice = Some(sf_int32(lex)?);
                    Ok(())
                }
                Role::Transform(field) => transform_field(&mut transform, field, lex),
                Role::Ignored(ty) => check(lex, ty),
                _ => skip_value(lex),
            }
        })?;
        self.close_group(open, group, choice, &transform, ctx, at)
    }

    /// An MFNode or SFNode value: `[ node… ]` or one node statement; each node's link is added
    /// to the innermost open node.
    fn children(&mut self, lex: &mut Lexer<'a>, ctx: Ctx<'a>) -> Result<(), SceneError> {
        let first = lex.next()?;
        let list = first.kind == Kind::OpenBracket;
        loop {
            let t = if list { lex.next()? } else { first };
            match t.kind {
                Kind::CloseBracket if list => return Ok(()),
                _ if starts_node(&t) => {
                    let link = self.node_statement(lex, t, ctx)?;
                    self.ws.graph.child(link, lex.origin(t.start))?;
                }
                _ if list => return Err(lex.unexpected(Expected::NodeOrCloseBracket, &t)),
                _ => return Err(lex.unexpected(Expected::Node, &t)),
            }
            if !list {
                return Ok(());
            }
        }
    }

    /// A node the loader does not descend into for placement, after its `{`: its values are
    /// walked so that the nodes inside are built and their DEFs recorded, but not placed here.
    /// Script and PROTO-style interface declarations are read.
    fn other(&mut self, lex: &mut Lexer<'a>, ty: &'a str, ctx: Ctx<'a>) -> Result<(), SceneError> {
        let open = self.ws.graph.open();
        let mut local = ctx;
        loop {
            let t = lex.next()?;
            if t.kind == Kind::CloseBrace {
                break;
            }
            if t.kind != Kind::Word {
                return Err(lex.unexpected(Expected::FieldOrCloseBrace, &t));
            }
            if self.statement(lex, &t, &mut local)? {
                continue;
            }
            if let Some(has_value) = declaration(&t) {
                lex.word(Expected::Name)?;
                lex.word(Expected::Name)?;
                if !has_value {
                    continue;
                }
            }
            if lex.peek()?.is("IS") {
                lex.next()?;
                lex.word(Expected::Name)?;
                continue;
            }
            let inner = Ctx {
                inside: Some(ctx.inside.unwrap_or(ty)),
                ..local
            };
            self.walk_value(lex, inner)?;
        }
        self.ws.graph.discard(open);
        Ok(())
    }

    /// A value of a node the loader does not descend into: nodes inside are read (and added to
    /// the innermost open node, which discards them), the rest skipped by its structure.
    fn walk_value(&mut self, lex: &mut Lexer<'a>, ctx: Ctx<'a>) -> Result<(), SceneError> {
        let t = lex.peek()?;
        if t.kind == Kind::OpenBracket {
            lex.next()?;
            loop {
                let t = lex.peek()?;
                match t.kind {
                    Kind::CloseBracket => {
                        lex.next()?;
                        return Ok(());
                    }
                    Kind::Str => {
                        lex.next()?;
                    }
                    Kind::Word if !starts_node(&t) || t.is("NULL") => {
                        lex.next()?;
                    }
                    _ if starts_node(&t) => self.children(lex, ctx)?,
                    _ => return Err(lex.unexpected(Expected::CloseBracket, &t)),
                }
            }
        }
        if starts_node(&t) && !t.is("NULL") {
            return self.children(lex, ctx);
        }
        skip_value(lex)
    }

    /// An Inline's body, after its `{`: the first of its urls that resolves, read as a file of
    /// its own (once, however often it is inlined).
    #[inline(never)]
    fn inline(
        &mut self,
        lex: &mut Lexer<'a>,
        ctx: Ctx<'a>,
        at: Origin<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let mut urls = None;
        let mut load = true;
        self.fields(lex, NodeType::Inline, ctx, |_, role, v| {
            match role {
                Role::Url => urls = Some(v.lex.clone()),
                Role::Load => {
                    load = sf_bool(&mut v.lex.clone())?;
                }
                Role::Ignored(ty) => return check(&mut v.lex, ty),
                _ => {}
            }
            skip_value(&mut v.lex)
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

/// The file `name` holding the classic-encoded `text`: its version, from the header line;
/// its skipped values nest at most `depth` deep.
pub(crate) fn open<'a>(name: &'a str, text: &'a str, depth: usize) -> Result<File<'a>, SceneError> {
    let version = header(name, text)?;
    Ok(File {
        depth,
        name,
        text,
        version,
        encoding: Encoding::Classic,
        units: Units::BASE,
    })
}

/// The version a classic header line names.
fn header(name: &str, text: &str) -> Result<Version, SceneError> {
    let line = text.split(['\n', '\r']).next().unwrap_or("");
    let line = if line.starts_with('#') { line } else { "" };
    let mut words = line.split([' ', '\t']).filter(|w| !w.is_empty());
    let version = match (words.next(), words.next(), words.next()) {
        (Some("#VRML"), Some("V2.0"), Some("utf8")) => Some(Version::Vrml97),
        (Some("#VRML"), Some("V1.0"), _) => {
            let e = Detail::Vrml1;
            return Err(SceneError::at_origin(Origin::new(name, text, 0), e));
        }
        (Some("#X3D"), Some(v), Some("utf8")) => v.strip_prefix('V').and_then(Version::x3d),
        _ => None,
    };
    version.ok_or_else(|| SceneError::at_origin(Origin::new(name, text, 0), Detail::Header))
}
