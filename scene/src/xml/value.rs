//! A field value of the XML encoding as written (an attribute, or node content), and its
//! readers.

use crate::error::{Expected, FieldType, SceneError};
use crate::lex::{Kind, Lexer};
use crate::loader::Ctx;
use crate::values::check;

/// A field value: an attribute's (or a `field`'s or `fieldValue`'s `value`), or the child
/// elements of the `field` or `fieldValue` element at this offset (node fields).
#[derive(Clone)]
pub(super) enum Written<'a> {
    Attr(Lexer<'a>),
    Nodes(usize),
}

/// A field value to read, and the context its nodes are read in.
pub(super) struct Value<'a> {
    pub(super) written: Written<'a>,
    pub(super) ctx: Ctx<'a>,
}

impl<'a> Value<'a> {
    /// A lexer over the value (an empty one for node content, whose value is missing).
    pub(super) fn lexer(&self) -> Lexer<'a> {
        match &self.written {
            Written::Attr(lex) => lex.clone(),
            Written::Nodes(at) => Lexer::xml(self.ctx.file.name, self.ctx.file.text, *at..*at),
        }
    }

    /// Reads the value with `read`, which must take all of it.
    pub(super) fn read<T>(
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
    pub(super) fn check(&self, ty: FieldType) -> Result<(), SceneError> {
        match ty {
            FieldType::Any => Ok(()),
            _ => self.read(|lex| check(lex, ty)),
        }
    }
}
