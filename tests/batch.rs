//! The composed shader: every knob through the builder, and `shade_batch` bit-identical to
//! per-point `shade` for every strategy, normaliser, effect set, band count and scalar.
//!
//! The buffers mix ordinary points with the inputs that take the slow paths (zero, tiny, huge
//! and non-finite normals, the eye and a light at the point, huge coordinates), at every
//! position in a chunk and in the tail, so the per-lane redo is exercised too.

mod support;

use phong::{
    AmbientOnly, DiffuseOnly, DiffuseSpecular, Effects, Exact, ExactSqrt, FastInvSqrt, FastPow,
    FromData, Full, IntegerPower, Light, Material, Naive, Normalizer, Power, Powf, Problem, Real,
    Scene, Schlick, Selection, Shader, Spectrum, Table, Terms, Vec3,
};
use proptest::prelude::*;
use support::*;

/// One input of a batch, as drawn: which kind, and three raw numbers for it.
#[derive(Clone, Debug)]
struct Input {
    kind: u8,
    a: [f64; 3],
    b: [f64; 3],
}

fn input() -> impl Strategy<Value = Input> {
    // Kind 0–5 ordinary (most of the buffer), 6–13 one special case each.
    (0u8..14, vec_in(5.0), vec_in(1.0)).prop_map(|(kind, a, b)| Input { kind, a, b })
}

/// `(point, normal)` for an input; the eye and the first light position are passed in so that
/// an input can sit exactly on them.
fn geometry<T: Real>(i: &Input, eye: [f64; 3], light: Option<[f64; 3]>) -> (Vec3<T>, Vec3<T>) {
    let (p, n) = (v::<T>(i.a), v::<T>(i.b));
    let scaled = |k: f64| v::<T>(i.b.map(|c| c * k));
    match i.kind {
        6 => (p, Vec3::ZERO),
        7 => (p, scaled(1e-30)), // squares underflow in f32: the scaled path
        8 => (p, scaled(1e200)), // overflow in f64, ∞ in f32: the scaled path or no normal
        9 => (p, Vec3::new(T::from_f64(f64::NAN), n.y, n.z)),
        10 => (v(eye), n),                   // the eye at the point
        11 => (light.map_or(p, v), n),       // a light at the point
        12 => (v(i.a.map(|c| c * 1e30)), n), // far away: huge distances
        13 => (Vec3::new(T::from_f64(f64::INFINITY), p.y, p.z), n),
        _ => (p, n),
    }
}

fn same_bits<T: Real, const N: usize>(a: Spectrum<T, N>, b: Spectrum<T, N>) -> bool {
    (0..N).all(|k| a[k].to_f64().to_bits() == b[k].to_f64().to_bits())
}

/// `shade_batch` against `shade`, bit for bit, for one shader.
fn batch_matches<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>(
    what: &str,
    shader: &Shader<'_, T, N, P, R, E>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: Vec3<T>,
) -> Result<(), TestCaseError> {
    let mut out = vec![Spectrum::splat(T::from_f64(-1.0)); points.len()];
    shader
        .shade_batch(points, normals, eye, &mut out)
        .map_err(|e| TestCaseError::fail(format!("{what}: {e}")))?;
    for (i, ((&p, &n), &o)) in points.iter().zip(normals).zip(&out).enumerate() {
        let one = shader.shade(p, n, eye);
        prop_assert!(
            same_bits(one, o),
            "{what}: point {i} of {}: shade {one:?} but shade_batch {o:?} (p = {p:?}, n = {n:?})",
            points.len()
        );
    }
    Ok(())
}

/// Every power strategy and normaliser with the selection `E`.
fn every_strategy<T: Real, const N: usize, E: Selection>(
    base: Shader<'_, T, N, Exact, ExactSqrt, E>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: Vec3<T>,
) -> Result<(), TestCaseError> {
    macro_rules! each {
        ($($name:literal: $p:ty),* $(,)?) => {$(
            batch_matches(concat!($name, " + ExactSqrt"), &base.power::<$p>(), points, normals, eye)?;
            batch_matches(
                concat!($name, " + FastInvSqrt"),
                &base.power::<$p>().normalizer::<FastInvSqrt>(),
                points,
                normals,
                eye,
            )?;
        )*};
    }
    each!(
        "Exact": Exact,
        "Naive<Exact>": Naive<Exact>,
        "FastPow": FastPow,
        "Schlick": Schlick,
        "IntegerPower": IntegerPower,
        "Table<64>": Table<64>,
        "Powf": Powf,
    );
    Ok(())
}

/// Every effect selection, each with every strategy.
fn every_knob<T: Real, const N: usize>(
    shader: Shader<'_, T, N>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: Vec3<T>,
) -> Result<(), TestCaseError> {
    every_strategy(shader, points, normals, eye)?; // FromData, the default
    every_strategy(shader.effects::<Full>(), points, normals, eye)?;
    every_strategy(shader.effects::<AmbientOnly>(), points, normals, eye)?;
    every_strategy(shader.effects::<DiffuseOnly>(), points, normals, eye)?;
    every_strategy(shader.effects::<DiffuseSpecular>(), points, normals, eye)?;
    every_strategy(
        shader.effects::<Terms<false, false, true, true>>(),
        points,
        normals,
        eye,
    )
}

/// The case's scene with `N` bands (band `k` takes the case's band `k mod 3`), shaded in a
/// batch of the drawn inputs.
fn batch_case<T: Real, const N: usize>(
    case: &Case,
    inputs: &[Input],
    blinn: bool,
) -> Result<(), TestCaseError> {
    let widen =
        |s: [f64; 3]| Spectrum::<T, N>::from(core::array::from_fn(|k| T::from_f64(s[k % 3])));
    let lights: Vec<Light<T, N>> = case
        .lights
        .iter()
        .map(|l| {
            let three = l.build::<T>();
            let i: [f64; 3] = sp64(three.intensity());
            match *three.source() {
                phong::Source::Point {
                    position,
                    attenuation,
                } => Light::point(position, widen(i), attenuation),
                phong::Source::Directional { towards_light } => {
                    Light::directional(towards_light, widen(i))
                }
            }
            .unwrap()
        })
        .collect();
    let Ok(scene) = Scene::new(widen(case.ambient), &lights) else {
        return Err(TestCaseError::reject("per-band light sum above the limit"));
    };
    let m3 = case.material.build::<T>();
    let model = if blinn {
        phong::Specular::BlinnPhong
    } else {
        m3.specular_model()
    };
    let m = Material::new(
        widen(sp64(m3.ambient())),
        widen(sp64(m3.diffuse())),
        widen(sp64(m3.specular())),
        m3.shininess(),
    )
    .unwrap()
    .with_specular_model(model);
    let first_light = case.lights.iter().find_map(|l| match l.source {
        SourceSpec::Point { position, .. } => Some(position),
        SourceSpec::Directional { .. } => None,
    });
    let (points, normals): (Vec<Vec3<T>>, Vec<Vec3<T>>) = inputs
        .iter()
        .map(|i| geometry::<T>(i, case.eye, first_light))
        .unzip();
    every_knob(scene.shader(&m), &points, &normals, v(case.eye))
}

macro_rules! batch_properties {
    ($module:ident, $t:ty) => {
        mod $module {
            use super::*;

            proptest! {
                #![proptest_config(config(64))]

                #[test]
                fn batch_is_per_point_rgb(case in case(), inputs in proptest::collection::vec(input(), 0..200), blinn in any::<bool>()) {
                    batch_case::<$t, 3>(&case, &inputs, blinn)?;
                }

                #[test]
                fn batch_is_per_point_mono_and_spectral(case in case(), inputs in proptest::collection::vec(input(), 0..140)) {
                    batch_case::<$t, 1>(&case, &inputs, false)?;
                    batch_case::<$t, 7>(&case, &inputs, true)?;
                }
            }
        }
    };
}

batch_properties!(single, f32);
batch_properties!(double, f64);

// ---------------------------------------------------------------------------------------
// The builder: each pair of knobs composes, in either order, and each knob is really used.
// ---------------------------------------------------------------------------------------

/// A lit scene with every term on (attenuated point light, ambient, Phong), and a spread of
/// points around the highlight.
struct Lit {
    lights: [Light<f32, 3>; 2],
    material: Material<f32, 3>,
    points: Vec<Vec3<f32>>,
    normals: Vec<Vec3<f32>>,
    eye: Vec3<f32>,
}

fn lit() -> Lit {
    let mut rng = Rng(0x6b6e_6f62);
    let points: Vec<Vec3<f32>> = (0..37).map(|_| v::<f32>(rng.vec_in(1.0))).collect();
    let normals = (0..37)
        .map(|_| {
            let [x, y, z] = rng.vec_in(0.3);
            v::<f32>([x, y, z + 1.0])
        })
        .collect();
    Lit {
        lights: [
            Light::point(
                Vec3::new(0.5, 1.0, 3.0),
                Spectrum::from([1.0, 0.9, 0.8]),
                phong::Attenuation::clamped(0.5, 0.2, 0.1).unwrap(),
            )
            .unwrap(),
            Light::directional(Vec3::new(-1.0, 0.5, 1.0), Spectrum::splat(0.3)).unwrap(),
        ],
        material: Material::new(
            Spectrum::splat(0.2),
            Spectrum::from([0.7, 0.3, 0.2]),
            Spectrum::splat(0.6),
            37.5,
        )
        .unwrap(),
        points,
        normals,
        eye: Vec3::new(0.2, -0.1, 4.0),
    }
}

fn shade_all<P: Power<f32>, R: Normalizer<f32>, E: Selection>(
    s: &Shader<'_, f32, 3, P, R, E>,
    l: &Lit,
) -> Vec<[u32; 3]> {
    let mut out = vec![Spectrum::ZERO; l.points.len()];
    s.shade_batch(&l.points, &l.normals, l.eye, &mut out)
        .unwrap();
    for (o, (&p, &n)) in out.iter().zip(l.points.iter().zip(&l.normals)) {
        assert!(same_bits(*o, s.shade(p, n, l.eye)));
    }
    out.iter().map(|o| o.0.map(f32::to_bits)).collect()
}

#[test]
fn power_and_normalizer_compose_in_either_order() {
    let l = lit();
    let scene = Scene::new(Spectrum::splat(0.1), &l.lights).unwrap();
    let s = scene.shader(&l.material);
    let a = shade_all(&s.power::<FastPow>().normalizer::<FastInvSqrt>(), &l);
    let b = shade_all(&s.normalizer::<FastInvSqrt>().power::<FastPow>(), &l);
    assert_eq!(a, b);
    // Each knob is used: either alone differs from the default and from the pair.
    let default = shade_all(&s, &l);
    let power_only = shade_all(&s.power::<FastPow>(), &l);
    let normalizer_only = shade_all(&s.normalizer::<FastInvSqrt>(), &l);
    assert_ne!(power_only, default);
    assert_ne!(normalizer_only, default);
    assert_ne!(a, power_only);
    assert_ne!(a, normalizer_only);
}

#[test]
fn power_and_effects_compose_in_either_order() {
    let l = lit();
    let scene = Scene::new(Spectrum::splat(0.1), &l.lights).unwrap();
    let s = scene.shader(&l.material);
    let a = shade_all(&s.power::<Schlick>().effects::<DiffuseSpecular>(), &l);
    let b = shade_all(&s.effects::<DiffuseSpecular>().power::<Schlick>(), &l);
    assert_eq!(a, b);
    // A set that contains the data's terms gives the run-time selection's bits, with any power.
    assert_eq!(
        shade_all(&s.power::<Schlick>().effects::<Full>(), &l),
        shade_all(&s.power::<Schlick>(), &l)
    );
    // The fixed set is used (no ambient, no attenuation) and so is the power.
    assert_ne!(a, shade_all(&s.power::<Schlick>(), &l));
    assert_ne!(a, shade_all(&s.effects::<DiffuseSpecular>(), &l));
}

#[test]
fn normalizer_and_effects_compose_in_either_order() {
    let l = lit();
    let scene = Scene::new(Spectrum::splat(0.1), &l.lights).unwrap();
    let s = scene.shader(&l.material);
    let a = shade_all(&s.normalizer::<FastInvSqrt>().effects::<DiffuseOnly>(), &l);
    let b = shade_all(&s.effects::<DiffuseOnly>().normalizer::<FastInvSqrt>(), &l);
    assert_eq!(a, b);
    assert_ne!(a, shade_all(&s.effects::<DiffuseOnly>(), &l));
    assert_ne!(a, shade_all(&s.normalizer::<FastInvSqrt>(), &l));
    // Back to the data's selection, from a fixed set.
    assert_eq!(
        shade_all(&s.effects::<DiffuseOnly>().effects::<FromData>(), &l),
        shade_all(&s, &l)
    );
}

#[test]
fn every_knob_at_once_in_any_order() {
    let l = lit();
    let scene = Scene::new(Spectrum::splat(0.1), &l.lights).unwrap();
    let s = scene.shader(&l.material);
    let a = shade_all(
        &s.effects::<Full>()
            .power::<IntegerPower>()
            .normalizer::<FastInvSqrt>(),
        &l,
    );
    let b = shade_all(
        &s.normalizer::<FastInvSqrt>()
            .power::<IntegerPower>()
            .effects::<Full>(),
        &l,
    );
    let c = shade_all(
        &s.power::<IntegerPower>()
            .effects::<Full>()
            .normalizer::<FastInvSqrt>(),
        &l,
    );
    assert_eq!(a, b);
    assert_eq!(a, c);
}

#[test]
fn terms_report_the_selection() {
    let l = lit();
    let scene = Scene::new(Spectrum::splat(0.1), &l.lights).unwrap();
    let s = scene.shader(&l.material);
    assert_eq!(s.terms(), Effects::ALL);
    assert_eq!(
        s.effects::<DiffuseOnly>().terms(),
        Effects {
            diffuse: true,
            ..Effects::NONE
        }
    );
    let dark = Scene::new(Spectrum::ZERO, &l.lights[..0]).unwrap();
    assert_eq!(dark.shader(&l.material).terms(), Effects::NONE);
}

#[test]
fn scene_shade_is_the_default_shader() {
    let l = lit();
    let scene = Scene::new(Spectrum::splat(0.1), &l.lights).unwrap();
    for (&p, &n) in l.points.iter().zip(&l.normals) {
        let a = scene.shade(&l.material, p, n, l.eye);
        assert!(same_bits(a, scene.shader(&l.material).shade(p, n, l.eye)));
    }
}

#[test]
fn mismatched_lengths_are_an_error_and_write_nothing() {
    let l = lit();
    let scene = Scene::new(Spectrum::splat(0.1), &l.lights).unwrap();
    let s = scene.shader(&l.material);
    let sentinel = Spectrum::splat(-7.0f32);
    for (np, nn, no) in [(37, 36, 37), (37, 37, 36), (36, 37, 37), (0, 1, 0)] {
        let mut out = vec![sentinel; no];
        let e = s
            .shade_batch(&l.points[..np], &l.normals[..nn], l.eye, &mut out)
            .unwrap_err();
        assert_eq!(
            e.problem(),
            Problem::LengthMismatch {
                points: np,
                normals: nn,
                out: no
            }
        );
        let text = e.to_string();
        assert!(
            text.contains(&format!("{np} points")) && text.contains(&format!("{nn} normals")),
            "{text}"
        );
        assert!(out.iter().all(|&o| o == sentinel), "nothing written");
    }
    let mut none: [Spectrum<f32, 3>; 0] = [];
    assert!(s.shade_batch(&[], &[], l.eye, &mut none).is_ok());
}
