//! Decision 16: a spot light's cone multiplies the light's factor `f_l`. Its edge cases as the
//! crate docs state them, each asserted exactly where the model gives an exact answer (a point
//! outside the cone sees no light at all, exponent 0 inside is factor 1, cutoff 180 is no cone)
//! and on every path (one point, a batch, the light sums, the effect selections). Accuracy is
//! `tests/reference.rs`' (the `spot` rows) and `tests/tolerance.rs`' (the strategies draw
//! cones); this file holds the semantics.

use phong::{
    Attenuation, Cone, ConeShape, DiffuseSpecular, Light, Material, Rgb, Scene, Spectrum, Terms,
    Vec3, spot,
};
use phong_testkit::batch::batch_matches;

/// A lamp 4 above the origin shining down, a grey material and a few points and normals on the
/// plane z = 0 at increasing angles from the axis (0°, 14°, 27°, 37°, 45°, 63°).
fn parts() -> (Light<f32, 3>, Material<f32, 3>, Vec<Vec3<f32>>) {
    let lamp = Light::point(
        Vec3::new(0.0, 0.0, 4.0),
        Rgb::splat(1.0),
        Attenuation::clamped(1.0, 0.0, 0.01).unwrap(),
    )
    .unwrap();
    let m = Material::new(Rgb::splat(0.1), Rgb::splat(0.6), Rgb::splat(0.3), 10.0).unwrap();
    let points = [0.0, 1.0, 2.0, 3.0, 4.0, 8.0]
        .map(|x| Vec3::new(x, 0.0, 0.0))
        .to_vec();
    (lamp, m, points)
}

const UP: Vec3<f32> = Vec3::Z;
const EYE: Vec3<f32> = Vec3::new(1.0, 1.0, 5.0);

fn shade(light: Light<f32, 3>, m: &Material<f32, 3>, p: Vec3<f32>) -> Spectrum<f32, 3> {
    let lights = [light];
    let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
    scene.shade(m, p, UP, EYE)
}

fn dark(m: &Material<f32, 3>, p: Vec3<f32>) -> Spectrum<f32, 3> {
    let lamp = Light::point(Vec3::new(0.0, 0.0, 4.0), Rgb::splat(0.0), Attenuation::NONE).unwrap();
    shade(lamp, m, p)
}

#[test]
fn outside_the_cone_is_no_light_and_exponent_zero_inside_is_the_bare_light() {
    let (lamp, m, points) = parts();
    // Cutoff 30°: the points at 0°, 14° and 27° are inside, those at 37° and beyond outside.
    let spot_lamp = lamp.with_cone(Cone::gl(-UP, 0.0, 30.0).unwrap());
    for (k, &p) in points.iter().enumerate() {
        let got = shade(spot_lamp, &m, p);
        let want = if k < 3 {
            shade(lamp, &m, p)
        } else {
            dark(&m, p)
        };
        assert_eq!(got, want, "point {k} at {p:?}");
    }
}

#[test]
fn cutoff_180_is_no_cone_and_the_spot_factor_multiplies_f() {
    let (lamp, _, points) = parts();
    assert_eq!(lamp.with_cone(Cone::gl(-UP, 77.0, 180.0).unwrap()), lamp);
    assert!(Cone::gl(-UP, 77.0_f32, 180.0).unwrap().is_open());
    // reach's factor is att · spot, with spot = c^e for c = −r̂·â.
    let e = 3.0;
    let coned = lamp.with_cone(Cone::gl(-UP, e, 60.0).unwrap());
    for &p in &points[..5] {
        let bare = lamp.reach(p).unwrap();
        let c = -bare.direction.dot(-UP);
        let f = coned.reach(p).unwrap().factor;
        let want = bare.factor * c.powf(e);
        assert!(
            (f - want).abs() <= 4.0 * f32::EPSILON * want,
            "{p:?}: {f} against {want}"
        );
    }
}

#[test]
fn the_smooth_cone_is_full_inside_zero_outside_and_monotone_between() {
    let down = Vec3::new(0.0_f64, 0.0, -1.0);
    let cone = Cone::smooth(down, 0.3, 0.6).unwrap();
    let (ci, co) = (0.3_f64.cos(), 0.6_f64.cos());
    assert_eq!(cone.factor(1.0), 1.0);
    assert_eq!(cone.factor(ci), 1.0); // at the inner angle, t = 1 exactly (clamped)
    assert_eq!(cone.factor(co), 0.0); // at the outer one, c − cos(outer) = 0
    assert_eq!(cone.factor(-1.0), 0.0);
    let mut last = 0.0;
    for k in 0..=1000 {
        let c = co + (ci - co) * f64::from(k) / 1000.0;
        let f = spot(&cone, c);
        assert!(
            f >= last && (0.0..=1.0).contains(&f),
            "{c}: {f} after {last}"
        );
        last = f;
    }
    // Midway in the cosine, t = ½: a quarter.
    assert!((cone.factor(f64::midpoint(ci, co)) - 0.25).abs() < 1e-15);
    // The floor on cos(inner) − cos(outer): two angles 10⁻⁶ apart give scale 1000, not 10⁶⁺.
    let steep = Cone::smooth(down, 0.5, 0.500_001).unwrap();
    let ConeShape::Smooth { scale, .. } = *steep.shape() else {
        unreachable!()
    };
    assert_eq!(scale, 1.0 / phong::SMOOTH_EDGE_FLOOR);
}

#[test]
fn a_directional_spot_has_one_factor_everywhere() {
    let (_, m, points) = parts();
    let sun = Light::directional(Vec3::new(0.0, 0.0, 1.0), Rgb::splat(1.0)).unwrap();
    // The cone's axis 20° off the light's direction, exponent 2: spot = cos²20° at every point.
    let a = 20_f32.to_radians();
    let coned = sun.with_cone(Cone::gl(Vec3::new(a.sin(), 0.0, -a.cos()), 2.0, 45.0).unwrap());
    let f = coned.reach(Vec3::ZERO).unwrap().factor;
    assert!((f - a.cos().powi(2)).abs() < 4.0 * f32::EPSILON);
    for &p in &points {
        assert_eq!(coned.reach(p).unwrap().factor, f);
    }
    // Outside (cutoff 10°): the directional light adds nothing anywhere.
    let away = sun.with_cone(Cone::gl(Vec3::new(a.sin(), 0.0, -a.cos()), 2.0, 10.0).unwrap());
    for &p in &points {
        assert_eq!(shade(away, &m, p), dark(&m, p));
    }
}

#[test]
fn every_path_agrees_and_the_cone_is_its_own_term() {
    let (lamp, m, points) = parts();
    let gl = Cone::gl(-UP, 5.0, 35.0).unwrap();
    let second_bare =
        Light::point(Vec3::new(3.0, 0.0, 3.0), Rgb::splat(0.7), Attenuation::NONE).unwrap();
    let second = second_bare.with_cone(Cone::smooth(Vec3::new(-1.0, 0.0, -1.0), 0.2, 0.9).unwrap());
    let lights = [lamp.with_cone(gl), second];
    let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
    assert!(scene.effects(&m).spot && scene.effects(&m).attenuation);
    // A cone is its own term: the second light alone has a cone and no attenuation.
    let one = [second];
    let effects = Scene::new(Rgb::splat(0.5), &one).unwrap().effects(&m);
    assert!(effects.spot && !effects.attenuation, "{effects:?}");
    let shader = scene.shader(&m);
    let normals = vec![UP; points.len()];
    // The batch (and the light sums' batch) of each selection is its one point, bit for bit.
    batch_matches("FromData", &shader, &points, &normals, EYE).unwrap();
    for &p in &points {
        assert_eq!(shader.shade(p, UP, EYE), scene.shade(&m, p, UP, EYE));
    }
    // A set without the spot term takes spot = 1 (decision 16): the same lights without their
    // cones; one without attenuation takes att = 1: the same lights without attenuation; one
    // without either (`DiffuseSpecular`) f_l = 1.
    let unattenuated =
        Light::point(Vec3::new(0.0, 0.0, 4.0), Rgb::splat(1.0), Attenuation::NONE).unwrap();
    let lights_of = (
        [lamp, second_bare],
        [unattenuated.with_cone(gl), second],
        [unattenuated, second_bare],
    );
    let other = |ls| Scene::new(Rgb::splat(0.5), ls).unwrap();
    let (no_cones, no_attenuation, bare) = (
        other(&lights_of.0),
        other(&lights_of.1),
        other(&lights_of.2),
    );
    let e = no_attenuation.effects(&m);
    assert!(!e.attenuation && e.spot, "{e:?}");
    type NoSpot = Terms<true, true, true, true, true>;
    type SpotOnly = Terms<true, true, true, false, true, true>;
    let (no_spot, spot_only, neither) = (
        shader.effects::<NoSpot>(),
        shader.effects::<SpotOnly>(),
        shader.effects::<DiffuseSpecular>(),
    );
    for &p in &points {
        let want = no_cones.shade(&m, p, UP, EYE);
        assert_eq!(no_spot.shade(p, UP, EYE), want, "{p:?}");
        let want = no_attenuation.shade(&m, p, UP, EYE);
        assert_eq!(spot_only.shade(p, UP, EYE), want, "{p:?}");
        let want = bare
            .shader(&m)
            .effects::<DiffuseSpecular>()
            .shade(p, UP, EYE);
        assert_eq!(neither.shade(p, UP, EYE), want, "{p:?}");
    }
    batch_matches("no cones", &no_spot, &points, &normals, EYE).unwrap();
    batch_matches("cones only", &spot_only, &points, &normals, EYE).unwrap();
    batch_matches("DiffuseSpecular", &neither, &points, &normals, EYE).unwrap();
}

#[test]
fn invalid_cones_are_refused_by_name() {
    use phong::{Field, Problem};
    let e = Cone::gl(Vec3::ZERO, 1.0_f32, 30.0).unwrap_err();
    assert_eq!(e.field(), Field::SpotDirection);
    let e = Cone::gl(-UP, 129.0, 30.0).unwrap_err();
    assert_eq!(e.field(), Field::SpotExponent);
    let e = Cone::gl(-UP, -0.5, 30.0).unwrap_err();
    assert_eq!(e.problem(), Problem::Negative);
    // GL's ranges are closed: exponent 0 and 128, cutoff 0 and 90 (and 180) are taken.
    for (exponent, cutoff) in [(0.0, 0.0), (128.0, 90.0), (128.0, 180.0)] {
        assert!(
            Cone::gl(-UP, exponent, cutoff).is_ok(),
            "{exponent}, {cutoff}"
        );
    }
    // Cutoff 180 made directly (not through `Light::with_cone`, which drops it) is a cone whose
    // factor is 1 for every cosine, whatever the exponent.
    let open = Cone::gl(-UP, 7.0, 180.0).unwrap();
    assert!(open.is_open());
    for c in [-1.0, -0.3, 0.0, 0.4, 1.0] {
        assert_eq!(open.factor(c), 1.0, "cos {c}");
    }
    // cos(90°) is exactly 0 (not cos of a rounded π/2, 6·10⁻¹⁷): with cutoff 90 and exponent 0
    // a point at 90° from the axis is inside, with factor 0⁰ = 1, one just beyond it dark;
    // `spot` is the cone's `factor`.
    let half = Cone::gl(-UP, 0.0_f32, 90.0).unwrap();
    let ConeShape::Gl { cos_cutoff, .. } = *half.shape() else {
        unreachable!("an OpenGL cone")
    };
    assert_eq!(cos_cutoff.to_bits(), 0);
    for (c, want) in [(0.0, 1.0), (-1e-30, 0.0), (0.5, 1.0)] {
        assert_eq!((half.factor(c), spot(&half, c)), (want, want), "cos {c}");
    }
    let gl = Cone::gl(-UP, 2.0_f32, 60.0).unwrap();
    assert_eq!((spot(&gl, 0.75), spot(&gl, 0.25)), (0.5625, 0.0));
    // A −0 parameter is stored as +0 (what a file written back says), for both cones.
    let zero = Cone::gl(-UP, -0.0_f32, -0.0).unwrap();
    let ConeShape::Gl {
        exponent, cutoff, ..
    } = *zero.shape()
    else {
        unreachable!("an OpenGL cone")
    };
    assert!(exponent.is_sign_positive() && cutoff.is_sign_positive());
    let smooth = Cone::smooth(-UP, -0.0_f32, 0.5).unwrap();
    let ConeShape::Smooth { inner, .. } = *smooth.shape() else {
        unreachable!("a smooth cone")
    };
    assert!(inner.is_sign_positive());
    let e = Cone::gl(-UP, 1.0, 90.5).unwrap_err();
    assert_eq!(
        (e.field(), e.problem()),
        (Field::SpotCutoff, Problem::NotACutoff)
    );
    let e = Cone::gl(-UP, 1.0, f32::NAN).unwrap_err();
    assert_eq!(
        (e.field(), e.problem()),
        (Field::SpotCutoff, Problem::NotFinite)
    );
    let e = Cone::smooth(-UP, 0.0, 1.6).unwrap_err();
    assert_eq!(e.field(), Field::ConeOuter);
    let e = Cone::smooth(-UP, 0.7, 0.7).unwrap_err();
    assert_eq!(e.field(), Field::ConeInner);
    assert!(Cone::smooth(-UP, 0.0, core::f32::consts::FRAC_PI_2).is_ok());
    // The fixed-point path's power is repeated squaring: an OpenGL exponent must be an
    // integer there (as ν), and is refused by name, with the light, otherwise.
    let (lamp, _, _) = parts();
    let m = Material::new(Rgb::splat(0.1), Rgb::splat(0.6), Rgb::splat(0.3), 10.0).unwrap();
    let lights = [lamp, lamp.with_cone(Cone::gl(-UP, 1.5, 30.0).unwrap())];
    let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
    let e = phong::fixed::Shader::<3, 2>::new(&scene, &m).unwrap_err();
    assert_eq!(
        (e.field(), e.problem(), e.light(), e.value()),
        (Field::SpotExponent, Problem::NotInteger, Some(1), 1.5)
    );
    let lights = [lamp.with_cone(Cone::gl(-UP, 2.0, 30.0).unwrap())];
    let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
    assert!(phong::fixed::Shader::<3, 1>::new(&scene, &m).is_ok());
}

/// The fixed-point path shades spot lights (decision 16; the fixed-point `Shader::shade`
/// docs state its error): one ulp-scale step inside an OpenGL cone's edge is lit and one
/// outside is the constant part alone, as in f64; inside, both cones and a directional spot
/// light agree with f64 within the stated bound; a set without cones is the scene without
/// them, bit for bit.
#[test]
fn the_fixed_point_path_shades_cones() {
    use phong::fixed::{Direction, Point, Shader};
    let m = Material::new(Rgb::splat(0.1), Rgb::splat(0.6), Rgb::splat(0.3), 10.0).unwrap();
    let at = Vec3::new(0.0_f64, 0.0, 1.0);
    let plain = Light::point(at, Rgb::splat(1.0), Attenuation::NONE).unwrap();
    let q = |x: f64| x * f64::from(phong::fixed::ONE);
    let (up, eye) = (Direction::from_raw([0, 0, 1]), Vec3::new(0.3, 0.2, 3.0));
    let fixed_eye = Point::new(eye).unwrap();
    // Points on z = 0 at cosine c to the lamp's axis −z: x = √(1/c² − 1).
    let at_cosine = |c: f64| Vec3::new((1.0 / (c * c) - 1.0).sqrt(), 0.0, 0.0);
    // cos 60° = 0.5: 10⁻⁴ either side, far beyond the kernel's cosine error (below 2⁻²²)
    // and far inside the f64 rounding of the cutoff's cosine.
    let gl = plain.with_cone(Cone::gl(Vec3::new(0.0, 0.0, -1.0), 5.0, 60.0).unwrap());
    let smooth = plain.with_cone(Cone::smooth(Vec3::new(0.0, 0.0, -1.0), 0.3, 0.9).unwrap());
    let sun = Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::splat(1.0))
        .unwrap()
        .with_cone(Cone::gl(Vec3::new(0.3, -0.6, -0.8), 3.0, 30.0).unwrap());
    let scale = match *smooth.cone().unwrap().shape() {
        ConeShape::Smooth { scale, .. } => scale,
        _ => unreachable!("a smooth cone"),
    };
    for (light, sigma, cosines) in [
        // The spot error of the fixed-point docs, as a fraction of the light's share.
        (
            gl,
            5.0 * 2f64.powi(-21) + 2f64.powi(-20),
            [0.5001, 0.7, 0.95],
        ),
        (
            smooth,
            scale * 2f64.powi(-20) + 2f64.powi(-18),
            [0.65, 0.8, 0.97],
        ),
        (sun, 3.0 * 2f64.powi(-21) + 2f64.powi(-20), [0.5, 0.7, 0.95]),
    ] {
        let lights = [light];
        let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
        let shader = Shader::<3, 1>::new(&scene, &m).unwrap();
        for c in cosines {
            let p = at_cosine(c);
            let got = shader.shade(Point::new(p).unwrap(), up, fixed_eye);
            let exact = scene.shade(&m, p, Vec3::Z, eye);
            let b = scene.shader(&m).bound(p);
            for k in 0..3 {
                // B·(2⁻²⁰ + ν·2⁻²¹) + 7 units of 2⁻²⁴ (one light) + the cone's σ·I·(R_d + R_w).
                let tol = b[k] * (2f64.powi(-20) + 10.0 * 2f64.powi(-21))
                    + 7.0 * 2f64.powi(-24)
                    + sigma * 0.9;
                let diff = (f64::from(got[k]) - q(exact[k])).abs() / q(1.0);
                assert!(
                    diff <= tol,
                    "c = {c}: {got:?} vs {exact:?} ({diff:e} > {tol:e})"
                );
                assert!(exact[k] > 0.05 + 1e-3, "c = {c}: lit");
            }
        }
    }
    // Just outside the OpenGL edge: the constant part alone, in both paths.
    let lights = [gl];
    let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
    let p = at_cosine(0.4999);
    let got = Shader::<3, 1>::new(&scene, &m)
        .unwrap()
        .shade(Point::new(p).unwrap(), up, fixed_eye);
    assert_eq!(got, [q(0.05).round() as u32; 3]);
    assert_eq!(scene.shade(&m, p, Vec3::Z, eye), Spectrum::splat(0.05));
    // A set without cones ignores them: the scene without the cone, bit for bit.
    let bare = [plain];
    let bare = Shader::<3, 1>::new(&Scene::new(Rgb::splat(0.5), &bare).unwrap(), &m).unwrap();
    let coned = Shader::<3, 1, Terms<true, true, true, true, true>>::new(&scene, &m).unwrap();
    for c in [0.3, 0.4999, 0.7] {
        let p = Point::new(at_cosine(c)).unwrap();
        assert_eq!(coned.shade(p, up, fixed_eye), bare.shade(p, up, fixed_eye));
    }
}

/// The cone test is `c ≥ cos(cutoff)` (GL 2.1 §2.14.1): with cutoff 0 only the axis is lit,
/// and a point exactly on it is, in floating point and in fixed point (whose axis-aligned unit
/// vectors are exact); a set without cones ignores a directional light's cone as a positional
/// light's.
#[test]
fn the_cone_test_includes_its_edge_and_a_set_without_cones_ignores_every_cone() {
    use phong::fixed::{Direction, Point, Shader};
    let m = Material::new(Rgb::splat(0.0), Rgb::splat(0.5), Rgb::splat(0.0), 1.0).unwrap();
    let lamp = Light::point(
        Vec3::new(0.0_f32, 0.0, 1.0),
        Rgb::splat(1.0),
        Attenuation::NONE,
    )
    .unwrap()
    .with_cone(Cone::gl(-UP, 1.0, 0.0).unwrap());
    let lights = [lamp];
    let scene = Scene::new(Rgb::splat(0.0), &lights).unwrap();
    assert_eq!(scene.shade(&m, Vec3::ZERO, UP, EYE), Spectrum::splat(0.5));
    let o = Point::new(Vec3::<f32>::ZERO).unwrap();
    let fixed = Shader::<3, 1>::new(&scene, &m).unwrap();
    let up = Direction::from_raw([0, 0, 1]);
    assert_eq!(fixed.shade(o, up, Point::new(EYE).unwrap()), [1 << 23; 3]);
    // Off the axis: dark in both.
    let off = Vec3::new(0.01, 0.0, 0.0);
    assert_eq!(scene.shade(&m, off, UP, EYE), Spectrum::ZERO);
    let fixed_off = Point::new(off).unwrap();
    assert_eq!(fixed.shade(fixed_off, up, Point::new(EYE).unwrap()), [0; 3]);
    // A directional light whose cone leaves every point dark, under a set without cones:
    // the bare light.
    let sun = Light::directional(UP, Rgb::splat(1.0)).unwrap();
    let coned = [sun.with_cone(Cone::gl(Vec3::X, 1.0, 10.0).unwrap())];
    let coned = Scene::new(Rgb::splat(0.0), &coned).unwrap();
    assert_eq!(coned.shade(&m, Vec3::ZERO, UP, EYE), Spectrum::ZERO);
    type NoCones = Terms<true, true, true, true, true>;
    let bare = coned
        .shader(&m)
        .effects::<NoCones>()
        .shade(Vec3::ZERO, UP, EYE);
    assert_eq!(bare, Spectrum::splat(0.5));
    let fixed = Shader::<3, 1>::new(&coned, &m).unwrap();
    assert_eq!(fixed.shade(o, up, o), [0; 3]);
    let bare = Shader::<3, 1, NoCones>::new(&coned, &m).unwrap();
    assert_eq!(bare.shade(o, up, o), [1 << 23; 3]);
}

/// Decision 18: with ν = 0 an attenuated spot light adds `f·I·R_w` of specular light wherever
/// it reaches the point from in front, whatever the highlight's cosine (GL's `0⁰ = 1`), for
/// Phong and Blinn–Phong alike — Mesa's fixed-function vertex program gives
/// `(n·VP)^(n·VP)·R_w` here instead. Exact: λ, f and the power are each exactly representable.
#[test]
fn shininess_zero_under_an_attenuated_spot_light_is_gl_s_zero_to_the_zero() {
    // The light straight above at distance 2 (n·VP = 1), f = 1/(1 + 0·2 + 0.25·4) = ½, inside
    // its cone's axis (spot = 1 for any exponent); the eye below the surface, so that v·s < 0
    // and n·h < 0: the highlight's cosine is clamped to 0 and 0⁰ = 1.
    let lamp = Light::point(
        Vec3::new(0.0_f32, 0.0, 2.0),
        Rgb::splat(1.0),
        Attenuation::opengl(1.0, 0.0, 0.25).unwrap(),
    )
    .unwrap()
    .with_cone(Cone::gl(-UP, 16.0, 30.0).unwrap());
    let lights = [lamp];
    let scene = Scene::new(Rgb::splat(0.0), &lights).unwrap();
    let below = Vec3::new(0.0, 0.0, -5.0);
    for model in [phong::Specular::Phong, phong::Specular::BlinnPhong] {
        let m = Material::new(Rgb::splat(0.0), Rgb::splat(0.25), Rgb::splat(0.5), 0.0)
            .unwrap()
            .with_specular_model(model);
        let got = scene.shade(&m, Vec3::ZERO, UP, below);
        // f·I·(R_d·λ + R_w·0⁰) = ½·(0.25·1 + 0.5·1).
        assert_eq!(got, Rgb::splat(0.375), "{model:?}");
        // A light behind the surface gives no specular light, even with 0⁰ = 1 (n·VP ≤ 0).
        let back = scene.shade(&m, Vec3::ZERO, -UP, below);
        assert_eq!(back, Rgb::splat(0.0), "{model:?}");
        // GL's final clamp only where asked for.
        let bright = got * 4.0;
        assert_eq!(bright.saturate(), Rgb::splat(1.0));
    }
}
