//! The public functions' documented behaviour, asserted directly: what each builder sets,
//! what each encoder and conversion returns, each normaliser's stated error, the select rule
//! of `Real::max`/`min`, the specular factors' values, and that the proptest strategies keep
//! their documented distributions. These are the statements the doc examples make, checked
//! where the quick mutation profile (`.cargo/mutants.toml`) sees them.

use phong_testkit as support;
use phong_testkit::for_each_power;

use phong::{Problem, Real, Rgb, Spectrum, Vec3, phong};
use support::*;

/// `LedOutput`'s builders set what they name: brightness up to and including 1 (above it an
/// error), the gamma, and `encode` / `encode_rgbw` apply `encode_band` to every band (of the
/// RGBW split for the latter). Expected bytes are `round(255·x)` of the stated inputs.
#[test]
fn led_output_builders_and_encoders() {
    use phong::led::{GAMMA_2_8, Gamma, LedOutput, quantise};
    let out = LedOutput::<f32>::new();
    assert_eq!(out.with_brightness(1.0).unwrap().encode_band(1.0), 255);
    assert_eq!(out.with_brightness(0.5).unwrap().encode_band(1.0), 128);
    let over = out.with_brightness(1.0 + f32::EPSILON).unwrap_err();
    assert_eq!(over.problem(), Problem::TooLarge { limit: 1.0 });
    // Table gamma: 0.5 → quantise 128 → the table's entry (not 128).
    let table = out.with_gamma(Gamma::Table28);
    assert_eq!(table.encode_band(0.5), GAMMA_2_8[128]);
    assert_ne!(GAMMA_2_8[128], 128);
    // Every band, in order: 0, 64 (63.75 rounded), 128, 255, clamped 2 → 255, NaN → 0.
    let s = Spectrum::from([0.0, 0.25, 0.5, 1.0, 2.0, f32::NAN]);
    assert_eq!(out.encode(s), [0, 64, 128, 255, 255, 0]);
    assert_eq!(table.encode(s), s.bands().map(|x| table.encode_band(x)));
    // RGBW: the common part 0.25 moves to white: (0.5, 0.25, 0, 0.25).
    let rgb = Rgb::from([0.75, 0.5, 0.25]);
    assert_eq!(
        out.encode_rgbw(rgb),
        [0.5, 0.25, 0.0, 0.25].map(|x: f32| quantise(x))
    );
    assert_eq!(out.encode_rgbw(rgb), [128, 64, 0, 64]);
}

/// `rgb8_to_rgbw8` moves `w = min(R, G, B)` to white and keeps `R = r + w` per band (also at
/// 0 and 255), and the `rgb` pixel conversions keep every channel in place.
#[test]
fn rgb8_to_rgbw8_conserves_each_band() {
    use phong::led::rgb8_to_rgbw8;
    for rgb in [
        [200, 120, 80],
        [0, 255, 7],
        [255, 255, 255],
        [9, 3, 250],
        [0, 0, 0],
    ] {
        let [r, g, b, w] = rgb8_to_rgbw8(rgb);
        assert_eq!(w, rgb.into_iter().min().unwrap(), "{rgb:?}");
        assert_eq!([r + w, g + w, b + w], rgb, "{rgb:?}");
    }
    assert_eq!(rgb8_to_rgbw8([200, 120, 80]), [120, 40, 0, 80]);
    use phong::led::rgb_pixels::{to_rgb8, to_rgbw};
    assert_eq!(to_rgb8([1, 2, 3]), rgb::RGB8 { r: 1, g: 2, b: 3 });
    let px = to_rgbw([1, 2, 3, 4], |w| u32::from(w) * 10);
    assert_eq!((px.r, px.g, px.b, px.a), (1, 2, 3, 40));
}

/// Each normaliser's `error()` is its precision-table figure, and the figure holds both ways
/// on 20 000 seeded vectors of magnitudes 10⁻³…10³ (the direct range): no component of a unit
/// vector is further from the exact one (double-double) than `error()`, and `error()` is at
/// most twice the worst error seen plus 1 ε (the table's own tightness rule). `ExactSqrt`'s
/// length is the correctly rounded `√x`; `FastInvSqrt`'s is within `error()` relative.
#[test]
fn normaliser_error_figures_hold_both_ways() {
    use phong::{ExactSqrt, FastInvSqrt, Normalizer};
    fn check<T: Real, R: Normalizer<T>>(name: &str, exact_length: bool) {
        let mut rng = Rng(0x6e6f_726d_616c);
        let figure = R::error() / eps::<T>();
        let mut worst = 0.0_f64;
        for _ in 0..20_000 {
            let scale = 10f64.powf(rng.range(-3.0, 3.0));
            let x = v::<T>(rng.unit_vec().map(|c| c * scale));
            let Some((u_ref, l_ref)) = dd::normalize(reference::vec_dd(x)) else {
                continue;
            };
            let (u, len) = R::unit_and_length(x, x.dot(x));
            for (got, want) in v64(u).into_iter().zip(u_ref) {
                worst = worst.max(err_eps::<T>(got, want, 1.0));
            }
            if exact_length {
                assert_eq!(len, x.dot(x).sqrt(), "{name}: {x:?}");
            } else {
                let rel = ((dd::Dd::from(len.to_f64()) - l_ref) / l_ref)
                    .to_f64()
                    .abs();
                assert!(rel <= R::error(), "{name}: length of {x:?} off by {rel:e}");
            }
        }
        assert!(
            worst <= figure && figure <= 2.0 * worst + 1.0,
            "{name}: worst {worst} ε against error() = {figure} ε"
        );
    }
    check::<f32, ExactSqrt>("ExactSqrt f32", true);
    check::<f64, ExactSqrt>("ExactSqrt f64", true);
    check::<f32, FastInvSqrt>("FastInvSqrt f32", false);
    check::<f64, FastInvSqrt>("FastInvSqrt f64", false);
}

/// `Real::max`/`min` are SSE's selects: `other` for NaN and for equal values (±0 tell them
/// apart); `Spectrum::max_band` is the largest band; widening a spectrum keeps every band.
#[test]
fn selects_max_band_and_widening() {
    let bits = |x: f32| x.to_bits();
    assert_eq!(bits(Real::max(-0.0_f32, 0.0)), bits(0.0));
    assert_eq!(bits(Real::max(0.0_f32, -0.0)), bits(-0.0));
    assert_eq!(bits(Real::min(0.0_f32, -0.0)), bits(-0.0));
    assert_eq!(bits(Real::min(-0.0_f32, 0.0)), bits(0.0));
    assert_eq!(Real::max(f32::NAN, 2.0), 2.0);
    assert_eq!(Real::min(f32::NAN, 2.0), 2.0);
    let s = Spectrum::from([0.25_f32, 0.75, 0.5]);
    assert_eq!(s.max_band(), 0.75);
    assert_eq!(
        Spectrum::<f64, 3>::from(s),
        Spectrum::from([0.25, 0.75, 0.5])
    );
}

/// `blinn_phong` is `clamp(n·h, 0, 1)^ν` with `h = normalize(r + v)`: 1 where the half vector
/// is the normal; `cos(45°)^5` where light and eye both lie at 45° (`h = r`); 0 for a light
/// behind. `phong` likewise around the mirror direction. Tolerance: the cosine is within 3ε (two normalisations and a dot product), which
/// ν·cos^(ν−1) ≤ 1.25 carries into the power, plus its half ulp: 1e-6 covers both.
#[test]
fn specular_factors_are_the_power_of_their_cosine() {
    use phong::blinn_phong;
    let n = Vec3::new(0.0_f32, 0.0, 1.0);
    let r = Vec3::new(1.0, 0.0, 1.0).normalize();
    let mirror = Vec3::new(-1.0, 0.0, 1.0).normalize();
    assert!((blinn_phong(n, r, mirror, 40.0) - 1.0).abs() < 1e-6);
    let want = 0.5_f64.sqrt().powi(5);
    assert!((f64::from(blinn_phong(n, r, r, 5.0)) - want).abs() < 1e-6);
    assert_eq!(blinn_phong(n, -r, mirror, 40.0), 0.0);
    // Phong's lobe the same way: 1 at the mirror direction, cos(45°)^5 at 45° off it (the
    // eye on the normal), through the stable 1 − cos form.
    assert!((phong(n, r, mirror, 40.0) - 1.0).abs() < 1e-6);
    assert!((f64::from(phong(n, r, n, 5.0)) - want).abs() < 1e-6);
    assert_eq!(phong(n, -r, mirror, 40.0), 0.0);
}

/// Each strategy draws at least the words its value consumes (`Source::word` gives 0 once
/// they run out, which would pin the last fields): on 2 000 draws each, the fields read last
/// keep their documented distribution — a spectrum's last band is non-zero (90 % minus the
/// rare exact 0), a clamped light's `c2` is zeroed in about 25 %, `lights(8)` draws every count
/// 0..=8 and its eighth light has light, a material's last specular band is non-zero.
/// Bounds: the shares are binomial over ≥ 100 draws; ±10 points is over 2 standard deviations.
#[test]
fn strategies_draw_every_word_they_read() {
    use phong::{Falloff, strategy};
    let mut r = runner();
    let share = |hits: usize, of: usize| hits as f64 / of.max(1) as f64;
    const DRAWS: usize = 2_000;
    let spectra = strategy::spectrum::<f64, 3>(2.0);
    let lit = (0..DRAWS)
        .filter(|_| draw(&spectra, &mut r)[2] > 0.0)
        .count();
    assert!((0.8..=1.0).contains(&share(lit, DRAWS)), "{lit}");
    let lights = strategy::light::<f64, 3>();
    let (mut clamped, mut zero_c2) = (0, 0);
    for _ in 0..DRAWS {
        if let phong::Source::Point { attenuation, .. } = *draw(&lights, &mut r).source() {
            if attenuation.falloff() == Falloff::Clamped && !attenuation.is_none() {
                clamped += 1;
                zero_c2 += usize::from(attenuation.quadratic() == 0.0);
            }
        }
    }
    assert!(clamped >= 100, "{clamped}");
    assert!(
        (0.15..=0.35).contains(&share(zero_c2, clamped)),
        "{zero_c2}/{clamped}"
    );
    let many = strategy::lights::<f64, 3>(8);
    let mut counts = [0usize; 9];
    let (mut eighth, mut eighth_lit) = (0, 0);
    for _ in 0..DRAWS {
        let ls = draw(&many, &mut r);
        counts[ls.len()] += 1;
        if let Some(l) = ls.get(7) {
            eighth += 1;
            eighth_lit += usize::from(l.intensity().max_band() > 0.0);
        }
    }
    assert!(counts.iter().all(|&c| c > 0), "{counts:?}");
    assert!(share(eighth_lit, eighth) >= 0.8, "{eighth_lit}/{eighth}");
    let materials = strategy::material::<f64, 3>();
    let shiny = (0..DRAWS)
        .filter(|_| draw(&materials, &mut r).specular()[2] > 0.0)
        .count();
    assert!(share(shiny, DRAWS) >= 0.8, "{shiny}");
}

/// A normaliser the crate has not measured claims an error of 1 (the documented default), so
/// tolerances built from it are loose rather than wrong.
#[test]
fn an_unmeasured_normaliser_claims_an_error_of_one() {
    use phong::Normalizer;
    struct Mine;
    impl<T: Real> Normalizer<T> for Mine {
        fn unit_and_length(v: Vec3<T>, x: T) -> (Vec3<T>, T) {
            let s = x.sqrt();
            (v * (T::ONE / s), s)
        }
    }
    assert_eq!(<Mine as Normalizer<f32>>::error(), 1.0);
    assert_eq!(<Mine as Normalizer<f64>>::error(), 1.0);
}

/// `Vec3::is_finite`, and `length` on and off the direct path: `1e30` and `(3, 4, 0)·10⁻³⁰`
/// (whose squares overflow and underflow f32) come out exact, `±∞` gives `+∞`, NaN gives NaN;
/// `direction_to` as documented (a unit direction and the distance, `None` at the point or for
/// non-finite points), also where the difference overflows or is subnormal.
#[test]
fn vector_lengths_off_the_direct_path() {
    assert!(Vec3::new(1.0_f32, -2.0, 3.0).is_finite());
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        for axis in 0..3 {
            let mut c = [0.0_f32; 3];
            c[axis] = bad;
            assert!(!Vec3::from(c).is_finite(), "{c:?}");
        }
    }
    assert_eq!(Vec3::new(1e30_f32, 0.0, 0.0).length(), 1e30);
    assert_eq!(Vec3::new(3e-30_f32, 4e-30, 0.0).length(), 5e-30);
    assert_eq!(Vec3::new(0.0_f32, 0.0, 0.0).length(), 0.0);
    assert_eq!(
        Vec3::new(f32::NEG_INFINITY, 1.0, 0.0).length(),
        f32::INFINITY
    );
    assert!(Vec3::new(f32::INFINITY, f32::NAN, 0.0).length().is_nan());
    let (dir, d) = Vec3::new(1.0_f32, 1.0, 1.0)
        .direction_to(Vec3::new(1.0, 1.0, 3.0))
        .unwrap();
    assert_eq!((dir, d), (Vec3::Z, 2.0));
    assert!(Vec3::<f32>::ONE.direction_to(Vec3::ONE).is_none());
    // Off the direct path: a difference that overflows is formed at half scale (the distance
    // 2·MAX is +∞, the direction exact); one of the smallest subnormal is kept whole.
    let far = Vec3::new(f32::MAX, 0.0, 0.0);
    assert_eq!(far.direction_to(-far), Some((-Vec3::X, f32::INFINITY)));
    let tiny = f32::from_bits(1);
    assert_eq!(
        Vec3::ZERO.direction_to(Vec3::new(0.0, tiny, 0.0)),
        Some((Vec3::Y, tiny))
    );
    assert!(
        far.direction_to(Vec3::new(f32::INFINITY, 0.0, 0.0))
            .is_none()
    );
    assert!(Vec3::new(0.0, f32::NAN, 0.0).direction_to(far).is_none());
    // Squares in f32's subnormal range lose digits, so such vectors take the scaled path and
    // stay within the documented 1.5 ε per component of the exact (f64) unit vector.
    for v in [
        [3e-20_f32, 4e-20, 0.0],
        [1e-20, -2e-20, 2e-20],
        [7e-21, 0.0, 0.0],
    ] {
        let (u, len) = Vec3::from(v).normalize_and_length().unwrap();
        let exact = unit64(v.map(f64::from));
        for (got, want) in v64(u).into_iter().zip(exact) {
            assert!((got - want).abs() <= 1.5 * eps::<f32>(), "{v:?}: {u:?}");
        }
        let l = len64(v.map(f64::from));
        assert!(
            (f64::from(len) - l).abs() <= 2.0 * eps::<f32>() * l,
            "{v:?}: {len:e}"
        );
    }
}

/// `Vec3`'s operators and conversions act on each component: `+`, `−`, unary `−`, `·s`, the
/// dot product, `[T; 3]` both ways and the exact f32 → f64 widening (distinct components, so
/// a swapped or dropped one shows).
#[test]
fn vector_arithmetic_is_componentwise() {
    let (a, b) = (Vec3::new(1.0_f32, 2.0, 4.0), Vec3::new(0.5_f32, -3.0, 8.0));
    assert_eq!(a + b, Vec3::new(1.5, -1.0, 12.0));
    assert_eq!(a - b, Vec3::new(0.5, 5.0, -4.0));
    assert_eq!(-a, Vec3::new(-1.0, -2.0, -4.0));
    assert_eq!(a * 0.5, Vec3::new(0.5, 1.0, 2.0));
    assert_eq!(a.dot(b), 0.5 - 6.0 + 32.0);
    assert_eq!(<[f32; 3]>::from(a), [1.0, 2.0, 4.0]);
    assert_eq!(Vec3::from([1.0_f32, 2.0, 4.0]), a);
    assert_eq!(Vec3::<f64>::from(b), Vec3::new(0.5, -3.0, 8.0));
}

/// `Real::exp` for f64 is finite up to and including `709.782712893384` (`ln(MAX)` rounded,
/// whose exponential `1.797693134862273·10³⁰⁸` is still below `MAX`) and `+∞` above it — the
/// documented overflow edge, checked on both sides and at the edge itself against libm — and
/// normal down to `−1022·ln 2`, 0 below.
#[test]
fn exp_f64_at_both_ends_of_its_range() {
    let edge = 709.782_712_893_384_f64;
    let at = Real::exp(edge);
    assert!(at.is_finite(), "{at:e}");
    let ulp = f64::from_bits(at.to_bits() + 1) - at;
    assert!(
        (at - libm::exp(edge)).abs() <= ulp,
        "{at:e} vs {:e}",
        libm::exp(edge)
    );
    for above in [
        f64::from_bits(edge.to_bits() + 1),
        710.0,
        1e300,
        f64::INFINITY,
    ] {
        assert_eq!(Real::exp(above), f64::INFINITY, "exp({above:e})");
    }
    // The other end: down to −1022·ln 2 the result is normal (there `2^k` is `2⁻¹⁰²²`, whose
    // half would be subnormal), below it 0.
    for x in [-708.396_418_532_264_f64, -708.3, -708.2, -708.05] {
        let got = Real::exp(x);
        let ulp = f64::from_bits(got.to_bits() + 1) - got;
        assert!(got >= f64::MIN_POSITIVE, "exp({x}) = {got:e}");
        assert!((got - libm::exp(x)).abs() <= ulp, "exp({x}) = {got:e}");
    }
    assert_eq!(Real::exp(-708.4_f64), 0.0);
}

/// `Real::one_minus_pow` at its documented edges: `(1 − h)^ν` is 0 at `h = 1` for every
/// `ν > 0` (also small ν, where the logarithm's `k = −1023` stand-in would still give a
/// normal power of two), 1 for `ν = 0` (also at `h = 1`), and 0 — not the smallest normal —
/// where the result would be subnormal; a tiny normal result is kept.
#[test]
fn one_minus_pow_edges() {
    for nu in [0.1_f32, 1e-3, 1.0, 40.0] {
        assert_eq!(Real::one_minus_pow(1.0_f32, nu), 0.0, "f32 0^{nu}");
        assert_eq!(
            Real::one_minus_pow(1.0_f64, f64::from(nu)),
            0.0,
            "f64 0^{nu}"
        );
    }
    assert_eq!(Real::one_minus_pow(1.0_f32, 0.0), 1.0);
    assert_eq!(Real::one_minus_pow(1.0_f64, 0.0), 1.0);
    // ½^200 ≈ 6·10⁻⁶¹ is below f32's range; ½^1100 below f64's normal range.
    assert_eq!(Real::one_minus_pow(0.5_f32, 200.0), 0.0);
    assert_eq!(Real::one_minus_pow(0.5_f64, 1100.0), 0.0);
    // ½^120 = 2⁻¹²⁰ is a normal f32, exactly representable.
    assert_eq!(Real::one_minus_pow(0.5_f32, 120.0), 2f32.powi(-120));
    let tiny = Real::one_minus_pow(0.5_f64, 200.0);
    assert!((tiny / 2f64.powi(-200) - 1.0).abs() < 1e-14, "{tiny:e}");
}

/// Beyond the strategies table's last column (ν = 1000) a strategy's `error` is that column's
/// figure times its documented growth: flat for `Exact` (the same figure at ν = 10⁴), ν-fold
/// for `IntegerPower` (`n` roundings; ν integral, so no exponent rounding is added).
#[test]
fn strategy_errors_beyond_the_last_column() {
    use phong::{Exact, IntegerPower, Power};
    let exact = <Exact as Power<f32>>::error(1000.0);
    assert!(exact > 0.0);
    assert_eq!(<Exact as Power<f32>>::error(1e4), exact);
    let integer = <IntegerPower as Power<f64>>::error(1000.0);
    assert!(integer > 0.0);
    assert_eq!(<IntegerPower as Power<f64>>::error(1e4), integer * 10.0);
}

/// Each strategy's `Power::error` at the strategies table's exponents is the precision page's
/// figure — the largest of its row up to that column (at ν = 1 its own) — read here from the
/// page itself: `Table` adds twice `Exact`'s figure (capped at 1) and takes the `Table<1024>`
/// row scaled by `(1023/(SIZE − 1))²` where the page has no row of its own, `Naive<P>` is
/// `P`'s, `Schlick` is the same in f64 as in f32, and `IntegerPower` off the integers adds the
/// exponent's rounding `|ν − n|/(e·min(ν, n))`. The exhaustive sweeps take their bounds from
/// `error`, so one that said 0 or 1 would make them wrong or vacuous.
#[test]
fn power_errors_are_the_pages_figures() {
    use phong::{Exact, FastPow, IntegerPower, Naive, Power, Powf, Schlick, Table};
    /// Relative: the crate reads the page's decimals at compile time with at most `k + |e|`
    /// roundings (≤ 31 for these cells, e.g. `1.0e-29`), 31·ε/2 ≈ 3.4·10⁻¹⁵ relative.
    const PARSE: f64 = 1e-14;
    fn page(key: &str, k: usize) -> f64 {
        let row = documented(key);
        if k == 0 {
            row[0]
        } else {
            row[1..=k].iter().copied().fold(0.0, f64::max)
        }
    }
    fn close(what: &str, got: f64, want: f64) {
        assert!(
            (got - want).abs() <= PARSE * want,
            "{what}: {got:e} vs the page's {want:e}"
        );
    }
    let table = |key: &str, scale: f64, exact: &str, k: usize| {
        (page(key, k) * scale * scale + 2.0 * page(exact, k)).min(1.0)
    };
    for (k, &nu) in STRATEGY_NUS.iter().enumerate() {
        let n32 = nu as f32;
        macro_rules! check {
            ($p:ty, $t:ty, $nu:expr, $want:expr) => {
                close(
                    concat!(stringify!($p), " ", stringify!($t)),
                    <$p as Power<$t>>::error($nu),
                    $want,
                )
            };
        }
        for (key, got32, got64) in [
            (
                "Exact",
                <Exact as Power<f32>>::error(n32),
                <Exact as Power<f64>>::error(nu),
            ),
            (
                "Powf",
                <Powf as Power<f32>>::error(n32),
                <Powf as Power<f64>>::error(nu),
            ),
            (
                "IntegerPower",
                <IntegerPower as Power<f32>>::error(n32),
                <IntegerPower as Power<f64>>::error(nu),
            ),
            (
                "FastPow",
                <FastPow as Power<f32>>::error(n32),
                <FastPow as Power<f64>>::error(nu),
            ),
        ] {
            close(key, got32, page(&format!("`{key}` f32"), k));
            close(key, got64, page(&format!("`{key}` f64"), k));
        }
        check!(Naive<Exact>, f32, n32, page("`Exact` f32", k));
        check!(Naive<Exact>, f64, nu, page("`Exact` f64", k));
        check!(Schlick, f32, n32, page("`Schlick` f32", k));
        check!(Schlick, f64, nu, page("`Schlick` f32", k));
        check!(
            Table<256>,
            f32,
            n32,
            table("`Table<256>` f32", 1.0, "`Exact` f32", k)
        );
        check!(
            Table<1024>,
            f32,
            n32,
            table("`Table<1024>` f32", 1.0, "`Exact` f32", k)
        );
        check!(
            Table<1024>,
            f64,
            nu,
            table("`Table<1024>` f64", 1.0, "`Exact` f64", k)
        );
        let scale = 1023.0 / 255.0;
        check!(
            Table<256>,
            f64,
            nu,
            table("`Table<1024>` f64", scale, "`Exact` f64", k)
        );
    }
    let rounding = 0.5 / (core::f64::consts::E * 40.5);
    let want = page("`IntegerPower` f64", 4) + rounding;
    close(
        "IntegerPower ν = 40.5",
        <IntegerPower as Power<f64>>::error(40.5),
        want,
    );
    // Table below ν = 1, where t^ν is not Lipschitz at 0: plus the last interval's
    // `(1/(SIZE − 1))^ν`; at ν = 0 (t⁰ = 1 exactly) nothing is added.
    let steep = (1.0_f64 / 255.0).sqrt();
    let want = (page("`Table<256>` f32", 1) + steep + 2.0 * page("`Exact` f32", 1)).min(1.0);
    close(
        "Table<256> ν = ½",
        <Table<256> as Power<f32>>::error(0.5),
        want,
    );
    let want = (page("`Table<256>` f32", 0) + 2.0 * page("`Exact` f32", 0)).min(1.0);
    close(
        "Table<256> ν = 0",
        <Table<256> as Power<f32>>::error(0.0),
        want,
    );
    // Schlick below ν = 1 goes to 0 like t/ν where t^ν stays large: unbounded below 1.
    assert_eq!(<Schlick as Power<f32>>::error(0.5), 1.0);
    assert_eq!(<Schlick as Power<f64>>::error(0.5), 1.0);
    let want = page("`Schlick` f32", 0);
    close("Schlick ν = 0", <Schlick as Power<f64>>::error(0.0), want);
    // ν < ½ rounds to n = 0: t⁰ = 1 against t^ν, anything in [0, 1].
    let want = page("`IntegerPower` f64", 1) + 1.0;
    let got = <IntegerPower as Power<f64>>::error(0.25);
    close("IntegerPower ν = 0.25", got, want);
}

/// A strategy that does not measure itself claims an error of 1 (every power is in
/// `[0, 1]`, so that always holds): `Power::error`'s default.
#[test]
fn an_unmeasured_power_claims_an_error_of_one() {
    use phong::{Base, Power};
    struct Square;
    impl Power<f32> for Square {
        type Prepared = ();
        fn prepare(_: f32) {}
        fn pow((): &(), base: Base<f32>) -> f32 {
            base.cos * base.cos
        }
    }
    assert_eq!(
        Square::pow(&Square::prepare(2.0), Base::from_cos(0.5)),
        0.25
    );
    assert_eq!(<Square as Power<f32>>::error(2.0), 1.0);
}

/// `Base`'s two constructors keep `cos + one_minus_cos = 1` (exactly, for these values) and
/// clamp to `[0, 1]`.
#[test]
fn power_bases_from_either_side() {
    use phong::Base;
    let b = Base::from_one_minus_cos(0.25_f32);
    assert_eq!((b.cos, b.one_minus_cos), (0.75, 0.25));
    let b = Base::from_one_minus_cos(1.5_f64);
    assert_eq!((b.cos, b.one_minus_cos), (0.0, 1.0));
    let b = Base::from_cos(0.75_f64);
    assert_eq!((b.cos, b.one_minus_cos), (0.75, 0.25));
    let b = Base::from_cos(-0.5_f32);
    assert_eq!((b.cos, b.one_minus_cos), (0.0, 1.0));
}

/// A `Table` covers `u = ν·h` up to `min(ν, 20)`: at the last entry it returns that entry
/// (`(1 − h_max)^ν`, here `½⁴⁰` for ν = 40, `h_max = ½`), and past it exactly 0 — also within
/// the first index step past the end, where an interpolation towards a missing entry would
/// still give a fraction of the last value.
#[test]
fn a_table_is_zero_past_its_range() {
    use phong::{Base, Power, Table};
    let t = <Table<256> as Power<f32>>::prepare(40.0);
    let last = Table::<256>::pow(&t, Base::from_one_minus_cos(0.5));
    let want = 0.5_f32.powi(40);
    assert!(
        (last - want).abs() <= want * f32::EPSILON,
        "{last:e} vs {want:e}"
    );
    for h in [0.501_f32, 0.502, 0.6, 1.0] {
        assert_eq!(
            Table::<256>::pow(&t, Base::from_one_minus_cos(h)),
            0.0,
            "h = {h}"
        );
    }
}

/// Every strategy of the one list, in f32 and f64, stays within its `Power::error` at each of
/// the strategies table's exponents on a quick sample (2¹¹ bases against the double-double
/// power; `tests/reference.rs` measures the table's figures on 2¹⁷ and enforces them both
/// ways). The f32 sweeps in `tests/exhaustive.rs` cannot see an f64-only loss.
#[test]
fn every_strategy_holds_its_error_on_a_sample() {
    use phong::Power;
    macro_rules! holds {
        ($p:ty, $name:expr) => {
            for nu in STRATEGY_NUS {
                let (e32, e64) = (
                    strategy_error::<f32, $p>(nu, 10),
                    strategy_error::<f64, $p>(nu, 10),
                );
                let (b32, b64) = (
                    <$p as Power<f32>>::error(nu as f32),
                    <$p as Power<f64>>::error(nu),
                );
                assert!(e32 <= b32, "{} f32 ν = {nu}: {e32:e} > {b32:e}", $name);
                assert!(e64 <= b64, "{} f64 ν = {nu}: {e64:e} > {b64:e}", $name);
            }
        };
    }
    for_each_power!(holds);
}

/// `FastPow` in f32 returns results down to the smallest normal number and 0 only below it: at
/// ν = 1 a base of `1.5·2⁻¹²⁶`, in the lowest binade, comes back as itself, to the strategy's
/// relative accuracy (its polynomials, `10⁻⁹`, and the product `ν·log₂ t`).
#[test]
fn fast_pow_keeps_the_smallest_normal_results() {
    use phong::{Base, FastPow, Power};
    /// Relative: the degree-7 `2^f` and the atanh series are within `2·10⁻⁹`; f32's own
    /// rounding of `ν·log₂e·ln t ≈ −125` moves `2^y` by up to `125·ε·ln 2 ≈ 10⁻⁵`.
    const RELATIVE: f64 = 2e-5;
    let t32 = 1.5 * 2f32.powi(-126);
    let p32 = FastPow::pow(&<FastPow as Power<f32>>::prepare(1.0), Base::from_cos(t32));
    assert!((f64::from(p32 / t32) - 1.0).abs() < RELATIVE, "{p32:e}");
    // f64's FastPow is Exact's `(1 − h)^ν`, formed from h = 1 − t, which rounds to 1 for a t
    // this small: 0, off by less than twice the smallest normal, absolutely.
    let t64 = 1.5 * 2f64.powi(-1022);
    let base = Base::from_cos(t64);
    let p64 = FastPow::pow(&<FastPow as Power<f64>>::prepare(1.0), base);
    assert_eq!(p64, phong::Exact::pow(&1.0, base));
    assert!(p64 < 2.0 * f64::MIN_POSITIVE, "{p64:e}");
    // 0^ν = 0 for ν > 0: the logarithm of t = 0 is garbage, selected away, also for small ν
    // (where it would not be far enough below the normal range to vanish by itself).
    for nu in [0.5_f32, 1.0, 40.0] {
        let p = FastPow::pow(&<FastPow as Power<f32>>::prepare(nu), Base::from_cos(0.0));
        assert_eq!(p, 0.0, "0^{nu}");
        let nu = f64::from(nu);
        let p = FastPow::pow(&<FastPow as Power<f64>>::prepare(nu), Base::from_cos(0.0));
        assert_eq!(p, 0.0, "0^{nu} f64");
    }
    let below = 2f32.powi(-127);
    let p = FastPow::pow(
        &<FastPow as Power<f32>>::prepare(1.0),
        Base::from_cos(below),
    );
    assert_eq!(p, 0.0);
}

/// The accuracy figures that README.md and the crate docs quote are the precision page's own:
/// the evaluator's row (`Scene::shade`, random scenes) and the highlight curve at ν = 10⁵, so a
/// change of the page that the prose does not follow fails here.
#[test]
fn quoted_accuracy_figures_are_the_pages() {
    let evaluator = support::documented("`Scene::shade`, random scenes");
    let within = format!(
        "within {} ε (f32) and {} ε (f64)",
        evaluator[0], evaluator[1]
    );
    let readme = include_str!("../README.md");
    let crate_docs = include_str!("../src/lib.rs");
    assert!(
        readme.contains(&within),
        "README.md does not say {within:?}"
    );
    assert!(
        crate_docs.contains(&within),
        "src/lib.rs does not say {within:?}"
    );
    let highlight = support::documented("ν = 100000");
    let quoted = format!(
        "(within {} ε at ν = 10⁵ in f32), where the textbook form grows like `ν·ε` (within\n  {} ε)",
        highlight[0], highlight[1]
    );
    assert!(
        readme.contains(&quoted),
        "README.md does not say {quoted:?}"
    );
}
