//! Tokens of the VRML97 classic encoding (ISO/IEC 14772-1 §5.1): words, strings and the four
//! brackets; whitespace, commas and `#` comments separate them.

use super::error::{Expected, Found, SceneError, SceneErrorKind};
use super::source::Origin;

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
            && matches!(self.text.as_bytes()[0], b'0'..=b'9' | b'+' | b'-' | b'.')
    }

    /// The token as an error's "found".
    pub fn found(&self) -> Found {
        match self.kind {
            Kind::End => Found::EndOfInput,
            _ => Found::text(self.text),
        }
    }
}

/// A cursor over one file's text.
#[derive(Clone, Debug)]
pub(crate) struct Lexer<'a> {
    file: &'a str,
    text: &'a str,
    pos: usize,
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
        Lexer { file, text, pos }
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
    pub fn error(&self, at: usize, kind: SceneErrorKind) -> SceneError {
        SceneError::at_origin(self.origin(at), kind)
    }

    /// An "expected …, found `token`" error at the token.
    pub fn unexpected(&self, expected: Expected, found: &Token<'_>) -> SceneError {
        self.error(
            found.start,
            SceneErrorKind::Unexpected {
                expected,
                found: found.found(),
            },
        )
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
        let bytes = self.text.as_bytes();
        loop {
            match bytes.get(self.pos) {
                Some(&b) if is_separator(b) => self.pos += 1,
                Some(b'#') => {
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
        let kind = match b {
            b'{' => Kind::OpenBrace,
            b'}' => Kind::CloseBrace,
            b'[' => Kind::OpenBracket,
            b']' => Kind::CloseBracket,
            b'"' => {
                let mut i = start + 1;
                loop {
                    match bytes.get(i) {
                        None => {
                            return Err(self.error(start, SceneErrorKind::UnterminatedString));
                        }
                        Some(b'\\') => i += 2,
                        Some(b'"') => break,
                        Some(_) => i += 1,
                    }
                }
                self.pos = i + 1;
                return Ok(self.token(Kind::Str, start));
            }
            b if b < 0x20 || b == 0x7f => {
                let found = Found::character(b as char);
                return Err(self.error(
                    start,
                    SceneErrorKind::Unexpected {
                        expected: Expected::Token,
                        found,
                    },
                ));
            }
            _ => {
                let mut i = start;
                while bytes.get(i).is_some_and(|&b| !ends_word(b)) {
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
            text: &self.text[start..self.pos],
            start,
        }
    }

    /// Skips a bracketed region whose opening token was just read, up to its matching closing
    /// token, checking that every bracket closes with its own kind.
    pub fn skip_balanced(&mut self, open: Token<'a>) -> Result<(), SceneError> {
        // One bit per open bracket: 1 for `{`, 0 for `[`.
        let mut stack: u128 = (open.kind == Kind::OpenBrace) as u128;
        let mut depth = 1u32;
        while depth > 0 {
            let t = self.next()?;
            match t.kind {
                Kind::OpenBrace | Kind::OpenBracket => {
                    if depth == u128::BITS {
                        return Err(self.error(
                            t.start,
                            SceneErrorKind::TooDeep {
                                limit: u128::BITS as usize,
                            },
                        ));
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
