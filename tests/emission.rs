//! Decision 15: a material's emission `E` is added unchanged, once, as its own term, by every
//! path (one point, a batch, the light sums, each effect selection).

use phong::{
    AmbientOnly, Coefficients, DiffuseSpecular, EffectSet, Effects, Full, Light, Material, Rgb,
    Scene, Spectrum, Terms, Vec3,
};

fn scene_parts() -> ([Light<f32, 3>; 1], Material<f32, 3>) {
    let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::splat(1.0)).unwrap()];
    let m = Material::new(
        Rgb::splat(0.5),
        Rgb::from([0.5, 0.25, 0.0]),
        Rgb::splat(0.5),
        8.0,
    )
    .unwrap();
    (lights, m)
}

/// `E` chosen so that every sum below is exact in f32 (multiples of 2⁻⁸ well below 1): then
/// "added unchanged" can be asserted bit for bit.
const E: [f32; 3] = [0.25, 0.0, 0.5];

#[test]
fn emission_is_its_own_term_and_settled_from_the_data() {
    let (lights, m) = scene_parts();
    let scene = Scene::new(Rgb::splat(0.25), &lights).unwrap();
    assert!(!scene.effects(&m).emission);
    let lamp = m.with_emission(Rgb::from(E)).unwrap();
    assert!(scene.effects(&lamp).emission);
    // A zero emission is no emission: the same term set and the same bits.
    let zero = m.with_emission(Spectrum::ZERO).unwrap();
    assert_eq!(zero, m);
    const { assert!(Full::EFFECTS.emission && !AmbientOnly::EFFECTS.emission) };
    const { assert!(!Terms::<true, true, true, true>::EFFECTS.emission) };
    assert!(Effects::ALL.contains(Effects::NONE.with_emission(true)));
    assert!(!Effects::ALL.with_emission(false).contains(Effects::ALL));
}

#[test]
fn emission_is_added_unchanged_by_every_selection_that_names_it() {
    let (lights, m) = scene_parts();
    let scene = Scene::new(Rgb::splat(0.25), &lights).unwrap();
    let lamp = m.with_emission(Rgb::from(E)).unwrap();
    let (p, eye) = (Vec3::ZERO, Vec3::new(0.0, -3.0, 4.0));
    for normal in [Vec3::Z, -Vec3::Z, Vec3::ZERO, Vec3::new(f32::NAN, 0.0, 1.0)] {
        let plain = scene.shade(&m, p, normal, eye);
        let lit = scene.shade(&lamp, p, normal, eye);
        // E + I_a·R_a is exact here (0.125 + E), and the one light's contribution x is
        // computed alike in both: `lit` = fl(0.125 + E + x), one rounding; `plain + E` =
        // fl(fl(0.125 + x) + E), two. Every value is below 2, where half an ulp is at most
        // ε/2: they are within 3·ε/2 of each other.
        for b in 0..3 {
            let want = plain[b] + E[b];
            let within = 1.5 * f32::EPSILON;
            assert!(
                (lit[b] - want).abs() <= within,
                "band {b}, n {normal:?}: {lit:?}"
            );
        }
        let shader = scene.shader(&lamp);
        assert_eq!(shader.effects::<Full>().shade(p, normal, eye), lit);
        assert_eq!(
            shader
                .effects::<Terms<true, true, true, false, true>>()
                .shade(p, normal, eye),
            lit
        );
        // Left out: the selections without the fifth flag give the lecture's value.
        assert_eq!(
            shader
                .effects::<Terms<true, true, true, false>>()
                .shade(p, normal, eye),
            plain
        );
        assert_eq!(
            shader.effects::<AmbientOnly>().shade(p, normal, eye),
            Rgb::splat(0.125)
        );
        // Only E.
        type EmissionOnly = Terms<false, false, false, false, true>;
        assert_eq!(
            shader.effects::<EmissionOnly>().shade(p, normal, eye),
            Rgb::from(E)
        );
        // Back to the data's own selection after a compile-time one.
        let round = shader
            .effects::<DiffuseSpecular>()
            .effects::<phong::FromData>();
        assert_eq!(round.shade(p, normal, eye), lit);
    }
}

#[test]
fn emission_is_in_the_bound_the_batch_and_the_light_sums() {
    let (lights, m) = scene_parts();
    let scene = Scene::new(Rgb::splat(0.25), &lights).unwrap();
    let lamp = m.with_emission(Rgb::from(E)).unwrap();
    let shader = scene.shader(&lamp);
    let plain = scene.shader(&m);
    for (b, e) in E.iter().enumerate() {
        assert_eq!(shader.bound(Vec3::ZERO)[b], plain.bound(Vec3::ZERO)[b] + e);
    }
    let points: Vec<_> = (0..100)
        .map(|i| Vec3::new(i as f32 * 0.1, 0.0, 0.0))
        .collect();
    let normals: Vec<_> = (0..100)
        .map(|i| {
            if i % 3 == 0 {
                -Vec3::Z
            } else {
                Vec3::new(0.0, (i as f32).sin(), 1.0)
            }
        })
        .collect();
    let eye = Vec3::new(1.0, -2.0, 5.0);
    let mut out = vec![Spectrum::ZERO; 100];
    shader
        .shade_batch(&points, &normals, eye, &mut out)
        .unwrap();
    for i in 0..100 {
        assert_eq!(
            out[i],
            shader.shade(points[i], normals[i], eye),
            "point {i}"
        );
        // The sums hold no emission; apply with the material's coefficients adds it.
        let sums = shader.light_sums(points[i], normals[i], eye);
        assert_eq!(sums, plain.light_sums(points[i], normals[i], eye));
        let applied = sums.apply(&Coefficients::of(&lamp));
        let bound = shader.bound(points[i]);
        for b in 0..3 {
            // The documented relation: `apply` within its precision-table figure (20 ε·B) of
            // the exact model, `shade` within the evaluator's (32 ε·B): within their sum.
            let figure = (20.0 + 32.0) * f32::EPSILON * bound[b];
            assert!(
                (applied[b] - out[i][b]).abs() <= figure,
                "point {i} band {b}"
            );
        }
    }
}
