//! The hard-case catalogue: geometry and parameters at the edges of the model as the crate docs state it (their numbered decisions), each output
//! checked for NaN and against decision 9's bounds, and every construction error.

use phong_testkit as support;

use phong::{
    Attenuation, Error, Light, Material, Mono, Problem, Real, Rgb, Scene, Spectrum, Specular, Vec3,
    attenuation, lambert, mirror, phong,
};
use support::*;

/// Runs a generic hard case for f32 and for f64.
macro_rules! both {
    ($($name:ident),* $(,)?) => {
        mod single { $( #[test] fn $name() { super::$name::<f32>(); } )* }
        mod double { $( #[test] fn $name() { super::$name::<f64>(); } )* }
    };
}

both!(
    light_behind_and_grazing,
    eye_behind_the_surface,
    shininess_zero_and_ten_thousand,
    mirror_cosine_rounding_above_one,
    degenerate_geometry,
    vanishing_constant_term,
    extreme_lengths,
    huge_distance_inverse_square,
    construction_errors,
    many_lights_stay_bounded,
    fuzzer_finding_negative_zero,
    fuzzer_finding_subnormal_product,
);

fn f<T: Real>(x: f64) -> T {
    T::from_f64(x)
}

fn white<T: Real>() -> Rgb<T> {
    Spectrum::splat(T::ONE)
}

/// One white point light at `position`.
fn lamp<T: Real>(position: Vec3<T>, attenuation: Attenuation<T>) -> [Light<T, 3>; 1] {
    [Light::point(position, white(), attenuation).unwrap()]
}

/// A material with every term on.
fn shiny<T: Real>(nu: f64) -> Material<T, 3> {
    Material::new(
        Spectrum::splat(f(0.25)),
        Spectrum::splat(f(0.5)),
        Spectrum::splat(f(0.5)),
        f(nu),
    )
    .unwrap()
}

/// Shades, checks decision 9 and returns the result as f64.
fn shade_checked<T: Real>(
    what: &str,
    scene: &Scene<'_, T, 3>,
    m: &Material<T, 3>,
    p: Vec3<T>,
    n: Vec3<T>,
    e: Vec3<T>,
) -> [f64; 3] {
    let out = scene.shade(m, p, n, e);
    check_bounds(what, out, scene, m, p);
    assert_eq!(
        out,
        scene.shader(m).effects::<phong::Full>().shade(p, n, e),
        "{what}: reduced and full evaluation differ"
    );
    sp64(out)
}

fn ambient_only<T: Real>(scene: &Scene<'_, T, 3>, m: &Material<T, 3>) -> [f64; 3] {
    sp64(phong::ambient(scene.ambient(), m.ambient()))
}

fn light_behind_and_grazing<T: Real>() {
    let n = Vec3::<T>::Z;
    let behind = Vec3::new(f(1.0), T::ZERO, f(-1.0)).normalize();
    assert_eq!(lambert(n, behind), T::ZERO);
    assert_eq!(lambert(n, Vec3::X), T::ZERO, "grazing");
    assert_eq!(phong(n, behind, Vec3::Z, f(5.0)), T::ZERO);
    assert_eq!(
        phong(n, Vec3::X, -Vec3::X, f(5.0)),
        T::ZERO,
        "grazing, eye on the mirror direction"
    );
    for (what, pos) in [
        ("behind", Vec3::new(f(1.0), T::ZERO, f(-1.0))),
        ("grazing", Vec3::new(f(3.0), T::ZERO, T::ZERO)),
    ] {
        let lights = [Light::point(pos, white(), Attenuation::NONE).unwrap()];
        let scene = Scene::new(Spectrum::splat(f(0.5)), &lights).unwrap();
        let m = shiny::<T>(5.0);
        // The eye sits on the mirror direction of the light, where the highlight would be.
        let eye = Vec3::new(-pos.x, pos.y, -pos.z);
        let out = shade_checked(what, &scene, &m, Vec3::ZERO, n, eye);
        assert_eq!(out, ambient_only(&scene, &m), "{what}: only ambient light");
    }
}

fn eye_behind_the_surface<T: Real>() {
    let lights = lamp(Vec3::new(f(1.0), T::ZERO, f(1.0)), Attenuation::NONE);
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    let m = shiny::<T>(5.0);
    let front = shade_checked(
        "eye in front",
        &scene,
        &m,
        Vec3::ZERO,
        Vec3::Z,
        Vec3::new(f(-1.0), T::ZERO, f(1.0)),
    );
    // Below the surface but still on the mirror side: the model has no n·v test.
    let behind = shade_checked(
        "eye behind",
        &scene,
        &m,
        Vec3::ZERO,
        Vec3::Z,
        Vec3::new(f(-1.0), T::ZERO, f(-0.1)),
    );
    let matte = Material::new(Spectrum::ZERO, m.diffuse(), Spectrum::ZERO, T::ONE).unwrap();
    let diffuse = sp64(scene.shade(
        &matte,
        Vec3::ZERO,
        Vec3::Z,
        Vec3::new(f(-1.0), T::ZERO, f(-0.1)),
    ));
    let lambert_part = 0.5 * 0.5f64.sqrt();
    for i in 0..3 {
        assert_close(
            "diffuse part seen from behind",
            diffuse[i],
            lambert_part,
            8.0 * eps::<T>(),
        );
        assert!(front[i] > behind[i] && behind[i] >= diffuse[i]);
    }
}

fn shininess_zero_and_ten_thousand<T: Real>() {
    let n = Vec3::<T>::Z;
    let r = Vec3::new(f(1.0), T::ZERO, f(1.0)).normalize();
    // ν = 0: x⁰ = 1 wherever the light is in front, even for v·s ≤ 0.
    assert_eq!(phong(n, r, r, T::ZERO), T::ONE, "v·s = 0");
    assert_eq!(phong(n, r, -Vec3::X, T::ZERO), T::ONE, "v·s < 0");
    assert_eq!(phong(n, -r, -Vec3::X, T::ZERO), T::ZERO, "light behind");
    let lights = lamp(Vec3::new(f(1.0), T::ZERO, f(1.0)), Attenuation::NONE);
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    let zero = shade_checked(
        "ν = 0",
        &scene,
        &shiny::<T>(0.0),
        Vec3::ZERO,
        n,
        Vec3::new(f(1.0), T::ZERO, f(1.0)),
    );
    let diffuse = 0.5 * 0.5f64.sqrt();
    for b in zero {
        assert_close("ν = 0: diffuse + I·R_w", b, diffuse + 0.5, 8.0 * eps::<T>());
    }
    // ν = 10⁴: exactly 1 on the mirror direction, 0 where the base underflows, never above 1.
    assert_eq!(phong(n, n, n, f(1e4)), T::ONE);
    let off = phong(n, n, Vec3::new(f(0.1), T::ZERO, T::ONE).normalize(), f(1e4));
    assert!(
        off >= T::ZERO && off < f(1e-20),
        "0.995^10⁴ ≈ 2·10⁻²² but got {off}"
    );
    for eye in [
        Vec3::new(f(-1.0), T::ZERO, f(1.0)),
        Vec3::new(f(-1.0), f(1e-3), f(1.0)),
        Vec3::Z,
    ] {
        shade_checked("ν = 10⁴", &scene, &shiny::<T>(1e4), Vec3::ZERO, n, eye);
    }
}

fn mirror_cosine_rounding_above_one<T: Real>() {
    // Search a fixed grid for unit n, r whose computed v·s exceeds 1 with v = normalize(s).
    let mut found = 0;
    for i in 1..400 {
        let a = f::<T>(f64::from(i) * 0.0123);
        let n = Vec3::new(a.sqrt(), f(0.3), T::ONE).normalize();
        let r = Vec3::new(f(0.2), a, f(0.9)).normalize();
        let s = mirror(n, r);
        let v = s.normalize();
        if v.dot(s) > T::ONE && n.dot(r) > T::ZERO {
            found += 1;
            let high = phong(n, r, v, f(1e4));
            assert_eq!(
                high,
                T::ONE,
                "a base rounded above 1 is clamped to 1, so ν cannot amplify it"
            );
        }
    }
    assert!(
        found > 0,
        "the grid has no case of v·s > 1; widen it so the case is exercised"
    );
}

fn degenerate_geometry<T: Real>() {
    let p = Vec3::new(f(1.0), f(2.0), f(3.0));
    let lamp = Light::point(
        p + Vec3::Z,
        white(),
        Attenuation::clamped(T::ONE, f(0.5), f(0.25)).unwrap(),
    )
    .unwrap();
    let at_p = Light::point(p, white(), Attenuation::INVERSE_SQUARE).unwrap();
    let m = shiny::<T>(10.0);
    let eye = p + Vec3::new(T::ZERO, T::ONE, T::ONE);
    let one = [lamp];
    let both = [lamp, at_p];
    let scene = Scene::new(Spectrum::splat(f(0.1)), &both).unwrap();
    // Zero normal: no diffuse, no specular.
    assert_eq!(
        shade_checked("zero normal", &scene, &m, p, Vec3::ZERO, eye),
        ambient_only(&scene, &m)
    );
    // Light at P: nothing from that light.
    let alone = Scene::new(Spectrum::splat(f(0.1)), &one).unwrap();
    assert_eq!(
        shade_checked("light at P", &scene, &m, p, Vec3::Z, eye),
        sp64(alone.shade(&m, p, Vec3::Z, eye))
    );
    // Eye at P: no specular.
    let matte = Material::new(m.ambient(), m.diffuse(), Spectrum::ZERO, m.shininess()).unwrap();
    assert_eq!(
        shade_checked("eye at P", &scene, &m, p, Vec3::Z, p),
        sp64(scene.shade(&matte, p, Vec3::Z, eye))
    );
    // Non-finite geometry is treated as degenerate, never NaN.
    let nan = Vec3::splat(f(f64::NAN));
    for (what, pt, nn, ee) in [
        ("NaN point", nan, Vec3::Z, eye),
        ("NaN normal", p, nan, eye),
        ("NaN eye", p, Vec3::Z, nan),
    ] {
        let out = sp64(scene.shade(&m, pt, nn, ee));
        assert!(
            out.iter().all(|b| b.is_finite() && *b >= 0.0),
            "{what}: {out:?}"
        );
    }
}

fn vanishing_constant_term<T: Real>() {
    for c in [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [0.0, 1.0, 1.0]] {
        let a = Attenuation::clamped(f(c[0]), f(c[1]), f(c[2])).unwrap();
        let tiny = T::MIN_POSITIVE * T::EPSILON;
        for d in [T::ZERO, tiny, T::MIN_POSITIVE, f(1e-20), f(1e-6), f(0.5)] {
            assert_eq!(
                attenuation(&a, d),
                T::ONE,
                "c = {c:?}, d = {d}: the denominator is ≤ 1, so the factor is 1"
            );
        }
        assert!(attenuation(&a, f(2.0)) < T::ONE);
        let e = Attenuation::<T>::opengl(f(c[0]), f(c[1]), f(c[2])).unwrap_err();
        assert_eq!(
            (e.field(), e.problem()),
            (
                phong::Field::AttenuationConstant,
                Problem::TooSmall {
                    min: 1.0 / phong::value_limit::<T>().to_f64()
                }
            )
        );
    }
    let lights = lamp(
        Vec3::new(T::ZERO, T::ZERO, T::MIN_POSITIVE),
        Attenuation::INVERSE_SQUARE,
    );
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    let m = shiny::<T>(5.0);
    let out = shade_checked(
        "light 1 MIN_POSITIVE above P, c0 = 0",
        &scene,
        &m,
        Vec3::ZERO,
        Vec3::Z,
        Vec3::Z,
    );
    for b in out {
        assert_close("unattenuated head-on light", b, 1.0, 4.0 * eps::<T>());
    }
}

fn extreme_lengths<T: Real>() {
    // f32: 1e-40 (subnormal, its square underflows) and 1e30 (its square overflows); for f64
    // the same situations at 1e-310 and 1e300.
    let (tiny, huge) = if T::MANTISSA_DIGITS == 24 {
        (1e-40, 1e30)
    } else {
        (1e-310, 1e300)
    };
    let dir = Vec3::new(f::<T>(1.0), f(2.0), f(2.0)); // length 3
    for scale in [tiny, huge] {
        let long = dir * f(scale / 3.0);
        let (u, len) = long.normalize_and_length().unwrap();
        assert_close("length", len.to_f64(), long.length().to_f64(), 0.0);
        assert_close(
            "length",
            len.to_f64(),
            scale,
            4.0 * eps::<T>() * scale + 4.0 * eta::<T>(),
        );
        // A subnormal input carries fewer bits: its own rounding to T dominates there.
        let input_rounding = 2.0 * eta::<T>() / (scale / 3.0);
        approx::assert_abs_diff_eq!(
            Vec3::from(v64(u)),
            Vec3::new(1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0),
            epsilon = 4.0 * eps::<T>() + input_rounding
        );
    }
    // In the evaluator: a normal of each length, a light and an eye at each distance.
    let m = shiny::<T>(20.0);
    let reference = {
        let lights = lamp(Vec3::new(T::ZERO, T::ZERO, T::ONE), Attenuation::NONE);
        let scene = Scene::new(Spectrum::splat(f(0.1)), &lights).unwrap();
        sp64(scene.shade(&m, Vec3::ZERO, Vec3::Z, Vec3::Z))
    };
    for scale in [tiny, huge] {
        let s = f::<T>(scale);
        let lights =
            [Light::point(Vec3::new(T::ZERO, T::ZERO, s), white(), Attenuation::NONE).unwrap()];
        let scene = Scene::new(Spectrum::splat(f(0.1)), &lights).unwrap();
        let out = shade_checked(
            "extreme lengths",
            &scene,
            &m,
            Vec3::ZERO,
            Vec3::new(T::ZERO, T::ZERO, s),
            Vec3::new(T::ZERO, T::ZERO, s),
        );
        assert_eq!(
            out, reference,
            "scale {scale:e}: directions are exact, so the result is too"
        );
    }
}

fn huge_distance_inverse_square<T: Real>() {
    // f32: d = 1e20, d² = 1e40 overflows, but 1/d² = 1e-40 is a (subnormal) f32.
    let d = if T::MANTISSA_DIGITS == 24 {
        1e20
    } else {
        1e160
    };
    let dt = f::<T>(d);
    let got = attenuation(&Attenuation::INVERSE_SQUARE, dt).to_f64();
    // (1/d)/d in f64: exact to 2 roundings for f32's d; for f64's d both are subnormal-range
    // operations of the reference itself, so its error (2η) joins the tolerance.
    let exact = (1.0 / dt.to_f64()) / dt.to_f64();
    // The scaled evaluation has five operations; the result is subnormal, so each adds at most
    // η absolute on top of the relative ε.
    assert_close(
        "1/d² at a huge d",
        got,
        exact,
        5.0 * (eps::<T>() * exact + eta::<T>()) + 2.0 * eta::<f64>(),
    );
    assert!(got > 0.0, "a representable factor must not flush to 0");
    let lights = [Light::point(
        Vec3::new(T::ZERO, T::ZERO, dt),
        Spectrum::splat(f(1e3)),
        Attenuation::INVERSE_SQUARE,
    )
    .unwrap()];
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    shade_checked(
        "inverse square far away",
        &scene,
        &shiny::<T>(5.0),
        Vec3::ZERO,
        Vec3::Z,
        Vec3::Z,
    );
    // Monotone across the switch to the scaled form.
    let mut prev = T::ONE;
    for k in 0..2000 {
        let x = dt * f(0.5 + k as f64 * 1e-3);
        let y = attenuation(&Attenuation::INVERSE_SQUARE, x);
        assert!(y <= prev, "not monotone at {x}: {prev} then {y}");
        prev = y;
    }
}

fn expect_err<T>(
    what: &str,
    r: Result<T, Error>,
    field: phong::Field,
    index: Option<usize>,
    problem: Problem,
) -> Error {
    let Err(e) = r else {
        panic!("{what}: accepted")
    };
    assert_eq!(
        (e.field(), e.index(), e.problem()),
        (field, index, problem),
        "{what}: {e}"
    );
    e
}

fn construction_errors<T: Real>() {
    let bad = [
        (f64::NAN, Problem::NotFinite),
        (f64::INFINITY, Problem::NotFinite),
        (f64::NEG_INFINITY, Problem::NotFinite),
        (-0.5, Problem::Negative),
    ];
    let ok = Spectrum::<T, 3>::splat(f(0.5));
    for (x, problem) in bad {
        let mut s = ok;
        s[2] = f(x);
        let e = expect_err(
            "ambient",
            Material::new(s, ok, ok, T::ONE),
            phong::Field::MaterialAmbient,
            Some(2),
            problem,
        );
        assert!(
            e.value().is_nan() == x.is_nan() && (x.is_nan() || e.value() == x),
            "the error carries the value"
        );
        expect_err(
            "diffuse",
            Material::new(ok, s, ok, T::ONE),
            phong::Field::MaterialDiffuse,
            Some(2),
            problem,
        );
        expect_err(
            "specular",
            Material::new(ok, ok, s, T::ONE),
            phong::Field::MaterialSpecular,
            Some(2),
            problem,
        );
        expect_err(
            "shininess",
            Material::new(ok, ok, ok, f(x)),
            phong::Field::MaterialShininess,
            None,
            problem,
        );
        expect_err(
            "scene ambient",
            Scene::new(s, &[]),
            phong::Field::SceneAmbient,
            Some(2),
            problem,
        );
        expect_err(
            "intensity",
            Light::directional(Vec3::Z, s),
            phong::Field::LightIntensity,
            Some(2),
            problem,
        );
        expect_err(
            "intensity",
            Light::point(Vec3::Z, s, Attenuation::NONE),
            phong::Field::LightIntensity,
            Some(2),
            problem,
        );
        expect_err(
            "c0",
            Attenuation::clamped(f(x), T::ONE, T::ONE),
            phong::Field::AttenuationConstant,
            None,
            problem,
        );
        expect_err(
            "c1",
            Attenuation::opengl(T::ONE, f(x), T::ONE),
            phong::Field::AttenuationLinear,
            None,
            problem,
        );
        expect_err(
            "c2",
            Attenuation::clamped(T::ONE, T::ONE, f(x)),
            phong::Field::AttenuationQuadratic,
            None,
            problem,
        );
        if problem == Problem::NotFinite {
            let p = Vec3::new(T::ZERO, f(x), T::ZERO);
            expect_err(
                "position",
                Light::point(p, ok, Attenuation::NONE),
                phong::Field::LightPosition,
                Some(1),
                problem,
            );
            expect_err(
                "direction",
                Light::directional(p, ok),
                phong::Field::LightDirection,
                Some(1),
                problem,
            );
        }
    }
    expect_err(
        "all zero",
        Attenuation::<T>::clamped(T::ZERO, T::ZERO, T::ZERO),
        phong::Field::AttenuationConstant,
        None,
        Problem::AllZero,
    );
    let min = 1.0 / phong::value_limit::<T>().to_f64();
    expect_err(
        "OpenGL c0 = 0",
        Attenuation::<T>::opengl(T::ZERO, T::ONE, T::ONE),
        phong::Field::AttenuationConstant,
        None,
        Problem::TooSmall { min },
    );
    expect_err(
        "zero direction",
        Light::directional(Vec3::ZERO, ok),
        phong::Field::LightDirection,
        None,
        Problem::ZeroLength,
    );
    // Limits that keep products finite.
    let limit = phong::value_limit::<T>();
    let too_big = Spectrum::splat(limit * f(2.0));
    let lim = limit.to_f64();
    expect_err(
        "huge coefficient",
        Material::new(too_big, ok, ok, T::ONE),
        phong::Field::MaterialAmbient,
        Some(0),
        Problem::TooLarge { limit: lim },
    );
    let half = Spectrum::splat(limit * f(0.75));
    expect_err(
        "R_d + R_w",
        Material::new(ok, half, half, T::ONE),
        phong::Field::MaterialReflectance,
        Some(0),
        Problem::TooLarge { limit: lim },
    );
    let strong = [
        Light::directional(Vec3::Z, half).unwrap(),
        Light::directional(Vec3::X, half).unwrap(),
    ];
    let e = expect_err(
        "Σ I_l",
        Scene::new(Spectrum::ZERO, &strong),
        phong::Field::SceneLights,
        Some(0),
        Problem::TooLarge { limit: lim },
    );
    assert_eq!(
        e.light(),
        Some(1),
        "the second light takes the sum over the limit"
    );
    // The light at fault is named by its index, whatever comes before it; the band by its own.
    let dim = Light::directional(Vec3::Y, Spectrum::<T, 3>::splat(limit * f(0.25))).unwrap();
    let mut third = Spectrum::splat(f(0.0));
    third[2] = limit * f(0.75); // with the two before it, 1.25·limit in band 2 only
    let late = [dim, dim, Light::directional(Vec3::Z, third).unwrap()];
    let e = Scene::new(Spectrum::ZERO, &late).unwrap_err();
    assert_eq!(
        (e.field(), e.index(), e.light()),
        (phong::Field::SceneLights, Some(2), Some(2))
    );
    assert!(
        e.to_string().contains("in band 2") && e.to_string().contains("with light 2"),
        "{e}"
    );
    // A light counts with its largest factor: OpenGL's c0 = 1/2 doubles it (1.5·limit from
    // 0.75·limit, refused), the lecture's c0 = 4 quarters it (accepted).
    let three_quarters = Spectrum::<T, 3>::splat(limit * f(0.75));
    let gl = Attenuation::opengl(f(0.5), f(0.0), f(0.0)).unwrap();
    let doubled = [Light::point(Vec3::Z, three_quarters, gl).unwrap()];
    let e = Scene::new(Spectrum::ZERO, &doubled).unwrap_err();
    assert_eq!(
        (e.field(), e.light(), e.value()),
        (phong::Field::SceneLights, Some(0), 1.5 * limit.to_f64())
    );
    let quartered = Attenuation::clamped(f(4.0), f(0.0), f(0.0)).unwrap();
    let quartered = [Light::point(Vec3::Z, three_quarters, quartered).unwrap(); 5];
    assert!(Scene::new(Spectrum::ZERO, &quartered).is_ok()); // 5·0.1875 < 1
    // The largest accepted values still shade to finite light.
    let max_light = [Light::directional(Vec3::Z, Spectrum::splat(limit)).unwrap()];
    let scene = Scene::new(Spectrum::ZERO, &max_light).unwrap();
    let m = Material::new(
        ok,
        Spectrum::splat(limit * f(0.5)),
        Spectrum::splat(limit * f(0.5)),
        T::ZERO,
    )
    .unwrap();
    shade_checked(
        "largest accepted values",
        &scene,
        &m,
        Vec3::ZERO,
        Vec3::Z,
        Vec3::Z,
    );
}

fn many_lights_stay_bounded<T: Real>() {
    for count in [1usize, 10, 1000] {
        let lights: Vec<Light<T, 3>> = (0..count)
            .map(|i| {
                let a = i as f64 * 2.399_963; // golden angle: lights spread over a hemisphere
                let z = 1.0 - (i as f64 + 0.5) / count as f64;
                let pos = Vec3::new(f(a.cos() * 3.0), f(a.sin() * 3.0), f(z * 3.0 + 0.1));
                Light::point(
                    pos,
                    Spectrum::splat(f(1.0 / count as f64)),
                    Attenuation::clamped(T::ONE, f(0.1), f(0.01)).unwrap(),
                )
                .unwrap()
            })
            .collect();
        let scene = Scene::new(Spectrum::splat(f(0.05)), &lights).unwrap();
        shade_checked(
            "many lights",
            &scene,
            &shiny::<T>(40.0),
            Vec3::ZERO,
            Vec3::Z,
            Vec3::new(f(0.3), T::ZERO, f(2.0)),
        );
    }
}

#[test]
fn one_band_and_many_bands() {
    let lights = [Light::directional(Vec3::Z, Mono::splat(1.0_f32)).unwrap()];
    let scene = Scene::new(Mono::splat(0.0), &lights).unwrap();
    let m = Material::new(Mono::ZERO, Mono::splat(0.5), Mono::ZERO, 1.0).unwrap();
    assert_eq!(
        scene.shade(&m, Vec3::ZERO, Vec3::Z, Vec3::Z),
        Mono::splat(0.5)
    );
    let spectral = [Light::directional(Vec3::Z, Spectrum::<f64, 31>::splat(2.0)).unwrap()];
    let scene = Scene::new(Spectrum::ZERO, &spectral).unwrap();
    let m = Material::new(
        Spectrum::ZERO,
        Spectrum::from(core::array::from_fn(|i| i as f64 / 30.0)),
        Spectrum::ZERO,
        1.0,
    )
    .unwrap();
    let out = scene.shade(&m, Vec3::ZERO, Vec3::Z, Vec3::Z);
    assert_eq!(
        out,
        Spectrum::from(core::array::from_fn(|i| 2.0 * (i as f64 / 30.0)))
    );
}

/// Fuzzer finding (construct target): `-0.0` passed validation as "≥ 0" and then made
/// `max_factor() = min(1/−0, 1) = −∞`. Validation now stores `+0` for every `−0`.
fn fuzzer_finding_negative_zero<T: Real>() {
    let neg = -T::ZERO;
    let positive = |x: T| T::ONE / x > T::ZERO; // +0 gives +∞, −0 gives −∞
    let tiny = T::MIN_POSITIVE * T::EPSILON;
    let a = Attenuation::clamped(neg, tiny, T::ZERO).unwrap();
    assert!(positive(a.constant()), "c0 is stored as +0");
    assert_eq!(a.max_factor(), T::ONE);
    let lights = [Light::point(Vec3::Z, Spectrum::from([neg, T::ONE, neg]), a).unwrap()];
    assert!(
        positive(lights[0].intensity()[0]),
        "intensity −0 stored as +0"
    );
    let scene = Scene::new(Spectrum::from([neg; 3]), &lights).unwrap();
    assert!(positive(scene.ambient()[2]), "ambient −0 stored as +0");
    let m = Material::new(
        Spectrum::from([neg; 3]),
        Spectrum::splat(f(0.5)),
        Spectrum::from([neg; 3]),
        neg,
    )
    .unwrap();
    assert!(positive(m.shininess()) && positive(m.ambient()[0]) && positive(m.specular()[1]));
    let out = shade_checked("−0 coefficients", &scene, &m, Vec3::ZERO, Vec3::Z, Vec3::Z);
    assert_close("head-on diffuse", out[1], 0.5, 2.0 * eps::<T>());
}

/// Fuzzer finding (shade target): an ambient product in the subnormal range is correctly
/// rounded, which can lie a fraction of a subnormal ulp above the exact product; the bound
/// check must allow for η there (see `support::check_bounds`).
fn fuzzer_finding_subnormal_product<T: Real>() {
    // The fuzzer's two f32 cases (the second rounds up to the smallest subnormal); for f64 the
    // same situations are moved into f64's subnormal range.
    let pairs = if T::MANTISSA_DIGITS == 24 {
        [
            (1.764_297_5e-4, 5.255_151e-39),
            (3.184_645_4e-23, 3.186_753_8e-23),
        ]
    } else {
        [
            (1.764_297_5e-4, 5.255_151e-309),
            (3.184_645_4e-162, 3.186_753_8e-162),
        ]
    };
    for (i, r) in pairs {
        let (it, rt) = (f::<T>(i), f::<T>(r));
        let scene = Scene::new(Spectrum::from([it; 3]), &[]).unwrap();
        let m = Material::new(
            Spectrum::from([rt; 3]),
            Spectrum::ZERO,
            Spectrum::ZERO,
            T::ONE,
        )
        .unwrap();
        let out = shade_checked(
            "subnormal ambient product",
            &scene,
            &m,
            Vec3::ZERO,
            Vec3::Z,
            Vec3::Z,
        );
        let product = it * rt;
        assert!(
            product < T::MIN_POSITIVE && product > T::ZERO,
            "the case is subnormal: {product}"
        );
        assert_eq!(
            out[0],
            product.to_f64(),
            "the ambient part is the one correctly rounded product"
        );
    }
}

/// Fuzzer finding (shade target, f32): with a set that leaves attenuation out, the result was
/// 10⁸ times above decision 9's bound. That is the set's meaning (`f_l = 1`), now documented
/// on `Scene::shade_with`: the result equals the full evaluation of the same scene without
/// attenuation, and the full evaluation stays within the bound.
#[test]
fn fuzzer_finding_reduced_set_without_attenuation() {
    let strong = Attenuation::clamped(215_274_700.0_f32, 215_274_700.0, 0.050_122_55).unwrap();
    let (pos, i) = (
        Vec3::new(0.0_f32, -1.654_361_2e-24, 1.469_368e-39),
        Spectrum::from([215_276_750.0_f32, 3.770_801_4e-38, 215_273_470.0]),
    );
    let attenuated = [Light::point(pos, i, strong).unwrap()];
    let plain = [Light::point(pos, i, Attenuation::NONE).unwrap()];
    let ambient = Spectrum::from([4.780_058_7e-8_f32, 1.882_332e-36, 9.757_82e-19]);
    let m = Material::new(
        Spectrum::from([1.882_332e-36_f32, 0.0, 0.0]),
        Spectrum::from([2.350_988_7e-38, 2.369_355_8e-38, 4.247_194_7e-7]),
        Spectrum::from([2.378_557e-38, 0.0, 0.0]),
        0.0,
    )
    .unwrap();
    let (p, n, e) = (
        Vec3::new(0.0_f32, 0.0, 6.336_649e-39),
        Vec3::new(0.0, -1.802_909_8e22, 1.63e-43),
        Vec3::ZERO,
    );
    let scene = Scene::new(Spectrum::ZERO, &attenuated).unwrap();
    let unattenuated = Scene::new(Spectrum::ZERO, &plain).unwrap();
    let reduced = scene
        .shader(&m)
        .effects::<phong::DiffuseSpecular>()
        .shade(p, n, e);
    assert_eq!(
        reduced,
        unattenuated.shade(&m, p, n, e),
        "no attenuation term means f = 1"
    );
    let with_ambient = Scene::new(ambient, &attenuated).unwrap();
    let full = shade_checked("the fuzzer's scene, every term", &with_ambient, &m, p, n, e);
    assert!(
        reduced[0].to_f64() > 1e8 * full[0],
        "the case shows the difference"
    );
}

/// Fuzzer finding (shade target, f32): a subnormal intensity (8.7e-44, exact as given) times
/// the attenuation factor 1/8 was rounded on the subnormal grid (3 % off) before a huge
/// specular coefficient (9.4e13) carried that error into a normal result. The kernel now forms
/// `I·R` first; the result is within a few ε of the double-double reference.
#[test]
fn fuzzer_finding_subnormal_intermediate() {
    use support::{Case, LightSpec, MaterialSpec, SourceSpec};
    let case = Case {
        ambient: [0.0, 2.755_064_9e-40, 1.050_973_8e-43],
        lights: vec![LightSpec {
            source: SourceSpec::Point {
                position: [0.0, 3.587_324e-43, -3.522_870_9e-9],
                c: [8.0, 4.591_788_8e-40, 0.0],
                opengl: false,
                range: None,
            },
            intensity: [8.688_050_5e-44, 9.803_429e-19, 1.479_771_2e-42],
            colors: None,
            cone: None,
        }],
        material: MaterialSpec {
            ambient: [0.0, 2.833_986e-41, 2.0],
            diffuse: [1.829_535_3e-41, 0.0, 1.136_868_4e-13],
            specular: [93_602_059_386_880.0, 4.561_366_6e-41, 1.551_836_2e-36],
            shininess: 560_759_654_318_080.0,
            blinn: false,
            emission: [0.0; 3],
        },
        point: [-2.997_226e-18, 1.219_129_7e-43, 2.870_772_3e35],
        normal: [2.592_801_8e-6, 2.715_166_8e-6, -1.342_929e22],
        eye: [4.536_283_4e-41, 0.0, 0.0],
        infinite: false,
    };
    let got = case.shade::<f32>();
    let (want, _) = support::reference::shade::<f32>(&case);
    let want0 = want[0].to_f64();
    assert!(want0 > 1e-31, "the case has a normal result: {want0:e}");
    assert_close(
        "band 0 against the reference",
        got[0],
        want0,
        8.0 * eps::<f32>() * want0,
    );
}

/// Fuzzer finding (shade target, f64): the smallest subnormal intensity 5e-324 with a
/// coefficient of 1.7e98 and OpenGL attenuation 1/2. The crate's 3.03e-226 was right; the
/// fuzzer's bound, the test bound and the double-double reference had each formed `f·I` first,
/// which underflows to 0. All now form `I·R` first, like the kernel.
#[test]
fn fuzzer_finding_underflowing_oracle() {
    use support::{Case, LightSpec, MaterialSpec, SourceSpec};
    let big = 1.736_934_399_092_391_7e98;
    let case = Case {
        ambient: [
            2.052_268_400_649_188e-289,
            1.390_944_360_9e-312,
            7.7153e-320,
        ],
        lights: vec![LightSpec {
            source: SourceSpec::Point {
                position: [
                    3.836_903_139_971_542_4e117,
                    3.836_982_815_172_03e117,
                    9.734_698_165_938_42e-309,
                ],
                c: [2.0, 1.903_925e-317, 0.0],
                opengl: true,
                range: None,
            },
            intensity: [5e-324, 0.0, 6.4758e-319],
            colors: None,
            cone: None,
        }],
        material: MaterialSpec {
            ambient: [1.6443e-319, 9.740_130_440_193_877e-309, 0.0],
            diffuse: [big; 3],
            specular: [big, 3.131_256_720_251_032_6e-294, 1.737_131_196_078_156e98],
            shininess: big,
            blinn: false,
            emission: [0.0; 3],
        },
        point: [2.730_509e-317, 0.0, 0.0],
        normal: [0.0, 7.291_122_019_556_398e-304, 3.149_837_5e-315],
        eye: [5.776_624_326_883_596e-275, -8.109_562_212_591_617e298, 0.0],
        infinite: false,
    };
    let got = case.shade::<f64>();
    let (want, bound) = support::reference::shade::<f64>(&case);
    for band in [0, 2] {
        let (w, b) = (want[band].to_f64(), bound[band].to_f64());
        assert!(
            w > 1e-230 && b >= w,
            "band {band}: the reference and the bound no longer underflow ({w:e}, {b:e})"
        );
        assert_close(
            "against the reference",
            got[band],
            w,
            8.0 * eps::<f64>() * w,
        );
    }
}

/// Decision 5 for non-finite geometry, sentence by sentence as the crate docs state it: each
/// non-finite input removes exactly the terms that need it.
#[test]
fn non_finite_geometry_removes_the_terms_that_need_it() {
    let nan = f32::NAN;
    let m = Material::new(Rgb::splat(0.5_f32), Rgb::splat(0.5), Rgb::splat(0.5), 8.0).unwrap();
    let point_light =
        [Light::point(Vec3::new(0.0_f32, 0.0, 2.0), Rgb::ONE, Attenuation::NONE).unwrap()];
    let sun = [Light::directional(Vec3::Z, Rgb::ONE).unwrap()];
    let (p, n, e) = (Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 0.0, 3.0));
    let bad = Vec3::new(nan, 0.0, 0.0);
    let inf = Vec3::new(0.0, f32::INFINITY, 0.0);
    for lights in [&point_light[..], &sun[..]] {
        let scene = Scene::new(Rgb::splat(0.2), lights).unwrap();
        let ambient = 0.2 * 0.5;
        let diffuse_only =
            Material::new(Rgb::splat(0.5_f32), Rgb::splat(0.5), Rgb::ZERO, 8.0).unwrap();
        let with_diffuse = scene.shade(&diffuse_only, p, n, e)[0];
        for g in [bad, inf] {
            // A non-finite normal: no diffuse, no specular.
            assert_eq!(scene.shade(&m, p, g, e).0, [ambient; 3], "normal {g:?}");
            // A non-finite eye: no specular, the diffuse light stays.
            assert_eq!(scene.shade(&m, p, n, g)[0], with_diffuse, "eye {g:?}");
        }
    }
    // A non-finite point: no light from a positional light (no direction to it), and no
    // specular (no direction to the eye); a directional light's diffuse term needs no point.
    for g in [bad, inf] {
        let lamp = Scene::new(Rgb::splat(0.2), &point_light).unwrap();
        assert_eq!(
            lamp.shade(&m, g, n, e).0,
            [0.2 * 0.5; 3],
            "point {g:?}, point light"
        );
        let scene = Scene::new(Rgb::splat(0.2), &sun).unwrap();
        assert_eq!(
            scene.shade(&m, g, n, e).0,
            [0.2 * 0.5 + 0.5; 3],
            "point {g:?}, directional"
        );
    }
}

/// `Scene::effects` settles attenuation from the lights: off for directional lights and for
/// positional ones with `Attenuation::NONE`, on for any other positional light (a mutant that
/// always turned it on survived the quick mutation profile before this test).
#[test]
fn effects_settle_attenuation_from_the_lights() {
    let m = Material::new(Rgb::splat(0.1_f32), Rgb::splat(0.5), Rgb::splat(0.5), 8.0).unwrap();
    let sun = Light::directional(Vec3::Z, Rgb::ONE).unwrap();
    let plain = Light::point(Vec3::Z, Rgb::ONE, Attenuation::NONE).unwrap();
    let falling = Light::point(
        Vec3::Z,
        Rgb::ONE,
        Attenuation::clamped(1.0, 0.5, 0.0).unwrap(),
    )
    .unwrap();
    let effects =
        |lights: &[Light<f32, 3>]| Scene::new(Rgb::splat(0.1), lights).unwrap().effects(&m);
    assert!(
        !effects(&[sun]).attenuation,
        "a directional light does not attenuate"
    );
    assert!(
        !effects(&[sun, plain]).attenuation,
        "Attenuation::NONE does not attenuate"
    );
    assert!(effects(&[sun, falling]).attenuation, "a falling light does");
    let dark = Light::point(
        Vec3::Z,
        Rgb::ZERO,
        Attenuation::clamped(1.0, 0.5, 0.0).unwrap(),
    )
    .unwrap();
    assert!(
        !effects(&[dark]).attenuation,
        "a dark light contributes nothing to attenuate"
    );
}

/// `Scene::effects` is the conjunction of scene and material for every term (decision of
/// "only the effects a scene calls for"): each term on exactly when both sides can make it
/// non-zero; attenuation only when some lit term remains.
#[test]
fn effects_are_the_conjunction_of_scene_and_material() {
    let lamp = |i: f32| {
        Light::point(
            Vec3::Z,
            Rgb::splat(i),
            Attenuation::clamped(1.0, 0.5, 0.0).unwrap(),
        )
        .unwrap()
    };
    let zero = Rgb::<f32>::ZERO;
    for ambient in [0.0_f32, 0.2] {
        for intensity in [0.0_f32, 1.0] {
            for (ra, rd, rw) in [
                (0.0, 0.0, 0.0),
                (0.3, 0.0, 0.0),
                (0.0, 0.5, 0.0),
                (0.0, 0.0, 0.5),
                (0.3, 0.5, 0.5),
            ] {
                let lights = [lamp(intensity)];
                let scene = Scene::new(Rgb::splat(ambient), &lights).unwrap();
                let s = |x: f32| if x == 0.0 { zero } else { Rgb::splat(x) };
                let m = Material::new(s(ra), s(rd), s(rw), 4.0).unwrap();
                let e = scene.effects(&m);
                let emits = intensity > 0.0;
                let want = phong::Effects::NONE
                    .with_ambient(ambient > 0.0 && ra > 0.0)
                    .with_diffuse(emits && rd > 0.0)
                    .with_specular(emits && rw > 0.0)
                    .with_attenuation(emits && (rd > 0.0 || rw > 0.0));
                assert_eq!(
                    e, want,
                    "I_a {ambient}, I {intensity}, R ({ra}, {rd}, {rw})"
                );
            }
        }
    }
}

/// `Attenuation::is_none` is true exactly where the factor is 1 at every distance: for every
/// pattern of zero, small, one and large coefficients, in both forms, against the factor
/// itself at distances from 0 to 10⁶.
#[test]
fn is_none_is_exactly_a_constant_factor_of_one() {
    use phong::Attenuation;
    let values = [0.0f64, 0.5, 1.0, 2.0];
    for c0 in values {
        for c1 in values {
            for c2 in values {
                for a in [
                    Attenuation::clamped(c0, c1, c2),
                    Attenuation::opengl(c0, c1, c2),
                ] {
                    let Ok(a) = a else { continue };
                    let constant_one = [0.0, 0.25, 1.0, 10.0, 1e6]
                        .iter()
                        .all(|&d| a.factor(d) == 1.0);
                    assert_eq!(a.is_none(), constant_one, "{a:?}");
                }
            }
        }
    }
}

/// Every `Field`'s name is a distinct path as code spells it (`Type::parameter`, from the
/// crate root: `fixed::…` for the fixed-point types, `gltf::…` for glTF's, `gl::…` for
/// OpenGL's parameters, whose words are GL's names).
#[test]
fn field_names_are_distinct_paths() {
    let fields = phong::Field::ALL;
    let names: std::collections::BTreeSet<&str> = fields.iter().map(|f| f.name()).collect();
    assert_eq!(names.len(), fields.len(), "{names:?}");
    // The words of `Display` are distinct too (a message names exactly one parameter).
    let words: std::collections::BTreeSet<String> = fields.iter().map(|f| f.to_string()).collect();
    assert_eq!(words.len(), fields.len(), "{words:?}");
    for n in names {
        let path = ["fixed::", "gltf::", "gl::"]
            .iter()
            .find_map(|m| n.strip_prefix(m))
            .unwrap_or(n);
        let (ty, param) = path
            .split_once("::")
            .unwrap_or_else(|| panic!("{n:?} is not a path"));
        assert!(
            ty.chars().next().is_some_and(char::is_uppercase) && !param.is_empty(),
            "{n:?}"
        );
    }
}

/// Messages write values from 10⁻⁴ up in plain notation and below it in exponent form.
#[test]
fn messages_switch_to_exponent_form_below_one_ten_thousandth() {
    let message = |x: f64| {
        Material::<f64, 1>::new(Spectrum::ZERO, Spectrum::splat(-x), Spectrum::ZERO, 1.0)
            .unwrap_err()
            .to_string()
    };
    assert!(message(1e-4).contains("is -0.0001,"), "{}", message(1e-4));
    assert!(message(0.9e-4).contains("is -9e-5,"), "{}", message(0.9e-4));
}

/// `Effects::contains` is the termwise implication, and a compile-time set's shader reports
/// that set whatever the data calls for.
#[test]
fn effects_containment_and_compile_time_terms() {
    use phong::{AmbientOnly, DiffuseOnly, DiffuseSpecular, EffectSet, Effects, Full};
    let all: Vec<Effects> = (0..128u8)
        .map(|b| {
            Effects::NONE
                .with_ambient(b & 1 != 0)
                .with_diffuse(b & 2 != 0)
                .with_specular(b & 4 != 0)
                .with_attenuation(b & 8 != 0)
                .with_emission(b & 16 != 0)
                .with_spot(b & 32 != 0)
                .with_light_ambient(b & 64 != 0)
        })
        .collect();
    assert_eq!(all[127], Effects::ALL);
    for a in &all {
        for b in &all {
            let implied = (!b.ambient || a.ambient)
                && (!b.diffuse || a.diffuse)
                && (!b.specular || a.specular)
                && (!b.attenuation || a.attenuation)
                && (!b.emission || a.emission)
                && (!b.spot || a.spot)
                && (!b.light_ambient || a.light_ambient);
            assert_eq!(a.contains(*b), implied, "{a:?} ⊇ {b:?}");
        }
    }
    let lights = [
        Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Spectrum::<f32, 3>::splat(1.0)).unwrap(),
    ];
    let scene = Scene::new(Spectrum::splat(0.0), &lights).unwrap();
    let m = Material::new(Spectrum::ZERO, Spectrum::splat(0.5), Spectrum::ZERO, 1.0).unwrap();
    let s = scene.shader(&m);
    assert_eq!(s.effects::<Full>().terms(), Full::EFFECTS);
    assert_eq!(s.effects::<AmbientOnly>().terms(), AmbientOnly::EFFECTS);
    assert_eq!(s.effects::<DiffuseOnly>().terms(), DiffuseOnly::EFFECTS);
    assert_eq!(
        s.effects::<DiffuseSpecular>().terms(),
        DiffuseSpecular::EFFECTS
    );
    assert_eq!(s.terms(), scene.effects(&m));
}

/// Where `c0 + c1·d + c2·d²` overflows f32, the factor is the correctly scaled tiny value
/// (decision in `Attenuation::factor`'s docs), not 0: against f64 within 3 ulp where it is
/// normal, and within 3 units of the smallest subnormal where it is subnormal (the tolerance
/// is the documented accuracy; subnormal results have absolute, not relative, resolution).
#[test]
fn overflowing_denominators_give_the_scaled_tiny_factor() {
    use phong::Attenuation;
    let cases: [(f32, f32, f32, f32); 7] = [
        // c0 at its limit: the scaled c0·ε² must not become c0/ε² or similar.
        (4e18, 0.0, 4e18, 1e10),
        (1.0, 0.0, 1.0, 1e20),
        (0.0, 0.0, 2.0, 3e19),
        (1.0, 0.5, 0.25, 1e22),
        (0.5, 1e10, 0.0, 1e30),
        (2.0, 3.0, 1e-10, 1e25),
        (1.0, 0.0, 1.0, 2e19),
    ];
    for (c0, c1, c2, d) in cases {
        for a in [
            Attenuation::clamped(c0, c1, c2),
            Attenuation::opengl(c0.max(1.0), c1, c2),
        ] {
            let a = a.unwrap();
            let (c0, d64) = (f64::from(a.constant()), f64::from(d));
            let den = c0 + f64::from(c1) * d64 + f64::from(c2) * d64 * d64;
            assert!(
                den > f64::from(f32::MAX),
                "the case must overflow f32: {den:e}"
            );
            let exact = (1.0 / den).min(f64::from(a.max_factor()));
            let got = f64::from(a.factor(d));
            let tolerance = if exact >= f64::from(f32::MIN_POSITIVE) {
                3.0 * exact * f64::from(f32::EPSILON)
            } else {
                3.0 * 2f64.powi(-149)
            };
            assert!(
                got > 0.0 && (got - exact).abs() <= tolerance,
                "{a:?} at {d:e}: {got:e} vs {exact:e}"
            );
        }
    }
}

/// The same through `shade`: a light 10¹⁰ away with `c2 = 4·10¹⁸` (near its limit), so the
/// distance is in the kernel's direct range but `c0 + c2·d²` overflows f32 — the kernel must
/// flag the lane and the robust form give the scaled factor (subnormal, ≈ 2.5·10⁻³⁹), not
/// `1/∞ = 0`. The light is straight above the normal, so the result is `I·R_d·f`, with `f`
/// the same `Attenuation::factor` (bit for bit: one formula).
#[test]
fn the_kernel_redoes_overflowing_attenuation() {
    let a = Attenuation::clamped(1.0_f32, 0.0, 4e18).unwrap();
    let d = 1e10_f32;
    let light = lamp(Vec3::new(0.0, 0.0, d), a);
    let scene = Scene::new(Spectrum::ZERO, &light).unwrap();
    let m = Material::new(Spectrum::ZERO, white(), Spectrum::ZERO, 1.0).unwrap();
    let out = scene.shade(&m, Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 1.0, 1.0));
    let f = a.factor(d);
    assert!(f > 0.0 && f < f32::MIN_POSITIVE, "{f:e}");
    assert_eq!(out[0], f);
}

/// A normal too short for the direct path (`10⁻³⁰` along any one axis, whose square
/// underflows f32) is redone by the robust normalisation and shades exactly like the unit
/// normal along that axis (the scaled path divides by the component itself, exactly), for
/// each axis: the kernel's "exactly zero" test must look at all three components.
#[test]
fn tiny_normals_along_each_axis_shade_as_unit_normals() {
    let lights = [Light::directional(Vec3::new(1.0_f32, 2.0, 3.0), white()).unwrap()];
    let scene = Scene::new(Spectrum::splat(0.1), &lights).unwrap();
    let m = Material::new(
        Spectrum::splat(0.5),
        Spectrum::splat(0.6),
        Spectrum::splat(0.3),
        8.0,
    )
    .unwrap();
    let eye = Vec3::new(2.0, 1.0, 3.0);
    for axis in 0..3 {
        let mut unit = [0.0_f32; 3];
        unit[axis] = 1.0;
        let tiny = Vec3::from(unit) * 1e-30;
        let (got, want) = (
            scene.shade(&m, Vec3::ZERO, tiny, eye),
            scene.shade(&m, Vec3::ZERO, Vec3::from(unit), eye),
        );
        assert_eq!(got, want, "axis {axis}");
        assert!(want[0] > 0.1 * 0.5, "axis {axis}: the light reaches it");
    }
}

/// An eye 10³⁰ away (its squared distance overflows f32) is found by the robust form, also
/// under a directional light: the highlight is the same as with the eye at distance 1 in the
/// same direction (the scaled normalisation gives exactly `z`).
#[test]
fn a_far_eye_keeps_its_highlight_under_a_directional_light() {
    let lights = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), white()).unwrap()];
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    let m = Material::new(Spectrum::ZERO, Spectrum::ZERO, Spectrum::splat(0.5), 10.0).unwrap();
    let near = scene.shade(&m, Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 0.0, 1.0));
    let far = scene.shade(&m, Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 0.0, 1e30));
    assert_eq!(near[0], 0.5);
    assert_eq!(far, near);
}

/// The stable highlight is `h = |v − s|²/(|v|² + |s|²)` (the documented formula), also for a
/// direction off unit length within `UNIT_TOLERANCE`: with `|v| = 1 + 5·10⁻⁵`, ν = 100 and
/// `1 − cos ≈ 0.01`, `phong` matches `(1 − h)^ν` from that formula in f64 within 10⁻⁶
/// relative. The division by `|v|² + |s|² = 2 + δ` is done as `·(1 − (2 + δ)/4)`, exact to
/// `O(δ²)` ≈ 10⁻⁸ relative in `h`, i.e. 10⁻⁸ in `S` here; a first-order mistake (`O(δ)`,
/// 5·10⁻⁵ in `h`) would move `S` by 5·10⁻⁵.
#[test]
fn the_stable_highlight_divides_by_the_squared_lengths() {
    let n = Vec3::new(0.0_f64, 0.0, 1.0);
    let r = Vec3::new(1.0, 0.0, 1.0).normalize();
    let s = mirror(n, r);
    let perp = Vec3::new(1.0, 0.0, 1.0).normalize();
    let v = (s + perp * 0.1421).normalize() * (1.0 + 5e-5);
    let d = v - s;
    let h = d.dot(d) / (v.dot(v) + s.dot(s));
    assert!((h - 0.01).abs() < 1e-3, "h = {h}");
    let want = (1.0 - h).powf(100.0);
    let got = phong(n, r, v, 100.0);
    assert!(((got - want) / want).abs() < 1e-6, "{got} vs {want}");
}

/// A Blinn–Phong lane that the direct path cannot decide for two reasons at once — its half
/// vector `r + v` is `10⁻²⁰` long (the square underflows the direct range) and its attenuation
/// denominator `c0 + c2·d²` overflows — is redone and gets both parts: the scaled attenuation
/// factor times the diffuse term and the highlight of the normalised half vector. One slow
/// flag must not cancel the other.
///
/// `r = z` (the light is straight up), `v = (10⁻²⁰, 0, −1)` (its length rounds to 1), so
/// `h = normalize(r + v) = x`; with `n = normalize(0.6, 0, 0.8)`, ν = 1 and white `R_d = R_s`,
/// the result is `f·(n·r + n·h) = f·(n_z + n_x)` for the subnormal factor `f`.
#[test]
fn a_lane_slow_for_two_reasons_is_redone() {
    /// Relative: `f ≈ 2.5·10⁻³⁹` is subnormal, where each of the kernel's three roundings
    /// (two products, one sum) is off by at most half of 2⁻¹⁴⁹, 3·10⁻⁷ of the result; the
    /// lost redo this guards against gives 0.
    const TOLERANCE: f32 = 1e-5;
    let a = Attenuation::clamped(1.0_f32, 0.0, 4e18).unwrap();
    let d = 1e10_f32;
    let light = lamp(Vec3::new(0.0, 0.0, d), a);
    let scene = Scene::new(Spectrum::ZERO, &light).unwrap();
    let m = Material::new(Spectrum::ZERO, white(), white(), 1.0)
        .unwrap()
        .with_specular_model(Specular::BlinnPhong);
    let n = Vec3::new(0.6_f32, 0.0, 0.8).normalize();
    let out = scene.shade(&m, Vec3::ZERO, n, Vec3::new(1e-20, 0.0, -1.0));
    let f = a.factor(d);
    assert!(f > 0.0 && f < f32::MIN_POSITIVE, "{f:e}");
    let want = f * (n.z + n.x);
    assert!(
        ((out[0] - want) / want).abs() < TOLERANCE,
        "{:e} vs {want:e}",
        out[0]
    );
}

/// A Blinn–Phong half vector too short for the direct path (`r + v` is `10⁻²⁰` long: its
/// square underflows) is the lane's only reason to be redone, and the robust form finds it:
/// `h = normalize(r + v) = x`, so with ν = 1 and white `R_s` the result is `n·h = n_x` — not
/// the 0 of a half vector taken as missing.
#[test]
fn a_half_vector_too_short_for_the_direct_path_is_redone() {
    let lights = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), white()).unwrap()];
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    let m = Material::new(Spectrum::ZERO, Spectrum::ZERO, white(), 1.0)
        .unwrap()
        .with_specular_model(Specular::BlinnPhong);
    let n = Vec3::new(0.6_f32, 0.0, 0.8).normalize();
    /// Absolute: the stable `1 − cos` rounds `|n − h|²`, `|n|² + |h|²` and their quotient (each
    /// half an ulp, on `h ≈ 0.4`) and the power its result: a few ε, far from the lost 0.6.
    const TOLERANCE: f32 = 4.0 * f32::EPSILON;
    let out = scene.shade(&m, Vec3::ZERO, n, Vec3::new(1e-20, 0.0, -1.0));
    assert!((out[0] - n.x).abs() <= TOLERANCE, "{} vs {}", out[0], n.x);
}

/// A term set with the specular term but not the diffuse one (`Terms<false, false, true,
/// true>`) gives the attenuated highlight alone: bit for bit what the full model gives for the
/// same material without ambient and diffuse reflectance (whose products are then `+0`).
#[test]
fn a_specular_only_term_set_gives_the_highlight_alone() {
    use phong::Terms;
    let a = Attenuation::clamped(1.0_f64, 0.2, 0.05).unwrap();
    let light = lamp(Vec3::new(1.0, 0.5, 2.0), a);
    let scene = Scene::new(Spectrum::splat(0.3), &light).unwrap();
    let m = shiny::<f64>(20.0);
    let bare = Material::new(Spectrum::ZERO, Spectrum::ZERO, m.specular(), 20.0).unwrap();
    let (p, n, eye) = (Vec3::ZERO, Vec3::Z, Vec3::new(-0.9, -0.4, 2.0));
    let only = scene
        .shader(&m)
        .effects::<Terms<false, false, true, true>>()
        .shade(p, n, eye);
    let want = scene.shade(&bare, p, n, eye);
    assert!(want[0] > 0.01, "the eye is in the highlight: {}", want[0]);
    assert_eq!(only, want);
}
