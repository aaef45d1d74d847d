//! Tokens of the VRML97 classic encoding (ISO/IEC 14772-1 §5.1): words, strings and the four
//! brackets; whitespace, commas and `#` comments separate them.
//!
//! The same lexer reads the XML encoding's attribute values ([`Lexer::xml`]): bounded to the
//! value, without `#` comments, with a string quoted by `"` or by an entity for it (`&quot;`,
//! `&#34;`, `&#x22;`), so that one implementation of each field type reads both encodings.

use crate::error::{Detail, Expected, Found, SceneError};
use crate::source::Origin;

/// What a token is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    OpenBrace,
    CloseBrace,
    OpenBracket,
    CloseBracket,
    /// A quoted string, quotes included.
    Str,
    /// A maximal run of other characters: a name, keyword or number.
    Word,
    /// The end of the input.
    End,
}

/// A token and where it starts (a byte offset into the input).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Token<'a> {
    pub kind: Kind,
    pub text: &'a str,
    pub start: usize,
}

impl Token<'_> {
    /// Whether this is the word `w`.
    pub fn is(&self, w: &str) -> bool {
        self.kind == Kind::Word && self.text == w
    }

    /// Whether this word can start a number (`+`, `-`, `.` or a digit).
    pub fn is_numeric(&self) -> bool {
        self.kind == Kind::Word
            && matches!(
                self.text.as_bytes().first(),
                Some(b'0'..=b'9' | b'+' | b'-' | b'.')
            )
    }

    /// The token as an error's "found".
    pub fn found(&self) -> Found {
        match self.kind {
            Kind::End => Found::EndOfInput,
            _ => Found::text(self.text),
        }
    }
}

/// A cursor over one file's text, or over one XML attribute value in it.
#[derive(Clone, Debug)]
pub(crate) struct Lexer<'a> {
    file: &'a str,
    text: &'a str,
    pos: usize,
    /// Where the input ends for this lexer (the text's end, or an attribute value's).
    end: usize,
    /// Whether this is an XML attribute value.
    xml: bool,
    /// How deep [`skip_balanced`](Self::skip_balanced) follows brackets.
    depth: usize,
}

/// How many brackets [`Lexer::skip_balanced`] follows in one frame (one bit each); deeper
/// brackets are followed by a frame per this many.
const BRACKETS: u32 = u128::BITS;

/// How an XML attribute value may write a string's quote: as itself, or as an entity.
const XML_QUOTES: [&str; 5] = ["\"", "&quot;", "&#34;", "&#x22;", "&#X22;"];

/// The length of the XML quote written at the start of `bytes`, if one is.
fn xml_quote(bytes: &[u8]) -> Option<usize> {
    XML_QUOTES
        .iter()
        .find(|q| bytes.starts_with(q.as_bytes()))
        .map(|q| q.len())
}

/// A string token's contents, between its quotes (escapes and entities as written).
pub(crate) fn string_contents(text: &str) -> &str {
    let inner = XML_QUOTES
        .iter()
        .find_map(|q| text.strip_prefix(q))
        .unwrap_or(text);
    XML_QUOTES
        .iter()
        .find_map(|q| inner.strip_suffix(q))
        .unwrap_or(inner)
}

/// Whitespace in the classic encoding: space, tab, CR, LF and the comma.
const fn is_separator(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r' | b'\n' | b',')
}

/// Bytes that end a word.
const fn ends_word(b: u8) -> bool {
    is_separator(b) || matches!(b, b'#' | b'"' | b'{' | b'}' | b'[' | b']') || b < 0x20 || b == 0x7f
}

impl<'a> Lexer<'a> {
    /// A lexer over `text`, the file named `file`, starting at byte `pos` (a token boundary).
    pub fn at(file: &'a str, text: &'a str, pos: usize) -> Self {
        Lexer {
            file,
            text,
            pos,
            end: text.len(),
            xml: false,
            depth: crate::limits::MAX_DEPTH,
        }
    }

    /// This lexer, its skipped values nesting at most `depth` brackets deep.
    pub fn nesting(self, depth: usize) -> Self {
        Lexer { depth, ..self }
    }

    /// A lexer over the XML attribute value at `range` of `text`, the file named `file`: its
    /// end is the value's end, and strings may be quoted by `&quot;`.
    #[cfg(feature = "xml")]
    pub fn xml(file: &'a str, text: &'a str, range: core::ops::Range<usize>) -> Self {
        let end = range.end.min(text.len());
        Lexer {
            file,
            text,
            pos: range.start.min(end),
            end,
            xml: true,
            depth: crate::limits::MAX_DEPTH,
        }
    }

    /// Whether this lexer reads an XML attribute value (whose booleans are `true` and `false`,
    /// and whose lists have no brackets).
    pub fn is_xml(&self) -> bool {
        self.xml
    }

    /// The rest of the input, without surrounding whitespace, consumed (an XML attribute's
    /// unquoted string).
    pub fn rest(&mut self) -> &'a str {
        let rest = self.text.get(self.pos..self.end).unwrap_or("");
        self.pos = self.end;
        rest.trim()
    }

    /// Byte offset `at` of this file as an [`Origin`].
    pub fn origin(&self, at: usize) -> Origin<'a> {
        Origin::new(self.file, self.text, at)
    }

    /// The byte offset of the next unread character.
    pub fn pos(&self) -> usize {
        self.pos
    }

    /// An error at byte offset `at`.
    pub fn error(&self, at: usize, kind: Detail) -> SceneError {
        SceneError::at_origin(self.origin(at), kind)
    }

    /// An "expected …, found `token`" error at the token.
    pub fn unexpected(&self, expected: Expected, found: &Token<'_>) -> SceneError {
        let at = found.start;
        let found = match found.kind {
            Kind::End if self.xml => Found::EndOfValue,
            _ => found.found(),
        };
        self.error(at, Detail::Unexpected { expected, found })
    }

    /// The next token without consuming it.
    pub fn peek(&self) -> Result<Token<'a>, SceneError> {
        self.clone().next()
    }

    /// The next token, which must be a word; `expected` names it in the error otherwise.
    pub fn word(&mut self, expected: Expected) -> Result<Token<'a>, SceneError> {
        let t = self.next()?;
        if t.kind == Kind::Word {
            Ok(t)
        } else {
            Err(self.unexpected(expected, &t))
        }
    }

    /// Consumes the next token, which must be of `kind`.
    pub fn expect(&mut self, kind: Kind, expected: Expected) -> Result<Token<'a>, SceneError> {
        let t = self.next()?;
        if t.kind == kind {
            Ok(t)
        } else {
            Err(self.unexpected(expected, &t))
        }
    }

    /// The next token.
    pub fn next(&mut self) -> Result<Token<'a>, SceneError> {
        let all = self.text.as_bytes();
        let bytes = all.get(..self.end).unwrap_or(all);
        loop {
            match bytes.get(self.pos) {
                Some(&b) if is_separator(b) => self.pos += 1,
                Some(b'#') if !self.xml => {
                    while !matches!(bytes.get(self.pos), None | Some(b'\n' | b'\r')) {
                        self.pos += 1;
                    }
                }
                _ => break,
            }
        }
        let start = self.pos;
        let Some(&b) = bytes.get(start) else {
            return Ok(Token {
                kind: Kind::End,
                text: "",
                start,
            });
        };
        // The length of a string quote at `i`, if one is there.
        let quote = |i: usize| {
            let rest = bytes.get(i..).unwrap_or(&[]);
            match rest.first() {
                _ if self.xml => xml_quote(rest),
                Some(b'"') => Some(1),
                _ => None,
            }
        };
        if let Some(open) = quote(start) {
            let mut i = start + open;
            loop {
                match bytes.get(i) {
                    None => {
                        return Err(self.error(start, Detail::UnterminatedString));
                    }
                    Some(b'\\') => i += 1 + quote(i + 1).unwrap_or(1),
                    Some(_) => match quote(i) {
                        Some(close) => {
                            self.pos = i + close;
                            return Ok(self.token(Kind::Str, start));
                        }
                        None => i += 1,
                    },
                }
            }
        }
        let kind = match b {
            b'{' => Kind::OpenBrace,
            b'}' => Kind::CloseBrace,
            b'[' => Kind::OpenBracket,
            b']' => Kind::CloseBracket,
            b if b < 0x20 || b == 0x7f => {
                let found = Found::character(b as char);
                return Err(self.error(
                    start,
                    Detail::Unexpected {
                        expected: Expected::Token,
                        found,
                    },
                ));
            }
            _ => {
                let mut i = start;
                while bytes
                    .get(i)
                    .is_some_and(|&b| !ends_word(b) || (self.xml && b == b'#'))
                    && (i == start || quote(i).is_none())
                {
                    i += 1;
                }
                self.pos = i;
                return Ok(self.token(Kind::Word, start));
            }
        };
        self.pos = start + 1;
        Ok(self.token(kind, start))
    }

    fn token(&self, kind: Kind, start: usize) -> Token<'a> {
        Token {
            kind,
            text: self.text.get(start..self.pos).unwrap_or(""),
            start,
        }
    }

    /// Skips a bracketed region whose opening token was just read, up to its matching closing
    /// token, checking that every bracket closes with its own kind. Brackets may nest as deep
    /// as the lexer's [`nesting`](Self::nesting) or 128, whichever is more.
    pub fn skip_balanced(&mut self, open: Token<'a>) -> Result<(), SceneError> {
        let limit = self.depth.max(BRACKETS as usize);
        self.skip_from(open, 0, limit)
    }

    /// [`skip_balanced`](Self::skip_balanced) from `open`, inside `outer` brackets: up to
    /// [`BRACKETS`] levels in this frame, each further [`BRACKETS`] in a frame of their own (so
    /// the stack grows by one small frame per 128 levels), `limit` levels in all.
    fn skip_from(&mut self, open: Token<'a>, outer: usize, limit: usize) -> Result<(), SceneError> {
        // One bit per open bracket: 1 for `{`, 0 for `[`.
        let mut stack: u128 = (open.kind == Kind::OpenBrace) as u128;
        let mut depth = 1u32;
        while depth > 0 {
            let t = self.next()?;
            match t.kind {
                Kind::OpenBrace | Kind::OpenBracket => {
                    let level = outer + depth as usize;
                    if level >= limit {
                        return Err(self.error(t.start, Detail::TooDeep { limit }));
                    }
                    if depth == BRACKETS {
                        self.skip_from(t, level, limit)?;
                        continue;
                    }
                    stack = (stack << 1) | (t.kind == Kind::OpenBrace) as u128;
                    depth += 1;
                }
                Kind::CloseBrace | Kind::CloseBracket => {
                    let brace = stack & 1 == 1;
                    if brace != (t.kind == Kind::CloseBrace) {
                        let expected = if brace {
                            Expected::CloseBrace
                        } else {
                            Expected::CloseBracket
                        };
                        return Err(self.unexpected(expected, &t));
                    }
                    stack >>= 1;
                    depth -= 1;
                }
                Kind::End => {
                    let expected = if stack & 1 == 1 {
                        Expected::CloseBrace
                    } else {
                        Expected::CloseBracket
                    };
                    return Err(self.unexpected(expected, &t));
                }
                Kind::Str | Kind::Word => {}
            }
        }
        Ok(())
    }
}
