//! What the bench runs, per backend: a light to evaluate per point and a rig to render per frame.
//!
//! A fixed tier `T` is [`Fixed<T>`] (the library's `Light<T>` and `Rig<T, 8>`). Anything with
//! `compile(&SpotLight) -> Result<_, _>` and `light(Point) -> f32` — the naive ports, or a float
//! backend of the library — becomes a row of the table with one line of [`float_row!`], which
//! gives it [`FloatRig`] (each light's output times its colour, summed, clamped to 1).

use core::marker::PhantomData;
use spotlight::Rig;
use spotlight::{Affine, Light, Point, SpotLight, Tier};

use crate::scenes::RIG_LIGHTS;

/// One light evaluated at one point.
pub trait Eval {
    type Out: Copy;
    fn eval(&self, point: Point) -> Self::Out;
}

/// A rig lighting a batch of points: one frame.
pub trait Frame {
    type Out: Copy;
    /// An initial value for the output buffer.
    fn zero() -> Self::Out;
    fn render(&self, points: &[Point], out: &mut [Self::Out]);
}

/// A row of the table: a name, how to build its light and its rig.
pub trait Backend {
    const NAME: &'static str;
    type Light: Eval;
    type Rig: Frame;
    /// `None` if the backend refuses the light.
    fn light(light: &SpotLight) -> Option<Self::Light>;
    fn rig(lights: &[(SpotLight, Affine); RIG_LIGHTS]) -> Option<Self::Rig>;
}

/// A fixed-point tier of the library.
pub struct Fixed<T>(PhantomData<T>);

impl<T: Tier> Eval for Light<T> {
    type Out = spotlight::Level<T>;
    fn eval(&self, point: Point) -> spotlight::Level<T> {
        self.at(point)
    }
}

/// A fixed tier's light evaluated in colour (`Light::color`), as an LED firmware calls it.
pub struct Colored<T: Tier>(pub Light<T>);

impl<T: Tier> Eval for Colored<T> {
    type Out = [spotlight::Level<T>; 3];
    fn eval(&self, point: Point) -> Self::Out {
        self.0.color(point)
    }
}

impl<T: Tier> Frame for Rig<T, RIG_LIGHTS> {
    type Out = [spotlight::Level<T>; 3];
    fn zero() -> Self::Out {
        [spotlight::Level::<T>::ZERO; 3]
    }
    /// Point by point (`Rig::color`): a map in no order. `Rig::render` finds the rows of an
    /// ordered map and lights them as the rows rows ("by rows") do.
    fn render(&self, points: &[Point], out: &mut [Self::Out]) {
        for (p, o) in points.iter().zip(out) {
            *o = self.color(*p);
        }
    }
}

impl<T: Tier> Backend for Fixed<T> {
    const NAME: &'static str = T::NAME;
    type Light = Light<T>;
    type Rig = Rig<T, RIG_LIGHTS>;
    fn light(light: &SpotLight) -> Option<Light<T>> {
        Light::compile(light).ok()
    }
    fn rig(lights: &[(SpotLight, Affine); RIG_LIGHTS]) -> Option<Self::Rig> {
        let mut rig = Rig::new();
        for (light, ancestors) in lights {
            rig.push(Light::compile_placed(light, ancestors).ok()?)
                .ok()?;
        }
        Some(rig)
    }
}

/// A light with `compile(&SpotLight) -> Result<_, _>` and `light(Point) -> f32`, made a
/// [`Backend`] by [`float_row!`].
pub trait FloatLight: Sized {
    const NAME: &'static str;
    fn compile(light: &SpotLight) -> Option<Self>;
    fn at(&self, point: Point) -> f32;
}

/// A float backend: its lights, and a rig of them.
pub struct Float<L>(PhantomData<L>);

/// A float backend's rig: per point, each light's output times its colour, summed per channel
/// and clamped to 1 — what a user would write around a float light.
pub struct FloatRig<L> {
    lights: [L; RIG_LIGHTS],
    colors: [[f32; 3]; RIG_LIGHTS],
}

impl<L: FloatLight> FloatRig<L> {
    pub fn color(&self, point: Point) -> [f32; 3] {
        let mut sum = [0.0f32; 3];
        for (light, color) in self.lights.iter().zip(&self.colors) {
            let arriving = light.at(point);
            for (s, c) in sum.iter_mut().zip(color) {
                *s += arriving * c;
            }
        }
        sum.map(|s| s.min(1.0))
    }
}

impl<L: FloatLight> Frame for FloatRig<L> {
    type Out = [f32; 3];
    fn zero() -> [f32; 3] {
        [0.0; 3]
    }
    fn render(&self, points: &[Point], out: &mut [[f32; 3]]) {
        for (p, o) in points.iter().zip(out) {
            *o = self.color(*p);
        }
    }
}

/// A float light evaluated at one point.
pub struct FloatEval<L>(L);

impl<L: FloatLight> Eval for FloatEval<L> {
    type Out = f32;
    fn eval(&self, point: Point) -> f32 {
        self.0.at(point)
    }
}

impl<L: FloatLight> Backend for Float<L> {
    const NAME: &'static str = L::NAME;
    type Light = FloatEval<L>;
    type Rig = FloatRig<L>;
    fn light(light: &SpotLight) -> Option<FloatEval<L>> {
        L::compile(light).map(FloatEval)
    }
    fn rig(lights: &[(SpotLight, Affine); RIG_LIGHTS]) -> Option<FloatRig<L>> {
        let mut compiled = [const { None }; RIG_LIGHTS];
        for (c, (light, ancestors)) in compiled.iter_mut().zip(lights) {
            *c = Some(L::compile(&crate::scenes::world(light, ancestors))?);
        }
        Some(FloatRig {
            lights: compiled.map(|l| l.unwrap_or_else(|| unreachable!())),
            colors: lights.map(|(light, _)| light.color),
        })
    }
}

/// `float_row!(bench, Name, "table name", path::Type)` runs the scenes for a float light type
/// (one with `compile(&SpotLight) -> Result<_, _>` and `light(&self, Point) -> f32`), wrapped
/// as `Name` (the name the profile shows); its value is the `Result` of [`Bench::backend`].
///
/// [`Bench::backend`]: crate::bench::Bench::backend
#[macro_export]
macro_rules! float_row {
    ($bench:expr, $name:ident, $label:literal, $ty:ty) => {{
        struct $name($ty);
        impl $crate::backend::FloatLight for $name {
            const NAME: &'static str = $label;
            fn compile(light: &spotlight::SpotLight) -> Option<Self> {
                <$ty>::compile(light).ok().map($name)
            }
            #[inline]
            fn at(&self, point: spotlight::Point) -> f32 {
                self.0.at(point)
            }
        }
        $bench.backend::<$crate::backend::Float<$name>>()
    }};
}
