//! Where the lights and LEDs are in the world, for drawing: a light's location and direction,
//! its aim point and cone, the LEDs' positions.

use super::Session;
use spotlight::{Placed, I16F16};

impl Session {
    /// Where each light is and points in the world (its direction as last aimed), for drawing.
    pub fn world(&self, index: usize) -> ([f64; 3], [f64; 3]) {
        let l = &self.lights[index];
        let mut light = l.light;
        if let Some(d) = self.aims.get(&index) {
            light.direction = d.map(I16F16::to_num::<f32>);
        }
        let placed = (light, l.ancestors);
        (placed.world_location(), placed.world_direction())
    }

    /// Light `index`'s aim point (where its axis meets the floor z = 0, or 3 units along it)
    /// and its cone's rim there: the local cone of half-angle `cutOffAngle` mapped to the world
    /// by its ancestors, so a non-uniform scale draws the ellipse it lights.
    pub fn cone(&self, index: usize) -> ([f64; 3], Vec<[f64; 3]>) {
        let l = &self.lights[index];
        let (apex, axis) = self.world(index);
        let t = if axis[2] < -1e-6 {
            -apex[2] / axis[2]
        } else {
            3.0
        };
        let t = if t.is_finite() && t > 0.05 {
            t.min(50.0)
        } else {
            3.0
        };
        let aim = [0, 1, 2].map(|k| apex[k] + t * axis[k]);
        let mut d = l.light.direction.map(f64::from);
        if let Some(a) = self.aims.get(&index) {
            d = a.map(I16F16::to_num::<f64>);
        }
        let n = d.iter().map(|v| v * v).sum::<f64>().sqrt();
        let d = d.map(|v| v / n);
        let linear = |v: [f64; 3]| l.ancestors.apply_linear(v);
        let world_len = linear(d).iter().map(|v| v * v).sum::<f64>().sqrt();
        let len = if world_len > 0.0 { t / world_len } else { t };
        // Two unit vectors across the local axis.
        let pick = if d[0].abs() < 0.9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let e1 = cross(d, pick);
        let m = e1.iter().map(|v| v * v).sum::<f64>().sqrt();
        let e1 = e1.map(|v| v / m);
        let e2 = cross(d, e1);
        let tan = f64::from(l.light.cut_off_angle).tan().min(20.0);
        let location = l.light.location.map(f64::from);
        let rim = (0..24)
            .map(|k| {
                let u = k as f64 * core::f64::consts::TAU / 24.0;
                let local: [f64; 3] = [0, 1, 2].map(|c| {
                    location[c] + len * (d[c] + tan * (u.cos() * e1[c] + u.sin() * e2[c]))
                });
                l.ancestors.apply(local)
            })
            .collect();
        (aim, rim)
    }

    /// The LEDs' positions in metres, as f32 triples, for drawing.
    pub fn positions(&self) -> Vec<f32> {
        self.points
            .iter()
            .flat_map(|p| spotlight::point_to_f64(*p).map(|v| v as f32))
            .collect()
    }
}
