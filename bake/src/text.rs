//! Text from files made safe to print: for cargo, which reads its build script's output a line
//! at a time, for the generated source's comments, and for error messages; and a light
//! described so.

use spotlight_scene::{PlacedLight, Positions};
use std::fmt::Write as _;

/// Whether `c` is shown escaped: control characters (C0, DEL, C1: line feeds, carriage returns,
/// terminal escape sequences), the Unicode line and paragraph separators, and the bidirectional
/// overrides and isolates (which rustc refuses in comments and which reorder a terminal's line).
pub(crate) fn is_hidden(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{2028}' | '\u{2029}' | '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}'
                | '\u{2066}'..='\u{2069}' | '\u{feff}'
        )
}

/// Appends `c` to `out`, escaped if it is [hidden](is_hidden): `\n`, `\r`, `\t`, else
/// `\u{…}` (a backslash is kept as written).
fn push_escaped(out: &mut String, c: char) {
    match c {
        '\n' => out.push_str("\\n"),
        '\r' => out.push_str("\\r"),
        '\t' => out.push_str("\\t"),
        c if is_hidden(c) => {
            let _ = write!(out, "\\u{{{:x}}}", u32::from(c));
        }
        c => out.push(c),
    }
}

/// `s` on one line, every [hidden](is_hidden) character escaped: what a `cargo:` line or a
/// comment of generated source may hold.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        push_escaped(&mut out, c);
    }
    out
}

/// Whether `s` holds no [hidden](is_hidden) character.
pub(crate) fn is_plain(s: &str) -> bool {
    !s.chars().any(is_hidden)
}

/// The most characters of an [`excerpt`].
pub(crate) const EXCERPT: usize = 80;

/// `s` escaped and cut to about `limit` characters: if it is longer, its start and its end
/// around `…`, and its length (`1234567890…7890 (1000000 characters)`). Only the start and the
/// end are read beyond the count, so a 40 MB line costs one pass.
pub(crate) fn excerpt_to(s: &str, limit: usize) -> String {
    let mut out = String::new();
    let mut shown = 0;
    for (i, c) in s.char_indices() {
        let before = out.len();
        push_escaped(&mut out, c);
        shown += out[before..].chars().count();
        if shown > limit {
            // Too long: the start, `…`, the end and the length.
            let total = s.chars().count();
            let head_limit = limit.saturating_mul(3) / 4;
            let tail_limit = limit.saturating_sub(head_limit).saturating_sub(1).min(16);
            let mut head = String::new();
            for c in s[..i].chars() {
                push_escaped(&mut head, c);
                if head.chars().count() >= head_limit {
                    break;
                }
            }
            let mut tail: Vec<String> = Vec::new();
            let mut tail_len = 0;
            for c in s.chars().rev() {
                let mut one = String::new();
                push_escaped(&mut one, c);
                tail_len += one.chars().count();
                if tail_len > tail_limit {
                    break;
                }
                tail.push(one);
            }
            let tail: String = tail.into_iter().rev().collect();
            return format!("{head}…{tail} ({total} characters)");
        }
    }
    out
}

/// [`excerpt_to`] [`EXCERPT`] characters.
pub(crate) fn excerpt(s: &str) -> String {
    excerpt_to(s, EXCERPT)
}

/// A light's description for comments and panics: `SpotLight Name at file:line:column`, and
/// what placed it, on one line (its control characters [escaped](escape)).
pub(crate) fn describe(placed: &PlacedLight<'_>, positions: &Positions) -> String {
    let mut s = String::from("SpotLight");
    if let Some(name) = placed.name {
        s += " ";
        s += &escape(name);
    }
    let origin = positions.origin(&placed.origin).to_string();
    let _ = write!(s, " at {}", escape(&origin));
    if !placed.chain.steps().is_empty() {
        let chain = positions.chain(&placed.chain).to_string();
        let _ = write!(s, ", placed by {}", escape(&chain));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_what_ends_or_rewrites_a_line() {
        assert_eq!(
            escape("a\nb\rc\td\u{1b}[31me\u{85}f\u{2028}g\u{202e}h\\n"),
            "a\\nb\\rc\\td\\u{1b}[31me\\u{85}f\\u{2028}g\\u{202e}h\\n"
        );
        assert!(is_plain("plain: ü, *, /, \"quotes\""));
        assert!(!is_plain("a\rb"));
    }

    #[test]
    fn excerpts_are_bounded() {
        assert_eq!(excerpt("short"), "short");
        let exact = "x".repeat(EXCERPT);
        assert_eq!(excerpt(&exact), exact);
        let digits = "1".repeat(1_000_000) + "2";
        let e = excerpt(&digits);
        assert!(e.ends_with("12 (1000001 characters)"), "{e}");
        assert!(e.chars().count() < EXCERPT + 30, "{e}");
        let controls = "\r".repeat(10_000);
        let e = excerpt(&controls);
        assert!(is_plain(&e) && e.chars().count() < EXCERPT + 30, "{e}");
        assert!(
            e.starts_with("\\r\\r") && e.contains("(10000 characters)"),
            "{e}"
        );
    }
    /// A shortened excerpt keeps exactly the last `min(16, …)` characters after the `…`.
    #[test]
    fn excerpts_keep_their_tail_exactly() {
        let s: String = (0..200u32)
            .map(|i| char::from_u32(0x100 + i).unwrap_or('?'))
            .collect();
        for limit in [8, 20, 80] {
            let e = excerpt_to(&s, limit);
            let head = limit * 3 / 4;
            let tail = (limit - head - 1).min(16);
            let want_tail: String = s.chars().skip(200 - tail).collect();
            let want = format!("…{want_tail} (200 characters)");
            assert!(e.ends_with(&want), "{limit}: {e}");
            assert_eq!(
                e.chars().count(),
                head + want.chars().count(),
                "{limit}: {e}"
            );
        }
    }

    /// A light's description names what placed it only when something did.
    #[test]
    fn descriptions_name_the_instance_chain() {
        let text =
            "#VRML V2.0 utf8\nPROTO Lamp [] { SpotLight {} }\nDEF P1 Lamp {}\nDEF B SpotLight {}\n";
        let scene = spotlight_scene::VecScene::<'_, 4>::load(text).expect("loads");
        let positions = Positions::new();
        let lights = scene.lights();
        assert_eq!(
            describe(&lights[0], &positions),
            "SpotLight P1 at 2:17, placed by PROTO Lamp DEF P1 at 3:8"
        );
        assert_eq!(describe(&lights[1], &positions), "SpotLight B at 4:7");
    }
}
