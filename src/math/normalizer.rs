//! How a vector is normalised (`v/‖v‖` and `‖v‖`): the strategy is a type the user picks with
//! [`Shader::normalizer`](crate::Shader::normalizer).
//!
//! Only the common, direct path of normalisation uses it (squared lengths in the normal range);
//! the overflow- and underflow-safe scaled path is always exact.

use crate::precision::{column, figures};
use crate::{Real, Vec3};

/// A way to turn a vector `v` with `x = v·v` in `[MIN_POSITIVE/ε, MAX]` into its direction and
/// length: how the evaluator normalises the normal, `r_l` and `v`.
///
/// Implementations are straight-line code (no branch), so a batch of points vectorises.
pub trait Normalizer<T: Real> {
    /// `(v/√x, √x)`.
    fn unit_and_length(v: Vec3<T>, x: T) -> (Vec3<T>, T);

    /// An upper bound on each component's absolute error in the unit vector: the precision
    /// page's row for this strategy and `T` (the figure the repository's reference test
    /// enforces). Used by [`Shader::tolerance`](crate::Shader::tolerance). The default, for a
    /// strategy the crate has not measured, is 1.
    ///
    /// ```
    /// use phong::{ExactSqrt, FastInvSqrt, Normalizer};
    /// assert!(<ExactSqrt as Normalizer<f32>>::error() < 2.0 * f64::from(f32::EPSILON));
    /// assert!(<FastInvSqrt as Normalizer<f32>>::error() < 5e-6);
    /// ```
    #[must_use]
    fn error() -> f64 {
        1.0
    }
}

/// `s = √x` correctly rounded, then every component divided by `s`: one square root and three
/// divisions, each correctly rounded.
///
/// Accuracy: the length within ½ ulp, each component within 1.5 ε of the exact unit vector
/// (the precision table). The default, and the reference grade's
/// ([`Shader::reference`](crate::Shader::reference)): on x86-64 as fast as [`Reciprocal`]
/// (the divisions overlap), and half an ulp more accurate; on a chip without a hardware
/// divider two software divisions more per vector.
///
/// ```
/// use phong::{ExactSqrt, Normalizer, Vec3};
/// let v = Vec3::new(3.0_f32, 0.0, 4.0);
/// assert_eq!(<ExactSqrt as Normalizer<f32>>::unit_and_length(v, 25.0), (Vec3::new(0.6, 0.0, 0.8), 5.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ExactSqrt;

impl<T: Real> Normalizer<T> for ExactSqrt {
    #[inline]
    fn unit_and_length(v: Vec3<T>, x: T) -> (Vec3<T>, T) {
        let s = x.sqrt();
        (Vec3::new(v.x / s, v.y / s, v.z / s), s)
    }

    fn error() -> f64 {
        figures::NORMALIZE[column::<T>()] * T::EPSILON.to_f64()
    }
}

/// `s = √x` correctly rounded, then `1/s` once and every component multiplied by it: one
/// square root, one division and three multiplications.
///
/// Accuracy: the length within ½ ulp (it is `s` itself), each component within 2 ε of the
/// exact unit vector (the precision table: the reciprocal's rounding and the product's,
/// against [`ExactSqrt`]'s one rounding per component). Two divisions fewer than
/// [`ExactSqrt`] per vector, which buys 1–2 % per shaded LED on the soft-float chips (the
/// README's chip table) and nothing measurable on x86-64, where the divisions overlap.
///
/// ```
/// use phong::{Normalizer, Reciprocal, Vec3};
/// let (u, s) = <Reciprocal as Normalizer<f32>>::unit_and_length(Vec3::new(3.0_f32, 0.0, 4.0), 25.0);
/// assert_eq!(s, 5.0);
/// assert!((u.x - 0.6).abs() <= 2.0 * f32::EPSILON && (u.z - 0.8).abs() <= 2.0 * f32::EPSILON);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Reciprocal;

impl<T: Real> Normalizer<T> for Reciprocal {
    #[inline]
    fn unit_and_length(v: Vec3<T>, x: T) -> (Vec3<T>, T) {
        let s = x.sqrt();
        (v * (T::ONE / s), s)
    }

    fn error() -> f64 {
        figures::RECIPROCAL[column::<T>()] * T::EPSILON.to_f64()
    }
}

/// The bit-level first guess of `1/√x` (the "fast inverse square root", error ≤ 3.4 %) refined
/// by Newton's iteration `y ← y·(3/2 − x·y²/2)`: 2 steps for f32, 3 for f64. No square root and
/// no division, only multiplications.
///
/// Accuracy: relative error ≤ 4.7·10⁻⁶ (f32, about 40 ε) and ≤ 3.3·10⁻¹¹ (f64); `√x = x·(1/√x)`
/// as accurate. Directions are then unit vectors to that accuracy, and [decision 9](crate#decisions-where-the-lecture-is-silent)'s bound
/// holds within it: a distance short by that error makes an attenuation factor `1/(c2·d²)`
/// larger by twice as much (the fuzzer found an OpenGL light 3·10⁻¹⁰ above `B` in f64).
///
/// ```
/// use phong::{FastInvSqrt, Normalizer, Vec3};
/// let (u, s) = <FastInvSqrt as Normalizer<f32>>::unit_and_length(Vec3::new(0.0, 2.0, 0.0), 4.0);
/// assert!((u.y - 1.0).abs() < 5e-6 && (s - 2.0).abs() < 1e-5);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FastInvSqrt;

impl<T: Real> Normalizer<T> for FastInvSqrt {
    #[inline]
    fn unit_and_length(v: Vec3<T>, x: T) -> (Vec3<T>, T) {
        let half = x * T::HALF;
        let three_halves = T::ONE + T::HALF;
        let mut y = x.inv_sqrt_seed();
        let steps = if T::MANTISSA_DIGITS > 24 { 3 } else { 2 };
        for _ in 0..steps {
            y = y * (three_halves - half * y * y);
        }
        (v * y, x * y)
    }

    fn error() -> f64 {
        figures::FAST_INV_SQRT[column::<T>()] * T::EPSILON.to_f64()
    }
}
