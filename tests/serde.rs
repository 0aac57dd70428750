//! Scenes in config files: every owned type round-trips through JSON bit for bit (a property
//! test over `phong::strategy`'s values, f32 and f64), and every kind of invalid data is a
//! serde error naming where it stands and what was found (deserialising goes through the
//! validating constructors; numbers are checked as written, decision 11 of the crate docs).

use phong::{Attenuation, Light, Material, Real, Rgb, Spectrum, Specular, Vec3, strategy};
use phong_testkit as support;
use serde::de::DeserializeOwned;

fn round_trip<T: serde::Serialize + DeserializeOwned + PartialEq + core::fmt::Debug>(value: T) {
    let text = serde_json::to_string(&value).unwrap();
    let back: T = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
    assert_eq!(back, value, "{text}");
}

#[test]
fn every_type_round_trips() {
    round_trip(Vec3::new(1.0_f32, -2.5, 1e-30));
    round_trip(Vec3::new(0.1_f64, 1e300, -0.0));
    round_trip(Spectrum::<f32, 4>::from([0.1, 0.2, 0.3, 0.4]));
    let m = Material::new(
        Rgb::splat(0.1_f32),
        Rgb::from([0.7, 0.2, 0.2]),
        Rgb::splat(0.5),
        40.0,
    )
    .unwrap()
    .with_specular_model(Specular::BlinnPhong);
    round_trip(m);
    round_trip(Attenuation::<f64>::clamped(1.0, 0.1, 0.01).unwrap());
    round_trip(Attenuation::<f32>::opengl(0.5, 0.0, 0.25).unwrap());
    round_trip(Attenuation::<f32>::NONE);
    round_trip(
        Light::point(
            Vec3::new(1.0_f32, 2.0, 3.0),
            Rgb::splat(0.8),
            Attenuation::NONE,
        )
        .unwrap(),
    );
    round_trip(Light::directional(Vec3::new(0.0_f64, 3.0, 4.0), Spectrum::<f64, 1>::ONE).unwrap());
    round_trip(Specular::BlinnPhong);
    round_trip(phong::Falloff::OpenGl);
    round_trip(phong::Effects::NONE.with_diffuse(true));
    assert_eq!(
        serde_json::to_string(&phong::Falloff::OpenGl).unwrap(),
        "\"opengl\""
    );
    assert_eq!(
        serde_json::to_string(&Specular::BlinnPhong).unwrap(),
        "\"blinn_phong\""
    );
}

#[test]
fn the_documented_forms_read() {
    let m: Material<f32, 3> = serde_json::from_str(
        r#"{"ambient": [0.1, 0.1, 0.1], "diffuse": [0.7, 0.2, 0.2], "specular": [0.5, 0.5, 0.5],
            "shininess": 40, "model": "blinn_phong"}"#,
    )
    .unwrap();
    assert_eq!(
        (m.shininess(), m.specular_model()),
        (40.0, Specular::BlinnPhong)
    );
    let l: Light<f64, 3> = serde_json::from_str(
        r#"{"point": {"position": [0, 0, 2], "intensity": [1, 1, 1],
                      "attenuation": {"falloff": "opengl", "constant": 1, "linear": 0, "quadratic": "0.25"}}}"#,
    )
    .unwrap();
    assert_eq!(
        l,
        Light::point(
            Vec3::new(0.0, 0.0, 2.0),
            Rgb::ONE,
            Attenuation::opengl(1.0, 0.0, 0.25).unwrap()
        )
        .unwrap()
    );
    let d: Light<f32, 3> = serde_json::from_str(
        r#"{"directional": {"towards_light": [0, 0, 5], "intensity": [1, 1, 1]}}"#,
    )
    .unwrap();
    assert_eq!(d, Light::directional(Vec3::Z, Rgb::ONE).unwrap());
    let none: Light<f32, 3> =
        serde_json::from_str(r#"{"point": {"position": [0, 0, 1], "intensity": [1, 1, 1]}}"#)
            .unwrap();
    assert_eq!(
        none,
        Light::point(Vec3::Z, Rgb::ONE, Attenuation::NONE).unwrap()
    );
}

/// A spot light's cone is one more key of its light, written only where there is one; each
/// kind reads back as its constructor builds it, and every invalid cone is the constructor's
/// sentence at its key path.
#[test]
fn cones_read_write_and_refuse_by_name() {
    use phong::Cone;
    let gl = Cone::gl(Vec3::new(0.0_f32, -1.0, -1.0), 20.0, 30.0).unwrap();
    let smooth = Cone::smooth(Vec3::new(0.3_f64, 0.0, -1.0), 0.2, 0.7).unwrap();
    round_trip(gl);
    round_trip(smooth);
    // π/2 in f32 lies above π/2; it is accepted (MAX_OUTER_ANGLE) and reads back.
    round_trip(Cone::smooth(-Vec3::Z, 0.0_f32, core::f32::consts::FRAC_PI_2).unwrap());
    round_trip(Cone::smooth(-Vec3::Z, 0.0_f64, core::f64::consts::FRAC_PI_2).unwrap());
    let lamp = Light::point(Vec3::Z, Rgb::ONE, Attenuation::NONE).unwrap();
    round_trip(lamp.with_cone(gl));
    round_trip(
        Light::directional(Vec3::Z, Rgb::splat(0.5_f64))
            .unwrap()
            .with_cone(smooth),
    );
    let text = serde_json::to_string(&lamp).unwrap();
    assert!(!text.contains("cone"), "no cone, no key: {text}");
    let l: Light<f64, 3> = serde_json::from_str(
        r#"{"point": {"position": [0, 0, 2], "intensity": [1, 1, 1],
                      "cone": {"gl": {"direction": [0, 0, -3], "exponent": 2, "cutoff": 45}}}}"#,
    )
    .unwrap();
    let want = Light::point(Vec3::new(0.0, 0.0, 2.0), Rgb::ONE, Attenuation::NONE)
        .unwrap()
        .with_cone(Cone::gl(-Vec3::Z, 2.0, 45.0).unwrap());
    assert_eq!(l, want);
    let c: Cone<f32> =
        serde_json::from_str(r#"{"smooth": {"direction": [0, 0, -1], "inner": 0, "outer": 0.5}}"#)
            .unwrap();
    assert_eq!(c, Cone::smooth(-Vec3::Z, 0.0, 0.5).unwrap());
    // Cutoff 180 is OpenGL's "no cone": the light reads back as a point light.
    let open: Light<f32, 3> = serde_json::from_str(
        r#"{"point": {"position": [0, 0, 1], "intensity": [1, 1, 1],
                      "cone": {"gl": {"direction": [0, 0, -1], "exponent": 5, "cutoff": 180}}}}"#,
    )
    .unwrap();
    assert_eq!(open.cone(), None);
    let starts = |e: String, want: &str| assert!(e.starts_with(want), "{e}\nwanted: {want}");
    let cone = |body: &str| {
        format!(r#"{{"point": {{"position": [0, 0, 1], "intensity": [1, 1, 1], "cone": {body}}}}}"#)
    };
    let gl_cone = |e: &str, cutoff: &str| {
        cone(&format!(
            r#"{{"gl": {{"direction": [0, 0, -1], "exponent": {e}, "cutoff": {cutoff}}}}}"#
        ))
    };
    for (e, cutoff, want) in [
        (
            "1",
            "120",
            "the spot cutoff (GL_SPOT_CUTOFF) is 120, but it must be in [0, 90] or exactly 180",
        ),
        // As written, not as rounded to f32 (which would be 90).
        (
            "1",
            "90.000001",
            "the spot cutoff (GL_SPOT_CUTOFF) is 90.000001, but it must be in [0, 90] or exactly 180",
        ),
        (
            "1",
            "\"NaN\"",
            "the spot cutoff (GL_SPOT_CUTOFF) is NaN, but it must be finite",
        ),
        (
            "200",
            "30",
            "the spot exponent (GL_SPOT_EXPONENT) is 200, but it must be at most 128",
        ),
        (
            "1e300",
            "30",
            "the spot exponent (GL_SPOT_EXPONENT) is 1e300, but it must be at most 128",
        ),
        (
            "-1",
            "30",
            "the spot exponent (GL_SPOT_EXPONENT) is -1, but it must not be negative",
        ),
    ] {
        starts(error::<Light<f32, 3>>(&gl_cone(e, cutoff)), want);
    }
    let e = error::<Light<f32, 3>>(&cone(
        r#"{"smooth": {"direction": [0, 0, 0], "inner": 0, "outer": 0.5}}"#,
    ));
    assert!(e.contains("non-zero length"), "{e}");
    let e = error::<Light<f32, 3>>(&cone(
        r#"{"smooth": {"direction": [0, 0, -1], "inner": 0.5, "outer": 0.5}}"#,
    ));
    assert!(e.contains("inner cone angle"), "{e}");
    let e = error::<Light<f32, 3>>(&cone(r#"{"cookie": {}}"#));
    assert!(
        e.starts_with("point.cone: unknown field `cookie`, expected `gl` or `smooth`"),
        "{e}"
    );
    let e = error::<Light<f32, 3>>(&cone(r#"{"gl": {"direction": [0, 0, -1], "exponent": 1}}"#));
    assert!(
        e.starts_with("point.cone.gl: missing field `cutoff`"),
        "{e}"
    );
}

/// The error's text for `json` as a `T`.
fn error<T: DeserializeOwned + core::fmt::Debug>(json: &str) -> String {
    serde_json::from_str::<T>(json).unwrap_err().to_string()
}

/// A material's JSON with the diffuse list `d`, the shininess `nu` and `rest` after them.
fn material_json(d: &str, nu: &str, rest: &str) -> String {
    format!(
        r#"{{"ambient": [0, 0, 0], "diffuse": {d}, "specular": [0, 0, 0], "shininess": {nu}{rest}}}"#
    )
}

#[test]
fn invalid_data_is_an_error_naming_the_field_and_the_value() {
    let m = |d: &str, nu: &str| material_json(d, nu, "");
    // Negative.
    let e = error::<Material<f32, 3>>(&m("[0.5, -0.25, 0.5]", "1"));
    assert!(
        e.starts_with(
            "the material's diffuse coefficient R_d in band 1 is -0.25, but it must not be negative"
        ),
        "{e}"
    );
    // NaN as a string (JSON has no NaN): read, then rejected by name.
    let e = error::<Material<f32, 3>>(&m("[0, 0, 0]", r#""NaN""#));
    assert!(
        e.starts_with("the material's shininess ν is NaN, but it must be finite"),
        "{e}"
    );
    // A string that is no number at all.
    let e = error::<Material<f32, 3>>(&m("[0, 0, 0]", r#""shiny""#));
    assert!(
        e.contains("invalid value: string \"shiny\", expected a number"),
        "{e}"
    );
    // Bands that are no list: the error says what was expected.
    let e = error::<Material<f32, 3>>(&m(r#""red""#, "1"));
    assert!(
        e.contains("invalid type: string \"red\", expected a list of 3 numbers"),
        "{e}"
    );
    // Wrong band count.
    let e = error::<Material<f32, 3>>(&m("[0.5, 0.5]", "1"));
    assert!(
        e.starts_with("the material's diffuse coefficient R_d has 2 values, but it needs 3"),
        "{e}"
    );
    let e = error::<Spectrum<f64, 4>>("[1, 2, 3]");
    assert!(
        e.starts_with("a spectrum has 3 values, but it needs 4"),
        "{e}"
    );
    // Three bands are a spectrum too, not a vector.
    let e = error::<Spectrum<f32, 3>>("[1, 2]");
    assert!(
        e.starts_with("a spectrum has 2 values, but it needs 3"),
        "{e}"
    );
    let e = error::<phong::Vec3<f32>>("[1, 2, 3, 4]");
    assert!(
        e.starts_with("a vector has 4 values, but it needs 3"),
        "{e}"
    );
    // OpenGL c0 = 0.
    let e = error::<Attenuation<f32>>(
        r#"{"falloff": "opengl", "constant": 0, "linear": 1, "quadratic": 0}"#,
    );
    assert!(
        e.starts_with(
            "the attenuation's constant coefficient c0 is 0, but it must be at least 2.1"
        ),
        "{e}"
    );
    // All-zero attenuation.
    let e = error::<Attenuation<f64>>(r#"{"constant": 0, "linear": 0, "quadratic": 0}"#);
    assert!(e.starts_with("the attenuation's constant coefficient c0 is 0, but the three coefficients must not all be 0"), "{e}");
    // Too large for the type.
    let e = error::<Light<f32, 3>>(
        r#"{"directional": {"towards_light": [0, 0, 1], "intensity": [1, 1e30, 1]}}"#,
    );
    assert!(
        e.starts_with("the light's intensity in band 1 is 1e30, but it must be at most 4.6"),
        "{e}"
    );
    // A zero direction, a non-finite position.
    let e = error::<Light<f32, 3>>(
        r#"{"directional": {"towards_light": [0, 0, 0], "intensity": [1, 1, 1]}}"#,
    );
    assert!(
        e.starts_with("the light's direction is 0, but a direction needs a non-zero length"),
        "{e}"
    );
    let e =
        error::<Light<f32, 3>>(r#"{"point": {"position": [0, "inf", 0], "intensity": [1, 1, 1]}}"#);
    assert!(
        e.starts_with("the light's position has y = inf, but it must be finite"),
        "{e}"
    );
    let e = error::<Light<f32, 3>>(r#"{"point": {"position": [0, 0], "intensity": [1, 1, 1]}}"#);
    assert!(
        e.starts_with("the light's position has 2 values, but it needs 3"),
        "{e}"
    );
    // Unknown fields are refused, not ignored (a typo would otherwise pass silently).
    let e =
        error::<Attenuation<f32>>(r#"{"constant": 1, "linear": 0, "quadratic": 0, "qudratic": 1}"#);
    assert!(e.contains("unknown field `qudratic`"), "{e}");
}

/// The issue's cases: a directional light whose normalised direction is not exactly
/// representable was written normalised and normalised again on reading, which moved its last
/// bit (`(1, 1, 0)`: `0.70710677` read back as `0.7071068`; f64 `…475` as `…476`).
#[test]
fn a_normalised_direction_reads_back_bit_for_bit() {
    round_trip(Light::directional(Vec3::new(1.0_f32, 1.0, 0.0), Rgb::ONE).unwrap());
    round_trip(Light::directional(Vec3::new(1.0_f64, 1.0, 0.0), Rgb::ONE).unwrap());
    round_trip(Light::directional(Vec3::new(1.0_f32, 2.0, 3.0), Rgb::ONE).unwrap());
    round_trip(Light::directional(Vec3::new(-1e-30_f64, 7.0, 1e-3), Rgb::ONE).unwrap());
}

/// Every light, material, attenuation, vector and spectrum the strategies draw, and
/// directional lights towards vectors of any length (so that the constructor normalises):
/// written and read back, equal bit for bit (`PartialEq` on the floats; no value drawn is
/// NaN or −0 where +0 is stored).
fn round_trips<T: Real + serde::Serialize + DeserializeOwned>()
-> impl Fn(&mut proptest::test_runner::TestRunner) {
    |runner| {
        let all = (
            strategy::light::<T, 3>(),
            strategy::material::<T, 3>(),
            strategy::attenuation::<T>(),
            strategy::vector::<T>(),
            strategy::spectrum::<T, 4>(2.0),
            strategy::material::<T, 1>(),
        );
        runner
            .run(&all, |(light, material, attenuation, v, s, mono)| {
                round_trip(light);
                round_trip(material);
                round_trip(attenuation);
                round_trip(v);
                round_trip(s);
                round_trip(mono);
                if let Ok(sun) = Light::directional(v, Rgb::splat(T::ONE)) {
                    round_trip(sun);
                }
                Ok(())
            })
            .unwrap();
    }
}

#[test]
fn every_drawn_value_round_trips() {
    let mut runner = proptest::test_runner::TestRunner::new(support::config(4096));
    round_trips::<f32>()(&mut runner);
    round_trips::<f64>()(&mut runner);
}

/// What the issue found unnamed: each error now says where it stands and what was found.
#[test]
fn every_invalid_value_says_where_it_stands() {
    let m = material_json;
    let starts = |e: String, want: &str| assert!(e.starts_with(want), "{e}\nwanted: {want}");
    // Out of the format's range: serde_json's message after the key path.
    starts(
        error::<Material<f32, 3>>(&m("[0, 0, 0]", "1e400", "")),
        "shininess: number out of range",
    );
    starts(
        error::<Material<f64, 3>>(&m("[0, 1e400, 0]", "1", "")),
        "diffuse[1]: number out of range",
    );
    starts(
        error::<Light<f32, 3>>(
            r#"{"point": {"position": [0, 0, -1e400], "intensity": [1, 1, 1]}}"#,
        ),
        "point.position[2]: number out of range",
    );
    starts(
        error::<Light<f32, 3>>(
            r#"{"point": {"position": [0, 0, 1], "intensity": [1, 1, 1],
                "attenuation": {"constant": 1, "linear": 1e999, "quadratic": 0}}}"#,
        ),
        "point.attenuation.linear: number out of range",
    );
    // Wrong types and null.
    starts(
        error::<Material<f32, 3>>(&m("[0, 0, 0]", r#""abc""#, "")),
        r#"shininess: invalid value: string "abc", expected a number"#,
    );
    starts(
        error::<Material<f32, 3>>(&m(r#"[0.5, "x", 0.5]"#, "1", "")),
        r#"diffuse[1]: invalid value: string "x", expected a number"#,
    );
    starts(
        error::<Material<f32, 3>>(&m("[0, 0, 0]", "null", "")),
        "shininess: invalid type: null, expected a number",
    );
    starts(
        error::<Material<f32, 3>>(&m("null", "1", "")),
        "diffuse: invalid type: null, expected a list of 3 numbers",
    );
    starts(
        error::<Light<f64, 3>>(r#"{"directional": {"towards_light": [0, 0, 1], "intensity": 7}}"#),
        "directional.intensity: invalid type: integer `7`, expected a list of 3 numbers",
    );
    // Unknown variants, keys; missing and repeated keys.
    starts(
        error::<Material<f32, 3>>(&m("[0, 0, 0]", "1", r#", "model": "blinn""#)),
        "model: unknown variant `blinn`, expected `phong` or `blinn_phong`",
    );
    starts(
        error::<Light<f32, 3>>(
            r#"{"point": {"position": [0, 0, 1], "intensity": [1, 1, 1],
                "attenuation": {"falloff": "gl", "constant": 1, "linear": 0, "quadratic": 0}}}"#,
        ),
        "point.attenuation.falloff: unknown variant `gl`, expected `clamped` or `opengl`",
    );
    starts(
        error::<Light<f32, 3>>(r#"{"spot": {}}"#),
        "unknown field `spot`, expected `point` or `directional`",
    );
    starts(
        error::<Light<f32, 3>>(r#"{"point": {"position": [0, 0, 1], "colour": [1, 1, 1]}}"#),
        "point: unknown field `colour`, expected one of `position`, `intensity`, `attenuation`",
    );
    starts(
        error::<Light<f32, 3>>(r#"{"point": {"position": [0, 0, 1]}}"#),
        "point: missing field `intensity`",
    );
    starts(
        error::<Material<f32, 3>>(&m("[0, 0, 0]", "1", r#", "shininess": 2"#)),
        "duplicate field `shininess`",
    );
}

/// Numbers are checked as written (decision 11), so f32 and f64 reject the same inputs and
/// name the value as the file wrote it — except a value between the two types' limits.
#[test]
fn numbers_are_checked_as_written_in_both_types() {
    let m = |nu: &str, d: &str| material_json(&format!("[{d}, 0, 0]"), nu, "");
    // 1e300: above both limits; f32 used to say "ν is inf".
    let f32_says = error::<Material<f32, 3>>(&m("1e300", "0"));
    assert!(
        f32_says
            .starts_with("the material's shininess ν is 1e300, but it must be at most 4.611686e18"),
        "{f32_says}"
    );
    let f64_says = error::<Material<f64, 3>>(&m("1e300", "0"));
    assert!(
        f64_says.starts_with("the material's shininess ν is 1e300, but it must be at most 3.3"),
        "{f64_says}"
    );
    // −1e-50 rounds to −0 in f32, which used to pass as 0: negative in both.
    for e in [
        error::<Material<f32, 3>>(&m("1", "-1e-50")),
        error::<Material<f64, 3>>(&m("1", "-1e-50")),
    ] {
        assert!(
            e.starts_with("the material's diffuse coefficient R_d in band 0 is -1e-50, but it must not be negative"),
            "{e}"
        );
    }
    // 1e-50 rounds to 0 in f32: valid in both (a tiny non-negative coefficient).
    let tiny: Material<f32, 3> = serde_json::from_str(&m("1", "1e-50")).unwrap();
    assert_eq!(tiny.diffuse().0, [0.0; 3]);
    // A position beyond f32's range: out of range in f32, a valid position in f64 (the one
    // documented difference).
    let far = r#"{"point": {"position": [1e300, 0, 0], "intensity": [1, 1, 1]}}"#;
    let e = error::<Light<f32, 3>>(far);
    assert!(
        e.starts_with("the light's position has x = 1e300, but it rounds to ±∞ in the scalar type, whose largest value is 3.4028235e38"),
        "{e}"
    );
    assert!(serde_json::from_str::<Light<f64, 3>>(far).is_ok());
    // Between the limits: 1e20 is above f32's value_limit (4.6e18) and below f64's.
    let e = error::<Light<f32, 3>>(
        r#"{"directional": {"towards_light": [0, 0, 1], "intensity": [1, 1e20, 1]}}"#,
    );
    assert!(
        e.starts_with(
            "the light's intensity in band 1 is 1e20, but it must be at most 4.611686e18"
        ),
        "{e}"
    );
}

/// A `Vec3` or `Spectrum` may hold NaN and ±∞ (a degenerate eye is valid input); JSON has no
/// such numbers and serde_json would write `null`, which does not read back (found by the
/// `json` fuzz target): they are written as the strings the reader takes.
#[test]
fn non_finite_vectors_round_trip_as_strings() {
    let v = Vec3::new(f64::NEG_INFINITY, -0.0, f64::NAN);
    let text = serde_json::to_string(&v).unwrap();
    assert_eq!(text, r#"["-inf",-0.0,"NaN"]"#);
    let back: Vec3<f64> = serde_json::from_str(&text).unwrap();
    assert!(
        back.x == f64::NEG_INFINITY && back.y.to_bits() == (-0.0_f64).to_bits() && back.z.is_nan()
    );
    let s = Spectrum::<f32, 2>::from([f32::INFINITY, 0.5]);
    round_trip(s);
}

#[test]
fn emission_is_optional_written_only_when_set_and_checked() {
    let dark = Material::new(Rgb::splat(0.1_f32), Rgb::splat(0.5), Rgb::splat(0.25), 8.0).unwrap();
    let text = serde_json::to_string(&dark).unwrap();
    assert!(!text.contains("emission"), "{text}");
    let lamp = dark.with_emission(Rgb::from([0.5, 0.25, 0.0])).unwrap();
    let text = serde_json::to_string(&lamp).unwrap();
    assert!(text.contains(r#""emission":[0.5,0.25,0.0]"#), "{text}");
    round_trip(lamp);
    let read: Material<f32, 3> = serde_json::from_str(&material_json(
        "[0.5, 0.5, 0.5]",
        "8",
        r#", "emission": [1, 0, 2]"#,
    ))
    .unwrap();
    assert_eq!(<[f32; 3]>::from(read.emission()), [1.0, 0.0, 2.0]);
    let e = error::<Material<f32, 3>>(&material_json(
        "[0, 0, 0]",
        "1",
        r#", "emission": [0, -1, 0]"#,
    ));
    assert!(
        e.starts_with("the material's emission E in band 1 is -1, but it must not be negative"),
        "{e}"
    );
}

#[test]
fn a_range_is_read_written_and_checked_as_written() {
    // Decision 17: glTF's range, an optional key of the attenuation, written only where there
    // is one.
    let gltf = Attenuation::<f32>::clamped(0.0, 0.0, 1.0)
        .unwrap()
        .with_range(7.5)
        .unwrap();
    round_trip(gltf);
    round_trip(
        Attenuation::<f64>::clamped(1.0, 0.0, 0.5)
            .unwrap()
            .with_range(1e-3)
            .unwrap(),
    );
    let lamp = Light::point(Vec3::new(0.0_f32, 1.0, 0.0), Rgb::splat(1.0), gltf).unwrap();
    round_trip(lamp);
    let json = serde_json::to_string(&Attenuation::<f32>::NONE).unwrap();
    assert!(!json.contains("range"), "{json}");
    let json = serde_json::to_string(&gltf).unwrap();
    assert!(json.ends_with(r#""range":7.5}"#), "{json}");
    let read: Attenuation<f32> =
        serde_json::from_str(r#"{"constant": 1, "linear": 0, "quadratic": 0, "range": 2}"#)
            .unwrap();
    assert_eq!(
        (read.range(), read.window(1.0)),
        (Some(2.0), 1.0 - 1.0 / 16.0)
    );
    // Not above 0, as written (1e-50 is positive but 0 in f32), and beyond f32 (1e39).
    let at = |r: &str| {
        error::<Attenuation<f32>>(&format!(
            r#"{{"constant": 1, "linear": 0, "quadratic": 0, "range": {r}}}"#
        ))
    };
    for (r, written) in [("0", "0"), ("-2", "-2"), ("1e-50", "1e-50")] {
        let e = at(r);
        // The value as written, not the 0 it rounds to in f32.
        let start = format!("the light's range (glTF range) is {written}, but it must be above 0");
        assert!(e.starts_with(&start), "{r}: {e}");
    }
    let e = at("1e39");
    assert!(e.contains("1e39") && e.contains("rounds to ±∞"), "{e}");
    // f64 takes both.
    let read: Attenuation<f64> =
        serde_json::from_str(r#"{"constant": 1, "linear": 0, "quadratic": 0, "range": 1e39}"#)
            .unwrap();
    assert_eq!(read.range(), Some(1e39));
}

#[test]
fn light_colours_are_optional_written_only_when_apart_and_checked() {
    // Decision 20: OpenGL's colours apart, two optional keys of either light kind.
    let sun = Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Rgb::splat(1.0)).unwrap();
    let json = serde_json::to_string(&sun).unwrap();
    assert!(
        !json.contains("specular") && !json.contains("ambient"),
        "{json}"
    );
    let apart = sun
        .with_colors(
            Rgb::from([0.25, 0.0, 0.0]),
            Rgb::splat(1.0),
            Rgb::splat(0.5),
        )
        .unwrap();
    let json = serde_json::to_string(&apart).unwrap();
    assert!(
        json.ends_with(r#""specular":[0.5,0.5,0.5],"ambient":[0.25,0.0,0.0]}}"#),
        "{json}"
    );
    round_trip(apart);
    // The specular intensity alone: no ambient key.
    let specular = sun
        .with_colors(Spectrum::ZERO, Rgb::splat(1.0), Rgb::splat(0.0))
        .unwrap();
    let json = serde_json::to_string(&specular).unwrap();
    assert!(
        json.contains(r#""specular":[0.0,0.0,0.0]"#) && !json.contains("ambient"),
        "{json}"
    );
    round_trip(specular);
    // Read: a missing `specular` is the intensity, a missing `ambient` 0.
    let read: Light<f32, 3> = serde_json::from_str(
        r#"{"point": {"position": [0, 0, 1], "intensity": [1, 1, 1], "ambient": [0.5, 0, 0]}}"#,
    )
    .unwrap();
    assert_eq!(read.specular_intensity(), read.intensity());
    assert_eq!(<[f32; 3]>::from(read.ambient_intensity()), [0.5, 0.0, 0.0]);
    let e = error::<Light<f32, 3>>(
        r#"{"directional": {"towards_light": [0, 0, 1], "intensity": [1, 1, 1], "specular": [0, -2, 0]}}"#,
    );
    assert!(
        e.starts_with(
            "the light's specular intensity in band 1 is -2, but it must not be negative"
        ),
        "{e}"
    );
    let e = error::<Light<f32, 3>>(
        r#"{"directional": {"towards_light": [0, 0, 1], "intensity": [1, 1, 1], "ambient": [0, 0, "NaN"]}}"#,
    );
    assert!(
        e.contains("the light's ambient intensity in band 2 is NaN"),
        "{e}"
    );
}
