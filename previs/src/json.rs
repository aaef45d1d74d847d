//! A little JSON writer: every string escaped (names and messages from files are hostile).

/// An object or an array being written.
pub struct Json {
    out: String,
    close: char,
    first: bool,
}

/// `s` as a JSON string literal: quotes, backslashes and every control character escaped, and
/// the line separators too (so the text is also a valid JavaScript literal).
pub fn string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 || c == '\u{2028}' || c == '\u{2029}' || c == '\u{7f}' => {
                out.push_str(&format!("\\u{:04x}", c as u32))
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A finite number, or `null`.
pub fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        "null".into()
    }
}

impl Json {
    pub fn object() -> Json {
        Json {
            out: "{".into(),
            close: '}',
            first: true,
        }
    }

    pub fn array() -> Json {
        Json {
            out: "[".into(),
            close: ']',
            first: true,
        }
    }

    fn comma(&mut self) {
        if !self.first {
            self.out.push(',');
        }
        self.first = false;
    }

    pub fn field_raw(&mut self, key: &str, raw: &str) {
        self.comma();
        self.out.push_str(&string(key));
        self.out.push(':');
        self.out.push_str(raw);
    }

    pub fn field_str(&mut self, key: &str, value: &str) {
        self.field_raw(key, &string(value));
    }

    pub fn field_num(&mut self, key: &str, value: f64) {
        self.field_raw(key, &number(value));
    }

    pub fn field_nums(&mut self, key: &str, values: &[f64]) {
        let mut a = Json::array();
        for v in values {
            a.push_raw(&number(*v));
        }
        self.field_raw(key, &a.finish());
    }

    pub fn push_raw(&mut self, raw: &str) {
        self.comma();
        self.out.push_str(raw);
    }

    pub fn push_str(&mut self, value: &str) {
        self.push_raw(&string(value));
    }

    pub fn finish(mut self) -> String {
        self.out.push(self.close);
        self.out
    }
}
