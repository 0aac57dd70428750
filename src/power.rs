//! How `x^ν` is computed: the strategy is a type the user picks.
//!
//! A strategy receives the highlight's cosine `t ∈ [0, 1]` together with `h = 1 − t`
//! computed without cancellation (see [`Highlight`]): near the centre of a sharp highlight
//! `t` is within a few ε of 1, and only `h` still carries the angle's information.

use crate::Real;

/// The base of the highlight power: the lobe's cosine `t` and `h = 1 − t`, both in `[0, 1]`.
///
/// With the default [`Stable`](Highlight::Stable) formula, `h` is computed as
/// `|a − b|²/(|a|² + |b|²)` from the lobe's two directions, so it has a small *relative*
/// error even when `t` rounds to 1; with [`Naive`] it is `1 − t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Base<T> {
    /// The cosine `t = clamp(v·s, 0, 1)` (Phong) or `clamp(n·h, 0, 1)` (Blinn–Phong).
    pub cos: T,
    /// `1 − t`.
    pub one_minus_cos: T,
}

impl<T: Real> Base<T> {
    /// The base for a cosine given directly (`h = 1 − t`, exact for `t ≥ ½`).
    ///
    /// ```
    /// let b = phong::Base::from_cos(0.75_f32);
    /// assert_eq!((b.cos, b.one_minus_cos), (0.75, 0.25));
    /// assert_eq!(phong::Base::from_cos(1.5_f32).cos, 1.0); // clamped
    /// ```
    #[inline]
    #[must_use]
    pub fn from_cos(cos: T) -> Self {
        let cos = cos.clamp(T::ZERO, T::ONE);
        Self {
            cos,
            one_minus_cos: T::ONE - cos,
        }
    }

    /// The base for a given `h = 1 − t` (clamped to `[0, 1]`).
    ///
    /// ```
    /// let b = phong::Base::from_one_minus_cos(1e-12_f64);
    /// assert_eq!((b.cos, b.one_minus_cos), (1.0 - 1e-12, 1e-12));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_one_minus_cos(h: T) -> Self {
        let h = h.clamp(T::ZERO, T::ONE);
        Self {
            cos: T::ONE - h,
            one_minus_cos: h,
        }
    }
}

/// How `1 − cos` of the highlight is formed: a property of a power strategy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Highlight {
    /// `h = |a − b|²/(|a|² + |b|²)` for the lobe's directions `a`, `b` (`v`, `s` for Phong;
    /// `n`, `normalize(r + v)` for Blinn–Phong). Equal to `1 − cos∠(a, b)` up to `O(ε²)`, with
    /// the directions' length errors turned into relative errors of `h`, so the highlight's
    /// error grows like `√ν·ε` instead of `ν·ε`. Costs two more dot products and a division.
    Stable,
    /// `h = 1 − clamp(a·b, 0, 1)`: the textbook form. Its absolute rounding error δ ≈ ε in
    /// `a·b` becomes about `ν·δ` in `t^ν`.
    Naive,
}

/// A way to compute the highlight power `t^ν` for `t ∈ [0, 1]`, `ν ≥ 0`.
///
/// The evaluator is generic over it; [`Exact`] is the default. Per-exponent work (a table, an
/// integer split) is done once in [`prepare`](Self::prepare), when a material is bound to a
/// scene, never per point.
///
/// Contract every implementation keeps: for a [`Base`] in `[0, 1]` and a prepared `ν ≥ 0`,
/// `pow` returns a finite value in `[0, 1]`, and `t^0 = 1` for every `t` including 0.
pub trait Power<T: Real> {
    /// What [`prepare`](Self::prepare) settles for one exponent.
    type Prepared: Copy + core::fmt::Debug;
    /// How the lobe forms `1 − cos` for this strategy.
    const HIGHLIGHT: Highlight = Highlight::Stable;
    /// Settles the per-exponent state for `ν` (precondition: finite, `≥ 0`).
    fn prepare(exponent: T) -> Self::Prepared;
    /// `t^ν`.
    fn pow(prepared: &Self::Prepared, base: Base<T>) -> T;
}

/// `t^ν = exp(ν·ln(1 − h))` through libm's `log1p` and `exp`, from the stable `h`.
///
/// The default. It is libm's own way of computing a power, without first rounding the base:
/// for `t = 1 − h` near 1 the rounded `t` has lost the digits of `h` that decide a sharp
/// highlight, while `log1p(−h)` keeps them.
///
/// Accuracy: `exp(y(1 + δ))` with `|δ| ≤ 2ε` (log1p and the product) is off by `|y|·2ε·e^y`,
/// at most `2ε/e` absolute for every ν: the power adds less than one ε to the base's own
/// error. See the crate's precision table.
///
/// ```
/// use phong::{Base, Exact, Power};
/// let nu = <Exact as Power<f32>>::prepare(2.0);
/// assert!((Exact::pow(&nu, Base::from_cos(0.5_f32)) - 0.25).abs() <= 2.0 * f32::EPSILON);
/// let zero = <Exact as Power<f32>>::prepare(0.0);
/// assert_eq!(Exact::pow(&zero, Base::from_cos(0.0_f32)), 1.0);          // 0⁰ = 1
/// let sharp = <Exact as Power<f32>>::prepare(1e5);
/// let b = Base::from_one_minus_cos(1e-9_f32);                            // cos rounds to 1 in f32
/// assert!((Exact::pow(&sharp, b) - (-1e-4_f32).exp()).abs() < 1e-7);     // but h is kept
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Exact;

impl<T: Real> Power<T> for Exact {
    type Prepared = T;

    #[inline]
    fn prepare(exponent: T) -> T {
        exponent
    }

    #[inline]
    fn pow(nu: &T, base: Base<T>) -> T {
        if *nu == T::ZERO {
            return T::ONE; // x⁰ = 1, also where ln(1 − h) = −∞
        }
        // h = 1 gives ln 0 = −∞ and exp(−∞) = 0; the product ν·(−∞) stays −∞ for ν > 0.
        (*nu * (-base.one_minus_cos).ln_1p()).exp().min(T::ONE)
    }
}

/// `t^ν` by libm's `powf`/`pow` on the cosine `t` itself.
///
/// Accuracy: libm's `pow` is within 1 ulp of `t^ν` for the given `t`, but `t` itself carries
/// the rounding of the cosine, which the power amplifies ν-fold. Kept for comparison and for
/// users who want the classic formula; it uses the [`Naive`](Highlight::Naive) highlight.
///
/// ```
/// use phong::{Base, Power, Powf};
/// let nu = <Powf as Power<f64>>::prepare(3.0);
/// assert_eq!(Powf::pow(&nu, Base::from_cos(0.5_f64)), 0.125);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Powf;

impl<T: Real> Power<T> for Powf {
    type Prepared = T;
    const HIGHLIGHT: Highlight = Highlight::Naive;

    #[inline]
    fn prepare(exponent: T) -> T {
        exponent
    }

    #[inline]
    fn pow(nu: &T, base: Base<T>) -> T {
        base.cos.powf(*nu).min(T::ONE)
    }
}

/// Any strategy `P`, but with the [`Naive`](Highlight::Naive) highlight formula
/// `h = 1 − a·b`: the textbook evaluation, for comparison with other implementations.
///
/// ```
/// use phong::{Exact, Highlight, Naive, Power};
/// assert_eq!(<Naive<Exact> as Power<f32>>::HIGHLIGHT, Highlight::Naive);
/// assert_eq!(<Exact as Power<f32>>::HIGHLIGHT, Highlight::Stable);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Naive<P>(core::marker::PhantomData<P>);

impl<T: Real, P: Power<T>> Power<T> for Naive<P> {
    type Prepared = P::Prepared;
    const HIGHLIGHT: Highlight = Highlight::Naive;

    #[inline]
    fn prepare(exponent: T) -> Self::Prepared {
        P::prepare(exponent)
    }

    #[inline]
    fn pow(prepared: &Self::Prepared, base: Base<T>) -> T {
        P::pow(prepared, base)
    }
}
