//! phong's glTF front end (`phong::gltf`, decision 17) against an independent transcription
//! of `KHR_lights_punctual` in double-double (`phong_testkit::gltf_reference`, written from the
//! extension's text and its sample code, from glTF's own fields), on hard cases (a point one
//! part in 10⁷ either side of a range's boundary and of a cone's inner and outer edge, cones
//! whose angles nearly coincide, an outer angle of π/2, an inner one of 0, colour bands of 0,
//! large intensities) and on random ones, in f32 and f64. Each must pass `Shader::check`: within
//! phong's own tolerance (the precision table's figures) plus the transcription's error of one
//! ε·B — half for rounding its exact value to `T`, half for the front end's one rounding of
//! `color × intensity`, an input of the model that the transcription takes exactly.

use phong::gltf::{Kind, NEAR, PunctualLight};
use phong::{Light, Material, Real, Scene, Spectrum, Specular, Vec3};
use phong_testkit::gltf_reference::{self, GltfLight, Surface};
use phong_testkit::{Rng, samples};

/// The transcription's own error, in ε·B (see the file's docs).
const TRANSCRIPTION_ERROR: f64 = 1.0;

/// Random cases per scalar type (10⁵ with `PHONG_FULL`, a tenth without).
const CASES: usize = 100_000;

fn t<T: Real>(x: f64) -> f64 {
    T::from_f64(x).to_f64()
}

fn tv<T: Real>(a: [f64; 3]) -> [f64; 3] {
    a.map(t::<T>)
}

fn vec<T: Real>(a: [f64; 3]) -> Vec3<T> {
    Vec3::new(T::from_f64(a[0]), T::from_f64(a[1]), T::from_f64(a[2]))
}

/// The light as phong's front end builds it from the same fields.
fn phong_light<T: Real>(l: &GltfLight) -> Light<T, 3> {
    let kind = match l.kind {
        "directional" => Kind::Directional,
        "point" => Kind::Point,
        _ => Kind::Spot {
            inner_cone_angle: T::from_f64(l.inner),
            outer_cone_angle: T::from_f64(l.outer),
        },
    };
    let light = PunctualLight {
        kind,
        color: l.color.map(T::from_f64),
        intensity: T::from_f64(l.intensity),
        range: l.range.map(T::from_f64),
    };
    light
        .light(vec::<T>(l.position), vec::<T>(l.direction))
        .unwrap_or_else(|e| panic!("{l:?}: {e}"))
}

/// One case: the transcription against phong through `Shader::check`.
fn check<T: Real>(lights: &[GltfLight], s: &Surface, what: &str) {
    let built: Vec<Light<T, 3>> = lights.iter().map(phong_light::<T>).collect();
    let sp = |a: [f64; 3]| Spectrum(a.map(T::from_f64));
    let scene = Scene::new(sp(s.ambient_light), &built).unwrap();
    let m = Material::new(
        sp(s.ambient),
        sp(s.diffuse),
        sp(s.specular),
        T::from_f64(s.shininess),
    )
    .unwrap()
    .with_specular_model(if s.blinn {
        Specular::BlinnPhong
    } else {
        Specular::Phong
    });
    let theirs = gltf_reference::shade(lights, s).map(|x| T::from_f64(x.to_f64()));
    let shader = scene.shader(&m);
    let (p, n, e) = (vec::<T>(s.point), vec::<T>(s.normal), vec::<T>(s.eye));
    if let Err(mismatch) = shader.check(p, n, e, Spectrum(theirs), TRANSCRIPTION_ERROR) {
        panic!("{what}: {mismatch}\n{lights:?}\n{s:?}");
    }
}

/// A light of the given kind with the fields of `T`.
fn light<T: Real>(
    kind: &'static str,
    color: [f64; 3],
    intensity: f64,
    range: Option<f64>,
    cone: (f64, f64),
    position: [f64; 3],
    direction: [f64; 3],
) -> GltfLight {
    GltfLight {
        kind,
        color: tv::<T>(color),
        intensity: t::<T>(intensity),
        range: range.map(t::<T>),
        inner: t::<T>(cone.0),
        outer: t::<T>(cone.1),
        position: tv::<T>(position),
        direction: tv::<T>(direction),
    }
}

fn surface<T: Real>(point: [f64; 3], normal: [f64; 3], eye: [f64; 3], blinn: bool) -> Surface {
    Surface {
        ambient_light: tv::<T>([0.05, 0.05, 0.05]),
        ambient: tv::<T>([0.2, 0.3, 0.4]),
        diffuse: tv::<T>([0.6, 0.5, 0.4]),
        specular: tv::<T>([0.4, 0.4, 0.3]),
        shininess: t::<T>(30.0),
        blinn,
        point: tv::<T>(point),
        normal: tv::<T>(normal),
        eye: tv::<T>(eye),
    }
}

/// A spot light 3 above the origin shining down, and the point on the floor at angle `a`
/// from its axis.
fn at_angle<T: Real>(inner: f64, outer: f64, a: f64, range: Option<f64>) -> (GltfLight, Surface) {
    let l = light::<T>(
        "spot",
        [1.0, 0.8, 0.6],
        30.0,
        range,
        (inner, outer),
        [0.0, 0.0, 3.0],
        [0.0, 0.0, -1.0],
    );
    let x = 3.0 * a.tan();
    (
        l,
        surface::<T>([x, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 2.0, 6.0], false),
    )
}

fn hard<T: Real>() {
    let nudges = [-1e-7, 0.0, 1e-7];
    // A cone's inner and outer edge, ± a part in 10⁷ of the angle; nearly coinciding angles
    // (glTF's 0.001 floor on the scale), an outer angle of π/2, an inner one of 0.
    let half_pi = core::f64::consts::FRAC_PI_2;
    for (inner, outer) in [
        (0.2, 0.5),
        (0.0, 0.3),
        (0.4999, 0.5),
        (0.5, 0.5000001),
        (0.3, half_pi * 0.999),
    ] {
        for edge in [inner, outer] {
            for k in nudges {
                let (l, s) = at_angle::<T>(inner, outer, edge * (1.0 + k), None);
                check::<T>(
                    &[l],
                    &s,
                    &format!("cone ({inner}, {outer}) at {edge}·(1 + {k})"),
                );
            }
        }
    }
    // A range's boundary, ± a part in 10⁷, for a point and a spot light; a range far inside
    // the distance (no light) and far outside it.
    for range in [3.0, 1e-3, 1e6] {
        for k in nudges {
            let d = 3.0;
            let r = if range == 3.0 { d * (1.0 + k) } else { range };
            let p = light::<T>(
                "point",
                [1.0, 1.0, 1.0],
                10.0,
                Some(r),
                (0.0, 0.0),
                [0.0, 0.0, d],
                [0.0, 0.0, -1.0],
            );
            let s = surface::<T>([0.0; 3], [0.0, 0.3, 1.0], [0.0, 1.0, 5.0], true);
            check::<T>(&[p], &s, &format!("range {r} at d = {d}"));
            let (l, s) = at_angle::<T>(0.1, 0.7, 0.2, Some(r));
            check::<T>(&[l], &s, &format!("spot, range {r}"));
        }
    }
    // Colour bands of 0, a large intensity, a directional light, all together.
    let lights = [
        light::<T>(
            "point",
            [0.0, 1.0, 0.0],
            1e6,
            None,
            (0.0, 0.0),
            [5.0, 5.0, 5.0],
            [0.0, 0.0, -1.0],
        ),
        light::<T>(
            "directional",
            [1.0, 0.5, 0.0],
            2.0,
            None,
            (0.0, 0.0),
            [0.0; 3],
            [0.3, -1.0, -0.2],
        ),
        light::<T>(
            "spot",
            [0.2, 0.0, 1.0],
            50.0,
            Some(8.0),
            (0.0, core::f64::consts::FRAC_PI_4),
            [0.0, 4.0, 1.0],
            [0.0, -1.0, 0.0],
        ),
    ];
    let s = surface::<T>([0.2, 0.0, 0.1], [0.1, 1.0, 0.2], [2.0, 3.0, 4.0], false);
    check::<T>(&lights, &s, "three kinds");
    // At NEAR the two agree; inside it phong holds the value at NEAR (decision 17).
    let at = |d: f64| {
        light::<T>(
            "point",
            [1.0; 3],
            1.0,
            None,
            (0.0, 0.0),
            [0.0, 0.0, d],
            [0.0, 0.0, -1.0],
        )
    };
    let s = surface::<T>([0.0; 3], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], false);
    check::<T>(&[at(NEAR)], &s, "at NEAR");
    let inside = phong_light::<T>(&at(NEAR / 4.0)).reach(Vec3::ZERO).unwrap();
    let near = phong_light::<T>(&at(NEAR)).reach(Vec3::ZERO).unwrap();
    assert_eq!(inside.factor, near.factor);
}

fn random<T: Real>() {
    let mut rng = Rng(0x676c_5446_7075_6e63);
    let kinds = ["directional", "point", "spot"];
    for case in 0..samples(CASES) {
        let count = 1 + rng.next_u64() % 4;
        let point = [0; 3].map(|_| rng.range(-3.0, 3.0));
        let lights: Vec<GltfLight> = (0..count)
            .map(|_| {
                let kind = kinds[(rng.next_u64() % 3) as usize];
                let outer = rng.range(0.01, core::f64::consts::FRAC_PI_2);
                let inner = if rng.coin(0.3) {
                    0.0
                } else {
                    outer * rng.range(0.0, 0.99)
                };
                let position = [0; 3].map(|_| rng.range(-6.0, 6.0));
                // Aimed near the point, so that most of the cones' light falls on it.
                let aim = [0; 3].map(|i| point[i] - position[i] + rng.range(-1.0, 1.0));
                let range = rng.coin(0.5).then(|| rng.range(0.5, 15.0));
                let color = [0; 3].map(|_| if rng.coin(0.1) { 0.0 } else { rng.unit() });
                light::<T>(
                    kind,
                    color,
                    rng.range(0.0, 100.0),
                    range,
                    (inner, outer),
                    position,
                    aim,
                )
            })
            .collect();
        // Keep every positional light at least NEAR from the point (decision 17).
        if lights.iter().any(|l| {
            l.kind != "directional"
                && phong_testkit::len64(phong_testkit::sub64(l.position, tv::<T>(point))) < NEAR
        }) {
            continue;
        }
        let normal = [0; 3].map(|_| rng.range(-1.0, 1.0));
        let eye = [0; 3].map(|_| rng.range(-10.0, 10.0));
        let mut s = surface::<T>(point, normal, eye, rng.coin(0.3));
        s.shininess = t::<T>(rng.range(1.0, 200.0));
        s.diffuse = tv::<T>([0; 3].map(|_| rng.unit()));
        s.specular = tv::<T>([0; 3].map(|_| rng.unit()));
        check::<T>(&lights, &s, &format!("random case {case}"));
    }
}

#[test]
fn the_front_end_matches_the_transcription_on_hard_cases() {
    hard::<f32>();
    hard::<f64>();
}

#[test]
fn the_front_end_matches_the_transcription_on_random_cases_f32() {
    random::<f32>();
}

#[test]
fn the_front_end_matches_the_transcription_on_random_cases_f64() {
    random::<f64>();
}

#[test]
fn the_transcription_knows_its_cosine() {
    // The Taylor cosine against closed forms: cos 0 = 1, cos(π/3) = ½, cos(π/2) ≈ 0 (π/2 in
    // f64 is 6.1·10⁻¹⁷ below it).
    use phong_testkit::dd::Dd;
    assert_eq!(gltf_reference::cos(Dd::ZERO), Dd::ONE);
    let third = gltf_reference::cos(Dd::from(core::f64::consts::FRAC_PI_3)).to_f64();
    assert!((third - 0.5).abs() <= 2.0 * f64::EPSILON, "{third}");
    let right = gltf_reference::cos(Dd::from(core::f64::consts::FRAC_PI_2)).to_f64();
    assert!(
        (right - 6.123_233_995_736_766e-17).abs() <= 1e-30,
        "{right}"
    );
}

#[test]
fn each_field_is_checked_against_gltf_and_named() {
    use phong::{Field, Problem};
    let spot = PunctualLight::new(Kind::<f32>::spot());
    let (p, down) = (Vec3::new(0.0, 3.0, 0.0), -Vec3::Y);
    assert!(spot.light(p, down).is_ok());
    // glTF's defaults: white, intensity 1, no range, the cone from 0 to π/4.
    assert_eq!(
        (spot.color, spot.intensity, spot.range),
        ([1.0; 3], 1.0, None)
    );
    let cases: [(PunctualLight<f32>, Field, Option<usize>, Problem); 8] = [
        (
            PunctualLight {
                color: [1.0, -0.1, 0.0],
                ..spot
            },
            Field::GltfColor,
            Some(1),
            Problem::Negative,
        ),
        (
            PunctualLight {
                color: [1.0, 1.0, 1.01],
                ..spot
            },
            Field::GltfColor,
            Some(2),
            Problem::TooLarge { limit: 1.0 },
        ),
        (
            PunctualLight {
                color: [f32::NAN, 1.0, 1.0],
                ..spot
            },
            Field::GltfColor,
            Some(0),
            Problem::NotFinite,
        ),
        (
            PunctualLight {
                intensity: -1.0,
                ..spot
            },
            Field::GltfIntensity,
            None,
            Problem::Negative,
        ),
        (
            PunctualLight {
                intensity: f32::INFINITY,
                ..spot
            },
            Field::GltfIntensity,
            None,
            Problem::NotFinite,
        ),
        (
            PunctualLight {
                range: Some(0.0),
                ..spot
            },
            Field::AttenuationRange,
            None,
            Problem::NotPositive,
        ),
        (
            PunctualLight {
                kind: Kind::Spot {
                    inner_cone_angle: 0.5,
                    outer_cone_angle: 0.5,
                },
                ..spot
            },
            Field::ConeInner,
            None,
            Problem::NotBetween { min: 0.0, max: 0.5 },
        ),
        (
            PunctualLight {
                kind: Kind::Spot {
                    inner_cone_angle: 0.0,
                    outer_cone_angle: 2.0,
                },
                ..spot
            },
            Field::ConeOuter,
            None,
            Problem::NotBetween {
                min: 0.0,
                max: phong::MAX_OUTER_ANGLE,
            },
        ),
    ];
    for (light, field, index, problem) in cases {
        let e = light.light(p, down).unwrap_err();
        assert_eq!(
            (e.field(), e.index(), e.problem()),
            (field, index, problem),
            "{light:?}: {e}"
        );
    }
    // A direction of zero length names the cone's axis for a spot light, the light's direction
    // for a directional one; an intensity whose scaled value leaves the valid range the
    // light's intensity.
    assert_eq!(
        spot.light(p, Vec3::ZERO).unwrap_err().field(),
        Field::SpotDirection
    );
    let sun = PunctualLight::new(Kind::<f32>::Directional);
    assert_eq!(
        sun.light(p, Vec3::ZERO).unwrap_err().field(),
        Field::LightDirection
    );
    let blinding = PunctualLight {
        intensity: 1e16,
        ..spot
    };
    assert_eq!(
        blinding.light(p, down).unwrap_err().field(),
        Field::LightIntensity
    );
    // A directional light ignores its range, as glTF says; its light is colour × intensity.
    let sun = PunctualLight {
        color: [0.5, 1.0, 0.25],
        intensity: 4.0,
        range: Some(1.0),
        ..sun
    };
    let l = sun.light(p, down).unwrap();
    assert_eq!(
        (l.intensity(), l.reach(Vec3::splat(1e9)).unwrap().factor),
        (Spectrum([2.0, 4.0, 1.0]), 1.0)
    );
}

#[test]
fn the_falloff_is_what_a_light_stores() {
    // `PunctualLight::falloff` is the stored intensity scaling times the stored factor, and
    // glTF's 1/d² from NEAR on (within the precision table's 1 ε), NEAR's value inside.
    let point = PunctualLight::new(Kind::<f64>::Point);
    let light = point.light(Vec3::ZERO, -Vec3::Z).unwrap();
    for d in [NEAR / 8.0, NEAR, 0.5, 2.0, 3.0, 1e3] {
        let f = PunctualLight::<f64>::falloff(d);
        let seen = light.reach(Vec3::new(0.0, 0.0, d)).unwrap();
        assert_eq!(f, seen.factor * light.intensity()[0], "{d}");
        let want = 1.0 / (d.max(NEAR) * d.max(NEAR));
        assert!(
            (f - want).abs() <= want * f64::EPSILON,
            "{d}: {f} against {want}"
        );
    }
    assert_eq!(PunctualLight::<f32>::falloff(2.0), 0.25);
}
