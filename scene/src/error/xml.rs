//! What makes an XML document malformed, and its message.

use super::excerpt::Found;
use core::fmt;
use spotlight::__message as message;

/// What makes an XML document malformed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum XmlError {
    /// Not well-formed: in `construct`, `problem`, at the character `found`.
    Malformed {
        /// What was being read.
        construct: XmlConstruct,
        /// What is wrong with it.
        problem: XmlProblem,
        /// The character there, or the end of the input.
        found: Found,
    },
    /// A close tag naming another element than the one open (the position is the close tag's).
    Mismatched {
        /// The open element's name.
        open: Found,
        /// The name the close tag gives.
        close: Found,
    },
    /// The input ends inside an element.
    Unclosed {
        /// The open element's name.
        open: Found,
    },
}

/// The XML construct a malformed document breaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum XmlConstruct {
    /// `<?xml version="1.0"?>`.
    Declaration,
    /// `<!-- … -->`.
    Comment,
    /// `<?target …?>`.
    ProcessingInstruction,
    /// `<!DOCTYPE …>`.
    Doctype,
    /// `<!ENTITY …>` in a DOCTYPE.
    EntityDeclaration,
    /// A start or close tag.
    Element,
    /// An attribute, `name="value"`.
    Attribute,
    /// `<![CDATA[ … ]]>`.
    Cdata,
    /// Text between elements.
    Text,
    /// Markup that starts no XML construct (`<!` alone, a second root element, text after it).
    Markup,
}

/// What is wrong in a malformed XML construct.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum XmlProblem {
    /// The input ends inside it.
    End,
    /// A name (of an element, an attribute, a target) is not an XML name.
    Name,
    /// A character that XML does not allow.
    Character,
    /// Another character was expected: this one.
    Expected(u8),
    /// Another character was expected: one of these.
    ExpectedOneOf(&'static [u8]),
    /// A quote (`"` or `'`) was expected.
    Quote,
    /// Whitespace was expected.
    Space,
    /// This text was expected.
    Text(&'static str),
    /// A malformed entity or character reference.
    Reference,
    /// A malformed external id (`SYSTEM` or `PUBLIC` and their literals).
    ExternalId,
    /// `--` inside a comment.
    DoubleHyphen,
    /// A comment ending in `-`.
    CommentEnd,
    /// `]]>` in text.
    CdataEnd,
    /// Nothing that can stand here.
    Unknown,
}

message!(XmlConstruct, |construct, f| {
    match construct {
        XmlConstruct::Declaration => out!(f, "the XML declaration"),
        XmlConstruct::Comment => out!(f, "a comment"),
        XmlConstruct::ProcessingInstruction => out!(f, "a processing instruction"),
        XmlConstruct::Doctype => out!(f, "the DOCTYPE"),
        XmlConstruct::EntityDeclaration => out!(f, "an entity declaration"),
        XmlConstruct::Element => out!(f, "a tag"),
        XmlConstruct::Attribute => out!(f, "an attribute"),
        XmlConstruct::Cdata => out!(f, "a CDATA section"),
        XmlConstruct::Text => out!(f, "text"),
        XmlConstruct::Markup => out!(f, "markup"),
    }
});

/// An ASCII byte the tokenizer names, escaped as Rust escapes a `char` (`\"`, `\'`).
#[derive(Clone, Copy)]
struct Ascii(u8);

impl fmt::Display for Ascii {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&char::from(self.0).escape_default(), f)
    }
}

#[cfg(feature = "defmt")]
impl defmt::Format for Ascii {
    fn format(&self, f: defmt::Formatter<'_>) {
        for c in char::from(self.0).escape_default() {
            defmt::write!(f, "{=char}", c);
        }
    }
}

message!(XmlProblem, |problem, f| {
    match problem {
        XmlProblem::End => out!(f, "it is not finished"),
        XmlProblem::Name => out!(f, "expected an XML name"),
        XmlProblem::Character => out!(f, "a character XML does not allow"),
        XmlProblem::Expected(b) => out!(f, "expected `{}`", Ascii(*b)),
        XmlProblem::ExpectedOneOf(bytes) => {
            out!(f, "expected ");
            for (i, &b) in bytes.iter().enumerate() {
                let separator = match i {
                    0 => "",
                    _ if i + 1 == bytes.len() => " or ",
                    _ => ", ",
                };
                out!(f, "{}`{}`", separator, Ascii(b));
            }
        }
        XmlProblem::Quote => out!(f, "expected a quote (`\"` or `'`)"),
        XmlProblem::Space => out!(f, "expected whitespace"),
        XmlProblem::Text(t) => out!(f, "expected `{}`", t),
        XmlProblem::Reference => out!(f, "a malformed entity or character reference"),
        XmlProblem::ExternalId => out!(f, "a malformed SYSTEM or PUBLIC id"),
        XmlProblem::DoubleHyphen => out!(f, "`--` inside it"),
        XmlProblem::CommentEnd => out!(f, "it ends in `-`"),
        XmlProblem::CdataEnd => out!(f, "`]]>` inside it"),
        XmlProblem::Unknown => out!(f, "nothing can start here"),
    }
});

message!(XmlError, |e, f| {
    match e {
        XmlError::Malformed {
            construct,
            problem,
            found,
        } => out!(
            f,
            "malformed XML in {}: {}, found {}",
            construct,
            problem,
            found
        ),
        XmlError::Mismatched { open, close } => out!(
            f,
            "malformed XML: the close tag {} does not close the element {}",
            close,
            open
        ),
        XmlError::Unclosed { open } => out!(
            f,
            "malformed XML: the input ends inside the element {}",
            open
        ),
    }
});
