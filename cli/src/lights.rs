//! `check`: one CSV row per placed SpotLight.

use crate::Loaded;
use spotlight::Placed;
use spotlight_bake::escape;
use spotlight_scene::{PlacedLight, Positions};
use std::borrow::Cow;
use std::io::{self, Write};

/// One CSV row per placed light, under a header.
pub fn print(out: &mut impl Write, scene: &Loaded) -> io::Result<()> {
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
    header += ",file,line,column,placed_by";
    writeln!(out, "{header}")?;
    // Each file's lines found once, for every light's line and column.
    let positions = Positions::new();
    for placed in scene.lights() {
        let row = fields(placed, &positions);
        let quoted: Vec<Cow<str>> = row.iter().map(|f| csv_field(f)).collect();
        writeln!(out, "{}", quoted.join(","))?;
    }
    Ok(())
}

/// A light's CSV fields, unquoted.
fn fields(placed: &PlacedLight<'_>, positions: &Positions) -> Vec<String> {
    let l = &placed.light;
    // What the file holds is shown escaped: a terminal runs none of it.
    let mut row = vec![escape(placed.name.unwrap_or(""))];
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
    let (line, column) = positions.line_column(&placed.origin);
    row.push(escape(placed.origin.file));
    row.push(line.to_string());
    row.push(column.to_string());
    row.push(escape(&positions.chain(&placed.chain).to_string()));
    row
}

/// A CSV field as RFC 4180 writes it: in quotes, its quotes doubled, if it holds a comma, a
/// quote or a line break.
fn csv_field(field: &str) -> Cow<'_, str> {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\"")).into()
    } else {
        field.into()
    }
}
