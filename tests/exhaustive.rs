//! Exhaustive sweeps over f32 inputs. Opt-in: `PHONG_EXHAUSTIVE=1 cargo test --release --test
//! exhaustive -- --nocapture` visits every value; without it every 4099th value is visited, so
//! the same checks still run, in about a second, on half a million inputs.
//!
//! - attenuation, clamped and OpenGL, over every non-negative finite f32 distance for a set of
//!   coefficient triples: never NaN, in range, non-increasing, and within the documented error;
//! - the specular power over every f32 base in [0, 1] for ν ∈ {0, 1, 5, 40, 128, 1000}: never
//!   NaN, in [0, 1], non-decreasing in the base, and within the documented error;
//! - the crate's own `Real::exp` over every f32 in `[−126·ln 2, 0]` and `Real::ln_1p` over every
//!   f32 in `[−1, 0]`: within the ulps their docs state, monotone; and the f64 versions on 10⁶
//!   seeded samples against the double-double reference.

use phong_testkit as support;
use phong_testkit::for_each_power;

use phong::{Attenuation, Base, Power, Real};
use std::time::Instant;
use support::dd::Dd;

/// Every non-negative finite f32, as bits, is in `0..=MAX_BITS`.
const MAX_BITS: u32 = 0x7f7f_ffff;
/// Every f32 in [0, 1], as bits, is in `0..=ONE_BITS`.
const ONE_BITS: u32 = 0x3f80_0000;

fn stride() -> u32 {
    if std::env::var_os("PHONG_EXHAUSTIVE").is_some_and(|v| v == "1") {
        1
    } else {
        4099
    }
}

/// The attenuation factor's error bound relative to its largest value, in f32's ε: the
/// precision table's figures (clamped 1.5, OpenGL 1), plus where the factor is subnormal one
/// η (`support::eta`) for each of the five operations.
const ATTENUATION_EPS: [f64; 2] = [1.5, 1.0];
/// The power's error bound over every base, in f32's ε: `exp(y(1 + δ))` with `|δ| ≤ 2ε` is
/// off by at most `2ε/e`, exp and log1p themselves by 1 ulp of a value ≤ 1, and `h = 1 − t`
/// rounds (by ≤ ε/4) only for t < ½, where the power's slope is at most 1 for these ν: 3ε.
const POWER_EPS: f64 = 3.0;

/// What one half of a sweep saw.
#[derive(Clone, Copy, Debug)]
struct Summary {
    first: f32,
    last: f32,
    worst_eps: f64,
}

/// Runs `half` on `[lo, mid]` and `(mid, hi]` on two threads (inputs `lo, lo + step, …`).
fn sweep(
    lo: u32,
    hi: u32,
    step: u32,
    half: impl Fn(u32, u32) -> Summary + Sync,
) -> (Summary, Summary) {
    let mid = lo + (hi - lo) / 2 / step * step;
    std::thread::scope(|s| {
        let a = s.spawn(|| half(lo, mid));
        let b = s.spawn(|| half(mid + step, hi));
        (a.join().unwrap(), b.join().unwrap())
    })
}

fn attenuation_half(a: &Attenuation<f32>, lo: u32, hi: u32, step: u32) -> Summary {
    let (c, opengl) = (
        [a.constant(), a.linear(), a.quadratic()].map(f64::from),
        a.falloff() == phong::Falloff::OpenGl,
    );
    let max = f64::from(a.max_factor());
    let bound = ATTENUATION_EPS[usize::from(opengl)];
    let (mut prev, mut first, mut worst) = (f32::INFINITY, None, 0.0f64);
    for bits in (lo..=hi).step_by(step as usize).chain([hi]) {
        let d = f32::from_bits(bits);
        let f = a.factor(d);
        assert!(
            f.is_finite() && f >= 0.0 && f64::from(f) <= max,
            "{a:?} at d = {d:e}: {f}"
        );
        assert!(f <= prev, "{a:?} rises at d = {d:e}: {prev} then {f}");
        let dd = f64::from(d);
        let den = c[0] + dd * (c[1] + c[2] * dd);
        let exact = if opengl {
            1.0 / den
        } else {
            (1.0 / den).min(1.0)
        };
        let err = (f64::from(f) - exact).abs();
        let tol = bound * f64::from(f32::EPSILON) * max + 5.0 * support::eta::<f32>();
        assert!(err <= tol, "{a:?} at d = {d:e}: {f} vs {exact}");
        worst = worst.max(err / max / f64::from(f32::EPSILON));
        first.get_or_insert(f);
        prev = f;
    }
    Summary {
        first: first.unwrap_or(prev),
        last: prev,
        worst_eps: worst,
    }
}

#[test]
fn attenuation_over_every_distance() {
    let step = stride();
    let triples = [
        [0.0, 0.0, 1.0],
        [1.0, 0.1, 0.01],
        [0.5, 0.5, 0.0],
        [1.0, 0.0, 1e-6],
        [0.0, 1.0, 0.0],
        [2.0, 1e3, 1e6],
    ];
    for c in triples {
        for opengl in [false, true] {
            let a = if opengl {
                Attenuation::opengl(c[0], c[1], c[2])
            } else {
                Attenuation::clamped(c[0], c[1], c[2])
            };
            let Ok(a) = a else {
                assert!(opengl && c[0] == 0.0, "{c:?} rejected");
                continue;
            };
            let start = Instant::now();
            let (x, y) = sweep(0, MAX_BITS, step, |lo, hi| {
                attenuation_half(&a, lo, hi, step)
            });
            assert!(y.first <= x.last, "{a:?} rises across the seam");
            println!(
                "attenuation {:?} c = {c:?}: {} distances, worst {:.3} ε, {:.1} s",
                a.falloff(),
                (MAX_BITS / step) + 1,
                x.worst_eps.max(y.worst_eps),
                start.elapsed().as_secs_f64()
            );
        }
    }
}

/// How far a strategy's `t^ν` may fall between neighbouring bases, relative to the value:
/// 0 (exactly monotone) for all but two, found by this sweep. `FastPow`'s f32 polynomials
/// may wobble within its error (each step is rounded in f32); `Schlick`'s
/// division rounds non-monotonically by an ulp (ν = 5: `1.4305124e-7` then `1.4305122e-7`
/// at t = 7.1525574e-7). Both are documented.
fn allowed_fall<P: Power<f32>>(name: &str, nu: f32, value: f32) -> f32 {
    match name {
        "FastPow" | "Naive<FastPow>" => P::error(nu) as f32,
        "Schlick" => 2.0 * f32::EPSILON * value, // two ulps of the value
        _ => 0.0,
    }
}

/// `PHONG_SWEEP_ONLY=Name` restricts the power sweep to one strategy (to finish a long run).
fn selected(name: &str) -> bool {
    std::env::var("PHONG_SWEEP_ONLY").map_or(true, |only| only == name)
}

fn power_half<P: Power<f32>>(name: &str, nu: f32, lo: u32, hi: u32, step: u32) -> Summary {
    let prepared = P::prepare(nu);
    // The strategy's own figure (the precision page's strategies table, read by the crate)
    // plus the input's rounding: `h = 1 − t` is exact for t ≥ ½ and rounds below, where the
    // power's slope is at most 1 for these ν (POWER_EPS covers it and Exact's own ½ ulp).
    let bound = POWER_EPS + P::error(nu) / f64::from(f32::EPSILON);
    let (mut prev, mut first, mut worst) = (0.0f32, None, 0.0f64);
    for bits in (lo..=hi).step_by(step as usize).chain([hi]) {
        let t = f32::from_bits(bits);
        let p = P::pow(&prepared, Base::from_cos(t));
        assert!((0.0..=1.0).contains(&p), "ν = {nu}, t = {t:e}: {p}");
        let fall = allowed_fall::<P>(name, nu, prev);
        assert!(
            p >= prev - fall,
            "{name} ν = {nu}: falls at t = {t:e}: {prev} then {p}"
        );
        let exact = f64::from(t).powf(f64::from(nu));
        let exact = if nu == 0.0 { 1.0 } else { exact };
        let err = (f64::from(p) - exact).abs() / f64::from(f32::EPSILON);
        assert!(
            err <= bound,
            "ν = {nu}, t = {t:e}: {p} vs {exact} ({err} ε > {bound} ε)"
        );
        worst = worst.max(err);
        first.get_or_insert(p);
        prev = p;
    }
    Summary {
        first: first.unwrap_or(prev),
        last: prev,
        worst_eps: worst,
    }
}

/// Every power strategy of the one list (`testkit/src/knobs.rs`) over every f32 base in
/// [0, 1] for the strategies table's ν: in [0, 1], non-decreasing in the base, `1^ν = 1`, and
/// within the strategy's documented error.
#[test]
fn every_power_strategy_over_every_base() {
    let step = stride();
    macro_rules! sweep_power {
        ($p:ty, $name:expr) => {
            for nu in [0.0f32, 1.0, 5.0, 40.0, 128.0, 1000.0] {
                if !selected($name) {
                    continue;
                }
                let start = Instant::now();
                let (x, y) = sweep(0, ONE_BITS, step, |lo, hi| {
                    power_half::<$p>($name, nu, lo, hi, step)
                });
                assert!(
                    y.first >= x.last - allowed_fall::<$p>($name, nu, x.last),
                    "{}: ν = {nu}: falls across the seam",
                    $name
                );
                assert_eq!(y.last, 1.0, "{}: 1^ν = 1", $name);
                println!(
                    "power {} ν = {nu}: {} bases, worst {:.3} ε, {:.1} s",
                    $name,
                    (ONE_BITS / step) + 1,
                    x.worst_eps.max(y.worst_eps),
                    start.elapsed().as_secs_f64()
                );
            }
        };
    }
    for_each_power!(sweep_power);
}

/// Every normaliser of the one list (`testkit/src/knobs.rs`) over every positive finite f32
/// `x`: inside the direct domain (`x` in `[MIN_POSITIVE/ε, MAX]`, where the evaluator uses
/// them) the unit vector of `(1, 0, 0)` at squared length `x`, `1/√x`, within the normaliser's
/// documented error (`Normalizer::error`, the precision page's row) relative; outside it,
/// finite and no panic.
#[test]
fn every_normalizer_over_every_positive_f32() {
    use phong::{Normalizer, Vec3};
    use phong_testkit::for_each_normalizer;
    fn one<R: Normalizer<f32>>(name: &str) {
        let step = stride();
        let bound = R::error();
        let lo_domain = f32::MIN_POSITIVE / f32::EPSILON;
        let half = |lo: u32, hi: u32| {
            let mut worst = 0.0f64;
            for bits in (lo..=hi).step_by(step as usize).chain([hi]) {
                let x = f32::from_bits(bits);
                let (u, _) = R::unit_and_length(Vec3::new(1.0, 0.0, 0.0), x);
                if x >= lo_domain {
                    let err = (f64::from(u.x) * f64::from(x).sqrt() - 1.0).abs();
                    assert!(
                        err <= bound,
                        "{name}, x = {x:e}: 1/√x off by {err:e} > {bound:e}"
                    );
                    worst = worst.max(err);
                } else {
                    assert!(!u.x.is_nan(), "{name}, x = {x:e}: NaN");
                }
            }
            Summary {
                first: 0.0,
                last: 0.0,
                worst_eps: worst / f64::from(f32::EPSILON),
            }
        };
        let (a, b) = sweep(1, MAX_BITS, step, half);
        println!(
            "{name}: {} inputs, worst {:.3} ε (documented {:.1} ε)",
            MAX_BITS / step + 1,
            a.worst_eps.max(b.worst_eps),
            bound / f64::from(f32::EPSILON)
        );
    }
    macro_rules! each {
        ($r:ty, $name:expr) => {
            one::<$r>($name);
        };
    }
    for_each_normalizer!(each);
}

/// `Real::exp` and `Real::ln_1p` for f32: within this many ulps of the exact result over every
/// input of their domain (their docs state it). Rounding to f32 alone is ½ ulp; the f64
/// polynomials underneath add less than `10⁻⁹` relative, ≈ 0.02 ulp at most.
const ELEMENTARY_F32_ULPS: f64 = 0.501;
/// The same for f64, on samples (msun's methods: under 1 ulp).
const ELEMENTARY_F64_ULPS: f64 = 1.0;

/// The error of `got` in ulps of `exact` (of the type with `digits` significand bits).
fn ulps(got: f64, exact: f64, digits: i32) -> f64 {
    if got == exact {
        return 0.0;
    }
    let ulp = 2f64.powi(exact.abs().log2().floor() as i32 + 1 - digits);
    (got - exact).abs() / ulp
}

/// Sweeps `f` over the f32 bit patterns `lo..=hi` (in the order of the bit patterns: for
/// negative numbers from −0 upwards in magnitude) against `exact`: the worst ulps and where,
/// and whether `f` is monotone — non-increasing along the patterns for negative numbers
/// (`exp`, `ln_1p` as the magnitude grows), non-decreasing for positive ones (`exp`).
fn elementary_half(
    f: fn(f32) -> f32,
    exact: fn(f64) -> f64,
    lo: u32,
    hi: u32,
    step: u32,
) -> (f64, f32) {
    let falling = f32::from_bits(lo).is_sign_negative();
    let (mut worst, mut at) = (0.0f64, 0.0f32);
    let mut prev = if falling { f32::INFINITY } else { 0.0 };
    for bits in (lo..=hi).step_by(step as usize).chain([hi]) {
        let x = f32::from_bits(bits);
        let got = f(x);
        let want = exact(f64::from(x));
        let monotone = if falling { got <= prev } else { got >= prev };
        assert!(monotone, "not monotone at {x:e}: {prev} then {got}");
        prev = got;
        let e = ulps(f64::from(got), want, 24);
        if e > worst {
            (worst, at) = (e, x);
        }
    }
    (worst, at)
}

/// [`elementary_half`] over the f32 from `first` to `last` (of one sign; in bit-pattern order),
/// on two threads.
fn elementary_sweep(name: &str, f: fn(f32) -> f32, exact: fn(f64) -> f64, first: f32, last: f32) {
    let (lo, hi, step) = (first.to_bits(), last.to_bits(), stride());
    let mid = lo + (hi - lo) / 2 / step * step;
    let start = Instant::now();
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| elementary_half(f, exact, lo, mid, step));
        let b = s.spawn(|| elementary_half(f, exact, mid + step, hi, step));
        (a.join().unwrap(), b.join().unwrap())
    });
    let (worst, at) = if a.0 >= b.0 { a } else { b };
    println!(
        "{name} f32: {} inputs, worst {worst:.4} ulp at {at:e}, {:.1} s",
        (hi - lo) / step + 1,
        start.elapsed().as_secs_f64()
    );
    assert!(
        worst <= ELEMENTARY_F32_ULPS,
        "{name}: {worst} ulp at {at:e} exceeds {ELEMENTARY_F32_ULPS}"
    );
}

#[test]
fn exp_over_every_f32() {
    // Down to −126·ln 2, where the result reaches the smallest normal (below: 0 by contract),
    // and up to ln(MAX), the largest f32 whose exponential rounds to a finite f32.
    let (lowest, highest) = (-87.336_54_f32, f32::from_bits(0x42b1_7217));
    elementary_sweep("exp", <f32 as Real>::exp, f64::exp, -0.0, lowest);
    elementary_sweep("exp", <f32 as Real>::exp, f64::exp, 0.0, highest);
    assert_eq!(Real::exp(-87.4_f32), 0.0);
    assert!(Real::exp(highest).is_finite());
    assert_eq!(
        Real::exp(f32::from_bits(highest.to_bits() + 1)),
        f32::INFINITY
    );
}

#[test]
fn ln_1p_over_every_f32() {
    // −1 gives −∞ exactly; the sweep stops one below.
    elementary_sweep(
        "ln_1p",
        <f32 as Real>::ln_1p,
        f64::ln_1p,
        -0.0,
        f32::from_bits((-1.0f32).to_bits() - 1),
    );
    assert_eq!(Real::ln_1p(-1.0_f32), f32::NEG_INFINITY);
}

/// The error of the f64 `got` in ulps of `exact`, measured against the double-double value
/// itself (not its rounding to f64, which would round the error to whole ulps and hide
/// anything below 1.5 ulp).
fn ulps_dd(got: f64, exact: Dd) -> f64 {
    let e = exact.to_f64().abs().log2().floor() as i32 + 1 - 53;
    // In two factors: below 2⁻¹⁰²² the ulp is subnormal, and `powi` of it alone gives 0.
    let ulp = 2f64.powi(e / 2) * 2f64.powi(e - e / 2);
    (Dd::from(got) - exact).to_f64().abs() / ulp
}

#[test]
fn elementary_f64_sampled() {
    let mut rng = support::Rng(0x656c_656d);
    let (mut worst_exp, mut worst_ln) = (0.0f64, 0.0f64);
    for i in 0..1_000_000 {
        // Half the samples near 0 (where the arguments of a sharp highlight are), half spread.
        // (Down to −600: the double-double exp underflows in its reduction below about −680.)
        let x = if i % 2 == 0 {
            -rng.unit() * 600.0
        } else {
            -(-rng.unit() * 40.0).exp()
        };
        let e = ulps_dd(Real::exp(x), Dd::from(x).exp());
        assert!(e <= ELEMENTARY_F64_ULPS, "exp({x:e}): {e} ulp");
        worst_exp = worst_exp.max(e);
        // Every significand bit random (`unit()` alone is a multiple of 2⁻⁵³, for which
        // `1 − h` is exact in [¼, 1) and the reduction's rounding correction never acts).
        let h = if i % 2 == 0 {
            let u = rng.unit();
            f64::from_bits((u.to_bits() & !0x000f_ffff_ffff_ffff) | (rng.next_u64() >> 12))
        } else {
            (-rng.unit() * 700.0).exp()
        };
        // ln(1 − h) = −h − h²/2 − h³/3 − …: for tiny h the series, exactly enough in f64
        // (the double-double 1 − h would round h away).
        let want = if h < 1e-9 {
            -Dd::from(h) - Dd::from(h) * Dd::from(h) * Dd::from(0.5)
        } else {
            (Dd::ONE - Dd::from(h)).ln()
        };
        let l = ulps_dd(Real::ln_1p(-h), want);
        assert!(
            l <= ELEMENTARY_F64_ULPS,
            "ln_1p(−{h:e}) = {} vs {}: {l} ulp",
            Real::ln_1p(-h),
            want.to_f64()
        );
        worst_ln = worst_ln.max(l);
    }
    // Positive arguments up to ln(MAX) (the last 10⁻³ of them next to it, where 2^k is 2¹⁰²⁴).
    let edge = 709.782_712_893_384_f64;
    for i in 0..100_000 {
        let x = if i % 2 == 0 {
            rng.unit() * edge
        } else {
            edge - rng.unit() * 1e-3
        };
        let e = ulps_dd(Real::exp(x), Dd::from(x).exp());
        assert!(e <= ELEMENTARY_F64_ULPS, "exp({x:e}): {e} ulp");
        worst_exp = worst_exp.max(e);
    }
    assert_eq!(Real::exp(f64::from_bits(edge.to_bits() + 1)), f64::INFINITY);
    println!(
        "exp f64: worst {worst_exp:.4} ulp (1.1·10⁶ samples); ln_1p f64: worst {worst_ln:.4} ulp (10⁶ samples)"
    );
    assert!(worst_exp <= ELEMENTARY_F64_ULPS, "exp f64: {worst_exp} ulp");
    assert!(worst_ln <= ELEMENTARY_F64_ULPS, "ln_1p f64: {worst_ln} ulp");
}

/// Where an f32 input's code may legitimately go either way: its encoded value, times 255,
/// within this of a half-integer. f32's `powf` and the two roundings put the encoded value
/// within 3 ε (3.6·10⁻⁷) of the formula, i.e. 9·10⁻⁵ codes at the top: 10⁻⁴ covers that.
const SRGB_AMBIGUOUS: f64 = 1e-4;

/// `srgb::encode_u8` over every f32 in [0, 1]: the code the standard's formula gives in f64,
/// except within [`SRGB_AMBIGUOUS`] of a boundary; and never decreasing.
#[test]
fn srgb_codes_over_every_f32_in_unit_interval() {
    let step = stride();
    let (mut checked, mut ambiguous, mut prev) = (0u64, 0u64, 0u8);
    let mut bits = 0;
    while bits <= ONE_BITS {
        let l = f32::from_bits(bits);
        let code = phong::srgb::encode_u8(l);
        let x = f64::from(l);
        let s = if x <= 0.003_130_8 {
            12.92 * x
        } else {
            1.055 * x.powf(1.0 / 2.4) - 0.055
        } * 255.0;
        if (s - s.floor() - 0.5).abs() < SRGB_AMBIGUOUS {
            ambiguous += 1;
        } else {
            assert_eq!(code, (s + 0.5).floor() as u8, "L = {l:e}");
        }
        assert!(code >= prev, "not monotone at L = {l:e}");
        prev = code;
        checked += 1;
        bits += step;
    }
    println!("srgb: {checked} inputs, {ambiguous} within {SRGB_AMBIGUOUS} code of a boundary");
}
