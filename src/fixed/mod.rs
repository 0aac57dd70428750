//! The whole model in integer arithmetic, for chips without an FPU (Cortex-M0/M0+, RV32IMC):
//! fixed-point points and directions, a shader bound once from an ordinary [`Scene`] and
//! [`Material`], and the LED output step.
//!
//! ```
//! use phong::fixed::{self, Direction, Point};
//! use phong::led::LedOutput;
//! use phong::{Attenuation, Light, Material, Rgb, Scene, Vec3};
//!
//! let lamp = [Light::point(Vec3::new(0.0_f32, 0.5, 1.0), Rgb::splat(1.0),
//!                          Attenuation::clamped(1.0, 0.0, 2.0)?)?];
//! let scene = Scene::new(Rgb::splat(0.02), &lamp)?;
//! let paint = Material::new(Rgb::splat(1.0), Rgb::from([1.0, 0.6, 0.2]), Rgb::splat(0.3), 16.0)?;
//! // Bound once per frame (the conversion runs in floating point, once):
//! let shader = fixed::Shader::<3, 4>::new(&scene, &paint)?;
//! let out = fixed::Output::new(&LedOutput::new().with_brightness(0.5)?)?;
//! // Per LED, integer arithmetic only:
//! let (led, normal, eye) = (Point::new(Vec3::new(0.1_f32, 0.0, 0.0))?,
//!                           Direction::new(Vec3::new(0.0_f32, 0.0, 1.0))?,
//!                           Point::new(Vec3::new(0.0_f32, 0.0, 2.0))?);
//! let rgb: [u8; 3] = out.encode(shader.shade(led, normal, eye));
//!
//! // Within one 8-bit step of the exact f64 evaluation (see "Accuracy" below):
//! let exact = LedOutput::<f32>::new().with_brightness(0.5)?.encode(scene.shade(
//!     &paint, Vec3::new(0.1, 0.0, 0.0), Vec3::Z, Vec3::new(0.0, 0.0, 2.0)));
//! for (a, b) in rgb.iter().zip(exact) {
//!     assert!(a.abs_diff(b) <= 1);
//! }
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! # Formats and ranges ([decision 10](crate#decisions-where-the-lecture-is-silent))
//!
//! The fixed-point path is the same model ([decisions 1–9](crate#decisions-where-the-lecture-is-silent) hold: clamps, back faces, ν = 0,
//! degenerate geometry contributes nothing, never a panic) on validated integer data:
//!
//! | quantity | format | accepted range |
//! | --- | --- | --- |
//! | points, the eye, light positions ([`Point`]) | Q8.24 (`i32`, `1.0 = 2²⁴`) | every coordinate `|x| < 64` ([`POSITION_LIMIT`]) |
//! | normals ([`Direction`]) | a unit vector in Q30, normalised once from any `i32` or float vector | any; zero is degenerate |
//! | unit vectors, cosines, `t^ν` | Q30 inside, Q31 as factors | `[−1, 1]` |
//! | `I·R` products per band | Q7.25 | see the sum below |
//! | shaded light ([`Shader::shade`]) | Q8.24 (`u32`, [`ONE`] `= 2²⁴`) | `[0, 64)` |
//! | ν | integer | `0..=65 535` ([`SHININESS_LIMIT`]) |
//! | attenuation `c_i·max(f_l)` | 32-bit mantissa, own exponent (down to 2⁻⁴⁸) | `< 256` each |
//!
//! [`Shader::new`] refuses what does not fit with the crate's usual [`Error`]: a coordinate
//! out of range ([`Problem::NotBelow`]), a non-integer ν ([`Problem::NotInteger`]), a band
//! whose most reflected light `E + I_a·R_a + Σ_l max(f_l)·I_l·(R_d + R_w)` exceeds
//! [`LIGHT_LIMIT`] ([`Field::FixedLight`], naming the light), more lights than the shader's
//! capacity `L` ([`Field::SceneLights`]). With every sum at most 63, no integer operation can
//! overflow: each product is the high word of a 32×32 product of operands below 2³¹, and the
//! per-band sum of at most `63·2²⁴ < 2³⁰`. Positions within `±64` keep every difference below
//! 2³¹ and every distance below 2³².
//!
//! Values below the formats' resolution round to 0 (a coefficient product below 2⁻²⁶, a
//! coordinate below 2⁻²⁵). OpenGL attenuation is supported: its largest factor `1/c0` is
//! folded into the products, so the kernel only ever evaluates `min(1, 1/x)`.
//!
//! # How it computes
//!
//! Every product is the high word of a 32×32 multiply built from three 16×16 multiplies (a
//! Cortex-M0 has no 32×32→64 multiply); vectors are normalised by an integer inverse square
//! root (a 98-entry knot table with linear interpolation and one Newton step, relative error
//! 1.1·10⁻⁸, measured). A normal is normalised once, when its [`Direction`] is made; per call
//! [`Shader::shade`] normalises the light directions and, only once a light faces the point,
//! the eye direction (an LED that faces away from every light costs less than half of one
//! that faces a light: the README's chip table). The mirror cosine is
//! `v·s = 2(n·r)(n·v) − r·v` (no cancellation issue: fixed point has uniform absolute
//! resolution, 2⁻²⁸ here; its error is about 2⁻²²·³, from the three dot products'
//! truncation); the power is repeated squaring (ν is an integer); the attenuation's
//! reciprocal is the square of the inverse square root; a spot light's cosine is one more
//! dot product, OpenGL's `c^e` the same repeated squaring, glTF's `t²` one square. The code
//! is the definition: a Cortex-M0, a Cortex-M4F, an RV32IMC core and the host compute the
//! same bits (the repository's `firmware/run` checks it on all three in QEMU).
//!
//! Why its own operations and not the `fixed` crate's types behind a feature: the crate's
//! scalar trait [`Real`] is a floating-point interface (ε, `MAX`, `exp`, `ln_1p`, bit-level
//! seeds; sealed, so that every documented error bound stays closed), which a fixed-point
//! type cannot honour; and the model needs mixed formats (Q8.24 geometry, Q30 unit vectors,
//! Q7.25 products, Q31 factors) with 32-bit high-word products, where one-format fixed-point
//! arithmetic would convert at every step and widen each product to 64 bits (a library call
//! on a Cortex-M0). The few operations written here are exact or bounded, tested against
//! 64-bit arithmetic, and add no dependency.
//!
//! # Accuracy
//!
//! After the LED output step ([`Output`], linear gamma), the fixed-point 8-bit values are
//! within ±1 of the exact f64 evaluation's everywhere and equal in more than 99.9 % of bands,
//! on the accuracy example's 512 scenes and on the firmware's LED ring; the counts are in
//! [`precision`](crate::precision) ("Fixed point"), enforced by the repository's
//! `tests/fixed.rs` in both directions.

mod arith;
mod output;
mod spot;

pub use output::Output;

use crate::model::error::{Error, Field, Problem};
use crate::model::light::Source;
use crate::{EffectSet, Full};
use crate::{Material, Real, Scene, Specular, Vec3};
use arith::{
    Coefficient, dot, falloff, mul_ss, mul_su, mul_uu, normalise, normalise_inline, power,
};
use core::marker::PhantomData;
use spot::Spot;

/// `1.0` of the shaded light [`Shader::shade`] returns (Q8.24).
pub const ONE: u32 = 1 << 24;
/// Every coordinate of a [`Point`] is below this in magnitude (`2⁶`).
pub const POSITION_LIMIT: f64 = 64.0;
/// A band's most reflected light, `E + I_a·R_a + Σ_l max(f_l)·I_l·(R_d + R_w)`, is at most this.
pub const LIGHT_LIMIT: f64 = 63.0;
/// The largest ν the fixed-point path takes (an integer).
pub const SHININESS_LIMIT: u32 = 65_535;

/// `x` in Q`bits`, rounded to nearest (halves away from 0); `|x|·2^bits < 2³²` by the
/// caller's check.
#[expect(clippy::cast_possible_truncation, reason = "the callers bound x")]
#[inline(never)]
fn to_q(x: f64, bits: i32) -> i64 {
    let scaled = x * f64::from(1u32 << bits); // exact: a power of two
    (if scaled < 0.0 {
        scaled - 0.5
    } else {
        scaled + 0.5
    }) as i64
}

/// A point (a surface point, the eye, a light position) in Q8.24: every coordinate in
/// `(−64, 64)`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Point([i32; 3]);

impl Point {
    /// The point nearest to `p` (each coordinate rounded to a multiple of 2⁻²⁴).
    ///
    /// # Errors
    /// A coordinate that is not finite, or not below [`POSITION_LIMIT`] in magnitude:
    /// [`Field::FixedPoint`] with the component and the value.
    ///
    /// ```
    /// use phong::fixed::Point;
    /// use phong::{Field, Problem, Vec3};
    /// assert_eq!(Point::new(Vec3::new(1.0_f32, -0.5, 0.0))?.raw(), [1 << 24, -(1 << 23), 0]);
    /// let e = Point::new(Vec3::new(0.0_f64, 64.0, 0.0)).unwrap_err();
    /// assert_eq!((e.field(), e.index(), e.problem()), (Field::FixedPoint, Some(1), Problem::NotBelow { limit: 64.0 }));
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn new<T: Real>(p: Vec3<T>) -> Result<Self, Error> {
        Self::in_field(p, Field::FixedPoint)
    }

    fn in_field<T: Real>(p: Vec3<T>, field: Field) -> Result<Self, Error> {
        let mut raw = [0i32; 3];
        for (axis, (c, out)) in <[T; 3]>::from(p).into_iter().zip(&mut raw).enumerate() {
            let v = c.to_f64();
            if !c.is_finite() {
                return Err(Error::new(field, Some(axis), v, Problem::NotFinite));
            }
            // Rounded to Q8.24 first (within ±128 the units fit an i64), then limited once:
            // a coordinate just below 64 can round to 2³⁰ units.
            *out = Self::coordinate(field, axis, to_q(v.clamp(-128.0, 128.0), 24), v)?;
        }
        Ok(Self(raw))
    }

    /// `units` of 2⁻²⁴ as a coordinate when below 2³⁰ in magnitude (`value` for the error).
    fn coordinate(field: Field, axis: usize, units: i64, value: f64) -> Result<i32, Error> {
        match i32::try_from(units) {
            Ok(c) if c.unsigned_abs() < 1 << 30 => Ok(c),
            _ => Err(Error::new(
                field,
                Some(axis),
                value,
                Problem::NotBelow {
                    limit: POSITION_LIMIT,
                },
            )),
        }
    }

    /// A point from its Q8.24 coordinates (`1.0 = 2²⁴`).
    ///
    /// # Errors
    /// A coordinate of magnitude `2³⁰` or more: [`Field::FixedPoint`], with the coordinate's
    /// value (`raw/2²⁴`, e.g. −64 for `−2³⁰`).
    ///
    /// ```
    /// use phong::fixed::Point;
    /// assert!(Point::from_raw([(1 << 30) - 1, 0, -(1 << 30) + 1]).is_ok());
    /// assert!(Point::from_raw([0, 1 << 30, 0]).is_err());
    /// ```
    pub fn from_raw(raw: [i32; 3]) -> Result<Self, Error> {
        for (axis, c) in raw.into_iter().enumerate() {
            Self::coordinate(
                Field::FixedPoint,
                axis,
                i64::from(c),
                f64::from(c) / f64::from(ONE),
            )?;
        }
        Ok(Self(raw))
    }

    /// The Q8.24 coordinates.
    #[must_use]
    pub const fn raw(self) -> [i32; 3] {
        self.0
    }

    /// `self − other`, exact (both within ±2³⁰).
    const fn minus(self, other: Self) -> [i32; 3] {
        [
            self.0[0] - other.0[0],
            self.0[1] - other.0[1],
            self.0[2] - other.0[2],
        ]
    }
}

/// A direction (a surface normal), held as a unit vector in Q30: it is normalised once, when
/// it is made, so that [`Shader::shade`] does not normalise it per call (an LED's normal is
/// fixed: build its `Direction` once). The zero vector is accepted and is degenerate (no
/// diffuse and no specular light, [decision 5](crate#decisions-where-the-lecture-is-silent)).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Direction([i32; 3]);

impl Direction {
    /// The direction of `v`: `v` scaled by a power of two so that its largest component has
    /// magnitude in `[2²⁹, 2³⁰)` and rounded (relative error below 2⁻²⁹ per component), then
    /// normalised as [`from_raw`](Self::from_raw) does.
    ///
    /// # Errors
    /// A component that is NaN or ±∞: [`Field::FixedDirection`].
    ///
    /// ```
    /// use phong::fixed::Direction;
    /// use phong::Vec3;
    /// assert_eq!(Direction::new(Vec3::new(0.0_f32, 0.0, 3.0))?, Direction::from_raw([0, 0, 3]));
    /// assert_eq!(Direction::new(Vec3::<f64>::ZERO)?.raw(), [0, 0, 0]);
    /// assert!(Direction::new(Vec3::new(f32::NAN, 0.0, 1.0)).is_err());
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn new<T: Real>(v: Vec3<T>) -> Result<Self, Error> {
        let c = <[T; 3]>::from(v);
        for (axis, x) in c.into_iter().enumerate() {
            if !x.is_finite() {
                return Err(Error::new(
                    Field::FixedDirection,
                    Some(axis),
                    x.to_f64(),
                    Problem::NotFinite,
                ));
            }
        }
        let f = c.map(Real::to_f64);
        let m = f.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if m == 0.0 {
            return Ok(Self([0; 3]));
        }
        // 2^k·m in [2²⁹, 2³⁰): k from m's exponent (m ≥ 2⁻¹⁰⁷⁴, so k is at most 1103).
        let mut scale = 1.0f64;
        let mut s = m;
        while s >= f64::from(1u32 << 30) {
            s *= 0.5;
            scale *= 0.5;
        }
        while s < f64::from(1u32 << 29) {
            s *= 2.0;
            scale *= 2.0;
        }
        #[expect(clippy::cast_possible_truncation, reason = "below 2³⁰ by the scale")]
        let raw = f.map(|x| {
            let y = x * scale;
            (if y < 0.0 { y - 0.5 } else { y + 0.5 }) as i32
        });
        Ok(Self::from_raw(raw))
    }

    /// The direction of the integer vector `raw` (any, including `i32::MIN`): normalised to
    /// a unit vector in Q30 by the fixed-point path's integer normalisation (each component
    /// within 2.7·10⁻⁸, 29 units of 2⁻³⁰, of the exact unit vector's: the inverse square
    /// root's 1.2·10⁻⁸ plus the products' truncation); the zero vector stays zero.
    ///
    /// ```
    /// use phong::fixed::Direction;
    /// let within = |got: i32, exact: f64| (f64::from(got) - exact * 2f64.powi(30)).abs() <= 29.0;
    /// let [x, y, z] = Direction::from_raw([0, -7, 0]).raw();
    /// assert!(x == 0 && within(y, -1.0) && z == 0);
    /// let [x, y, z] = Direction::from_raw([3, 4, 0]).raw();
    /// assert!(within(x, 0.6) && within(y, 0.8) && z == 0);
    /// assert_eq!(Direction::from_raw([0; 3]).raw(), [0; 3]);
    /// ```
    #[must_use]
    pub fn from_raw(raw: [i32; 3]) -> Self {
        Self(normalise(raw).unwrap_or([0; 3]))
    }

    /// The unit vector in Q30 (`1.0 = 2³⁰`), or zero for a degenerate direction.
    #[must_use]
    pub const fn raw(self) -> [i32; 3] {
        self.0
    }
}

/// One light of a bound [`Shader`], in the kernel's formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Lamp<const N: usize> {
    /// A light position (Q8.24) or the unit vector towards a directional light (Q30).
    at: [i32; 3],
    positional: bool,
    /// Evaluate the attenuation (a positional light whose factor is not constant 1).
    falls: bool,
    /// `c_i·max(f_l)`, each with its own exponent: the kernel evaluates
    /// `min(1, 1/(c0' + c1'·d + c2'·d²))`.
    c: [Coefficient; 3],
    /// `max(f_l)·I_l·R_d` and `max(f_l)·I_l·R_w` per band, Q7.25.
    diffuse: [i32; N],
    specular: [i32; N],
    /// The light's cone, if it is a spot light.
    spot: Option<Spot>,
}

/// A scene and a material bound in fixed point: per point, [`shade`](Self::shade) runs
/// integer arithmetic only. `N` bands, room for `L` lights, and the compile-time effect set
/// `E` (default [`Full`]: every term the data calls for), as [`crate::Shader::effects`]:
/// `Shader::<N, L, E>::new` binds only `E`'s terms, so that a firmware built for a smaller
/// set carries neither their conversion nor their validation.
///
/// Build it once per frame (or whenever a light moves) with [`new`](Self::new): the
/// conversion is floating point (soft float on an FPU-less chip: a few thousand instructions
/// per light, once), the shading is not.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shader<const N: usize, const L: usize, E = Full> {
    /// The constant part for `E`'s terms: `E + I_a·R_a`, `I_a·R_a`, `E` or 0, each part
    /// rounded to Q8.24 apart (so that without emission it is the very bits of `I_a·R_a`
    /// alone, whichever set).
    ambient: [i32; N],
    lamps: [Lamp<N>; L],
    count: usize,
    nu: u32,
    blinn: bool,
    /// Some light has a specular product above 0.
    specular: bool,
    effects: PhantomData<E>,
}

impl<const N: usize, const L: usize, E: EffectSet> Shader<N, L, E> {
    /// Binds `scene` and `material` for the terms of `E` ([decision 10](crate#decisions-where-the-lecture-is-silent)'s formats and ranges);
    /// `Shader::<N, L>::new` binds every term ([`Full`]).
    ///
    /// Only `E`'s terms are converted and checked, as a compile-time set shades only its
    /// terms ([`crate::Shader::effects`]): without diffuse and specular light no light is
    /// bound (the count is not checked either), without attenuation every light shades at
    /// `f_l = 1` (its coefficients and range are not looked at), without cones none is
    /// bound, without specular light ν is not, without [`Effects::light_ambient`](crate::Effects::light_ambient) a light's
    /// ambient part is ignored.
    ///
    /// # Errors
    /// More than `L` lights ([`Field::SceneLights`], [`Problem::TooLarge`] with the count); a
    /// light position out of range ([`Field::LightPosition`]); ν not an integer
    /// ([`Problem::NotInteger`]) or above [`SHININESS_LIMIT`]; an attenuation coefficient
    /// whose `c_i·max(f_l)` reaches 256 ([`Field::AttenuationLinear`] and its siblings); a
    /// band whose most reflected light exceeds [`LIGHT_LIMIT`] ([`Field::FixedLight`], with the
    /// band and the light that took it over; the sum of `E`'s terms); a positional spot light whose OpenGL cone has an
    /// exponent that is not an integer ([`Field::SpotExponent`], [`Problem::NotInteger`], with
    /// the light: the kernel's power is repeated squaring, as for ν); a light with glTF's range
    /// ([`Field::AttenuationRange`], [`Problem::Unsupported`], with the light: the window has
    /// no integer form here); a light with an ambient part ([`Light::with_colors`](crate::Light::with_colors),
    /// [`Field::LightAmbient`], [`Problem::Unsupported`], with the light and the first non-zero
    /// band: it would be one more attenuated term per light and point, which the chips' flash
    /// has no room for). A light's separate specular intensity is supported: it only changes
    /// the products bound here. Each only where `E` has the term it belongs to (above).
    ///
    /// ```
    /// use phong::fixed::Shader;
    /// use phong::{AmbientOnly, Field, Light, Material, Problem, Rgb, Scene, Vec3};
    /// let lights = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Rgb::splat(40.0))?];
    /// let scene = Scene::new(Rgb::splat(0.0), &lights)?;
    /// let m = Material::new(Rgb::splat(0.0), Rgb::splat(1.0), Rgb::splat(1.0), 10.5)?;
    /// let e = Shader::<3, 1>::new(&scene, &m).unwrap_err();
    /// assert_eq!((e.field(), e.problem()), (Field::MaterialShininess, Problem::NotInteger));
    /// let m = Material::new(Rgb::splat(0.0), Rgb::splat(1.0), Rgb::splat(1.0), 10.0)?;
    /// let e = Shader::<3, 1>::new(&scene, &m).unwrap_err();
    /// assert_eq!((e.field(), e.light()), (Field::FixedLight, Some(0)));
    /// assert_eq!(e.to_string(), "the most light the fixed-point path can return, \
    ///     E + I_a·R_a + Σ max(f_l)·I_l·(R_d + R_w), in band 0 is 80 with light 0, but it must be at most 63");
    /// assert!(Shader::<3, 0>::new(&scene, &m).is_err()); // no room for the light
    /// // The ambient term alone binds no light: none is too bright, none needs room.
    /// assert!(Shader::<3, 0, AmbientOnly>::new(&scene, &m).is_ok());
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn new<T: Real>(scene: &Scene<'_, T, N>, material: &Material<T, N>) -> Result<Self, Error> {
        let fx = E::EFFECTS;
        let lights = if fx.diffuse || fx.specular {
            scene.lights()
        } else {
            &[]
        };
        if lights.len() > L {
            #[expect(
                clippy::cast_precision_loss,
                reason = "a slice length, shown in an error"
            )]
            return Err(Error::new(
                Field::SceneLights,
                None,
                lights.len() as f64,
                Problem::TooLarge { limit: L as f64 },
            ));
        }
        let nu = if fx.specular {
            shininess(material.shininess())?
        } else {
            0
        };
        let mut sums = [0.0f64; N];
        let mut ambient = [0i32; N];
        for b in 0..N {
            let product = if fx.ambient {
                scene.ambient()[b].to_f64() * material.ambient()[b].to_f64()
            } else {
                0.0
            };
            let emission = if fx.emission {
                material.emission()[b].to_f64()
            } else {
                0.0
            };
            sums[b] = product + emission;
            within_limit(sums[b], b, None)?;
            // Each at most the checked sum (both ≥ 0): in range, and so is their sum.
            #[expect(clippy::cast_possible_truncation, reason = "x ≤ 63: below 2³¹ in Q24")]
            let q = |on: bool, x: f64| if on { to_q(x, 24) as i32 } else { 0 };
            ambient[b] = q(fx.ambient, product) + q(fx.emission, emission);
        }
        let dark = Lamp {
            at: [0; 3],
            positional: false,
            falls: false,
            c: [Coefficient {
                m: 0,
                e: Coefficient::MAX_EXPONENT,
            }; 3],
            diffuse: [0; N],
            specular: [0; N],
            spot: None,
        };
        let mut lamps = [dark; L];
        for (l, (light, lamp)) in lights.iter().zip(&mut lamps).enumerate() {
            // A directional light's cone too is evaluated per point (its factor is the same
            // everywhere): found here, its code would be in every binding, also of the sets
            // without cones, and the spot factor of a cone is one call per lit light.
            if fx.spot {
                lamp.spot = Spot::of(light.cone()).map_err(|e| e.of_light(l))?;
            }
            // A light's ambient part (decision 20) has no term here.
            let a = light.ambient_intensity();
            if let Some(b) = (0..N).find(|&b| fx.light_ambient && a[b] != T::ZERO) {
                return Err(Error::new(
                    Field::LightAmbient,
                    Some(b),
                    a[b].to_f64(),
                    Problem::Unsupported,
                )
                .of_light(l));
            }
            let mut m = 1.0;
            match *light.source() {
                Source::Point {
                    position,
                    attenuation,
                } => {
                    lamp.at = Point::in_field(position, Field::LightPosition)
                        .map_err(|e| e.of_light(l))?
                        .raw();
                    lamp.positional = true;
                    if fx.attenuation {
                        // glTF's range window (decision 17) has no integer form here.
                        if let Some(r) = attenuation.range() {
                            return Err(Error::new(
                                Field::AttenuationRange,
                                None,
                                r.to_f64(),
                                Problem::Unsupported,
                            )
                            .of_light(l));
                        }
                        lamp.falls = !attenuation.is_none();
                        m = attenuation.max_factor().to_f64();
                        let c = [
                            attenuation.constant(),
                            attenuation.linear(),
                            attenuation.quadratic(),
                        ];
                        let fields = [
                            Field::AttenuationConstant,
                            Field::AttenuationLinear,
                            Field::AttenuationQuadratic,
                        ];
                        for i in 0..3 {
                            let v = c[i].to_f64() * m;
                            if !(v < 256.0) {
                                return Err(Error::new(
                                    fields[i],
                                    None,
                                    c[i].to_f64(),
                                    Problem::NotBelow { limit: 256.0 / m },
                                )
                                .of_light(l));
                            }
                            lamp.c[i] = coefficient(v);
                        }
                    }
                }
                Source::Directional { towards_light } => {
                    lamp.at = Direction::new(towards_light)?.0;
                }
            }
            #[allow(clippy::needless_range_loop, reason = "four arrays, one band index")]
            for b in 0..N {
                // OpenGL's d_cl and s_cl (decision 20): the same for the lecture's light, whose
                // product is not formed twice (a soft-float multiplication on the Cortex-M0).
                let (d, s) = (light.intensity()[b], light.specular_intensity()[b]);
                let id = m * d.to_f64();
                let is = if s == d { id } else { m * s.to_f64() };
                let kd = if fx.diffuse {
                    id * material.diffuse()[b].to_f64()
                } else {
                    0.0
                };
                let kw = if fx.specular {
                    is * material.specular()[b].to_f64()
                } else {
                    0.0
                };
                sums[b] += kd + kw;
                within_limit(sums[b], b, Some(l))?;
                lamp.diffuse[b] = checked_q(kd, 25, b, Some(l))?;
                lamp.specular[b] = checked_q(kw, 25, b, Some(l))?;
            }
        }
        Ok(Self {
            ambient,
            specular: lamps.iter().any(|l| l.specular.iter().any(|&k| k != 0)),
            lamps,
            count: lights.len(),
            nu,
            blinn: material.specular_model() == Specular::BlinnPhong,
            effects: PhantomData,
        })
    }
}

/// `v` in `[0, 256)` as `m·2^−(24 + e)` with the largest `e ≤ 24` that keeps `m` below 2³²
/// (`e` from `v`'s binary exponent, then one check for the rounding edge).
#[inline(never)]
fn coefficient(v: f64) -> Coefficient {
    let max = Coefficient::MAX_EXPONENT;
    // v in [2^k, 2^(k+1)): m = v·2^(24+e) < 2³² for e ≤ 7 − k.
    let k = ((v.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    #[expect(
        clippy::cast_sign_loss,
        clippy::cast_possible_wrap,
        reason = "max is 24, and the value is clamped to 0..=24"
    )]
    let mut e = (7 - k).clamp(0, max as i32) as u32;
    let scaled = |e: u32| v * f64::from(1u32 << 24) * f64::from(1u32 << e);
    // m = round(scaled(e)) reaches 2³² (one past u32) only within half a unit of it.
    if e > 0 && scaled(e) + 0.5 >= 4_294_967_296.0 {
        e -= 1;
    }
    #[allow(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "in [0, 2³²)"
    )]
    let m = (scaled(e) + 0.5) as u32;
    Coefficient { m, e }
}

/// ν as an integer in `0..=SHININESS_LIMIT`.
fn shininess<T: Real>(nu: T) -> Result<u32, Error> {
    let v = nu.to_f64();
    let reject = |problem| Err(Error::new(Field::MaterialShininess, None, v, problem));
    if v > f64::from(SHININESS_LIMIT) {
        return reject(Problem::TooLarge {
            limit: f64::from(SHININESS_LIMIT),
        });
    }
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "validated ν ≥ 0 and ≤ 65 535"
    )]
    let n = v as u32;
    if f64::from(n) == v {
        Ok(n)
    } else {
        reject(Problem::NotInteger)
    }
}

/// `x ≥ 0` in Q`bits`, if it is at most [`LIGHT_LIMIT`] (one product of a band's sum).
#[inline(never)]
fn checked_q(x: f64, bits: i32, band: usize, light: Option<usize>) -> Result<i32, Error> {
    within_limit(x, band, light)?;
    #[expect(clippy::cast_possible_truncation, reason = "x ≤ 63: below 2³¹ in Q25")]
    Ok(to_q(x, bits) as i32)
}

/// `Ok` if `x` (a band's running sum, or one product of it) is at most [`LIGHT_LIMIT`]. Apart
/// from the conversion: a sum is only checked, and a soft-float conversion whose result is
/// dropped costs the Cortex-M0 some 600 instructions.
fn within_limit(x: f64, band: usize, light: Option<usize>) -> Result<(), Error> {
    if x <= LIGHT_LIMIT {
        return Ok(());
    }
    let e = Error::new(
        Field::FixedLight,
        Some(band),
        x,
        Problem::TooLarge { limit: LIGHT_LIMIT },
    );
    Err(light.map_or(e, |l| e.of_light(l)))
}

impl<const N: usize, const L: usize, E: EffectSet> Shader<N, L, E> {
    /// The light leaving `point` towards `eye` per band, in Q8.24 (`ONE = 2²⁴` is 1.0): the
    /// model of the crate docs, integer arithmetic only.
    ///
    /// Decisions 1–5 hold: a light behind or exactly grazing (`n·r ≤ 0`) gives nothing; the
    /// cosines are clamped to `[0, 1]`; `x⁰ = 1`; a zero normal gives the ambient part only; a
    /// light at the point nothing; an eye at the point no specular light. Total and
    /// panic-free for every input (the types hold only values in range); no allocation.
    ///
    /// Accuracy: where the model is well-posed (no light within 10⁻³ of grazing, lights and
    /// eye at least 2⁻¹⁰ from the point, ν ≤ 1000, and for Blinn–Phong `‖r̂ + v̂‖ ≥ 0.1`: the
    /// conditions of the precision page), every band is within
    /// `B·(2⁻²⁰ + ν·2⁻²¹) + (6L + 1)·2⁻²⁴` of the exact model for the same integer inputs (`B`
    /// [decision 9](crate#decisions-where-the-lecture-is-silent)'s bound, `L` lights; the mirror cosine is within about 2⁻²²·³, which `t^ν`
    /// multiplies by up to ν; each light's two band products truncate by up to three units of
    /// the output's 2⁻²⁴; the ambient product and the emission are rounded to nearest, half a
    /// unit each), plus for each attenuated light the distance's resolution: `d` is
    /// rounded to Q8.24, which moves `f_l` by up to `f_l²·(c1 + 2c2·d)·2⁻²⁵`; and for each
    /// spot light ([decision 16](crate#decisions-where-the-lecture-is-silent)) its unspotted
    /// share `f_l·I_l·(R_d + R_w)` (attenuation alone) times `σ`: for OpenGL's cone
    /// `σ = e·2⁻²¹ + 2⁻²⁰` (`c^e` by the same repeated squaring as `t^ν`, and the cosine
    /// `c = −r̂·â` within 2⁻²² moves it by up to `e` times that; the exponent must be an
    /// integer), for glTF's smooth cone `σ = scale·2⁻²⁰ + 2⁻¹⁸` (its `t` moves by `scale` times
    /// the cosine's error plus its Q20 step, which the square doubles), a directional
    /// light's cone the same; well-posed also means no point
    /// within 10⁻³ of an OpenGL cone's edge, where the factor may switch (within the
    /// cosine's 2⁻²² of the edge either way, so that there the light's whole share may be
    /// above or below [decision 9](crate#decisions-where-the-lecture-is-silent)'s `B`,
    /// which is itself discontinuous at the edge). Outside a cone a
    /// light adds nothing, as in floating point; a compile-time set without cones
    /// ([`Effects::spot`](crate::Effects::spot)) ignores them. The
    /// repository's `fixed` fuzz target checks this bound; see the module docs for what it
    /// means after 8-bit quantisation.
    ///
    /// ```
    /// use phong::fixed::{Direction, Point, Shader, ONE};
    /// use phong::{Light, Material, Mono, Scene, Vec3};
    /// let lights = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Mono::splat(1.0))?];
    /// let scene = Scene::new(Mono::splat(0.0), &lights)?;
    /// let m = Material::new(Mono::splat(0.0), Mono::splat(0.5), Mono::splat(0.0), 1.0)?;
    /// let s = Shader::<1, 1>::new(&scene, &m)?;
    /// let p = Point::new(Vec3::<f32>::ZERO)?;
    /// let up = s.shade(p, Direction::from_raw([0, 0, 7]), p)[0];
    /// assert!(up.abs_diff(ONE / 2) <= 4);                               // cos 0 · 0.5
    /// assert_eq!(s.shade(p, Direction::from_raw([0, 0, -7]), p)[0], 0); // back face
    /// assert_eq!(s.shade(p, Direction::from_raw([0, 0, 0]), p)[0], 0);  // no normal
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[must_use]
    pub fn shade(&self, point: Point, normal: Direction, eye: Point) -> [u32; N] {
        let fx = E::EFFECTS;
        let mut out = if fx.ambient || fx.emission {
            self.ambient
        } else {
            [0; N]
        };
        // (`normal` is a unit vector already, or zero: no light terms. One OR, not a
        // comparison of arrays, which is a `memcmp` call on a Cortex-M0.)
        let [x, y, z] = normal.0;
        if (fx.diffuse || fx.specular) && x | y | z != 0 {
            self.lights(point, normal.0, eye, &mut out);
        }
        out.map(i32::unsigned_abs)
    }

    /// The light terms of every light, added to `out`.
    #[inline]
    fn lights(&self, point: Point, n: [i32; 3], eye: Point, out: &mut [i32; N]) {
        let fx = E::EFFECTS;
        let specular = fx.specular && self.specular;
        // The eye direction and n·v, once per point and only once a light reaches it (no eye
        // direction: no specular light); an LED that faces away from every light skips it.
        let mut seen: Option<Option<([i32; 3], i32)>> = None;
        for lamp in self.lamps.iter().take(self.count) {
            let (r, d) = if lamp.positional {
                match normalise_inline::<true>(Point(lamp.at).minus(point)) {
                    Some(found) => found,
                    None => continue, // the light at the point
                }
            } else {
                (lamp.at, 0)
            };
            let n_dot_r = dot(n, r); // Q28
            if n_dot_r <= 0 {
                continue; // behind or grazing: no light at all (decision 1)
            }
            // The spot factor (decision 16), where the set has cones and the light one;
            // outside the cone no light at all.
            let spot = match lamp.spot {
                Some(cone) if fx.spot => match cone.factor(r) {
                    0 => continue,
                    s => Some(s),
                },
                _ => None,
            };
            #[expect(clippy::cast_sign_loss, reason = "positive")]
            let mut lambert = (n_dot_r.min(1 << 28) as u32) << 3; // Q31
            let eye = if specular {
                *seen.get_or_insert_with(|| normalise(eye.minus(point)).map(|v| (v, dot(n, v))))
            } else {
                None
            };
            let mut highlight = match eye {
                Some((v, n_dot_v)) => {
                    let t = if self.blinn {
                        half_cosine(n, r, v)
                    } else {
                        // v·s = 2(n·r)(n·v) − r·v, s = 2(n·r)n − r
                        (mul_ss(n_dot_r << 2, n_dot_v << 2) << 1) - dot(r, v)
                    };
                    #[expect(clippy::cast_sign_loss, reason = "clamped to [0, 2²⁸]")]
                    let t = (t.clamp(0, 1 << 28) as u32) << 2; // Q30
                    power(t, self.nu) << 1 // Q31
                }
                _ => 0,
            };
            if fx.attenuation && lamp.falls {
                let g = falloff(d, lamp.c);
                lambert = mul_uu(lambert, g) << 1;
                highlight = mul_uu(highlight, g) << 1;
            }
            if let Some(s) = spot {
                lambert = mul_uu(lambert, s) << 1;
                highlight = mul_uu(highlight, s) << 1;
            }
            #[allow(clippy::needless_range_loop, reason = "three arrays, one band index")]
            for b in 0..N {
                let mut add = 0;
                if fx.diffuse {
                    add += mul_su(lamp.diffuse[b], lambert);
                }
                if fx.specular {
                    add += mul_su(lamp.specular[b], highlight);
                }
                out[b] += add; // both products ≥ 0: non-negative operands
            }
        }
    }
}

/// `n·h` (Q28) for `h = normalize(r + v)`; 0 without a half vector (`r = −v`).
#[inline]
fn half_cosine(n: [i32; 3], r: [i32; 3], v: [i32; 3]) -> i32 {
    let sum = [
        (r[0] >> 1) + (v[0] >> 1),
        (r[1] >> 1) + (v[1] >> 1),
        (r[2] >> 1) + (v[2] >> 1),
    ];
    normalise(sum).map_or(0, |h| dot(n, h))
}

#[cfg(test)]
mod tests {
    use super::coefficient;

    /// `coefficient(v)` is `v` to half a unit of its 32-bit mantissa, with the mantissa's top
    /// bit set (the largest exponent that keeps `m < 2³²`), also next to the rounding edge:
    /// `2 − 2⁻⁴⁰` would round to `m = 2³²` at `e = 7` and takes `e = 6` (`m = 2³¹`), while
    /// `(2³² − 1)·2⁻³¹` is exactly `m = 2³² − 1` at `e = 7`; next to 256 (`e = 0`) the mantissa
    /// saturates.
    #[test]
    fn coefficients_round_to_half_a_unit_with_a_full_mantissa() {
        let edge = f64::from(u32::MAX) * 2f64.powi(-31);
        for v in [
            2.0 - 2f64.powi(-40),
            edge,
            0.3,
            1.0,
            1.5,
            7.25,
            63.0,
            2.4e-4,
        ] {
            let c = coefficient(v);
            let unit = 2f64.powi(-24 - i32::try_from(c.e).unwrap());
            let back = f64::from(c.m) * unit;
            assert!((back - v).abs() <= 0.5 * unit, "{v:e}: {c:?}");
            assert!(c.m >= 1 << 31, "{v:e}: {c:?}");
        }
        let c = coefficient(2.0 - 2f64.powi(-40));
        assert_eq!((c.m, c.e), (1 << 31, 6));
        let c = coefficient(edge);
        assert_eq!((c.m, c.e), (u32::MAX, 7));
        // At e = 0 there is no coarser exponent: just below 256 the mantissa saturates at
        // 2³² − 1, within one unit.
        let top = 256.0 - 2f64.powi(-30);
        let c = coefficient(top);
        assert_eq!((c.m, c.e), (u32::MAX, 0));
        assert!((f64::from(c.m) * 2f64.powi(-24) - top).abs() <= 2f64.powi(-24));
    }
}
