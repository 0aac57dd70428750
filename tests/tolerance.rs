//! The test-reference kit: the proptest strategies draw only valid values and reach their
//! documented regions with the documented weights, `Shader::tolerance` holds against the
//! double-double reference on drawn cases (10⁴ per scalar, 10⁵ with `PHONG_FULL`) for each
//! power strategy and normaliser, and `Shader::bound`, `tolerance` and `check` are the
//! formulas their docs state for each knob. Every knob *pair* is `tests/tolerance_matrix.rs`
//! (`cargo test --test tolerance_matrix`).

use phong_testkit as support;
use phong_testkit::{tolerance_formula, tolerance_reference};

use phong::case::Region;
use phong::{Falloff, Light, Material, Real, Rgb, Scene, Source, Vec3, Viewer, strategy};
use support::{dot64, draw, runner, v64};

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
        .with_specular_model(m.specular_model())
        .with_emission(m.emission())
        .expect("drawn emission is valid");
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
        let eye = match case.eye() {
            Viewer::Local(e) | Viewer::Infinite(e) => e,
        };
        assert!(case.point().is_finite() && case.normal().is_finite() && eye.is_finite());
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

/// A mean within 2 % of its range's width: every checked statistic has at least 3500
/// samples, whose mean has a standard error of at most 0.29·w/√3500 = 0.0049·w for a uniform
/// draw of width w, so 2 % is over four of them (the draws are seeded: the figures are the
/// same on every run). Moving an end of a documented range by a tenth of its width moves the
/// mean by 5 %.
const MEAN_TOLERANCE: f64 = 0.02;

/// A share within 3 % of the quarter a uniform draw puts in its range's first quarter: with
/// at least 3500 samples the share's standard deviation is at most √(¼·¾/3500) = 0.73 %, so
/// 3 % is over four of them.
const QUARTILE_TOLERANCE: f64 = 0.03;

/// Samples a statistic needs (see [`MEAN_TOLERANCE`]). The rarest statistic, ν in `(0, 1)`,
/// has 4 % of the draws (5 % of the 80 % outside the highlight region): 4000 expected of 10⁵,
/// with a standard deviation of 62, so 3500 is eight of them below.
const MIN_SAMPLES: usize = 3_500;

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
        // The vector towards the viewer: to the eye, or a viewer at infinity's direction.
        let (p, n) = (v64(case.point()), v64(case.normal()));
        let to_eye = match case.eye() {
            Viewer::Local(e) => {
                let e = v64(e);
                [e[0] - p[0], e[1] - p[1], e[2] - p[2]]
            }
            Viewer::Infinite(d) => v64(d),
        };
        if region != Region::ManyLights {
            // Drawn last: a case of many lights may run out of words before it.
            s.flag(
                "a viewer at infinity",
                matches!(case.eye(), Viewer::Infinite(_)),
            );
        }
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
        // Emission: drawn for 30 % of the cases, then all zero for 10 % of those.
        s.flag("the case's material emits", !m.emission().is_zero());
        if !m.emission().is_zero() {
            for &x in &m.emission().0 {
                s.add("E bands", x);
            }
        }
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
            // OpenGL's colours (decision 20), drawn last: a case of many lights may run out
            // of words before them.
            let (a, sp) = (l.ambient_intensity(), l.specular_intensity());
            let apart = !a.is_zero() || sp != l.intensity();
            if region != Region::ManyLights {
                s.flag("a light's colours apart", apart);
                if apart {
                    spectrum_sample(&mut s, "a_cl all zero", "a_cl bands", a);
                    spectrum_sample(&mut s, "s_cl all zero", "s_cl bands", sp);
                }
            }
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
                let v = to_eye;
                assert!(dot64(v, mirror) > 0.0, "the eye is on the mirror side");
                let tan = norm(cross(v, mirror)) / dot64(v, mirror);
                s.add("ν·tan²θ of the eye, highlight region", nu * tan * tan);
                s.add("eye's |cos azimuth| about the mirror", azimuth(v, mirror));
            }
        }
    }
    // The strategies for single values draw from the same generator.
    let (vectors, lights) = (strategy::vector::<f64>(), strategy::lights::<f64, 3>(8));
    let materials = strategy::material::<f64, 3>();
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
        s.flag(
            "material() emits",
            !draw(&materials, &mut r).emission().is_zero(),
        );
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
    get("a viewer at infinity").share("a viewer at infinity", 0.1);
    // Colours are apart unless both drawn spectra are zero and the intensity too (then the
    // light is the lecture's): 0.2·(1 − 0.1·0.1·0.1).
    get("a light's colours apart").share("a light's colours apart", 0.2 * (1.0 - 1e-3));
    for (zero, bands, hi) in [
        ("a_cl all zero", "a_cl bands", 0.5),
        ("s_cl all zero", "s_cl bands", 2.0),
    ] {
        get(zero).share(zero, 0.10);
        get(bands).continuous(bands, 0.0, hi);
    }
    for what in ["the case's material emits", "material() emits"] {
        get(what).share(what, 0.3 * 0.9);
    }
    get("E bands").continuous("E bands", 0.0, 1.0);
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
    assert_eq!(
        (wrong.point, wrong.normal, wrong.eye),
        (p, n, Viewer::Local(e))
    );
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

#[test]
fn bound_and_tolerance_are_their_documented_formulas_f32() {
    tolerance_formula::tolerance_is_its_formula::<f32>(tolerance_formula::compare_each);
}

#[test]
fn bound_and_tolerance_are_their_documented_formulas_f64() {
    tolerance_formula::tolerance_is_its_formula::<f64>(tolerance_formula::compare_each);
}

#[test]
fn tolerance_holds_against_the_reference_f32() {
    tolerance_reference::tolerance_holds::<f32>(false);
}

#[test]
fn tolerance_holds_against_the_reference_f64() {
    tolerance_reference::tolerance_holds::<f64>(false);
}

/// The shade fuzzer's case of 2026-12-22 (`docs/fuzzing.md`), f32: a light at ~10¹⁸ whose
/// inverse-square factor `1/(c2·d²)` ≈ 6.5·10⁻⁴² is subnormal, so it carries an absolute error of
/// up to half a subnormal spacing, which `I·R_d` ≈ 1.5·10³¹ then multiplies; and a NaN eye,
/// which removes the specular term but leaves the diffuse one (decision 5). `eye` is the fuzzer's
/// NaN eye or a finite one.
fn underflowing_factor_case(eye: Vec3<f32>) -> phong::case::Case<f32, 3> {
    let lights = vec![
        Light::point(
            Vec3::new(9.96938e17, 9.96938e17, 9.969_389_4e17),
            Rgb::from([3.894_289e15, 1.463_751_3e13, 9.668_735e-35]),
            phong::Attenuation::clamped(0.0, 0.0, 51_015.277).unwrap(),
        )
        .unwrap(),
        Light::directional(
            Vec3::new(0.577_302_75, 0.577_445_4, 0.577_302_75),
            Rgb::from([8.863_832e12, 1.221_424e-38, 1e-44]),
        )
        .unwrap(),
    ];
    let material = Material::new(
        Rgb::from([51_015.004, 51_015.277, 199.278_43]),
        Rgb::from([51_015.277, 9.965_509_5e17, 9.96938e17]),
        Rgb::from([51_015.363, 51_015.277, 51_015.277]),
        51_015.277,
    )
    .unwrap()
    .with_specular_model(phong::Specular::BlinnPhong);
    let p = Vec3::splat(51_015.277_f32);
    let ambient = Rgb::from([51_015.277, 3.655_124_8e-38, 2.374_469_7e-38]);
    phong::case::Case::new(ambient, lights, material, p, p, eye).unwrap()
}

/// `Shader::tolerance` holds against the double-double reference on the fuzzer's case, with the
/// default normaliser and with `FastInvSqrt`, for its NaN eye and for finite ones; and the
/// repository's bound rule (decision 9) holds for `FastInvSqrt` there, the finding itself.
#[test]
fn a_subnormal_attenuation_factor_is_within_the_tolerance() {
    use phong::{Exact, FastInvSqrt};
    let eyes = [
        Vec3::new(-2.645_178_1e38, f32::NAN, 2.305_842_9e18),
        Vec3::new(0.0, 0.0, 1e6),
        Vec3::new(9.96938e17, 9.96938e17, 9.969_389_4e17),
    ];
    for eye in eyes {
        let case = underflowing_factor_case(eye);
        let (exact, bound) =
            support::reference::shade::<f32>(&tolerance_reference::descriptor(&case));
        tolerance_reference::bound_matches(&case, &bound);
        let scene = case.scene();
        let shader = scene.shader(case.material());
        let (p, n) = (case.point(), case.normal());
        let within = |what: &str, out: Rgb<f32>, tol: Rgb<f32>| {
            for i in 0..3 {
                let diff = (f64::from(out[i]) - exact[i].to_f64()).abs();
                assert!(
                    diff <= f64::from(tol[i]),
                    "{what}, eye {eye:?}: band {i} is {:e}, exact {:e}, tolerance {:e}",
                    out[i],
                    exact[i].to_f64(),
                    tol[i]
                );
            }
        };
        within(
            "ExactSqrt",
            shader.shade(p, n, eye),
            shader.tolerance(p, n, eye),
        );
        let fast = shader.power::<Exact>().normalizer::<FastInvSqrt>();
        within(
            "FastInvSqrt",
            fast.shade(p, n, eye),
            fast.tolerance(p, n, eye),
        );
        let slack = 8.0 * <FastInvSqrt as phong::Normalizer<f32>>::error();
        support::check_bound(
            "FastInvSqrt",
            fast.shade(p, n, eye),
            shader.bound(p),
            case.lights(),
            case.material(),
            slack,
        );
    }
}

/// The `reference` fuzz target's finding (2026-12-23, b9ef796): an OpenGL spot light with
/// cutoff 0 (`cos = 1`, lit only on its axis) and a point just off the axis, which f64 finds
/// inside the cone and f32 outside, so the f32 result is 0 and the f64 one the whole term
/// `I·R_w` (ν = 0; the cone's edge is decision 16's switchable share). The f32 tolerance is
/// that term computed in f64 and was rounded to nearest f32, half a spacing *below* it, so
/// f32's value was outside f32's plus f64's tolerance by 7·10⁻⁹. `Shader::tolerance` now
/// rounds up. The input is the fuzzer's bytes through `Case::arbitrary`, checked as the target
/// checks it.
#[test]
fn a_tolerance_in_t_is_never_below_its_f64_figure() {
    use arbitrary::Arbitrary;
    let bytes = [
        205, 205, 204, 204, 76, 138, 138, 10, 129, 170, 239, 129, 129, 129, 138, 138, 53, 51, 51,
        179, 138, 129, 0, 0, 0, 0, 10, 239, 168, 168, 168, 168, 168, 168, 168, 168, 168, 168, 168,
        168, 168, 168, 168, 129, 129, 129, 138, 138, 49, 129, 109, 239, 10, 196, 255, 255, 255,
        255, 255, 255, 255, 42, 35, 255, 255, 255, 48, 255, 129, 193, 129, 138, 138, 10, 129, 138,
        129, 0, 0, 0, 192, 192, 192, 192, 192, 192, 192, 192, 192, 0, 58, 255, 255, 255, 42, 35,
        255, 255, 255, 48, 255, 72, 193, 129, 138, 138, 10, 129, 138, 129, 0, 0, 0, 0, 0, 0, 0, 0,
        0, 0, 0, 0, 0, 0, 0, 0, 255, 255, 255, 255, 129, 129, 129, 129, 129, 129, 129, 129, 129,
        122, 204, 204, 76, 138, 138, 10, 129, 170, 239, 129, 128, 129, 138, 138, 138, 10, 129, 138,
        129, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 255, 255, 255, 255, 129, 129, 129,
        129, 129, 129, 129, 129, 129, 122, 129,
    ];
    let case = phong::case::Case::<f32, 3>::arbitrary(&mut arbitrary::Unstructured::new(&bytes))
        .expect("the fuzzer's input decodes");
    let (out, near) = f32_within_f64(&case);
    // The case as found: the cone's edge switches band 0 between 0 and its whole term.
    assert_eq!(out[0], 0.0, "{case:?}");
    assert!(near[0] > 0.2, "{case:?}");
}

/// A `reference` fuzz finding (2026-12-24, `tests/data/reference-range-cone.bin`): a point at a
/// range's boundary and at the edge of an OpenGL cone of cutoff 0, far out (10²⁵), dark in f32
/// (beyond the range and outside the cone) and lit in f64 (inside both, the window about 10⁻⁷).
/// The tolerance's cone term `K` had the f32 window's 0 and its window term `W` the f32 spot
/// factor's 0; `W` now takes the spot factor at its largest (`min(spot + e_spot, 1)`). Fails
/// with `W` as it was (checked).
#[test]
fn a_switched_cone_and_a_range_boundary_together_stay_within_the_tolerance() {
    use arbitrary::Arbitrary;
    let bytes = include_bytes!("data/reference-range-cone.bin");
    let case = phong::case::Case::<f32, 3>::arbitrary(&mut arbitrary::Unstructured::new(bytes))
        .expect("the fuzzer's input decodes");
    let (out, near) = f32_within_f64(&case);
    assert_eq!(out[0], 0.0, "{case:?}");
    assert!(near[0] > 0.0 && near[0] < 1e-6, "{case:?}");
}

/// The `reference` fuzz target's check: `case` in f32 within f32's plus f64's tolerance of the
/// same values in f64; returns both results.
fn f32_within_f64(
    case: &phong::case::Case<f32, 3>,
) -> (phong::Spectrum<f32, 3>, phong::Spectrum<f64, 3>) {
    let m64 = Material::<f64, 3>::from(*case.material());
    let lights64: Vec<Light<f64, 3>> = case.lights().iter().map(|&l| l.into()).collect();
    let scene64 = Scene::new(case.ambient().into(), &lights64).unwrap();
    let (p, n, e) = (case.point(), case.normal(), case.eye());
    let exact = scene64.shader(&m64);
    let (p64, n64, e64): (Vec3<f64>, Vec3<f64>, Viewer<f64>) = (p.into(), n.into(), e.into());
    let (near, tol64) = (exact.shade(p64, n64, e64), exact.tolerance(p64, n64, e64));
    let scene = case.scene();
    let shader = scene.shader(case.material());
    let (out, tol) = (shader.shade(p, n, e), shader.tolerance(p, n, e));
    for i in 0..3 {
        let d = (f64::from(out[i]) - near[i]).abs();
        assert!(
            d <= f64::from(tol[i]) + tol64[i],
            "band {i}: f32 {} vs f64 {}: {d:e} > {:e} + {:e} in {case:?}",
            out[i],
            near[i],
            tol[i],
            tol64[i]
        );
    }
    (out, near)
}
