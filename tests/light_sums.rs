//! `Shader::light_sums` and `LightSums::apply`: what the sums hold in the cases the model
//! decides (the precision table's `LightSums` rows measure their error on random scenes and
//! the hard-case catalogue; `tests/batch.rs` compares the batch with one point, bit for bit).

use phong::{
    Attenuation, Coefficients, DiffuseOnly, Field, Light, LightSums, Material, Rgb, Scene,
    Spectrum, Specular, Terms, Vec3,
};

fn lights() -> [Light<f64, 3>; 2] {
    [
        Light::directional(Vec3::new(0.0, 0.0, 1.0), Rgb::from([1.0, 0.5, 0.25])).unwrap(),
        Light::point(
            Vec3::new(3.0, 0.0, 4.0),
            Rgb::splat(2.0),
            Attenuation::clamped(1.0, 0.0, 0.04).unwrap(),
        )
        .unwrap(),
    ]
}

/// The sums are the model's factors summed by hand for two lights (closed form: the first
/// light straight above, the second at 3-4-5 with f = 1/(1 + 0.04·25) = 1/2).
#[test]
fn sums_are_the_lights_factors() {
    let lights = lights();
    let scene = Scene::new(Rgb::splat(0.1), &lights).unwrap();
    let m = Material::new(Rgb::splat(0.3), Rgb::splat(0.6), Rgb::splat(0.2), 1.0).unwrap();
    let eye = Vec3::new(0.0, 0.0, 10.0);
    let s = scene.shader(&m).light_sums(Vec3::ZERO, Vec3::Z, eye);
    // Lambert: cos = 1 and 4/5; Phong with ν = 1: v·s = 1 for the first light, and for the
    // second s = 2(4/5)z − (3/5, 0, 4/5) = (−3/5, 0, 4/5), v·s = 4/5.
    let want_d = [1.0 + 0.5 * 2.0 * 0.8, 0.5 + 0.8, 0.25 + 0.8];
    let want_s = want_d; // ν = 1 and v·s = cos here, light by light
    let close = |a: Spectrum<f64, 3>, b: [f64; 3]| (0..3).all(|i| (a[i] - b[i]).abs() < 1e-14);
    assert_eq!(s.ambient.0, [0.1; 3]);
    assert!(close(s.diffuse, want_d), "{s:?}");
    assert!(close(s.specular, want_s), "{s:?}");
    // Applied to the material's own coefficients: shade's total, within rounding.
    let total = s.apply(&Coefficients::of(&m));
    let shade = scene.shade(&m, Vec3::ZERO, Vec3::Z, eye);
    assert!(close(total, shade.0), "{total:?} against {shade:?}");
}

/// The material's coefficients do not switch the sums off (a specular map gives `R_w` per
/// pixel); a compile-time effect set does.
#[test]
fn the_terms_of_the_data_do_not_leave_sums_out_but_an_effect_set_does() {
    let lights = lights();
    let scene = Scene::new(Rgb::splat(0.1), &lights).unwrap();
    let matte = Material::new(Rgb::splat(0.0), Rgb::splat(0.5), Spectrum::ZERO, 8.0).unwrap();
    let eye = Vec3::new(0.0, 0.0, 10.0);
    let s = scene.shader(&matte).light_sums(Vec3::ZERO, Vec3::Z, eye);
    assert!(s.specular[0] > 0.9, "R_w = 0 still gets S: {s:?}");
    assert_eq!(s.ambient.0, [0.1; 3], "R_a = 0 still gets A");
    // Diffuse light with attenuation, nothing else: the same D, no A, no S.
    let attenuated = scene
        .shader(&matte)
        .effects::<Terms<false, true, false, true>>();
    let d = attenuated.light_sums(Vec3::ZERO, Vec3::Z, eye);
    assert!(d.specular.is_zero() && d.ambient.is_zero(), "{d:?}");
    assert_eq!(d.diffuse, s.diffuse);
    // DiffuseOnly also leaves attenuation out: f_l = 1 (the unattenuated light).
    let unattenuated = scene.shader(&matte).effects::<DiffuseOnly>();
    let u = unattenuated.light_sums(Vec3::ZERO, Vec3::Z, eye);
    assert!((u.diffuse[0] - (1.0 + 2.0 * 0.8)).abs() < 1e-14, "{u:?}");
    // Blinn–Phong's lobe comes from the material too.
    let blinn = matte.with_specular_model(Specular::BlinnPhong);
    let b = scene.shader(&blinn).light_sums(Vec3::ZERO, Vec3::Z, eye);
    assert_eq!(b.diffuse, s.diffuse);
    assert_ne!(b.specular, s.specular);
}

/// Decision 1 and 5: lights behind the surface and a missing normal give no `D` and `S`;
/// a scene without lights gives `A` only.
#[test]
fn degenerate_points_keep_only_the_ambient_light() {
    let lights = lights();
    let scene = Scene::new(Rgb::splat(0.1), &lights).unwrap();
    let m = Material::new(Rgb::splat(1.0), Rgb::splat(0.5), Rgb::splat(0.5), 8.0).unwrap();
    let shader = scene.shader(&m);
    let eye = Vec3::new(0.0, 0.0, 10.0);
    let ambient_only = LightSums {
        ambient: Rgb::splat(0.1),
        ..LightSums::ZERO
    };
    assert_eq!(shader.light_sums(Vec3::ZERO, -Vec3::Z, eye), ambient_only);
    assert_eq!(shader.light_sums(Vec3::ZERO, Vec3::ZERO, eye), ambient_only);
    let dark = Scene::new(Rgb::splat(0.1), &[]).unwrap();
    assert_eq!(
        dark.shader(&m).light_sums(Vec3::ZERO, Vec3::Z, eye),
        ambient_only
    );
}

/// `Coefficients::new` checks what `Material::new` checks, naming the field; the emission is
/// added as it is.
#[test]
fn coefficients_are_checked_or_trusted() {
    let one = Rgb::splat(1.0);
    let e =
        Coefficients::<f32, 3>::new(Rgb::from([0.0, f32::NAN, 0.0]), one, one, one).unwrap_err();
    assert_eq!((e.field(), e.index()), (Field::MaterialEmission, Some(1)));
    let e = Coefficients::<f32, 3>::new(Spectrum::ZERO, one, Rgb::splat(-0.5), one).unwrap_err();
    assert_eq!(e.field(), Field::MaterialDiffuse);
    let glow = Coefficients::trusted(
        Rgb::splat(0.25),
        Spectrum::ZERO,
        Spectrum::ZERO,
        Spectrum::ZERO,
    );
    assert_eq!(LightSums::<f32, 3>::ZERO.apply(&glow).0, [0.25; 3]);
    // The checked constructor keeps the emission it checked, as `trusted` does.
    let zero = Spectrum::ZERO;
    let checked = Coefficients::<f32, 3>::new(Rgb::splat(0.25), zero, zero, zero).unwrap();
    assert_eq!(LightSums::<f32, 3>::ZERO.apply(&checked).0, [0.25; 3]);
}
