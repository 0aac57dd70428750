//! The GL front end (`phong::gl`, decision 22) against an independent transcription of GL 2.1
//! §2.14.1 in double-double (`testkit/src/gl_reference.rs`, written from the specification's
//! text): random scenes within the precision table's figures, hard cases within
//! `Shader::tolerance`, GL's defaults and ranges, and errors that name the GL parameter.

use phong::gl::{ColorControl, LightModel, LightParams, MaterialParams};
use phong::{Field, Light, Problem, Real, Scene, Separate, Side, Spectrum, Vec3};
use phong_testkit::dd::Dd;
use phong_testkit::gl_reference::{self, GlLight, GlMaterial, GlScene};
use phong_testkit::{Rng, documented, eps, err_eps, samples, v};

/// Random scenes per scalar type with `PHONG_FULL`, a tenth without.
const SAMPLES: usize = 200_000;

fn four<T: Real>(a: [f64; 3], alpha: f64) -> [T; 4] {
    [a[0], a[1], a[2], alpha].map(T::from_f64)
}

fn light_params<T: Real>(l: &GlLight) -> LightParams<T> {
    LightParams {
        ambient: four(l.ambient, 1.0),
        diffuse: four(l.diffuse, 1.0),
        specular: four(l.specular, 1.0),
        position: l.position.map(T::from_f64),
        spot_direction: l.spot_direction.map(T::from_f64),
        spot_exponent: T::from_f64(l.spot_exponent),
        spot_cutoff: T::from_f64(l.spot_cutoff),
        constant_attenuation: T::from_f64(l.attenuation[0]),
        linear_attenuation: T::from_f64(l.attenuation[1]),
        quadratic_attenuation: T::from_f64(l.attenuation[2]),
    }
}

fn material_params<T: Real>(m: &GlMaterial) -> MaterialParams<T> {
    MaterialParams {
        ambient: four(m.ambient, 1.0),
        diffuse: four(m.diffuse, 1.0),
        specular: four(m.specular, 1.0),
        emission: four(m.emission, 1.0),
        shininess: T::from_f64(m.shininess),
    }
}

fn model<T: Real>(s: &GlScene, color_control: ColorControl) -> LightModel<T> {
    LightModel {
        ambient: four(s.ambient, 1.0),
        local_viewer: s.local_viewer,
        two_side: false,
        color_control,
    }
}

/// phong through the front end: the separate colours and the single colour, unclamped, and
/// the shader's tolerance for the single colour.
struct Shaded<T> {
    parts: Separate<T, 3>,
    single: Spectrum<T, 3>,
    tolerance: Spectrum<T, 3>,
    gl_single: Separate<T, 3>,
    gl_separate: Separate<T, 3>,
}

fn shade<T: Real>(s: &GlScene) -> Shaded<T> {
    let lights: Vec<Light<T, 3>> = s
        .lights
        .iter()
        .map(|l| light_params::<T>(l).light().unwrap())
        .collect();
    let single = LightModel {
        two_side: s.two_side,
        ..model::<T>(s, ColorControl::SingleColor)
    };
    let separate = LightModel {
        color_control: ColorControl::SeparateSpecularColor,
        ..single
    };
    let scene = Scene::new(single.scene_ambient().unwrap(), &lights).unwrap();
    let front = material_params::<T>(&s.material).material().unwrap();
    let back = material_params::<T>(&s.back_material).material().unwrap();
    let sides = scene.two_sided(&front, &back);
    let side = if s.back_face { Side::Back } else { Side::Front };
    // GL's side: the back material and −n only with two-sided lighting (decision 23).
    let lit = if s.two_side { side } else { Side::Front };
    let (p, n): (Vec3<T>, Vec3<T>) = (v(s.vertex), v(s.normal));
    let eye = single.viewer();
    Shaded {
        parts: sides.shade_separate(lit, p, n, eye),
        single: sides.shade(lit, p, n, eye),
        tolerance: sides.tolerance(lit, p, n, eye),
        gl_single: single.shade_sided(&sides, side, p, n),
        gl_separate: separate.shade_sided(&sides, side, p, n),
    }
}

/// The worst error of `got` per band against `want`, relative to `bound`, in ε of `T`.
fn worst<T: Real>(got: Spectrum<T, 3>, want: [Dd; 3], bound: [Dd; 3], s: &GlScene) -> f64 {
    (0..3)
        .map(|b| {
            let bd = bound[b].to_f64();
            if bd == 0.0 {
                assert_eq!(got[b].to_f64(), 0.0, "B = 0 but phong gives {got:?}: {s:?}");
                0.0
            } else {
                err_eps::<T>(got[b].to_f64(), want[b], bd)
            }
        })
        .fold(0.0, f64::max)
}

/// Random GL scenes, each within the point's `Shader::tolerance` (the precision table's
/// figures composed for the scene: a spot exponent `e` multiplies the cosine's error by up to
/// `e`, which the tolerance's cone term allows); those without a cone also within the table's
/// own rows — the separate colours within `Shader::shade_separate`'s, the single colour within
/// `Scene::shade`'s (random scenes, `T`'s column); GL's clamped output the clamp of those parts,
/// bit for bit.
fn random_scenes<T: Real>(column: usize) {
    let parts_figure = documented("`Shader::shade_separate`, random scenes")[column];
    let single_figure = documented("`Scene::shade`, random scenes")[column];
    let mut rng = Rng(0x676c_5f32_2e31 + column as u64);
    let (mut parts_worst, mut single_worst, mut tolerance_worst) = (0.0_f64, 0.0_f64, 0.0_f64);
    let (mut seen, mut coneless) = (0, 0);
    while seen < samples(SAMPLES) {
        let s = gl_reference::rounded::<T>(&gl_reference::draw(&mut rng));
        if !gl_reference::well_posed(&s, 1e-3) {
            continue;
        }
        seen += 1;
        let [pri, sec, bound] = gl_reference::lighting(&s);
        let got = shade::<T>(&s);
        let total: [Dd; 3] = core::array::from_fn(|b| pri[b] + sec[b]);
        for b in 0..3 {
            let t = got.tolerance[b].to_f64();
            for (x, want) in [
                (got.parts.primary[b], pri[b]),
                (got.parts.secondary[b], sec[b]),
                (got.single[b], total[b]),
            ] {
                let off = (Dd::from(x.to_f64()) - want).to_f64().abs();
                let ratio = if off == 0.0 { 0.0 } else { off / t };
                assert!(
                    ratio <= 1.0,
                    "band {b}: off by {off:e} > tolerance {t:e}: {s:?}"
                );
                tolerance_worst = tolerance_worst.max(ratio);
            }
        }
        if s.lights.iter().all(|l| l.spot_cutoff == 180.0) {
            coneless += 1;
            let parts = worst(got.parts.primary, pri, bound, &s).max(worst(
                got.parts.secondary,
                sec,
                bound,
                &s,
            ));
            let single = worst(got.single, total, bound, &s);
            assert!(
                parts <= parts_figure,
                "separate colours {parts} ε > {parts_figure} ε: {s:?}"
            );
            assert!(
                single <= single_figure,
                "single colour {single} ε > {single_figure} ε: {s:?}"
            );
            (parts_worst, single_worst) = (parts_worst.max(parts), single_worst.max(single));
        }
        assert_eq!(got.gl_separate, got.parts.saturate());
        assert_eq!(got.gl_single.primary, got.single.saturate());
        assert_eq!(got.gl_single.secondary, Spectrum::ZERO);
    }
    println!(
        "{}: {seen} GL scenes, worst {tolerance_worst:.4} × the tolerance; {coneless} without \
         a cone: separate colours {parts_worst:.3} ε (table {parts_figure}), single colour \
         {single_worst:.3} ε (table {single_figure})",
        core::any::type_name::<T>()
    );
}

#[test]
fn random_gl_scenes_match_the_transcription_f32() {
    random_scenes::<f32>(0);
}

#[test]
fn random_gl_scenes_match_the_transcription_f64() {
    random_scenes::<f64>(1);
}

/// A scene of one light over the vertex at the origin with the normal `+z`, GL's default
/// material but shininess `nu` and a white specular colour, the default light model with the
/// viewer `local`.
fn one_light(light: GlLight, nu: f64, local: bool) -> GlScene {
    GlScene {
        ambient: [0.2; 3],
        local_viewer: local,
        lights: vec![light],
        material: GlMaterial {
            ambient: [0.2; 3],
            diffuse: [0.8; 3],
            specular: [1.0; 3],
            emission: [0.0; 3],
            shininess: nu,
        },
        two_side: false,
        back_material: GlMaterial {
            ambient: [0.1, 0.2, 0.3],
            diffuse: [0.3, 0.2, 0.1],
            specular: [0.5; 3],
            emission: [0.0; 3],
            shininess: 8.0,
        },
        back_face: false,
        vertex: [0.0; 3],
        normal: [0.0, 0.0, 1.0],
    }
}

/// An attenuated white spot light at `(x, y, z, 1)`, aimed at `aim`.
fn spot_light(at: [f64; 3], aim: [f64; 3], exponent: f64, cutoff: f64) -> GlLight {
    GlLight {
        ambient: [0.1; 3],
        diffuse: [1.0; 3],
        specular: [1.0; 3],
        position: [at[0], at[1], at[2], 1.0],
        spot_direction: [aim[0] - at[0], aim[1] - at[1], aim[2] - at[2]],
        spot_exponent: exponent,
        spot_cutoff: cutoff,
        attenuation: [1.0, 0.25, 0.125],
    }
}

/// Each part and the single colour within the point's `Shader::tolerance` of the
/// transcription: the criterion where a case sits on a discontinuity (the cone's edge,
/// grazing), which the random scenes stay away from.
fn within_tolerance<T: Real>(what: &str, s: &GlScene) -> Shaded<T> {
    let s = gl_reference::rounded::<T>(s);
    let [pri, sec, _] = gl_reference::lighting(&s);
    let got = shade::<T>(&s);
    for b in 0..3 {
        let t = got.tolerance[b].to_f64();
        let total = pri[b] + sec[b];
        for (name, x, want) in [
            ("primary", got.parts.primary[b], pri[b]),
            ("secondary", got.parts.secondary[b], sec[b]),
            ("single", got.single[b], total),
        ] {
            let off = (Dd::from(x.to_f64()) - want).to_f64().abs();
            assert!(
                off <= t,
                "{what}, {name}, band {b}: phong {:e}, GL {:e}, off by {off:e} > tolerance {t:e}",
                x.to_f64(),
                want.to_f64()
            );
        }
    }
    got
}

fn hard_cases<T: Real>() {
    let up = [0.0, 0.0, 4.0];
    // The cone's edge from both sides: a cutoff of 30° seen from a light at (0, 0, 4), the
    // vertex at the origin and the axis tilted so that the angle to the vertex is the cutoff
    // plus or minus one ulp of T in the cosine.
    let cutoff = 30.0_f64;
    for side in [-1.0, 1.0] {
        let c = T::from_f64(cutoff.to_radians().cos());
        let c = c.to_f64() * (1.0 + side * eps::<T>());
        let tilt = (1.0 - c * c).sqrt() / c * 4.0; // tan of the angle, times the height
        let l = spot_light(up, [tilt, 0.0, 0.0], 2.0, cutoff);
        let what = if side > 0.0 { "inside" } else { "outside" };
        within_tolerance::<T>(
            &format!("an ulp {what} the cone's edge"),
            &one_light(l, 10.0, true),
        );
    }
    // Cutoff 180 with the largest exponent: no cone, the spot factor 1.
    let no_cone = GlLight {
        spot_cutoff: 180.0,
        spot_exponent: 128.0,
        ..spot_light(up, [5.0, 0.0, 0.0], 0.0, 180.0)
    };
    let got = within_tolerance::<T>("cutoff 180", &one_light(no_cone.clone(), 10.0, true));
    let plain = within_tolerance::<T>(
        "no spot parameters",
        &one_light(
            GlLight {
                spot_exponent: 0.0,
                ..no_cone
            },
            10.0,
            true,
        ),
    );
    assert_eq!(got.parts, plain.parts, "cutoff 180 ignores the exponent");
    // Exponents 0 and 128 inside the cone.
    for exponent in [0.0, 128.0] {
        let l = spot_light(up, [0.5, 0.0, 0.0], exponent, 45.0);
        within_tolerance::<T>(&format!("exponent {exponent}"), &one_light(l, 10.0, false));
    }
    // Shininess 0 under an attenuated spot light, with a local viewer below the surface's
    // horizon as the light sees it, so that n·ĥ < 0 while n·VP > 0: GL's 0⁰ = 1 gives
    // att·spot·s_cm·s_cl (Mesa's fixed-function program gives (n·VP)^(n·VP) instead). The
    // vertex at (0, 0, 1), the eye at the origin, the light at (3, 0, 4) aimed at the vertex.
    let l = spot_light([3.0, 0.0, 4.0], [0.0, 0.0, 1.0], 2.0, 60.0);
    let mut s = one_light(l, 0.0, true);
    s.vertex = [0.0, 0.0, 1.0];
    let got = within_tolerance::<T>("ν = 0 under an attenuated spot light", &s);
    let [_, sec, _] = gl_reference::lighting(&gl_reference::rounded::<T>(&s));
    // d = √18, on the cone's axis (spot = 1): the whole specular colour times att.
    let att = 1.0 / (1.0 + 0.25 * 18.0_f64.sqrt() + 0.125 * 18.0);
    assert!(
        (sec[0].to_f64() - att).abs() <= 1e-15,
        "the transcription's 0⁰ = 1"
    );
    let figure = 16.0 * eps::<T>(); // the distance, the factor and the products' roundings
    assert!(
        (got.parts.secondary[0].to_f64() - att).abs() <= figure * att,
        "{:?} against {att}",
        got.parts.secondary
    );
    // A light behind the surface: no diffuse, no specular even with shininess 0 (f_i = 0),
    // the ambient part a_cm·a_cl stays (attenuated).
    let behind = spot_light([0.0, 0.0, -4.0], [0.0; 3], 0.0, 180.0);
    let got = within_tolerance::<T>("a light behind", &one_light(behind, 0.0, true));
    assert_eq!(got.parts.secondary, Spectrum::ZERO);
    // The infinite viewer and a local one, and a directional spot light (GL's spot factor at
    // infinity), whose attenuation GL ignores (so k_0 = 0 is no error there).
    let sun = GlLight {
        position: [1.0, 0.0, 2.0, 0.0],
        spot_direction: [-1.0, 0.0, -2.0],
        spot_cutoff: 30.0,
        spot_exponent: 4.0,
        attenuation: [0.0, 1.0, 1.0],
        ..spot_light(up, [0.0; 3], 0.0, 180.0)
    };
    for local in [false, true] {
        within_tolerance::<T>(
            "a directional spot light",
            &one_light(sun.clone(), 40.0, local),
        );
    }
    // Two-sided lighting: a light behind the front face lights the back face (the back
    // material, −n), and only with two-sided lighting; one-sided, the back face is the front.
    let behind = spot_light([0.0, 0.0, -4.0], [0.0; 3], 2.0, 60.0);
    let mut s = one_light(behind, 10.0, true);
    s.vertex = [1.0, 0.0, -1.0]; // the eye at the origin sees the vertex from the back's side
    s.back_face = true;
    let one_sided = within_tolerance::<T>("a back face, one-sided", &s);
    s.two_side = true;
    let two_sided = within_tolerance::<T>("a back face, two-sided", &s);
    // One-sided: the light is behind n, so only the ambient parts; two-sided: lit from the
    // back's side with the back material.
    assert_eq!(one_sided.parts.secondary, Spectrum::ZERO);
    assert!(two_sided.parts.primary[0] > one_sided.parts.primary[0]);
    assert!(two_sided.parts.secondary[0] > T::ZERO);
    s.back_face = false;
    let front = within_tolerance::<T>("a front face, two-sided", &s);
    assert_eq!(
        front.parts, one_sided.parts,
        "a front face ignores the back material"
    );
}

#[test]
fn hard_gl_cases_are_within_the_tolerance_f32() {
    hard_cases::<f32>();
}

#[test]
fn hard_gl_cases_are_within_the_tolerance_f64() {
    hard_cases::<f64>();
}

/// GL 2.1's initial values (tables 6.9–6.11).
#[test]
fn defaults_are_gls() {
    let l0 = LightParams::<f32>::light0();
    let l1 = LightParams::<f32>::default();
    assert_eq!(
        (l0.ambient, l0.diffuse, l0.specular),
        ([0.0, 0.0, 0.0, 1.0], [1.0; 4], [1.0; 4])
    );
    assert_eq!(
        (l1.diffuse, l1.specular),
        ([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0])
    );
    assert_eq!(l1.position, [0.0, 0.0, 1.0, 0.0]);
    assert_eq!(l1.spot_direction, [0.0, 0.0, -1.0]);
    assert_eq!((l1.spot_exponent, l1.spot_cutoff), (0.0, 180.0));
    assert_eq!(
        (
            l1.constant_attenuation,
            l1.linear_attenuation,
            l1.quadratic_attenuation
        ),
        (1.0, 0.0, 0.0)
    );
    let m = MaterialParams::<f32>::default();
    assert_eq!(
        (m.ambient, m.diffuse),
        ([0.2, 0.2, 0.2, 1.0], [0.8, 0.8, 0.8, 1.0])
    );
    assert_eq!(
        (m.specular, m.emission, m.shininess),
        ([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0], 0.0)
    );
    let lm = LightModel::<f32>::default();
    assert_eq!(lm.ambient, [0.2, 0.2, 0.2, 1.0]);
    assert!(!lm.local_viewer && !lm.two_side);
    assert_eq!(lm.color_control, ColorControl::SingleColor);
    // GL_LIGHT0's defaults make a white light towards +z with no attenuation and no cone.
    let light = l0.light().unwrap();
    assert_eq!(light.intensity(), Spectrum::splat(1.0));
    assert_eq!(light.ambient_intensity(), Spectrum::ZERO);
    assert!(light.cone().is_none());
    assert_eq!(light.max_factor(), 1.0);
    // The default light model's viewer is GL's infinite viewer.
    assert_eq!(lm.viewer(), phong::Viewer::GL_INFINITE);
}

/// Every range GL checks, and phong's narrower ones, named by the GL parameter and the value.
#[test]
fn errors_name_the_gl_parameter_and_the_value() {
    let l0 = LightParams::<f64>::light0();
    let check = |got: phong::Error, field: Field, value: f64, problem: Problem, words: &str| {
        assert_eq!((got.field(), got.problem()), (field, problem), "{got}");
        assert!(
            got.value() == value || (got.value().is_nan() && value.is_nan()),
            "{got}"
        );
        let text = got.to_string();
        assert!(
            text.starts_with(words),
            "{text:?} does not start with {words:?}"
        );
    };
    let e = |p: LightParams<f64>| p.light().unwrap_err();
    check(
        e(LightParams {
            spot_cutoff: 120.0,
            ..l0
        }),
        Field::GlSpotCutoff,
        120.0,
        Problem::NotACutoff,
        "glLight(GL_SPOT_CUTOFF) is 120",
    );
    check(
        e(LightParams {
            spot_cutoff: -1.0,
            ..l0
        }),
        Field::GlSpotCutoff,
        -1.0,
        Problem::Negative,
        "glLight(GL_SPOT_CUTOFF) is -1",
    );
    check(
        e(LightParams {
            spot_exponent: 129.0,
            ..l0
        }),
        Field::GlSpotExponent,
        129.0,
        Problem::TooLarge { limit: 128.0 },
        "glLight(GL_SPOT_EXPONENT) is 129",
    );
    check(
        e(LightParams {
            spot_cutoff: 45.0,
            spot_direction: [0.0; 3],
            ..l0
        }),
        Field::GlSpotDirection,
        0.0,
        Problem::ZeroLength,
        "glLight(GL_SPOT_DIRECTION)",
    );
    check(
        e(LightParams {
            position: [0.0; 4],
            ..l0
        }),
        Field::GlPosition,
        0.0,
        Problem::ZeroLength,
        "glLight(GL_POSITION)",
    );
    check(
        e(LightParams {
            position: [f64::NAN, 0.0, 0.0, 1.0],
            ..l0
        }),
        Field::GlPosition,
        f64::NAN,
        Problem::NotFinite,
        "glLight(GL_POSITION) has x = NaN",
    );
    check(
        e(LightParams {
            position: [0.0, 0.0, 1.0, f64::INFINITY],
            ..l0
        }),
        Field::GlPosition,
        f64::INFINITY,
        Problem::NotFinite,
        "glLight(GL_POSITION) has w = ",
    );
    check(
        e(LightParams {
            diffuse: [1.0, -0.5, 1.0, 1.0],
            ..l0
        }),
        Field::GlLightDiffuse,
        -0.5,
        Problem::Negative,
        "glLight(GL_DIFFUSE) in band 1 is -0.5",
    );
    check(
        e(LightParams {
            specular: [f64::NAN, 0.0, 0.0, 1.0],
            ..l0
        }),
        Field::GlLightSpecular,
        f64::NAN,
        Problem::NotFinite,
        "glLight(GL_SPECULAR) in band 0",
    );
    check(
        e(LightParams {
            ambient: [0.0, 0.0, -1.0, 1.0],
            ..l0
        }),
        Field::GlLightAmbient,
        -1.0,
        Problem::Negative,
        "glLight(GL_AMBIENT) in band 2",
    );
    let positional = LightParams {
        position: [0.0, 0.0, 1.0, 1.0],
        ..l0
    };
    check(
        e(LightParams {
            linear_attenuation: -1.0,
            ..positional
        }),
        Field::GlLinearAttenuation,
        -1.0,
        Problem::Negative,
        "glLight(GL_LINEAR_ATTENUATION) is -1",
    );
    check(
        e(LightParams {
            quadratic_attenuation: -2.0,
            ..positional
        }),
        Field::GlQuadraticAttenuation,
        -2.0,
        Problem::Negative,
        "glLight(GL_QUADRATIC_ATTENUATION) is -2",
    );
    let e0 = e(LightParams {
        constant_attenuation: 0.0,
        linear_attenuation: 1.0,
        ..positional
    });
    assert_eq!(
        (e0.field(), e0.value()),
        (Field::GlConstantAttenuation, 0.0),
        "{e0}"
    );
    assert!(matches!(e0.problem(), Problem::TooSmall { .. }));
    // GL ignores attenuation at infinity: the same coefficients are no error there.
    assert!(
        LightParams {
            constant_attenuation: 0.0,
            linear_attenuation: 1.0,
            ..l0
        }
        .light()
        .is_ok()
    );
    let m = MaterialParams::<f64>::default();
    let em = |p: MaterialParams<f64>| p.material().unwrap_err();
    check(
        em(MaterialParams {
            shininess: 128.5,
            ..m
        }),
        Field::GlShininess,
        128.5,
        Problem::NotBetween {
            min: 0.0,
            max: 128.0,
        },
        "glMaterial(GL_SHININESS) is 128.5",
    );
    check(
        em(MaterialParams {
            shininess: -1.0,
            ..m
        }),
        Field::GlShininess,
        -1.0,
        Problem::NotBetween {
            min: 0.0,
            max: 128.0,
        },
        "glMaterial(GL_SHININESS) is -1",
    );
    check(
        em(MaterialParams {
            shininess: f64::NAN,
            ..m
        }),
        Field::GlShininess,
        f64::NAN,
        Problem::NotFinite,
        "glMaterial(GL_SHININESS) is NaN",
    );
    check(
        em(MaterialParams {
            diffuse: [0.5, 0.5, -0.5, 1.0],
            ..m
        }),
        Field::GlMaterialDiffuse,
        -0.5,
        Problem::Negative,
        "glMaterial(GL_DIFFUSE) in band 2",
    );
    check(
        em(MaterialParams {
            ambient: [-0.5, 0.5, 0.5, 1.0],
            ..m
        }),
        Field::GlMaterialAmbient,
        -0.5,
        Problem::Negative,
        "glMaterial(GL_AMBIENT) in band 0",
    );
    check(
        em(MaterialParams {
            specular: [0.5, f64::INFINITY, 0.5, 1.0],
            ..m
        }),
        Field::GlMaterialSpecular,
        f64::INFINITY,
        Problem::NotFinite,
        "glMaterial(GL_SPECULAR) in band 1",
    );
    check(
        em(MaterialParams {
            emission: [0.5, -2.0, 0.5, 1.0],
            ..m
        }),
        Field::GlMaterialEmission,
        -2.0,
        Problem::Negative,
        "glMaterial(GL_EMISSION) in band 1",
    );
    let lm = LightModel::<f64>::default();
    let neg = LightModel {
        ambient: [0.2, -0.1, 0.2, 1.0],
        ..lm
    }
    .scene_ambient()
    .unwrap_err();
    assert_eq!(
        (neg.field(), neg.index(), neg.value()),
        (Field::GlLightModelAmbient, Some(1), -0.1)
    );
    // The names are paths, and unique.
    for f in Field::ALL {
        assert_eq!(
            Field::ALL.iter().filter(|g| g.name() == f.name()).count(),
            1,
            "{f:?}"
        );
    }
}

/// The alpha GL lights with is the material's diffuse alpha; the others are ignored.
#[test]
fn alpha_is_the_diffuse_alpha() {
    let m = MaterialParams {
        diffuse: [0.8_f32, 0.8, 0.8, 0.25],
        ambient: [0.2, 0.2, 0.2, 0.5],
        ..MaterialParams::default()
    };
    assert_eq!(m.alpha(), 0.25);
    let other = MaterialParams {
        ambient: [0.2, 0.2, 0.2, 1.0],
        ..m
    };
    assert_eq!(m.material().unwrap(), other.material().unwrap());
}
