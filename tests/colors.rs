//! Decision 20: OpenGL's colours per light — an ambient part `a_cl`, attenuated and spotted but
//! without a cosine, and a specular intensity `s_cl` apart from the diffuse one `d_cl` — on
//! every path (one point, a batch, the light sums, each effect selection), against the
//! double-double reference, and refused by the fixed-point path where it has no term.

use phong::fixed::{self, Direction, Point};
use phong::{
    AmbientOnly, Attenuation, Cone, DiffuseOnly, DiffuseSpecular, EffectSet, Effects, Field, Full,
    Light, LightSums, Material, Problem, Rgb, Scene, Spectrum, Terms, Vec3, Viewer, strategy,
};
use phong_testkit::{dd::Dd, reference, tolerance_reference::descriptor};
use proptest::prelude::*;

/// A positional spot light with attenuation and a range: every factor `f_l` can have.
fn lamp(colors: Option<([f32; 3], [f32; 3], [f32; 3])>) -> Light<f32, 3> {
    let a = Attenuation::opengl(1.0, 0.25, 0.125)
        .and_then(|a| a.with_range(20.0))
        .unwrap();
    let l = Light::point(Vec3::new(0.5, -0.25, 3.0), Rgb::from([1.0, 0.5, 0.25]), a)
        .unwrap()
        .with_cone(Cone::gl(Vec3::new(0.0, 0.0, -1.0), 2.0, 60.0).unwrap());
    match colors {
        Some((a, d, s)) => l
            .with_colors(Rgb::from(a), Rgb::from(d), Rgb::from(s))
            .unwrap(),
        None => l,
    }
}

fn material() -> Material<f32, 3> {
    Material::new(
        Rgb::from([0.5, 0.25, 0.75]),
        Rgb::from([0.6, 0.3, 0.1]),
        Rgb::splat(0.5),
        12.0,
    )
    .unwrap()
}

const EYE: Vec3<f32> = Vec3::new(-1.0, 0.5, 4.0);

#[test]
fn the_lecture_light_is_zero_ambient_and_one_intensity_for_both_terms() {
    let l = lamp(None);
    assert_eq!(l.specular_intensity(), l.intensity());
    assert_eq!(l.ambient_intensity(), Spectrum::ZERO);
    // Setting the lecture's colours explicitly is the same light.
    assert_eq!(
        l.with_colors(Spectrum::ZERO, l.intensity(), l.intensity())
            .unwrap(),
        l
    );
    let scene_lights = [l];
    let scene = Scene::new(Rgb::splat(0.125), &scene_lights).unwrap();
    let e = scene.effects(&material());
    assert!(e.ambient && e.diffuse && e.specular && e.attenuation && e.spot);
}

#[test]
fn the_ambient_part_is_attenuated_and_spotted_and_needs_no_cosine() {
    // Only an ambient part: d = s = 0. Then shade = a·R_a·f exactly as the kernel rounds
    // it — (a·R_a)·f, one product each — where f is what `Light::reach` gives (the
    // evaluator's factor, bit for bit with the default normaliser).
    let a = [0.5, 0.25, 1.0];
    let lights = [lamp(Some((a, [0.0; 3], [0.0; 3])))];
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    let m = material();
    let e = scene.effects(&m);
    assert!(
        e.light_ambient && !e.ambient && !e.diffuse && !e.specular && e.attenuation && e.spot,
        "{e:?}"
    );
    for (p, n) in [
        (Vec3::ZERO, Vec3::Z),  // in front, inside the cone
        (Vec3::ZERO, -Vec3::Z), // the light behind the surface
        (Vec3::new(0.3, 0.2, 0.0), Vec3::new(1.0, 0.0, 0.0)), // grazing-ish, in front
    ] {
        let f = lights[0].reach(p).unwrap().factor;
        assert!(f > 0.0 && f < 1.0, "{f}");
        let got = scene.shade(&m, p, n, EYE);
        for b in 0..3 {
            assert_eq!(
                got[b],
                (a[b] * m.ambient()[b]) * f,
                "band {b} at {p:?}, n {n:?}"
            );
        }
    }
    // Outside the cone the spot factor is 0, and so is the ambient part.
    let outside = Vec3::new(10.0, 0.0, 0.0);
    assert_eq!(lights[0].reach(outside).unwrap().factor, 0.0);
    assert_eq!(scene.shade(&m, outside, Vec3::Z, EYE), Spectrum::ZERO);
    // Beyond the range the window is 0.
    let far = Vec3::new(0.5, -0.25, -30.0);
    assert_eq!(scene.shade(&m, far, Vec3::Z, EYE), Spectrum::ZERO);
}

#[test]
fn the_ambient_part_needs_a_direction_but_no_normal() {
    // A light at the point has no direction and gives nothing; a point without a normal
    // (decision 5: no diffuse, no specular light) keeps the ambient part, as GL's zero
    // normal does: base + (a·R_a)·f, after the light's other terms (here none).
    let lights = [lamp(Some(([0.5; 3], [1.0; 3], [1.0; 3])))];
    let scene = Scene::new(Rgb::splat(0.25), &lights).unwrap();
    let m = material();
    let base: [f32; 3] = core::array::from_fn(|b| 0.25 * m.ambient()[b]);
    let at_light = Vec3::new(0.5, -0.25, 3.0);
    assert_eq!(
        <[f32; 3]>::from(scene.shade(&m, at_light, Vec3::Z, EYE)),
        base
    );
    let f = lights[0].reach(Vec3::ZERO).unwrap().factor;
    for n in [Vec3::ZERO, Vec3::new(f32::NAN, 0.0, 1.0)] {
        let got = scene.shade(&m, Vec3::ZERO, n, EYE);
        for b in 0..3 {
            assert_eq!(
                got[b],
                base[b] + (0.5 * m.ambient()[b]) * f,
                "band {b}, n {n:?}"
            );
        }
    }
}

#[test]
fn the_specular_intensity_scales_the_specular_term_alone() {
    // With the colours apart, the light sums' D is that of a lecture light of intensity d
    // and S that of one of intensity s, bit for bit; A is I_a + Σ f·a.
    let (a, d, s) = ([0.25, 0.5, 0.0], [1.0, 0.5, 0.25], [0.0, 2.0, 1.5]);
    let colored = [lamp(Some((a, d, s)))];
    let as_d = [lamp(Some(([0.0; 3], d, d)))];
    let as_s = [lamp(Some(([0.0; 3], s, s)))];
    let m = material();
    let ia = Rgb::splat(0.125);
    let sums = |lights: &[Light<f32, 3>], p, n| {
        Scene::new(ia, lights)
            .unwrap()
            .shader(&m)
            .light_sums(p, n, EYE)
    };
    for (p, n) in [
        (Vec3::ZERO, Vec3::Z),
        (Vec3::ZERO, -Vec3::Z),
        (Vec3::new(0.25, 0.5, 0.0), Vec3::new(0.0, 0.6, 0.8)),
    ] {
        let (c, by_d, by_s) = (sums(&colored, p, n), sums(&as_d, p, n), sums(&as_s, p, n));
        assert_eq!(c.diffuse, by_d.diffuse, "at {p:?}");
        assert_eq!(c.specular, by_s.specular, "at {p:?}");
        let f = colored[0].reach(p).unwrap().factor;
        for b in 0..3 {
            assert_eq!(c.ambient[b], ia[b] + a[b] * f, "band {b} at {p:?}");
        }
        assert_eq!(by_d.ambient, ia);
    }
}

#[test]
fn the_lights_ambient_parts_are_a_term_of_their_own() {
    let lights = [lamp(Some(([0.5; 3], [1.0; 3], [0.5; 3])))];
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    let m = material();
    let (p, n) = (Vec3::ZERO, Vec3::Z);
    let e = scene.effects(&m);
    assert!(e.light_ambient && !e.ambient, "{e:?}");
    let full = scene.shader(&m).effects::<Full>().shade(p, n, EYE);
    assert_eq!(scene.shade(&m, p, n, EYE), full);
    const { assert!(Full::EFFECTS.light_ambient) };
    // A set written before the colours (six flags) leaves the lights' ambient parts out: the
    // same as the scene with lights without them.
    let without = scene
        .shader(&m)
        .effects::<Terms<true, true, true, true, true, true>>();
    let lights_without_ambient = [lamp(Some(([0.0; 3], [1.0; 3], [0.5; 3])))];
    let plain = Scene::new(Spectrum::ZERO, &lights_without_ambient).unwrap();
    assert_eq!(without.shade(p, n, EYE), plain.shade(&m, p, n, EYE));
    // Its known error too: narrowing the binding drops the parts' R_a with the term, so the
    // bound and the tolerance are those of the scene without them (not a larger, still valid
    // bound that counts light the set does not add).
    let plain_set = plain
        .shader(&m)
        .effects::<Terms<true, true, true, true, true, true>>();
    assert_eq!(without.bound(p), plain_set.bound(p));
    assert_eq!(without.tolerance(p, n, EYE), plain_set.tolerance(p, n, EYE));
    let full_bound = scene.shader(&m).effects::<Full>().bound(p);
    assert_ne!(
        full_bound,
        plain_set.bound(p),
        "the parts count where they are added"
    );
    for set in [
        AmbientOnly::EFFECTS,
        DiffuseOnly::EFFECTS,
        DiffuseSpecular::EFFECTS,
    ] {
        assert!(!set.light_ambient);
    }
    // With them alone (and the attenuation and cone), they are all there is.
    let alone = scene
        .shader(&m)
        .effects::<Terms<false, false, false, true, false, true, true>>();
    let f = lights[0].reach(p).unwrap().factor;
    for b in 0..3 {
        assert_eq!(alone.shade(p, n, EYE)[b], (0.5 * m.ambient()[b]) * f);
    }
    // Without attenuation and cones, f = 1 for a light that has a direction.
    let flat = scene
        .shader(&m)
        .effects::<Terms<false, false, false, false, false, false, true>>()
        .shade(p, n, EYE);
    assert_eq!(<[f32; 3]>::from(flat), m.ambient().0.map(|r| 0.5 * r));
    // A set without cones ignores a directional light's cone for its ambient part too (f = 1),
    // one with them takes its spot factor (0 here: the point is outside the cone).
    let sun = Light::directional(Vec3::Z, Rgb::splat(1.0_f32))
        .unwrap()
        .with_colors(Rgb::splat(0.5), Spectrum::ZERO, Spectrum::ZERO)
        .unwrap()
        .with_cone(Cone::gl(Vec3::X, 0.0, 10.0).unwrap());
    let suns = [sun];
    let coned = Scene::new(Spectrum::ZERO, &suns).unwrap();
    let uncone = coned
        .shader(&m)
        .effects::<Terms<false, false, false, false, false, false, true>>();
    assert_eq!(
        <[f32; 3]>::from(uncone.shade(p, n, EYE)),
        m.ambient().0.map(|r| 0.5 * r)
    );
    let spotted = coned
        .shader(&m)
        .effects::<Terms<false, false, false, false, false, true, true>>();
    assert_eq!(spotted.shade(p, n, EYE), Spectrum::ZERO);
    assert_eq!(coned.shade(&m, p, n, EYE), Spectrum::ZERO);
    // A material without R_a takes no ambient part: the terms the data selects say so.
    let no_ra = Material::new(Spectrum::ZERO, m.diffuse(), m.specular(), 12.0).unwrap();
    assert!(!scene.effects(&no_ra).light_ambient);
    let only_ambient = [lamp(Some(([0.5; 3], [0.0; 3], [0.0; 3])))];
    let dark = Scene::new(Spectrum::ZERO, &only_ambient).unwrap();
    assert_eq!(dark.effects(&no_ra), Effects::NONE);
    assert_eq!(dark.shade(&no_ra, p, n, EYE), Spectrum::ZERO);
    // The light sums take them into A whatever the material (their R_a = 1).
    let sums = dark.shader(&no_ra).light_sums(p, n, EYE);
    for b in 0..3 {
        assert_eq!(sums.ambient[b], 0.5 * f);
    }
}

#[test]
fn a_dark_light_calls_for_nothing() {
    // Only lights that give something call for attenuation and cones (`Scene::effects`'
    // docs): a dark attenuated spot light beside a lit sun leaves both out; the same light
    // with a specular intensity alone, or an ambient part alone, emits.
    let m = material();
    let sun = Light::directional(Vec3::Z, Rgb::splat(1.0_f32)).unwrap();
    let dark = lamp(Some(([0.0; 3], [0.0; 3], [0.0; 3])));
    let e = Scene::new(Spectrum::ZERO, &[dark, sun])
        .unwrap()
        .effects(&m);
    assert!(
        e.diffuse && e.specular && !e.attenuation && !e.spot && !e.light_ambient,
        "{e:?}"
    );
    for (colors, specular, light_ambient) in [
        (([0.0; 3], [0.0; 3], [0.5; 3]), true, false),
        (([0.5; 3], [0.0; 3], [0.0; 3]), false, true),
    ] {
        let lit = lamp(Some(colors));
        let e = Scene::new(Spectrum::ZERO, &[lit, sun]).unwrap().effects(&m);
        assert!(e.attenuation && e.spot, "{colors:?}: {e:?}");
        assert_eq!(
            (e.specular, e.light_ambient),
            (true, light_ambient),
            "{colors:?}"
        );
        let alone = Scene::new(Spectrum::ZERO, &[lit]).unwrap().effects(&m);
        assert_eq!(
            (alone.specular, alone.diffuse),
            (specular, false),
            "{colors:?}"
        );
    }
}

#[test]
fn colours_are_checked_by_name() {
    let l = lamp(None);
    let bad = |a: f32, d: f32, s: f32| {
        l.with_colors(Rgb::splat(a), Rgb::splat(d), Rgb::splat(s))
            .unwrap_err()
            .field()
    };
    assert_eq!(bad(-1.0, 1.0, 1.0), Field::LightAmbient);
    assert_eq!(bad(0.0, f32::NAN, 1.0), Field::LightIntensity);
    assert_eq!(bad(0.0, 1.0, f32::INFINITY), Field::LightSpecular);
    assert_eq!(Field::LightAmbient.name(), "Light::ambient_intensity");
    assert_eq!(Field::LightSpecular.name(), "Light::specular_intensity");
    // `scaled` scales all three.
    let c = lamp(Some(([0.5; 3], [1.0; 3], [0.25; 3])))
        .scaled(2.0)
        .unwrap();
    assert_eq!(
        (c.ambient_intensity(), c.intensity(), c.specular_intensity()),
        (Rgb::splat(1.0), Rgb::splat(2.0), Rgb::splat(0.5))
    );
    // The scene limits the most light a band can carry: max(d, s) + a per light.
    let big = 0.75 * phong::value_limit::<f32>();
    let heavy = [Light::directional(Vec3::Z, Rgb::splat(0.0))
        .unwrap()
        .with_colors(Rgb::splat(big), Rgb::splat(0.0), Rgb::splat(big))
        .unwrap()];
    let e = Scene::new(Spectrum::ZERO, &heavy).unwrap_err();
    assert_eq!((e.field(), e.light()), (Field::SceneLights, Some(0)));
}

#[test]
fn the_fixed_point_path_binds_the_specular_intensity_and_refuses_an_ambient_part() {
    let sun = Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::splat(1.0)).unwrap();
    let m = Material::new(Rgb::splat(0.0), Rgb::splat(0.5), Rgb::splat(0.5), 8.0).unwrap();
    // s = (0, 1, 2) under R_w = 0.5 binds the products s·R_w = (0, 0.5, 1), which a lecture
    // light of intensity 1 binds for R_w = (0, 0.5, 1): both exact in f64, so the same Q
    // values and the same output bits.
    let apart = [sun
        .with_colors(Spectrum::ZERO, Rgb::splat(1.0), Rgb::from([0.0, 1.0, 2.0]))
        .unwrap()];
    let scene = Scene::new(Spectrum::ZERO, &apart).unwrap();
    let shader = fixed::Shader::<3, 1>::new(&scene, &m).unwrap();
    let lecture = [sun];
    let same = Material::new(
        Rgb::splat(0.0),
        Rgb::splat(0.5),
        Rgb::from([0.0, 0.5, 1.0]),
        8.0,
    )
    .unwrap();
    let plain_scene = Scene::new(Spectrum::ZERO, &lecture).unwrap();
    let plain = fixed::Shader::<3, 1>::new(&plain_scene, &same).unwrap();
    let (p, e) = (
        Point::new(Vec3::new(0.0_f32, 0.0, 0.0)).unwrap(),
        Point::new(Vec3::new(0.0_f32, -1.2, 1.6)).unwrap(),
    );
    for n in [
        Vec3::Z,
        Vec3::new(0.0_f32, 0.6, 0.8),
        Vec3::new(0.3, -0.2, 0.9),
    ] {
        let n = Direction::new(n).unwrap();
        assert_eq!(shader.shade(p, n, e), plain.shade(p, n, e));
    }
    // On the mirror direction the specular intensities show: 0, 1, 2 times R_w.
    let got = shader.shade(p, Direction::new(Vec3::<f32>::Z).unwrap(), e);
    assert!(got[2] > got[1] && got[1] > got[0], "{got:?}");
    let ambient = [sun
        .with_colors(
            Rgb::from([0.0, 0.25, 0.0]),
            Rgb::splat(1.0),
            Rgb::splat(1.0),
        )
        .unwrap()];
    let scene = Scene::new(Spectrum::ZERO, &ambient).unwrap();
    let err = fixed::Shader::<3, 1>::new(&scene, &m).unwrap_err();
    assert_eq!(
        (err.field(), err.problem(), err.index(), err.light()),
        (Field::LightAmbient, Problem::Unsupported, Some(1), Some(0))
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The crate's strategies draw the colours (a fifth of the lights): phong's value, one
    /// point and in a batch, is within `Shader::tolerance` of the double-double reference,
    /// and the light sums match the reference's within their precision rows (checked
    /// through `check`, which the reference tests use too).
    #[test]
    fn coloured_cases_match_the_reference(case in strategy::case::<f64, 3>()) {
        let c = descriptor(&case);
        let (exact, _) = reference::shade::<f64>(&c);
        let scene = case.scene();
        let shader = scene.shader(case.material());
        let (p, n, eye) = (case.point(), case.normal(), case.eye());
        let out = shader.shade(p, n, eye);
        let tol = shader.tolerance(p, n, eye);
        for b in 0..3 {
            let diff = (Dd::from(out[b]) - exact[b]).to_f64().abs();
            prop_assert!(diff <= tol[b], "band {b}: {} vs {:e}, tol {:e}: {case:?}", out[b], exact[b].to_f64(), tol[b]);
        }
        let mut batch = [Spectrum::ZERO; 3];
        shader.shade_batch(&[p; 3], &[n; 3], eye, &mut batch).unwrap();
        prop_assert!(batch.iter().all(|&o| o == out));
        let mut sums = [LightSums::ZERO; 2];
        shader.light_sums_batch(&[p; 2], &[n; 2], eye, &mut sums).unwrap();
        prop_assert!(sums.iter().all(|s| *s == shader.light_sums(p, n, eye)));
        // Lights add up: the scene's value is the constant part plus each light's value
        // alone, up to the order of the sum — each light's lit part and its ambient part are
        // the same computed numbers either way; the scene adds them in one order, the test in
        // another, 2L additions of non-negative numbers each, so each is within γ_{2L} ≤
        // 2L·ε/2 of their exact sum S ≤ the result (f64: L ≤ 64 keeps 2L·ε far below 1):
        // the two within 2L·ε·S.
        let m = case.material();
        let dark = m.with_emission(Spectrum::ZERO).unwrap();
        let mut sum = m.emission() + phong::ambient(case.ambient(), m.ambient());
        for light in case.lights() {
            let alone = Scene::new(Spectrum::ZERO, core::slice::from_ref(light)).unwrap();
            sum += alone.shade(&dark, p, n, eye);
        }
        let order = 2.0 * case.lights().len() as f64 * f64::EPSILON;
        for b in 0..3 {
            prop_assert!((out[b] - sum[b]).abs() <= order * sum[b], "band {b}: {} vs {}", out[b], sum[b]);
        }
    }
}

#[test]
fn a_viewer_at_infinity_sees_the_same_ambient_part() {
    let lights = [lamp(Some(([0.5; 3], [0.0; 3], [0.0; 3])))];
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    let m = material();
    let local = scene.shade(&m, Vec3::ZERO, Vec3::Z, EYE);
    let far = scene.shade(&m, Vec3::ZERO, Vec3::Z, Viewer::Infinite(Vec3::Z));
    assert_eq!(local, far);
}
