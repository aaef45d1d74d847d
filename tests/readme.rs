//! The README's tier-choice table quotes benches/mcu/results.csv (scene (b)): its cost and flash
//! columns must be the measured ones, formatted as benches/mcu/README.md formats them.

use std::collections::HashMap;

const README: &str = include_str!("../README.md");
const RESULTS: &str = include_str!("../benches/mcu/results.csv");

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
    let names = [
        ("`fast`", "fast"),
        ("`precise`", "precise"),
        ("`float::LibmLight`", "libm"),
        ("`float::MicromathLight`", "micromath"),
        ("naive f32 + libm (for comparison)", "naive f32 + libm"),
    ];
    for (shown, tier) in names {
        let row = README
            .lines()
            .find(|l| l.starts_with(&format!("| {shown} |")))
            .unwrap_or_else(|| panic!("README has no row {shown}"));
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        let (cycles, m4f, text) = &measured[tier];
        assert_eq!(
            (cells[5], cells[6], cells[7]),
            (cycles.as_str(), m4f.as_str(), text.as_str()),
            "README row {shown} against results.csv {tier},b"
        );
    }
}
