//! Decision 19: a viewer at infinity (`Viewer::Infinite(d)`) gives every point `v = normalize(d)`;
//! a plain `Vec3` (or `Viewer::Local`) is the eye's position, as before. Its semantics as the
//! crate docs state them, each asserted exactly where the model gives an exact answer (the same
//! light at every point of a plane lit from infinity, a local eye at `P + d` wherever
//! `(P + d) − P` rounds to `d`, a degenerate direction removing the specular light as a
//! non-finite eye does, only the specular term reading the viewer) and on every path (one point,
//! a batch, the light sums, the effect selections and knobs). Accuracy is
//! `tests/reference.rs`' and `tests/tolerance.rs`' (the strategies draw a viewer at infinity in
//! 10 % of the cases, the hard-case catalogue five cases); this file holds the semantics.

use phong::{
    Attenuation, DiffuseOnly, Exact, FastInvSqrt, Full, Light, LightSums, Material, Rgb, Scene,
    Spectrum, Specular, Vec3, Viewer,
};
use phong_testkit::batch::{batch_matches, each_knob};
use phong_testkit::documented;

const UP: Vec3<f32> = Vec3::Z;

fn material(model: Specular) -> Material<f32, 3> {
    Material::new(Rgb::splat(0.1), Rgb::splat(0.6), Rgb::splat(0.3), 20.0)
        .unwrap()
        .with_specular_model(model)
}

/// Points of the plane z = 0 with small dyadic coordinates (exact sums with the directions
/// below), and a few far ones.
fn points() -> Vec<Vec3<f32>> {
    let mut p: Vec<Vec3<f32>> = (0..64)
        .map(|i| Vec3::new((i % 8) as f32 * 0.25 - 1.0, (i / 8) as f32 * 0.5 - 2.0, 0.0))
        .collect();
    p.extend([Vec3::new(1e4, -3e3, 0.0), Vec3::new(-7e5, 2.5e5, 0.0)]);
    p
}

/// Directions towards the viewer: GL's default, oblique ones, one below the plane.
const DIRECTIONS: [Vec3<f32>; 4] = [
    Vec3::Z,
    Vec3::new(0.5, 0.25, 1.0),
    Vec3::new(-0.75, 0.5, 0.25),
    Vec3::new(0.5, 0.0, -0.5),
];

#[test]
fn the_gl_default_is_the_z_axis() {
    assert_eq!(Viewer::<f32>::GL_INFINITE, Viewer::Infinite(Vec3::Z));
    assert_eq!(Viewer::<f64>::GL_INFINITE, Viewer::Infinite(Vec3::Z));
    assert_eq!(
        Viewer::from(Vec3::new(1.0_f32, 2.0, 3.0)),
        Viewer::Local(Vec3::new(1.0, 2.0, 3.0))
    );
    let f64s: Viewer<f64> = Viewer::Infinite(Vec3::new(0.1_f32, 0.2, 0.3)).into();
    assert_eq!(f64s, Viewer::Infinite(Vec3::new(0.1_f32, 0.2, 0.3).into()));
}

/// With directional lights only, nothing depends on the point once `v` is fixed: every point of
/// a plane gets the same bits, whatever its distance from the origin; a local eye does not.
#[test]
fn a_plane_under_suns_seen_from_infinity_is_the_same_everywhere() {
    let suns = [
        Light::directional(Vec3::new(0.3, -0.2, 1.0), Rgb::from([1.0, 0.8, 0.6])).unwrap(),
        Light::directional(Vec3::new(-0.5, 0.4, 0.7), Rgb::splat(0.5)).unwrap(),
    ];
    let scene = Scene::new(Rgb::splat(0.2), &suns).unwrap();
    for model in [Specular::Phong, Specular::BlinnPhong] {
        let m = material(model);
        for d in DIRECTIONS {
            let far = Viewer::Infinite(d);
            let first = scene.shade(&m, points()[0], UP, far);
            for p in points() {
                assert_eq!(
                    scene.shade(&m, p, UP, far),
                    first,
                    "{model:?}, d {d:?}, at {p:?}"
                );
            }
        }
        // The same plane seen by an eye: the highlight moves (a control that the points differ).
        let eye = Vec3::new(0.0, 0.0, 3.0);
        let seen: Vec<_> = points()
            .iter()
            .map(|&p| scene.shade(&m, p, UP, eye))
            .collect();
        assert!(seen.iter().any(|&s| s != seen[0]), "{model:?}");
    }
}

/// `Viewer::Infinite(d)` at `P` is `Viewer::Local(P + d)` at `P`, bit for bit, wherever
/// `(P + d) − P` rounds to `d` exactly (the kernel then normalises the same vector), for
/// positional lights with attenuation too, on one point, the light sums and a batch, for
/// every knob.
#[test]
fn an_infinite_viewer_is_a_local_one_at_p_plus_d_where_that_is_exact() {
    let lights = [
        Light::point(
            Vec3::new(0.5, 1.0, 2.0),
            Rgb::splat(1.5),
            Attenuation::clamped(1.0, 0.1, 0.05).unwrap(),
        )
        .unwrap(),
        Light::directional(Vec3::new(0.2, 0.1, 1.0), Rgb::splat(0.4)).unwrap(),
    ];
    let scene = Scene::new(Rgb::splat(0.1), &lights).unwrap();
    for model in [Specular::Phong, Specular::BlinnPhong] {
        let m = material(model);
        let shader = scene.shader(&m);
        for d in DIRECTIONS {
            for p in points().into_iter().take(64) {
                let local = p + d;
                assert_eq!(local - p, d, "exact by construction: {p:?} + {d:?}");
                let far = Viewer::Infinite(d);
                assert_eq!(shader.shade(p, UP, far), shader.shade(p, UP, local));
                assert_eq!(
                    shader.reference().shade(p, UP, far),
                    shader.reference().shade(p, UP, local)
                );
                assert_eq!(
                    shader.effects::<Full>().shade(p, UP, far),
                    shader.effects::<Full>().shade(p, UP, Viewer::Local(local))
                );
                assert_eq!(
                    shader.light_sums(p, UP, far),
                    shader.light_sums(p, UP, local)
                );
            }
        }
    }
}

/// A zero or non-finite direction is a degenerate viewer (decision 5): no specular light, the
/// rest as it was — the same bits as a non-finite eye, and as the material without `R_w`.
#[test]
fn a_degenerate_direction_removes_the_specular_light_only() {
    let lights = [
        Light::point(Vec3::new(0.0, 0.0, 1.0), Rgb::splat(1.0), Attenuation::NONE).unwrap(),
        Light::directional(Vec3::new(1.0, 0.0, 1.0), Rgb::splat(0.5)).unwrap(),
    ];
    let scene = Scene::new(Rgb::splat(0.3), &lights).unwrap();
    let m = material(Specular::Phong);
    let matte = Material::new(m.ambient(), m.diffuse(), Rgb::ZERO, m.shininess()).unwrap();
    let nan_eye = Vec3::new(0.0, f32::NAN, 1.0);
    for d in [
        Vec3::ZERO,
        Vec3::new(0.0, f32::NAN, 1.0),
        Vec3::new(f32::INFINITY, 0.0, 1.0),
        Vec3::new(f32::NEG_INFINITY, f32::INFINITY, 0.0),
    ] {
        for p in points() {
            let out = scene.shade(&m, p, UP, Viewer::Infinite(d));
            assert_eq!(out, scene.shade(&m, p, UP, nan_eye), "d {d:?} at {p:?}");
            assert_eq!(out, scene.shade(&matte, p, UP, Vec3::new(0.0, 0.0, 5.0)));
            assert!(out.0.iter().all(|x| x.is_finite()));
        }
    }
    // Scaled by a power of two the direction is the same direction, bit for bit.
    let d = Vec3::new(0.3, -0.4, 0.8);
    for p in points() {
        assert_eq!(
            scene.shade(&m, p, UP, Viewer::Infinite(d)),
            scene.shade(&m, p, UP, Viewer::Infinite(d * 1024.0))
        );
    }
}

/// Only the specular term reads the viewer: a matte material, or a set without the specular
/// term, gives the same bits for every viewer.
#[test]
fn only_the_specular_term_sees_the_viewer() {
    let lights =
        [Light::point(Vec3::new(0.0, 1.0, 1.0), Rgb::splat(1.0), Attenuation::NONE).unwrap()];
    let scene = Scene::new(Rgb::splat(0.3), &lights).unwrap();
    let m = material(Specular::Phong);
    let matte = Material::new(m.ambient(), m.diffuse(), Rgb::ZERO, 20.0).unwrap();
    for p in points() {
        let local = scene.shade(&matte, p, UP, Vec3::new(4.0, 0.0, 2.0));
        let diffuse_only = scene.shader(&m).effects::<DiffuseOnly>();
        for d in DIRECTIONS {
            assert_eq!(scene.shade(&matte, p, UP, Viewer::Infinite(d)), local);
            assert_eq!(
                diffuse_only.shade(p, UP, Viewer::Infinite(d)),
                diffuse_only.shade(p, UP, Vec3::new(4.0, 0.0, 2.0))
            );
        }
    }
}

/// The GL case: an infinite viewer sees a directional light's highlight on a flat floor where
/// the mirror direction is `v`, exactly: `v·s = 1` for `s = v`, so `R_w·I` is added.
#[test]
fn the_highlight_of_a_sun_mirrored_into_the_viewer_is_whole() {
    let sun = [Light::directional(Vec3::new(-0.6, 0.0, 0.8), Rgb::splat(1.0)).unwrap()];
    let scene = Scene::new(Rgb::ZERO, &sun).unwrap();
    let m = Material::new(Rgb::ZERO, Rgb::ZERO, Rgb::splat(1.0), 1000.0).unwrap();
    // The mirror direction of (−0.6, 0, 0.8) about +z is (0.6, 0, 0.8).
    let far = Viewer::Infinite(Vec3::new(0.6, 0.0, 0.8));
    for p in points() {
        let out = scene.shader(&m).power::<Exact>().shade(p, UP, far);
        // The precision page's specular-factor figure for `Exact` at ν = 10³ plus its
        // evaluator figure (random scenes), each in f32's ε of B = R_w·I = 1.
        let figure = documented("ν = 1000")[0] + documented("`Scene::shade`, random scenes")[0];
        let tolerance = figure * f64::from(f32::EPSILON);
        assert!(
            (f64::from(out[0]) - 1.0).abs() <= tolerance,
            "{out:?} at {p:?}"
        );
    }
}

/// `shade_batch` and `light_sums_batch` with a viewer at infinity give `shade`'s and
/// `light_sums`' bits, for every knob (one block and a tail; points facing away, grazing, at a
/// light, far).
#[test]
fn a_batch_seen_from_infinity_is_one_point_at_a_time() {
    let lights = [
        Light::point(
            Vec3::new(0.0, 0.5, 1.0),
            Rgb::splat(1.0),
            Attenuation::opengl(1.0, 0.2, 0.1).unwrap(),
        )
        .unwrap(),
        Light::directional(Vec3::new(0.3, 0.0, 1.0), Rgb::splat(0.5)).unwrap(),
    ];
    let scene = Scene::new(Rgb::splat(0.1), &lights).unwrap();
    let mut pts = points();
    pts.extend([Vec3::new(0.0, 0.5, 1.0), Vec3::new(3.0, 0.0, 0.0)]);
    let mut normals: Vec<Vec3<f32>> = (0..pts.len())
        .map(|i| match i % 4 {
            0 => UP,
            1 => -UP,
            2 => Vec3::new(1.0, 0.0, 0.0),
            _ => Vec3::new(0.1, 0.2, 1.0),
        })
        .collect();
    normals[5] = Vec3::ZERO;
    for model in [Specular::Phong, Specular::BlinnPhong] {
        let m = material(model);
        for d in DIRECTIONS.into_iter().chain([Vec3::ZERO]) {
            let far = Viewer::Infinite(d);
            each_knob(scene.shader(&m), &pts, &normals, far).unwrap();
            batch_matches(
                "FastInvSqrt",
                &scene.shader(&m).normalizer::<FastInvSqrt>(),
                &pts,
                &normals,
                far,
            )
            .unwrap();
        }
    }
    // The light sums' batch through the same kernel, checked by `batch_matches` above; and a
    // point's sums with the viewer at infinity are those of a local eye where that is exact.
    let m = material(Specular::Phong);
    let sums: LightSums<f32, 3> = scene
        .shader(&m)
        .light_sums(Vec3::ZERO, UP, Viewer::GL_INFINITE);
    assert_eq!(sums, scene.shader(&m).light_sums(Vec3::ZERO, UP, Vec3::Z));
    assert!(sums.specular != Spectrum::ZERO);
}
