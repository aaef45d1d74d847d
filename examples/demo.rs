//! A first look at the crate: two SpotLights over a floor, drawn from the f64 reference and
//! compared with every fixed-point tier.
//!
//! Run with `cargo run --release --example demo`.
//!
//! Both lights hang at (0, 0, 3) and point straight down at the floor z = 0, x, y in [-4, 4]:
//! the VRML97 default (a hard-edged cone of half-angle π/4) and a soft, attenuated light. For
//! each, the reference's light arriving is drawn as ASCII art, then each tier is evaluated on a
//! dense grid and compared with the reference: its largest error (at the same point, rounded to
//! the point format), that error in the tier's output steps q, how far it strays outside its
//! accuracy contract (0 when the contract holds), the kernel the light compiled to, and a rough
//! host time per point.

use spotlight::fast::Fast;
use spotlight::precise::Precise;
use spotlight::{
    fast, float, point_from_f64, point_to_f64, precise, reference, Affine, Evaluate, Kernel, Light,
    SpotLight, Tier,
};
use std::hint::black_box;
use std::time::Instant;

/// Light arriving 0, then (0, 1] in eighths.
const RAMP: &[u8] = b" .:-=+*#%@";
/// The art's columns and rows: 0.2 × 0.4 units per character, about square on a terminal.
const ART: (usize, usize) = (41, 21);
/// Points per side of the dense comparison grid (a step of 0.04).
const DENSE: usize = 201;

/// What the reader is looking at, and how to read the art.
const HEADING: &str = "\
SpotLight at (0,0,3) aimed down: light arriving on the floor z=0, x,y in [-4,4]
(the reference drawn with ' ' = 0, then .:-=+*#%@ up to 1; each tier below it)";

/// How to read the tables, after a line naming the grid.
const FOOTER: &str = "\
At a hard edge a hair's-breadth angle flips 0 <-> 1, so err can be 1 there. What
a tier promises is its contract: within q of the reference at some point within
a small angle, distance and position of the true one. excess: how far outside
that the tier falls, in q. It must be 0.";

fn main() {
    let down = SpotLight {
        location: [0.0, 0.0, 3.0],
        direction: [0.0, 0.0, -1.0],
        ..SpotLight::VRML97
    };
    let soft = SpotLight {
        beam_width: 0.3,
        cut_off_angle: 0.6,
        attenuation: [1.0, 0.1, 0.01],
        radius: 10.0,
        ..down
    };
    let lights = [
        (
            "VRML97 default: cutOffAngle pi/4 < beamWidth pi/2, a hard edge",
            down,
        ),
        (
            "soft: beamWidth 0.3, cutOffAngle 0.6, attenuation 1 0.1 0.01, radius 10",
            soft,
        ),
    ];
    println!("{HEADING}");
    let dense = grid(DENSE, DENSE);
    for (name, light) in lights {
        println!("\n{name}");
        draw(&light);
        println!("  tier       max |err|   in q excess  kernel                   ns/point");
        report::<fast::Light>(&light, &dense, &kernel::<Fast>(&light));
        report::<precise::Light>(&light, &dense, &kernel::<Precise>(&light));
        report::<float::LibmLight>(&light, &dense, "float: libm");
        report::<float::MicromathLight>(&light, &dense, "float: micromath");
        let ns = ns_per_point(dense.len(), || {
            for &p in &dense {
                black_box(reference::light_arriving(&light, black_box(p)));
            }
        });
        let dash = "-";
        println!(
            "  reference  {dash:>9} {dash:>6} {dash:>6}  {:<24} {ns:>8.1}",
            "f64"
        );
    }
    println!("\nerr: tier - reference over a {DENSE}x{DENSE} grid; q: the tier's output step.");
    println!("{FOOTER}");
}

/// The floor's points, `columns` × `rows`, row by row from the top-left corner (-4, 4).
fn grid(columns: usize, rows: usize) -> Vec<[f64; 3]> {
    let at = |i: usize, n: usize| -4.0 + 8.0 * i as f64 / (n - 1) as f64;
    (0..rows)
        .flat_map(|r| (0..columns).map(move |c| [at(c, columns), -at(r, rows), 0.0]))
        .collect()
}

/// The reference's light arriving as ASCII art, in a frame.
fn draw(light: &SpotLight) {
    let edge = format!("  +{}+", "-".repeat(ART.0));
    println!("{edge}");
    for row in grid(ART.0, ART.1).chunks(ART.0) {
        let shades: String = row
            .iter()
            .map(|&p| {
                let v = reference::light_arriving(light, p);
                let step = if v > 0.0 {
                    1 + (v * 8.0).round() as usize
                } else {
                    0
                };
                RAMP[step] as char
            })
            .collect();
        println!("  |{shades}|");
    }
    println!("{edge}");
}

/// The parts of the model tier `T` evaluates for `light`.
fn kernel<T: Tier>(light: &SpotLight) -> String {
    describe(Light::<T>::compile(light).expect("valid").kernel())
}

/// One table row: tier or backend `E` against the reference over `points`.
fn report<E: Evaluate>(light: &SpotLight, points: &[[f64; 3]], kernel: &str) {
    let compiled =
        E::compile_placed(light, &Affine::IDENTITY).expect("the demo's lights are valid");
    let q = E::CONTRACT.output_step;
    let quantised: Vec<_> = points.iter().map(|&p| point_from_f64(p)).collect();
    let (mut err, mut excess) = (0.0f64, 0.0f64);
    for (&p, &fixed) in points.iter().zip(&quantised) {
        let value = E::to_f64(compiled.at(fixed));
        let exact = reference::light_arriving(light, point_to_f64(fixed));
        err = err.max((value - exact).abs());
        let bracket = E::CONTRACT.bracket(light, p);
        excess = excess.max(bracket.light.excess(value, q));
    }
    let ns = ns_per_point(points.len(), || {
        for &p in &quantised {
            black_box(compiled.at(black_box(p)));
        }
    });
    println!(
        "  {:<10} {err:>9.2e} {:>6.2} {excess:>6.2}  {kernel:<24} {ns:>8.1}",
        E::NAME,
        err / q
    );
}

/// The parts of the model a compiled light evaluates, e.g. `ramp+radius+attenuation`.
fn describe(k: Kernel) -> String {
    if k.dark {
        return "dark".into();
    }
    let cone = if k.ramp { "ramp" } else { "hard edge" };
    let parts = [
        (true, cone),
        (k.radius, "radius"),
        (k.attenuation, "attenuation"),
        (k.affine, "affine"),
    ];
    let on: Vec<_> = parts
        .iter()
        .filter(|(on, _)| *on)
        .map(|(_, name)| *name)
        .collect();
    on.join("+")
}

/// Host nanoseconds per point of `run` over `n` points, the best of five runs.
fn ns_per_point(n: usize, mut run: impl FnMut()) -> f64 {
    (0..5)
        .map(|_| {
            let start = Instant::now();
            run();
            start.elapsed().as_nanos() as f64 / n as f64
        })
        .fold(f64::INFINITY, f64::min)
}
