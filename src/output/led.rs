//! The explicit output step for LEDs ([decision 8](crate#decisions-where-the-lecture-is-silent)): clamp to `[0, 1]`, global
//! brightness, gamma, quantisation to `[u8; N]`, an optional keep-lit rule, and RGB → RGBW.
//!
//! The evaluator returns *linear* light, possibly above 1. An LED's PWM duty is also linear in
//! emitted light, so [`Gamma::Linear`] is the physically right mapping for shaded values.
//! Apply [`Gamma::Table28`] (the smart-leds convention) or [`Gamma::Power`] when the values
//! are meant perceptually, as hand-picked colours usually are.
//!
//! # For firmware authors
//!
//! What to pick on a chip (the instruction counts and code sizes behind this advice are measured
//! by the repository's `firmware/run` under QEMU and kept in one place, the README's *Cost on
//! the chip* tables, so that no copy of them can drift):
//!
//! - **Without an FPU, use [`fixed`](crate::fixed).** On the Cortex-M0 and RV32IMC a shaded
//!   LED costs an order of magnitude fewer instructions in fixed point than in f32 soft float;
//!   its 8-bit outputs are within ±1 of the exact f64 evaluation (the counts are enforced by
//!   the repository's `tests/fixed.rs`). Bind the [`fixed::Shader`](crate::fixed::Shader) once
//!   per frame (floating point), then shade every LED in integers.
//! - **With an FPU, use f32.** On a Cortex-M4F f32 with the default knobs costs about what
//!   fixed point costs, and f64 an order of magnitude more; f32's error after 8-bit
//!   quantisation is invisible (see below); f64 buys nothing an LED can show.
//! - **On a chip, keep the default power.** The default [`FastPow`](crate::FastPow) is f32
//!   arithmetic only; the reference grade's [`Exact`](crate::Exact) forms its f32 power in f64
//!   (half an ulp), which is software arithmetic on these chips (the M4F's FPU is single
//!   precision) and costs about four times the default on the M4F (the README's chip table). [`IntegerPower`](crate::IntegerPower),
//!   [`Table<256>`](crate::Table) and [`Schlick`](crate::Schlick) save a little more where
//!   their error is acceptable. [`FastInvSqrt`](crate::FastInvSqrt) saves more on the M4F
//!   (libm's `sqrtf` is a software routine there, not the FPU's `VSQRT`) and costs more on
//!   the soft-float chips (its Newton steps are multiplications, each a routine there). The
//!   README's table has the figures.
//! - **8-bit outputs.** On the accuracy example's fixed scene set (512 scenes × 256 sphere
//!   points × 3 bands = 393 216 outputs, seeded), the f32 outputs whose [`quantise`] differs
//!   from that of the exact f64 evaluation (the repository's `tests/led_figures.rs` counts
//!   them and fails when this table says otherwise):
//!
//!   | strategy | outputs differing |
//!   | --- | --- |
//!   | `Exact` | 1 (0.0003 %): a value within an f32 rounding of a half-step |
//!   | `FastPow` | 1, the same output |
//!   | `IntegerPower` | 1, the same output (integral ν) |
//!   | `Table<1024>` | 1, the same output |
//!   | `Table<256>` | 53 (0.0135 %) |
//!   | `Schlick` | 81 328 (20.7 %): it is a different curve |
//!
//!   `FastPow`, the default, is the general-purpose choice on a chip: below one ε of f32 for
//!   every ν, f32 arithmetic only, no libm call.
//! - **Fix the effect set at compile time** with
//!   [`Shader::effects`](crate::Shader::effects), together with any other knob
//!   (`scene.shader(&m).effects::<DiffuseSpecular>()`), so unused terms never
//!   reach flash: `firmware/run` fails unless the smaller sets give smaller code (the sizes
//!   are in the README's table).
//!
//! A strip, shaded and handed to a smart-leds driver (`SmartLedsWrite` is smart-leds' trait,
//! mirrored here so the example runs without it; with the `rgb` feature,
//! `rgb_pixels::to_rgb8` makes the driver's colour type):
//!
//! ```
//! use phong::led::LedOutput;
//! use phong::{Attenuation, Full, Light, Material, Rgb, Scene, Spectrum, Vec3};
//!
//! // smart-leds' trait, in miniature: a driver takes an iterator of colours.
//! trait SmartLedsWrite {
//!     type Color;
//!     fn write<I: IntoIterator<Item = Self::Color>>(&mut self, colors: I) -> Result<(), ()>;
//! }
//! struct Ws2812 { sent: Vec<[u8; 3]> }
//! impl SmartLedsWrite for Ws2812 {
//!     type Color = [u8; 3];
//!     fn write<I: IntoIterator<Item = [u8; 3]>>(&mut self, colors: I) -> Result<(), ()> {
//!         self.sent = colors.into_iter().collect();
//!         Ok(())
//!     }
//! }
//!
//! const LEDS: usize = 30;
//! let lamp = [Light::point(Vec3::new(0.0_f32, 0.5, 1.0), Rgb::splat(1.0), Attenuation::clamped(1.0, 0.0, 2.0)?)?];
//! let scene = Scene::new(Rgb::splat(0.02), &lamp)?;
//! let paint = Material::new(Spectrum::splat(1.0), Rgb::from([1.0, 0.6, 0.2]), Rgb::splat(0.3), 16.0)?;
//! let out = LedOutput::new().with_brightness(0.5)?.keep_lit(true);
//!
//! // The strip lies along x, facing +z; the eye looks at it from the front.
//! let strip = (0..LEDS).map(|i| {
//!     let p = Vec3::new(i as f32 / LEDS as f32 - 0.5, 0.0, 0.0);
//!     out.encode(scene.shader(&paint).effects::<Full>().shade(p, Vec3::Z, Vec3::new(0.0, 0.0, 2.0)))
//! });
//! let mut driver = Ws2812 { sent: Vec::new() };
//! driver.write(strip).unwrap();
//! assert_eq!(driver.sent.len(), LEDS);
//! assert!(driver.sent[LEDS / 2][0] > driver.sent[0][0], "brightest under the lamp");
//! assert!(driver.sent.iter().all(|px| px[0] >= 1), "lit LEDs never black");
//! # Ok::<(), phong::Error>(())
//! ```

use crate::model::error::{Error, Field, Problem, check_coefficient};
use crate::{Real, Rgb, Rgbw, Spectrum};

/// smart-leds' (and Adafruit's `gamma8`) gamma-2.8 table: `round((i/255)^2.8 · 255)`,
/// derived entry by entry in this module's tests.
pub const GAMMA_2_8: [u8; 256] = [
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 5, 5, 5,
    5, 6, 6, 6, 6, 7, 7, 7, 7, 8, 8, 8, 9, 9, 9, 10, 10, 10, 11, 11, 11, 12, 12, 13, 13, 13, 14,
    14, 15, 15, 16, 16, 17, 17, 18, 18, 19, 19, 20, 20, 21, 21, 22, 22, 23, 24, 24, 25, 25, 26, 27,
    27, 28, 29, 29, 30, 31, 32, 32, 33, 34, 35, 35, 36, 37, 38, 39, 39, 40, 41, 42, 43, 44, 45, 46,
    47, 48, 49, 50, 50, 51, 52, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 66, 67, 68, 69, 70, 72,
    73, 74, 75, 77, 78, 79, 81, 82, 83, 85, 86, 87, 89, 90, 92, 93, 95, 96, 98, 99, 101, 102, 104,
    105, 107, 109, 110, 112, 114, 115, 117, 119, 120, 122, 124, 126, 127, 129, 131, 133, 135, 137,
    138, 140, 142, 144, 146, 148, 150, 152, 154, 156, 158, 160, 162, 164, 167, 169, 171, 173, 175,
    177, 180, 182, 184, 186, 189, 191, 193, 196, 198, 200, 203, 205, 208, 210, 213, 215, 218, 220,
    223, 225, 228, 231, 233, 236, 239, 241, 244, 247, 249, 252, 255,
];

/// How a clamped linear value in `[0, 1]` becomes a PWM duty.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Gamma<T> {
    /// Identity: the duty is the linear light (right for shaded intensities).
    Linear,
    /// Quantise to 8 bits, then look up [`GAMMA_2_8`] (smart-leds' `gamma()`): one table read,
    /// no floating-point power; 8-bit resolution before the curve.
    Table28,
    /// `x^γ` by [`Real::powf`] before quantising: full resolution, costs a libm power. Made by
    /// [`Gamma::power`], which validates γ.
    Power(Exponent<T>),
}

/// A validated gamma exponent: finite and above 0 (made by [`Gamma::power`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exponent<T>(T);

impl<T: Real> Exponent<T> {
    /// γ.
    #[must_use]
    pub const fn value(self) -> T {
        self.0
    }
}

impl<T: Real> Gamma<T> {
    /// `x^γ` ([`Gamma::Power`]) for a finite γ in `(0, value_limit]` (γ = 0 would light every
    /// LED fully, `0⁰ = 1`).
    ///
    /// # Errors
    /// γ NaN or ±∞ ([`Problem::NotFinite`]), negative ([`Problem::Negative`]), 0
    /// ([`Problem::TooSmall`]), above [`value_limit`](crate::value_limit): [`Field::LedGamma`]
    /// with the value.
    ///
    /// ```
    /// use phong::led::Gamma;
    /// use phong::{Field, Problem};
    /// assert!(Gamma::power(2.8_f32).is_ok());
    /// let e = Gamma::power(f32::NAN).unwrap_err();
    /// assert_eq!((e.field(), e.problem()), (Field::LedGamma, Problem::NotFinite));
    /// assert_eq!(Gamma::power(-1.0_f32).unwrap_err().problem(), Problem::Negative);
    /// assert_eq!(Gamma::power(0.0_f32).unwrap_err().to_string(),
    ///            "the LED gamma exponent γ is 0, but it must be at least 1.1754944e-38");
    /// ```
    pub fn power(gamma: T) -> Result<Self, Error> {
        let g = check_coefficient(Field::LedGamma, None, gamma)?;
        if !(g >= T::MIN_POSITIVE) {
            return Err(Error::new(
                Field::LedGamma,
                None,
                g.to_f64(),
                Problem::TooSmall {
                    min: T::MIN_POSITIVE.to_f64(),
                },
            ));
        }
        Ok(Self::Power(Exponent(g)))
    }
}

/// The output configuration: brightness, gamma and the keep-lit rule, validated once.
///
/// Per band: `q = quantise(gamma(clamp(x, 0, 1) · brightness))`, where `quantise(y) =
/// round(255·y)`; with [`keep_lit`](Self::keep_lit), a band whose `clamp(x)·brightness` is
/// above 0 is at least 1 (FastLED's "video" scaling: a lit LED never rounds to black).
///
/// ```
/// use phong::led::{Gamma, LedOutput};
/// use phong::Rgb;
/// let out = LedOutput::<f32>::new();
/// assert_eq!(out.encode(Rgb::from([0.0, 0.5, 2.0])), [0, 128, 255]);   // clamped, rounded
/// let dim = out.with_brightness(0.25).unwrap().keep_lit(true);
/// assert_eq!(dim.encode(Rgb::from([0.001, 0.5, 1.0])), [1, 32, 64]);  // lit stays ≥ 1
/// let gamma = out.with_gamma(Gamma::Table28);
/// assert_eq!(gamma.encode(Rgb::from([0.1, 0.5, 1.0])), [0, 37, 255]);
/// assert!(out.with_brightness(1.5).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LedOutput<T> {
    pub(crate) brightness: T,
    pub(crate) gamma: Gamma<T>,
    pub(crate) keep_lit: bool,
}

impl<T: Real> Default for LedOutput<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Real> LedOutput<T> {
    /// Full brightness, [`Gamma::Linear`], no keep-lit rule.
    #[must_use]
    pub const fn new() -> Self {
        Self {
            brightness: T::ONE,
            gamma: Gamma::Linear,
            keep_lit: false,
        }
    }

    /// The same output with a global brightness in `[0, 1]`, applied to linear light.
    ///
    /// # Errors
    /// A brightness that is NaN, ±∞, negative or above 1.
    pub fn with_brightness(self, brightness: T) -> Result<Self, Error> {
        let b = check_coefficient(Field::LedBrightness, None, brightness)?;
        if b > T::ONE {
            return Err(Error::new(
                Field::LedBrightness,
                None,
                b.to_f64(),
                Problem::TooLarge { limit: 1.0 },
            ));
        }
        Ok(Self {
            brightness: b,
            ..self
        })
    }

    /// The same output with another gamma.
    #[must_use]
    pub const fn with_gamma(self, gamma: Gamma<T>) -> Self {
        Self { gamma, ..self }
    }

    /// The same output with the keep-lit rule on or off.
    #[must_use]
    pub const fn keep_lit(self, on: bool) -> Self {
        Self {
            keep_lit: on,
            ..self
        }
    }

    /// One band: clamp, brightness, gamma, quantise, keep-lit. Total: NaN maps to 0.
    #[inline]
    #[must_use]
    pub fn encode_band(&self, x: T) -> u8 {
        let lit = clamp01(x) * self.brightness;
        let q = match self.gamma {
            Gamma::Linear => quantise(lit),
            Gamma::Table28 => GAMMA_2_8[usize::from(quantise(lit))],
            Gamma::Power(g) => quantise(lit.powf(g.value())),
        };
        if self.keep_lit && q == 0 && lit > T::ZERO {
            1
        } else {
            q
        }
    }

    /// Every band of `s`.
    #[inline]
    #[must_use]
    pub fn encode<const N: usize>(&self, s: Spectrum<T, N>) -> [u8; N] {
        s.bands().map(|x| self.encode_band(x))
    }

    /// An RGB value for an RGBW LED: [`rgb_to_rgbw`], then every band.
    #[inline]
    #[must_use]
    pub fn encode_rgbw(&self, s: Rgb<T>) -> [u8; 4] {
        self.encode(rgb_to_rgbw(s))
    }
}

/// `x` limited to `[0, 1]`; NaN maps to 0.
#[inline]
#[must_use]
pub fn clamp01<T: Real>(x: T) -> T {
    x.clamp(T::ZERO, T::ONE)
}

/// `round(255·x)` for `x` in `[0, 1]` (clamped first; NaN maps to 0). Exact: every `k/255`
/// maps back to `k`.
///
/// ```
/// use phong::led::quantise;
/// assert_eq!((quantise(0.0_f32), quantise(0.5_f32), quantise(1.0_f32)), (0, 128, 255));
/// assert!((0..=255u8).all(|k| quantise(f32::from(k) / 255.0) == k));
/// ```
#[inline]
#[must_use]
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "in [0.5, 255.5]: truncates to 0..=255"
)]
pub fn quantise<T: Real>(x: T) -> u8 {
    let scaled = clamp01(x) * T::from_f64(255.0) + T::HALF;
    // In [0.5, 255.5]: the conversion truncates to 0..=255.
    scaled.to_f64() as u8
}

/// RGB → RGBW by moving the common part `min(R, G, B)` into the white channel:
/// `(R − w, G − w, B − w, w)`. Linear and lossless: the light emitted stays the same for a
/// white LED whose colour equals R + G + B at full duty. For bands `≥ 0` (every shaded value)
/// every output band is `≥ 0`; a negative band gives `w = 0` and passes through unchanged
/// (the output step then clamps it to 0).
///
/// ```
/// use phong::led::rgb_to_rgbw;
/// use phong::Rgb;
/// assert_eq!(<[f32; 4]>::from(rgb_to_rgbw(Rgb::from([0.75, 0.5, 0.25]))), [0.5, 0.25, 0.0, 0.25]);
/// ```
#[inline]
#[must_use]
pub fn rgb_to_rgbw<T: Real>(s: Rgb<T>) -> Rgbw<T> {
    let [r, g, b] = *s.bands();
    let w = r.min(g).min(b).max(T::ZERO);
    Spectrum::from([r - w, g - w, b - w, w])
}

/// The same split on 8-bit values.
///
/// ```
/// assert_eq!(phong::led::rgb8_to_rgbw8([200, 120, 80]), [120, 40, 0, 80]);
/// ```
#[inline]
#[must_use]
pub fn rgb8_to_rgbw8([r, g, b]: [u8; 3]) -> [u8; 4] {
    let w = r.min(g).min(b);
    [r - w, g - w, b - w, w]
}

/// Conversions into the `rgb` crate's pixel types, which smart-leds drivers take through
/// `SmartLedsWrite::write` (feature `rgb`).
///
/// smart-leds' `RGBW<u8>` is `rgb::RGBA<u8, White<u8>>`; [`to_rgbw`](rgb_pixels::to_rgbw) builds
/// it from any white-channel constructor, so this crate does not depend on smart-leds:
/// `to_rgbw(px, smart_leds::White)`.
#[cfg(feature = "rgb")]
pub mod rgb_pixels {
    /// `[r, g, b]` as `rgb::RGB8`.
    ///
    /// ```
    /// assert_eq!(phong::led::rgb_pixels::to_rgb8([1, 2, 3]), rgb::RGB8 { r: 1, g: 2, b: 3 });
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rgb8([r, g, b]: [u8; 3]) -> rgb::RGB8 {
        rgb::RGB8 { r, g, b }
    }

    /// `[r, g, b, w]` as `rgb::RGBA<u8, W>`, the white channel made by `white` (for smart-leds:
    /// `smart_leds::White`, giving its `RGBW<u8>`).
    ///
    /// ```
    /// #[derive(Debug, PartialEq)]
    /// struct White(u8); // stands in for smart_leds::White
    /// let px = phong::led::rgb_pixels::to_rgbw([1, 2, 3, 4], White);
    /// assert_eq!((px.r, px.g, px.b, px.a), (1, 2, 3, White(4)));
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rgbw<W>([r, g, b, w]: [u8; 4], white: impl FnOnce(u8) -> W) -> rgb::RGBA<u8, W> {
        rgb::RGBA {
            r,
            g,
            b,
            a: white(w),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_table_is_derived() {
        for (i, &g) in GAMMA_2_8.iter().enumerate() {
            let exact = libm::pow(i as f64 / 255.0, 2.8) * 255.0;
            assert_eq!(f64::from(g), libm::floor(exact + 0.5), "entry {i}");
        }
    }

    #[test]
    fn keep_lit_only_for_lit_values() {
        let out = LedOutput::<f64>::new()
            .keep_lit(true)
            .with_gamma(Gamma::Table28);
        assert_eq!(out.encode_band(0.0), 0);
        assert_eq!(out.encode_band(-1.0), 0);
        assert_eq!(out.encode_band(f64::NAN), 0);
        assert_eq!(out.encode_band(1e-9), 1);
        let zero = LedOutput::<f64>::new()
            .with_brightness(0.0)
            .unwrap()
            .keep_lit(true);
        assert_eq!(
            zero.encode_band(1.0),
            0,
            "brightness 0 turns everything off"
        );
    }

    #[test]
    fn power_gamma_matches_table_where_both_are_exact() {
        let table = LedOutput::<f64>::new().with_gamma(Gamma::Table28);
        let power = LedOutput::<f64>::new().with_gamma(Gamma::power(2.8).unwrap());
        for k in 0..=255u8 {
            let x = f64::from(k) / 255.0;
            assert_eq!(
                table.encode_band(x),
                power.encode_band(x),
                "at {k}/255 both are round(255·x^2.8)"
            );
        }
    }

    #[test]
    fn rgbw_split_preserves_the_sum_of_light() {
        for rgb in [
            [0.0, 0.0, 0.0],
            [1.0, 1.0, 1.0],
            [0.3, 0.7, 0.5],
            [2.0, 0.0, 1.0],
        ] {
            let w = rgb_to_rgbw(Rgb::from(rgb));
            for i in 0..3 {
                assert!((w[i] + w[3] - rgb[i]).abs() <= 1e-15, "{rgb:?} → {w:?}");
                assert!(w[i] >= 0.0);
            }
            assert!(
                w[0].min(w[1]).min(w[2]) == 0.0,
                "one colour channel is emptied"
            );
        }
    }
}
