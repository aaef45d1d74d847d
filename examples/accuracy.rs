//! The accuracy report: every tier and float backend over the dense sweep of the spec's extremes
//! (19 lights; angles densest in the ramp and at both edges; distances from 10⁻⁴ to beyond the
//! radius), against the f64 reference.
//!
//! ```text
//! cargo run --release --example accuracy [-- --out FILE.svg]
//! ```
//!
//! Prints, per tier and backend (and the tiers' rows, `Light::along` over chords of each cone
//! and its axis): the largest |error| inside the beam (more than 0.03 rad from a
//! hard edge and 7 % from the radius, one yardstick for all), where it occurred, and in output
//! steps; the RMS error over every point (edges included, where each tier's angle tolerance
//! flips points); the largest angle perturbation any point needed to be admitted (with the
//! contract's distance tolerance) and where; and the contract violations (0). Then draws the
//! largest error inside against the Cortex-M0 cycles per evaluation of scene (b) that
//! `bash benches/mcu/run.sh` measured (`benches/mcu/results.csv`), as an SVG (default
//! `doc/accuracy.svg`).

use spotlight::float::{LibmLight, MicromathLight};
use spotlight::{fast, precise, Evaluate, Tier};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use testkit::sweep::{row_sweep, sweep, Worst};

/// One measured tier or backend.
struct Row {
    name: &'static str,
    q: f64,
    worst: Worst,
}

fn measure<E: Evaluate>() -> Row {
    Row {
        name: E::NAME,
        q: E::CONTRACT.output_step,
        worst: sweep::<E>(),
    }
}

/// A tier's rows over the sweep's lights (`Light::along`), named `name`.
fn measure_rows<T: Tier>(name: &'static str) -> Row {
    Row {
        name,
        q: T::CONTRACT.output_step,
        worst: row_sweep::<T>(),
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = match args.as_slice() {
        [] => PathBuf::from("doc/accuracy.svg"),
        [flag, file] if flag == "--out" => PathBuf::from(file),
        _ => return Err("usage: accuracy [--out FILE.svg]".into()),
    };
    let rows = [
        measure::<fast::Light>(),
        measure_rows::<fast::Fast>("fast, by rows"),
        measure::<precise::Light>(),
        measure_rows::<precise::Precise>("precise, by rows"),
        measure::<LibmLight>(),
        measure::<MicromathLight>(),
    ];
    println!(
        "| tier or backend | points | max error inside | where | in q | RMS error | \
         largest angle perturbation needed | where | violations |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let or_dash = |s: &str| {
        if s.is_empty() {
            "-".to_string()
        } else {
            s.to_string()
        }
    };
    for r in &rows {
        let w = &r.worst;
        println!(
            "| {} | {} | {:.2e} | {} | {:.2} | {:.2e} | {:.2e} rad | {} | {} |",
            r.name,
            w.points,
            w.interior_error,
            or_dash(&w.interior_where),
            w.interior_error / r.q,
            w.rms(),
            w.angle_needed,
            or_dash(&w.angle_where),
            w.violations
        );
    }
    let costs = costs();
    if costs.is_empty() {
        println!("\nno benches/mcu/results.csv: run `bash benches/mcu/run.sh` for the cost axis");
        return Ok(());
    }
    let points: Vec<(&str, f64, f64)> = rows
        .iter()
        .filter_map(|r| {
            costs
                .get(r.name)
                .map(|&c| (r.name, c, r.worst.interior_error))
        })
        .collect();
    std::fs::write(&out, plot(&points))?;
    println!(
        "\nwrote {} (largest error inside against M0 cycles per evaluation, scene (b))",
        out.display()
    );
    Ok(())
}

/// Estimated Cortex-M0 cycles per evaluation of scene (b), by tier or backend, from the CSV that
/// `benches/mcu/run.sh` writes.
fn costs() -> HashMap<String, f64> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/mcu/results.csv");
    let Ok(text) = std::fs::read_to_string(path) else {
        return HashMap::new();
    };
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name);
    let (Some(tier), Some(scene), Some(cycles)) = (col("tier"), col("scene"), col("m0_cycles"))
    else {
        return HashMap::new();
    };
    lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|f| f.get(scene) == Some(&"b"))
        .filter_map(|f| Some((f.get(tier)?.to_string(), f.get(cycles)?.parse().ok()?)))
        .collect()
}

/// A log–log scatter of (name, cost, error) as SVG.
fn plot(points: &[(&str, f64, f64)]) -> String {
    let (w, h, margin) = (640.0, 400.0, 70.0);
    let decades = |values: &mut dyn Iterator<Item = f64>| {
        let v: Vec<f64> = values.collect();
        let lo = v
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min)
            .log10()
            .floor();
        let hi = v
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
            .log10()
            .ceil();
        (lo, hi.max(lo + 1.0))
    };
    let (x0, x1) = decades(&mut points.iter().map(|p| p.1));
    let (y0, y1) = decades(&mut points.iter().map(|p| p.2.max(1e-12)));
    let x = |v: f64| margin + (v.log10() - x0) / (x1 - x0) * (w - 2.0 * margin);
    let y = |v: f64| h - margin - (v.max(1e-12).log10() - y0) / (y1 - y0) * (h - 2.0 * margin);
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(svg, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    for d in x0 as i32..=x1 as i32 {
        let px = x(10f64.powi(d));
        let _ = writeln!(
            svg,
            r##"<line x1="{px}" y1="{}" x2="{px}" y2="{}" stroke="#ddd"/><text x="{px}" y="{}" text-anchor="middle">1e{d}</text>"##,
            margin,
            h - margin,
            h - margin + 16.0
        );
    }
    for d in y0 as i32..=y1 as i32 {
        let py = y(10f64.powi(d));
        let _ = writeln!(
            svg,
            r##"<line x1="{margin}" y1="{py}" x2="{}" y2="{py}" stroke="#ddd"/><text x="{}" y="{}" text-anchor="end">1e{d}</text>"##,
            w - margin,
            margin - 6.0,
            py + 4.0
        );
    }
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="{}" text-anchor="middle">Cortex-M0 cycles per evaluation, scene (b) (estimated)</text>"#,
        w / 2.0,
        h - 20.0
    );
    let _ = writeln!(
        svg,
        r#"<text x="18" y="{}" text-anchor="middle" transform="rotate(-90 18 {})">largest error inside the beam</text>"#,
        h / 2.0,
        h / 2.0
    );
    for &(name, cost, error) in points {
        let (px, py) = (x(cost), y(error));
        let _ = writeln!(
            svg,
            r##"<circle cx="{px:.1}" cy="{py:.1}" r="5" fill="#c33"/><text x="{:.1}" y="{:.1}">{name}</text>"##,
            px + 8.0,
            py - 6.0
        );
    }
    svg.push_str("</svg>\n");
    svg
}
