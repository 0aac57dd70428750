//! Decision 21: OpenGL's separate specular colour — a point's light as a primary part
//! (emission, ambient with the lights' ambient parts, diffuse) and a secondary part
//! (specular) — on one point and a batch, against closed forms, the single-colour `shade`
//! where the two must agree bit for bit, and the double-double reference.

use phong::{
    Attenuation, Cone, DiffuseOnly, Light, Material, Rgb, Scene, Separate, Spectrum, Vec3, strategy,
};
use phong_testkit::{reference, tolerance_reference::descriptor};
use proptest::prelude::*;

const EYE: Vec3<f64> = Vec3::new(0.0, 0.0, 3.0);

/// Head-on light and eye: the cosine and the highlight are exactly 1, so each part is its
/// coefficients' sum, exact in binary for these values.
#[test]
fn head_on_parts_are_their_closed_forms() {
    let lights = [Light::directional(Vec3::Z, Rgb::from([1.0, 0.5, 2.0])).unwrap()];
    let scene = Scene::new(Rgb::splat(0.25), &lights).unwrap();
    let m = Material::new(
        Rgb::splat(0.5),
        Rgb::from([0.5, 0.25, 0.0]),
        Rgb::splat(0.75),
        30.0,
    )
    .unwrap()
    .with_emission(Rgb::from([0.125, 0.0, 0.0]))
    .unwrap();
    let parts = scene.shader(&m).shade_separate(Vec3::ZERO, Vec3::Z, EYE);
    // E + I_a·R_a + I·R_d, and I·R_w.
    assert_eq!(parts.primary.0, [0.125 + 0.125 + 0.5, 0.125 + 0.125, 0.125]);
    assert_eq!(parts.secondary.0, [0.75, 0.375, 1.5]);
}

/// A light's colours apart (decision 20): its ambient part is primary light, its specular
/// intensity `s_cl` the secondary one's.
#[test]
fn a_lights_ambient_part_is_primary_and_its_specular_colour_secondary() {
    let light = Light::directional(Vec3::Z, Rgb::splat(1.0))
        .unwrap()
        .with_colors(
            Rgb::splat(0.5),
            Rgb::splat(0.25),
            Rgb::from([1.0, 0.0, 2.0]),
        )
        .unwrap();
    let lights = [light];
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    let m = Material::new(Rgb::splat(0.5), Rgb::splat(1.0), Rgb::splat(0.5), 8.0).unwrap();
    let shader = scene.shader(&m);
    let parts = shader.shade_separate(Vec3::ZERO, Vec3::Z, EYE);
    // a·R_a + d·R_d = 0.25 + 0.25; s·R_w.
    assert_eq!(parts.primary.0, [0.5; 3]);
    assert_eq!(parts.secondary.0, [0.5, 0.0, 1.0]);
    // Behind the surface: the ambient part stays (no cosine), nothing else.
    let back = shader.shade_separate(Vec3::ZERO, -Vec3::Z, EYE);
    assert_eq!(
        (back.primary.0, back.secondary),
        ([0.25; 3], Spectrum::ZERO)
    );
}

/// Degenerate geometry as decision 5 says for `shade`: no normal leaves the constant part in
/// the primary colour and no secondary colour; a light at the point gives neither part.
#[test]
fn degenerate_geometry_leaves_the_constant_part() {
    let at = Vec3::new(0.0, 0.0, 1.0);
    let lights = [Light::point(at, Rgb::splat(1.0), Attenuation::NONE).unwrap()];
    let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
    let m = Material::new(Rgb::splat(0.5), Rgb::splat(0.5), Rgb::splat(0.5), 4.0).unwrap();
    let shader = scene.shader(&m);
    let constant = Separate {
        primary: Spectrum::splat(0.25),
        secondary: Spectrum::ZERO,
    };
    assert_eq!(shader.shade_separate(Vec3::ZERO, Vec3::ZERO, EYE), constant);
    assert_eq!(
        shader.shade_separate(Vec3::ZERO, Vec3::new(f64::NAN, 0.0, 1.0), EYE),
        constant
    );
    assert_eq!(shader.shade_separate(at, Vec3::Z, EYE), constant);
    // An eye at the point removes the specular part only.
    let no_eye = shader.shade_separate(Vec3::ZERO, Vec3::Z, Vec3::ZERO);
    assert_eq!(no_eye.secondary, Spectrum::ZERO);
    assert_eq!(no_eye.primary.0, [0.75; 3]);
}

/// The batch's slices must agree in length, as for `shade_batch`; `out` is then untouched.
#[test]
fn a_batch_of_mismatched_lengths_is_an_error_and_writes_nothing() {
    let lights = [Light::directional(Vec3::Z, Rgb::splat(1.0)).unwrap()];
    let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
    let m = Material::new(Rgb::splat(0.5), Rgb::splat(0.5), Rgb::splat(0.5), 4.0).unwrap();
    let mut out = [Separate {
        primary: Spectrum::splat(-1.0),
        secondary: Spectrum::splat(-1.0),
    }; 3];
    let before = out;
    let err = scene
        .shader(&m)
        .shade_separate_batch(&[Vec3::ZERO; 3], &[Vec3::Z; 2], EYE, &mut out);
    assert!(err.is_err());
    assert_eq!(out, before);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Where one part is all the light there is, it is `shade`'s total bit for bit: with
    /// `R_w = 0` the primary colour (and no secondary), with only a specular coefficient
    /// (`R_a = R_d = E = 0`) the secondary (and no primary). Each part is summed as `shade`
    /// sums the total then, one product per light in light order.
    #[test]
    fn a_part_alone_is_the_single_colour_total(case in strategy::case::<f32, 3>()) {
        let scene = case.scene();
        let m = case.material();
        let (p, n, e) = (case.point(), case.normal(), case.eye());
        let matte = Material::new(m.ambient(), m.diffuse(), Spectrum::ZERO, m.shininess())
            .unwrap()
            .with_emission(m.emission())
            .unwrap();
        let parts = scene.shader(&matte).shade_separate(p, n, e);
        prop_assert_eq!(parts.primary, scene.shade(&matte, p, n, e));
        prop_assert_eq!(parts.secondary, Spectrum::ZERO);
        let shiny = Material::new(Spectrum::ZERO, Spectrum::ZERO, m.specular(), m.shininess())
            .unwrap()
            .with_specular_model(m.specular_model());
        let parts = scene.shader(&shiny).shade_separate(p, n, e);
        prop_assert_eq!(parts.secondary, scene.shade(&shiny, p, n, e));
        prop_assert_eq!(parts.primary, Spectrum::ZERO);
    }

    /// Each part within the point's `Shader::tolerance` of the double-double reference's part
    /// (the same statement `tests/tolerance.rs` makes over 10⁵ cases, here on every `cargo
    /// test`), and their sum within twice the tolerance plus one rounding (`ε·B`) of `shade`:
    /// both are within a tolerance of the same exact total.
    #[test]
    fn each_part_is_within_the_tolerance_of_the_exact_part(case in strategy::case::<f32, 3>()) {
        let shader = case.scene().shader(case.material());
        let (p, n, e) = (case.point(), case.normal(), case.eye());
        let parts = shader.shade_separate(p, n, e);
        let [primary, secondary, _] = reference::separate::<f32>(&descriptor(&case));
        let tol = shader.tolerance(p, n, e);
        let (bound, total) = (shader.bound(p), shader.shade(p, n, e));
        for i in 0..3 {
            let t = f64::from(tol[i]);
            let primary_err = (f64::from(parts.primary[i]) - primary[i].to_f64()).abs();
            let secondary_err = (f64::from(parts.secondary[i]) - secondary[i].to_f64()).abs();
            prop_assert!(primary_err <= t, "band {i}: primary off by {primary_err:e} > {t:e}");
            prop_assert!(secondary_err <= t, "band {i}: secondary off by {secondary_err:e} > {t:e}");
            let apart = (f64::from(parts.sum()[i]) - f64::from(total[i])).abs();
            let allowed = 2.0 * t + f64::from(f32::EPSILON) * f64::from(bound[i]);
            prop_assert!(apart <= allowed, "band {i}: sum and shade {apart:e} apart > {allowed:e}");
        }
    }
}

/// A compile-time set without the specular term leaves the secondary colour 0, and the
/// primary colour is that set's `shade`; cones and attenuation act on both parts as on the
/// total (a spot light's two parts are its unspotted parts times the same factor).
#[test]
fn effect_sets_and_a_spot_light_act_on_both_parts() {
    let lights = [
        Light::point(Vec3::new(0.0, 0.0, 2.0), Rgb::splat(1.0), Attenuation::NONE)
            .unwrap()
            .with_cone(Cone::gl(-Vec3::Z, 2.0, 60.0).unwrap()),
    ];
    let scene = Scene::new(Rgb::splat(0.125), &lights).unwrap();
    let m = Material::new(Rgb::splat(1.0), Rgb::splat(0.5), Rgb::splat(0.5), 4.0).unwrap();
    // Off the axis by a cosine of 0.8 (a 3-4-5 triangle from the light): spot = 0.8² = 0.64.
    let p = Vec3::new(1.5, 0.0, 0.0);
    let n = Vec3::new(0.0, 0.0, 1.0);
    let shader = scene.shader(&m);
    let diffuse = shader.effects::<DiffuseOnly>();
    let parts = diffuse.shade_separate(p, n, EYE);
    assert_eq!(parts.secondary, Spectrum::ZERO);
    assert_eq!(parts.primary, diffuse.shade(p, n, EYE));
    // The spot factor, from the parts: (primary − I_a·R_a) = 0.64·0.5·cos φ with cos φ = 0.8.
    let all = shader.shade_separate(p, n, EYE);
    let expected = 0.64 * 0.5 * 0.8;
    let figure = 8.0 * f64::EPSILON; // a few roundings of values below 1
    assert!(
        (all.primary[0] - 0.125 - expected).abs() <= figure,
        "{all:?}"
    );
    assert!(all.secondary[0] > 0.0 && all.secondary[0] <= 0.64 * 0.5);
}
