//! The composed shader: every knob through the builder, and `shade_batch` bit-identical to
//! per-point `shade` for each strategy, normaliser, effect set, band count and scalar.
//!
//! The buffers mix ordinary points with the inputs that take the slow paths (zero, tiny, huge
//! and non-finite normals, the eye and a light at the point, huge coordinates), at every
//! position in a chunk and in the tail, so the per-lane redo is exercised too. Each knob's
//! every value is run here with the others at their defaults; every combination of them (84
//! shaders per band count and scalar) is `tests/batch_matrix.rs`, which runs when asked:
//! `cargo test --test batch_matrix`.

use phong_testkit as support;

use phong::{
    DiffuseOnly, DiffuseSpecular, Effects, Exact, FastInvSqrt, FromData, Full, IntegerPower, Light,
    Material, Normalizer, Power, Problem, Scene, Schlick, Selection, Shader, Spectrum, Vec3,
};
use support::batch::same_bits;
use support::*;

batch_properties!(single, f32, each_knob, default_knobs);
batch_properties!(double, f64, each_knob, default_knobs);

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
    let a = shade_all(&s.power::<Exact>().normalizer::<FastInvSqrt>(), &l);
    let b = shade_all(&s.normalizer::<FastInvSqrt>().power::<Exact>(), &l);
    assert_eq!(a, b);
    // Each knob is used: either alone differs from the default and from the pair.
    let default = shade_all(&s, &l);
    let power_only = shade_all(&s.power::<Exact>(), &l);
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
        Effects::NONE.with_diffuse(true)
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
