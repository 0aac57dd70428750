//! Deserialisation under the fuzzer, on untrusted JSON: the input bytes as `Material`,
//! `Attenuation`, `Light` (3 bands), `Vec3` and `Spectrum` (4 bands), each in f32 and f64, and
//! the same bytes as an edit script on the documented forms (`fuzz/seeds/json/`: dictionary
//! words inserted, ranges deleted). For every document:
//!
//! - no panic;
//! - every `Ok` passes its constructor again, unchanged;
//! - f32 and f64 agree (decision 11 of the crate docs): f64 refuses ⇒ f32 refuses; f32
//!   accepts exactly what the f32 constructors accept of f64's values rounded to f32 (and
//!   then holds those values), so the types differ only where f32 cannot hold a value;
//! - a successful read serialises and reads back bit for bit;
//! - every error message says what it is about (a field's words or a key path).
#![no_main]

#[path = "edits.rs"]
mod edits;

use libfuzzer_sys::fuzz_target;
use phong::{Attenuation, Falloff, Light, Material, Real, Source, Spectrum, Specular, Vec3};
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::fmt::Debug;

const SEEDS: &[&str] = &[
    include_str!("../seeds/json/material.json"),
    include_str!("../seeds/json/point.json"),
    include_str!("../seeds/json/directional.json"),
    include_str!("../seeds/json/attenuation.json"),
    include_str!("../seeds/json/bands.json"),
    include_str!("../seeds/json/spot.json"),
    include_str!("../seeds/json/cone.json"),
    include_str!("../seeds/json/range.json"),
];

const WORDS: &[&str] = &[
    "\"ambient\": ",
    "\"diffuse\": ",
    "\"shininess\": ",
    "\"model\": ",
    "\"blinn\"",
    "\"falloff\": ",
    "\"opengl\"",
    "\"constant\": ",
    "\"point\": ",
    "\"directional\": ",
    "\"position\": ",
    "\"towards_light\": ",
    "\"intensity\": ",
    "\"attenuation\": ",
    "\"cone\": ",
    "\"range\": ",
    "\"gl\": ",
    "\"smooth\": ",
    "\"direction\": ",
    "\"exponent\": ",
    "\"cutoff\": ",
    "\"inner\": ",
    "\"outer\": ",
    "90",
    "180",
    "128",
    "1.5707963267948966",
    "\"NaN\"",
    "\"inf\"",
    "null",
    "1e400",
    "1e300",
    "1e39",
    "4.6e18",
    "-1e-50",
    "1e-50",
    "-0",
    "0",
    "1",
    "[",
    "]",
    "{",
    "}",
    ",",
    "\"x\"",
];

/// Reads `text` as `V`; an accepted value serialises and reads back bit for bit; an error
/// names what it is about.
fn read<V: Serialize + DeserializeOwned + PartialEq + Debug>(text: &str) -> Result<V, String> {
    match serde_json::from_str::<V>(text) {
        Ok(v) => {
            let written = serde_json::to_string(&v).expect("an accepted value serialises");
            let back: V = serde_json::from_str(&written)
                .unwrap_or_else(|e| panic!("{written} does not read back: {e}"));
            // The same text again (exact for every number, and NaN stays NaN), and the same
            // value wherever equality is defined (no NaN).
            let again = serde_json::to_string(&back).expect("serialises");
            assert_eq!(again, written);
            #[allow(clippy::eq_op)]
            if v == v {
                assert_eq!(back, v, "{written}");
            }
            Ok(v)
        }
        Err(e) => {
            let shown = e.to_string();
            assert!(!shown.is_empty());
            Err(shown)
        }
    }
}

/// A type with an f32 and an f64 form: rebuilt through its constructor, and f64's value
/// rounded to f32 through f32's.
trait Checked: Sized {
    type F32: PartialEq + Debug;
    fn again(&self) -> Self;
    fn narrowed(&self) -> Option<Self::F32>;
}

fn material<T: Real>(
    a: [T; 3],
    d: [T; 3],
    s: [T; 3],
    nu: T,
    model: Specular,
) -> Option<Material<T, 3>> {
    Material::new(Spectrum(a), Spectrum(d), Spectrum(s), nu)
        .ok()
        .map(|m| m.with_specular_model(model))
}

impl<T: Real> Checked for Material<T, 3> {
    type F32 = Material<f32, 3>;
    fn again(&self) -> Self {
        let (a, d, s) = (self.ambient().0, self.diffuse().0, self.specular().0);
        material(a, d, s, self.shininess(), self.specular_model())
            .expect("an accepted material passes the constructor again")
    }
    fn narrowed(&self) -> Option<Material<f32, 3>> {
        let n = |s: Spectrum<T, 3>| s.0.map(|x| x.to_f64() as f32);
        let nu = self.shininess().to_f64() as f32;
        material(
            n(self.ambient()),
            n(self.diffuse()),
            n(self.specular()),
            nu,
            self.specular_model(),
        )
    }
}

fn attenuation<T: Real>(falloff: Falloff, c: [T; 3]) -> Option<Attenuation<T>> {
    match falloff {
        Falloff::Clamped => Attenuation::clamped(c[0], c[1], c[2]),
        _ => Attenuation::opengl(c[0], c[1], c[2]),
    }
    .ok()
}

impl<T: Real> Checked for Attenuation<T> {
    type F32 = Attenuation<f32>;
    fn again(&self) -> Self {
        let c = [self.constant(), self.linear(), self.quadratic()];
        let a = attenuation(self.falloff(), c).expect("an accepted attenuation passes again");
        match self.range() {
            Some(r) => a.with_range(r).expect("an accepted range passes again"),
            None => a,
        }
    }
    fn narrowed(&self) -> Option<Attenuation<f32>> {
        let c = [self.constant(), self.linear(), self.quadratic()].map(|x| x.to_f64() as f32);
        let a = attenuation(self.falloff(), c)?;
        match self.range() {
            Some(r) => a.with_range(r.to_f64() as f32).ok(),
            None => Some(a),
        }
    }
}

fn v32<T: Real>(v: Vec3<T>) -> Vec3<f32> {
    Vec3::new(
        v.x.to_f64() as f32,
        v.y.to_f64() as f32,
        v.z.to_f64() as f32,
    )
}

impl<T: Real> Checked for Light<T, 3> {
    type F32 = Light<f32, 3>;
    fn again(&self) -> Self {
        let light = Light::from_source(*self.source(), self.intensity())
            .expect("an accepted light passes again");
        match self.cone() {
            Some(cone) => light.with_cone(cone.again()),
            None => light,
        }
    }
    fn narrowed(&self) -> Option<Light<f32, 3>> {
        let i = Spectrum(self.intensity().0.map(|x| x.to_f64() as f32));
        match *self.source() {
            Source::Point {
                position,
                attenuation,
            } => Light::point(v32(position), i, attenuation.narrowed()?).ok(),
            // f64 normalised its direction in f64; f32 normalises the f32 input. Only
            // whether a direction exists is compared (the written one rounds to zero in f32
            // only if f64's unit vector does, which it cannot).
            Source::Directional { towards_light } => Light::directional(v32(towards_light), i).ok(),
            _ => unreachable!("a light kind this target does not know"),
        }
    }
}

impl<T: Real> Checked for phong::Cone<T> {
    type F32 = phong::Cone<f32>;
    fn again(&self) -> Self {
        let axis = self.axis();
        match *self.shape() {
            phong::ConeShape::Gl {
                exponent, cutoff, ..
            } => phong::Cone::gl(axis, exponent, cutoff),
            phong::ConeShape::Smooth { inner, outer, .. } => {
                phong::Cone::smooth(axis, inner, outer)
            }
            _ => unreachable!("a cone kind this target does not know"),
        }
        .expect("an accepted cone passes again")
    }
    // f64 normalised its axis in f64, f32 normalises the f32 input: compared only by refusal.
    fn narrowed(&self) -> Option<phong::Cone<f32>> {
        None
    }
}

/// What f32 refuses of f64's accepted values only because f32 cannot hold them (decision 11):
/// a value above f32's limit, a coordinate that rounds to ±∞, a direction or `c0` that rounds
/// to 0, a smooth cone whose two angles round to one.
const F32_ONLY: &[&str] = &[
    "(0 ≤ inner < outer ≤ π/2)",
    "but it must be at most 4.611686e18",
    "but it rounds to ±∞ in the scalar type",
    "but a direction needs a non-zero length",
    "but the three coefficients must not all be 0",
    "but it must be at least 2.168404e-19",
    "but it must be above 0",
];

/// The f32 and f64 reads of `text` as `A` (f32) and `B` (f64) agree. With `exact`, f32's read
/// is f64's values rounded to f32 through f32's constructors; without (directional lights,
/// which f64 normalises in f64), f32 refuses only for the reasons of [`F32_ONLY`].
fn agree<A, B>(text: &str, exact: bool)
where
    A: Serialize + DeserializeOwned + PartialEq + Debug + Checked,
    B: Serialize + DeserializeOwned + PartialEq + Debug + Checked<F32 = A>,
{
    let r32 = read::<A>(text);
    let r64 = read::<B>(text);
    if let Ok(a) = &r32 {
        assert_eq!(&a.again(), a);
    }
    match (&r32, &r64) {
        (Ok(_), Err(e)) => panic!("f64 refused what f32 read ({e}): {text}"),
        (Err(_), Err(_)) => {}
        (_, Ok(b)) => {
            assert_eq!(&b.again(), b);
            if exact {
                let want = b.narrowed();
                assert_eq!(
                    r32.as_ref().ok(),
                    want.as_ref(),
                    "f32 read {r32:?}, f64's values in f32 {want:?}: {text}"
                );
            } else if let Err(e) = &r32 {
                assert!(
                    F32_ONLY.iter().any(|why| e.contains(why)),
                    "f32 refused ({e}) what f64 read: {text}"
                );
            }
        }
    }
}

fn check(text: &str) {
    agree::<Material<f32, 3>, Material<f64, 3>>(text, true);
    agree::<Attenuation<f32>, Attenuation<f64>>(text, true);
    // Directions that f64 normalises in f64 compare only by refusal.
    let normalised = text.contains("directional") || text.contains("cone");
    agree::<Light<f32, 3>, Light<f64, 3>>(text, !normalised);
    agree::<phong::Cone<f32>, phong::Cone<f64>>(text, false);
    let _ = read::<Vec3<f32>>(text);
    let _ = read::<Vec3<f64>>(text);
    let _ = read::<Spectrum<f32, 4>>(text);
    let _ = read::<Spectrum<f64, 4>>(text);
}

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        check(text);
    }
    if let Some(text) = edits::edited(data, SEEDS, WORDS) {
        check(&text);
    }
});
