//! A scene checker for lighting designers: which SpotLights a `.wrl` file places, and where.
//!
//! ```text
//! cargo run --example scene -- FILE
//! cargo run --example scene -- FILE --strip X,Y,Z DX,DY,DZ COUNT
//! ```
//!
//! The first form prints one CSV row per placed SpotLight: its DEF name, its fields as read (the
//! version's defaults filled in), the composed ancestor transform as 12 numbers (row-major 3×4:
//! each row is three linear entries and the translation), and the world location and unit world
//! direction. With `--strip`, it prints instead what an LED strip of COUNT pixels at
//! `X,Y,Z + i·(DX,DY,DZ)` shows under the scene's rig in the `fast` tier: `led,red,green,blue`
//! as raw levels (256 is full scale), exactly what firmware computes. An error prints
//! `FILE:line:column: message` and exits 1.

use spotlight::rig::Rig;
use spotlight::scene::Scene;
use spotlight::{fast, point_from_f64};
use std::process::ExitCode;

/// The most lights the checker loads.
const CAPACITY: usize = 64;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    const USAGE: &str = "usage: scene FILE [--strip X,Y,Z DX,DY,DZ COUNT]";
    let (file, strip) = match args {
        [file] => (file, None),
        [file, flag, start, step, count] if flag == "--strip" => {
            let count = count
                .parse::<usize>()
                .map_err(|_| format!("COUNT must be a whole number, not {count:?}"))?;
            (file, Some((vector(start)?, vector(step)?, count)))
        }
        _ => return Err(USAGE.into()),
    };
    let text = std::fs::read(file).map_err(|e| format!("{file}: {e}"))?;
    let scene = Scene::<CAPACITY>::load_bytes(&text).map_err(|e| format!("{file}:{e}"))?;
    match strip {
        None => print_lights(&scene),
        Some((start, step, count)) => {
            let rig =
                Rig::<fast::Fast, CAPACITY>::compile(&scene).map_err(|e| format!("{file}: {e}"))?;
            println!("led,red,green,blue");
            for i in 0..count {
                let p = [0, 1, 2].map(|k| start[k] + i as f64 * step[k]);
                let [r, g, b] = rig.color(point_from_f64(p)).map(|c| c.to_bits());
                println!("{i},{r},{g},{b}");
            }
        }
    }
    Ok(())
}

fn vector(s: &str) -> Result<[f64; 3], String> {
    let error = || format!("expected three numbers X,Y,Z, not {s:?}");
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse().map_err(|_| error()))
        .collect::<Result<_, _>>()?;
    v.try_into().map_err(|_| error())
}

fn print_lights(scene: &Scene<'_, CAPACITY>) {
    let mut header = String::from(
        "name,ambientIntensity,attenuation_0,attenuation_1,attenuation_2,beamWidth,\
         color_r,color_g,color_b,cutOffAngle,direction_x,direction_y,direction_z,intensity,\
         location_x,location_y,location_z,on,radius",
    );
    for r in 0..3 {
        for c in 0..4 {
            header += &format!(",m{r}{c}");
        }
    }
    header += ",world_x,world_y,world_z,world_direction_x,world_direction_y,world_direction_z";
    println!("{header}");
    for placed in scene.lights() {
        let l = &placed.light;
        let mut row = vec![placed.name.unwrap_or("").to_string()];
        let mut push = |xs: &[f32]| row.extend(xs.iter().map(|x| x.to_string()));
        push(&[l.ambient_intensity]);
        push(&l.attenuation);
        push(&[l.beam_width]);
        push(&l.color);
        push(&[l.cut_off_angle]);
        push(&l.direction);
        push(&[l.intensity]);
        push(&l.location);
        row.push(if l.on { "TRUE" } else { "FALSE" }.into());
        row.push(l.radius.to_string());
        let a = &placed.ancestors;
        for r in 0..3 {
            row.extend(a.linear[r].iter().map(|x| x.to_string()));
            row.push(a.translation[r].to_string());
        }
        let world = placed.world_location();
        let direction = placed.world_direction();
        row.extend(world.iter().chain(&direction).map(|x| format!("{x:.6}")));
        println!("{}", row.join(","));
    }
}
