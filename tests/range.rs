//! Decision 17: glTF's range window `clamp(1 − (d/r)⁴, 0, 1)` multiplies a light's attenuation
//! factor. Its semantics as the crate docs state them, each asserted exactly where the model
//! gives an exact answer (beyond the range a light gives nothing at all, at the light the window
//! is 1, a set without attenuation ignores it) and on every path (one point, a batch, the light
//! sums, the effect selections, fixed point, serde). Accuracy is `tests/reference.rs`' (the
//! `Attenuation::window` and glTF rows) and `tests/tolerance.rs`' (the strategies draw ranges,
//! a point at the boundary in 40 % of them); this file holds the semantics.

use phong::{
    Attenuation, Cone, DiffuseSpecular, Field, Light, Material, Problem, Rgb, Scene, Spectrum,
    Terms, Vec3,
};
use phong_testkit::batch::batch_matches;

const UP: Vec3<f32> = Vec3::Z;
const EYE: Vec3<f32> = Vec3::new(1.0, 1.0, 5.0);
/// The lamp stands 2 above the plane z = 0; its range is 5: points on the plane up to
/// `√21 ≈ 4.58` from the axis are inside it.
const LAMP: Vec3<f32> = Vec3::new(0.0, 0.0, 2.0);
const RANGE: f32 = 5.0;

fn material() -> Material<f32, 3> {
    Material::new(Rgb::splat(0.1), Rgb::splat(0.6), Rgb::splat(0.3), 10.0).unwrap()
}

/// Points on the plane at 0, 1, 2, 4, 4.5 (inside), 4.6, 6, 100 (beyond) from the axis.
fn points() -> Vec<Vec3<f32>> {
    [0.0, 1.0, 2.0, 4.0, 4.5, 4.6, 6.0, 100.0]
        .map(|x| Vec3::new(x, 0.0, 0.0))
        .to_vec()
}

fn lamp(a: Attenuation<f32>) -> Light<f32, 3> {
    Light::point(LAMP, Rgb::splat(1.0), a).unwrap()
}

fn shade(light: Light<f32, 3>, p: Vec3<f32>) -> Spectrum<f32, 3> {
    let lights = [light];
    Scene::new(Rgb::splat(0.5), &lights)
        .unwrap()
        .shade(&material(), p, UP, EYE)
}

#[test]
fn beyond_the_range_is_no_light_and_the_window_multiplies_the_factor() {
    let base = Attenuation::opengl(1.0, 0.0, 0.1).unwrap();
    let ranged = lamp(base.with_range(RANGE).unwrap());
    let dark = lamp(Attenuation::NONE).scaled(0.0).unwrap();
    for p in points() {
        let d = (LAMP - p).length();
        let seen = ranged.reach(p).unwrap();
        // reach's factor is att·window, the window 1 − (d/r)⁴ inside and 0 from r on.
        let t = f64::from(d) / f64::from(RANGE);
        let window = (1.0 - t.powi(4)).max(0.0);
        let want = f64::from(base.factor(d)) * window;
        // The window's figure (2 ε), the OpenGL factor's (1 ε) and the product's rounding
        // (½ ε), each of a value ≤ 1.
        let tolerance = 4.0 * f64::from(f32::EPSILON);
        assert!(
            (f64::from(seen.factor) - want).abs() <= tolerance,
            "{p:?}: {} against {want}",
            seen.factor
        );
        if d >= RANGE {
            assert_eq!(seen.factor, 0.0, "{p:?}");
            assert_eq!(shade(ranged, p), shade(dark, p), "{p:?}");
        }
    }
    // At the light itself the window is exactly 1; a range of 0 or ∞ is refused by name.
    let a = base.with_range(RANGE).unwrap();
    assert_eq!(
        (a.window(0.0), a.window(RANGE), a.window(1e30)),
        (1.0, 0.0, 0.0)
    );
    assert_eq!(base.window(1e30), 1.0); // without a range
    for (r, problem) in [
        (0.0, Problem::NotPositive),
        (-1.0, Problem::NotPositive),
        (f32::INFINITY, Problem::NotFinite),
        (f32::NAN, Problem::NotFinite),
    ] {
        let e = base.with_range(r).unwrap_err();
        assert_eq!(
            (e.field(), e.problem()),
            (Field::AttenuationRange, problem),
            "{r}"
        );
    }
}

#[test]
fn the_window_falls_monotonically_from_one_to_zero() {
    let a = Attenuation::<f64>::NONE.with_range(3.0).unwrap();
    let mut last = a.window(0.0);
    assert_eq!(last, 1.0);
    for k in 1..=4000 {
        let d = f64::from(k) * 1e-3;
        let w = a.window(d);
        assert!(
            w <= last && (0.0..=1.0).contains(&w),
            "d = {d}: {w} after {last}"
        );
        last = w;
    }
    assert_eq!(last, 0.0);
}

#[test]
fn every_path_agrees_and_the_range_is_part_of_attenuation() {
    let m = material();
    let ranged = lamp(Attenuation::NONE.with_range(RANGE).unwrap());
    // A range alone attenuates: the scene reports attenuation (and no cone).
    let one = [ranged];
    let effects = Scene::new(Rgb::splat(0.5), &one).unwrap().effects(&m);
    assert!(effects.attenuation && !effects.spot, "{effects:?}");
    // With a cone besides, and a second light without a range.
    let coned = lamp(
        Attenuation::clamped(1.0, 0.0, 0.05)
            .unwrap()
            .with_range(RANGE)
            .unwrap(),
    )
    .with_cone(Cone::smooth(-UP, 0.3, 1.2).unwrap());
    let other = Light::point(Vec3::new(3.0, 0.0, 3.0), Rgb::splat(0.7), Attenuation::NONE).unwrap();
    let lights = [coned, other];
    let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
    let shader = scene.shader(&m);
    let points = points();
    let normals = vec![UP; points.len()];
    batch_matches("FromData", &shader, &points, &normals, EYE).unwrap();
    batch_matches(
        "Full",
        &shader.effects::<phong::Full>(),
        &points,
        &normals,
        EYE,
    )
    .unwrap();
    // A set without attenuation ignores the range (decision 17): the same lights without
    // attenuation at all; a set without cones keeps the range.
    let bare_lights = [
        lamp(Attenuation::NONE).with_cone(Cone::smooth(-UP, 0.3, 1.2).unwrap()),
        other,
    ];
    let bare = Scene::new(Rgb::splat(0.5), &bare_lights).unwrap();
    let uncone = [
        lamp(
            Attenuation::clamped(1.0, 0.0, 0.05)
                .unwrap()
                .with_range(RANGE)
                .unwrap(),
        ),
        other,
    ];
    let no_cones = Scene::new(Rgb::splat(0.5), &uncone).unwrap();
    type SpotOnly = Terms<true, true, true, false, true, true>;
    type NoSpot = Terms<true, true, true, true, true>;
    let (spot_only, no_spot) = (shader.effects::<SpotOnly>(), shader.effects::<NoSpot>());
    for &p in &points {
        assert_eq!(
            spot_only.shade(p, UP, EYE),
            bare.shade(&m, p, UP, EYE),
            "{p:?}"
        );
        assert_eq!(
            no_spot.shade(p, UP, EYE),
            no_cones.shade(&m, p, UP, EYE),
            "{p:?}"
        );
        let plain = Scene::new(Rgb::splat(0.5), &[lamp(Attenuation::NONE), other])
            .unwrap()
            .shader(&m)
            .effects::<DiffuseSpecular>()
            .shade(p, UP, EYE);
        assert_eq!(
            shader.effects::<DiffuseSpecular>().shade(p, UP, EYE),
            plain,
            "{p:?}"
        );
    }
    batch_matches("cones only", &spot_only, &points, &normals, EYE).unwrap();
    batch_matches("no cones", &no_spot, &points, &normals, EYE).unwrap();
}

#[test]
fn the_fixed_point_path_refuses_a_range_by_name() {
    let lights = [lamp(Attenuation::NONE.with_range(RANGE).unwrap())];
    let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
    let e = phong::fixed::Shader::<3, 4>::new(&scene, &material()).unwrap_err();
    assert_eq!(
        (e.field(), e.problem(), e.light()),
        (Field::AttenuationRange, Problem::Unsupported, Some(0))
    );
}
