//! Scripts and checks a lighting rig on the host: SpotLights and points as CSV on stdin, the
//! reference's and every tier's and float backend's spot factor and light arriving as CSV on
//! stdout.
//!
//! ```text
//! cargo run --example eval < rig.csv       # evaluate
//! cargo run --example eval -- --contract   # each tier's and backend's contract, as CSV
//! cargo run --example eval -- --help       # usage
//! ```
//!
//! The header names VRML fields (see [`COLUMNS`]), in any order; a missing light column takes
//! the VRML97 default and a missing point column is 0. Each data row gives one light and one
//! point. Output: `row,reference_spot,reference_light,` then `<tier>_spot,<tier>_light` for each
//! tier and backend (`fast`, `precise`, `f32`, `micromath`), `row` being the 0-based data row, values printed so that they round-trip.
//!
//! A row that does not parse, fails `SpotLight::validate` or does not compile is reported on
//! stderr as `row N: <column>: <value>: ...` and skipped; the exit status is then 1. A bad header
//! or command line exits with 2 at once.

use spotlight::{
    fast, float, point_from_f64, precise, reference, Affine, Allowed, CompileError, Contract,
    Evaluate, Field, InvalidField, SpotLight,
};
use std::io::{self, Read, Write};
use std::process::ExitCode;

/// Usage; [`usage`] fills in `{output}`.
const USAGE: &str = "\
usage: eval < rig.csv       evaluate every row of a CSV rig
       eval --contract      print each tier's accuracy contract as CSV
       eval --help          print this help

Input: a header naming any of the columns
  beamWidth, cutOffAngle, location_x, location_y, location_z, direction_x,
  direction_y, direction_z, radius, attenuation_0, attenuation_1, attenuation_2,
  intensity, on (TRUE/FALSE), point_x, point_y, point_z
in any order, then one light and point per row (comma-separated, unquoted).
A missing light column takes the VRML97 default, a missing point column is 0.
Invalid rows are reported on stderr and skipped.

Output: {output}
Exit status: 0 all rows valid, 1 some rows invalid, 2 bad usage or header.
";

fn usage() -> String {
    USAGE.replace("{output}", &output_header())
}

/// What a column sets.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Target {
    /// An `f32` field of the light, or a component (0, 1, 2) of a vector field.
    Light(Field, Option<u8>),
    /// The light's `on`, `TRUE` or `FALSE`.
    On,
    /// A coordinate of the point, `f64`.
    Point(usize),
}

/// The columns the header may name.
const COLUMNS: [(&str, Target); 17] = {
    use Target::*;
    [
        ("beamWidth", Light(Field::BeamWidth, None)),
        ("cutOffAngle", Light(Field::CutOffAngle, None)),
        ("location_x", Light(Field::Location, Some(0))),
        ("location_y", Light(Field::Location, Some(1))),
        ("location_z", Light(Field::Location, Some(2))),
        ("direction_x", Light(Field::Direction, Some(0))),
        ("direction_y", Light(Field::Direction, Some(1))),
        ("direction_z", Light(Field::Direction, Some(2))),
        ("radius", Light(Field::Radius, None)),
        ("attenuation_0", Light(Field::Attenuation, Some(0))),
        ("attenuation_1", Light(Field::Attenuation, Some(1))),
        ("attenuation_2", Light(Field::Attenuation, Some(2))),
        ("intensity", Light(Field::Intensity, None)),
        ("on", On),
        ("point_x", Point(0)),
        ("point_y", Point(1)),
        ("point_z", Point(2)),
    ]
};

/// A tier's or float backend's name, contract and values, so that they are listed once, in
/// [`TIERS`].
struct TierEntry {
    name: &'static str,
    contract: Contract,
    /// Spot factor and light arriving at an f64 point.
    values: fn(&SpotLight, [f64; 3]) -> Result<[f64; 2], CompileError>,
}

const TIERS: [TierEntry; 4] = [
    entry::<fast::Light>(),
    entry::<precise::Light>(),
    entry::<float::LibmLight>(),
    entry::<float::MicromathLight>(),
];

const fn entry<E: Evaluate>() -> TierEntry {
    TierEntry {
        name: E::NAME,
        contract: E::CONTRACT,
        values: values::<E>,
    }
}

fn values<E: Evaluate>(light: &SpotLight, point: [f64; 3]) -> Result<[f64; 2], CompileError> {
    let compiled = E::compile_placed(light, &Affine::IDENTITY)?;
    let p = point_from_f64(point);
    Ok([compiled.spot(p), compiled.at(p)].map(E::to_f64))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let outcome = match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        [] => evaluate(),
        ["--contract"] => contract(),
        ["--help" | "-h"] => write(&usage()).map(|()| ExitCode::SUCCESS),
        _ => Err(format!("unexpected arguments {args:?}; see --help")),
    };
    outcome.unwrap_or_else(|message| {
        eprintln!("eval: {message}");
        ExitCode::from(2)
    })
}

fn contract() -> Result<ExitCode, String> {
    let mut out = String::from("tier,q,delta_angle,delta_distance,delta_position\n");
    for TierEntry { name, contract, .. } in TIERS {
        let Contract {
            output_step,
            angle,
            distance,
            position,
        } = contract;
        out += &format!("{name},{output_step},{angle},{distance},{position}\n");
    }
    write(&out)?;
    Ok(ExitCode::SUCCESS)
}

fn evaluate() -> Result<ExitCode, String> {
    let mut text = String::new();
    io::stdin()
        .read_to_string(&mut text)
        .map_err(|e| format!("reading stdin: {e}"))?;
    let mut lines: Vec<&str> = text.lines().collect();
    while lines.last().is_some_and(|l| l.trim().is_empty()) {
        lines.pop();
    }
    let Some((header, rows)) = lines.split_first() else {
        return Err("no header line on stdin; see --help".into());
    };
    let columns = parse_header(header)?;
    let mut out = output_header() + "\n";
    let mut invalid = false;
    for (row, line) in rows.iter().enumerate() {
        match parse_row(&columns, line).and_then(|(light, point)| evaluate_row(&light, point)) {
            Ok(values) => {
                out += &row.to_string();
                for v in values {
                    out += &format!(",{v}");
                }
                out.push('\n');
            }
            Err(message) => {
                eprintln!("row {row}: {message}");
                invalid = true;
            }
        }
    }
    write(&out)?;
    Ok(if invalid {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

fn output_header() -> String {
    let mut header = String::from("row,reference_spot,reference_light");
    for tier in &TIERS {
        header += &format!(",{0}_spot,{0}_light", tier.name);
    }
    header
}

fn write(out: &str) -> Result<(), String> {
    io::stdout()
        .write_all(out.as_bytes())
        .map_err(|e| format!("writing stdout: {e}"))
}

/// The columns' targets, in the header's order.
fn parse_header(header: &str) -> Result<Vec<Target>, String> {
    let header = header.strip_prefix('\u{feff}').unwrap_or(header);
    let mut targets = Vec::new();
    for name in header.split(',').map(str::trim) {
        if name.contains('"') {
            return Err(format!("header: {name}: quoted fields are not supported"));
        }
        let Some(&(_, target)) = COLUMNS.iter().find(|(known, _)| *known == name) else {
            let known: Vec<_> = COLUMNS.iter().map(|(known, _)| *known).collect();
            let hint = match known.iter().find(|k| k.eq_ignore_ascii_case(name)) {
                Some(k) => format!(" (names are case-sensitive: {k})"),
                None => String::new(),
            };
            let known = known.join(", ");
            return Err(format!(
                "unknown column {name:?}{hint}; known columns: {known}"
            ));
        };
        if targets.contains(&target) {
            return Err(format!("column {name:?} appears twice"));
        }
        targets.push(target);
    }
    Ok(targets)
}

/// The light and point a data row describes, or what is wrong with it.
fn parse_row(columns: &[Target], line: &str) -> Result<(SpotLight, [f64; 3]), String> {
    let cells: Vec<&str> = line.split(',').map(str::trim).collect();
    if cells.len() != columns.len() {
        let (expected, found) = (columns.len(), cells.len());
        return Err(format!(
            "expected {expected} fields as in the header, found {found}"
        ));
    }
    let mut light = SpotLight::VRML97;
    let mut point = [0.0; 3];
    for (&target, text) in columns.iter().zip(cells) {
        let name = column_name(target).expect("every target comes from COLUMNS");
        if text.contains('"') {
            return Err(format!("{name}: {text}: quoted fields are not supported"));
        }
        let not_a_number = |_| format!("{name}: {text:?}: not a number");
        match target {
            Target::Light(field, component) => {
                *slot(&mut light, field, component) = text.parse().map_err(not_a_number)?;
            }
            Target::On => {
                light.on = match text {
                    "TRUE" => true,
                    "FALSE" => false,
                    _ => return Err(format!("{name}: {text}: allowed TRUE or FALSE")),
                }
            }
            Target::Point(i) => {
                let v: f64 = text.parse().map_err(not_a_number)?;
                // The point format's range; beyond it a tier would see a saturated point.
                if !(-32768.0..32768.0).contains(&v) {
                    return Err(format!("{name}: {v}: allowed [-32768, 32768) (I16F16)"));
                }
                point[i] = v;
            }
        }
    }
    light.validate().map_err(|e| invalid_field(&e))?;
    Ok((light, point))
}

/// The reference's and every tier's spot factor and light arriving.
fn evaluate_row(light: &SpotLight, point: [f64; 3]) -> Result<Vec<f64>, String> {
    let mut values = vec![
        reference::spot_factor(light, point),
        reference::light_arriving(light, point),
    ];
    for tier in &TIERS {
        values.extend((tier.values)(light, point).map_err(|e| match e {
            CompileError::Light(e) => invalid_field(&e),
            CompileError::LocationOutOfRange { component, .. } => {
                let column = Target::Light(Field::Location, Some(component));
                format!("{}: {e}", column_name(column).unwrap_or("location"))
            }
            e => e.to_string(),
        })?);
    }
    Ok(values)
}

/// `<column>: <value>: allowed <range>` for a field out of range.
fn invalid_field(e: &InvalidField) -> String {
    // A zero direction (component None) is no one column: name the field.
    let name = column_name(Target::Light(e.field, e.component))
        .map_or_else(|| e.field.to_string(), str::to_string);
    let value = match e.allowed {
        Allowed::NonZero => "0 0 0".to_string(),
        _ => e.value.to_string(),
    };
    format!("{name}: {value}: allowed {}", e.allowed)
}

fn column_name(target: Target) -> Option<&'static str> {
    COLUMNS
        .iter()
        .find(|(_, t)| *t == target)
        .map(|(name, _)| *name)
}

/// The `f32` a column of type [`Target::Light`] sets.
fn slot(light: &mut SpotLight, field: Field, component: Option<u8>) -> &mut f32 {
    let i = usize::from(component.unwrap_or(0));
    match field {
        Field::AmbientIntensity => &mut light.ambient_intensity,
        Field::Attenuation => &mut light.attenuation[i],
        Field::BeamWidth => &mut light.beam_width,
        Field::Color => &mut light.color[i],
        Field::CutOffAngle => &mut light.cut_off_angle,
        Field::Direction => &mut light.direction[i],
        Field::Intensity => &mut light.intensity,
        Field::Location => &mut light.location[i],
        Field::Radius => &mut light.radius,
        Field::On => unreachable!("`on` is Target::On"),
    }
}
