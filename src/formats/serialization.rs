//! `serde` for the owned data (feature `serde`): a scene can live in a config file.
//!
//! Forms, as JSON shows them:
//!
//! - `Vec3`: `[x, y, z]`; `Spectrum`: `[b0, b1, …]` with exactly `N` bands;
//! - `Material`: `{"ambient": […], "diffuse": […], "specular": […], "shininess": ν,
//!   "model": "phong" | "blinn_phong", "emission": […]}` (`model` optional, Phong by default;
//!   `emission` optional, none by default, and written only where a band is not 0);
//! - `Attenuation`: `{"falloff": "clamped" | "opengl", "constant": c0, "linear": c1,
//!   "quadratic": c2, "range": r}` (`falloff` optional, clamped by default; glTF's `range`
//!   optional, none without it, written only where there is one);
//! - `Light`: `{"point": {"position": […], "intensity": […], "attenuation": {…}, "cone": {…}}}`
//!   (attenuation optional: none) or `{"directional": {"towards_light": […], "intensity": […],
//!   "cone": {…}}}`; `cone` optional (none: not a spot light), written only where there is one;
//!   OpenGL's colours apart ([`Light::with_colors`](crate::Light::with_colors)) as optional
//!   `"specular": […]` (`s_cl`; `intensity` without it, written only where it differs) and
//!   `"ambient": […]` (`a_cl`; 0 without it, written only where a band is not 0), in either
//!   kind;
//! - `Cone`: `{"gl": {"direction": […], "exponent": e, "cutoff": degrees}}` or
//!   `{"smooth": {"direction": […], "inner": radians, "outer": radians}}` (the arguments of
//!   [`Cone::gl`](crate::Cone::gl) and [`Cone::smooth`](crate::Cone::smooth); `direction` is
//!   the stored unit axis, which reads back bit for bit).
//!
//! **Deserialising goes through the validating constructors**, so invalid data is an error,
//! never an invalid value, and **every error says where it stands**:
//!
//! - a value the constructors reject is the constructor's [`Error`](crate::Error) sentence,
//!   naming the field, the band or component and the value; numbers are checked as written,
//!   before they are rounded to `T` ([decision 11](crate#decisions-where-the-lecture-is-silent)),
//!   so `1e300` in an f32 file is "1e300, above the limit", not "∞";
//! - anything else — a number out of the format's range (`1e400`), a string or `null` where a
//!   number belongs, an unknown `model` or `falloff`, an unknown, missing or repeated key — is
//!   the format's own message after the key path in this crate's types, e.g.
//!   `diffuse[1]: invalid value: string "x", expected a number` or
//!   `point.attenuation.falloff: unknown variant `gl`, expected `clamped` or `opengl``.
//!
//! A number may also be written as a string (`"NaN"`, `"inf"`, `"0.5"`): such a value reaches
//! the checks too, and `"NaN"` is then rejected by name like any other invalid value.
//!
//! **Round trips are exact** for every value the constructors accept, f32 and f64: numbers are
//! written in their type (an f32 as the shortest decimal that reads back to it; a `Vec3`'s or
//! `Spectrum`'s NaN or ±∞, which JSON cannot hold as a number, as `"NaN"`, `"inf"`, `"-inf"`
//! in a human-readable format, read back as NaN — any payload — and ±∞), and a
//! directional light's stored unit direction is kept as read
//! ([decision 12](crate#decisions-where-the-lecture-is-silent)). With `serde_json`, enable its
//! `float_roundtrip` feature: its default float parser can be an ulp off (it reads `-1e-50` as
//! `-9.999999999999999e-51`), the correctly rounded one cannot. No allocation: the path of a
//! message is formatted from the stack.
//!
//! ```
//! use phong::{Material, Rgb};
//! let m: Material<f32, 3> = serde_json::from_str(
//!     r#"{"ambient": [0.1, 0.1, 0.1], "diffuse": [0.7, 0.2, 0.2], "specular": [0.5, 0.5, 0.5], "shininess": 40}"#,
//! )?;
//! assert_eq!(m.shininess(), 40.0);
//! let bad = serde_json::from_str::<Material<f32, 3>>(
//!     r#"{"ambient": [0, 0, 0], "diffuse": [0.5, -0.25, 0.5], "specular": [0, 0, 0], "shininess": 1}"#,
//! ).unwrap_err();
//! assert!(bad.to_string().starts_with(
//!     "the material's diffuse coefficient R_d in band 1 is -0.25, but it must not be negative"));
//! let typo = serde_json::from_str::<Material<f32, 3>>(
//!     r#"{"ambient": [0, 0, 0], "diffuse": [0.5, "x", 0.5], "specular": [0, 0, 0], "shininess": 1}"#,
//! ).unwrap_err();
//! assert!(typo.to_string().starts_with(
//!     r#"diffuse[1]: invalid value: string "x", expected a number"#), "{typo}");
//! # Ok::<(), serde_json::Error>(())
//! ```

use crate::model::error::narrow;
use crate::{
    Attenuation, Cone, ConeShape, Error, Falloff, Field, Light, Material, Real, Source, Spectrum,
    Specular, Vec3,
};
use core::cell::Cell;
use core::fmt;
use core::marker::PhantomData;
use serde::de::{
    self, DeserializeSeed, Deserializer, EnumAccess, MapAccess, SeqAccess, VariantAccess, Visitor,
};
use serde::ser::{SerializeSeq, Serializer};
use serde::{Deserialize, Serialize};

// ---------------------------------------------------------------------------------------
// Writing.
// ---------------------------------------------------------------------------------------

/// One number of `T`, written as a float of `T` (f32 as f32: its shortest decimal); in a
/// human-readable format a NaN or ±∞ (which a `Vec3` or `Spectrum` may hold) as the string
/// `"NaN"`, `"inf"` or `"-inf"`, which reads back (JSON has no such numbers: `serde_json`
/// would write `null`, which does not).
#[derive(Clone, Copy)]
struct Num<T>(T);

impl<T: Real> Serialize for Num<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let x = self.0.to_f64();
        if !x.is_finite() && s.is_human_readable() {
            return s.serialize_str(match x {
                f64::INFINITY => "inf",
                f64::NEG_INFINITY => "-inf",
                _ => "NaN",
            });
        }
        #[expect(
            clippy::cast_possible_truncation,
            reason = "exact: the value is an f32"
        )]
        if T::MANTISSA_DIGITS <= 24 {
            s.serialize_f32(self.0.to_f64() as f32)
        } else {
            s.serialize_f64(self.0.to_f64())
        }
    }
}

/// A list of numbers of `T`.
struct List<'v, T>(&'v [T]);

impl<T: Real> Serialize for List<'_, T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for &v in self.0 {
            seq.serialize_element(&Num(v))?;
        }
        seq.end()
    }
}

impl<T: Real> Serialize for Vec3<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        List(&[self.x, self.y, self.z]).serialize(s)
    }
}

impl<T: Real, const N: usize> Serialize for Spectrum<T, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        List(&self.0).serialize(s)
    }
}

/// A material as a file holds it.
#[derive(Serialize)]
#[serde(bound = "")]
struct RawMaterial<T: Real, const N: usize> {
    ambient: Spectrum<T, N>,
    diffuse: Spectrum<T, N>,
    specular: Spectrum<T, N>,
    shininess: Num<T>,
    model: Specular,
    #[serde(skip_serializing_if = "Option::is_none")]
    emission: Option<Spectrum<T, N>>,
}

/// The keys of a material, in [`RawMaterial`]'s order.
const MATERIAL: &[&str] = &[
    "ambient",
    "diffuse",
    "specular",
    "shininess",
    "model",
    "emission",
];

impl<T: Real, const N: usize> Serialize for Material<T, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        RawMaterial {
            ambient: self.ambient(),
            diffuse: self.diffuse(),
            specular: self.specular(),
            shininess: Num(self.shininess()),
            model: self.specular_model(),
            emission: Some(self.emission()).filter(|e| !e.is_zero()),
        }
        .serialize(s)
    }
}

#[derive(Serialize)]
#[serde(bound = "")]
struct RawAttenuation<T: Real> {
    falloff: Falloff,
    constant: Num<T>,
    linear: Num<T>,
    quadratic: Num<T>,
    #[serde(skip_serializing_if = "Option::is_none")]
    range: Option<Num<T>>,
}

/// The keys of an attenuation, in [`RawAttenuation`]'s order.
const ATTENUATION: &[&str] = &["falloff", "constant", "linear", "quadratic", "range"];

impl<T: Real> Serialize for Attenuation<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        RawAttenuation {
            falloff: self.falloff(),
            constant: Num(self.constant()),
            linear: Num(self.linear()),
            quadratic: Num(self.quadratic()),
            range: self.range().map(Num),
        }
        .serialize(s)
    }
}

/// A light as a file holds it.
#[derive(Serialize)]
#[serde(rename_all = "snake_case", bound = "")]
enum RawLight<T: Real, const N: usize> {
    Point {
        position: Vec3<T>,
        intensity: Spectrum<T, N>,
        attenuation: Attenuation<T>,
        #[serde(skip_serializing_if = "Option::is_none")]
        cone: Option<Cone<T>>,
        #[serde(skip_serializing_if = "Option::is_none")]
        specular: Option<Spectrum<T, N>>,
        #[serde(skip_serializing_if = "Option::is_none")]
        ambient: Option<Spectrum<T, N>>,
    },
    Directional {
        towards_light: Vec3<T>,
        intensity: Spectrum<T, N>,
        #[serde(skip_serializing_if = "Option::is_none")]
        cone: Option<Cone<T>>,
        #[serde(skip_serializing_if = "Option::is_none")]
        specular: Option<Spectrum<T, N>>,
        #[serde(skip_serializing_if = "Option::is_none")]
        ambient: Option<Spectrum<T, N>>,
    },
}

/// The kinds of light and their keys, in [`RawLight`]'s order.
const LIGHT: &[&str] = &["point", "directional"];
const POINT: &[&str] = &[
    "position",
    "intensity",
    "attenuation",
    "cone",
    "specular",
    "ambient",
];
const DIRECTIONAL: &[&str] = &["towards_light", "intensity", "cone", "specular", "ambient"];

impl<T: Real, const N: usize> Serialize for Light<T, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let (intensity, cone) = (self.intensity(), self.cone().copied());
        let specular = Some(self.specular_intensity()).filter(|&s| s != intensity);
        let ambient = Some(self.ambient_intensity()).filter(|a| !a.is_zero());
        match *self.source() {
            Source::Point {
                position,
                attenuation,
            } => RawLight::Point {
                position,
                intensity,
                attenuation,
                cone,
                specular,
                ambient,
            },
            Source::Directional { towards_light } => RawLight::Directional {
                towards_light,
                intensity,
                cone,
                specular,
                ambient,
            },
        }
        .serialize(s)
    }
}

/// A cone as a file holds it: its constructor's arguments.
#[derive(Serialize)]
#[serde(rename_all = "snake_case", bound = "")]
enum RawCone<T: Real> {
    Gl {
        direction: Vec3<T>,
        exponent: Num<T>,
        cutoff: Num<T>,
    },
    Smooth {
        direction: Vec3<T>,
        inner: Num<T>,
        outer: Num<T>,
    },
}

/// The kinds of cone and their keys, in [`RawCone`]'s order.
const CONE: &[&str] = &["gl", "smooth"];
const GL_CONE: &[&str] = &["direction", "exponent", "cutoff"];
const SMOOTH_CONE: &[&str] = &["direction", "inner", "outer"];

impl<T: Real> Serialize for Cone<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let direction = self.axis();
        match *self.shape() {
            ConeShape::Gl {
                exponent, cutoff, ..
            } => RawCone::Gl {
                direction,
                exponent: Num(exponent),
                cutoff: Num(cutoff),
            },
            ConeShape::Smooth { inner, outer, .. } => RawCone::Smooth {
                direction,
                inner: Num(inner),
                outer: Num(outer),
            },
        }
        .serialize(s)
    }
}

// ---------------------------------------------------------------------------------------
// Reading: every value is read through a seed that knows its key path, so that an error
// names where it stands.
// ---------------------------------------------------------------------------------------

/// One step of a path: into a struct's key or a list's index.
#[derive(Clone, Copy)]
enum Step {
    Key(&'static str),
    Index(usize),
}

/// Where a value stands, as this crate's keys spell it (`point.attenuation.constant`,
/// `diffuse[1]`): the steps from the root (which has none), as a chain on the stack.
#[derive(Clone, Copy)]
struct At<'p> {
    /// The parent and the step from it; `None` at the root.
    up: Option<(&'p At<'p>, Step)>,
    /// Set once the error on its way out has said where it stands (or is a constructor's
    /// sentence, which names its field), so that the levels above pass it on as it is.
    named: &'p Cell<bool>,
}

impl<'p> At<'p> {
    const fn root(named: &'p Cell<bool>) -> Self {
        Self { up: None, named }
    }

    const fn step(&'p self, step: Step) -> Self {
        Self {
            up: Some((self, step)),
            named: self.named,
        }
    }

    const fn key(&'p self, key: &'static str) -> Self {
        self.step(Step::Key(key))
    }

    const fn index(&'p self, index: usize) -> Self {
        self.step(Step::Index(index))
    }

    /// `e` with this path in front, unless it already says where it stands.
    fn name<E: de::Error>(&self, e: E) -> E {
        if self.named.replace(true) || self.up.is_none() {
            e
        } else {
            E::custom(format_args!("{self}: {e}"))
        }
    }

    /// A constructor's sentence (it names its field and value itself).
    fn sentence<E: de::Error>(&self, e: impl fmt::Display) -> E {
        self.named.set(true);
        E::custom(e)
    }
}

impl fmt::Display for At<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Some((parent, step)) = self.up else {
            return Ok(());
        };
        write!(f, "{parent}")?;
        match step {
            // A key after another step takes a dot; the first does not.
            Step::Key(key) if parent.up.is_some() => write!(f, ".{key}"),
            Step::Key(key) => f.write_str(key),
            Step::Index(i) => write!(f, "[{i}]"),
        }
    }
}

/// One number: any number of the format, or a string that parses as one (`"NaN"`, `"inf"`),
/// checked as written for `field` ([`narrow`]) when there is one.
struct NumAt<'p, T> {
    at: At<'p>,
    field: Option<(Field, Option<usize>)>,
    scalar: PhantomData<T>,
}

impl<'p, T> NumAt<'p, T> {
    const fn new(at: At<'p>, field: Option<(Field, Option<usize>)>) -> Self {
        Self {
            at,
            field,
            scalar: PhantomData,
        }
    }
}

/// The visitor of a number as `f64`.
struct F64;

impl Visitor<'_> for F64 {
    type Value = f64;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a number")
    }
    fn visit_f64<E: de::Error>(self, x: f64) -> Result<f64, E> {
        Ok(x)
    }
    #[expect(
        clippy::cast_precision_loss,
        reason = "as a config file's integer means it"
    )]
    fn visit_i64<E: de::Error>(self, x: i64) -> Result<f64, E> {
        Ok(x as f64)
    }
    #[expect(
        clippy::cast_precision_loss,
        reason = "as a config file's integer means it"
    )]
    fn visit_u64<E: de::Error>(self, x: u64) -> Result<f64, E> {
        Ok(x as f64)
    }
    fn visit_str<E: de::Error>(self, s: &str) -> Result<f64, E> {
        s.trim()
            .parse::<f64>()
            .map_err(|_| E::invalid_value(de::Unexpected::Str(s), &self))
    }
}

impl<'de, T: Real> DeserializeSeed<'de> for NumAt<'_, T> {
    type Value = T;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<T, D::Error> {
        let x = d.deserialize_any(F64).map_err(|e| self.at.name(e))?;
        match self.field {
            Some((field, index)) => narrow(field, index, x).map_err(|e: Error| self.at.sentence(e)),
            None => Ok(T::from_f64(x)),
        }
    }
}

/// What a list of numbers is, for the count's error: a field of this crate's types (which
/// also checks each value), or a type read on its own (`"a vector"`, `"a spectrum"`).
#[derive(Clone, Copy)]
enum Label {
    Field(Field),
    Type(&'static str),
}

/// Exactly `N` numbers, named by `label`.
struct BandsAt<'p, T, const N: usize> {
    at: At<'p>,
    label: Label,
    scalar: PhantomData<T>,
}

impl<'p, T, const N: usize> BandsAt<'p, T, N> {
    /// The numbers of `field`, each checked for it.
    const fn new(at: At<'p>, field: Field) -> Self {
        Self::labelled(at, Label::Field(field))
    }

    const fn labelled(at: At<'p>, label: Label) -> Self {
        Self {
            at,
            label,
            scalar: PhantomData,
        }
    }
}

impl<'de, T: Real, const N: usize> Visitor<'de> for BandsAt<'_, T, N> {
    type Value = [T; N];
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a list of {N} numbers")
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[T; N], A::Error> {
        let mut values = [T::ZERO; N];
        let mut count = 0;
        loop {
            let at = self.at.index(count);
            let field = match self.label {
                Label::Field(f) if count < N => Some((f, Some(count))),
                _ => None,
            };
            let Some(x) = seq.next_element_seed(NumAt::<T>::new(at, field))? else {
                break;
            };
            if let Some(slot) = values.get_mut(count) {
                *slot = x;
            }
            count += 1;
        }
        if count == N {
            return Ok(values);
        }
        let what: &dyn fmt::Display = match &self.label {
            Label::Field(field) => field,
            Label::Type(name) => name,
        };
        Err(self
            .at
            .sentence(format_args!("{what} has {count} values, but it needs {N}")))
    }
}

impl<'de, T: Real, const N: usize> DeserializeSeed<'de> for BandsAt<'_, T, N> {
    type Value = [T; N];
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<[T; N], D::Error> {
        let at = self.at;
        d.deserialize_seq(self).map_err(|e| at.name(e))
    }
}

/// A value of a type with its own `Deserialize` (the `model` and `falloff` names).
struct PlainAt<'p, V>(At<'p>, PhantomData<V>);

impl<'de, V: Deserialize<'de>> DeserializeSeed<'de> for PlainAt<'_, V> {
    type Value = V;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<V, D::Error> {
        V::deserialize(d).map_err(|e| self.0.name(e))
    }
}

/// A key of `self.0`, as its index; any other key is the format's "unknown field" error.
struct Key(&'static [&'static str]);

impl<'de> DeserializeSeed<'de> for Key {
    type Value = usize;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<usize, D::Error> {
        d.deserialize_identifier(self)
    }
}

impl Visitor<'_> for Key {
    type Value = usize;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a key")
    }
    fn visit_str<E: de::Error>(self, key: &str) -> Result<usize, E> {
        self.0
            .iter()
            .position(|&k| k == key)
            .ok_or_else(|| E::unknown_field(key, self.0))
    }
    fn visit_bytes<E: de::Error>(self, key: &[u8]) -> Result<usize, E> {
        match core::str::from_utf8(key) {
            Ok(key) => self.visit_str(key),
            Err(_) => Err(E::invalid_value(de::Unexpected::Bytes(key), &self)),
        }
    }
}

/// Reads a map's entries: `value(index of the key, map)` for each, a repeated key refused.
fn entries<'de, A: MapAccess<'de>>(
    map: &mut A,
    keys: &'static [&'static str],
    mut value: impl FnMut(usize, &mut A) -> Result<(), A::Error>,
) -> Result<(), A::Error> {
    let mut seen = 0_u32;
    while let Some(k) = map.next_key_seed(Key(keys))? {
        if seen & (1 << k) != 0 {
            return Err(de::Error::duplicate_field(keys[k]));
        }
        seen |= 1 << k;
        value(k, map)?;
    }
    Ok(())
}

/// A required entry.
fn required<V, E: de::Error>(v: Option<V>, key: &'static str) -> Result<V, E> {
    v.ok_or_else(|| E::missing_field(key))
}

/// A struct of this crate, read at `at` by the visitor `visit`.
fn read_struct<'de, D: Deserializer<'de>, V: Visitor<'de>>(
    d: D,
    at: At<'_>,
    name: &'static str,
    keys: &'static [&'static str],
    visit: V,
) -> Result<V::Value, D::Error> {
    d.deserialize_struct(name, keys, visit)
        .map_err(|e| at.name(e))
}

/// ```
/// let v: phong::Vec3<f64> = serde_json::from_str("[1, 2.5, -3]").unwrap();
/// assert_eq!(v, phong::Vec3::new(1.0, 2.5, -3.0));
/// assert!(serde_json::from_str::<phong::Vec3<f64>>("[1, 2]").is_err());
/// let eye = phong::Vec3::new(f32::INFINITY, 0.0, f32::NAN); // a valid, degenerate eye
/// assert_eq!(serde_json::to_string(&eye).unwrap(), r#"["inf",0.0,"NaN"]"#);
/// let back: phong::Vec3<f32> = serde_json::from_str(r#"["inf",0.0,"NaN"]"#).unwrap();
/// assert!(back.x == f32::INFINITY && back.z.is_nan());
/// ```
impl<'de, T: Real> Deserialize<'de> for Vec3<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let named = Cell::new(false);
        let [x, y, z] =
            BandsAt::<T, 3>::labelled(At::root(&named), Label::Type("a vector")).deserialize(d)?;
        Ok(Self::new(x, y, z))
    }
}

impl<'de, T: Real, const N: usize> Deserialize<'de> for Spectrum<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let named = Cell::new(false);
        BandsAt::<T, N>::labelled(At::root(&named), Label::Type("a spectrum"))
            .deserialize(d)
            .map(Self)
    }
}

/// Declares a seed type `$seed` reading `$value` at a path, through the visitor body given.
macro_rules! seed {
    ($seed:ident[T $(, $n:ident)?] => $value:ty, $name:literal, $keys:expr,
     |$at:ident, $map:ident| $body:block) => {
        struct $seed<'p, T $(, const $n: usize)?>(At<'p>, PhantomData<T>);

        impl<'de, T: Real $(, const $n: usize)?> Visitor<'de> for $seed<'_, T $(, $n)?> {
            type Value = $value;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(concat!("a map of ", $name))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut $map: A) -> Result<$value, A::Error> {
                let $at = &self.0;
                $body
            }
        }

        impl<'de, T: Real $(, const $n: usize)?> DeserializeSeed<'de> for $seed<'_, T $(, $n)?> {
            type Value = $value;
            fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<$value, D::Error> {
                let at = self.0;
                read_struct(d, at, $name, $keys, self)
            }
        }
    };
}

seed!(MaterialAt[T, N] => Material<T, N>, "Material", MATERIAL, |at, map| {
    let (mut bands, mut shininess, mut model) = ([None; 4], None, None);
    let fields = [
        Field::MaterialAmbient,
        Field::MaterialDiffuse,
        Field::MaterialSpecular,
        Field::MaterialEmission,
    ];
    entries(&mut map, MATERIAL, |k, map| {
        let here = at.key(MATERIAL[k]);
        match k {
            3 => {
                let field = Some((Field::MaterialShininess, None));
                shininess = Some(map.next_value_seed(NumAt::<T>::new(here, field))?);
            }
            4 => model = Some(map.next_value_seed(PlainAt(here, PhantomData))?),
            _ => {
                // ambient, diffuse, specular, emission
                let b = if k == 5 { 3 } else { k };
                bands[b] = Some(map.next_value_seed(BandsAt::<T, N>::new(here, fields[b]))?);
            }
        }
        Ok(())
    })?;
    let [a, d, s] = [0, 1, 2].map(|k| required(bands[k], MATERIAL[k]));
    Material::new(Spectrum(a?), Spectrum(d?), Spectrum(s?), required(shininess, "shininess")?)
        .map(|m| m.with_specular_model(model.unwrap_or_default()))
        .and_then(|m| m.with_emission(Spectrum(bands[3].unwrap_or([T::ZERO; N]))))
        .map_err(|e| at.sentence(e))
});

seed!(AttenuationAt[T] => Attenuation<T>, "Attenuation", ATTENUATION, |at, map| {
    let (mut falloff, mut c) = (None, [None; 4]);
    let fields = [
        Field::AttenuationConstant,
        Field::AttenuationLinear,
        Field::AttenuationQuadratic,
        Field::AttenuationRange,
    ];
    entries(&mut map, ATTENUATION, |k, map| {
        let here = at.key(ATTENUATION[k]);
        if k == 0 {
            falloff = Some(map.next_value_seed(PlainAt(here, PhantomData))?);
        } else {
            let seed = NumAt::<T>::new(here, Some((fields[k - 1], None)));
            c[k - 1] = Some(map.next_value_seed(seed)?);
        }
        Ok(())
    })?;
    let [c0, c1, c2] = [1, 2, 3].map(|k| required(c[k - 1], ATTENUATION[k]));
    let (c0, c1, c2) = (c0?, c1?, c2?);
    match falloff.unwrap_or(Falloff::Clamped) {
        Falloff::Clamped => Attenuation::clamped(c0, c1, c2),
        Falloff::OpenGl => Attenuation::opengl(c0, c1, c2),
    }
    .and_then(|a| match c[3] {
        Some(r) => a.with_range(r),
        None => Ok(a),
    })
    .map_err(|e| at.sentence(e))
});

seed!(PointAt[T, N] => Light<T, N>, "point", POINT, |at, map| {
    let (mut position, mut intensity, mut attenuation) = (None, None, None);
    let mut extra = Extra::default();
    entries(&mut map, POINT, |k, map| {
        let here = at.key(POINT[k]);
        match k {
            0 => position = Some(map.next_value_seed(BandsAt::<T, 3>::new(here, Field::LightPosition))?),
            1 => intensity = Some(map.next_value_seed(BandsAt::<T, N>::new(here, Field::LightIntensity))?),
            2 => attenuation = Some(map.next_value_seed(AttenuationAt::<T>(here, PhantomData))?),
            _ => extra.read(k - 3, here, map)?,
        }
        Ok(())
    })?;
    let [x, y, z] = required(position, "position")?;
    let intensity = Spectrum(required(intensity, "intensity")?);
    Light::point(Vec3::new(x, y, z), intensity, attenuation.unwrap_or(Attenuation::NONE))
        .and_then(|l| extra.apply(l))
        .map_err(|e| at.sentence(e))
});

seed!(DirectionalAt[T, N] => Light<T, N>, "directional", DIRECTIONAL, |at, map| {
    let (mut towards, mut intensity) = (None, None);
    let mut extra = Extra::default();
    entries(&mut map, DIRECTIONAL, |k, map| {
        let here = at.key(DIRECTIONAL[k]);
        match k {
            0 => towards = Some(map.next_value_seed(BandsAt::<T, 3>::new(here, Field::LightDirection))?),
            1 => intensity = Some(map.next_value_seed(BandsAt::<T, N>::new(here, Field::LightIntensity))?),
            _ => extra.read(k - 2, here, map)?,
        }
        Ok(())
    })?;
    let [x, y, z] = required(towards, "towards_light")?;
    let intensity = Spectrum(required(intensity, "intensity")?);
    Light::directional_stored(Vec3::new(x, y, z), intensity)
        .and_then(|l| extra.apply(l))
        .map_err(|e| at.sentence(e))
});

/// A light's optional keys after its kind's own, in both kinds' order: `cone`, `specular`,
/// `ambient`.
struct Extra<T, const N: usize> {
    cone: Option<Cone<T>>,
    specular: Option<[T; N]>,
    ambient: Option<[T; N]>,
}

impl<T, const N: usize> Default for Extra<T, N> {
    fn default() -> Self {
        Self {
            cone: None,
            specular: None,
            ambient: None,
        }
    }
}

impl<T: Real, const N: usize> Extra<T, N> {
    /// Reads the value of the `k`-th optional key.
    fn read<'de, A: MapAccess<'de>>(
        &mut self,
        k: usize,
        here: At<'_>,
        map: &mut A,
    ) -> Result<(), A::Error> {
        match k {
            0 => self.cone = Some(map.next_value_seed(ConeAt::<T>(here, PhantomData))?),
            1 => {
                let seed = BandsAt::<T, N>::new(here, Field::LightSpecular);
                self.specular = Some(map.next_value_seed(seed)?);
            }
            _ => {
                let seed = BandsAt::<T, N>::new(here, Field::LightAmbient);
                self.ambient = Some(map.next_value_seed(seed)?);
            }
        }
        Ok(())
    }

    /// `light` with the cone and the colours the file gave (decision 20: a missing
    /// `specular` is the intensity, a missing `ambient` 0), checked by
    /// [`Light::with_colors`].
    fn apply(self, light: Light<T, N>) -> Result<Light<T, N>, Error> {
        let light = match (self.specular, self.ambient) {
            (None, None) => light,
            (s, a) => light.with_colors(
                a.map_or(Spectrum::ZERO, Spectrum),
                light.intensity(),
                s.map_or(light.intensity(), Spectrum),
            )?,
        };
        Ok(match self.cone {
            Some(cone) => light.with_cone(cone),
            None => light,
        })
    }
}

/// A cone's constructor: [`Cone::gl`] or [`Cone::smooth`].
type MakeCone<T> = fn(Vec3<T>, T, T) -> Result<Cone<T>, Error>;

/// The three entries of a cone's kind `keys` — its direction and two numbers — then the
/// constructor: `check` on the numbers as written (f64, so that a value is judged before it
/// is rounded to `T`, decision 11, with the constructor's own sentence), then `build`.
fn read_cone<'de, T: Real, A: MapAccess<'de>>(
    at: &At<'_>,
    map: &mut A,
    keys: &'static [&'static str],
    check: MakeCone<f64>,
    build: MakeCone<T>,
) -> Result<Cone<T>, A::Error> {
    let (mut direction, mut x) = (None, [None; 2]);
    entries(map, keys, |k, map| {
        let here = at.key(keys[k]);
        if k == 0 {
            direction =
                Some(map.next_value_seed(BandsAt::<T, 3>::new(here, Field::SpotDirection))?);
        } else {
            x[k - 1] = Some(map.next_value_seed(NumAt::<f64>::new(here, None))?);
        }
        Ok(())
    })?;
    let [dx, dy, dz] = required(direction, keys[0])?;
    let (a, b) = (required(x[0], keys[1])?, required(x[1], keys[2])?);
    let direction = Vec3::new(dx, dy, dz);
    check(Vec3::new(dx.to_f64(), dy.to_f64(), dz.to_f64()), a, b)
        .and_then(|_| build(direction, T::from_f64(a), T::from_f64(b)))
        .map_err(|e| at.sentence(e))
}

seed!(GlConeAt[T] => Cone<T>, "gl", GL_CONE, |at, map| {
    read_cone(at, &mut map, GL_CONE, Cone::gl, Cone::gl)
});

seed!(SmoothConeAt[T] => Cone<T>, "smooth", SMOOTH_CONE, |at, map| {
    read_cone(at, &mut map, SMOOTH_CONE, Cone::smooth, Cone::smooth)
});

impl<'de, T: Real, const N: usize> Deserialize<'de> for Material<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let named = Cell::new(false);
        MaterialAt::<T, N>(At::root(&named), PhantomData).deserialize(d)
    }
}

impl<'de, T: Real> Deserialize<'de> for Attenuation<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let named = Cell::new(false);
        AttenuationAt::<T>(At::root(&named), PhantomData).deserialize(d)
    }
}

/// A light: `{"point": {…}}` or `{"directional": {…}}`.
struct LightAt<'p, T, const N: usize>(At<'p>, PhantomData<T>);

impl<'de, T: Real, const N: usize> Visitor<'de> for LightAt<'_, T, N> {
    type Value = Light<T, N>;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a light: {\"point\": {…}} or {\"directional\": {…}}")
    }
    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<Light<T, N>, A::Error> {
        let at = &self.0;
        let (kind, variant) = data.variant_seed(Key(LIGHT))?;
        let here = at.key(LIGHT[kind]);
        let read = if kind == 0 {
            variant.struct_variant(POINT, PointAt::<T, N>(here, PhantomData))
        } else {
            variant.struct_variant(DIRECTIONAL, DirectionalAt::<T, N>(here, PhantomData))
        };
        read.map_err(|e| here.name(e))
    }
}

impl<'de, T: Real, const N: usize> DeserializeSeed<'de> for LightAt<'_, T, N> {
    type Value = Light<T, N>;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Light<T, N>, D::Error> {
        let at = self.0;
        d.deserialize_enum("Light", LIGHT, self)
            .map_err(|e| at.name(e))
    }
}

impl<'de, T: Real, const N: usize> Deserialize<'de> for Light<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let named = Cell::new(false);
        LightAt::<T, N>(At::root(&named), PhantomData).deserialize(d)
    }
}

/// A cone: `{"gl": {…}}` or `{"smooth": {…}}`.
struct ConeAt<'p, T>(At<'p>, PhantomData<T>);

impl<'de, T: Real> Visitor<'de> for ConeAt<'_, T> {
    type Value = Cone<T>;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a cone: {\"gl\": {…}} or {\"smooth\": {…}}")
    }
    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<Cone<T>, A::Error> {
        let at = &self.0;
        let (kind, variant) = data.variant_seed(Key(CONE))?;
        let here = at.key(CONE[kind]);
        let read = if kind == 0 {
            variant.struct_variant(GL_CONE, GlConeAt::<T>(here, PhantomData))
        } else {
            variant.struct_variant(SMOOTH_CONE, SmoothConeAt::<T>(here, PhantomData))
        };
        read.map_err(|e| here.name(e))
    }
}

impl<'de, T: Real> DeserializeSeed<'de> for ConeAt<'_, T> {
    type Value = Cone<T>;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Cone<T>, D::Error> {
        let at = self.0;
        d.deserialize_enum("Cone", CONE, self)
            .map_err(|e| at.name(e))
    }
}

impl<'de, T: Real> Deserialize<'de> for Cone<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let named = Cell::new(false);
        ConeAt::<T>(At::root(&named), PhantomData).deserialize(d)
    }
}
