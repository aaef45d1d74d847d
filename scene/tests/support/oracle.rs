//! Independent f64 geometry for the placement tests: 4×4 homogeneous matrices, row-major,
//! acting on column vectors, written out from the spec (ISO/IEC 14772-1 §6.52) and never from
//! the crate's `Affine`.

pub type M = [[f64; 4]; 4];

pub const IDENTITY: M = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// `a · b` (apply `b` first).
pub fn mul(a: &M, b: &M) -> M {
    let mut m = [[0.0; 4]; 4];
    for (r, row) in m.iter_mut().enumerate() {
        for (c, entry) in row.iter_mut().enumerate() {
            *entry = (0..4).map(|k| a[r][k] * b[k][c]).sum();
        }
    }
    m
}

/// The product of `ms`, left to right (the rightmost applies first).
pub fn product(ms: &[M]) -> M {
    ms.iter().fold(IDENTITY, |acc, m| mul(&acc, m))
}

pub fn translate(t: [f64; 3]) -> M {
    let mut m = IDENTITY;
    for i in 0..3 {
        m[i][3] = t[i];
    }
    m
}

pub fn scale(s: [f64; 3]) -> M {
    let mut m = IDENTITY;
    for i in 0..3 {
        m[i][i] = s[i];
    }
    m
}

/// Rotation by `angle` about `axis` (right-handed), by Rodrigues' formula
/// R = I + sin θ · K + (1 − cos θ) · K², K the cross-product matrix of the unit axis.
pub fn rotate([x, y, z, angle]: [f64; 4]) -> M {
    let n = (x * x + y * y + z * z).sqrt();
    if n == 0.0 {
        return IDENTITY;
    }
    let (x, y, z) = (x / n, y / n, z / n);
    let k = [[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]];
    let mut k2 = [[0.0; 3]; 3];
    for r in 0..3 {
        for c in 0..3 {
            k2[r][c] = (0..3).map(|i| k[r][i] * k[i][c]).sum();
        }
    }
    let (s, c1) = (angle.sin(), 1.0 - angle.cos());
    let mut m = IDENTITY;
    for r in 0..3 {
        for c in 0..3 {
            m[r][c] += s * k[r][c] + c1 * k2[r][c];
        }
    }
    m
}

/// A VRML97 Transform's fields, defaulting to the identity.
#[derive(Clone, Copy)]
pub struct Tf {
    pub translation: [f64; 3],
    pub rotation: [f64; 4],
    pub scale: [f64; 3],
    pub scale_orientation: [f64; 4],
    pub center: [f64; 3],
}

pub const TF: Tf = Tf {
    translation: [0.0; 3],
    rotation: [0.0, 0.0, 1.0, 0.0],
    scale: [1.0; 3],
    scale_orientation: [0.0, 0.0, 1.0, 0.0],
    center: [0.0; 3],
};

fn neg3([x, y, z]: [f64; 3]) -> [f64; 3] {
    [-x, -y, -z]
}

impl Tf {
    /// §6.52: P' = T × C × R × SR × S × −SR × −C × P.
    pub fn matrix(&self) -> M {
        let [ax, ay, az, a] = self.scale_orientation;
        product(&[
            translate(self.translation),
            translate(self.center),
            rotate(self.rotation),
            rotate(self.scale_orientation),
            scale(self.scale),
            rotate([ax, ay, az, -a]),
            translate(neg3(self.center)),
        ])
    }
}

pub fn point(m: &M, p: [f64; 3]) -> [f64; 3] {
    let mut out = [0.0; 3];
    for (r, o) in out.iter_mut().enumerate() {
        *o = m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3];
    }
    out
}

/// The linear part applied to `v`, normalised (a light's direction).
pub fn direction(m: &M, v: [f64; 3]) -> [f64; 3] {
    let mut out = [0.0; 3];
    for (r, o) in out.iter_mut().enumerate() {
        *o = m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2];
    }
    unit(out)
}

pub fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / n, v[1] / n, v[2] / n]
}
