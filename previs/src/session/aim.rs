//! Re-aiming: a light turned towards a point or along a direction in every tier at once, and
//! the checker's `--aim` arguments that give the re-aimed rig.

use super::Session;
use spotlight::{Placed, I16F16};

impl Session {
    /// Re-aims light `index` at the world point `target`: the direction from its world location
    /// to `target`, taken into its local frame and rounded to the point format (a unit vector),
    /// applied with `Light::aim` to both fixed tiers (as the checker's `--aim` does) and to the
    /// float backend and the reference as that direction.
    pub fn aim_at(&mut self, index: usize, target: [f64; 3]) -> Result<[I16F16; 3], String> {
        let l = self
            .lights
            .get(index)
            .ok_or_else(|| format!("no light {index}"))?;
        let from = (l.light, l.ancestors).world_location();
        let world: [f64; 3] = [0, 1, 2].map(|k| target[k] - from[k]);
        let inverse = l.ancestors.inverse().map_err(|e| e.to_string())?;
        let local: [f64; 3] =
            [0, 1, 2].map(|r| (0..3).map(|c| inverse[r][c] * world[c]).sum::<f64>());
        let norm = local.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(norm > 1e-9 && norm.is_finite()) {
            return Err("the aim point is at the light".into());
        }
        let direction = local.map(|v| I16F16::from_num(v / norm));
        self.aim(index, direction)?;
        Ok(direction)
    }

    /// Re-aims light `index` along `direction` in its local frame (`--aim INDEX,X,Y,Z`).
    pub fn aim(&mut self, index: usize, direction: [I16F16; 3]) -> Result<(), String> {
        let fail = |e: spotlight::CompileError| format!("light {index}: {e}");
        let f32s = direction.map(I16F16::to_num::<f32>);
        // Checked on a copy first, so that no tier is left re-aimed while another refused it.
        let mut fast = *self.fast.lights().get(index).ok_or("no such light")?;
        fast.aim(direction).map_err(fail)?;
        let mut float = self.float[index];
        float.set_direction(f32s).map_err(fail)?;
        if let Some(l) = self.fast.light_mut(index) {
            *l = fast;
        }
        if let Some(l) = self.precise.light_mut(index) {
            l.aim(direction).map_err(fail)?;
        }
        self.float[index] = float;
        self.aims.insert(index, direction);
        self.reference = self.compute_reference();
        Ok(())
    }

    /// The checker's `--aim` arguments that give this rig: `INDEX,X,Y,Z` per re-aimed light.
    pub fn aim_args(&self) -> Vec<String> {
        self.aims
            .iter()
            .map(|(i, d)| format!("{i},{},{},{}", d[0], d[1], d[2]))
            .collect()
    }
}
