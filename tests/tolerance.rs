//! The test-reference kit: the proptest strategies draw only valid values and reach their
//! documented regions with the documented weights, and `Shader::tolerance` holds against the
//! double-double reference on 10⁵ drawn cases per scalar, for every strategy and normaliser
//! of the one list (`testkit/src/knobs.rs`).
#![allow(
    clippy::cast_possible_truncation,
    clippy::cast_possible_wrap,
    clippy::cast_sign_loss,
    clippy::cast_precision_loss,
    reason = "test, bench and example code converts indices, counts and measured figures freely; the cast lints are for the library"
)]

use phong_testkit as support;
use phong_testkit::{for_each_effect_set, for_each_power_and_normalizer};

use phong::case::{Case, Region};
use phong::{
    Effects, Falloff, Highlight, Light, Material, Normalizer, Power, Real, Rgb, Scene, Source,
    Specular, Vec3, strategy,
};
use support::dd::Dd;
use support::{
    LightSpec, MaterialSpec, SourceSpec, documented, dot64, draw, reference, runner, v64,
};

/// Draws per strategy in the validity test (the 10⁵).
const DRAWS: usize = 100_000;

/// Rebuilds `light` through its public constructor: it must be accepted and equal.
fn reconstruct<T: Real, const N: usize>(light: &Light<T, N>) {
    let again = match *light.source() {
        Source::Point {
            position,
            attenuation,
        } => {
            let (c0, c1, c2) = (
                attenuation.constant(),
                attenuation.linear(),
                attenuation.quadratic(),
            );
            let a = match attenuation.falloff() {
                Falloff::Clamped => phong::Attenuation::clamped(c0, c1, c2),
                Falloff::OpenGl => phong::Attenuation::opengl(c0, c1, c2),
                _ => unimplemented!("a falloff this code does not know"),
            }
            .expect("drawn attenuation is valid");
            Light::point(position, light.intensity(), a)
        }
        Source::Directional { towards_light } => {
            Light::directional(towards_light, light.intensity())
        }
        _ => unimplemented!("a light kind this code does not know"),
    }
    .expect("drawn light is valid");
    assert_eq!(again.intensity(), light.intensity());
}

fn reconstruct_material<T: Real, const N: usize>(m: &Material<T, N>) {
    let again = Material::new(m.ambient(), m.diffuse(), m.specular(), m.shininess())
        .expect("drawn material is valid")
        .with_specular_model(m.specular_model());
    assert_eq!(&again, m);
}

fn all_construct<T: Real, const N: usize>() {
    let mut r = runner();
    let (cases, lights, materials) = (
        strategy::case::<T, N>(),
        strategy::lights::<T, N>(8),
        strategy::material::<T, N>(),
    );
    let (vectors, units, spectra, atts) = (
        strategy::vector::<T>(),
        strategy::unit_vector::<T>(),
        strategy::spectrum::<T, N>(2.0),
        strategy::attenuation::<T>(),
    );
    for _ in 0..DRAWS {
        let case = draw(&cases, &mut r);
        let scene = Scene::new(case.ambient(), case.lights()).expect("drawn scene is valid");
        case.lights().iter().for_each(reconstruct);
        reconstruct_material(case.material());
        assert!(case.point().is_finite() && case.normal().is_finite() && case.eye().is_finite());
        // The whole case shades within decision 9, the property every draw must keep.
        let out = scene.shade(case.material(), case.point(), case.normal(), case.eye());
        let b = scene.shader(case.material()).bound(case.point());
        for i in 0..N {
            let slack = 64.0 * T::EPSILON.to_f64() * b[i].to_f64() + 1e-300;
            assert!(out[i] >= T::ZERO && out[i].to_f64() <= b[i].to_f64() + slack);
        }
        let ls = draw(&lights, &mut r);
        Scene::new(phong::Spectrum::ZERO, &ls).expect("drawn lights are valid");
        ls.iter().for_each(reconstruct);
        reconstruct_material(&draw(&materials, &mut r));
        assert!(draw(&vectors, &mut r).is_finite());
        let u = draw(&units, &mut r);
        assert!((u.length().to_f64() - 1.0).abs() <= 4.0 * T::EPSILON.to_f64());
        let s = draw(&spectra, &mut r);
        Scene::new(s, &[]).expect("drawn spectrum is a valid ambient light");
        let a = draw(&atts, &mut r);
        Light::point(Vec3::ZERO, s, a).expect("drawn attenuation is valid");
    }
}

#[test]
fn every_drawn_value_constructs_f32() {
    all_construct::<f32, 3>();
}

#[test]
fn every_drawn_value_constructs_f64_and_other_band_counts() {
    all_construct::<f64, 1>();
    all_construct::<f32, 4>();
}

/// The documented weights, within 1 % absolute: with 10⁵ draws a share's standard deviation is
/// at most 0.16 %, so 1 % is six of them (a real change of a weight moves it by 5 % or more).
const SHARE_TOLERANCE: f64 = 0.01;

#[test]
fn cases_reach_their_regions_with_the_documented_weights() {
    let mut r = runner();
    let cases = strategy::case::<f32, 3>();
    let regions = [
        (Region::General, 0.30),
        (Region::BackFacing, 0.10),
        (Region::Grazing, 0.10),
        (Region::Highlight, 0.20),
        (Region::NearFar, 0.10),
        (Region::Scale, 0.10),
        (Region::ManyLights, 0.10),
    ];
    let mut counts = [0usize; 7];
    let (mut nu_zero, mut blinn, mut directional, mut all_lights) = (0, 0, 0, 0);
    for _ in 0..DRAWS {
        let case = draw(&cases, &mut r);
        let k = regions
            .iter()
            .position(|&(g, _)| g == case.region())
            .unwrap();
        counts[k] += 1;
        let n = case.normal().normalize_and_length().map(|(n, _)| v64(n));
        let first = case.lights()[0];
        let r0 = match *first.source() {
            Source::Directional { towards_light } => Some(v64(towards_light)),
            Source::Point { position, .. } => {
                case.point().direction_to(position).map(|(r, _)| v64(r))
            }
            _ => unimplemented!("a light kind this code does not know"),
        };
        let cos = match (n, r0) {
            (Some(n), Some(r)) => n[0] * r[0] + n[1] * r[1] + n[2] * r[2],
            _ => f64::NAN,
        };
        match case.region() {
            Region::BackFacing => assert!(cos <= 1e-6, "back-facing light at cos {cos}"),
            // The tangent plane ±10⁻², plus the rounding of the f32 positions (10⁻⁵ at most).
            Region::Grazing => assert!(cos.abs() <= 1e-2 + 1e-5, "grazing light at cos {cos}"),
            Region::Highlight => assert!(case.material().shininess() >= 50.0),
            Region::ManyLights => assert!((16..=64).contains(&case.lights().len())),
            _ => assert!((1..=4).contains(&case.lights().len())),
        }
        if case.region() != Region::Highlight {
            nu_zero += usize::from(case.material().shininess() == 0.0);
        }
        blinn += usize::from(case.material().specular_model() == phong::Specular::BlinnPhong);
        for l in case.lights() {
            all_lights += 1;
            directional += usize::from(matches!(l.source(), Source::Directional { .. }));
        }
    }
    for (&(region, weight), &count) in regions.iter().zip(&counts) {
        let share = count as f64 / DRAWS as f64;
        assert!(
            (share - weight).abs() <= SHARE_TOLERANCE,
            "{region:?}: drawn {share}, documented {weight}"
        );
    }
    let share = |n: usize, of: usize| n as f64 / of as f64;
    let outside_highlight = DRAWS - counts[3];
    assert!((share(nu_zero, outside_highlight) - 0.10).abs() <= SHARE_TOLERANCE);
    assert!((share(blinn, DRAWS) - 0.30).abs() <= SHARE_TOLERANCE);
    assert!((share(directional, all_lights) - 0.30).abs() <= SHARE_TOLERANCE);
}

/// Samples of one drawn quantity, against the distribution the module table documents.
#[derive(Default)]
struct Sample {
    values: Vec<f64>,
}

/// A mean within 2 % of its range's width: every checked statistic has at least 4000
/// samples, whose mean has a standard error of at most 0.29·w/√4000 = 0.0046·w for a uniform
/// draw of width w, so 2 % is over four of them (the draws are seeded: the figures are the
/// same on every run). Moving an end of a documented range by a tenth of its width moves the
/// mean by 5 %.
const MEAN_TOLERANCE: f64 = 0.02;

/// A share within 3 % of the quarter a uniform draw puts in its range's first quarter: with
/// at least 4000 samples the share's standard deviation is at most √(¼·¾/4000) = 0.68 %, so
/// 3 % is over four of them.
const QUARTILE_TOLERANCE: f64 = 0.03;

/// Samples a statistic needs (see [`MEAN_TOLERANCE`]).
const MIN_SAMPLES: usize = 4_000;

impl Sample {
    fn add(&mut self, x: f64) {
        self.values.push(x);
    }

    /// Uniform in `[lo, hi)`: every value inside, the mean in the middle.
    #[track_caller]
    fn uniform(&self, what: &str, lo: f64, hi: f64) {
        let v = &self.values;
        assert!(v.len() >= MIN_SAMPLES, "{what}: only {} samples", v.len());
        let (min, max) = v
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        assert!(
            min >= lo && max <= hi,
            "{what}: drawn in [{min}, {max}], documented [{lo}, {hi})"
        );
        let width = hi - lo;
        assert!(
            (mean - (lo + hi) / 2.0).abs() <= MEAN_TOLERANCE * width,
            "{what}: mean {mean}, documented uniform in [{lo}, {hi})"
        );
        // Both ends are reached: the extremes are within 1 % of the width of them.
        assert!(
            min - lo <= 0.01 * width && hi - max <= 0.01 * width,
            "{what}: [{min}, {max}]"
        );
    }

    /// A continuous uniform draw in `[lo, hi)`: [`uniform`](Self::uniform), and a quarter of
    /// the values in the first quarter, which a draw bunched at the mean or an atom inside the
    /// range would miss.
    #[track_caller]
    fn continuous(&self, what: &str, lo: f64, hi: f64) {
        self.uniform(what, lo, hi);
        let v = &self.values;
        let quarter = lo + (hi - lo) / 4.0;
        let share = v.iter().filter(|&&x| x < quarter).count() as f64 / v.len() as f64;
        assert!(
            (share - 0.25).abs() <= QUARTILE_TOLERANCE,
            "{what}: {share} of the values in the first quarter of [{lo}, {hi})"
        );
    }

    /// The share of the samples that are `true`.
    #[track_caller]
    fn share(&self, what: &str, documented: f64) {
        let v = &self.values;
        assert!(v.len() >= MIN_SAMPLES, "{what}: only {} samples", v.len());
        let share = v.iter().sum::<f64>() / v.len() as f64;
        assert!(
            (share - documented).abs() <= SHARE_TOLERANCE,
            "{what}: drawn {share}, documented {documented}"
        );
    }
}

/// Named samples.
#[derive(Default)]
struct Samples(std::collections::BTreeMap<&'static str, Sample>);

impl Samples {
    fn add(&mut self, what: &'static str, x: f64) {
        self.0.entry(what).or_default().add(x);
    }
    fn flag(&mut self, what: &'static str, x: bool) {
        self.add(what, f64::from(u8::from(x)));
    }
    fn get(&self, what: &str) -> &Sample {
        &self.0[what]
    }
}

/// `a × b`.
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `‖a‖`, scaled so that its squares neither overflow nor underflow.
fn norm(a: [f64; 3]) -> f64 {
    let big = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if big == 0.0 {
        return 0.0;
    }
    let u = a.map(|x| x / big);
    big * dot64(u, u).sqrt()
}

/// Every band of a spectrum: the all-zero share, and the bands of the others.
fn spectrum_sample(s: &mut Samples, zero: &'static str, bands: &'static str, x: Rgb<f64>) {
    let all_zero = x.0.iter().all(|&b| b == 0.0);
    s.flag(zero, all_zero);
    if !all_zero {
        x.0.iter().for_each(|&b| s.add(bands, b));
    }
}

/// Every row of the module table of `phong::case` and of its list of what every region
/// draws, measured on 10⁵ f64 cases (f64: no rounding blurs where a value came from).
#[test]
fn cases_draw_the_documented_distributions() {
    let mut r = runner();
    let cases = strategy::case::<f64, 3>();
    let mut s = Samples::default();
    let ln = f64::ln;
    for _ in 0..DRAWS {
        let case = draw(&cases, &mut r);
        let region = case.region();
        let scaled = region == Region::Scale;
        let shaded = case
            .scene()
            .shade(case.material(), case.point(), case.normal(), case.eye());
        assert_eq!(case.shade(), shaded, "Case::shade is its scene's");
        let (p, n, e) = (v64(case.point()), v64(case.normal()), v64(case.eye()));
        let n_hat = n.map(|x| x / norm(n));
        let m = case.material();
        let nu = m.shininess();
        let lights = case.lights();
        if region == Region::ManyLights {
            s.add("lights, many-lights region", lights.len() as f64);
        } else {
            s.add("lights, other regions", lights.len() as f64);
        }
        if region == Region::Highlight {
            s.add("ln ν, highlight region", ln(nu));
        } else {
            let integer = (1.0..=64.0).contains(&nu) && nu.fract() == 0.0;
            let (zero, steep, large) = (nu == 0.0, nu > 0.0 && nu < 1.0, nu > 200.0);
            s.flag("ν = 0", zero);
            s.flag("ν in (0, 1)", steep);
            s.flag("ν in {1, …, 64}", integer);
            s.flag("ν in (200, 10⁴]", large);
            if integer {
                s.add("ν, the integers", nu);
            } else if steep {
                s.add("ν, the draws in (0, 1)", nu);
            } else if large {
                s.add("ln ν, above 200", ln(nu));
            } else if !zero {
                s.add("ν in [1, 200]", nu);
            }
        }
        spectrum_sample(&mut s, "ambient all zero", "ambient bands", case.ambient());
        for (zero, bands, x) in [
            ("R_a all zero", "R_a bands", m.ambient()),
            ("R_d all zero", "R_d bands", m.diffuse()),
            ("R_w all zero", "R_w bands", m.specular()),
        ] {
            spectrum_sample(&mut s, zero, bands, x);
        }
        if !scaled {
            s.add("ln |normal|", ln(norm(n)));
            p.iter().for_each(|&x| s.add("point coordinates", x));
            let to_eye = [e[0] - p[0], e[1] - p[1], e[2] - p[2]];
            s.add("eye distance", norm(to_eye));
        } else {
            // |normal| = 10^k · 10^(±2), k uniform in ±305 for f64.
            s.add("log10 |normal|, scale region", norm(n).log10());
        }
        for (i, l) in lights.iter().enumerate() {
            spectrum_sample(
                &mut s,
                "intensity all zero",
                "intensity bands",
                l.intensity(),
            );
            let r = match *l.source() {
                Source::Directional { towards_light } => v64(towards_light),
                Source::Point {
                    position,
                    attenuation: a,
                } => {
                    let q = v64(position);
                    let to = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
                    let d = norm(to);
                    if region == Region::NearFar {
                        s.add("ln light distance, near-far region", ln(d));
                    } else if !scaled {
                        s.add("light distance", d);
                    }
                    let c = [a.constant(), a.linear(), a.quadratic()];
                    let none = c == [1.0, 0.0, 0.0] && a.falloff() == Falloff::Clamped;
                    s.flag("no attenuation", none);
                    s.flag("OpenGL attenuation", a.falloff() == Falloff::OpenGl);
                    if a.falloff() == Falloff::OpenGl {
                        s.flag("OpenGL c0 at its floor 0.05", c[0] == 0.05);
                        if c[0] > 0.05 {
                            s.add("OpenGL c0 above the floor", c[0]);
                        }
                        for (x, zero, values) in
                            [(c[1], "c1 = 0", "c1 ≠ 0"), (c[2], "c2 = 0", "c2 ≠ 0")]
                        {
                            s.flag(zero, x == 0.0);
                            if x != 0.0 {
                                s.add(values, x);
                            }
                        }
                    } else if !none && c[0] != 0.0 {
                        s.add("clamped c0 ≠ 0", c[0]);
                    }
                    to.map(|x| x / d)
                }
                _ => unimplemented!("a light kind this code does not know"),
            };
            if i > 0 {
                continue;
            }
            let cos = dot64(n_hat, r);
            // |cos| of the angle between `w`'s part across `axis` and the x axis's part: 2/π
            // on average where `w` turns about `axis` uniformly.
            let azimuth = |w: [f64; 3], axis: [f64; 3]| {
                let across = |u: [f64; 3]| {
                    let along = dot64(u, axis) / dot64(axis, axis);
                    [
                        u[0] - along * axis[0],
                        u[1] - along * axis[1],
                        u[2] - along * axis[2],
                    ]
                };
                let (w, x) = (across(w), across([1.0, 0.0, 0.0]));
                (dot64(w, x) / (norm(w) * norm(x))).abs()
            };
            if region == Region::Grazing {
                s.add("grazing light's |cos azimuth|", azimuth(r, n_hat));
                let exact = cos.abs() < 1e-12; // an offset of 0, up to rounding
                s.flag("grazing offset 0", exact);
                if !exact {
                    s.add("log10 |grazing offset|", cos.abs().log10());
                    s.flag("grazing offset above the plane", cos > 0.0);
                }
            }
            if region == Region::Highlight {
                assert!(cos > 0.0, "the highlight's light is in front: cos {cos}");
                // The eye leaves the mirror direction at tan θ = √(x/ν), x uniform in [0, 4).
                let mirror = n_hat.map(|x| 2.0 * cos * x);
                let mirror = [mirror[0] - r[0], mirror[1] - r[1], mirror[2] - r[2]];
                let v = [e[0] - p[0], e[1] - p[1], e[2] - p[2]];
                assert!(dot64(v, mirror) > 0.0, "the eye is on the mirror side");
                let tan = norm(cross(v, mirror)) / dot64(v, mirror);
                s.add("ν·tan²θ of the eye, highlight region", nu * tan * tan);
                s.add("eye's |cos azimuth| about the mirror", azimuth(v, mirror));
            }
        }
    }
    // The strategies for single values draw from the same generator.
    let (vectors, lights) = (strategy::vector::<f64>(), strategy::lights::<f64, 3>(8));
    for _ in 0..DRAWS / 4 {
        // 10^k times a direction, k uniform in [−1, 1] (80 %) or in ±305 (20 %).
        let k = norm(v64(draw(&vectors, &mut r))).log10();
        s.flag("a vector beyond 10^±1", k.abs() > 1.0 + 1e-12);
        if k.abs() > 1.0 + 1e-12 {
            s.add("log10 |vector| beyond 10^±1", k);
        } else {
            s.add("log10 |vector| within 10^±1", k);
        }
        let ls = draw(&lights, &mut r);
        s.add("lights(8)", ls.len() as f64);
        for l in &ls {
            if let Source::Point { position, .. } = *l.source() {
                s.add("light(): distance from the origin", norm(v64(position)));
            }
        }
    }
    let get = |what| s.get(what);
    get("lights, other regions").uniform("lights, other regions", 1.0, 4.0);
    get("lights, many-lights region").uniform("lights, many-lights region", 16.0, 64.0);
    get("ln ν, highlight region").continuous("ln ν, highlight region", ln(50.0), ln(1e5));
    for (what, share) in [
        ("ν = 0", 0.10),
        ("ν in (0, 1)", 0.05),
        ("ν in {1, …, 64}", 0.10),
        ("ν in (200, 10⁴]", 0.15),
    ] {
        get(what).share(what, share);
    }
    get("ν, the integers").uniform("ν, the integers", 1.0, 64.0);
    // (0, 1) starts at 10⁻³, the smallest drawn.
    get("ν, the draws in (0, 1)").continuous("ν, the draws in (0, 1)", 1e-3, 1.0);
    get("ln ν, above 200").continuous("ln ν, above 200", ln(200.0), ln(1e4));
    get("ν in [1, 200]").continuous("ν in [1, 200]", 1.0, 200.0);
    for (zero, bands, hi) in [
        ("ambient all zero", "ambient bands", 1.0),
        ("R_a all zero", "R_a bands", 1.0),
        ("R_d all zero", "R_d bands", 1.0),
        ("R_w all zero", "R_w bands", 1.0),
        ("intensity all zero", "intensity bands", 2.0),
    ] {
        get(zero).share(zero, 0.10);
        get(bands).continuous(bands, 0.0, hi);
    }
    get("ln |normal|").continuous("ln |normal|", ln(1e-2), ln(1e2));
    get("point coordinates").continuous("point coordinates", -10.0, 10.0);
    // The eye's distance is drawn in [0.5, 50); the point's rounding to f64 moves it by ulps.
    get("eye distance").continuous("eye distance", 0.5 - 1e-12, 50.0 + 1e-12);
    get("light distance").continuous("light distance", 0.5 - 1e-12, 20.0 + 1e-12);
    get("ln light distance, near-far region").continuous(
        "ln light distance, near-far region",
        ln(1e-4) - 1e-9,
        ln(1e6) + 1e-9,
    );
    // 10^k with k uniform in ±(308 − 3), times a length in 10^(±2).
    get("log10 |normal|, scale region").continuous("log10 |normal|, scale region", -307.0, 307.0);
    // Clamped 40 %, OpenGL 30 %, none 30 %, and a clamped draw of three zeros (25 % each)
    // becomes no attenuation too: 0.3 + 0.4/64.
    get("no attenuation").share("no attenuation", 0.3 + 0.4 / 64.0);
    get("OpenGL attenuation").share("OpenGL attenuation", 0.3);
    // c0 drawn in [0, 2), 0 with 25 %, then raised to 0.05: 0.25 + 0.75·0.05/2.
    get("OpenGL c0 at its floor 0.05").share("OpenGL c0 at its floor 0.05", 0.25 + 0.75 * 0.025);
    get("OpenGL c0 above the floor").continuous("OpenGL c0 above the floor", 0.05, 2.0);
    get("clamped c0 ≠ 0").continuous("clamped c0 ≠ 0", 0.0, 2.0);
    for (zero, values) in [("c1 = 0", "c1 ≠ 0"), ("c2 = 0", "c2 ≠ 0")] {
        get(zero).share(zero, 0.25);
        get(values).continuous(values, 0.0, 1.0);
    }
    // The grazing light turns about the normal, and the eye about the mirror direction, in
    // any direction: |cos| of a uniform angle has mean 2/π, an axis-bound one would be near 1.
    for what in [
        "grazing light's |cos azimuth|",
        "eye's |cos azimuth| about the mirror",
    ] {
        let v = &get(what).values;
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        assert!(
            (mean - 2.0 / std::f64::consts::PI).abs() <= MEAN_TOLERANCE,
            "{what}: mean {mean}, uniform 2/π"
        );
    }
    get("grazing offset 0").share("grazing offset 0", 0.20);
    get("log10 |grazing offset|").continuous("log10 |grazing offset|", -8.0 - 1e-6, -2.0 + 1e-6);
    get("grazing offset above the plane").share("grazing offset above the plane", 0.5);
    // Of the 20 %, those with |k| ≤ 1 count as within: 2/610 of them.
    get("a vector beyond 10^±1").share("a vector beyond 10^±1", 0.2 * (1.0 - 2.0 / 610.0));
    get("log10 |vector| within 10^±1").continuous("log10 |vector| within 10^±1", -1.0, 1.0);
    get("log10 |vector| beyond 10^±1").continuous("log10 |vector| beyond 10^±1", -305.0, 305.0);
    get("lights(8)").uniform("lights(8)", 0.0, 8.0);
    get("light(): distance from the origin").continuous(
        "light(): distance from the origin",
        0.5 - 1e-12,
        20.0 + 1e-12,
    );
    get("ν·tan²θ of the eye, highlight region").continuous(
        "ν·tan²θ of the eye, highlight region",
        0.0,
        4.0 + 1e-6,
    );
}

// ---------------------------------------------------------------------------------------
// The tolerance against the double-double reference.
// ---------------------------------------------------------------------------------------

/// The f64 descriptor of a drawn case, for the double-double reference (every value of `T`
/// converts to f64 exactly).
fn descriptor<T: Real>(case: &Case<T, 3>) -> support::Case {
    let sp = |s: phong::Spectrum<T, 3>| s.0.map(Real::to_f64);
    let m = case.material();
    support::Case {
        ambient: sp(case.ambient()),
        lights: case
            .lights()
            .iter()
            .map(|l| LightSpec {
                source: match *l.source() {
                    Source::Point {
                        position,
                        attenuation: a,
                    } => SourceSpec::Point {
                        position: v64(position),
                        c: [a.constant(), a.linear(), a.quadratic()].map(Real::to_f64),
                        opengl: a.falloff() == Falloff::OpenGl,
                    },
                    Source::Directional { towards_light } => SourceSpec::Directional {
                        towards: v64(towards_light),
                    },
                    _ => unimplemented!("a light kind this code does not know"),
                },
                intensity: sp(l.intensity()),
            })
            .collect(),
        material: MaterialSpec {
            ambient: sp(m.ambient()),
            diffuse: sp(m.diffuse()),
            specular: sp(m.specular()),
            shininess: m.shininess().to_f64(),
            blinn: m.specular_model() == phong::Specular::BlinnPhong,
        },
        point: v64(case.point()),
        normal: v64(case.normal()),
        eye: v64(case.eye()),
    }
}

/// The largest `|phong − exact| / tolerance` seen for one knob set, and where; and the
/// largest over well-posed cases only (no light within 10⁻³ of grazing, no short half vector:
/// where the tolerance is `ε·B` figures alone, not a whole switchable highlight), which says
/// how tight those figures are.
#[derive(Default)]
struct Tightness {
    worst: f64,
    at: String,
    well_posed: f64,
    checked: usize,
}

fn measure<T: Real, P: Power<T>, R: Normalizer<T>>(
    case: &Case<T, 3>,
    exact: &[Dd; 3],
    well_posed: bool,
    t: &mut Tightness,
) {
    let scene = case.scene();
    let shader = scene.shader(case.material()).power::<P>().normalizer::<R>();
    let (p, n, e) = (case.point(), case.normal(), case.eye());
    let out = shader.shade(p, n, e);
    let tol = shader.tolerance(p, n, e);
    for i in 0..3 {
        let diff = (Dd::from(out[i].to_f64()) - exact[i]).to_f64().abs();
        let ratio = if diff == 0.0 {
            0.0
        } else {
            diff / tol[i].to_f64()
        };
        t.checked += 1;
        if well_posed {
            t.well_posed = t.well_posed.max(ratio);
        }
        if ratio > t.worst {
            t.worst = ratio;
            t.at = format!(
                "band {i}: phong {:e}, exact {:e}, {case:?}",
                out[i].to_f64(),
                exact[i].to_f64()
            );
        }
    }
}

/// `Shader::bound` against the reference's `B`: the crate forms each light's distance in `T`
/// (1.5 ε, the table's `Vec3::length`; a factor ∝ 1/d² doubles that to 3 ε), its attenuation
/// factor in `T` (1.5 ε) and the rest in f64, and rounds `B` to `T` (½ ε): 5 ε, so 6 ε of `T`
/// relative, plus the subnormal spacing for factors that underflow.
fn bound_matches<T: Real>(case: &Case<T, 3>, exact: &[Dd; 3]) {
    let b = case.scene().shader(case.material()).bound(case.point());
    let eta = (T::MIN_POSITIVE * T::EPSILON).to_f64() * case.lights().len() as f64 * 4.0;
    for i in 0..3 {
        let (got, want) = (b[i].to_f64(), exact[i].to_f64());
        assert!(
            (got - want).abs() <= 6.0 * T::EPSILON.to_f64() * want + eta,
            "band {i}: Shader::bound {got:e}, reference {want:e} in {case:?}"
        );
    }
}

/// Cases per scalar for the tolerance check (10⁵ with `PHONG_FULL`, a tenth without).
const TOLERANCE_CASES: usize = 100_000;

/// The tolerance for every power strategy with every normaliser of the one list
/// (`testkit/src/knobs.rs`), on the same drawn cases.
fn tolerance_holds<T: Real>() {
    let mut r = runner();
    let cases = strategy::case::<T, 3>();
    let mut seen: Vec<(&'static str, Tightness)> = Vec::new();
    for _ in 0..support::samples(TOLERANCE_CASES) {
        let case = draw(&cases, &mut r);
        let d = descriptor(&case);
        let (exact, bound) = reference::shade::<T>(&d);
        bound_matches(&case, &bound);
        let well_posed = d.is_well_posed() && case.material().shininess() >= T::ONE;
        let mut k = 0;
        macro_rules! with_both {
            ($p:ty, $pname:expr, $r:ty, $rname:expr) => {
                if seen.len() == k {
                    seen.push((concat!($pname, " + ", $rname), Tightness::default()));
                }
                measure::<T, $p, $r>(&case, &exact, well_posed, &mut seen[k].1);
                k += 1;
            };
        }
        for_each_power_and_normalizer!(with_both);
        let _ = k; // the last increment is not read
    }
    for (name, t) in &seen {
        println!(
            "{} {name}: worst |phong − exact| = {:.3} × tolerance over {} bands, \
             {:.4} × where well-posed",
            core::any::type_name::<T>(),
            t.worst,
            t.checked,
            t.well_posed
        );
    }
    for (name, t) in &seen {
        assert!(
            t.worst <= 1.0,
            "{name}: tolerance exceeded ×{} at {}",
            t.worst,
            t.at
        );
    }
}

#[test]
fn tolerance_holds_against_the_reference_f32() {
    tolerance_holds::<f32>();
}

#[test]
fn tolerance_holds_against_the_reference_f64() {
    tolerance_holds::<f64>();
}

// ---------------------------------------------------------------------------------------
// `Shader::bound`, `tolerance` and `check` are the formulas their docs state.
// ---------------------------------------------------------------------------------------

/// A case's parts, for hand-built cases as well as drawn ones.
struct Parts<T> {
    ambient: Rgb<T>,
    lights: Vec<Light<T, 3>>,
    material: Material<T, 3>,
    point: Vec3<T>,
    normal: Vec3<T>,
    eye: Vec3<T>,
}

impl<T: Real> Parts<T> {
    fn of(case: &Case<T, 3>) -> Self {
        Self {
            ambient: case.ambient(),
            lights: case.lights().to_vec(),
            material: *case.material(),
            point: case.point(),
            normal: case.normal(),
            eye: case.eye(),
        }
    }
}

/// The page's highlight figure `H(ν)` as `Shader::tolerance` documents it: the row of the next
/// tabulated ν, beyond the last row grown like `√ν` (stable) or `ν` (naive).
fn highlight_figure(form: Highlight, nu: f64) -> f64 {
    let rows = [
        "ν = 1",
        "ν = 10",
        "ν = 100",
        "ν = 1000",
        "ν = 10000",
        "ν = 100000",
    ];
    let at = [1.0, 10.0, 100.0, 1e3, 1e4, 1e5];
    let figure = |key: &str| {
        let row = documented(key);
        match form {
            Highlight::Stable => row[0],
            Highlight::Naive => row[1].max(row[2]),
            _ => unimplemented!("a highlight form this code does not know"),
        }
    };
    match at.iter().position(|&a| nu <= a) {
        Some(i) => figure(rows[i]),
        None => {
            let grown = match form {
                Highlight::Stable => (nu / 1e5).sqrt(),
                Highlight::Naive => nu / 1e5,
                _ => unimplemented!("a highlight form this code does not know"),
            };
            figure(rows[5]) * grown
        }
    }
}

/// `(tolerance, B)` per band as the docs of `Shader::tolerance` and `Shader::bound` state them,
/// from the page's figures, `P::error`, `R::error` and the terms `on`, in f64.
fn stated<T: Real, P: Power<T>, R: Normalizer<T>>(c: &Parts<T>, on: Effects) -> [[f64; 3]; 2] {
    let eps = T::EPSILON.to_f64();
    let col = usize::from(eps < 1e-10); // the page's f32 or f64 column
    let figure = |key: &str| documented(key)[col];
    let k = (R::error() / (figure("`Vec3::normalize`") * eps)).max(1.0);
    let s = figure("`Scene::shade`, random scenes").max(figure("`Scene::shade`, hard cases"));
    let nu = c.material.shininess().to_f64();
    let used = |x: Rgb<T>, on: bool| x.0.map(|v| if on { v.to_f64() } else { 0.0 });
    let (ia, ra) = (
        used(c.ambient, true),
        used(c.material.ambient(), on.ambient),
    );
    let (rd, rw) = (
        used(c.material.diffuse(), on.diffuse),
        used(c.material.specular(), on.specular),
    );
    let mut bound: [f64; 3] = core::array::from_fn(|i| ia[i] * ra[i]);
    let (mut specular, mut switchable) = ([0.0; 3], [0.0; 3]);
    let n = c.normal.normalize_and_length().map(|(n, _)| v64(n));
    let v = c.point.direction_to(c.eye).map(|(v, _)| v64(v));
    // Within this of grazing the highlight may switch; for 0 < ν < 1 a cosine error of ε·k·S
    // becomes (ε·k·S)^ν.
    let grazing = 2.0 * k * eps * figure("`lambert`");
    let steep = if nu > 0.0 && nu < 1.0 {
        (eps * k * s).powf(nu)
    } else {
        0.0
    };
    for light in &c.lights {
        let (r, f) = match *light.source() {
            Source::Directional { towards_light } => (v64(towards_light), 1.0),
            Source::Point {
                position,
                attenuation,
            } => match c.point.direction_to(position) {
                None => continue, // a light at P adds nothing
                Some((r, d)) if on.attenuation => (v64(r), attenuation.factor(d).to_f64()),
                Some((r, _)) => (v64(r), 1.0),
            },
            _ => unimplemented!("a light kind this code does not know"),
        };
        let switch = match n {
            Some(n) if on.specular => {
                let cos = dot64(n, r);
                let half = v.is_some_and(|v| {
                    let h = [r[0] + v[0], r[1] + v[1], r[2] + v[2]];
                    c.material.specular_model() == Specular::BlinnPhong && support::len64(h) < 0.1
                });
                if cos.abs() <= grazing || half {
                    1.0
                } else if cos > 0.0 {
                    steep
                } else {
                    0.0
                }
            }
            _ => 0.0,
        };
        let il = used(light.intensity(), true);
        for i in 0..3 {
            bound[i] += f * il[i] * (rd[i] + rw[i]);
            specular[i] += f * il[i] * rw[i];
            switchable[i] += f * il[i] * rw[i] * switch;
        }
    }
    // The spacing of subnormals, 4 + 4L times.
    let tiny = (T::MIN_POSITIVE * T::EPSILON).to_f64() * (4.0 + 4.0 * c.lights.len() as f64);
    let finite = c.point.is_finite() && c.normal.is_finite() && c.eye.is_finite();
    if !finite {
        return [[tiny; 3], bound];
    }
    let geometry = eps * k * (s + highlight_figure(P::HIGHLIGHT, nu));
    let power = P::error(c.material.shininess());
    let tolerance =
        core::array::from_fn(|i| geometry * bound[i] + power * specular[i] + switchable[i] + tiny);
    [tolerance, bound]
}

/// The crate rounds its f64 figures to `T` (½ ε) after summing them in another order (at most
/// 64 lights, 2⁻⁵³ each, far below ε of f32 and within 2ε of f64 for the few terms of a band),
/// and the products of a light that underflow may round differently: 2ε relative and one
/// subnormal spacing.
fn same_figure<T: Real>(what: &str, got: T, want: f64) {
    let slack = 2.0 * T::EPSILON.to_f64() * want.abs() + (T::MIN_POSITIVE * T::EPSILON).to_f64();
    support::assert_close(what, got.to_f64(), want, slack);
}

fn compare<T: Real, P: Power<T>, R: Normalizer<T>, E: phong::Selection>(c: &Parts<T>, name: &str) {
    let scene = Scene::new(c.ambient, &c.lights).expect("a valid scene");
    let shader = scene
        .shader(&c.material)
        .power::<P>()
        .normalizer::<R>()
        .effects::<E>();
    let [tolerance, bound] = stated::<T, P, R>(c, shader.terms());
    let (got_t, got_b) = (
        shader.tolerance(c.point, c.normal, c.eye),
        shader.bound(c.point),
    );
    for i in 0..3 {
        same_figure(&format!("{name}: B[{i}]"), got_b[i], bound[i]);
        same_figure(&format!("{name}: tolerance[{i}]"), got_t[i], tolerance[i]);
    }
}

/// Every knob pair of the one list with the run-time selection and every compile-time set.
fn compare_everywhere<T: Real>(c: &Parts<T>, what: &str) {
    macro_rules! with_knobs {
        ($p:ty, $pname:expr, $r:ty, $rname:expr) => {
            macro_rules! with_set {
                ($e:ty, $ename:expr) => {
                    compare::<T, $p, $r, $e>(
                        c,
                        &format!("{what}, {} + {}, {}", $pname, $rname, $ename),
                    );
                };
            }
            for_each_effect_set!(with_set);
        };
    }
    for_each_power_and_normalizer!(with_knobs);
}

/// A unit vector in the plane of `n` and the x axis at the given cosine to `n` = +z.
fn at_cosine(cos: f64) -> [f64; 3] {
    [(1.0 - cos * cos).sqrt(), 0.0, cos]
}

/// Hand-built cases for the branches the drawn ones reach rarely or never: each cosine
/// against the grazing limit and one exactly at it, a short half vector under either model
/// and one exactly at its limit, ν in `(0, 1)` in front
/// and behind, ν beyond the last tabulated row, a light at the point, a dark scene (the
/// tolerance is the subnormal spacing alone), and non-finite geometry.
fn hand_cases<T: Real>() -> Vec<(String, Parts<T>)> {
    let v = |a: [f64; 3]| Vec3::new(T::from_f64(a[0]), T::from_f64(a[1]), T::from_f64(a[2]));
    let rgb = |a: f64, b: f64, c: f64| Rgb::from([a, b, c].map(T::from_f64));
    let sun = |towards: [f64; 3]| Light::directional(v(towards), rgb(1.0, 0.5, 2.0)).unwrap();
    let lamp = |at: [f64; 3], c: [f64; 3], opengl: bool| {
        let c = c.map(T::from_f64);
        let a = if opengl {
            phong::Attenuation::opengl(c[0], c[1], c[2])
        } else {
            phong::Attenuation::clamped(c[0], c[1], c[2])
        };
        Light::point(v(at), rgb(0.7, 1.5, 0.25), a.unwrap()).unwrap()
    };
    let material = |nu: f64, blinn: bool| {
        let m = Material::new(
            rgb(0.2, 0.4, 0.1),
            rgb(0.6, 0.3, 0.5),
            rgb(0.4, 0.9, 0.7),
            T::from_f64(nu),
        )
        .unwrap();
        if blinn {
            m.with_specular_model(Specular::BlinnPhong)
        } else {
            m
        }
    };
    let parts = |lights: Vec<Light<T, 3>>, m: Material<T, 3>, eye: [f64; 3]| Parts {
        ambient: rgb(0.3, 0.1, 0.6),
        lights,
        material: m,
        point: Vec3::ZERO,
        normal: v([0.0, 0.0, 2.0]),
        eye: v(eye),
    };
    let mirror = |r: [f64; 3]| [-r[0], -r[1], r[2]]; // about n = +z
    let front = at_cosine(0.6);
    let mut cases: Vec<(String, Parts<T>)> = [
        (
            "a directional light in front",
            parts(vec![sun(front)], material(40.0, false), mirror(front)),
        ),
        (
            "clamped and OpenGL lamps at f < 1, Blinn–Phong",
            parts(
                vec![
                    lamp([0.0, 0.0, 2.0], [1.0, 0.5, 0.25], false),
                    lamp([2.0, 0.0, 2.0], [0.5, 0.0, 0.5], true),
                ],
                material(10.0, true),
                [0.0, 1.0, 3.0],
            ),
        ),
        (
            "a light behind",
            parts(
                vec![sun(at_cosine(-0.3))],
                material(0.5, false),
                [0.0, 0.0, 1.0],
            ),
        ),
        (
            "ν in (0, 1), in front",
            parts(vec![sun(front)], material(0.5, false), mirror(front)),
        ),
        (
            "ν = 0",
            parts(vec![sun(front)], material(0.0, false), mirror(front)),
        ),
        (
            "a light in the tangent plane",
            parts(
                vec![sun(at_cosine(0.0))],
                material(40.0, false),
                [0.0, 0.0, 1.0],
            ),
        ),
        (
            "a light at the point and one in front",
            parts(
                vec![lamp([0.0, 0.0, 0.0], [1.0, 0.0, 1.0], false), sun(front)],
                material(40.0, false),
                mirror(front),
            ),
        ),
        (
            "Blinn–Phong with the eye opposite the light (short half vector)",
            parts(
                vec![sun(front)],
                material(40.0, true),
                [-front[0], 0.0, -front[2]],
            ),
        ),
        (
            "Phong with the eye opposite the light",
            parts(
                vec![sun(front)],
                material(40.0, false),
                [-front[0], 0.0, -front[2]],
            ),
        ),
        (
            "Blinn–Phong with the eye towards the light (long half vector)",
            parts(vec![sun(front)], material(40.0, true), front),
        ),
        (
            "a dark scene of three lights",
            Parts {
                ambient: Rgb::ZERO,
                lights: vec![sun(front), sun(front), sun(front)],
                material: Material::new(Rgb::ZERO, Rgb::ZERO, Rgb::ZERO, T::from_f64(40.0))
                    .unwrap(),
                point: Vec3::ZERO,
                normal: Vec3::Z,
                eye: Vec3::Z,
            },
        ),
    ]
    .into_iter()
    .map(|(n, c)| (n.to_string(), c))
    .collect();
    // Every tabulated ν, between two rows, and beyond the last.
    for nu in [1.0, 3.0, 10.0, 100.0, 1e3, 1e4, 5e4, 1e5, 4e5] {
        cases.push((
            format!("ν = {nu}"),
            parts(vec![sun(front)], material(nu, false), mirror(front)),
        ));
    }
    // Cosines at multiples of the grazing limit 2kε·lambert (k = 1 and FastInvSqrt's k).
    let eps = T::EPSILON.to_f64();
    let limit = 2.0 * eps * documented("`lambert`")[usize::from(eps < 1e-10)];
    let fast_k = <phong::FastInvSqrt as Normalizer<T>>::error()
        / (documented("`Vec3::normalize`")[usize::from(eps < 1e-10)] * eps);
    // At 1 × the limit for k = 1 the cosine *is* the limit (4ε, a power of two, and the
    // direction (1, 0, 4ε) is unit as stored): "within" includes it. For FastInvSqrt's k the
    // product is not exact, so no tie there.
    let stored = |light: Light<T, 3>| match *light.source() {
        Source::Directional { towards_light } => v64(towards_light),
        _ => unreachable!("a directional light"),
    };
    let tie = stored(sun(at_cosine(limit)));
    assert_eq!(
        dot64([0.0, 0.0, 1.0], tie),
        limit,
        "the grazing tie is exact"
    );
    let around: &[f64] = &[0.5, 0.9, 1.2, 1.6, 2.5];
    for (k, multiples) in [(1.0, &[0.5, 0.9, 1.0, 1.2, 1.6, 2.5][..]), (fast_k, around)] {
        for &m in multiples {
            let cos = m * k * limit;
            cases.push((
                format!("a light at cos {cos:e} ({m} × the grazing limit for k = {k})"),
                parts(
                    vec![sun(at_cosine(cos)), sun(at_cosine(-cos))],
                    material(40.0, false),
                    [0.0, 0.0, 1.0],
                ),
            ));
        }
    }
    // ‖r̂ + v̂‖ exactly at the half-vector limit 0.1 ("below" excludes it): a light and an eye
    // found by stepping from the analytic solution by ulps (f64 only: f32 directions are too
    // coarse for a sum whose length rounds to exactly 0.1).
    if let Some((towards, eye)) = half_vector_tie::<T>(|r| stored(sun(r))) {
        cases.push((
            "Blinn–Phong with ‖r̂ + v̂‖ exactly at the limit".to_string(),
            parts(vec![sun(towards)], material(40.0, true), eye),
        ));
    } else {
        assert!(eps > 1e-10, "an f64 eye at the half-vector limit exists");
    }
    // Non-finite geometry, one vector at a time.
    for (which, bad) in [("point", 0), ("normal", 1), ("eye", 2)] {
        for x in [f64::NAN, f64::INFINITY] {
            let mut c = parts(
                vec![sun(front), lamp([1.0, 1.0, 1.0], [1.0, 1.0, 0.0], false)],
                material(40.0, false),
                mirror(front),
            );
            let broken = Vec3::new(T::ONE, T::from_f64(x), T::ONE);
            match bad {
                0 => c.point = broken,
                1 => c.normal = broken,
                _ => c.eye = broken,
            }
            cases.push((format!("a {x} in the {which}"), c));
        }
    }
    cases
}

/// A light direction and an eye (the point at the origin) whose directions `r̂` and `v̂`, as
/// the crate stores and rounds them, put `‖r̂ + v̂‖` at exactly 0.1 in f64: for lights at
/// cosines 0.60, 0.61, … to +z, eyes within 60 ulps per coordinate of `−r̂` turned by
/// `2·asin(0.05)` about y. (One light's eyes give one crossing of 0.1, and the rounded lengths
/// there skip some values; about two lights in three have an eye.) `stored` is the unit
/// vector the crate stores for a light towards its argument.
fn half_vector_tie<T: Real>(stored: impl Fn([f64; 3]) -> [f64; 3]) -> Option<([f64; 3], [f64; 3])> {
    let turn = 2.0 * 0.05f64.asin();
    let (sin, cos) = turn.sin_cos();
    let step = |x: f64, ulps: i64| f64::from_bits((x.to_bits() as i64 + ulps) as u64);
    let near = |i: i64| (-60..60).map(move |j| (i, j));
    (0..10).find_map(|c| {
        let towards = at_cosine(0.6 + 0.01 * f64::from(c));
        let r = stored(towards);
        let start = [-(r[0] * cos + r[2] * sin), 0.0, -(r[2] * cos - r[0] * sin)];
        (-60..60).flat_map(near).find_map(|(i, j)| {
            let eye = [step(start[0], i), 0.0, step(start[2], j)];
            let e = Vec3::new(T::from_f64(eye[0]), T::ZERO, T::from_f64(eye[2]));
            let v = v64(Vec3::ZERO.direction_to(e)?.0);
            let h = [r[0] + v[0], r[1] + v[1], r[2] + v[2]];
            (support::len64(h) == 0.1).then_some((towards, eye))
        })
    })
}

/// Drawn cases per scalar for the formula check (every region, a few hundred of each).
const FORMULA_CASES: usize = 2_000;

fn tolerance_is_its_formula<T: Real>() {
    for (what, c) in hand_cases::<T>() {
        compare_everywhere(&c, &what);
    }
    let mut r = runner();
    let cases = strategy::case::<T, 3>();
    for i in 0..FORMULA_CASES {
        compare_everywhere(
            &Parts::of(&draw(&cases, &mut r)),
            &format!("drawn case {i}"),
        );
    }
}

#[test]
fn bound_and_tolerance_are_their_documented_formulas_f32() {
    tolerance_is_its_formula::<f32>();
}

#[test]
fn bound_and_tolerance_are_their_documented_formulas_f64() {
    tolerance_is_its_formula::<f64>();
}

/// `Shader::check` accepts a band within `their_error·ε·B + tolerance` of phong's value and
/// rejects one outside (or NaN), naming the first such band with the figures of its docs.
#[test]
fn check_accepts_within_both_tolerances_and_names_the_first_band_outside() {
    let lights = [
        Light::directional(Vec3::new(0.3, 0.0, 1.0), Rgb::from([1.0, 0.5, 2.0])).unwrap(),
        Light::point(
            Vec3::new(1.0, 1.0, 2.0),
            Rgb::from([0.5, 1.0, 0.25]),
            phong::Attenuation::clamped(1.0, 0.5, 0.25).unwrap(),
        )
        .unwrap(),
    ];
    let scene = Scene::new(Rgb::from([0.1, 0.2, 0.3]), &lights).unwrap();
    let m = Material::new(Rgb::splat(0.3), Rgb::splat(0.5), Rgb::splat(0.4), 40.0).unwrap();
    let shader = scene.shader(&m);
    let (p, n, e) = (
        Vec3::ZERO,
        Vec3::new(0.0, 0.0, 2.0),
        Vec3::new(-0.5, 0.1, 1.0),
    );
    let ours = shader.shade(p, n, e);
    let (tolerance, b) = (shader.tolerance(p, n, e), shader.bound(p));
    let their_error = 4.0;
    let unit = |i: usize| f64::EPSILON * b[i];
    let allowed = |i: usize| their_error * unit(i) + tolerance[i];
    // Band 1 off by `share` of what is allowed (band 2 by 3 times that when `both`).
    let off = |share: f64, both: bool| {
        let mut theirs = ours;
        theirs[1] += share * allowed(1);
        if both {
            theirs[2] -= 3.0 * share * allowed(2);
        }
        shader.check(p, n, e, theirs, their_error).map_err(Box::new)
    };
    assert!(shader.check(p, n, e, ours, 0.0).is_ok());
    assert!(off(0.98, false).is_ok(), "within both tolerances");
    assert!(off(-0.98, false).is_ok(), "within both tolerances, below");
    // Without their allowance, only phong's own tolerance is left.
    let mut theirs = ours;
    theirs[1] += 1.02 * tolerance[1];
    assert!(shader.check(p, n, e, theirs, 0.0).is_err());
    theirs[1] = ours[1] + 0.98 * tolerance[1];
    assert!(shader.check(p, n, e, theirs, 0.0).is_ok());
    let wrong = off(1.02, true).unwrap_err();
    let theirs = ours[1] + 1.02 * allowed(1);
    // The fields in units of ε·B, formed from the rounded f64 values: a few ulps.
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    assert_eq!(
        (wrong.band, wrong.phong, wrong.theirs, wrong.bound),
        (1, ours[1], theirs, b[1])
    );
    assert!(
        close(wrong.difference, (theirs - ours[1]).abs() / unit(1)),
        "{wrong:?}"
    );
    assert!(
        close(wrong.phong_error, tolerance[1] / unit(1)),
        "{wrong:?}"
    );
    assert_eq!(wrong.their_error, their_error);
    assert_eq!((wrong.point, wrong.normal, wrong.eye), (p, n, e));
    let said = wrong.to_string();
    assert!(said.starts_with("band 1 differs: phong "), "{said}");
    assert!(
        said.contains(&format!("by {:.3e} ε·B", wrong.difference)),
        "{said}"
    );
    // Band 2 alone is reported once band 1 agrees; a NaN never agrees.
    let mut theirs = ours;
    theirs[2] += 2.0 * allowed(2);
    assert_eq!(
        shader.check(p, n, e, theirs, their_error).unwrap_err().band,
        2
    );
    theirs[0] = f64::NAN;
    assert_eq!(
        shader.check(p, n, e, theirs, their_error).unwrap_err().band,
        0
    );
}
