//! Scenes in config files: every owned type round-trips through JSON, and every kind of
//! invalid data is a serde error naming the field and the value (deserialising goes through
//! the validating constructors).

use phong::{Attenuation, Light, Material, Rgb, Spectrum, Specular, Vec3};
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

/// The error's text for `json` as a `T`.
fn error<T: DeserializeOwned + core::fmt::Debug>(json: &str) -> String {
    serde_json::from_str::<T>(json).unwrap_err().to_string()
}

#[test]
fn invalid_data_is_an_error_naming_the_field_and_the_value() {
    let m = |d: &str, nu: &str| {
        format!(
            r#"{{"ambient": [0, 0, 0], "diffuse": {d}, "specular": [0, 0, 0], "shininess": {nu}}}"#
        )
    };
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
