//! The demo stage, lit: loads `examples/scenes/stage.wrl` (spots under nested transforms, one
//! under a non-uniform scale), compiles its rig in every tier, renders the floor (z = 0,
//! x and y in [−5, 5]) and compares each tier with the f64 reference.
//!
//! ```text
//! cargo run --release --example rig [-- --out DIR]
//! ```
//!
//! Writes to DIR (default `target/rig`): `reference.png`, `<tier>.png` and `<tier>-error.png`
//! per tier (|tier − reference| per pixel, the largest channel, in output steps q: black 0,
//! blue to white up to 4 q, red beyond: the cone edges, where the contract's angle tolerance
//! allows a whole step), and `rig.png`, all of them side by side. Prints each tier's error and
//! time per light-point.

use spotlight::{fast, point_from_f64, precise, Contract, Tier};
use spotlight::{Placed, Rig};
use spotlight_scene::Scene;
use std::path::{Path, PathBuf};
use std::time::Instant;

const STAGE: &str = include_str!("scenes/stage.wrl");
/// The most lights the demo loads.
const LIGHTS: usize = 8;
/// Pixels per side of each image.
const SIDE: usize = 240;
/// The floor's half-width.
const HALF: f64 = 5.0;

type Image = Vec<[f64; 3]>;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = match args.as_slice() {
        [] => PathBuf::from("target/rig"),
        [flag, dir] if flag == "--out" => PathBuf::from(dir),
        _ => return Err("usage: rig [--out DIR]".into()),
    };
    std::fs::create_dir_all(&out)?;
    let scene = Scene::<LIGHTS>::load(STAGE)?;
    println!(
        "stage.wrl: {} lights ({})",
        scene.lights().len(),
        scene
            .lights()
            .iter()
            .map(|l| l.name.unwrap_or("?"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let floor: Vec<[f64; 3]> = (0..SIDE * SIDE)
        .map(|i| {
            let (row, col) = (i / SIDE, i % SIDE);
            let at = |k: usize| -HALF + (k as f64 + 0.5) * 2.0 * HALF / SIDE as f64;
            [at(col), -at(row), 0.0]
        })
        .collect();

    let reference: Image = floor
        .iter()
        .map(|&p| {
            let mut sum = [0.0; 3];
            for light in scene.lights() {
                let c = light
                    .reference_color(p)
                    .expect("the stage's transforms invert");
                for k in 0..3 {
                    sum[k] += c[k];
                }
            }
            sum.map(|s: f64| s.min(1.0))
        })
        .collect();
    write_png(&out.join("reference.png"), &reference)?;

    println!(
        "\n{SIDE}×{SIDE} floor points × {} lights, against the f64 reference:",
        scene.lights().len()
    );
    println!("| tier | q | max error | max error in q | RMS error in q | ns per light-point |");
    println!("|---|---|---|---|---|---|");
    let mut panels = vec![reference.clone()];
    let fast = render::<fast::Fast>(&scene, &floor, &reference, &out)?;
    let precise = render::<precise::Precise>(&scene, &floor, &reference, &out)?;
    panels.extend([fast.0, precise.0, fast.1, precise.1]);
    write_side_by_side(&out.join("rig.png"), &panels)?;
    println!(
        "\nwrote {}: reference, fast, precise, fast error, precise error (rig.png: all five)",
        out.display()
    );
    Ok(())
}

/// Renders the floor in tier `T`; returns its image and its error map.
fn render<T: Tier>(
    scene: &Scene<'_, LIGHTS>,
    floor: &[[f64; 3]],
    reference: &Image,
    out: &Path,
) -> Result<(Image, Image), Box<dyn std::error::Error>> {
    let rig = Rig::<T, LIGHTS>::compile(scene.lights())?;
    let points: Vec<_> = floor.iter().map(|&p| point_from_f64(p)).collect();
    let mut levels = vec![[spotlight::Level::<T>::ZERO; 3]; points.len()];
    let repeats = 5;
    let start = Instant::now();
    for _ in 0..repeats {
        rig.render(std::hint::black_box(&points), &mut levels);
    }
    let per_light_point =
        start.elapsed().as_nanos() as f64 / (repeats * points.len() * rig.lights().len()) as f64;
    let image: Image = levels
        .iter()
        .map(|c| c.map(spotlight::Level::to_f64))
        .collect();
    let Contract { output_step: q, .. } = T::CONTRACT;
    let errors: Vec<f64> = image
        .iter()
        .zip(reference)
        .map(|(a, b)| (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max))
        .collect();
    let max = errors.iter().copied().fold(0.0, f64::max);
    let rms = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
    println!(
        "| {} | 2^{} | {max:.5} | {:.2} | {:.3} | {per_light_point:.1} |",
        T::NAME,
        q.log2(),
        max / q,
        rms / q
    );
    let error_map: Image = errors.iter().map(|&e| heat(e / q)).collect();
    write_png(&out.join(format!("{}.png", T::NAME)), &image)?;
    write_png(&out.join(format!("{}-error.png", T::NAME)), &error_map)?;
    Ok((image, error_map))
}

/// An error in output steps as a colour: black at 0, through blue to white at 4, red beyond.
fn heat(steps: f64) -> [f64; 3] {
    if steps > 4.0 {
        return [1.0, 0.0, 0.0];
    }
    let t = steps / 4.0;
    [t * t, t * t, t.sqrt()]
}

fn write_png(path: &Path, image: &Image) -> Result<(), Box<dyn std::error::Error>> {
    write_rgb(path, SIDE, SIDE, image)
}

fn write_side_by_side(path: &Path, panels: &[Image]) -> Result<(), Box<dyn std::error::Error>> {
    let gap = 4;
    let width = panels.len() * SIDE + (panels.len() - 1) * gap;
    let mut all = vec![[1.0; 3]; width * SIDE];
    for (n, panel) in panels.iter().enumerate() {
        for row in 0..SIDE {
            let at = row * width + n * (SIDE + gap);
            all[at..at + SIDE].copy_from_slice(&panel[row * SIDE..(row + 1) * SIDE]);
        }
    }
    write_rgb(path, width, SIDE, &all)
}

fn write_rgb(
    path: &Path,
    width: usize,
    height: usize,
    pixels: &[[f64; 3]],
) -> Result<(), Box<dyn std::error::Error>> {
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut encoder = png::Encoder::new(file, width as u32, height as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let bytes: Vec<u8> = pixels
        .iter()
        .flat_map(|c| c.map(|x| (x.clamp(0.0, 1.0) * 255.0).round() as u8))
        .collect();
    encoder.write_header()?.write_image_data(&bytes)?;
    Ok(())
}
