//! The lights' names as the generated source addresses them: each distinct name a constant of
//! the `lights` module, a valid Rust identifier that no other name's takes, and a warning where
//! two placed lights share a name or two names would make one identifier.

use crate::text::describe;
use spotlight_scene::{PlacedLight, Positions};
use std::collections::HashMap;

/// A named light's constant: `lights::IDENT`, its index among the scene's lights.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct Constant {
    /// The identifier (`LEFT` for `Left`, `LEFT_SPOT` for `leftSpot`).
    pub ident: String,
    /// The name as the scene writes it.
    pub name: String,
    /// The index of the first placed light of that name, in scene order.
    pub index: usize,
}

/// The named lights of a scene, each as the constant the bake writes for it, and what a
/// firmware addressing them by name should know.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Names {
    constants: Vec<Constant>,
    warnings: Vec<String>,
}

impl Names {
    /// The names of `lights`, in order of each name's first light: one [`Constant`] per
    /// distinct name, for its first light. A warning for each name more than one placed light
    /// has (it addresses the first), and for each name whose identifier another name already
    /// takes (it gets `_2`, `_3`, …). Linear in the lights and their names' lengths.
    pub fn of(lights: &[PlacedLight<'_>]) -> Names {
        // Each name's first light and how many lights have it, in order of first light.
        let mut seen: HashMap<&str, usize> = HashMap::new();
        let mut firsts: Vec<(&str, usize, usize)> = Vec::new();
        for (index, light) in lights.iter().enumerate() {
            let Some(name) = light.name else { continue };
            match seen.get(name) {
                Some(&i) => firsts[i].2 += 1,
                None => {
                    seen.insert(name, firsts.len());
                    firsts.push((name, index, 1));
                }
            }
        }
        let mut names = Names::default();
        let positions = Positions::new();
        // Each identifier given, and the name it was given for.
        let mut taken: HashMap<String, &str> = HashMap::new();
        let mut suffixes: HashMap<String, usize> = HashMap::new();
        for (name, index, count) in firsts {
            let base = identifier(name);
            let mut ident = base.clone();
            if let Some(&other) = taken.get(&base) {
                let next = suffixes.entry(base.clone()).or_insert(2);
                while taken.contains_key(&format!("{base}_{next}")) {
                    *next += 1;
                }
                ident = format!("{base}_{next}");
                *next += 1;
                names.warnings.push(format!(
                    "{}: SpotLight names `{other}` and `{name}` both make the identifier {base}: \
                     lights::{base} is `{other}`, lights::{ident} is `{name}` (an identifier \
                     keeps the ASCII letters and digits, in upper case, words split by `_`)",
                    lights[index].origin
                ));
            }
            if count > 1 {
                names.warnings.push(format!(
                    "{count} placed SpotLights are named `{name}`: lights::{ident} addresses the \
                     first, {} (give each light a DEF name of its own to address it)",
                    describe(&lights[index], &positions)
                ));
            }
            taken.insert(ident.clone(), name);
            names.constants.push(Constant {
                ident,
                name: name.to_string(),
                index,
            });
        }
        names
    }

    /// One constant per distinct name, in order of each name's first light.
    pub fn constants(&self) -> &[Constant] {
        &self.constants
    }

    /// The names shared by several lights, and the identifiers two names would make.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

/// `name` as an upper-case Rust identifier: its ASCII letters (upper-cased) and digits, a `_`
/// for each run of other characters and between a lower-case letter or digit and an upper-case
/// one (`leftSpot` → `LEFT_SPOT`, `Spot-1` → `SPOT_1`), without `_` at either end; `LIGHT_`
/// before one that would start with a digit or be empty. Upper case is never a keyword, and
/// no character of the file but these reaches the source.
pub fn identifier(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    let mut prev: Option<char> = None;
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            let boundary = c.is_ascii_uppercase()
                && prev.is_some_and(|p| p.is_ascii_lowercase() || p.is_ascii_digit());
            if boundary && !out.ends_with('_') {
                out.push('_');
            }
            out.push(c.to_ascii_uppercase());
        } else if !out.is_empty() && !out.ends_with('_') {
            out.push('_');
        }
        prev = Some(c);
    }
    while out.ends_with('_') {
        out.pop();
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert_str(0, "LIGHT_");
    }
    if out.ends_with('_') {
        out.pop();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::identifier;

    #[test]
    fn identifiers_are_upper_case_ascii_words() {
        for (name, ident) in [
            ("Left", "LEFT"),
            ("leftSpot", "LEFT_SPOT"),
            ("Spot-1", "SPOT_1"),
            ("spot1Wash", "SPOT1_WASH"),
            ("LEDBar", "LEDBAR"),
            ("Left__Spot", "LEFT_SPOT"),
            ("_x_", "X"),
            ("1st", "LIGHT_1ST"),
            ("_", "LIGHT"),
            ("*/fn_x()/*\u{202e}", "FN_X"),
            ("Spöt", "SP_T"),
            ("self", "SELF"),
        ] {
            assert_eq!(identifier(name), ident, "{name:?}");
        }
    }
}
