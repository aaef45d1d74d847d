//! The operations the page calls, on bytes: the glue's logic, tested on the host.

use crate::cost;
use crate::session::{gamma, parse_unit, Files, Session, TierChoice};

/// The buffers and what is loaded.
#[derive(Default)]
pub struct Glue {
    pub input: Vec<u8>,
    pub output: Vec<u8>,
    files: Files,
    session: Option<Session>,
}

/// Whether the output is a result or an error message.
#[derive(Debug, PartialEq, Eq)]
pub enum Outcome {
    Ok,
    Error,
}

/// Operation codes.
pub const ADD_FILE: u32 = 1;
pub const LOAD: u32 = 2;
pub const RENDER: u32 = 3;
pub const AIM_AT: u32 = 4;
pub const BUILD_RS: u32 = 5;
pub const SAVED_MAP: u32 = 6;
pub const COST: u32 = 7;
pub const POSITIONS: u32 = 8;
pub const DESCRIBE: u32 = 9;

impl Glue {
    /// Runs `op` on `self.input`, leaving its result (or error message) in `self.output`.
    pub fn call(&mut self, op: u32) -> Outcome {
        let input = std::mem::take(&mut self.input);
        let result = self.run(op, &input);
        self.input = input;
        match result {
            Ok(out) => {
                self.output = out;
                Outcome::Ok
            }
            Err(message) => {
                self.output = message.into_bytes();
                Outcome::Error
            }
        }
    }

    fn session(&self) -> Result<&Session, String> {
        self.session.as_ref().ok_or_else(|| "nothing loaded".into())
    }

    fn run(&mut self, op: u32, input: &[u8]) -> Result<Vec<u8>, String> {
        let text = || std::str::from_utf8(input).map_err(|_| "input not UTF-8".to_string());
        let tier = || {
            input
                .first()
                .and_then(|&t| TierChoice::from_code(t))
                .ok_or_else(|| "no such tier".to_string())
        };
        match op {
            // name NUL bytes
            ADD_FILE => {
                let nul = input
                    .iter()
                    .position(|&b| b == 0)
                    .ok_or("ADD_FILE: no name")?;
                let name = std::str::from_utf8(&input[..nul]).map_err(|_| "name not UTF-8")?;
                let note = self.files.add(name, input[nul + 1..].to_vec())?;
                Ok(note.unwrap_or_default().into_bytes())
            }
            // scene \n map \n unit \n scale
            LOAD => {
                let text = text()?;
                let parts: Vec<&str> = text.split('\n').collect();
                let [scene, map, unit, scale] = parts.as_slice() else {
                    return Err("LOAD takes scene, map, unit, scale".into());
                };
                let unit = parse_unit(unit)?;
                let scale = match scale.parse::<f64>() {
                    Ok(s) if s.is_finite() && s != 0.0 => s,
                    _ => return Err(format!("--scale: {scale:?} is not a finite number, not 0")),
                };
                let session = Session::load(&self.files, scene, map, unit, scale)?;
                let out = session.describe().into_bytes();
                self.session = Some(session);
                Ok(out)
            }
            // tier, curve: raw levels (u32 LE ×3), errors (f32 LE), bytes (×3), per LED
            RENDER => {
                let t = tier()?;
                let curve = gamma(input.get(1).copied().unwrap_or(0));
                let frame = self.session()?.render(t, curve);
                let mut out = Vec::with_capacity(
                    frame.raw.len() * 4 + frame.error.len() * 4 + frame.bytes.len(),
                );
                for r in &frame.raw {
                    out.extend(r.to_le_bytes());
                }
                for e in &frame.error {
                    out.extend(e.to_le_bytes());
                }
                out.extend(&frame.bytes);
                Ok(out)
            }
            // index x y z (a world point)
            AIM_AT => {
                let text = text()?;
                let v: Vec<f64> = text
                    .split_whitespace()
                    .map(|s| s.parse::<f64>().map_err(|_| format!("AIM_AT: {s:?}")))
                    .collect::<Result<_, _>>()?;
                let [i, x, y, z] = v.as_slice() else {
                    return Err("AIM_AT takes index x y z".into());
                };
                let session = self.session.as_mut().ok_or("nothing loaded")?;
                session.aim_at(*i as usize, [*x, *y, *z])?;
                Ok(session.describe().into_bytes())
            }
            BUILD_RS => Ok(self.session()?.build_rs(tier()?).into_bytes()),
            SAVED_MAP => Ok(self.session()?.saved_map().into_bytes()),
            COST => {
                let (lights, leds) = self.session()?.size();
                Ok(cost::estimate(tier()?, lights, leds).into_bytes())
            }
            POSITIONS => Ok(self
                .session()?
                .positions()
                .iter()
                .flat_map(|v| v.to_le_bytes())
                .collect()),
            DESCRIBE => Ok(self.session()?.describe().into_bytes()),
            _ => Err(format!("no operation {op}")),
        }
    }
}
