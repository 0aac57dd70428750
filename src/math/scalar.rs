//! The crate's own small floating-point trait, [`Real`], and its one doorway to `libm`.
//!
//! `Real` is closed (sealed): it is implemented for `f32` and `f64` only, and it carries just
//! the operators, constants and functions the illumination model needs. Every transcendental
//! function goes through the forwarding table in this file to `libm`, so the crate behaves the
//! same with and without `std`, on every target, and a forwarding function cannot call itself
//! (`#![deny(unconditional_recursion)]` in `lib.rs`).

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A binary floating-point scalar: `f32` or `f64`.
///
/// The bound every generic item of the crate uses. It is sealed so that the set of types, and
/// with it every error bound the crate documents, stays closed.
///
/// `min`, `max` and `clamp` are written as comparisons and selects rather than calls to
/// `fminf`/`fmaxf`, so they compile to single `minss`/`maxss`-style instructions and the same
/// generic code could later run on SIMD lane types. Their NaN rule is that of a select: when
/// `self` is NaN the other operand is returned.
///
/// ```
/// use phong::Real;
/// assert_eq!(Real::sqrt(4.0_f32), 2.0);
/// assert_eq!(Real::max(f64::NAN, 1.0), 1.0);
/// assert_eq!(Real::clamp(1.5_f32, 0.0, 1.0), 1.0);
/// assert!(!Real::is_finite(f32::INFINITY) && !Real::is_finite(f64::NAN));
/// ```
pub trait Real:
    sealed::Sealed
    + Copy
    + Default
    + PartialEq
    + PartialOrd
    + Debug
    + Display
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + 'static
{
    /// `0`.
    const ZERO: Self;
    /// `1`.
    const ONE: Self;
    /// `2`.
    const TWO: Self;
    /// `0.5`.
    const HALF: Self;
    /// Machine epsilon: the distance from 1 to the next larger value (`2⁻²³` for f32, `2⁻⁵²` for f64).
    const EPSILON: Self;
    /// Largest finite value.
    const MAX: Self;
    /// Smallest positive normal value.
    const MIN_POSITIVE: Self;
    /// Number of significand bits, including the implicit one (24 for f32, 53 for f64).
    const MANTISSA_DIGITS: u32;
    /// One more than the smallest normal exponent: `MIN_POSITIVE = 2^(MIN_EXP − 1)` (−125 for
    /// f32, −1021 for f64, as in `core`).
    const MIN_EXP: i32;

    /// Rounds an `f64` to this type (exact for `f64`).
    fn from_f64(x: f64) -> Self;
    /// Converts to `f64` exactly.
    fn to_f64(self) -> f64;

    /// Square root, correctly rounded (IEEE 754).
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// `self^exponent` (libm `powf`/`pow`; `x^0 = 1` for every `x`, including 0 and NaN).
    fn powf(self, exponent: Self) -> Self;
    /// `e^self`, the crate's own branch-free exponential (not libm's). Where the result would
    /// be subnormal (`self` below `−126·ln 2` for f32, `−1022·ln 2` for f64), and for NaN, it
    /// returns 0; above `ln(MAX)` it returns `+∞`, and up to there a finite value.
    ///
    /// Accuracy: f32 within 0.501 ulp over every f32 in `[−87.34, 88.72]` (measured
    /// exhaustively: `PHONG_EXHAUSTIVE=1 cargo test --release --test exhaustive`); f64 within
    /// 1 ulp (FreeBSD msun's method; sampled over `[−600, ln(MAX)]` against a double-double
    /// reference).
    fn exp(self) -> Self;
    /// `ln(1 + self)` for `self` in `[−1, 0]`, the crate's own branch-free logarithm, accurate
    /// also for `self` near 0 (`−1` gives `−∞`).
    ///
    /// Accuracy: f32 within 0.501 ulp over every f32 in `[−1, 0]` (measured exhaustively);
    /// f64 within 1 ulp (msun's `log1p`; sampled).
    fn ln_1p(self) -> Self;
    /// `(1 − h)^ν = e^(ν·ln(1 − h))` for `h = self` in `[0, 1]` and `ν ≥ 0`, rounded once for
    /// f32 (the logarithm, the product and the exponential are formed in f64); 1 for `ν = 0`
    /// (also at `h = 1`), 0 where the result would be subnormal, never above 1. Branch-free.
    /// The core of [`Exact`](crate::Exact).
    fn one_minus_pow(self, nu: Self) -> Self;
    /// `t^ν` for the base `t = cos` with `h = one_minus_cos` (both in `[0, 1]`, `t + h = 1`
    /// up to one rounding), `ν ≥ 0` and `nu_log2e = ν·log₂e` rounded to the type (formed once
    /// per exponent, as [`FastPow`](crate::FastPow)'s `prepare` does), the fast form: for f32 in
    /// f32 arithmetic only (polynomials of the crate's own, one division, no f64), for f64 the
    /// same as [`one_minus_pow`](Self::one_minus_pow), which does not read `nu_log2e`. 1 for `ν = 0`, 0 for `t = 0` with `ν > 0` and
    /// where the result would be subnormal, never above 1. Branch-free. The core of
    /// [`FastPow`](crate::FastPow).
    ///
    /// Accuracy: the strategies table of [`precision`](crate::precision) (`FastPow`).
    fn fast_pow(cos: Self, one_minus_cos: Self, nu: Self, nu_log2e: Self) -> Self;
    /// The classic bit-level first guess of `1/√self` for positive normal `self` (relative
    /// error ≤ 3.5 %): the exponent halved and negated by one integer subtraction
    /// (`0x5f37_59df` for f32, `0x5fe6_eb50_c7b5_37a9` for f64). The seed of
    /// [`FastInvSqrt`](crate::FastInvSqrt). Total: any other input (the lane code evaluates it
    /// on values it then discards) gives some value, never a panic.
    fn inv_sqrt_seed(self) -> Self;
    /// `(m, e)` with `self = m·2^e` and `m` in `[√½, √2)`, for positive normal `self` (a bit
    /// split, exact).
    fn split_exponent(self) -> (Self, i32);
    /// `self·2^k` for `k` in `[-126, 127]` (f32) or `[-1022, 1023]` (f64): the exponent bits
    /// of `2^k` built directly (exact).
    fn times_pow2(self, k: i32) -> Self;

    /// The larger of two values (a select: returns `other` when `self` is NaN, and when the
    /// two are equal, so `(−0).max(+0)` is `+0` and `(+0).max(−0)` is `−0`). This is SSE's
    /// `maxss`/`maxps` rule, so a lane loop compiles it to one packed instruction.
    ///
    /// ```
    /// use phong::Real;
    /// assert_eq!(Real::max(-0.0_f32, 0.0).to_bits(), 0.0_f32.to_bits());
    /// assert_eq!(Real::max(0.0_f64, -0.0).to_bits(), (-0.0_f64).to_bits());
    /// assert_eq!(Real::max(f32::NAN, 1.0), 1.0);
    /// ```
    #[inline]
    #[must_use]
    fn max(self, other: Self) -> Self {
        if self > other { self } else { other }
    }

    /// The smaller of two values (a select: returns `other` when `self` is NaN, and when the
    /// two are equal: SSE's `minss`/`minps` rule, as for [`max`](Self::max)).
    ///
    /// ```
    /// use phong::Real;
    /// assert_eq!(Real::min(0.0_f32, -0.0).to_bits(), (-0.0_f32).to_bits());
    /// assert_eq!(Real::min(-0.0_f64, 0.0).to_bits(), 0.0_f64.to_bits());
    /// assert_eq!(Real::min(f64::NAN, 1.0), 1.0);
    /// ```
    #[inline]
    #[must_use]
    fn min(self, other: Self) -> Self {
        if self < other { self } else { other }
    }

    /// `self` limited to `[lo, hi]`; NaN maps to `lo`, so a NaN cosine means no light
    /// (precondition `lo ≤ hi`).
    #[inline]
    #[must_use]
    fn clamp(self, lo: Self, hi: Self) -> Self {
        self.max(lo).min(hi)
    }

    /// `lo ≤ self ≤ hi` for `0 < lo ≤ hi` finite; false for NaN. For f32 by one signed-integer
    /// comparison of the bit patterns, each (non-negative floats order as their bits; NaN's
    /// bits lie above every finite value's, a negative value's below, as signed integers): no
    /// software float comparison on a chip without an FPU, one packed integer compare in a
    /// vectorised loop. For f64 two float comparisons (SSE2 has no packed 64-bit integer
    /// compare). The same result as the float comparisons for every input.
    #[doc(hidden)]
    #[must_use]
    fn within(self, lo: Self, hi: Self) -> bool;

    /// `a = b = c = 0` (either sign); for f32 by integer operations on the bit patterns, as
    /// [`within`](Self::within).
    #[doc(hidden)]
    #[must_use]
    fn all_zero(a: Self, b: Self, c: Self) -> bool;

    /// `true` unless the value is infinite or NaN.
    #[inline]
    #[must_use]
    fn is_finite(self) -> bool {
        self.abs() <= Self::MAX
    }
}

/// The forwarding table: one line per function, each to the libm routine for the type (or,
/// for `exp`, `ln_1p` and `one_minus_pow`, to the crate's own branch-free [`elementary`](crate::elementary) code).
macro_rules! forward_to_libm {
    ($t:ty, $bits:ty, $ibits:ty, $bit_compare:expr, $mantissa:expr, $bias:expr, $magic:expr, sqrt: $sqrt:path, powf: $pow:path,
     exp: $exp:path, ln_1p: $ln1p:path, one_minus_pow: $omp:path, fast_pow: $fast:path) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const EPSILON: Self = <$t>::EPSILON;
            const MAX: Self = <$t>::MAX;
            const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;
            const MANTISSA_DIGITS: u32 = $mantissa;
            const MIN_EXP: i32 = <$t>::MIN_EXP;

            #[inline]
            #[allow(
                clippy::cast_possible_truncation,
                reason = "rounding to the type is the documented behaviour (f32; the f64 instance of this macro has no cast to silence, so not an expect)"
            )]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                f64::from(self)
            }
            #[inline]
            fn sqrt(self) -> Self {
                // Both are IEEE 754's correctly rounded square root, so the bits are the same:
                // with `std`, the compiler's own (a packed `sqrtps` in a vectorised loop);
                // without, libm's (an instruction behind inline assembly on x86, which no
                // loop around it can vectorise).
                #[cfg(feature = "std")]
                {
                    <$t>::sqrt(self)
                }
                #[cfg(not(feature = "std"))]
                {
                    $sqrt(self)
                }
            }
            #[inline]
            fn abs(self) -> Self {
                // The sign bit cleared: exact, and straight-line in a vectorised loop.
                <$t>::from_bits(self.to_bits() & !(1 << (<$bits>::BITS - 1)))
            }
            #[inline]
            fn powf(self, exponent: Self) -> Self {
                $pow(self, exponent)
            }
            #[inline]
            fn exp(self) -> Self {
                $exp(self)
            }
            #[inline]
            fn ln_1p(self) -> Self {
                $ln1p(self)
            }
            #[inline]
            fn one_minus_pow(self, nu: Self) -> Self {
                $omp(self, nu)
            }
            #[inline]
            #[allow(
                clippy::cast_possible_wrap,
                reason = "the bits of a float reinterpreted as a signed integer: the method"
            )]
            fn within(self, lo: Self, hi: Self) -> bool {
                if $bit_compare {
                    let b = self.to_bits() as $ibits;
                    b >= lo.to_bits() as $ibits && b <= hi.to_bits() as $ibits
                } else {
                    self >= lo && self <= hi
                }
            }
            #[inline]
            fn all_zero(a: Self, b: Self, c: Self) -> bool {
                if $bit_compare {
                    ((a.to_bits() | b.to_bits() | c.to_bits()) << 1) == 0
                } else {
                    (a == 0.0) & (b == 0.0) & (c == 0.0)
                }
            }
            #[inline]
            fn fast_pow(cos: Self, one_minus_cos: Self, nu: Self, nu_log2e: Self) -> Self {
                $fast(cos, one_minus_cos, nu, nu_log2e)
            }
            #[inline]
            fn inv_sqrt_seed(self) -> Self {
                <$t>::from_bits(($magic as $bits).wrapping_sub(self.to_bits() >> 1))
            }
            #[inline]
            #[allow(
                clippy::cast_possible_wrap,
                clippy::cast_possible_truncation,
                reason = "exponent field fits i32 (f64's u64 bits; the f32 instance of this macro has no such cast, so not an expect)"
            )]
            fn split_exponent(self) -> (Self, i32) {
                const FRACTION: u32 = $mantissa - 1;
                let bits = self.to_bits();
                let biased = ((bits >> FRACTION) & ((1 << (<$bits>::BITS - $mantissa)) - 1)) as i32;
                // m in [1, 2), then moved to [√½, √2) so that ln m is small.
                let mut e = biased - $bias;
                let mut m = <$t>::from_bits(
                    (bits & ((1 << FRACTION) - 1)) | (($bias as $bits) << FRACTION),
                );
                if m > core::f64::consts::SQRT_2 as $t {
                    m *= 0.5;
                    e += 1;
                }
                (m, e)
            }
            #[inline]
            #[expect(
                clippy::cast_sign_loss,
                reason = "k + bias is positive for k in the documented range"
            )]
            fn times_pow2(self, k: i32) -> Self {
                self * <$t>::from_bits(((k + $bias) as $bits) << ($mantissa - 1))
            }
        }
    };
}

forward_to_libm!(f32, u32, i32, true, 24, 127, 0x5f37_59df, sqrt: libm::sqrtf, powf: libm::powf,
    exp: crate::math::elementary::exp_f32, ln_1p: crate::math::elementary::ln_1p_f32,
    one_minus_pow: crate::math::elementary::one_minus_pow_f32,
    fast_pow: crate::math::elementary::pow_f32);
forward_to_libm!(f64, u64, i64, false, 53, 1023, 0x5fe6_eb50_c7b5_37a9, sqrt: libm::sqrt, powf: libm::pow,
    exp: crate::math::elementary::exp_f64, ln_1p: crate::math::elementary::ln_1p_f64,
    one_minus_pow: crate::math::elementary::one_minus_pow_f64,
    fast_pow: crate::math::elementary::pow_f64);

#[cfg(test)]
mod tests {
    use super::Real;

    fn check<T: Real>() {
        assert_eq!(T::ONE + T::ONE, T::TWO);
        assert_eq!(T::TWO * T::HALF, T::ONE);
        assert!(T::ONE + T::EPSILON > T::ONE);
        assert_eq!(T::ONE + T::EPSILON * T::HALF, T::ONE);
        assert_eq!(T::ZERO.powf(T::ZERO), T::ONE);
        assert_eq!(T::from_f64(f64::NAN).max(T::ONE), T::ONE);
        assert_eq!(T::from_f64(f64::NAN).clamp(T::ZERO, T::ONE), T::ZERO);
        assert!(!T::from_f64(f64::INFINITY).is_finite());
        assert!(T::MAX.is_finite());
        assert_eq!(
            T::from_f64(2.0f64.powi(-(T::MANTISSA_DIGITS as i32) + 1)),
            T::EPSILON
        );
    }

    #[test]
    fn f32_table() {
        check::<f32>();
    }

    #[test]
    fn f64_table() {
        check::<f64>();
    }
}
