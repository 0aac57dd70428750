//! The precision table of `src/precision.md`, measured against a double-double evaluation of
//! the crate docs' model on the exact binary inputs, and enforced: every documented bound must hold,
//! and must be tight (at most twice the measured maximum plus one ε), so the table cannot
//! drift from the code in either direction.
//!
//! `cargo test` measures a tenth of the samples and enforces that every figure holds;
//! `PHONG_FULL=1 cargo test --test reference` measures them all and also enforces that none is
//! loose (CI runs both). To refresh the table after a change: `PHONG_FULL=1
//! PHONG_TABLE_REPORT=1 cargo test --test reference -- --nocapture` prints every measured figure
//! without enforcing any.

use phong_testkit as support;

use phong::{
    Attenuation, Exact, FastInvSqrt, Light, Material, Naive, Power, Powf, Real, Reciprocal, Rgb,
    Scene, Spectrum, Vec3, ambient, blinn_phong, lambert, mirror, phong,
};
use support::dd::{self, Dd};
use support::{
    Case, LightSpec, Rng, STRATEGY_NUS, SourceSpec, documented, eps, err_eps, full, reference,
    samples, strategy_error, v, v64,
};

/// Random samples per measured row (the table says 10⁶; a tenth without `PHONG_FULL`).
const SAMPLES: usize = 1_000_000;

// ---------------------------------------------------------------------------------------
// The reference checked on closed forms.
// ---------------------------------------------------------------------------------------

/// Double-double arithmetic rounds at ~2⁻¹⁰⁵ ≈ 2.5·10⁻³²; `exp`'s four squarings double the
/// relative error each time (×16 ≈ 4·10⁻³¹), `ln` inherits it, and `x^ν` multiplies `ln`'s
/// error by ν (40 at most here): ≤ 2·10⁻²⁹. 1e-28 covers that and is still 10¹² times finer
/// than f64's ε.
const DD_TOL: f64 = 1e-28;

fn dd_close(what: &str, got: Dd, want: Dd) {
    let err = ((got - want).to_f64() / want.to_f64()).abs();
    assert!(
        err <= DD_TOL,
        "{what}: {got:?} vs {want:?}, relative error {err:e}"
    );
}

#[test]
fn double_double_closed_forms() {
    dd_close("e", Dd::ONE.exp(), dd::E);
    dd_close("ln 2", Dd::from(2.0).ln(), dd::LN2);
    dd_close("√2", Dd::from(2.0).sqrt(), dd::SQRT2);
    dd_close("1/3·3", Dd::ONE / Dd::from(3.0) * Dd::from(3.0), Dd::ONE);
    dd_close(
        "e^-10 ·e^10",
        Dd::from(-10.0).exp() * Dd::from(10.0).exp(),
        Dd::ONE,
    );
    dd_close(
        "0.5^10",
        Dd::from(0.5).powf(Dd::from(10.0)),
        Dd::from(2f64.powi(-10)),
    );
    let x = Dd::from(0.9);
    let mut p = Dd::ONE;
    for _ in 0..40 {
        p = p * x;
    }
    dd_close("0.9^40", x.powf(Dd::from(40.0)), p);
    dd_close("ln(e^-7.25)", Dd::from(-7.25).exp().ln(), Dd::from(-7.25));
    let (u, l) = dd::normalize(dd::vdd([3e-310, 0.0, 4e-310])).unwrap();
    // 3e-310 and 4e-310 are not exact multiples of 1e-310 in binary; compare with √(x² + z²)
    // of the stored values, formed at a safe scale.
    let (x, zz) = (Dd::from(3e-310).scale2(1100), Dd::from(4e-310).scale2(1100));
    dd_close("subnormal length", l.scale2(1100), (x * x + zz * zz).sqrt());
    dd_close("subnormal direction", u[2], zz / (x * x + zz * zz).sqrt());
}

#[test]
fn reference_model_closed_forms() {
    let z = [0.0, 0.0, 1.0];
    // Exactly representable geometry: (3, 0, 4) is at cos φ = 4/5 from the normal, (1, 0, 1) at
    // exactly 45° (the reference normalises in double-double).
    let at_4_5 = [3.0, 0.0, 4.0];
    let lambert_only = |light: LightSpec, eye: [f64; 3]| Case {
        ambient: [0.0; 3],
        lights: vec![light],
        material: support::MaterialSpec {
            ambient: [0.0; 3],
            diffuse: [1.0; 3],
            specular: [0.0; 3],
            shininess: 1.0,
            blinn: false,
            emission: [0.0; 3],
        },
        point: [0.0; 3],
        normal: z,
        eye,
        infinite: false,
    };
    let (out, _) = reference::shade::<f64>(&lambert_only(
        LightSpec {
            source: SourceSpec::Directional { towards: at_4_5 },
            intensity: [1.0; 3],
            colors: None,
            cone: None,
        },
        z,
    ));
    dd_close(
        "Lambert at cos φ = 4/5",
        out[0],
        Dd::from(4.0) / Dd::from(5.0),
    );
    // Point light at distance 2 straight above, c = (1, 1, 1): f = 1/7.
    let lamp = LightSpec {
        source: SourceSpec::Point {
            position: [0.0, 0.0, 2.0],
            c: [1.0; 3],
            opengl: false,
            range: None,
        },
        intensity: [1.0; 3],
        colors: None,
        cone: None,
    };
    let (out, bound) = reference::shade::<f64>(&lambert_only(lamp.clone(), z));
    dd_close("attenuation 1/7", out[1], Dd::ONE / Dd::from(7.0));
    dd_close("bound = 1/7 head-on", bound[1], Dd::ONE / Dd::from(7.0));
    // Decision 15: an emission of 1/4 is added unchanged, to the output and to B; on a back
    // face it is all there is.
    let mut glowing = lambert_only(lamp, z);
    glowing.material.emission = [0.25; 3];
    let (out, bound) = reference::shade::<f64>(&glowing);
    let quarter = Dd::ONE / Dd::from(4.0);
    dd_close("emission + 1/7", out[2], quarter + Dd::ONE / Dd::from(7.0));
    dd_close(
        "bound with emission",
        bound[2],
        quarter + Dd::ONE / Dd::from(7.0),
    );
    glowing.normal = [0.0, 0.0, -1.0];
    let (out, _) = reference::shade::<f64>(&glowing);
    dd_close("emission on a back face", out[0], quarter);
    // Phong 45° off the mirror direction with ν = 5: cos⁵ 45° = 2^-2.5.
    let r = [1.0, 0.0, 1.0];
    let s = reference::phong(dd::vdd(z), dd::vdd(r), dd::vdd(z), Dd::from(5.0));
    dd_close(
        "Phong 45°, ν = 5: 2^-2.5 = √2/8",
        s,
        dd::SQRT2 / Dd::from(8.0),
    );
    dd_close(
        "Phong at v = s",
        reference::phong(
            dd::vdd(z),
            dd::vdd(r),
            dd::vdd([-1.0, 0.0, 1.0]),
            Dd::from(40.0),
        ),
        Dd::ONE,
    );
    // Blinn–Phong with v = r: h = r, n·h = cos 45°.
    let b = reference::blinn_phong(dd::vdd(z), dd::vdd(r), dd::vdd(r), Dd::from(2.0));
    dd_close("Blinn–Phong cos² 45°", b, Dd::from(0.5));
}

// ---------------------------------------------------------------------------------------
// Measurements.
// ---------------------------------------------------------------------------------------

/// The largest error seen, in units of ε, and the case where it occurred.
#[derive(Debug, Default, Clone)]
struct Worst {
    eps: f64,
    at: String,
}

impl Worst {
    fn see(&mut self, err_eps: f64, at: impl FnOnce() -> String) {
        assert!(!err_eps.is_nan(), "NaN error at {}", at());
        if err_eps > self.eps {
            self.eps = err_eps;
            self.at = at();
        }
    }
}

fn unit_t<T: Real>(rng: &mut Rng) -> Vec3<T> {
    v::<T>(rng.unit_vec()).normalize()
}

fn measure_length<T: Real>(rng: &mut Rng) -> (Worst, Worst, Worst, Worst) {
    let (mut len, mut unit, mut fast, mut recip): (Worst, Worst, Worst, Worst) = Default::default();
    let lo = (T::MIN_POSITIVE * T::EPSILON).to_f64().log10();
    let hi = T::MAX.to_f64().log10() - 0.5;
    for _ in 0..samples(SAMPLES) {
        let scale = 10f64.powf(rng.range(lo, hi));
        let d = rng.unit_vec();
        let x = v::<T>([d[0] * scale, d[1] * scale, d[2] * scale]);
        let Some((u_ref, l_ref)) = dd::normalize(reference::vec_dd(x)) else {
            continue;
        };
        let l = x.length().to_f64();
        // Relative error, with subnormal results measured against MIN_POSITIVE: a subnormal
        // has fewer significant bits, so only its absolute error is meaningful.
        let scale = l_ref.to_f64().max(T::MIN_POSITIVE.to_f64());
        len.see(err_eps::<T>(l, l_ref, scale), || format!("{x:?}"));
        let u = v64(x.normalize());
        let f = x
            .normalize_and_length_with::<FastInvSqrt>()
            .map_or([f64::NAN; 3], |(f, _)| v64(f));
        let r = x
            .normalize_and_length_with::<Reciprocal>()
            .map_or([f64::NAN; 3], |(r, _)| v64(r));
        for i in 0..3 {
            unit.see(err_eps::<T>(u[i], u_ref[i], 1.0), || format!("{x:?}"));
            fast.see(err_eps::<T>(f[i], u_ref[i], 1.0), || format!("{x:?}"));
            recip.see(err_eps::<T>(r[i], u_ref[i], 1.0), || format!("{x:?}"));
        }
    }
    (len, unit, fast, recip)
}

fn measure_terms<T: Real>(rng: &mut Rng) -> [Worst; 4] {
    let (mut refl, mut lam, mut ph, mut bp) = Default::default();
    let (refl_w, lam_w, ph_w, bp_w): (&mut Worst, &mut Worst, &mut Worst, &mut Worst) =
        (&mut refl, &mut lam, &mut ph, &mut bp);
    for _ in 0..samples(SAMPLES) {
        let (n, r) = (unit_t::<T>(rng), unit_t::<T>(rng));
        let (nd, rd) = (reference::vec_dd(n), reference::vec_dd(r));
        let well_posed_light = support::dot64(v64(n), v64(r)).abs() >= support::GRAZING;
        let c = dd::dot(nd, rd);
        let s_ref = dd::vsub(dd::vscale(nd, c + c), rd);
        let s = v64(mirror(n, r));
        for i in 0..3 {
            refl_w.see(err_eps::<T>(s[i], s_ref[i], 1.0), || format!("{n:?} {r:?}"));
        }
        let l_ref = dd::dot(dd::normalize(nd).unwrap().0, dd::normalize(rd).unwrap().0).clamp01();
        lam_w.see(err_eps::<T>(lambert(n, r).to_f64(), l_ref, 1.0), || {
            format!("{n:?} {r:?}")
        });
        let nu = rng.range(1.0, 200.0); // as in Rng::material: x^ν is ill-conditioned at 0 for ν < 1
        let e = highlight_eye::<T>(rng, n, r, nu);
        let ed = reference::vec_dd(e);
        let nu_t = T::from_f64(nu);
        let nu_d = Dd::from(nu_t.to_f64());
        if !well_posed_light {
            continue;
        }
        ph_w.see(
            err_eps::<T>(
                phong(n, r, e, nu_t).to_f64(),
                reference::phong(nd, rd, ed, nu_d),
                1.0,
            ),
            || format!("{n:?} {r:?} {e:?} ν={nu}"),
        );
        if support::len64(v64(r + e)) >= support::HALF_VECTOR {
            bp_w.see(
                err_eps::<T>(
                    blinn_phong(n, r, e, nu_t).to_f64(),
                    reference::blinn_phong(nd, rd, ed, nu_d),
                    1.0,
                ),
                || format!("{n:?} {r:?} {e:?} ν={nu}"),
            );
        }
    }
    [refl, lam, ph, bp]
}

/// An eye direction: half the time uniform, half the time inside the highlight of width
/// `~1/√ν` around the mirror direction, where the power's error matters.
fn highlight_eye<T: Real>(rng: &mut Rng, n: Vec3<T>, r: Vec3<T>, nu: f64) -> Vec3<T> {
    if rng.coin(0.5) {
        return unit_t::<T>(rng);
    }
    let s = support::unit64(v64(mirror(n, r)));
    let t = loop {
        let t = rng.unit_vec();
        let k = support::dot64(t, s);
        let p = [t[0] - k * s[0], t[1] - k * s[1], t[2] - k * s[2]];
        if support::len64(p) > 1e-3 {
            break support::unit64(p);
        }
    };
    let psi = (2.0 * rng.range(0.0, 4.0) / nu.max(1.0)).sqrt();
    let (sn, cs) = psi.sin_cos();
    v::<T>([0, 1, 2].map(|i| cs * s[i] + sn * t[i])).normalize()
}

fn measure_attenuation<T: Real>(rng: &mut Rng, opengl: bool) -> Worst {
    let mut w = Worst::default();
    for _ in 0..samples(SAMPLES) {
        let c = rng.bands(10.0);
        let c = if opengl { [c[0] + 0.1, c[1], c[2]] } else { c };
        let [c0, c1, c2] = c.map(T::from_f64);
        let a = if opengl {
            Attenuation::opengl(c0, c1, c2)
        } else {
            Attenuation::clamped(c0, c1, c2)
        };
        let Ok(a) = a else { continue };
        let d = T::from_f64(10f64.powf(rng.range(-6.0, 6.0)));
        let cd = [c0, c1, c2].map(|x| Dd::from(x.to_f64()));
        let want = reference::attenuation(cd, opengl, Dd::from(d.to_f64()));
        let b = a.max_factor().to_f64();
        w.see(err_eps::<T>(a.factor(d).to_f64(), want, b), || {
            format!("{a:?} d={d}")
        });
    }
    w
}

/// `Attenuation::window` against `clamp(1 − (d/r)⁴, 0, 1)` in dd on the given `d` and `r`,
/// absolute (the window is at most 1): `r` log-uniform in `[10⁻³, 10³]`, `d` uniform in
/// `[0, 1.2·r]`, so that a sixth of the samples lie beyond the range (window 0) and the rest
/// cover its whole fall, the boundary included.
fn measure_window<T: Real>(rng: &mut Rng) -> Worst {
    let mut w = Worst::default();
    for _ in 0..samples(SAMPLES) {
        let r = T::from_f64(10f64.powf(rng.range(-3.0, 3.0)));
        let d = T::from_f64(rng.range(0.0, 1.2) * r.to_f64());
        let a = Attenuation::NONE.with_range(r).unwrap();
        let want = reference::window(Dd::from(r.to_f64()), Dd::from(d.to_f64()));
        w.see(err_eps::<T>(a.window(d).to_f64(), want, 1.0), || {
            format!("r={r} d={d}")
        });
    }
    w
}

/// glTF's point-light falloff as phong maps it ([`phong::gltf::PunctualLight::falloff`]:
/// the stored intensity scaling times the factor) against glTF's own `1/d²` in dd, relative:
/// `d` log-uniform in `[NEAR, 10⁶]`, where the two are the same function.
fn measure_gltf<T: Real>(rng: &mut Rng) -> Worst {
    let mut w = Worst::default();
    let near = phong::gltf::NEAR.log10();
    for _ in 0..samples(SAMPLES) {
        let d = T::from_f64(10f64.powf(rng.range(near, 6.0)));
        let dd = Dd::from(d.to_f64());
        let want = Dd::ONE / (dd * dd);
        let got = phong::gltf::PunctualLight::<T>::falloff(d).to_f64();
        w.see(err_eps::<T>(got, want, want.to_f64()), || format!("d={d}"));
    }
    w
}

/// `Cone::factor` on a given cosine against its formula in dd on the stored parameters,
/// absolute (the factor is at most 1): OpenGL's cone with `e` in `[0, 128]` and the cosine in
/// `[cos(cutoff), 1]` (inside, where the power is taken), or glTF's smooth one with the
/// cosine anywhere in `[cos(outer) − 0.01, 1]` (its edge and beyond).
fn measure_spot<T: Real>(rng: &mut Rng, smooth: bool) -> Worst {
    let mut w = Worst::default();
    for _ in 0..samples(SAMPLES) {
        let axis = v::<T>(rng.unit_vec());
        let (cone, want_of): (phong::Cone<T>, Box<dyn Fn(Dd) -> Dd>) = if smooth {
            let outer = rng.range(1e-3, core::f64::consts::FRAC_PI_2);
            let inner = outer * rng.unit();
            let Ok(cone) = phong::Cone::smooth(axis, T::from_f64(inner), T::from_f64(outer)) else {
                continue;
            };
            let phong::ConeShape::Smooth {
                scale, cos_outer, ..
            } = *cone.shape()
            else {
                unreachable!()
            };
            let (scale, co) = (Dd::from(scale.to_f64()), Dd::from(cos_outer.to_f64()));
            (
                cone,
                Box::new(move |c: Dd| {
                    let t = ((c - co) * scale).clamp01();
                    t * t
                }),
            )
        } else {
            let e = rng.range(0.0, 128.0);
            let cutoff = rng.range(0.0, 90.0);
            let cone = phong::Cone::gl(axis, T::from_f64(e), T::from_f64(cutoff)).unwrap();
            let phong::ConeShape::Gl { exponent, .. } = *cone.shape() else {
                unreachable!()
            };
            let e = Dd::from(exponent.to_f64());
            (cone, Box::new(move |c: Dd| reference::power(c, e)))
        };
        let low = match *cone.shape() {
            phong::ConeShape::Gl { cos_cutoff, .. } => cos_cutoff.to_f64(),
            phong::ConeShape::Smooth { cos_outer, .. } => cos_outer.to_f64() - 0.01,
            _ => unreachable!(),
        };
        let c = T::from_f64(rng.range(low, 1.0)).max(T::from_f64(low).min(T::ONE));
        let want = want_of(Dd::from(c.to_f64()));
        w.see(err_eps::<T>(cone.factor(c).to_f64(), want, 1.0), || {
            format!("{cone:?} c={c}")
        });
    }
    w
}

fn measure_ambient<T: Real>(rng: &mut Rng) -> Worst {
    let mut w = Worst::default();
    for _ in 0..samples(SAMPLES) {
        let (i, r): (Rgb<T>, Rgb<T>) = (support::sp(rng.bands(2.0)), support::sp(rng.bands(1.0)));
        let out = ambient(i, r);
        for b in 0..3 {
            let want = Dd::from(i[b].to_f64()) * Dd::from(r[b].to_f64());
            w.see(err_eps::<T>(out[b].to_f64(), want, want.to_f64()), || {
                format!("{i:?} {r:?}")
            });
        }
    }
    w
}

/// The evaluator's error on one case, per band relative to B, in ε: the default knobs, or the
/// reference grade.
fn evaluator_error<T: Real>(case: &Case, reference: bool) -> f64 {
    let got = if reference {
        case.shade_reference::<T>()
    } else {
        case.shade::<T>()
    };
    let (want, bound) = reference::shade::<T>(case);
    against_b::<T>(case, got, want, bound)
}

/// The separate colours' error on one case (decision 21): each part per band relative to B,
/// in ε, the default knobs.
fn separate_error<T: Real>(case: &Case) -> f64 {
    let [primary, secondary] = case.shade_separate::<T>();
    let [want_primary, want_secondary, bound] = reference::separate::<T>(case);
    against_b::<T>(case, primary, want_primary, bound).max(against_b::<T>(
        case,
        secondary,
        want_secondary,
        bound,
    ))
}

/// The largest error of `got` per band relative to that band's bound, in ε (0 where B = 0,
/// which must then be the result too).
fn against_b<T: Real>(case: &Case, got: [f64; 3], want: [Dd; 3], bound: [Dd; 3]) -> f64 {
    (0..3)
        .map(|i| {
            let b = bound[i].to_f64();
            if b == 0.0 {
                assert_eq!(got[i], 0.0, "B = 0 but the result is not 0: {case:?}");
                0.0
            } else {
                err_eps::<T>(got[i], want[i], b)
            }
        })
        .fold(0.0, f64::max)
}

/// The light sums' error on one case, in ε: `[A, D, S]` per band against their bound
/// `Σ_l f_l·I_l` (`I_a` for `A`), a subnormal bound counted as `MIN_POSITIVE` (its absolute
/// error is what counts, as for `Vec3::length`), and `apply` with the case's coefficients
/// against `B`.
fn light_sums_error<T: Real>(case: &Case) -> [f64; 2] {
    let (got, applied) = case.light_sums::<T>();
    let [a, d, s, bound] = reference::light_sums::<T>(case);
    let least = Dd::from(T::MIN_POSITIVE.to_f64());
    let bound = bound.map(|b| if b.hi > 0.0 && b < least { least } else { b });
    let (want, b) = reference::shade::<T>(case);
    let rel = |got: f64, want: Dd, b: Dd| {
        let b = b.to_f64();
        if b == 0.0 {
            assert_eq!(got, 0.0, "a bound of 0 but {got}: {case:?}");
            0.0
        } else {
            err_eps::<T>(got, want, b)
        }
    };
    let mut sums: f64 = 0.0;
    for i in 0..3 {
        sums = sums
            .max(rel(got[0][i], a[i], a[i]))
            .max(rel(got[1][i], d[i], bound[i]))
            .max(rel(got[2][i], s[i], bound[i]));
    }
    let apply = (0..3)
        .map(|i| rel(applied[i], want[i], b[i]))
        .fold(0.0, f64::max);
    [sums, apply]
}

/// `samples(SAMPLES)` well-posed random scenes, each given to `see` emitting, with OpenGL's
/// colours on every light, and then as drawn (decisions 15 and 20; the emission and the
/// colours come from side streams, so the scenes are the ones drawn without them).
fn each_random_scene(rng: &mut Rng, mut see: impl FnMut(&Case)) {
    let mut seen = 0;
    while seen < samples(SAMPLES) {
        let case = rng.case();
        if case.is_well_posed() {
            seen += 1;
            see(&rng.glowing(&case));
            see(&rng.colored(&case));
            see(&case);
        }
    }
}

/// The light sums' worst errors on random scenes and on the hard-case catalogue:
/// `[sums random, apply random, sums hard, apply hard]`.
fn measure_light_sums<T: Real>(rng: &mut Rng) -> [Worst; 4] {
    let mut w: [Worst; 4] = Default::default();
    each_random_scene(rng, |case| {
        let e = light_sums_error::<T>(case);
        for (w, e) in w.iter_mut().zip(e) {
            w.see(e, || format!("{case:?}"));
        }
    });
    for (name, case) in support::hard_catalogue() {
        if case.fits::<T>() {
            let e = light_sums_error::<T>(&case);
            for (w, e) in w[2..].iter_mut().zip(e) {
                w.see(e, || name.to_owned());
            }
        }
    }
    w
}

/// The default's, the reference grade's and the separate colours' worst error on the same
/// random scenes, each shaded as drawn, emitting and with OpenGL's colours.
fn measure_evaluator<T: Real>(rng: &mut Rng) -> [Worst; 3] {
    let mut w: [Worst; 3] = Default::default();
    each_random_scene(rng, |case| {
        see_evaluator::<T>(&mut w, case, || format!("{case:?}"))
    });
    w
}

/// The same on the hard-case catalogue.
fn measure_catalogue<T: Real>() -> [Worst; 3] {
    let mut w: [Worst; 3] = Default::default();
    for (name, case) in support::hard_catalogue() {
        if case.fits::<T>() {
            see_evaluator::<T>(&mut w, &case, || name.to_owned());
        }
    }
    w
}

/// One case's errors into `[default, reference grade, separate colours]`.
fn see_evaluator<T: Real>(w: &mut [Worst; 3], case: &Case, at: impl Fn() -> String) {
    w[0].see(evaluator_error::<T>(case, false), &at);
    w[1].see(evaluator_error::<T>(case, true), &at);
    w[2].see(separate_error::<T>(case), &at);
}

// ---------------------------------------------------------------------------------------
// The documented table, parsed from src/precision.md, and its enforcement.
// ---------------------------------------------------------------------------------------

/// Enforces one figure both ways: it must hold, and it must not be loose.
fn enforce(key: &str, column: usize, name: &str, w: &Worst) {
    let bound = documented(key)[column];
    println!(
        "{key} [{name}]: measured {:.3} ε, documented {bound} ε",
        w.eps
    );
    if std::env::var_os("PHONG_TABLE_REPORT").is_some() {
        return; // refreshing the table: print every figure, enforce none
    }
    assert!(
        w.eps <= bound,
        "{key} [{name}]: measured {} ε exceeds the documented {bound} ε at {}",
        w.eps,
        w.at
    );
    assert!(
        !full() || bound <= 2.0 * w.eps + 1.0,
        "{key} [{name}]: documented {bound} ε is loose (measured {} ε); tighten the table",
        w.eps
    );
}

/// Every row of the first table for `T` (column 0 is f32, 1 is f64).
fn table<T: Real>(column: usize, name: &str) {
    let mut rng = Rng(0x7072_6563_6973_696f);
    let (len, unit, fast, recip) = measure_length::<T>(&mut rng);
    enforce("`Vec3::length`", column, name, &len);
    enforce("`Vec3::normalize`", column, name, &unit);
    enforce("`FastInvSqrt` normalisation", column, name, &fast);
    enforce("`Reciprocal` normalisation", column, name, &recip);
    let [refl, lam, ph, bp] = measure_terms::<T>(&mut rng);
    enforce("`mirror`", column, name, &refl);
    enforce("`lambert`", column, name, &lam);
    enforce("`phong`", column, name, &ph);
    enforce("`blinn_phong`", column, name, &bp);
    enforce(
        "`Attenuation::factor`, clamped",
        column,
        name,
        &measure_attenuation::<T>(&mut rng, false),
    );
    enforce(
        "`Attenuation::factor`, OpenGL",
        column,
        name,
        &measure_attenuation::<T>(&mut rng, true),
    );
    enforce("`ambient`", column, name, &measure_ambient::<T>(&mut rng));
    enforce(
        "`spot`, OpenGL",
        column,
        name,
        &measure_spot::<T>(&mut rng, false),
    );
    enforce(
        "`spot`, smooth",
        column,
        name,
        &measure_spot::<T>(&mut rng, true),
    );
    let [default, reference, separate] = measure_evaluator::<T>(&mut rng);
    enforce("`Scene::shade`, random scenes", column, name, &default);
    enforce(
        "`Shader::reference`, random scenes",
        column,
        name,
        &reference,
    );
    enforce(
        "`Shader::shade_separate`, random scenes",
        column,
        name,
        &separate,
    );
    let [default, reference, separate] = measure_catalogue::<T>();
    enforce("`Scene::shade`, hard cases", column, name, &default);
    enforce("`Shader::reference`, hard cases", column, name, &reference);
    enforce(
        "`Shader::shade_separate`, hard cases",
        column,
        name,
        &separate,
    );
    let [sums, apply, sums_hard, apply_hard] = measure_light_sums::<T>(&mut rng);
    enforce("`LightSums`, random scenes", column, name, &sums);
    enforce("`LightSums::apply`, random scenes", column, name, &apply);
    enforce("`LightSums`, hard cases", column, name, &sums_hard);
    enforce("`LightSums::apply`, hard cases", column, name, &apply_hard);
    // glTF's range (decision 17), from a stream of its own: the rows above keep theirs.
    let mut rng = Rng(0x7261_6e67_6521);
    enforce(
        "`gltf::PunctualLight::falloff`",
        column,
        name,
        &measure_gltf::<T>(&mut rng),
    );
    enforce(
        "`Attenuation::window`",
        column,
        name,
        &measure_window::<T>(&mut rng),
    );
}

#[test]
fn precision_table_f32() {
    table::<f32>(0, "f32");
}

#[test]
fn precision_table_f64() {
    table::<f64>(1, "f64");
}

/// The exponents of the highlight curve.
const NUS: [f64; 6] = [1.0, 10.0, 100.0, 1e3, 1e4, 1e5];
/// Samples per exponent and strategy on the highlight curve.
const CURVE_SAMPLES: usize = 200_000;

/// The specular factor's error through the evaluator with power strategy `P`: one directional
/// light, `R_w = I = 1`, eye direction inside the highlight.
fn highlight_error<T: Real, P: Power<T>>(nu: f64) -> Worst {
    let mut rng = Rng(0x6375_7276 ^ nu.to_bits());
    let mut w = Worst::default();
    let m = Material::new(
        Spectrum::ZERO,
        Spectrum::ZERO,
        Spectrum::<T, 1>::ONE,
        T::from_f64(nu),
    )
    .unwrap();
    for _ in 0..samples(CURVE_SAMPLES) {
        let (n, r) = (unit_t::<T>(&mut rng), unit_t::<T>(&mut rng));
        if n.dot(r).to_f64() < 0.05 {
            continue;
        }
        let e = highlight_eye_always::<T>(&mut rng, n, r, nu);
        let lights = [Light::directional(r, Spectrum::ONE).unwrap()];
        let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
        let got = scene.shader(&m).power::<P>().shade(Vec3::ZERO, n, e)[0].to_f64();
        // The light stores normalize(r); the reference takes that stored direction.
        let stored = match *lights[0].source() {
            phong::Source::Directional { towards_light } => towards_light,
            _ => unreachable!("a directional light"),
        };
        let want = reference::phong(
            reference::vec_dd(n),
            reference::vec_dd(stored),
            reference::vec_dd(e),
            Dd::from(T::from_f64(nu).to_f64()),
        );
        w.see(err_eps::<T>(got, want, 1.0), || {
            format!("n={n:?} r={r:?} e={e:?}")
        });
    }
    w
}

fn highlight_eye_always<T: Real>(rng: &mut Rng, n: Vec3<T>, r: Vec3<T>, nu: f64) -> Vec3<T> {
    loop {
        let e = highlight_eye::<T>(rng, n, r, nu);
        let s = support::unit64(v64(mirror(n, r)));
        if support::dot64(s, v64(e)) > 0.0
            && (nu <= 1.0 || support::dot64(s, v64(e)) > 1.0 - 8.0 / nu)
        {
            return e;
        }
    }
}

/// The evaluator's error against the number of lights (well-posed random scenes).
fn light_count_error<T: Real>(count: usize, cases: usize) -> Worst {
    let mut rng = Rng(0x6c69_6768 + count as u64);
    let mut w = Worst::default();
    let mut seen = 0;
    while seen < cases {
        let mut case = rng.case();
        case.lights = (0..count).map(|_| rng.light()).collect();
        if case.is_well_posed() {
            seen += 1;
            w.see(evaluator_error::<T>(&case, false), || {
                format!("{count} lights")
            });
        }
    }
    w
}

#[test]
fn highlight_error_against_nu() {
    let mut stable = Vec::new();
    let mut fast = Vec::new();
    let mut naive = Vec::new();
    for nu in NUS {
        let key = format!("ν = {nu}");
        let s = highlight_error::<f32, Exact>(nu);
        enforce(&key, 0, "stable", &s);
        let n = highlight_error::<f32, Naive<Exact>>(nu);
        enforce(&key, 1, "Naive<Exact>", &n);
        enforce(&key, 2, "Powf", &highlight_error::<f32, Powf>(nu));
        let f = highlight_error::<f32, phong::FastPow>(nu);
        enforce(&key, 3, "FastPow", &f);
        fast.push(f.eps);
        stable.push(s.eps);
        naive.push(n.eps);
    }
    // The growth laws over the four decades from ν = 10 to 10⁵: √ν gives ×100, ν gives ×10⁴.
    let stable_growth = stable[5] / stable[1];
    let naive_growth = naive[5] / naive[1];
    println!("growth from ν = 10 to 10⁵: stable ×{stable_growth:.1}, naive ×{naive_growth:.1}");
    let fast_growth = fast[5] / fast[1];
    println!("growth from ν = 10 to 10⁵ with FastPow: ×{fast_growth:.1}");
    for growth in [stable_growth, fast_growth] {
        assert!(
            growth <= 1.5 * 100.0,
            "the stable highlight grows faster than √ν: ×{growth}"
        );
    }
    assert!(
        naive_growth >= 0.5 * 1e4,
        "the naive highlight no longer grows like ν (×{naive_growth}): update the docs"
    );
}

#[test]
fn error_against_light_count() {
    for (count, cases) in [(1, 100_000), (10, 20_000), (100, 2_000), (1000, 200)] {
        let key = if count == 1 {
            "1 light".to_owned()
        } else {
            format!("{count} lights")
        };
        let cases = samples(cases);
        enforce(&key, 0, "f32", &light_count_error::<f32>(count, cases));
        enforce(&key, 1, "f64", &light_count_error::<f64>(count, cases));
    }
}

// ---------------------------------------------------------------------------------------
// The power strategies: maximum absolute error over t in [0, 1] for each documented ν.
// ---------------------------------------------------------------------------------------

/// Enforces one strategy row (absolute errors): every figure holds and, with `PHONG_FULL`,
/// none is looser than twice the measurement plus one ε of the type.
fn enforce_strategy<T: Real, P: Power<T>>(key: &str) {
    let documented = documented(key);
    assert_eq!(
        documented.len(),
        STRATEGY_NUS.len(),
        "{key}: one figure per ν"
    );
    for (nu, bound) in STRATEGY_NUS.into_iter().zip(documented) {
        // 2¹⁶ bases per ν at full size, 2¹⁴ in the quick run (which checks only that the
        // figures hold).
        let measured = strategy_error::<T, P>(nu, if full() { 16 } else { 14 });
        println!("{key} ν = {nu}: measured {measured:.2e}, documented {bound:.2e}");
        if std::env::var_os("PHONG_TABLE_REPORT").is_some() {
            continue;
        }
        assert!(
            measured <= bound,
            "{key} ν = {nu}: measured {measured:e} exceeds the documented {bound:e}"
        );
        assert!(
            !full() || bound <= 2.0 * measured + eps::<T>(),
            "{key} ν = {nu}: documented {bound:e} is loose (measured {measured:e})"
        );
    }
}

#[test]
fn power_strategies_f32() {
    use phong::{FastPow, IntegerPower, Schlick, Table};
    enforce_strategy::<f32, Exact>("`Exact` f32");
    enforce_strategy::<f32, Powf>("`Powf` f32");
    enforce_strategy::<f32, IntegerPower>("`IntegerPower` f32");
    enforce_strategy::<f32, Table<256>>("`Table<256>` f32");
    enforce_strategy::<f32, Table<1024>>("`Table<1024>` f32");
    enforce_strategy::<f32, Schlick>("`Schlick` f32");
    enforce_strategy::<f32, FastPow>("`FastPow` f32");
}

#[test]
fn power_strategies_f64() {
    use phong::{FastPow, IntegerPower, Table};
    enforce_strategy::<f64, Exact>("`Exact` f64");
    enforce_strategy::<f64, Powf>("`Powf` f64");
    enforce_strategy::<f64, IntegerPower>("`IntegerPower` f64");
    enforce_strategy::<f64, Table<1024>>("`Table<1024>` f64");
    enforce_strategy::<f64, FastPow>("`FastPow` f64");
}
