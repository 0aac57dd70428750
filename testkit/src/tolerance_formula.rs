//! `Shader::bound`, `tolerance` and `check` are the formulas their docs state: on hand-built
//! cases for every branch (each cosine against the grazing limit and one exactly at it, the
//! half-vector limit, ν in `(0, 1)`, a light at the point, non-finite geometry) and on drawn
//! cases of every region. Shared by `tests/tolerance.rs` ([`compare_each`]) and
//! `tests/tolerance_matrix.rs` ([`compare_everywhere`], run when asked).

use crate::for_each_power_and_normalizer;
use crate::{documented, dot64, draw, runner, v64};
use phong::case::Case;
use phong::{
    Effects, Exact, ExactSqrt, FastInvSqrt, FromData, Highlight, Light, Material, Normalizer,
    Power, Real, Rgb, Scene, Source, Specular, Vec3, Viewer, strategy,
};

// ---------------------------------------------------------------------------------------
// `Shader::bound`, `tolerance` and `check` are the formulas their docs state.
// ---------------------------------------------------------------------------------------

/// A case's parts, for hand-built cases as well as drawn ones.
pub struct Parts<T> {
    ambient: Rgb<T>,
    lights: Vec<Light<T, 3>>,
    material: Material<T, 3>,
    point: Vec3<T>,
    normal: Vec3<T>,
    eye: Viewer<T>,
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
    let e = used(c.material.emission(), on.emission);
    let mut bound: [f64; 3] = core::array::from_fn(|i| e[i] + ia[i] * ra[i]);
    // The lights' ambient parts (decision 20) take `R_a` where their own term is on.
    let ra_lights = used(c.material.ambient(), on.light_ambient);
    let (mut specular, mut switchable, mut amplified) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    let (mut underflow, mut cones, mut windows) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    let window_error = window_error::<T>(k);
    let eta = (T::MIN_POSITIVE * T::EPSILON).to_f64();
    let n = c.normal.normalize_and_length().map(|(n, _)| v64(n));
    // Towards the eye, or a viewer at infinity's direction (decision 19).
    let v = match c.eye {
        Viewer::Local(e) => c.point.direction_to(e),
        Viewer::Infinite(d) => d.normalize_and_length(),
    }
    .map(|(v, _)| v64(v));
    // Within this of grazing the highlight may switch; for 0 < ν < 1 a cosine error of ε·k·S
    // becomes (ε·k·S)^ν.
    let grazing = 2.0 * k * eps * figure("`lambert`");
    let steep = if nu > 0.0 && nu < 1.0 {
        (eps * k * s).powf(nu)
    } else {
        0.0
    };
    for light in &c.lights {
        // `bare`: the attenuation without a range's window, where the light has a range (the
        // same coefficients and falloff, rebuilt without it).
        let (r, att, bare) = match *light.source() {
            Source::Directional { towards_light } => (v64(towards_light), 1.0, None),
            Source::Point {
                position,
                attenuation,
            } => match c.point.direction_to(position) {
                None => continue, // a light at P adds nothing
                Some((r, d)) if on.attenuation => {
                    let bare = attenuation
                        .range()
                        .map(|_| crate::without_range(attenuation).factor(d).to_f64());
                    (v64(r), attenuation.factor(d).to_f64(), bare)
                }
                Some((r, _)) => (v64(r), 1.0, None),
            },
            _ => unimplemented!("a light kind this code does not know"),
        };
        // The spot factor alone, where it is on (for the window's term W).
        let spot = match light.cone() {
            Some(cone) if on.spot => {
                let seen = light.reach(c.point).expect("reaches");
                cone.factor(-seen.direction.dot(cone.axis())).to_f64()
            }
            _ => 1.0,
        };
        // f = att·spot (decision 16), each where it is on: `reach` gives the product, and the
        // cone's `factor` of `T`'s cosine the spot factor alone, as the kernel finds it; the
        // cone's error K, of which the spot factor's own error `e_spot`.
        let (f, cone, e_spot) = match light.cone() {
            Some(cone) if on.spot => {
                let cos = -dot64(r, v64(cone.axis()));
                let seen = light.reach(c.point).expect("reaches");
                let spotted = if on.attenuation {
                    seen.factor
                } else {
                    cone.factor(-seen.direction.dot(cone.axis()))
                };
                let e = spot_error::<T>(cone, cos, grazing);
                (spotted.to_f64(), att * e, e)
            }
            _ => (att, 0.0, 0.0),
        };
        // W takes the spot factor at its largest, `min(spot + e_spot, 1)`.
        let window = bare.map_or(0.0, |bare| bare * (spot + e_spot).min(1.0) * window_error);
        // Blinn–Phong's half vector: its length, for the switch below 0.1 and the
        // amplification 2/‖r̂ + v̂‖ − 1 above.
        let blinn = c.material.specular_model() == Specular::BlinnPhong;
        let h = v
            .filter(|_| blinn)
            .map(|v| crate::len64([r[0] + v[0], r[1] + v[1], r[2] + v[2]]));
        let half = h.is_some_and(|h| h < 0.1);
        let extra = match h {
            Some(h) if h >= 0.1 => (2.0 / h - 1.0).max(0.0),
            _ => 0.0,
        };
        let switch = match n {
            Some(n) if on.specular => {
                let cos = dot64(n, r);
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
        // Decision 20's colours: the light's share `a·R_a + I·R_d + s·R_w` and its specular
        // part `s·R_w`.
        let (il, is, la) = (
            used(light.intensity(), true),
            used(light.specular_intensity(), true),
            used(light.ambient_intensity(), true),
        );
        for i in 0..3 {
            let spec = is[i] * rw[i];
            let share = la[i] * ra_lights[i] + il[i] * rd[i] + spec;
            bound[i] += f * share;
            specular[i] += f * spec;
            switchable[i] += f * spec * switch;
            amplified[i] += f * spec * extra;
            // (1 + f)·(1 + share) spacings of subnormals per light.
            underflow[i] += (1.0 + f) * (1.0 + share) * eta;
            cones[i] += share * cone;
            windows[i] += share * window;
        }
    }
    // The spacing of subnormals, 4 + 4L times.
    let tiny = eta * (4.0 + 4.0 * c.lights.len() as f64);
    let h = highlight_figure(P::HIGHLIGHT, nu);
    let geometry = eps * k * (s + h);
    let power = P::error(c.material.shininess());
    let tolerance = core::array::from_fn(|i| {
        geometry * bound[i]
            + eps * k * h * amplified[i]
            + power * specular[i]
            + switchable[i]
            + underflow[i]
            + cones[i]
            + windows[i]
            + tiny
    });
    [tolerance, bound]
}

/// A range window's absolute error `e_w` (decision 17) as `Shader::tolerance` documents it,
/// for the normaliser factor `k`: the window's figure, and four times a distance's relative
/// error `k·F_len + ½` ε (the difference vector's rounding and the normaliser's length).
pub fn window_error<T: Real>(k: f64) -> f64 {
    let col = usize::from(T::EPSILON.to_f64() < 1e-10); // the page's f32 or f64 column
    let figure = |key: &str| documented(key)[col];
    T::EPSILON.to_f64()
        * (figure("`Attenuation::window`") + 4.0 * (k * figure("`Vec3::length`") + 0.5))
}

/// The spot factor's absolute error `e_spot` as `Shader::tolerance` documents it, for a cone
/// seen at `cos = −r̂·â` where a computed cosine is off by at most `delta`: 1 within `delta` of
/// OpenGL's `cos(cutoff)`, 0 outside, `e·δ + e_Exact(e)` inside; for the smooth cone
/// `2·(scale·δ + 2ε·(|c·scale| + |offset|)) + ε`.
pub fn spot_error<T: Real>(cone: &phong::Cone<T>, cos: f64, delta: f64) -> f64 {
    let eps = T::EPSILON.to_f64();
    match *cone.shape() {
        phong::ConeShape::Gl {
            exponent,
            cos_cutoff,
            ..
        } => {
            let edge = cos_cutoff.to_f64();
            if (cos - edge).abs() <= delta {
                1.0
            } else if cos < edge {
                0.0
            } else {
                // c^e moves by e·δ for e ≥ 1; for 0 < e < 1 its slope e·c^(e−1) at the far
                // end of [c − δ, c], or Hölder's δ^e within 2δ of 0.
                let e = exponent.to_f64();
                let moved = if e >= 1.0 {
                    e * delta
                } else if e == 0.0 {
                    0.0
                } else if cos > 2.0 * delta {
                    e * delta * (cos - delta).powf(e - 1.0)
                } else {
                    delta.powf(e)
                };
                moved + <Exact as Power<T>>::error(exponent)
            }
        }
        phong::ConeShape::Smooth { scale, .. } => 2.0 * (scale.to_f64() * delta + eps) + eps,
        _ => unimplemented!("a cone shape this code does not know"),
    }
}

/// The crate rounds its f64 figures to `T` (½ ε; a tolerance upwards, at most 1.5 ε above)
/// after summing them in another order (at most 64 lights, 2⁻⁵³ each, far below ε of f32 and
/// within 2ε of f64 for the few terms of a band), its constant part `E + I_a·R_a` is summed in
/// `T` once per binding (½ ε more of `B`, which every figure scales), and the products of a
/// light that underflow may round differently: `B` within 2.5ε relative, a tolerance within
/// 3.5ε, and one subnormal spacing more each (two for a tolerance rounded up from a subnormal).
fn same_figure<T: Real>(what: &str, got: T, want: f64, rounding: f64, spacings: f64) {
    let spacing = (T::MIN_POSITIVE * T::EPSILON).to_f64();
    let slack = (2.0 + rounding) * T::EPSILON.to_f64() * want.abs() + spacings * spacing;
    crate::assert_close(what, got.to_f64(), want, slack);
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
        same_figure(&format!("{name}: B[{i}]"), got_b[i], bound[i], 0.5, 1.0);
        same_figure(
            &format!("{name}: tolerance[{i}]"),
            got_t[i],
            tolerance[i],
            1.5,
            2.0,
        );
    }
}

/// Every knob pair of the one list with the run-time selection and every compile-time set.
pub fn compare_everywhere<T: Real>(c: &Parts<T>, what: &str) {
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
            crate::for_each_effect_set!(with_set);
        };
    }
    for_each_power_and_normalizer!(with_knobs);
}

/// Each knob's every value with the others at their defaults: every power strategy with
/// `ExactSqrt` and the run-time selection, `FastInvSqrt` once, and every compile-time effect
/// set with `Exact` and `ExactSqrt`.
pub fn compare_each<T: Real>(c: &Parts<T>, what: &str) {
    macro_rules! with_power {
        ($p:ty, $pname:expr) => {
            compare::<T, $p, ExactSqrt, FromData>(
                c,
                &format!("{what}, {} + ExactSqrt, FromData", $pname),
            );
        };
    }
    crate::for_each_power!(with_power);
    compare::<T, Exact, FastInvSqrt, FromData>(
        c,
        &format!("{what}, Exact + FastInvSqrt, FromData"),
    );
    macro_rules! with_set {
        ($e:ty, $ename:expr) => {
            compare::<T, Exact, ExactSqrt, $e>(
                c,
                &format!("{what}, Exact + ExactSqrt, {}", $ename),
            );
        };
    }
    crate::for_each_compile_time_effect_set!(with_set);
}

/// A unit vector in the plane of `n` and the x axis at the given cosine to `n` = +z.
fn at_cosine(cos: f64) -> [f64; 3] {
    [(1.0 - cos * cos).sqrt(), 0.0, cos]
}

/// Hand-built cases for the branches the drawn ones reach rarely or never: each cosine
/// against the grazing limit and one exactly at it, a short half vector under either model
/// and one exactly at its limit, ν in `(0, 1)` in front
/// and behind, ν beyond the last tabulated row, a light at the point, a dark scene (the
/// tolerance is the subnormal spacings alone), and non-finite geometry (the terms it leaves,
/// decision 5).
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
        eye: Viewer::Local(v(eye)),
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
                eye: Viewer::Local(Vec3::Z),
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
                _ => c.eye = Viewer::Local(broken),
            }
            cases.push((format!("a {x} in the {which}"), c));
        }
    }
    // A viewer at infinity (decision 19): on the mirror direction (the whole highlight), off
    // it, and degenerate (zero, non-finite: no specular light).
    for (which, d) in [
        ("on the mirror direction", v(mirror(front))),
        ("off the mirror direction", v([0.3, -0.2, 1.0])),
        ("with a zero direction", Vec3::ZERO),
        (
            "with an infinite direction",
            Vec3::new(T::ONE, T::from_f64(f64::INFINITY), T::ONE),
        ),
        (
            "with a NaN direction",
            Vec3::new(T::ONE, T::from_f64(f64::NAN), T::ONE),
        ),
    ] {
        for blinn in [false, true] {
            let mut c = parts(
                vec![sun(front), lamp([1.0, 1.0, 1.0], [1.0, 1.0, 0.0], false)],
                material(40.0, blinn),
                mirror(front),
            );
            c.eye = Viewer::Infinite(d);
            cases.push((
                format!("a viewer at infinity {which}, Blinn–Phong {blinn}"),
                c,
            ));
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
            (crate::len64(h) == 0.1).then_some((towards, eye))
        })
    })
}

/// Drawn cases per scalar for the formula check (every region, a few hundred of each).
const FORMULA_CASES: usize = 2_000;

/// Every hand case and [`FORMULA_CASES`] drawn ones through `compare`: [`compare_everywhere`]
/// (every knob pair × every selection) or [`compare_each`] (each knob's every value, the others
/// at their defaults).
pub fn tolerance_is_its_formula<T: Real>(compare: fn(&Parts<T>, &str)) {
    for (what, c) in hand_cases::<T>() {
        compare(&c, &what);
    }
    let mut r = runner();
    let cases = strategy::case::<T, 3>();
    for i in 0..FORMULA_CASES {
        compare(
            &Parts::of(&draw(&cases, &mut r)),
            &format!("drawn case {i}"),
        );
    }
}
