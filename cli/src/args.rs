//! The command line: a subcommand, the scene file, its arguments and flags.

use spotlight::{point_from_f64, try_point_from_f64, Point, I16F16, POINT_MAX, POINT_MIN};
use spotlight_bake::{LedMap, Unit};

pub const USAGE: &str = "usage: spotlight check FILE [--strict] [--allow DIR]…
       spotlight strip FILE X,Y,Z DX,DY,DZ COUNT [--strict] [--allow DIR]… [--rgb8] [--aim LIGHT,X,Y,Z]…
       spotlight map FILE MAP [--unit m|cm|mm|in] [--scale S] [--strict] [--allow DIR]… [--rgb8] [--aim LIGHT,X,Y,Z]…";

/// What the command line asks for.
pub struct Command {
    pub file: String,
    pub strict: bool,
    /// `--allow DIR`: folders besides FILE's whose files urls may name.
    pub allow: Vec<String>,
    /// The LEDs to light, or `None` for `check`.
    pub leds: Option<Leds>,
    /// `--rgb8`: each channel as the byte a smart-leds driver receives (1.0 → 255) instead of
    /// the raw level.
    pub rgb8: bool,
    /// `--aim LIGHT,X,Y,Z`: the rig's light LIGHT (0-based, scene order) re-aimed along
    /// (X, Y, Z) in its local frame, in the point format, by `Light::aim` (as a firmware
    /// re-aims it), in the order given.
    pub aims: Vec<(usize, [I16F16; 3])>,
}

/// Which LEDs to light: a strip, or a map file.
pub enum Leds {
    Strip(Strip),
    Map(LedMap),
}

/// An LED strip: `count` pixels at `start + i·step`.
pub struct Strip {
    start: [f64; 3],
    step: [f64; 3],
    count: usize,
}

impl Command {
    /// The command in `args` (without the program's name), or the error to print.
    pub fn parse(args: &[String]) -> Result<Self, String> {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (subcommand, file, rest) = match args.as_slice() {
            [subcommand, file, rest @ ..] if !file.starts_with("--") => (*subcommand, *file, rest),
            _ => return Err(USAGE.into()),
        };
        let (leds, flags) = match (subcommand, rest) {
            ("check", flags) => (None, flags),
            ("strip", [start, step, count, flags @ ..]) => {
                (Some(Leds::Strip(Strip::parse(start, step, count)?)), flags)
            }
            ("strip", _) => return Err(format!("strip takes FILE X,Y,Z DX,DY,DZ COUNT; {USAGE}")),
            ("map", [map, flags @ ..]) if !map.starts_with("--") => {
                (Some(Leds::Map(LedMap::new(map))), flags)
            }
            ("map", _) => return Err(format!("map takes FILE MAP; {USAGE}")),
            (other, _) => return Err(format!("unknown command {other:?}; {USAGE}")),
        };
        let mut command = Command {
            file: file.into(),
            strict: false,
            allow: Vec::new(),
            leds,
            rgb8: false,
            aims: Vec::new(),
        };
        command.flags(flags)?;
        Ok(command)
    }

    /// Reads the flags after the positional arguments, in any order.
    fn flags(&mut self, mut rest: &[&str]) -> Result<(), String> {
        let (mut unit, mut scale) = (None, None);
        loop {
            rest = match rest {
                [] => break,
                ["--strict", tail @ ..] => {
                    self.strict = true;
                    tail
                }
                ["--allow", folder, tail @ ..] => {
                    self.allow.push(folder.to_string());
                    tail
                }
                ["--rgb8", tail @ ..] if self.leds.is_some() => {
                    self.rgb8 = true;
                    tail
                }
                ["--rgb8", ..] => return Err("--rgb8 goes with strip or map".into()),
                ["--aim", value, tail @ ..] if self.leds.is_some() => {
                    self.aims.push(parse_aim(value)?);
                    tail
                }
                ["--aim", _, ..] => return Err("--aim goes with strip or map".into()),
                ["--aim"] => return Err(format!("--aim takes LIGHT,X,Y,Z; {USAGE}")),
                [flag @ ("--unit" | "--scale"), ..] if !matches!(self.leds, Some(Leds::Map(_))) => {
                    return Err(format!("{flag} goes with map"))
                }
                ["--unit", value, tail @ ..] => {
                    unit = Some(value.parse::<Unit>().map_err(|e| format!("--unit: {e}"))?);
                    tail
                }
                ["--scale", value, tail @ ..] => {
                    scale = Some(parse_scale(value)?);
                    tail
                }
                [flag @ ("--unit" | "--scale" | "--allow")] => {
                    return Err(format!("{flag} takes a value; {USAGE}"))
                }
                [other, ..] => return Err(format!("unexpected argument {other:?}; {USAGE}")),
            }
        }
        if let Some(Leds::Map(map)) = &mut self.leds {
            *map = map
                .clone()
                .unit(unit.unwrap_or_default())
                .scale(scale.unwrap_or(1.0));
        }
        Ok(())
    }
}

/// `--aim`'s value: a light's index and three numbers in the point format (I16F16, rounded to
/// its step as `fixed` parses them; decimals of up to 16 fraction digits that are multiples of
/// 2⁻¹⁶ are exact).
fn parse_aim(value: &str) -> Result<(usize, [I16F16; 3]), String> {
    let bad = || format!("--aim: {value:?} is not LIGHT,X,Y,Z (a light's index and three numbers)");
    let parts: Vec<&str> = value.split(',').map(str::trim).collect();
    let [light, x, y, z] = parts.as_slice() else {
        return Err(bad());
    };
    let light = light.parse::<usize>().map_err(|_| bad())?;
    let number = |s: &str| s.parse::<I16F16>().map_err(|_| bad());
    Ok((light, [number(x)?, number(y)?, number(z)?]))
}

/// `--scale`'s value: a finite number, not 0.
fn parse_scale(value: &str) -> Result<f64, String> {
    match value.parse::<f64>() {
        Ok(s) if s.is_finite() && s != 0.0 => Ok(s),
        _ => Err(format!(
            "--scale: {value:?} is not allowed; allowed: a finite number, not 0"
        )),
    }
}

impl Strip {
    /// The strip, if every pixel lies in the point format's range.
    fn parse(start: &str, step: &str, count: &str) -> Result<Strip, String> {
        let strip = Strip {
            start: vector("X,Y,Z", start)?,
            step: vector("DX,DY,DZ", step)?,
            count: count
                .parse()
                .map_err(|_| format!("strip: COUNT must be a whole number, not {count:?}"))?,
        };
        // The pixels lie on a segment: if both ends are in range, every pixel is.
        for i in [0, strip.count.saturating_sub(1)] {
            let p = strip.pixel(i);
            if try_point_from_f64(p).is_none() {
                return Err(format!(
                    "strip: LED {i} at {p:?} is outside the point format's range \
                     [{POINT_MIN}, {POINT_MAX}]"
                ));
            }
        }
        Ok(strip)
    }

    /// Where pixel `i` is.
    fn pixel(&self, i: usize) -> [f64; 3] {
        [0, 1, 2].map(|k| self.start[k] + i as f64 * self.step[k])
    }

    /// The pixels, in order.
    pub fn points(&self) -> impl Iterator<Item = Point> + '_ {
        (0..self.count).map(|i| point_from_f64(self.pixel(i)))
    }
}

/// Three finite numbers `x,y,z`; `what` names them in errors.
fn vector(what: &str, s: &str) -> Result<[f64; 3], String> {
    let numbers = s
        .split(',')
        .map(|x| match x.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            Ok(_) => Err(format!("strip: {what}: {x:?} is not a finite number")),
            Err(_) => Err(format!("strip: {what}: {x:?} is not a number")),
        })
        .collect::<Result<Vec<_>, _>>()?;
    numbers
        .try_into()
        .map_err(|_| format!("strip: expected three numbers {what}, not {s:?}"))
}
