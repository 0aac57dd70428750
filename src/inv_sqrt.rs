//! How `1/√x` is computed when a vector is normalised: the strategy is a type the user picks.
//!
//! Only the common, direct path of normalisation uses it (squared lengths in the normal range);
//! the overflow- and underflow-safe scaled path is always exact.

use crate::Real;

/// A way to compute `1/√x` and `√x` for `x` in `[MIN_POSITIVE/ε, MAX]`.
pub trait InvSqrt<T: Real> {
    /// `(1/√x, √x)`.
    fn inv_sqrt_and_sqrt(x: T) -> (T, T);
}

/// `s = √x` correctly rounded, then `1/s`: one square root and one division.
///
/// Accuracy: `√x` within ½ ulp, `1/√x` within 1 ulp; a normalised vector's components within
/// 1.5 ε (see the precision table). The default.
///
/// ```
/// use phong::{ExactSqrt, InvSqrt};
/// assert_eq!(<ExactSqrt as InvSqrt<f32>>::inv_sqrt_and_sqrt(4.0), (0.5, 2.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ExactSqrt;

impl<T: Real> InvSqrt<T> for ExactSqrt {
    #[inline]
    fn inv_sqrt_and_sqrt(x: T) -> (T, T) {
        let s = x.sqrt();
        (T::ONE / s, s)
    }
}

/// The bit-level first guess of `1/√x` (the "fast inverse square root", error ≤ 3.4 %) refined
/// by Newton's iteration `y ← y·(3/2 − x·y²/2)`: 2 steps for f32, 3 for f64. No square root and
/// no division, only multiplications.
///
/// Accuracy: relative error ≤ 4.7·10⁻⁶ (f32, about 40 ε) and ≤ 3.3·10⁻¹¹ (f64); `√x = x·(1/√x)`
/// as accurate. Directions are then unit vectors to that accuracy.
///
/// ```
/// use phong::{FastInvSqrt, InvSqrt};
/// let (inv, s) = <FastInvSqrt as InvSqrt<f32>>::inv_sqrt_and_sqrt(4.0);
/// assert!((inv - 0.5).abs() < 3e-6 && (s - 2.0).abs() < 1e-5);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FastInvSqrt;

impl<T: Real> InvSqrt<T> for FastInvSqrt {
    #[inline]
    fn inv_sqrt_and_sqrt(x: T) -> (T, T) {
        let half = x * T::HALF;
        let three_halves = T::ONE + T::HALF;
        let mut y = x.inv_sqrt_seed();
        let steps = if T::MANTISSA_DIGITS > 24 { 3 } else { 2 };
        for _ in 0..steps {
            y = y * (three_halves - half * y * y);
        }
        (y, x * y)
    }
}
