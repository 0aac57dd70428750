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
    // Every term but the emission, which the material has not.
    assert_eq!(
        s.terms(),
        Effects::ALL
            .with_emission(false)
            .with_spot(false)
            .with_light_ambient(false)
    );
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

// ---------------------------------------------------------------------------------------
// One point that every light faces away from is its ambient part at once (the kernel's
// `unlit` test on the unnormalised vectors); near grazing the kernel decides. Either way the
// bits are the batch's.
// ---------------------------------------------------------------------------------------

/// Normals swept through grazing for a directional and a point light: the cosine `c` of the
/// normal with each light from `−2⁻⁴` to `+2⁻⁴` on a geometric grid of ratio `2^⅛` down to
/// `ε/4`, each with a random length and tilt about the light, so that the sweep crosses the
/// `unlit` margin (`4e + 8ε` of the normaliser, `e` its per-component error) and the sign
/// change of the kernel's own cosine. Every point is compared with `shade_batch` bit for bit;
/// both the points left unlit and the lit ones must occur (the sweep reaches both sides).
fn grazing_sweep<T: phong::Real, R: Normalizer<T>>() {
    let mut rng = Rng(0x6772_617a);
    let lights = [
        Light::directional(v::<T>([0.0, 0.0, 1.0]), sp([0.6, 0.5, 0.4])).unwrap(),
        Light::point(
            v::<T>([0.3, -0.2, 2.0]),
            sp([0.9, 0.8, 0.7]),
            phong::Attenuation::NONE,
        )
        .unwrap(),
    ];
    let ambient = [0.05, 0.04, 0.03];
    let scene = Scene::new(sp::<T>(ambient), &lights).unwrap();
    let material = Material::new(
        sp::<T>([1.0; 3]),
        sp([0.7, 0.6, 0.5]),
        sp([0.3; 3]),
        T::from_f64(24.0),
    )
    .unwrap();
    let shader = scene.shader(&material).normalizer::<R>();
    let eye = v::<T>([0.1, 0.2, 3.0]);
    let (mut points, mut normals) = (Vec::new(), Vec::new());
    let steps = ((2.0 - eps::<T>().log2() - 4.0) * 8.0) as i32; // 2⁻⁴ down to ε/4
    for (k, towards) in [[0.0, 0.0, 1.0], [0.3, -0.2, 2.0]].into_iter().enumerate() {
        for j in 0..steps {
            for sign in [-1.0, 1.0] {
                let c = sign * 2f64.powf(-4.0 - f64::from(j) / 8.0);
                let p = [rng.unit() * 0.1, rng.unit() * 0.1, 0.0];
                let l = unit64(if k == 0 { towards } else { sub64(towards, p) });
                // A unit vector perpendicular to l, turned by a random angle about it.
                let a = unit64([l[2], 0.0, -l[0]]);
                let b = [
                    l[1] * a[2] - l[2] * a[1],
                    l[2] * a[0] - l[0] * a[2],
                    l[0] * a[1] - l[1] * a[0],
                ];
                let t = rng.unit() * core::f64::consts::TAU;
                let s = (1.0 - c * c).sqrt();
                let length = 2f64.powf(rng.unit() * 8.0 - 4.0);
                let n: [f64; 3] = core::array::from_fn(|i| {
                    length * (c * l[i] + s * (t.cos() * a[i] + t.sin() * b[i]))
                });
                points.push(v::<T>(p));
                normals.push(v::<T>(n));
            }
        }
    }
    support::batch::batch_matches("grazing sweep", &shader, &points, &normals, eye).unwrap();
    let only_ambient = sp::<T>(ambient); // I_a·R_a with R_a = 1
    let unlit = points
        .iter()
        .zip(&normals)
        .filter(|&(&p, &n)| same_bits(shader.shade(p, n, eye), only_ambient))
        .count();
    assert!(
        unlit > 0 && unlit < points.len(),
        "{unlit} of {} unlit",
        points.len()
    );
}

#[test]
fn points_near_grazing_shade_as_in_a_batch() {
    grazing_sweep::<f32, phong::ExactSqrt>();
    grazing_sweep::<f32, phong::Reciprocal>();
    grazing_sweep::<f32, FastInvSqrt>();
    grazing_sweep::<f64, phong::ExactSqrt>();
    grazing_sweep::<f64, phong::Reciprocal>();
    grazing_sweep::<f64, FastInvSqrt>();
}
