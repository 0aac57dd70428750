//! phong as a downstream test suite uses it: a hand-written glam implementation of the model
//! (the formula of the benches' peer, extended to every light, attenuation and lobe the
//! strategies draw) is property-tested against phong with `phong::strategy::case` and
//! `Shader::check` — and the check is shown to fail, on a small shrunk case, for each of three
//! deliberately wrong implementations; each failure's message carries the whole case as code,
//! which reproduces it (read back from the message, and pasted into a test).

use phong_testkit as support;

use glam::Vec3 as G;
use phong::case::{Case, Region};
use phong::{ConeShape, Falloff, Source, Spectrum, Specular, Vec3, Viewer, strategy};
use proptest::prelude::*;
use proptest::test_runner::{TestCaseError, TestError, TestRunner};

/// What the implementation under test gets wrong, if anything.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Flaw {
    /// Nothing: the model as specified.
    None,
    /// Blinn's half vector `n·normalize(r + v)` in place of the mirror direction for Phong.
    HalfVector,
    /// The clamped attenuation without its `min(…, 1)` (OpenGL's formula for every light).
    NoMin,
    /// Specular light also from lights behind the surface (no `n·r > 0` test for it).
    BackFaceSpecular,
}

fn g(v: Vec3<f32>) -> G {
    G::new(v.x, v.y, v.z)
}

fn gs(s: Spectrum<f32, 3>) -> G {
    G::from(s.0)
}

/// The model in glam, as a user writes it: `normalize_or_zero`, an early `continue` when
/// unlit, std's `powf`.
fn peer(case: &Case<f32, 3>, flaw: Flaw) -> Spectrum<f32, 3> {
    let m = case.material();
    let p = g(case.point());
    let n = g(case.normal()).normalize_or_zero();
    // Towards the eye, or a viewer at infinity's direction (the crate docs' decision 19).
    let v = match case.eye() {
        Viewer::Local(e) => g(e) - p,
        Viewer::Infinite(d) => g(d),
    }
    .normalize_or_zero();
    let mut out = gs(m.emission()) + gs(case.ambient()) * gs(m.ambient());
    for light in case.lights() {
        let (r, f) = match *light.source() {
            Source::Directional { towards_light } => (g(towards_light), 1.0),
            Source::Point {
                position,
                attenuation: a,
            } => {
                let to = g(position) - p;
                let d = to.length();
                if d == 0.0 {
                    continue;
                }
                let f = 1.0 / (a.constant() + a.linear() * d + a.quadratic() * d * d);
                let clamp = a.falloff() == Falloff::Clamped && flaw != Flaw::NoMin;
                let f = if clamp { f.min(1.0) } else { f };
                // glTF's range window (decision 17), as its specification writes it.
                let w = a
                    .range()
                    .map_or(1.0, |r| (1.0 - (d / r).powi(4)).clamp(0.0, 1.0));
                (to / d, f * w)
            }
            _ => unimplemented!("a light kind this code does not know"),
        };
        // A spot light's cone (the crate docs' decision 16), as GL and glTF write it.
        let f = f * light.cone().map_or(1.0, |cone| {
            let c = -r.dot(g(cone.axis()));
            match *cone.shape() {
                ConeShape::Gl {
                    exponent,
                    cos_cutoff,
                    ..
                } if c >= cos_cutoff => c.clamp(0.0, 1.0).powf(exponent),
                ConeShape::Gl { .. } => 0.0,
                // glTF's sample code: `offset = −cos(outer)·scale`, `c·scale + offset`.
                ConeShape::Smooth {
                    scale, cos_outer, ..
                } => {
                    let t = (c * scale - cos_outer * scale).clamp(0.0, 1.0);
                    t * t
                }
                _ => unimplemented!("a cone this code does not know"),
            }
        });
        // OpenGL's light colours (the crate docs' decision 20): the light's ambient part
        // `att·spot·a_cl·a_cm` needs no cosine and no normal.
        out += f * gs(light.ambient_intensity()) * gs(m.ambient());
        let ndr = n.dot(r);
        if ndr <= 0.0 && flaw != Flaw::BackFaceSpecular {
            continue;
        }
        let mut reflected = gs(light.intensity()) * gs(m.diffuse()) * ndr.clamp(0.0, 1.0);
        if v != G::ZERO && n != G::ZERO {
            let blinn = m.specular_model() == Specular::BlinnPhong || flaw == Flaw::HalfVector;
            let cos = if blinn {
                n.dot((r + v).normalize_or_zero())
            } else {
                v.dot(2.0 * ndr * n - r)
            };
            reflected += gs(light.specular_intensity())
                * gs(m.specular())
                * cos.clamp(0.0, 1.0).powf(m.shininess());
        }
        out += f * reflected;
    }
    Spectrum(out.to_array())
}

/// The peer's own error bound, in units of `ε·B`, as its author would state it: 64 for the
/// sums, products and glam's `normalize` (two roundings per component), plus the naive
/// highlight's `≈ 4.5·ν` (phong's highlight table measures that growth for the same formula);
/// for `0 < ν < 1` the non-Lipschitz `x^ν` turns a cosine error of 64 ε into `(64 ε)^ν`; and
/// where a light is within 10⁻⁵ of grazing (its highlight switches on rounding) anything up
/// to `B`.
fn peer_error(case: &Case<f32, 3>) -> f64 {
    let eps = f64::from(f32::EPSILON);
    let nu = f64::from(case.material().shininess());
    let mut e = 64.0 + 4.5 * nu;
    if nu > 0.0 && nu < 1.0 {
        e += (64.0 * eps).powf(nu) / eps;
    }
    let n = g(case.normal()).normalize_or_zero();
    let mut grazing = false;
    for l in case.lights() {
        let r = match *l.source() {
            Source::Directional { towards_light } => g(towards_light),
            Source::Point { position, .. } => (g(position) - g(case.point())).normalize_or_zero(),
            _ => unimplemented!("a light kind this code does not know"),
        };
        grazing |= n.dot(r).abs() < 1e-5;
        // A range's window: a distance error of 64 ε becomes 4·64 ε in `1 − (d/r)⁴`, relative
        // to a window `w` that may be near 0 at the boundary.
        if let Source::Point {
            position,
            attenuation,
        } = *l.source()
            && let Some(range) = attenuation.range()
        {
            let t = f64::from((g(position) - g(case.point())).length() / range);
            e += 256.0 / (1.0 - t.powi(4)).max(1e-9);
        }
        // A cone: a cosine error of 64 ε becomes e·64 ε in `c^e` and 2·scale·64 ε in the smooth
        // `t²`; within 10⁻⁵ of OpenGL's cutoff the light may switch.
        if let Some(cone) = l.cone() {
            let c = -r.dot(g(cone.axis()));
            match *cone.shape() {
                ConeShape::Gl {
                    exponent,
                    cos_cutoff,
                    ..
                } => {
                    grazing |= (c - cos_cutoff).abs() < 1e-5;
                    e += 64.0 * f64::from(exponent);
                }
                ConeShape::Smooth { scale, .. } => e += 128.0 * f64::from(scale),
                _ => unimplemented!("a cone this code does not know"),
            }
        }
    }
    if grazing { 1.0 / eps } else { e }
}

/// One property-test case: the peer against phong.
fn compare(case: &Case<f32, 3>, flaw: Flaw) -> Result<(), TestCaseError> {
    // glam's `normalize_or_zero` squares the vector: at 10⁻²⁰ or 10²⁰ that underflows or
    // overflows f32, which phong's scaled normalisation avoids. Such a peer states its range.
    if case.region() == Region::Scale {
        return Err(TestCaseError::reject("outside the peer's range"));
    }
    let scene = case.scene();
    let shader = scene.shader(case.material());
    let theirs = peer(case, flaw);
    shader
        .check(
            case.point(),
            case.normal(),
            case.eye(),
            theirs,
            peer_error(case),
        )
        .map_err(|m| TestCaseError::fail(m.to_string()))
}

proptest! {
    #![proptest_config(support::config(2048))]

    /// The correct peer agrees with phong, within both tolerances, everywhere it is drawn.
    #[test]
    fn the_glam_peer_agrees_with_phong(case in strategy::case::<f32, 3>()) {
        compare(&case, Flaw::None)?;
    }
}

/// A wrong peer must fail within proptest's default 256 cases, and shrink to a small case:
/// one emitting light.
fn caught(flaw: Flaw) {
    let mut config = support::config(256);
    config.failure_persistence = None;
    // A case is 1024 words and each shrink step one run of a few µs: let it shrink fully.
    config.max_shrink_iters = 1 << 20;
    let mut runner = TestRunner::new(config);
    match runner.run(&strategy::case::<f32, 3>(), |case| compare(&case, flaw)) {
        Err(TestError::Fail(why, minimal)) => {
            println!("{flaw:?}: caught; shrunk to {minimal:?}\n  {why}");
            // Shrinking cannot move a light to an earlier slot, so others may remain, dark.
            let emitting = minimal
                .lights()
                .iter()
                .filter(|l| {
                    let colours = [l.intensity(), l.specular_intensity(), l.ambient_intensity()];
                    colours.iter().any(|c| !c.is_zero())
                })
                .count();
            assert!(
                emitting == 1,
                "{flaw:?}: the shrunk case still has {emitting} emitting lights"
            );
            assert!(why.message().contains("differs"), "{why}");
            // Readable: shrinking ends on simple fractions (multiples of 1/256), not on the
            // low end of a range plus 2⁻³² (an intensity of 4.656613e-10, B ≈ 10⁻¹⁹).
            let m = minimal.material();
            let simple = |x: f32| (x * 256.0).fract() == 0.0;
            let coefficients = [m.diffuse(), m.specular()]
                .into_iter()
                .chain(minimal.lights().iter().map(|l| l.intensity()));
            for s in coefficients {
                assert!(
                    s.0.iter().all(|&x| simple(x)),
                    "{flaw:?}: {s:?} in the shrunk case"
                );
            }
            let pasted = from_message(why.message());
            // The report writes the ambient term as the product I_a·R_a (as R_a under I_a = 1).
            let parts = |c: &Case<f32, 3>| {
                let m = c.material();
                let (p, n, e) = (c.point(), c.normal(), c.eye());
                let material = (m.diffuse(), m.specular(), m.shininess(), m.specular_model());
                (
                    c.ambient() * m.ambient(),
                    c.lights().to_vec(),
                    material,
                    p,
                    n,
                    e,
                )
            };
            assert_eq!(
                parts(&pasted),
                parts(&minimal),
                "the message holds the whole case, bit for bit"
            );
            let Err(TestCaseError::Fail(again)) = compare(&pasted, flaw) else {
                panic!("{flaw:?}: the case read back from the message passes");
            };
            assert_eq!(
                again.message(),
                why.message(),
                "the pasted case fails the same way"
            );
        }
        Err(other) => panic!("{flaw:?}: the run ended otherwise: {other}"),
        Ok(()) => panic!("{flaw:?}: the wrong peer passed 256 cases"),
    }
}

#[test]
fn a_half_vector_in_place_of_the_mirror_direction_is_caught() {
    caught(Flaw::HalfVector);
}

#[test]
fn attenuation_without_its_min_is_caught() {
    caught(Flaw::NoMin);
}

#[test]
fn specular_light_from_behind_is_caught() {
    caught(Flaw::BackFaceSpecular);
}

/// The numbers of `text` (Rust literals as the report prints them: `0.5`, `1e-9`,
/// `f32::NAN`, `-f32::INFINITY`), in order.
fn numbers(text: &str) -> Vec<f32> {
    text.split(|c: char| "()[], ;=".contains(c))
        .filter_map(|w| match w {
            "f32::NAN" => Some(f32::NAN),
            "f32::INFINITY" => Some(f32::INFINITY),
            "-f32::INFINITY" => Some(f32::NEG_INFINITY),
            _ => w.parse().ok(),
        })
        .collect()
}

/// `light` with the colours and the cone a report's light line `line` ends with, from its
/// numbers `x` after the light's own.
fn coned(line: &str, x: &[f32], light: phong::Light<f32, 3>) -> phong::Light<f32, 3> {
    use phong::Cone;
    let s = |b: &[f32]| Spectrum([b[0], b[1], b[2]]);
    let (light, x) = if line.contains(".with_colors(") {
        let colored = light.with_colors(s(&x[0..3]), s(&x[3..6]), s(&x[6..9]));
        (colored.unwrap(), &x[9..])
    } else {
        (light, x)
    };
    let axis = || Vec3::new(x[0], x[1], x[2]);
    if line.contains("Cone::gl(") {
        light.with_cone(Cone::gl(axis(), x[3], x[4]).unwrap())
    } else if line.contains("Cone::smooth(") {
        light.with_cone(Cone::smooth(axis(), x[3], x[4]).unwrap())
    } else {
        light
    }
}

/// The case of a `Mismatch` report, read back from its code lines as a user pasting it
/// would: the same constructors with the same numbers.
fn from_message(message: &str) -> Case<f32, 3> {
    use phong::{Attenuation, Light, Material};
    let s = |b: &[f32]| Spectrum([b[0], b[1], b[2]]);
    let v = |b: &[f32]| Vec3::new(b[0], b[1], b[2]);
    let line = |start: &str| {
        message
            .lines()
            .find(|l| l.trim_start().starts_with(start))
            .unwrap_or_else(|| panic!("no `{start}` line in {message}"))
    };
    let ambient = s(&numbers(line("let ambient")));
    let mut lights = Vec::new();
    for l in message.lines().map(str::trim_start) {
        let x = numbers(l);
        if l.starts_with("Light::from_source(Source::Directional") {
            let stored = Source::Directional {
                towards_light: v(&x[0..3]),
            };
            lights.push(coned(
                l,
                &x[6..],
                Light::from_source(stored, s(&x[3..6])).unwrap(),
            ));
        } else if l.starts_with("Light::point(") {
            let a = if l.contains("Attenuation::NONE") {
                Attenuation::NONE
            } else if l.contains("Attenuation::opengl(") {
                Attenuation::opengl(x[6], x[7], x[8]).unwrap()
            } else {
                Attenuation::clamped(x[6], x[7], x[8]).unwrap()
            };
            let ranged = l.contains(".with_range(");
            let a = if ranged {
                a.with_range(x[9]).unwrap()
            } else {
                a
            };
            let rest = if l.contains("Attenuation::NONE") {
                6
            } else {
                9 + usize::from(ranged)
            };
            lights.push(coned(
                l,
                &x[rest..],
                Light::point(v(&x[0..3]), s(&x[3..6]), a).unwrap(),
            ));
        }
    }
    let m = line("let material");
    let x = numbers(m);
    let mut material = Material::new(s(&x[0..3]), s(&x[3..6]), s(&x[6..9]), x[9]).unwrap();
    if m.contains("Specular::BlinnPhong") {
        material = material.with_specular_model(Specular::BlinnPhong);
    }
    let geometry = line("let (point, normal, eye)");
    let x = numbers(geometry);
    let eye = if geometry.contains("Viewer::Infinite(") {
        Viewer::Infinite(v(&x[6..9]))
    } else {
        Viewer::Local(v(&x[6..9]))
    };
    let case = Case::new(ambient, lights, material, v(&x[0..3]), v(&x[3..6]), eye);
    case.unwrap()
}

/// The first shrunk failure above (`Flaw::HalfVector`), pasted from its message as it
/// printed it: the wrong peer fails on it in the same band, the right one passes.
#[test]
fn a_pasted_report_reproduces_its_failure() -> Result<(), phong::Error> {
    use phong::{Attenuation, Light, Material};
    // Pasted from the report (`cargo test --test downstream caught -- --nocapture`).
    let ambient = Spectrum([0.0, 0.0, 0.0]);
    let lights = [Light::point(
        Vec3::new(0.0, 0.0, 0.5),
        Spectrum([0.0, 0.0, 1.0]),
        Attenuation::NONE,
    )?];
    let material = Material::new(
        Spectrum([0.0, 0.0, 0.0]),
        Spectrum([0.0, 0.0, 0.0]),
        Spectrum([0.0, 0.0, 0.5]),
        50.0,
    )?;
    let (point, normal, eye) = (
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(0.0, 0.0, 0.01),
        Vec3::new(0.09805807, 0.0, 0.49029034),
    );
    let case = Case::new(ambient, lights.to_vec(), material, point, normal, eye)?;
    let Err(TestCaseError::Fail(why)) = compare(&case, Flaw::HalfVector) else {
        panic!("the pasted case no longer fails");
    };
    let e = why.message();
    assert!(
        e.starts_with("band 2 differs: phong 0.18755841, theirs 0.39177123"),
        "{e}"
    );
    assert!(compare(&case, Flaw::None).is_ok());
    Ok(())
}
