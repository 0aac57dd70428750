//! How `x^ν` is computed: the strategy is a type the user picks.
//!
//! A strategy receives the highlight's cosine `t ∈ [0, 1]` together with `h = 1 − t`
//! computed without cancellation (see [`Highlight`]): near the centre of a sharp highlight
//! `t` is within a few ε of 1, and only `h` still carries the angle's information.

use crate::Real;
use crate::precision::{column, figures, strategy_error};

/// How a strategy's error grows beyond the strategies table's last column (ν = 1000).
fn flat(_: f64) -> f64 {
    1.0
}

/// The base of the highlight power: the lobe's cosine `t` and `h = 1 − t`, both in `[0, 1]`.
///
/// With the default [`Stable`](Highlight::Stable) formula, `h` is computed as
/// `|a − b|²/(|a|² + |b|²)` from the lobe's two directions, so it has a small *relative*
/// error even when `t` rounds to 1; with [`Naive`] it is `1 − t`.
///
/// Invariant (kept by the constructors, assumed by the strategies): both in `[0, 1]` and
/// `t + h = 1` up to one rounding.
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
#[non_exhaustive]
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
/// The evaluator is generic over it; [`FastPow`] is the default. Per-exponent work (a table, an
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

    /// An upper bound on `|pow − exact|` (absolute) at exponent `ν`, where `exact` is the power
    /// of the input this strategy uses (`1 − h` with the stable highlight, `t` with the naive
    /// one): the strategies table of [`precision`](crate::precision) for this strategy and `T`,
    /// read from that page (the figures the repository's reference test enforces). Used by
    /// [`Shader::tolerance`](crate::Shader::tolerance).
    ///
    /// Between the table's exponents the worst column up to the next one counts; beyond its
    /// last (ν = 1000) each strategy says how its error grows. The default, for a strategy the
    /// crate has not measured, is 1: every result is in `[0, 1]`, so that always holds.
    ///
    /// ```
    /// use phong::{Exact, IntegerPower, Power};
    /// assert!(<Exact as Power<f32>>::error(40.0) < 1e-7);
    /// assert!(<IntegerPower as Power<f32>>::error(40.0) < 1e-6);  // integral ν
    /// assert!(<IntegerPower as Power<f32>>::error(40.5) > 1e-3);  // ν rounds to 41
    /// ```
    #[must_use]
    fn error(exponent: T) -> f64 {
        let _ = exponent;
        1.0
    }
}

/// `t^ν = exp(ν·ln(1 − h))` from the stable `h`, through the crate's own branch-free
/// logarithm and exponential ([`Real::one_minus_pow`]).
///
/// The power of the reference grade ([`Shader::reference`](crate::Shader::reference)). It is
/// libm's own way of computing a power, without first rounding the base:
/// for `t = 1 − h` near 1 the rounded `t` has lost the digits of `h` that decide a sharp
/// highlight, while `ln(1 − h)` formed from `h` keeps them. Straight-line code, so a batch of
/// points vectorises ([`Shader::shade_batch`](crate::Shader::shade_batch)).
///
/// Accuracy: in f32 the logarithm, the product `ν·ln(1 − h)` and the exponential are formed
/// in f64 and rounded once: within half an ulp of `(1 − h)^ν` plus `10⁻⁹`, for every ν. In f64,
/// `exp(y(1 + δ))` with `|δ| ≤ 2ε` (the logarithm and the product) is off by `|y|·2ε·e^y`, at
/// most `2ε/e` absolute, plus the exponential's ulp. Results that would be subnormal are
/// returned as 0. See the crate's precision table.
///
/// ```
/// use phong::{Base, Exact, Power};
/// let nu = <Exact as Power<f32>>::prepare(2.0);
/// assert_eq!(Exact::pow(&nu, Base::from_cos(0.5_f32)), 0.25);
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
        base.one_minus_cos.one_minus_pow(*nu)
    }

    fn error(exponent: T) -> f64 {
        strategy_error(&figures::EXACT[column::<T>()], exponent.to_f64(), flat)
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

    fn error(exponent: T) -> f64 {
        strategy_error(&figures::POWF[column::<T>()], exponent.to_f64(), flat)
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

    fn error(exponent: T) -> f64 {
        P::error(exponent)
    }
}

/// `t^n` by repeated squaring, with `n = round(ν)`: about `2·log₂ n` multiplications, no
/// transcendental function. It uses the [`Naive`](Highlight::Naive) cosine (it needs `t`, and
/// forming `t = 1 − h` from a stable `h` rounds the same way).
///
/// - Integral ν: `t^ν` up to the multiplications' rounding (relative error at most about
///   `n·ε/2`; see the strategies table in [`precision`](crate::precision) for the measured figure).
/// - Non-integral ν is **rounded to the nearest integer**: the exponent moves by up to ½,
///   which changes `t^ν` by up to about `1/(2e·ν)` absolute (0.018 at ν = 10).
/// - ν above 2³²−1 saturates there (`t^ν` is then 0 unless `t = 1`).
///
/// ```
/// use phong::{Base, IntegerPower, Power};
/// let n = <IntegerPower as Power<f64>>::prepare(40.0);
/// assert_eq!(n, 40);
/// assert!((IntegerPower::pow(&n, Base::from_cos(0.9_f64)) - 0.9_f64.powi(40)).abs() < 1e-16);
/// assert_eq!(IntegerPower::pow(&<IntegerPower as Power<f64>>::prepare(0.0), Base::from_cos(0.0)), 1.0);
/// assert_eq!(<IntegerPower as Power<f32>>::prepare(5.5), 6);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct IntegerPower;

impl<T: Real> Power<T> for IntegerPower {
    type Prepared = u32;
    const HIGHLIGHT: Highlight = Highlight::Naive;

    #[inline]
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "`as` saturates: documented"
    )]
    fn prepare(exponent: T) -> u32 {
        (exponent.to_f64() + 0.5) as u32
    }

    #[inline]
    fn pow(n: &u32, base: Base<T>) -> T {
        let (mut result, mut square, mut e) = (T::ONE, base.cos, *n);
        while e > 0 {
            if e & 1 == 1 {
                result *= square;
            }
            square *= square;
            e >>= 1;
        }
        result
    }

    /// The table's figure for integral ν, growing like ν beyond 1000 (`n` roundings), plus the
    /// exponent's own rounding: `|t^ν − t^n| ≤ |ν − n|·max_t |t^x ln t| = |ν − n|/(e·min(ν, n))`.
    fn error(exponent: T) -> f64 {
        let nu = exponent.to_f64();
        let n = f64::from(Self::prepare(exponent));
        let rounding = if nu == n {
            0.0
        } else if n.min(nu) > 0.0 {
            ((nu - n).abs() / (core::f64::consts::E * n.min(nu))).min(1.0)
        } else {
            1.0 // t⁰ = 1 against t^ν for ν < ½: anything in [0, 1]
        };
        strategy_error(&figures::INTEGER[column::<T>()], nu, |x| x) + rounding
    }
}

/// The range of `u = ν·h` a [`Table`] covers: beyond it `(1 − h)^ν < e^(−20) ≈ 2·10⁻⁹`, which
/// the table returns as 0.
const TABLE_RANGE: f64 = 20.0;

/// `t^ν` from a table of `SIZE` values with linear interpolation, built once per material.
///
/// The table is indexed by `u = ν·h` (`h = 1 − t`, from the stable highlight) over
/// `[0, min(ν, 20)]`, where `(1 − u/ν)^ν` has a second derivative at most 1 for every ν:
/// the interpolation error is about `Δu²/8` with `Δu = min(ν, 20)/(SIZE − 1)` — measured
/// `8·10⁻⁴` for `SIZE = 256` and `5·10⁻⁵` for 1024 — *whatever ν*. (Mesa's old software
/// lighting tabulated `cos^ν` uniformly in `cos`, 256 entries, and fell back to `powf` in the
/// last interval; that layout's error grows with ν, as the highlight narrows to a few
/// intervals.) Costs `SIZE` values of storage in the bound [`Shader`](crate::Shader).
///
/// Precondition: `SIZE ≥ 2` (checked at compile time).
///
/// ```
/// use phong::{Base, Power, Table};
/// let t = <Table<1024> as Power<f32>>::prepare(40.0);
/// let exact = 0.95_f32.powf(40.0);
/// assert!((Table::<1024>::pow(&t, Base::from_cos(0.95_f32)) - exact).abs() < 5e-5);
/// assert_eq!(Table::<1024>::pow(&t, Base::from_cos(1.0_f32)), 1.0);
/// assert_eq!(Table::<1024>::pow(&t, Base::from_cos(0.0_f32)), 0.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Table<const SIZE: usize>;

/// A [`Table`]'s values for one exponent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TableValues<T, const SIZE: usize> {
    values: [T; SIZE],
    /// `(SIZE − 1)/h_max`: from `h` to a fractional index.
    scale: T,
}

#[expect(
    clippy::cast_precision_loss,
    reason = "table indices and sizes, far below 2⁵³"
)]
impl<T: Real, const SIZE: usize> Power<T> for Table<SIZE> {
    type Prepared = TableValues<T, SIZE>;

    fn prepare(exponent: T) -> Self::Prepared {
        const { assert!(SIZE >= 2, "a Table needs at least 2 entries") };
        let h_max = if exponent > T::ZERO {
            (T::from_f64(TABLE_RANGE) / exponent).min(T::ONE)
        } else {
            T::ONE
        };
        let last = T::from_f64((SIZE - 1) as f64);
        let values = core::array::from_fn(|i| {
            Exact::pow(
                &exponent,
                Base::from_one_minus_cos(h_max * T::from_f64(i as f64) / last),
            )
        });
        TableValues {
            values,
            scale: last / h_max,
        }
    }

    #[inline]
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "x is in [0, SIZE − 1] here"
    )]
    fn pow(t: &Self::Prepared, base: Base<T>) -> T {
        let x = base.one_minus_cos * t.scale;
        if !(x < T::from_f64((SIZE - 1) as f64)) {
            // Past the table: the last entry is either (1 − 1)^ν = 0 (h_max = 1) or below
            // e^(−20), and the function only falls further.
            return if x == T::from_f64((SIZE - 1) as f64) {
                t.values[SIZE - 1]
            } else {
                T::ZERO
            };
        }
        let i = x.to_f64() as usize;
        let frac = x - T::from_f64(i as f64);
        // x < SIZE − 1 makes i + 1 a valid index; `get` says so without a reachable panic.
        let at = |k: usize| t.values.get(k).copied().unwrap_or(T::ZERO);
        let (a, b) = (at(i), at(i + 1));
        a + (b - a) * frac
    }

    /// The table's `Table<256>` (f32) or `Table<1024>` row, scaled for other sizes by
    /// `(1023/(SIZE − 1))²` (the interpolation's `Δu²/8`), plus twice [`Exact`]'s error (the
    /// stored values and the interpolation's rounding). Flat in ν: `Δu` stops growing at ν = 20.
    fn error(exponent: T) -> f64 {
        let nu = exponent.to_f64();
        let interpolation = if SIZE == 256 && column::<T>() == 0 {
            strategy_error(&figures::TABLE_256_F32, nu, flat)
        } else {
            let scale = 1023.0 / (SIZE as f64 - 1.0);
            strategy_error(&figures::TABLE_1024[column::<T>()], nu, flat) * scale * scale
        };
        // For 0 < ν < 1, t^ν is not Lipschitz at t = 0: on the last interval, t in
        // [0, Δh], the interpolation between 0 and Δh^ν is off by at most Δh^ν.
        let steep = if nu > 0.0 && nu < 1.0 {
            libm::pow(1.0 / (SIZE as f64 - 1.0), nu)
        } else {
            0.0
        };
        (interpolation + steep + 2.0 * <Exact as Power<T>>::error(exponent)).min(1.0)
    }
}

/// Schlick's rational approximation `t/(ν − ν·t + t) = t/(ν·h + t)` (1994): one division.
///
/// Not a close approximation of `t^ν` — it falls off more slowly (a broader tail) — but
/// monotone (up to the division's rounding: between neighbouring f32 bases it may fall by an
/// ulp, as the exhaustive sweep finds), exact at `t = 0` and `t = 1`, and in `[0, 1]`. Its maximum absolute error against
/// `t^ν` is about 0.2 for ν ≥ 5 (the strategies table has the figures).
///
/// ```
/// use phong::{Base, Power, Schlick};
/// let nu = <Schlick as Power<f32>>::prepare(10.0);
/// assert_eq!(Schlick::pow(&nu, Base::from_cos(1.0_f32)), 1.0);
/// assert_eq!(Schlick::pow(&nu, Base::from_cos(0.5_f32)), 0.5 / 5.5);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Schlick;

impl<T: Real> Power<T> for Schlick {
    type Prepared = T;

    #[inline]
    fn prepare(exponent: T) -> T {
        exponent
    }

    #[inline]
    fn pow(nu: &T, base: Base<T>) -> T {
        // For ν > 0 the denominator ν·h + t is positive: h and t are in [0, 1] with h + t ≈ 1.
        let s = (base.cos / (*nu * base.one_minus_cos + base.cos)).min(T::ONE);
        // decision 3, also at t = 0 (where the formula is 0/0); a select, not a branch.
        if *nu == T::ZERO { T::ONE } else { s }
    }

    /// The approximation's own error, the same in f32 and f64 (the table's f32 row). For
    /// `0 < ν < 1` it is unbounded below 1: at `t → 0` the formula goes to 0 like `t/ν`,
    /// while `t^ν` stays large.
    fn error(exponent: T) -> f64 {
        let nu = exponent.to_f64();
        if nu > 0.0 && nu < 1.0 {
            return 1.0;
        }
        strategy_error(&figures::SCHLICK, nu, flat)
    }
}

/// `t^ν` by [`Real::fast_pow`]: for f32 in f32 arithmetic only, `2^(ν·log₂ t)` with the
/// crate's own polynomials and one division; for f64 the same as [`Exact`]. The default of
/// [`Shader`](crate::Shader).
///
/// - `ln t` near the highlight's centre (`h ≤ 1 − √½`) from the stable `h` itself, as
///   `2·atanh(−h/(2 − h))`, so a sharp highlight keeps its digits; below, from the bits of
///   `t = m·2^k`. `2^y` for `y = ν·log₂ t` by a degree-7 polynomial and the exponent bits.
/// - Against [`Exact`] in f32: the logarithm, the product and the exponential are rounded in
///   f32 instead of once in f64, a few ε absolute instead of half an ulp (the strategies
///   table in [`precision`](crate::precision) has the figures), for about half of the work:
///   f32 lanes are twice as many per register, and one point's chain is shorter.
/// - Results that would be subnormal are returned as 0; a subnormal `t` (only the
///   [`Naive`] cosine can be one) is scaled before its logarithm.
/// - Over every f32 base in `[0, 1]` (`PHONG_EXHAUSTIVE=1 cargo test --release --test
///   exhaustive`, at ν = 1, 5, 40, 128 and 1000) within 1.0 ε of f32 absolute of the exact
///   power of `t` (0.74–1.0 ε by ν), and non-decreasing in `t` up to that error.
///
/// ```
/// use phong::{Base, FastPow, Power};
/// let nu = <FastPow as Power<f32>>::prepare(40.0);
/// assert!((FastPow::pow(&nu, Base::from_cos(0.95_f32)) - 0.95_f32.powf(40.0)).abs() < 1e-6);
/// assert_eq!(FastPow::pow(&nu, Base::from_cos(1.0_f32)), 1.0);
/// assert_eq!(FastPow::pow(&nu, Base::from_cos(0.0_f32)), 0.0);
/// let zero = <FastPow as Power<f32>>::prepare(0.0);
/// assert_eq!(FastPow::pow(&zero, Base::from_cos(0.0_f32)), 1.0);          // 0⁰ = 1
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FastPow;

impl<T: Real> Power<T> for FastPow {
    /// `[ν, ν·log₂e]`: the product is formed here, once per binding, not per point.
    type Prepared = [T; 2];

    #[inline]
    fn prepare(exponent: T) -> [T; 2] {
        [exponent, exponent * T::from_f64(core::f64::consts::LOG2_E)]
    }

    #[inline]
    fn pow(&[nu, nu_log2e]: &[T; 2], base: Base<T>) -> T {
        T::fast_pow(base.cos, base.one_minus_cos, nu, nu_log2e)
    }

    fn error(exponent: T) -> f64 {
        strategy_error(&figures::FAST_POW[column::<T>()], exponent.to_f64(), flat)
    }
}
