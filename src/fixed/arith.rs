//! The integer operations of the fixed-point path: the high word of a product from 16-bit
//! halves, the inverse square root, normalisation, the dot product and the power.
//!
//! Every operation is written in 32-bit integer arithmetic that a Cortex-M0 (no 32×32→64
//! multiply, no divide, no `clz`) runs as a handful of instructions, and it is *defined* by
//! this code: the host, an FPU-less chip and a RISC-V core compute the same bits.

/// `⌊a·b/2³²⌋` up to −2: the product of the 16-bit halves without the low×low term and the
/// middle terms' low halves. `a` signed, `b` unsigned; the result lies in
/// `(a·b/2³² − 3, a·b/2³²]`. Three 16×16 multiplies (a Cortex-M0 has no 32×32→64 multiply).
#[inline(always)]
#[expect(
    clippy::cast_possible_wrap,
    clippy::cast_sign_loss,
    reason = "b's halves are below 2¹⁶; a's low half is masked to 16 bits, and a0·b1 >> 16 is below 2¹⁶"
)]
pub(crate) const fn mul_su(a: i32, b: u32) -> i32 {
    let (a1, a0) = (a >> 16, (a & 0xffff) as u32);
    let (b1, b0) = ((b >> 16) as i32, (b & 0xffff) as i32);
    (a1 * b1)
        .wrapping_add((a1 * b0) >> 16)
        .wrapping_add(((a0 * b1 as u32) >> 16) as i32)
}

/// [`mul_su`] for two signed operands (magnitudes at most 2³⁰).
#[inline(always)]
pub(crate) const fn mul_ss(a: i32, b: i32) -> i32 {
    let (a1, a0) = (a >> 16, a & 0xffff);
    let (b1, b0) = (b >> 16, b & 0xffff);
    (a1 * b1)
        .wrapping_add((a1 * b0) >> 16)
        .wrapping_add((a0 * b1) >> 16)
}

/// [`mul_su`] for two unsigned operands: in `(a·b/2³² − 3, a·b/2³²]`.
#[inline(always)]
pub(crate) const fn mul_uu(a: u32, b: u32) -> u32 {
    let (a1, a0) = (a >> 16, a & 0xffff);
    let (b1, b0) = (b >> 16, b & 0xffff);
    (a1 * b1)
        .wrapping_add((a1 * b0) >> 16)
        .wrapping_add((a0 * b1) >> 16)
}

/// `1.0` in Q30 (the unit vectors, the cosines before their last shift, the power).
pub(crate) const ONE_Q30: u32 = 1 << 30;
/// `1.0` in Q31 (the factors applied to the coefficients).
pub(crate) const ONE_Q31: u32 = 1 << 31;

/// Knots of `1/√X` for `X = k/128`, `k = 31..=128`, in Q30 (`⌊√(2⁶⁷/k)⌋`; `k = 32` is
/// `X = ¼`, exactly `2³¹`).
const KNOTS: [u32; 98] = {
    let mut t = [0u32; 98];
    let mut i = 0;
    while i < 98 {
        #[expect(clippy::cast_possible_truncation, reason = "√(2⁶⁷/31) < 2³²")]
        {
            t[i] = ((1u128 << 67) / (i as u128 + 31)).isqrt() as u32;
        }
        i += 1;
    }
    t
};

/// `⌊c²/2³²⌋`, for `c ≤ 2³¹ + 2¹⁶`: the square's high word from its 16-bit halves
/// (`c² = a₁²·2³² + 2a₁a₀·2¹⁶ + a₀²`). Exact: `⌊(A + ⌊B⌋)/2¹⁵⌋ = ⌊(A + B)/2¹⁵⌋` for an
/// integer `A = a₁a₀` and `B = a₀²/2¹⁷` (checked over every such `c`; the error analyses
/// of the callers allow it the window `(c²/2³² − 2, c²/2³²]`).
#[inline(always)]
pub(crate) const fn square(c: u32) -> u32 {
    let (a1, a0) = (c >> 16, c & 0xffff);
    a1 * a1 + ((a1 * a0 + ((a0 * a0) >> 17)) >> 15)
}

/// [`square`] of a signed `x` with `|x| < 2³¹`, without its magnitude: the same identity with
/// a signed high half `a₁ = ⌊x/2¹⁶⌋` (arithmetic shifts floor, so the floors still combine),
/// hence exactly `⌊x²/2³²⌋`, the same bits as `square(x.unsigned_abs())`.
#[inline(always)]
#[expect(
    clippy::cast_possible_wrap,
    clippy::cast_sign_loss,
    reason = "a₀²/2¹⁷ < 2¹⁵; the sum is x²/2³² ≥ 0"
)]
pub(crate) const fn square_signed(x: i32) -> u32 {
    let (a1, a0) = (x >> 16, x & 0xffff);
    let low = ((a0 as u32 * a0 as u32) >> 17) as i32;
    (a1 * a1 + ((a1 * a0 + low) >> 15)) as u32
}

/// The inverse square root's relative error bound, as measured over every 2⁷th input by
/// `inverse_square_root_is_within_its_bound` (the seed's interpolation error, squared by
/// the Newton step: `1.5·(9.2·10⁻⁵)²`, plus the multiplies' truncation; measured 1.13·10⁻⁸).
#[cfg(test)]
pub(crate) const INV_SQRT_ERROR: f64 = 1.2e-8;

/// `2³⁰/√X` (Q30) for `x = X·2³²` in `[2³⁰ − 64, 2³²)`: linear interpolation between the
/// knots (relative error ≤ 9.2·10⁻⁵, at `X = ¼`), then one Newton step
/// `g ← g + g·(1 − X·g²)/2`, within [`INV_SQRT_ERROR`].
#[inline]
pub(crate) const fn inv_sqrt(x: u32) -> u32 {
    // The knot interval, 31..=127 for the documented inputs (clamped so that no index can
    // be out of bounds for any input).
    let k = (x >> 25) as usize;
    let i = k.saturating_sub(31);
    let f = (x >> 11) & 0x3fff; // the position between knots k and k + 1, 14 bits
    let (t0, t1) = (KNOTS[i], KNOTS[i + 1]);
    let g = t0 - ((((t0 - t1) >> 10) * f) >> 4);
    let y = mul_uu(x, g); // X·g = √X·(1 + error), Q30
    let p = mul_uu(y << 1, g); // X·g², Q29, close to 1
    #[expect(clippy::cast_possible_wrap, reason = "p < 2³⁰")]
    let e = (1 << 29) - p as i32;
    let delta = mul_uu(g, e.unsigned_abs() << 2); // g·|e|/2 in Q30
    if e >= 0 { g + delta } else { g - delta }
}

/// The multiplier of [`leading_zeros`]: a de Bruijn sequence, whose top five bits after
/// multiplying `2^(k+1) − 1` differ for every `k` in `0..32`.
const DE_BRUIJN: u32 = 0x07C4_ACDD;

/// [`leading_zeros`]'s table: the leading zeros of `2^(k+1) − 1` at the index that
/// `DE_BRUIJN` gives it (built here from that property, so it cannot disagree with it).
const LEADING_ZEROS: [u8; 32] = {
    let mut t = [0u8; 32];
    let mut k = 0u32;
    while k < 32 {
        let smeared = if k == 31 {
            u32::MAX
        } else {
            (1 << (k + 1)) - 1
        };
        #[expect(clippy::cast_possible_truncation, reason = "31 − k < 32")]
        {
            t[(smeared.wrapping_mul(DE_BRUIJN) >> 27) as usize] = (31 - k) as u8;
        }
        k += 1;
    }
    t
};

/// The leading zeros of `m > 0`: the same bits as `u32::leading_zeros`, on cores without a
/// count-leading-zeros instruction (Cortex-M0, RV32IMC), where the compiler's fallback costs
/// about 40 instructions and a binary search about 28. Every bit below the highest is set
/// (five shifts and ORs), then one multiplication by a de Bruijn sequence indexes a table of
/// 32 bytes: about 15 instructions. (On a core with `clz`, such as the M4F, this costs about
/// 7 more than `clz`; stable Rust has no `cfg` that tells an ARMv7-M from an ARMv6-M.)
#[inline(always)]
const fn leading_zeros(m: u32) -> u32 {
    let mut v = m;
    v |= v >> 1;
    v |= v >> 2;
    v |= v >> 4;
    v |= v >> 8;
    v |= v >> 16;
    LEADING_ZEROS[(v.wrapping_mul(DE_BRUIJN) >> 27) as usize] as u32
}

/// A vector scaled to unit length (Q30 components) and, if asked for, its length in the
/// input's units (`LENGTH`; the length must be below 2³², as every difference of two
/// [`Point`](super::Point)s is); `None` for the zero vector.
#[inline(always)]
pub(crate) fn normalise_inline<const LENGTH: bool>([x, y, z]: [i32; 3]) -> Option<([i32; 3], u32)> {
    // The OR of the magnitudes has the leading zeros of the largest one.
    let m = x.unsigned_abs() | y.unsigned_abs() | z.unsigned_abs();
    if m == 0 {
        return None;
    }
    // Scale by a power of two so that the largest magnitude is in [2³⁰, 2³¹) (i32::MIN alone
    // has no leading zero: halved).
    let lz = leading_zeros(m);
    let (x, y, z) = if lz >= 1 {
        (x << (lz - 1), y << (lz - 1), z << (lz - 1))
    } else {
        (x >> 1, y >> 1, z >> 1)
    };
    // |a|²/2³², in [2²⁸ − 2, 3·2³⁰)
    let q = square_signed(x) + square_signed(y) + square_signed(z);
    let (q, j) = if q < 1 << 30 { (q << 2, 1) } else { (q, 0) };
    let g = inv_sqrt(q);
    let unit = [mul_su(x, g) << j, mul_su(y, g) << j, mul_su(z, g) << j];
    let length = if LENGTH {
        let a_len = mul_uu(q, g) << (2 - j); // |a| = √X·2^(32 − j)
        // Back to the input's units, rounded to nearest (a truncation would bias the
        // distance of a near light by up to one unit).
        match lz {
            0 => a_len << 1,
            1 => a_len,
            _ => (a_len >> (lz - 2)).div_ceil(2),
        }
    } else {
        0
    };
    Some((unit, length))
}

/// [`normalise_inline`] as a call: for the vectors formed once per point or per binding (the
/// eye direction, the half vector), so that flash holds two copies of the code, not four.
#[inline(never)]
pub(crate) fn normalise(v: [i32; 3]) -> Option<[i32; 3]> {
    normalise_inline::<false>(v).map(|(u, _)| u)
}

/// `a·b` of two Q30 vectors, in Q28.
#[inline(always)]
pub(crate) const fn dot(a: [i32; 3], b: [i32; 3]) -> i32 {
    mul_ss(a[0], b[0])
        .wrapping_add(mul_ss(a[1], b[1]))
        .wrapping_add(mul_ss(a[2], b[2]))
}

/// `t^ν` for `t` in `[0, 1]` (Q30) by repeated squaring, from ν's lowest bit up; `t⁰ = 1`
/// for every `t`.
#[inline]
pub(crate) fn power(t: u32, nu: u32) -> u32 {
    if nu == 0 {
        return ONE_Q30;
    }
    // The squares up to ν's lowest set bit, which then takes its square as is (no
    // multiplication by 1); then one square per further bit and a product per set bit.
    let (mut base, mut n) = (t, nu);
    while n & 1 == 0 {
        base = square(base) << 2;
        n >>= 1;
    }
    let mut result = base;
    n >>= 1;
    while n != 0 {
        base = square(base) << 2;
        if n & 1 != 0 {
            result = mul_uu(result, base) << 2;
        }
        n >>= 1;
    }
    result
}

/// An attenuation coefficient as `m·2^−(24 + e)`: a 32-bit mantissa and its own exponent
/// `e` in `0..=24`, so that small coefficients keep 32 significant bits (a plain Q8.24 would
/// give `c2 = 2.4·10⁻⁴` a resolution of 10⁻⁴ relative).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub(crate) struct Coefficient {
    pub(crate) m: u32,
    pub(crate) e: u32,
}

impl Coefficient {
    /// The largest exponent.
    pub(crate) const MAX_EXPONENT: u32 = 24;
}

/// The attenuation `min(1, 1/x)` in Q31 for `x = c0 + c1·d + c2·d²` (`d` in Q24, below 2³²;
/// every coefficient below 256).
#[inline]
#[expect(
    clippy::cast_possible_truncation,
    reason = "shifted into 32 bits first"
)]
pub(crate) fn falloff(d: u32, [c0, c1, c2]: [Coefficient; 3]) -> u32 {
    // Each term in Q(32 + e_i), in 64 bits (each below 2⁵⁶: c_i·2^e_i < 2⁸, d < 2⁸ in value);
    // c2·d·d with d split so that no product exceeds 2⁶⁴.
    let d64 = u64::from(d);
    let t0 = u64::from(c0.m) << 8;
    let t1 = (u64::from(c1.m) * d64) >> 16;
    let c2d = (u64::from(c2.m) * d64) >> 16; // < 2⁴⁸
    let (dh, dl) = (u64::from(d >> 16), u64::from(d & 0xffff));
    let t2 = ((c2d * dh) >> 8) + ((c2d * dl) >> 24);
    // Aligned to the finest common format Q(32 + e).
    let e = c0.e.min(c1.e).min(c2.e);
    let x = (t0 >> (c0.e - e)) + (t1 >> (c1.e - e)) + (t2 >> (c2.e - e));
    if x <= 1 << (32 + e) {
        return ONE_Q31;
    }
    // x = xn·2^r with xn in [2³⁰, 2³²) and r even, so 1/x = (1/√xn)²·2^(−r).
    let bits = 64 - x.leading_zeros(); // 33..=58
    let r = bits - 32 + (bits & 1);
    let xn = (x >> r) as u32;
    let s2 = square(inv_sqrt(xn)); // 1/Xn in Q28, Xn = xn/2³²
    // x's value is Xn·2^(r − e): g = (1/Xn)·2^(e − r), in Q31 s2·2^(3 + e − r).
    let g = if r < e + 3 {
        s2 << (e + 3 - r)
    } else {
        s2.checked_shr(r - e - 3).unwrap_or(0)
    };
    if g > ONE_Q31 { ONE_Q31 } else { g }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 16-bit-halves products lie within their documented window of the exact product,
    /// on the edges of their operand ranges and on a pseudo-random sweep.
    #[test]
    fn products_are_within_three_units_below_the_exact_high_word() {
        let mut s = 0x1234_5678_9abc_def0u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        let edges = [
            0u32,
            1,
            0xffff,
            0x1_0000,
            1 << 30,
            (1 << 31) - 1,
            1 << 31,
            u32::MAX,
        ];
        let mut pairs: Vec<(u32, u32)> = edges
            .iter()
            .flat_map(|&a| edges.iter().map(move |&b| (a, b)))
            .collect();
        pairs.extend((0..200_000).map(|_| {
            let r = next();
            (r as u32, (r >> 32) as u32)
        }));
        for (a, b) in pairs {
            let exact = (u64::from(a) * u64::from(b)) >> 32;
            let got = u64::from(mul_uu(a, b));
            assert!(got <= exact && exact - got < 3, "uu {a} {b}");
            let sa = a as i32;
            let exact = (i64::from(sa) * i64::from(b)).div_euclid(1 << 32);
            let got = i64::from(mul_su(sa, b));
            assert!(got <= exact && exact - got < 3, "su {sa} {b}");
            let (sa, sb) = ((a as i32) >> 1, (b as i32) >> 1);
            let exact = (i64::from(sa) * i64::from(sb)).div_euclid(1 << 32);
            let got = i64::from(mul_ss(sa, sb));
            assert!(got <= exact && exact - got < 3, "ss {sa} {sb}");
        }
    }

    /// The inverse square root over its whole input range (every 2⁷th input): within
    /// [`INV_SQRT_ERROR`] relative of `2³⁰/√X`.
    /// `Shader::new`'s coefficient form: the largest exponent (so the most significant bits),
    /// and the value within half a unit of the mantissa.
    #[test]
    fn coefficients_keep_32_significant_bits() {
        let mut v = 255.999f64;
        while v > 1e-12 {
            let c = super::super::coefficient(v);
            let unit = 2f64.powi(-(24 + c.e as i32));
            assert!(
                (f64::from(c.m) * unit - v).abs() <= unit / 2.0,
                "{v}: {c:?}"
            );
            assert!(
                c.e == Coefficient::MAX_EXPONENT || v / unit >= 2f64.powi(31) - 0.5,
                "{v}: {c:?}"
            );
            v *= 0.937;
        }
        assert_eq!(
            super::super::coefficient(0.0),
            Coefficient {
                m: 0,
                e: Coefficient::MAX_EXPONENT
            }
        );
    }

    #[test]
    fn leading_zeros_is_the_core_one() {
        for m in (1..=u32::MAX)
            .step_by(997)
            .chain((0..32).map(|k| 1 << k))
            .chain((1..32).map(|k| (1 << k) - 1))
            .chain((1..32).map(|k| (1 << k) + 1))
            .chain([u32::MAX])
        {
            assert_eq!(leading_zeros(m), m.leading_zeros(), "{m}");
        }
    }

    #[test]
    fn inverse_square_root_is_within_its_bound() {
        const TOLERANCE: f64 = INV_SQRT_ERROR;
        let mut worst = 0.0f64;
        for x in ((1u32 << 30) - 64..=u32::MAX).step_by(128) {
            let exact = (1u64 << 30) as f64 / (f64::from(x) / 2f64.powi(32)).sqrt();
            let rel = (f64::from(inv_sqrt(x)) - exact).abs() / exact;
            worst = worst.max(rel);
        }
        println!("inverse square root: worst relative error {worst:e}");
        assert!(worst < TOLERANCE, "worst {worst:e}");
    }

    /// The square's high word is exactly `⌊c²/2³²⌋`, on the edges and a sweep (every `c` up
    /// to `2³¹ + 2¹⁶` when checked by hand: the identity in [`square`]'s doc).
    #[test]
    fn square_is_the_exact_high_word() {
        let top = (1u32 << 31) + (1 << 16);
        for c in (0..=top)
            .step_by(4099)
            .chain([0, 1, 0xffff, 1 << 16, 1 << 30, 1 << 31, top])
        {
            let exact = (u64::from(c) * u64::from(c)) >> 32;
            assert_eq!(u64::from(square(c)), exact, "{c}");
        }
    }

    /// The signed square is the unsigned one of the magnitude, on the edges and a sweep of
    /// both signs (every `x` with `|x| < 2³¹` when checked by hand).
    #[test]
    fn signed_square_is_the_square_of_the_magnitude() {
        let top = i32::MAX;
        for x in (0..=top)
            .step_by(4099)
            .chain([0, 1, 0xffff, 0x1_0000, 0x1_0001, 1 << 30, top])
            .flat_map(|x| [x, -x])
        {
            assert_eq!(square_signed(x), square(x.unsigned_abs()), "{x}");
        }
    }

    /// At each knot `X = k/128` the seed is the knot itself, `⌊2³⁰/√X⌋`, at most one unit
    /// below the root: the Newton step from below must not go down (`X·g² < 1` adds
    /// `g·(1 − X·g²)/2`), so the result is at least the knot.
    #[test]
    fn inverse_square_root_rises_from_a_seed_below_the_root() {
        for k in 32..=127u32 {
            let knot = u32::try_from(((1u128 << 67) / u128::from(k)).isqrt()).unwrap();
            let got = inv_sqrt(k << 25);
            assert!(got >= knot, "k = {k}: {got} below the seed {knot}");
        }
    }

    /// Unit vectors and lengths against f64 for vectors of every scale the path accepts,
    /// and the zero vector. Tolerances: components within [`INV_SQRT_ERROR`] plus 2⁻²⁷ (the
    /// three squares' truncation, `3·2/2²⁸` of `|a|² ≥ 2²⁸`, halved by the root) plus 2⁻²⁷
    /// (the unit product's truncation, up to 3 units, shifted by `j ≤ 1`); lengths the same
    /// relative, plus one unit of the input (the final shift).
    #[test]
    fn normalise_matches_f64() {
        assert_eq!(normalise_inline::<true>([0; 3]), None);
        assert_eq!(normalise([i32::MIN, 0, 0]), Some([-(1 << 30), 0, 0]));
        let mut worst = [0.0f64; 2];
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        for i in 0..100_000u32 {
            s = s
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let scale = i % 31; // magnitudes below 2^(scale + 1): every scale up to 2³¹
            let c = |k: u32| (s.rotate_left(k * 21) as i32) >> (31 - scale);
            let v = [c(0), c(1), c(2)];
            let Some((u, len)) = normalise_inline::<true>(v) else {
                assert_eq!(v, [0; 3]);
                continue;
            };
            let f: Vec<f64> = v.iter().map(|&c| f64::from(c)).collect();
            let l = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
            let tolerance = INV_SQRT_ERROR + 2.0 * 2f64.powi(-27);
            for k in 0..3 {
                let got = f64::from(u[k]) / f64::from(ONE_Q30);
                let e = (got - f[k] / l).abs();
                worst[0] = worst[0].max(e);
                assert!(e < tolerance, "{v:?}: {u:?}");
            }
            let e = (f64::from(len) - l).abs();
            worst[1] = worst[1].max((e - 1.0).max(0.0) / l);
            assert!(e <= l * tolerance + 1.0, "{v:?}: {len} vs {l}");
        }
        println!(
            "normalise: worst component error {:e}, worst relative length error {:e}",
            worst[0], worst[1]
        );
    }

    /// Squaring against f64's `powi`, Q30 in and out: within `3·(ν + 17)·2⁻²⁸`. Each multiply
    /// truncates by less than `3·2⁻²⁸`; squaring doubles the error of the base at most
    /// (`2t ≤ 2`), so the `k`-th square carries `3·(2ᵏ − 1)·2⁻²⁸`, and the selected squares
    /// sum to `3ν·2⁻²⁸` plus one truncation per multiply (at most 17 for ν < 2¹⁶).
    #[test]
    fn power_matches_powi() {
        for nu in [0u32, 1, 2, 3, 5, 24, 40, 128, 1000, 65_535] {
            for i in 0..=1024u32 {
                let t = (u64::from(i) * u64::from(ONE_Q30) / 1024) as u32;
                let exact = (f64::from(t) / f64::from(ONE_Q30)).powi(nu as i32);
                let got = f64::from(power(t, nu)) / f64::from(ONE_Q30);
                let tolerance = 3.0 * f64::from(nu + 17) * 2f64.powi(-28);
                assert!(
                    (got - exact).abs() <= tolerance,
                    "{nu} {t}: {got} vs {exact}"
                );
            }
        }
        assert_eq!(power(0, 0), ONE_Q30);
    }

    /// Just past the clamp the factor is at most 1, whatever the roundings.
    #[test]
    fn falloff_never_exceeds_one() {
        // Just past the clamp, x = 1 + δ, the root's and the square's roundings can put
        // 1/x above 1: the factor must still be at most 1 (Q31).
        for c1 in [1e-9, 1e-8, 1e-7, 1e-6] {
            let cq = [
                super::super::coefficient(1.0),
                super::super::coefficient(c1),
                Coefficient::default(),
            ];
            for d in (0..1u32 << 26).step_by(997) {
                let f = falloff(d, cq);
                assert!(f <= ONE_Q31, "c1 = {c1:e}, d = {d}: {f}");
            }
        }
    }

    /// The attenuation against f64 over distances and coefficients of the accepted ranges,
    /// small coefficients included: within `2·INV_SQRT_ERROR` (the reciprocal is the inverse
    /// square root squared) plus 2⁻²⁷ (the square's truncation, 2 units of Q28 on `1/Xn ≥ 1`)
    /// plus 2⁻²⁶ (the terms' truncations: a few units of `x`'s last place, relative to `x > 1`).
    #[test]
    fn falloff_matches_f64() {
        // The coefficient as Shader::new stores it, and its exact value.
        let coefficient = |v: f64| {
            let c = super::super::coefficient(v);
            (c, f64::from(c.m) / 2f64.powi(24 + c.e as i32))
        };
        let q24 = |x: f64| (x * 2f64.powi(24)).round() as u32;
        let mut worst = 0.0f64;
        for c in [
            [1.0, 0.0, 0.0],
            [0.4, 0.6, 1.2],
            [0.0, 0.0, 1.0],
            [1.0, 0.2, 0.05],
            [2.0, 255.0, 255.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 0.000_244_144_350_347_142_75],
            [1.0, 1e-7, 3e-9],
        ] {
            let (cq, exact_c): (Vec<Coefficient>, Vec<f64>) =
                c.iter().map(|&v| coefficient(v)).unzip();
            let cq = [cq[0], cq[1], cq[2]];
            for i in 0..2000 {
                let d = f64::from(q24(221.0 * (f64::from(i) / 2000.0).powi(3))) / 2f64.powi(24);
                let x = exact_c[0] + exact_c[1] * d + exact_c[2] * d * d;
                let exact = (1.0 / x).min(1.0);
                let got = f64::from(falloff(q24(d), cq)) / f64::from(ONE_Q31);
                let tolerance = 2.0 * INV_SQRT_ERROR + 2f64.powi(-27) + 2f64.powi(-26);
                worst = worst.max((got - exact).abs());
                assert!(
                    (got - exact).abs() < tolerance,
                    "{c:?} {d}: {got} vs {exact}"
                );
            }
        }
        println!("falloff: worst absolute error {worst:e}");
    }
}
