//! The `xmlparser` tokenizer, wrapped: a cursor over one file's elements and attributes, with
//! the tokenizer's errors (malformed, stray and unclosed markup) given as the loader's, at byte
//! offsets into the text.

use crate::error::{Detail, Expected, Found, SceneError, XmlConstruct, XmlError, XmlProblem};
use crate::file::File;
use crate::lex::Lexer;
use crate::source::Origin;
use heapless::Vec;
use xmlparser::{ElementEnd, StrSpan, TextPos, Token, Tokenizer};

/// How deep elements that are skipped (not read as nodes) may nest, as deep as the classic
/// encoding's skipped brackets.
const SKIP_DEPTH: usize = 128;

/// A byte range of the file's text (an attribute value).
#[derive(Clone, Copy)]
pub(super) struct Span {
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

    pub(super) fn text<'a>(&self, text: &'a str) -> &'a str {
        text.get(self.start as usize..self.end as usize)
            .unwrap_or("")
    }

    pub(super) fn start(&self) -> usize {
        self.start as usize
    }
}

/// An attribute as read.
#[derive(Clone, Copy)]
pub(super) struct Attr<'a> {
    pub(super) name: &'a str,
    /// Whether the name has a namespace prefix (`xmlns:xsd`, `xsd:noNamespaceSchemaLocation`).
    pub(super) prefixed: bool,
    /// Where the attribute starts.
    pub(super) at: usize,
    pub(super) value: &'a str,
    pub(super) span: Span,
}

/// An element's start tag, read.
#[derive(Clone)]
pub(super) struct Element<'a> {
    pub(super) name: &'a str,
    /// Where its `<` is.
    pub(super) at: usize,
    /// After its name, to read its attributes again.
    attrs: Tokenizer<'a>,
    /// Whether content and a close tag follow (`>`, not `/>`).
    pub(super) open: bool,
    pub(super) def: Option<Span>,
    pub(super) use_: Option<Span>,
    pub(super) container: Option<Span>,
}

/// What follows in an element's content.
pub(super) enum Item<'a> {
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
pub(super) struct Cursor<'a> {
    pub(super) file: File<'a>,
    tok: Tokenizer<'a>,
}

pub(super) fn origin<'a>(file: &File<'a>, at: usize) -> Origin<'a> {
    Origin::new(file.name, file.text, at)
}

pub(super) fn error(file: &File<'_>, at: usize, kind: Detail) -> SceneError {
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
    error(file, at, Detail::Xml(e))
}

/// What cannot stand where it is (a token the tokenizer gives only inside a start tag).
pub(super) fn stray(file: &File<'_>, at: usize) -> SceneError {
    let found = match file.text.get(at..).and_then(|rest| rest.chars().next()) {
        Some(c) => Found::character(c),
        None => Found::EndOfInput,
    };
    let e = XmlError::Malformed {
        construct: XmlConstruct::Markup,
        problem: XmlProblem::Unknown,
        found,
    };
    error(file, at, Detail::Xml(e))
}

/// The input ends inside the element `open`.
fn unclosed(file: &File<'_>, open: &str) -> SceneError {
    let e = XmlError::Unclosed {
        open: Found::text(open),
    };
    error(file, file.text.len(), Detail::Xml(e))
}

impl<'a> Cursor<'a> {
    /// At the start of `file`, a document.
    pub(super) fn document(file: File<'a>) -> Self {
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
    pub(super) fn element_at(
        file: File<'a>,
        at: usize,
    ) -> Result<Option<(Self, Element<'a>)>, SceneError> {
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
    pub(super) fn next(&mut self) -> Result<Item<'a>, SceneError> {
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
                Err(error(&self.file, self.file.text.len(), Detail::Xml(e)))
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
    pub(super) fn attributes(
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
    pub(super) fn attribute(
        &self,
        el: &Element<'a>,
        name: &str,
    ) -> Result<Option<Attr<'a>>, SceneError> {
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
    pub(super) fn required(
        &self,
        el: &Element<'a>,
        name: &'static str,
    ) -> Result<Attr<'a>, SceneError> {
        self.attribute(el, name)?.ok_or_else(|| {
            let kind = Detail::Unexpected {
                expected: Expected::Attribute(name),
                found: Found::text(el.name),
            };
            error(&self.file, el.at, kind)
        })
    }

    /// A lexer over the value of `a`.
    pub(super) fn lexer(&self, a: &Attr<'a>) -> Lexer<'a> {
        Lexer::xml(
            self.file.name,
            self.file.text,
            a.span.start()..a.span.end as usize,
        )
    }

    pub(super) fn origin(&self, at: usize) -> Origin<'a> {
        origin(&self.file, at)
    }
}

/// Gives each child element of `parent` to `each`, which reads it whole, up to `parent`'s close
/// tag.
pub(super) fn children<'a>(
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
                return Err(error(&cur.file, at, Detail::Xml(e)));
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
/// Elements may nest as deep as the file's [`depth`](File::depth) or [`SKIP_DEPTH`], whichever
/// is more.
pub(super) fn skip<'a>(cur: &mut Cursor<'a>, el: &Element<'a>) -> Result<(), SceneError> {
    let limit = cur.file.depth.max(SKIP_DEPTH);
    skip_from(cur, el, 0, limit)
}

/// [`skip`] from `el`, inside `outer` skipped elements: up to [`SKIP_DEPTH`] levels in this
/// frame, each further [`SKIP_DEPTH`] in a frame of their own, `limit` levels in all.
fn skip_from<'a>(
    cur: &mut Cursor<'a>,
    el: &Element<'a>,
    outer: usize,
    limit: usize,
) -> Result<(), SceneError> {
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
                let level = outer + open.len();
                if level >= limit {
                    let kind = Detail::TooDeep { limit };
                    return Err(error(&cur.file, child.at, kind));
                }
                if open.is_full() {
                    skip_from(cur, &child, level, limit)?;
                } else {
                    let _ = open.push(child.at as u32);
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
                return Err(error(&cur.file, at, Detail::Xml(e)));
            }
            Item::End => return Err(unclosed(&cur.file, name)),
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::offset;
    use xmlparser::TextPos;

    #[test]
    fn tokenizer_positions_become_byte_offsets() {
        let text = "ab\nçd\n";
        assert_eq!(offset(text, TextPos::new(1, 1)), 0);
        assert_eq!(offset(text, TextPos::new(2, 2)), 5);
        assert_eq!(offset(text, TextPos::new(3, 1)), text.len());
        assert_eq!(offset(text, TextPos::new(9, 9)), text.len());
        assert_eq!(offset(text, TextPos::new(2, 99)), text.len());
    }
}
