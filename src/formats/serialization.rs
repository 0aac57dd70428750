//! `serde` for the owned data (feature `serde`): a scene can live in a config file.
//!
//! Forms, as JSON shows them:
//!
//! - `Vec3`: `[x, y, z]`; `Spectrum`: `[b0, b1, …]` with exactly `N` bands;
//! - `Material`: `{"ambient": […], "diffuse": […], "specular": […], "shininess": ν,
//!   "model": "phong" | "blinn_phong"}` (`model` optional, Phong by default);
//! - `Attenuation`: `{"falloff": "clamped" | "opengl", "constant": c0, "linear": c1,
//!   "quadratic": c2}` (`falloff` optional, clamped by default);
//! - `Light`: `{"point": {"position": […], "intensity": […], "attenuation": {…}}}` (attenuation
//!   optional: none) or `{"directional": {"towards_light": […], "intensity": […]}}`.
//!
//! **Deserialising goes through the validating constructors**, so invalid data is an error,
//! never an invalid value: the message is the constructor's [`Error`](crate::Error) sentence,
//! naming the field, the band and the value. A number may also be written as a string
//! (`"NaN"`, `"inf"`, `"0.5"`): such a value reaches the constructor too, and `"NaN"` is then
//! rejected by name like any other invalid value.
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
//! # Ok::<(), serde_json::Error>(())
//! ```

use crate::{Attenuation, Falloff, Light, Material, Real, Source, Spectrum, Specular, Vec3};
use core::fmt;
use core::marker::PhantomData;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::ser::{SerializeSeq, Serializer};
use serde::{Deserialize, Serialize};

/// One number of `T`: written as a float (f32 as f32), read from any JSON number or a string
/// that parses as one (`"NaN"`, `"inf"`).
#[derive(Clone, Copy)]
struct Num<T>(T);

impl<T: Real> Serialize for Num<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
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

impl<'de, T: Real> Deserialize<'de> for Num<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T>(PhantomData<T>);
        impl<T: Real> Visitor<'_> for V<T> {
            type Value = Num<T>;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number")
            }
            fn visit_f64<E: de::Error>(self, x: f64) -> Result<Num<T>, E> {
                Ok(Num(T::from_f64(x)))
            }
            #[expect(
                clippy::cast_precision_loss,
                reason = "as a config file's integer means it"
            )]
            fn visit_i64<E: de::Error>(self, x: i64) -> Result<Num<T>, E> {
                Ok(Num(T::from_f64(x as f64)))
            }
            #[expect(
                clippy::cast_precision_loss,
                reason = "as a config file's integer means it"
            )]
            fn visit_u64<E: de::Error>(self, x: u64) -> Result<Num<T>, E> {
                Ok(Num(T::from_f64(x as f64)))
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<Num<T>, E> {
                s.trim()
                    .parse::<f64>()
                    .map(|x| Num(T::from_f64(x)))
                    .map_err(|_| E::invalid_value(de::Unexpected::Str(s), &self))
            }
        }
        d.deserialize_any(V(PhantomData))
    }
}

/// A sequence of numbers read leniently: the first `N` kept, all counted, so that the owner
/// can say which field has the wrong count.
struct Bands<T, const N: usize> {
    values: [T; N],
    count: usize,
}

impl<T: Real, const N: usize> Bands<T, N> {
    /// The `N` values, or an error naming `what`.
    fn exactly<E: de::Error>(self, what: impl fmt::Display) -> Result<[T; N], E> {
        if self.count == N {
            Ok(self.values)
        } else {
            Err(E::custom(format_args!(
                "{what} has {} values, but it needs {N}",
                self.count
            )))
        }
    }
}

/// All `N` values (what the owned types write).
impl<T, const N: usize> From<[T; N]> for Bands<T, N> {
    fn from(values: [T; N]) -> Self {
        Self { values, count: N }
    }
}

impl<T: Real, const N: usize> Serialize for Bands<T, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serialize_all(s, self.values.get(..self.count).unwrap_or(&self.values))
    }
}

impl<'de, T: Real, const N: usize> Deserialize<'de> for Bands<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T, const N: usize>(PhantomData<T>);
        impl<'de, T: Real, const N: usize> Visitor<'de> for V<T, N> {
            type Value = Bands<T, N>;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "a list of {N} numbers")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Bands<T, N>, A::Error> {
                let mut out = Bands {
                    values: [T::ZERO; N],
                    count: 0,
                };
                while let Some(Num(x)) = seq.next_element::<Num<T>>()? {
                    if let Some(slot) = out.values.get_mut(out.count) {
                        *slot = x;
                    }
                    out.count += 1;
                }
                Ok(out)
            }
        }
        d.deserialize_seq(V::<T, N>(PhantomData))
    }
}

fn serialize_all<S: Serializer, T: Real>(s: S, values: &[T]) -> Result<S::Ok, S::Error> {
    let mut seq = s.serialize_seq(Some(values.len()))?;
    for &v in values {
        seq.serialize_element(&Num(v))?;
    }
    seq.end()
}

impl<T: Real> Serialize for Vec3<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serialize_all(s, &[self.x, self.y, self.z])
    }
}

/// ```
/// let v: phong::Vec3<f64> = serde_json::from_str("[1, 2.5, -3]").unwrap();
/// assert_eq!(v, phong::Vec3::new(1.0, 2.5, -3.0));
/// assert!(serde_json::from_str::<phong::Vec3<f64>>("[1, 2]").is_err());
/// ```
impl<'de, T: Real> Deserialize<'de> for Vec3<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let [x, y, z] = Bands::<T, 3>::deserialize(d)?.exactly("a vector")?;
        Ok(Self::new(x, y, z))
    }
}

impl<T: Real, const N: usize> Serialize for Spectrum<T, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serialize_all(s, &self.0)
    }
}

impl<'de, T: Real, const N: usize> Deserialize<'de> for Spectrum<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(Self(Bands::deserialize(d)?.exactly("a spectrum")?))
    }
}

/// A material as a file holds it (read leniently, so that the owner names a wrong count).
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields, bound = "")]
struct RawMaterial<T: Real, const N: usize> {
    ambient: Bands<T, N>,
    diffuse: Bands<T, N>,
    specular: Bands<T, N>,
    shininess: Num<T>,
    #[serde(default)]
    model: Specular,
}

impl<T: Real, const N: usize> Serialize for Material<T, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        RawMaterial {
            ambient: self.ambient().0.into(),
            diffuse: self.diffuse().0.into(),
            specular: self.specular().0.into(),
            shininess: Num(self.shininess()),
            model: self.specular_model(),
        }
        .serialize(s)
    }
}

impl<'de, T: Real, const N: usize> Deserialize<'de> for Material<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use crate::Field;
        let raw = RawMaterial::<T, N>::deserialize(d)?;
        let ambient = raw.ambient.exactly(Field::MaterialAmbient)?;
        let diffuse = raw.diffuse.exactly(Field::MaterialDiffuse)?;
        let specular = raw.specular.exactly(Field::MaterialSpecular)?;
        let model = raw.model;
        Material::new(
            Spectrum(ambient),
            Spectrum(diffuse),
            Spectrum(specular),
            raw.shininess.0,
        )
        .map(|m| m.with_specular_model(model))
        .map_err(de::Error::custom)
    }
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields, bound = "")]
struct RawAttenuation<T: Real> {
    #[serde(default = "clamped")]
    falloff: Falloff,
    constant: Num<T>,
    linear: Num<T>,
    quadratic: Num<T>,
}

impl<T: Real> Serialize for Attenuation<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        RawAttenuation {
            falloff: self.falloff(),
            constant: Num(self.constant()),
            linear: Num(self.linear()),
            quadratic: Num(self.quadratic()),
        }
        .serialize(s)
    }
}

impl<'de, T: Real> Deserialize<'de> for Attenuation<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let raw = RawAttenuation::<T>::deserialize(d)?;
        let (c0, c1, c2) = (raw.constant.0, raw.linear.0, raw.quadratic.0);
        match raw.falloff {
            Falloff::Clamped => Attenuation::clamped(c0, c1, c2),
            Falloff::OpenGl => Attenuation::opengl(c0, c1, c2),
        }
        .map_err(de::Error::custom)
    }
}

/// A light as a file holds it.
#[derive(Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields, bound = "")]
enum RawLight<T: Real, const N: usize> {
    Point {
        position: Bands<T, 3>,
        intensity: Bands<T, N>,
        #[serde(default = "no_attenuation")]
        attenuation: Attenuation<T>,
    },
    Directional {
        towards_light: Bands<T, 3>,
        intensity: Bands<T, N>,
    },
}

const fn clamped() -> Falloff {
    Falloff::Clamped
}

fn no_attenuation<T: Real>() -> Attenuation<T> {
    Attenuation::NONE
}

impl<T: Real, const N: usize> Serialize for Light<T, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let intensity = self.intensity().0.into();
        match *self.source() {
            Source::Point {
                position,
                attenuation,
            } => RawLight::Point {
                position: <[T; 3]>::from(position).into(),
                intensity,
                attenuation,
            },
            Source::Directional { towards_light } => RawLight::Directional {
                towards_light: <[T; 3]>::from(towards_light).into(),
                intensity,
            },
        }
        .serialize(s)
    }
}

impl<'de, T: Real, const N: usize> Deserialize<'de> for Light<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use crate::Field;
        let v = |b: Bands<T, 3>, f: Field| b.exactly(f).map(|[x, y, z]| Vec3::new(x, y, z));
        match RawLight::<T, N>::deserialize(d)? {
            RawLight::Point {
                position,
                intensity,
                attenuation,
            } => Light::point(
                v(position, Field::LightPosition)?,
                Spectrum(intensity.exactly(Field::LightIntensity)?),
                attenuation,
            ),
            RawLight::Directional {
                towards_light,
                intensity,
            } => Light::directional(
                v(towards_light, Field::LightDirection)?,
                Spectrum(intensity.exactly(Field::LightIntensity)?),
            ),
        }
        .map_err(de::Error::custom)
    }
}
