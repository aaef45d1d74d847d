//! How long the map readers take on large maps: `cargo bench -p spotlight-bake --bench map`.
//!
//! Reads maps of 10⁴, 10⁵ and 10⁶ LEDs in both forms (JSON pretty-printed as mappers write it,
//! CSV with an index column and CRLF) with [`spotlight_bake::map::parse`], and prints the time of
//! each read (the best of a few). `SPOTLIGHT_BENCH_LEDS=10000,100000` picks the sizes,
//! `SPOTLIGHT_BENCH_FORMS=json` or `csv` one form, `SPOTLIGHT_BENCH_RUNS=1` one read each. A read is linear in the file: about ten
//! times longer at ten times the LEDs.

use spotlight_bake::map::parse;
use spotlight_bake::Unit;
use std::time::{Duration, Instant};

/// A JSON map of `n` LEDs, one `[x, y, z]` a line, in millimetres.
fn json(n: usize) -> String {
    let mut s = String::with_capacity(n * 32);
    s.push_str("[\n");
    for i in 0..n {
        let (x, y, z) = coordinates(i);
        s.push_str(&format!("  [{x}, {y}, {z}]"));
        s.push_str(if i + 1 < n { ",\n" } else { "\n" });
    }
    s.push_str("]\n");
    s
}

/// A CSV map of `n` LEDs with an index column and CRLF line ends, in millimetres.
fn csv(n: usize) -> String {
    let mut s = String::with_capacity(n * 32);
    s.push_str("index,x,y,z\r\n");
    for i in 0..n {
        let (x, y, z) = coordinates(i);
        s.push_str(&format!("{i},{x},{y},{z}\r\n"));
    }
    s
}

/// LED `i` of a 1000 × 1000 panel, 5 mm apart, 2.5 mm in front of the wall.
fn coordinates(i: usize) -> (f64, f64, f64) {
    let (row, column) = (i / 1000, i % 1000);
    (column as f64 * 5.0 - 2500.0, row as f64 * 5.0 - 2500.0, 2.5)
}

/// The best of `runs` reads of `text`.
fn time(text: &str, n: usize, runs: usize) -> Duration {
    (0..runs)
        .map(|_| {
            let start = Instant::now();
            let points = parse(text, Unit::Millimetre, 1.0).expect("a valid map");
            let elapsed = start.elapsed();
            assert_eq!(points.len(), n);
            elapsed
        })
        .min()
        .unwrap_or_default()
}

fn main() {
    let sizes: Vec<usize> = std::env::var("SPOTLIGHT_BENCH_LEDS")
        .unwrap_or_else(|_| "10000,100000,1000000".into())
        .split(',')
        .filter_map(|n| n.trim().parse().ok())
        .collect();
    let forms = std::env::var("SPOTLIGHT_BENCH_FORMS").unwrap_or_else(|_| "json,csv".into());
    println!("form  LEDs       bytes        time");
    for form in ["json", "csv"] {
        if !forms.split(',').any(|f| f.trim() == form) {
            continue;
        }
        for &n in &sizes {
            let text = if form == "json" { json(n) } else { csv(n) };
            // Fewer runs of the largest maps.
            let runs = std::env::var("SPOTLIGHT_BENCH_RUNS")
                .ok()
                .and_then(|r| r.parse().ok())
                .unwrap_or(if n >= 1_000_000 { 3 } else { 5 });
            let t = time(&text, n, runs);
            println!(
                "{form:<5} {n:<10} {:<12} {:.3} s",
                text.len(),
                t.as_secs_f64()
            );
        }
    }
}
