//! README.md's figures are measured ones, quoted as benches/mcu/README.md formats them:
//!
//! - the tier table's cost and flash columns are benches/mcu/results.csv's scene (b), which
//!   `bash benches/mcu/run.sh` measures (and `--report-only` writes into both READMEs);
//! - its error column is the accuracy table in benches/mcu/README.md, the output of
//!   `cargo run --release --example accuracy`, which `.ci/run` compares with it;
//! - every byte count in its prose is a firmware's `.text` or flash in benches/mcu/firmware.csv,
//!   which `examples/firmware-*/run.sh` measure and write (`.ci/run` fails if they change it);
//! - the output steps, the limits and the Rust version it states are the crate's own.

use std::collections::HashMap;

const README: &str = include_str!("../README.md");
const RESULTS: &str = include_str!("../benches/mcu/results.csv");
const BENCH_README: &str = include_str!("../benches/mcu/README.md");
const FIRMWARE: &str = include_str!("../benches/mcu/firmware.csv");

/// The README's tier table rows and the names results.csv and the accuracy table give them.
const NAMES: [(&str, &str); 5] = [
    ("`fast`", "fast"),
    ("`precise`", "precise"),
    ("`float::LibmLight`", "libm"),
    ("`float::MicromathLight`", "micromath"),
    ("naive f32 + libm (for comparison)", "naive f32 + libm"),
];

/// The cells of the README table row named `shown`.
fn row<'a>(text: &'a str, shown: &str) -> Vec<&'a str> {
    text.lines()
        .find(|l| l.starts_with(&format!("| {shown} |")))
        .unwrap_or_else(|| panic!("no table row {shown}"))
        .split('|')
        .map(str::trim)
        .collect()
}

/// 1234.5 → "1 235": rounded half up, groups of three (readme.awk's format).
fn grouped(x: f64) -> String {
    let digits = format!("{}", (x + 0.5).floor() as i64);
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

#[test]
fn the_tier_table_quotes_the_measurements() {
    // tier → (M0 cycles, M4F instructions, ".text M0 / M4F") for scene (b).
    let mut measured = HashMap::new();
    for line in RESULTS.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f[1] == "b" && !f[5].is_empty() {
            let n = |i: usize| f[i].parse::<f64>().unwrap();
            let text = format!("{} / {}", grouped(n(5)), grouped(n(6)));
            measured.insert(f[0].to_string(), (grouped(n(3)), grouped(n(4)), text));
        }
    }
    for (shown, tier) in NAMES {
        let cells = row(README, shown);
        let (cycles, m4f, text) = &measured[tier];
        assert_eq!(
            (cells[5], cells[6], cells[7]),
            (cycles.as_str(), m4f.as_str(), text.as_str()),
            "README row {shown} against results.csv {tier},b"
        );
    }
}

#[test]
fn the_tier_table_quotes_the_accuracy_table() {
    // The accuracy example's table (benches/mcu/README.md): tier, points, max error inside, …;
    // a tier's column is the larger of its points' and its rows' figures.
    let header = "| tier or backend | points | max error inside |";
    let at = BENCH_README
        .find(header)
        .expect("benches/mcu/README.md has no accuracy table");
    let table = &BENCH_README[at..];
    for (shown, tier) in NAMES {
        let cells = row(README, shown);
        if tier.starts_with("naive") {
            assert_eq!(cells[4], "not checked", "README row {shown}");
            continue;
        }
        // A tier's rows (`, by rows`) count too: the larger of the two.
        let mut measured = row(table, tier)[3];
        let rows = format!("| {tier}, by rows |");
        if table.lines().any(|l| l.starts_with(&rows)) {
            let by_rows = row(table, &format!("{tier}, by rows"))[3];
            let value = |s: &str| s.parse::<f64>().unwrap();
            if value(by_rows) > value(measured) {
                measured = by_rows;
            }
        }
        assert_eq!(
            cells[4], measured,
            "README row {shown}: its max error inside the beam against benches/mcu/README.md's accuracy table"
        );
    }
}

/// The numbers in `text` that a word beginning with "bytes" follows within three words (a
/// number counting as one), as written: digits in groups of three separated by spaces
/// ("9 176"), so "9 176 and 9 340 bytes" gives both.
fn byte_counts(text: &str) -> Vec<String> {
    enum Token<'a> {
        Number(String),
        Word(&'a str),
    }
    let mut tokens: Vec<Token> = Vec::new();
    // Whether the last token is a number that a group of three may continue.
    let mut open = false;
    for word in text.split_whitespace() {
        let core = word.trim_start_matches('(');
        let digits = core.trim_end_matches([',', '.', ';', ':', ')']);
        if !digits.is_empty() && digits.chars().all(|c| c.is_ascii_digit()) {
            match tokens.last_mut() {
                Some(Token::Number(number)) if open && digits.len() == 3 && core == word => {
                    number.push(' ');
                    number.push_str(digits);
                }
                _ => tokens.push(Token::Number(digits.to_string())),
            }
            open = digits == core;
        } else {
            tokens.push(Token::Word(word));
            open = false;
        }
    }
    let mut counts = Vec::new();
    for (k, token) in tokens.iter().enumerate() {
        if let Token::Number(number) = token {
            let bytes = tokens[k + 1..].iter().take(3).any(|t| {
                matches!(t, Token::Word(w) if w.trim_start_matches(['(', '`']).starts_with("bytes"))
            });
            if bytes {
                counts.push(number.clone());
            }
        }
    }
    counts
}

/// The README outside its code blocks and tables.
fn prose(text: &str) -> String {
    let mut out = String::new();
    let mut code = false;
    for line in text.lines() {
        if line.starts_with("```") {
            code = !code;
        } else if !code && !line.starts_with('|') {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

#[test]
fn byte_counts_are_read_as_written() {
    assert_eq!(
        byte_counts("bake it into 9 176 and 9 340 bytes of flash (76 684 bytes of `.text`)"),
        ["9 176", "9 340", "76 684"]
    );
    assert_eq!(
        byte_counts("ISO/IEC 14772-1 §6.45, 16 KiB, a 5×5 map, 514 bytes"),
        ["514"]
    );
}

#[test]
fn the_byte_counts_are_the_firmwares_measured_ones() {
    let mut lines = FIRMWARE.lines();
    assert_eq!(lines.next(), Some("firmware,target,text,flash"));
    let mut measured = Vec::new();
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        let n = |i: usize| grouped(f[i].parse::<f64>().unwrap());
        measured.push((f[0].to_string(), n(2), n(3)));
    }
    assert!(!measured.is_empty(), "benches/mcu/firmware.csv has no rows");
    for count in byte_counts(&prose(README)) {
        assert!(
            measured
                .iter()
                .any(|(_, text, flash)| *text == count || *flash == count),
            "README.md quotes {count} bytes, which is no firmware's .text or flash in \
             benches/mcu/firmware.csv {measured:?}: quote a measured figure (run \
             examples/firmware-*/run.sh after a change), or none"
        );
    }
}

/// "2⁻¹⁶" → -16, "2²⁴" → 24: a power of two as the README writes it.
fn power_of_two(text: &str) -> i32 {
    let rest = text
        .strip_prefix('2')
        .unwrap_or_else(|| panic!("not a power of two: {text}"));
    let (mut sign, mut value) = (1, 0);
    for c in rest.chars() {
        match c {
            '⁻' => sign = -1,
            _ => value = value * 10 + "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|d| d == c).unwrap() as i32,
        }
    }
    sign * value
}

#[test]
fn the_readme_states_the_crates_constants() {
    use spotlight::{fast, float, precise, Evaluate};
    let steps = [
        ("`fast`", fast::Light::CONTRACT.output_step),
        ("`precise`", precise::Light::CONTRACT.output_step),
        ("`float::LibmLight`", float::LibmLight::CONTRACT.output_step),
        (
            "`float::MicromathLight`",
            float::MicromathLight::CONTRACT.output_step,
        ),
    ];
    for (shown, step) in steps {
        let cells = row(README, shown);
        assert_eq!(
            2f64.powi(power_of_two(cells[3])),
            step,
            "README row {shown}: output step q"
        );
    }
    // The text between `before` and the next `after`.
    let quoted = |before: &str, after: &str| {
        let start = README
            .find(before)
            .unwrap_or_else(|| panic!("README has no {before:?}"));
        let rest = &README[start + before.len()..];
        rest[..rest.find(after).unwrap()].trim().to_string()
    };
    let limit = quoted("condition number is above", "(`CONDITION_LIMIT`");
    assert_eq!(
        2f64.powi(power_of_two(&limit)),
        spotlight::CONDITION_LIMIT,
        "README: CONDITION_LIMIT"
    );
    let location = quoted("world location beyond ±", ".");
    assert_eq!(
        2f64.powi(power_of_two(&location)),
        spotlight::LOCATION_LIMIT,
        "README: LOCATION_LIMIT"
    );
    let manifest = include_str!("../Cargo.toml");
    let version = manifest
        .lines()
        .find_map(|l| l.strip_prefix("rust-version = "))
        .unwrap()
        .trim_matches('"');
    assert!(
        README.contains(&format!("Rust {version} or later")),
        "README states another Rust version than Cargo.toml's rust-version {version}"
    );
}
