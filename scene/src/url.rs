//! Urls as files write them: their fragment (`file.wrl#Name`), and in the XML encoding the
//! entities to replace before the resolver sees them.

/// The longest url the loader decodes XML entities in before resolving it (a longer one is
/// resolved as written).
#[cfg(feature = "xml")]
pub(super) const URL_BUFFER: usize = 256;

/// The first `#` of `url` that is not part of a character reference: where its fragment starts.
pub(super) fn split_fragment(url: &str) -> (&str, &str) {
    let at = url
        .match_indices('#')
        .map(|(i, _)| i)
        .find(|&i| i == 0 || url.as_bytes().get(i - 1) != Some(&b'&'));
    match at {
        Some(i) => (url.get(..i).unwrap_or(url), url.get(i + 1..).unwrap_or("")),
        None => (url, ""),
    }
}

/// `text` with XML's five entities and its character references replaced, in `buffer`; `None`
/// if it does not fit.
#[cfg(feature = "xml")]
pub(super) fn decode_entities<'b>(text: &str, buffer: &'b mut [u8; URL_BUFFER]) -> Option<&'b str> {
    let mut len = 0;
    let mut rest = text;
    let mut put = |s: &str, len: &mut usize| {
        let end = *len + s.len();
        buffer.get_mut(*len..end)?.copy_from_slice(s.as_bytes());
        *len = end;
        Some(())
    };
    while let Some(amp) = rest.find('&') {
        put(rest.get(..amp)?, &mut len)?;
        let after = rest.get(amp + 1..)?;
        let entity = after
            .find(';')
            .filter(|&semi| semi <= 8)
            .and_then(|semi| Some((semi, entity(after.get(..semi)?)?)));
        match entity {
            Some((semi, c)) => {
                put(c.encode_utf8(&mut [0; 4]), &mut len)?;
                rest = after.get(semi + 1..)?;
            }
            None => {
                put("&", &mut len)?;
                rest = after;
            }
        }
    }
    put(rest, &mut len)?;
    core::str::from_utf8(buffer.get(..len)?).ok()
}

/// The character the entity `name` (between `&` and `;`) stands for.
#[cfg(feature = "xml")]
fn entity(name: &str) -> Option<char> {
    let code = match name {
        "quot" => return Some('"'),
        "amp" => return Some('&'),
        "lt" => return Some('<'),
        "gt" => return Some('>'),
        "apos" => return Some('\''),
        _ => name.strip_prefix('#')?,
    };
    let value = match code.strip_prefix(['x', 'X']) {
        Some(hex) => u32::from_str_radix(hex, 16).ok()?,
        None => code.parse().ok()?,
    };
    char::from_u32(value)
}

#[cfg(test)]
mod tests {
    use super::split_fragment;

    #[test]
    #[cfg(feature = "xml")]
    fn entities_are_replaced_in_urls() {
        use super::{decode_entities, URL_BUFFER};
        let mut buffer = [0; URL_BUFFER];
        for (written, decoded) in [
            ("a&amp;b.x3d", "a&b.x3d"),
            ("&lt;&gt;&apos;&quot;", "<>'\""),
            ("caf&#233;&#xE9;&#XE9;.wrl", "cafééé.wrl"),
            (
                "&unknown; & &#xZZ; &#1114112;",
                "&unknown; & &#xZZ; &#1114112;",
            ),
            ("no entity", "no entity"),
        ] {
            assert_eq!(decode_entities(written, &mut buffer), Some(decoded));
        }
        let long = "&amp;".repeat(URL_BUFFER + 1);
        assert_eq!(decode_entities(&long, &mut buffer), None);
    }

    #[test]
    fn a_fragment_starts_at_a_hash_outside_character_references() {
        assert_eq!(split_fragment("lib.x3d#Lamp"), ("lib.x3d", "Lamp"));
        assert_eq!(split_fragment("a&#38;b.x3d#P"), ("a&#38;b.x3d", "P"));
        assert_eq!(split_fragment("lib.x3d"), ("lib.x3d", ""));
        assert_eq!(split_fragment("#P"), ("", "P"));
    }
}
