//! The crate's own `exp` and `ln(1 + x)`: branch-free, so that a loop over lanes vectorises.
//!
//! libm's `expf`/`log1pf` are scalar routines with data-dependent branches: a loop that calls
//! them cannot be vectorised, and the default power `t^ν = exp(ν·ln(1 − h))` needs both per
//! lit point. The functions here are straight-line code: every case split is a select, every
//! conversion between integers and floats a bit operation that packed instructions have on
//! the baseline x86-64 and AArch64 targets (no `f64 → i64` conversion, no `round`, no `fma`).
//! So the same arithmetic runs for one point and for many, with the same bits.
//!
//! - **f64**: the reductions and polynomials of FreeBSD's `msun` (as in musl): Cody–Waite
//!   `x = k·ln 2 + r` with a two-part `ln 2` and the rational form `1 + r + r·c/(2 − c)` for
//!   `exp`; `1 + x = m·2^k`, `m` in `[√½, √2)`, the correction `c = (x − (u − 1))/u` for the
//!   rounding of `u = 1 + x`, and the degree-14 series in `s = f/(2 + f)` for `ln`.
//! - **f32**: evaluated in f64 with shorter polynomials (truncation below `10⁻⁹` relative) and
//!   rounded to f32 once, so the result is within half an ulp plus that truncation. The
//!   power's product `ν·ln(1 − h)` is formed in f64 too, so `t^ν` is rounded once in all.
//!
//! Errors (ulps of the result; `tests/exhaustive.rs` measures the f32 functions over every
//! input of their domain with `PHONG_EXHAUSTIVE=1`, `tests/reference.rs` samples the f64 ones
//! against a double-double reference): see [`Real::exp`](crate::Real::exp) and
//! [`Real::ln_1p`](crate::Real::ln_1p).

#![allow(
    clippy::excessive_precision,
    reason = "msun's published constants, digit for digit, as its error analysis assumes"
)]

/// `1.5·2⁵²`: adding it to `|x| < 2⁵¹` rounds `x` to an integer, which then sits in the low
/// bits of the sum's representation (round to nearest, ties to even).
const ROUND_F64: f64 = 6_755_399_441_055_744.0;
/// `2⁵²`: `from_bits(bits(2⁵²) | k) − 2⁵²` is `k` as an f64, for `0 ≤ k < 2⁵²`.
const TWO_52: f64 = 4_503_599_627_370_496.0;
/// `ln 2` split so that `k·LN2_HI` is exact for `|k| < 2¹¹` (its low 21 bits are zero).
const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
/// `ln 2 − LN2_HI`.
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
/// `√½ − 1`: at and above it, `1 + x` is in `[√½, 1]` and `x` itself is the reduced argument.
const SQRT_HALF_MINUS_1: f64 = -0.292_893_218_813_452_5;
/// The smallest argument whose exponential is a normal f64: `(MIN_EXP − 1)·ln 2 = −1022·ln 2`.
const EXP_LOWEST_F64: f64 = -708.396_418_532_264_1;
/// Above this, `e^x` overflows f64.
const EXP_HIGHEST_F64: f64 = 709.782_712_893_384;
/// The smallest argument whose exponential is a normal f32: `−126·ln 2`.
const EXP_LOWEST_F32: f64 = -87.336_544_750_553_1;
/// Above this, `e^x` overflows f32 (`ln(f32::MAX)`); f64 arithmetic is still exact-range there.
const EXP_HIGHEST_F32: f64 = 88.722_839_052_068_35;

/// `2^k` for the integer `k` that `t = x·log₂e + ROUND_F64` holds in its low bits,
/// `−1022 ≤ k ≤ 1023`: `k + 1023` is the biased exponent, built by an integer add and shift.
#[inline]
fn pow2_from_rounded(t: f64) -> f64 {
    f64::from_bits(t.to_bits().wrapping_add(1023) << 52)
}

/// `e^x` for f64 (msun's `exp` on the reduced argument, branch-free).
///
/// `x` below `−1022·ln 2` (where the result would be subnormal) and NaN give 0; above
/// `ln(MAX)` the result is `+∞`, and below it finite (up to `MAX`).
#[inline]
pub(crate) fn exp_f64(x: f64) -> f64 {
    exp_f64_with::<true>(x)
}

/// [`exp_f64`]; with `TOP = false` only for `x < 1023.5·ln 2` (the power's arguments are
/// `≤ 0`), where it saves the select for `k = 1024` on the result's dependency chain.
#[inline]
fn exp_f64_with<const TOP: bool>(x: f64) -> f64 {
    const P1: f64 = 1.666_666_666_666_660_190_37e-1;
    const P2: f64 = -2.777_777_777_701_559_338_42e-3;
    const P3: f64 = 6.613_756_321_437_934_361_17e-5;
    const P4: f64 = -1.653_390_220_546_525_153_90e-6;
    const P5: f64 = 4.138_136_797_057_238_460_39e-8;
    let xc = clamp(x, EXP_LOWEST_F64, EXP_HIGHEST_F64);
    let t = xc * core::f64::consts::LOG2_E + ROUND_F64;
    let k = t - ROUND_F64;
    let hi = xc - k * LN2_HI; // exact: k has at most 11 bits
    let lo = k * LN2_LO;
    let r = hi - lo; // |r| ≤ ½·ln 2 (and a little)
    let rr = r * r;
    let c = r - rr * (P1 + rr * (P2 + rr * (P3 + rr * (P4 + rr * P5))));
    let y = 1.0 + (r * c / (2.0 - c) - lo + hi);
    // For k = 1024 (x in [1023.5·ln 2, ln MAX], results up to MAX) the exponent field of 2^k
    // would be 2047, which is ∞: scale by 2^1023 and then by 2 (exact) instead.
    let (t, two) = if TOP && t >= ROUND_F64 + 1024.0 {
        (t - 1.0, 2.0)
    } else {
        (t, 1.0)
    };
    let e = (y * two) * pow2_from_rounded(t);
    if x > EXP_HIGHEST_F64 {
        f64::INFINITY
    } else if x >= EXP_LOWEST_F64 {
        e
    } else {
        0.0
    }
}

/// `2^y` in f64 for the f32 functions, `y ≤ 0` (limited below to −126, f32's smallest normal
/// exponent; the caller selects 0 there): `2^y = 2^K·2^F`, `K = round(y)`, `2^F` by the
/// degree-7 minimax fit on `|F| ≤ ½` (relative error `5·10⁻¹¹`), evaluated by Estrin's scheme
/// (the same operations as Horner's, a shallower chain, which is what one point at a time
/// waits for).
#[inline]
fn exp2_wide(y: f64) -> f64 {
    // 2^F − 1 = F·P(F) on |F| ≤ ½: fitted by weighted least squares with Lawson's iteration,
    // checked against 40-digit arithmetic.
    const P: [f64; 7] = [
        0.693_147_180_704_533_1,
        0.240_226_510_665_637_83,
        0.055_504_103_659_888_68,
        0.009_618_038_131_626_911,
        0.001_333_393_505_639_808,
        0.000_154_667_564_663_839_03,
        1.519_615_665_982_524_4e-5,
    ];
    let yc = if y > -126.0 { y } else { -126.0 };
    let yc = if yc < 128.0 { yc } else { 128.0 };
    let t = yc + ROUND_F64;
    let x = yc - (t - ROUND_F64);
    let (x2, x4) = (x * x, (x * x) * (x * x));
    let p = ((1.0 + P[0] * x) + x2 * (P[1] + P[2] * x))
        + x4 * ((P[3] + P[4] * x) + x2 * (P[5] + P[6] * x));
    p * pow2_from_rounded(t)
}

/// `e^x` for f32: [`exp2_wide`]`(x·log₂e)` (the product in f64, off by `2⁻⁵³` relative)
/// rounded once. Below `−126·ln 2` and NaN: 0; above `ln(MAX)`: `+∞`.
#[inline]
#[expect(
    clippy::cast_possible_truncation,
    reason = "rounding the f64 result to f32 once is the method"
)]
pub(crate) fn exp_f32(x: f32) -> f32 {
    let xw = f64::from(x);
    let e = exp2_wide(xw * core::f64::consts::LOG2_E) as f32;
    if xw > EXP_HIGHEST_F32 {
        f32::INFINITY
    } else if xw >= EXP_LOWEST_F32 {
        e
    } else {
        0.0
    }
}

/// `(m, k)` with `u = m·2^k`, `m` in `[√½, √2)`, `k` an integer as an f64, for a positive
/// normal `u` (0 gives the finite `m = 1`, `k = −1023`: callers select that case away). Bit
/// operations only: adding `1 − √½` to the high word moves `[√½, √2)·2^k` to `[1, 2)·2^k`, so
/// the exponent field is then `k + 1023`, and the mantissa with `√½`'s high word added back is
/// `m`; `k` becomes an f64 by the `2⁵²` trick (no integer-to-float conversion, which SSE2 lacks
/// for 64-bit lanes).
#[inline]
fn split_sqrt2(u: f64) -> (f64, f64) {
    let b = u.to_bits().wrapping_add(0x0009_5f62_u64 << 32);
    let m = f64::from_bits((b & 0x000f_ffff_ffff_ffff).wrapping_add(0x3fe6_a09e_u64 << 32));
    let k = f64::from_bits(TWO_52.to_bits() | (b >> 52)) - (TWO_52 + 1023.0);
    (m, k)
}

/// The reduction of `ln(1 + x)` for `x` in `[−1, 0]`: `(f, k, c)` with
/// `ln(1 + x) = ln(1 + f) + k·ln 2 + c`, `f` in `[√½ − 1, √2 − 1)`, `k` an integer.
///
/// Where `1 + x ≥ √½` it is `(x, 0, 0)`: `x` itself, exact, so that `ln(1 − h)` keeps every
/// digit of a tiny `h`. Below, `u = 1 + x = m·2^k` and `f = m − 1` (exact); `c` corrects the
/// rounding of `u`.
#[inline]
fn ln_1p_reduce(x: f64) -> (f64, f64, f64) {
    let u = 1.0 + x;
    let (m, k) = split_sqrt2(u);
    let c = (x - (u - 1.0)) / u;
    if x >= SQRT_HALF_MINUS_1 {
        (x, 0.0, 0.0)
    } else {
        (m - 1.0, k, c)
    }
}

/// `ln(1 + x)` for f64, `x` in `[−1, 0]` (msun's `log1p`, branch-free). `x ≤ −1` gives `−∞`.
#[inline]
pub(crate) fn ln_1p_f64(x: f64) -> f64 {
    const LG1: f64 = 6.666_666_666_666_735_130e-1;
    const LG2: f64 = 3.999_999_999_940_941_908e-1;
    const LG3: f64 = 2.857_142_874_366_239_149e-1;
    const LG4: f64 = 2.222_219_843_214_978_396e-1;
    const LG5: f64 = 1.818_357_216_161_805_012e-1;
    const LG6: f64 = 1.531_383_769_920_937_332e-1;
    const LG7: f64 = 1.479_819_860_511_658_591e-1;
    let (f, k, c) = ln_1p_reduce(x);
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let r = t2 + t1;
    let ln = s * (hfsq + r) + (k * LN2_LO + c) - hfsq + f + k * LN2_HI;
    if x > -1.0 { ln } else { f64::NEG_INFINITY }
}

/// `ln(1 + x)` to about `10⁻¹⁰` relative, in f64, for an f32 `x` in `[−1, 0]`: the
/// reduction of [`ln_1p_f64`] (where `c = 0`: `1 + x` is exact in f64 for an f32 `x`) and
/// msun's four-term polynomial of `logf` (error `2⁻³⁴` in the polynomial's part, a small
/// fraction of the result).
#[inline]
fn ln_1p_wide(x: f64) -> f64 {
    const LG1: f64 = 0.666_666_626_930_236_816_41;
    const LG2: f64 = 0.400_009_721_517_562_866_21;
    const LG3: f64 = 0.284_987_866_878_509_521_48;
    const LG4: f64 = 0.242_790_788_412_094_116_21;
    let (f, k, _) = ln_1p_reduce(x);
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let r = z * (LG1 + w * LG3) + w * (LG2 + w * LG4);
    let ln = s * (hfsq + r) - hfsq + f + k * core::f64::consts::LN_2;
    if x > -1.0 { ln } else { f64::NEG_INFINITY }
}

/// `ln(1 + x)` for f32, `x` in `[−1, 0]`: [`ln_1p_wide`] rounded once. `x ≤ −1` gives `−∞`.
#[inline]
#[expect(
    clippy::cast_possible_truncation,
    reason = "rounding the f64 result to f32 once is the method"
)]
pub(crate) fn ln_1p_f32(x: f32) -> f32 {
    ln_1p_wide(f64::from(x)) as f32
}

/// `(1 − h)^ν = e^(ν·ln(1 − h))` for f64, `h` in `[0, 1]`, `ν ≥ 0`: 1 for `ν = 0` (also at
/// `h = 1`), 0 where the result would be subnormal, at most 1.
#[inline]
pub(crate) fn one_minus_pow_f64(h: f64, nu: f64) -> f64 {
    let p = exp_f64_with::<false>(nu * ln_1p_f64(-h)).min(1.0);
    if nu == 0.0 { 1.0 } else { p }
}

/// `(1 − h)^ν` for f32, `h` in `[0, 1]`, `ν ≥ 0`: `2^(ν·log₂(1 − h))` with the logarithm, the
/// product and the power of two all in f64, rounded to f32 once. Same edge cases as
/// [`one_minus_pow_f64`]. About 50 operations, no division but one, three selects.
///
/// - `u = 1 − h` in f64 is exact for `h ≥ 2⁻²⁹` and within `2⁻⁵³` otherwise, which moves the
///   result by at most `ν·2⁻⁵³` absolute: nothing for an f32 result. (f32's `1 − h` would not
///   be exact, which is why the f64 routine keeps `h` itself near `t = 1`.)
/// - `u = m·2^k`, `m` in `[√½, √2)`; `ln m = 2s + s·z·Q(z)`, `s = (m − 1)/(m + 1)`, `z = s²`,
///   with `Q` the degree-2 minimax fit (relative error `8·10⁻¹⁰` in `ln m`).
/// - `y = ν·k + ν·log₂e·ln m`, and `2^y` by [`exp2_wide`].
///
/// An error `δ` relative in the logarithm moves the result by `|y|·e^y·δ ≤ δ/e` absolute, so
/// the result is within half an ulp (the rounding to f32) plus `4·10⁻¹⁰` absolute.
#[inline]
#[expect(
    clippy::cast_possible_truncation,
    reason = "rounding the f64 result to f32 once is the method"
)]
pub(crate) fn one_minus_pow_f32(h: f32, nu: f32) -> f32 {
    const Q: [f64; 3] = ATANH_Q;
    let (nu, nu_log2e) = (f64::from(nu), f64::from(nu) * core::f64::consts::LOG2_E);
    let (m, k) = split_sqrt2(1.0 - f64::from(h));
    let f = m - 1.0;
    let s = f / (2.0 + f);
    let z = s * s;
    // Estrin's scheme, as in exp2_wide.
    let ln_m = (s + s) + s * z * ((Q[0] + z * Q[1]) + (z * z) * Q[2]);
    // log₂(u^ν) ≤ 0; below −126 (f32's smallest normal) the select below gives 0.
    let y = nu * k + nu_log2e * ln_m;
    let r = exp2_wide(y) as f32;
    // u = 0 (h = 1) splits into the finite garbage k = −1023, m = 1: 0 for ν > 0, 1 for ν = 0.
    if (h < 1.0 || nu == 0.0) && y >= -126.0 {
        r
    } else {
        0.0
    }
}

/// `Q(z)` for `(ln((1 + s)/(1 − s)) − 2s)/s³` on `z = s² ≤ ((√2 − 1)/(√2 + 1))²`, the atanh
/// tail of both f32 powers (in f64 for [`one_minus_pow_f32`], rounded to f32 for
/// [`pow_f32`]); fitted by weighted least squares with Lawson's iteration, checked against
/// 40-digit arithmetic.
const ATANH_Q: [f64; 3] = [
    0.666_667_763_821_915,
    0.399_775_415_000_709_34,
    0.298_717_299_230_052,
];

/// `2^y` in f32 for `y ≤ 0` limited below to −126 (the caller selects 0 there): `2^y =
/// 2^K·2^F`, `K = round(y)` by the `1.5·2²³` addition, `2^F` by a degree-6 polynomial in
/// Estrin's form, `2^K` from the exponent bits.
#[inline]
fn exp2_f32(y: f32) -> f32 {
    /// `1.5·2²³`: adding it to `|y| < 2²²` rounds `y` to an integer held in the low bits.
    const ROUND_F32: f32 = 12_582_912.0;
    // 2^F − 1 = F·P(F) on |F| ≤ ½: interpolation at the 7 Chebyshev nodes (exact rational
    // arithmetic), relative error 2.5·10⁻⁹, far below f32's rounding.
    const P: [f32; 6] = [
        core::f32::consts::LN_2,
        0.240_226_51,
        0.055_503_272,
        0.009_618_057,
        0.001_340_042_8,
        0.000_154_614_45,
    ];
    let yc = if y > -126.0 { y } else { -126.0 };
    let t = yc + ROUND_F32;
    let x = yc - (t - ROUND_F32); // |x| ≤ ½, exact
    // Estrin's scheme: the same operations as Horner's, a chain of about half the depth,
    // which is what one point at a time waits for.
    let (x2, x4) = (x * x, (x * x) * (x * x));
    let p = ((P[0] + P[1] * x) + x2 * (P[2] + P[3] * x)) + x4 * (P[4] + P[5] * x);
    let p = 1.0 + x * p;
    // The low 9 bits of t's representation are K mod 512; K + 127 is in [1, 127].
    p * f32::from_bits(t.to_bits().wrapping_add(127) << 23)
}

/// `(m, k)` with `u = m·2^k`, `m` in `[√½, √2)`, `k` an integer as an f32, for a positive
/// normal f32 `u` (bit operations only, as [`split_sqrt2`]; 0 gives a finite garbage pair).
#[inline]
fn split_sqrt2_f32(u: f32) -> (f32, f32) {
    /// `2²³`: `from_bits(bits(2²³) | e) − 2²³` is `e` as an f32, for `0 ≤ e < 2²³`.
    const TWO_23: f32 = 8_388_608.0;
    let b = u.to_bits().wrapping_add(0x3f80_0000 - 0x3f35_04f3);
    let m = f32::from_bits((b & 0x007f_ffff).wrapping_add(0x3f35_04f3));
    let k = f32::from_bits(TWO_23.to_bits() | (b >> 23)) - (TWO_23 + 127.0);
    (m, k)
}

/// `t^ν` for f32 with `h = 1 − t` (both in `[0, 1]`, `t + h = 1` up to a rounding), `ν ≥ 0`,
/// in f32 arithmetic only: `2^(ν·log₂ t)`. The core of [`FastPow`](crate::FastPow) for f32.
///
/// - Near the highlight's centre (`h ≤ 1 − √½`), `ln t = ln(1 − h) = 2·atanh(s)` with
///   `s = −h/(2 − h)` formed from `h` itself, so a tiny `h` keeps its digits; below,
///   `t = m·2^k` (`m` in `[√½, √2)`, from the bits of `t·2²⁴`, normal also for a subnormal
///   `t`) and
///   `ln t = k·ln 2 + 2·atanh((m − 1)/(m + 1))`. Both have `|s| ≤ 0.172`, one division (the
///   numerator and denominator are selected first), and `2·atanh(s) = 2s + s·z·Q(z)`,
///   `z = s²`, with [`one_minus_pow_f32`]'s degree-2 fit.
/// - `y = ν·k + ν·log₂e·ln m ≤ 0` and `2^y` by [`exp2_f32`]; below −126 the result is 0.
///   `nu_log2e` is `ν·log₂e` rounded to f32, formed once per binding
///   ([`FastPow::prepare`](crate::Power::prepare)), not per point.
///
/// An error `δ` relative in `y` moves the result by `|y|·ln 2·2^y·δ ≤ δ/e` absolute, so the
/// result's absolute error is a few ε (the strategies table measures it).
#[inline]
#[expect(
    clippy::cast_possible_truncation,
    reason = "the f64 fit rounded to f32 once, at compile time"
)]
pub(crate) fn pow_f32(t: f32, h: f32, nu: f32, nu_log2e: f32) -> f32 {
    const Q: [f32; 3] = [ATANH_Q[0] as f32, ATANH_Q[1] as f32, ATANH_Q[2] as f32];
    /// `2²⁴`, and `1 − √½`: at and below it `ln(1 − h)` is formed from `h`.
    const TWO_24: f32 = 16_777_216.0;
    const NEAR: f32 = 0.292_893_23;
    // The case splits on h, t and ν (all ≥ 0) compare bit patterns as integers, which order
    // as the values do: on a chip without an FPU a float comparison is a library call.
    // t·2²⁴ is exact for t ≤ 1 and normal for every t > 0, subnormal ones included: one
    // multiplication instead of a test and two selects.
    let (m, k) = split_sqrt2_f32(t * TWO_24);
    let near = h.to_bits() <= NEAR.to_bits();
    let (num, den, k) = if near {
        (-h, 2.0 - h, 0.0)
    } else {
        (m - 1.0, m + 1.0, k - 24.0)
    };
    let s = num / den;
    let z = s * s;
    let ln_m = (s + s) + s * z * ((Q[0] + z * Q[1]) + (z * z) * Q[2]);
    let y = nu * k + nu_log2e * ln_m;
    let r = exp2_f32(y).min(1.0);
    let r = if (t.to_bits() << 1) != 0 && y >= -126.0 {
        r
    } else {
        0.0
    };
    if (nu.to_bits() << 1) == 0 { 1.0 } else { r }
}

/// `t^ν` for f64 with `h = 1 − t`: [`one_minus_pow_f64`] from `h` (the core of
/// [`FastPow`](crate::FastPow) for f64 is [`Exact`](crate::Exact)'s: f64 has no wider type
/// to drop, and msun's polynomials are already f64).
#[inline]
pub(crate) fn pow_f64(_t: f64, h: f64, nu: f64, _nu_log2e: f64) -> f64 {
    one_minus_pow_f64(h, nu)
}

/// `x` limited to `[lo, hi]` by two selects (NaN gives `lo`).
#[inline]
fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    let x = if x > lo { x } else { lo };
    if x < hi { x } else { hi }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edges() {
        assert_eq!(exp_f64(0.0), 1.0);
        assert_eq!(exp_f32(0.0), 1.0);
        assert_eq!(exp_f64(-800.0), 0.0);
        assert_eq!(exp_f32(-100.0), 0.0);
        assert_eq!(exp_f64(f64::NAN), 0.0);
        assert_eq!(exp_f64(710.0), f64::INFINITY);
        assert_eq!(exp_f32(89.0), f32::INFINITY);
        assert_eq!(ln_1p_f64(0.0), 0.0);
        assert_eq!(ln_1p_f32(0.0), 0.0);
        assert_eq!(ln_1p_f64(-1.0), f64::NEG_INFINITY);
        assert_eq!(ln_1p_f32(-1.0), f32::NEG_INFINITY);
        assert_eq!(ln_1p_f64(-1e-300), -1e-300);
        assert_eq!(ln_1p_f32(-1e-40), -1e-40);
        assert_eq!(one_minus_pow_f64(1.0, 0.0), 1.0);
        assert_eq!(one_minus_pow_f32(1.0, 0.0), 1.0);
        assert_eq!(one_minus_pow_f64(1.0, 2.0), 0.0);
        assert_eq!(one_minus_pow_f32(1.0, 2.0), 0.0);
        assert_eq!(one_minus_pow_f32(0.5, 2.0), 0.25);
        assert_eq!(one_minus_pow_f64(0.5, 2.0), 0.25);
    }

    /// Against the platform's libm-quality `std` functions, which are within 1 ulp: the
    /// comparison tolerance is 2 ulps of f64 (ours ≤ 1, std's ≤ 1) and 1 ulp of f32 (ours
    /// ≤ ½ + 10⁻³, std's f64 result rounded to f32 ≤ ½ + 2⁻²⁹).
    #[test]
    fn close_to_std() {
        for i in 0..20_000 {
            let x = -f64::from(i) * 0.035_37;
            let want = x.exp();
            let got = exp_f64(x);
            assert!(
                (got - want).abs() <= 2.0 * f64::EPSILON * want,
                "exp({x}) = {got}, want {want}"
            );
            let h = f64::from(i) / 20_000.0;
            let want = (-h).ln_1p();
            let got = ln_1p_f64(-h);
            assert!(
                (got - want).abs() <= 2.0 * f64::EPSILON * want.abs(),
                "ln_1p(-{h}) = {got}, want {want}"
            );
            #[expect(clippy::cast_possible_truncation, reason = "the f32 input")]
            let xf = (x / 8.0) as f32;
            let want = f64::from(xf).exp();
            let got = f64::from(exp_f32(xf));
            if want < f64::from(f32::MIN_POSITIVE) {
                assert!(
                    got == 0.0 || got >= f64::from(f32::MIN_POSITIVE),
                    "expf({xf}) = {got} is subnormal"
                );
                continue;
            }
            assert!(
                (got - want).abs() <= f64::from(f32::EPSILON) * want,
                "expf({xf}) = {got}, want {want}"
            );
        }
    }
}
