//! The construction error ([decision 7](crate#decisions-where-the-lecture-is-silent)) and the checks behind it.

use crate::{Real, Spectrum, Vec3};
use core::fmt;

/// What was wrong with a value passed to a constructor.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Problem {
    /// NaN or ±∞.
    NotFinite,
    /// Below 0.
    Negative,
    /// All three attenuation coefficients are 0 (the factor would be undefined everywhere).
    AllZero,
    /// Above the largest value that keeps every product of the model finite
    /// (see [`value_limit`]).
    TooLarge {
        /// The largest accepted value.
        limit: f64,
    },
    /// Below the smallest accepted value (OpenGL attenuation's `c0`, so that `1/c0` is finite).
    TooSmall {
        /// The smallest accepted value.
        min: f64,
    },
    /// A direction of length 0: no direction can be formed.
    ZeroLength,
    /// Not below the (exclusive) limit of a fixed-point format ([`crate::fixed`]).
    NotBelow {
        /// The smallest rejected magnitude.
        limit: f64,
    },
    /// Not an integer (the fixed-point path's ν, [`crate::fixed`]).
    NotInteger,
    /// A number read from a file ([`mtl`](crate::mtl), `serde`) that rounds to ±∞ in the
    /// scalar type: finite as written, and within an `f64`'s range, but not an `f32`'s.
    OutOfRange {
        /// The type's largest finite value.
        max: f64,
    },
    /// Neither in `[0, 90]` nor 180 (OpenGL's spot cutoff in degrees).
    NotACutoff,
    /// Not above 0 (glTF's light range).
    NotPositive,
    /// Not within `[min, max]`, or at an end the range excludes (glTF's cone angles,
    /// `0 ≤ inner < outer ≤ π/2`).
    NotBetween {
        /// The lower end.
        min: f64,
        /// The upper end.
        max: f64,
    },
    /// A setting the fixed-point path has no integer form for ([`crate::fixed::Output`]'s
    /// [`Gamma::Power`](crate::led::Gamma::Power)).
    Unsupported,
    /// [`Shader::shade_batch`](crate::Shader::shade_batch) was given slices of different
    /// lengths (nothing was written).
    LengthMismatch {
        /// `points.len()`.
        points: usize,
        /// `normals.len()`.
        normals: usize,
        /// `out.len()`.
        out: usize,
    },
}

/// Declares [`Field`] from one table — variant, [`Field::name`], the words of its `Display` —
/// and [`Field::ALL`] from the same rows, so that no list can miss a variant.
macro_rules! fields {
    ($($(#[$doc:meta])* $variant:ident => $name:literal, $words:literal;)*) => {
        /// The value a constructor rejected: which parameter of which type.
        ///
        /// [`name`](Self::name) is the parameter's path as code spells it (`"Material::diffuse"`);
        /// `Display` says what it is in words.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[non_exhaustive]
        pub enum Field {
            $($(#[$doc])* $variant,)*
        }

        impl Field {
            /// Every field, in declaration order.
            ///
            /// ```
            /// use phong::Field;
            /// assert!(Field::ALL.contains(&Field::MaterialDiffuse));
            /// assert!(Field::ALL.iter().all(|f| !f.name().is_empty()));
            /// ```
            pub const ALL: &'static [Self] = &[$(Self::$variant),*];

            /// The parameter's path as code spells it, e.g. `"Material::diffuse"`.
            ///
            /// ```
            /// assert_eq!(phong::Field::MaterialDiffuse.name(), "Material::diffuse");
            /// ```
            #[must_use]
            pub const fn name(self) -> &'static str {
                match self {
                    $(Self::$variant => $name,)*
                }
            }

            /// What the parameter is, in words (the start of an [`Error`]'s message).
            const fn words(self) -> &'static str {
                match self {
                    $(Self::$variant => $words,)*
                }
            }
        }
    };
}

fields! {
    /// [`Material::new`](crate::Material::new)'s `ambient`, `R_a`.
    MaterialAmbient => "Material::ambient",
        "the material's ambient coefficient R_a";
    /// [`Material::new`](crate::Material::new)'s `diffuse`, `R_d`.
    MaterialDiffuse => "Material::diffuse",
        "the material's diffuse coefficient R_d";
    /// [`Material::new`](crate::Material::new)'s `specular`, `R_w`.
    MaterialSpecular => "Material::specular",
        "the material's specular coefficient R_w";
    /// [`Material::new`](crate::Material::new)'s `shininess`, ν.
    MaterialShininess => "Material::shininess",
        "the material's shininess ν";
    /// [`Material::with_emission`](crate::Material::with_emission)'s `emission`, `E` (and
    /// [`Coefficients::new`](crate::Coefficients::new)'s).
    MaterialEmission => "Material::emission",
        "the material's emission E";
    /// `R_d + R_w` of one band: their sum bounds the reflected light, so it is limited too.
    MaterialReflectance => "Material::diffuse + Material::specular",
        "the material's R_d + R_w";
    /// An [`Attenuation`](crate::Attenuation)'s constant coefficient `c0`.
    AttenuationConstant => "Attenuation::constant",
        "the attenuation's constant coefficient c0";
    /// An [`Attenuation`](crate::Attenuation)'s linear coefficient `c1`.
    AttenuationLinear => "Attenuation::linear",
        "the attenuation's linear coefficient c1";
    /// An [`Attenuation`](crate::Attenuation)'s quadratic coefficient `c2`.
    AttenuationQuadratic => "Attenuation::quadratic",
        "the attenuation's quadratic coefficient c2";
    /// An [`Attenuation`](crate::Attenuation)'s range ([`Attenuation::with_range`](crate::Attenuation::with_range), glTF's `range`).
    AttenuationRange => "Attenuation::range",
        "the light's range (glTF range)";
    /// [`Light::point`](crate::Light::point)'s `position`.
    LightPosition => "Light::position",
        "the light's position";
    /// [`Light::directional`](crate::Light::directional)'s `towards_light`.
    LightDirection => "Light::towards_light",
        "the light's direction";
    /// A light's intensity `I_l` ([`Light::point`](crate::Light::point),
    /// [`Light::directional`](crate::Light::directional), [`Light::scaled`](crate::Light::scaled)).
    LightIntensity => "Light::intensity",
        "the light's intensity";
    /// A light's specular intensity `s_cl` ([`Light::with_colors`](crate::Light::with_colors), OpenGL's `GL_SPECULAR`).
    LightSpecular => "Light::specular_intensity",
        "the light's specular intensity";
    /// A light's ambient intensity `a_cl` ([`Light::with_colors`](crate::Light::with_colors), OpenGL's `GL_AMBIENT`).
    LightAmbient => "Light::ambient_intensity",
        "the light's ambient intensity";
    /// A spot cone's axis ([`Cone::gl`](crate::Cone::gl), [`Cone::smooth`](crate::Cone::smooth); OpenGL's `GL_SPOT_DIRECTION`).
    SpotDirection => "Cone::axis",
        "the spot direction";
    /// OpenGL's spot exponent ([`Cone::gl`](crate::Cone::gl), `GL_SPOT_EXPONENT`).
    SpotExponent => "Cone::exponent",
        "the spot exponent (GL_SPOT_EXPONENT)";
    /// OpenGL's spot cutoff in degrees ([`Cone::gl`](crate::Cone::gl), `GL_SPOT_CUTOFF`).
    SpotCutoff => "Cone::cutoff",
        "the spot cutoff (GL_SPOT_CUTOFF)";
    /// glTF's inner cone angle ([`Cone::smooth`](crate::Cone::smooth), `innerConeAngle`).
    ConeInner => "Cone::inner",
        "the inner cone angle (innerConeAngle)";
    /// glTF's outer cone angle ([`Cone::smooth`](crate::Cone::smooth), `outerConeAngle`).
    ConeOuter => "Cone::outer",
        "the outer cone angle (outerConeAngle)";
    /// A glTF light's `color` ([`gltf::PunctualLight`](crate::gltf::PunctualLight), linear RGB in
    /// `[0, 1]`).
    GltfColor => "gltf::PunctualLight::color",
        "the glTF light's color";
    /// A glTF light's `intensity` ([`gltf::PunctualLight`](crate::gltf::PunctualLight): candela,
    /// or lux for a directional light; at least 0).
    GltfIntensity => "gltf::PunctualLight::intensity",
        "the glTF light's intensity";
    /// [`gl::LightParams::ambient`](crate::gl::LightParams::ambient), a light's `a_cl`.
    GlLightAmbient => "gl::LightParams::ambient",
        "glLight(GL_AMBIENT)";
    /// [`gl::LightParams::diffuse`](crate::gl::LightParams::diffuse), a light's `d_cl`.
    GlLightDiffuse => "gl::LightParams::diffuse",
        "glLight(GL_DIFFUSE)";
    /// [`gl::LightParams::specular`](crate::gl::LightParams::specular), a light's `s_cl`.
    GlLightSpecular => "gl::LightParams::specular",
        "glLight(GL_SPECULAR)";
    /// [`gl::LightParams::position`](crate::gl::LightParams::position), `P_pli` with its `w`
    /// (index 3 is `w`).
    GlPosition => "gl::LightParams::position",
        "glLight(GL_POSITION)";
    /// [`gl::LightParams::spot_direction`](crate::gl::LightParams::spot_direction).
    GlSpotDirection => "gl::LightParams::spot_direction",
        "glLight(GL_SPOT_DIRECTION)";
    /// [`gl::LightParams::spot_exponent`](crate::gl::LightParams::spot_exponent), `[0, 128]`.
    GlSpotExponent => "gl::LightParams::spot_exponent",
        "glLight(GL_SPOT_EXPONENT)";
    /// [`gl::LightParams::spot_cutoff`](crate::gl::LightParams::spot_cutoff), `[0, 90]` or 180.
    GlSpotCutoff => "gl::LightParams::spot_cutoff",
        "glLight(GL_SPOT_CUTOFF)";
    /// [`gl::LightParams::constant_attenuation`](crate::gl::LightParams::constant_attenuation).
    GlConstantAttenuation => "gl::LightParams::constant_attenuation",
        "glLight(GL_CONSTANT_ATTENUATION)";
    /// [`gl::LightParams::linear_attenuation`](crate::gl::LightParams::linear_attenuation).
    GlLinearAttenuation => "gl::LightParams::linear_attenuation",
        "glLight(GL_LINEAR_ATTENUATION)";
    /// [`gl::LightParams::quadratic_attenuation`](crate::gl::LightParams::quadratic_attenuation).
    GlQuadraticAttenuation => "gl::LightParams::quadratic_attenuation",
        "glLight(GL_QUADRATIC_ATTENUATION)";
    /// [`gl::MaterialParams::ambient`](crate::gl::MaterialParams::ambient), `a_cm`.
    GlMaterialAmbient => "gl::MaterialParams::ambient",
        "glMaterial(GL_AMBIENT)";
    /// [`gl::MaterialParams::diffuse`](crate::gl::MaterialParams::diffuse), `d_cm`.
    GlMaterialDiffuse => "gl::MaterialParams::diffuse",
        "glMaterial(GL_DIFFUSE)";
    /// [`gl::MaterialParams::specular`](crate::gl::MaterialParams::specular), `s_cm`.
    GlMaterialSpecular => "gl::MaterialParams::specular",
        "glMaterial(GL_SPECULAR)";
    /// [`gl::MaterialParams::emission`](crate::gl::MaterialParams::emission), `e_cm`.
    GlMaterialEmission => "gl::MaterialParams::emission",
        "glMaterial(GL_EMISSION)";
    /// [`gl::MaterialParams::shininess`](crate::gl::MaterialParams::shininess), `[0, 128]`.
    GlShininess => "gl::MaterialParams::shininess",
        "glMaterial(GL_SHININESS)";
    /// [`gl::LightModel::ambient`](crate::gl::LightModel::ambient), `a_cs`.
    GlLightModelAmbient => "gl::LightModel::ambient",
        "glLightModel(GL_LIGHT_MODEL_AMBIENT)";
    /// [`Scene::new`](crate::Scene::new)'s `ambient`, `I_a`.
    SceneAmbient => "Scene::ambient",
        "the scene's ambient light I_a";
    /// The most light that can arrive in one band of a [`Scene`](crate::Scene),
    /// `I_a + Σ_l max(f_l)·I_l`; [`Error::light`] is the light that took it over the limit.
    SceneLights => "Scene::lights",
        "the most light that can arrive, I_a + Σ max(f_l)·I_l,";
    /// The slices given to [`Shader::shade_batch`](crate::Shader::shade_batch).
    ShadeBatch => "Shader::shade_batch",
        "shade_batch";
    /// [`LedOutput::with_brightness`](crate::led::LedOutput::with_brightness)'s `brightness`.
    LedBrightness => "LedOutput::brightness",
        "the LED brightness";
    /// [`Gamma::power`](crate::led::Gamma::power)'s γ.
    LedGamma => "Gamma::power",
        "the LED gamma exponent γ";
    /// A [`fixed::Point`](crate::fixed::Point)'s coordinate (a surface point or the eye).
    FixedPoint => "fixed::Point::new",
        "the fixed-point point";
    /// A [`fixed::Direction`](crate::fixed::Direction)'s component.
    FixedDirection => "fixed::Direction::new",
        "the fixed-point direction";
    /// The most light the fixed-point path can return in one band,
    /// `E + I_a·R_a + Σ_l max(f_l)·I_l·(R_d + R_w)` ([`fixed::Shader::new`](crate::fixed::Shader::new));
    /// [`Error::light`] is the light that took it over the limit.
    FixedLight => "fixed::Shader::new",
        "the most light the fixed-point path can return, E + I_a·R_a + Σ max(f_l)·I_l·(R_d + R_w),";
}

impl fmt::Display for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.words())
    }
}

/// A rejected constructor argument: which field, which band or component, which light of a
/// scene, which value, and why. Programs match on [`field`](Self::field) and
/// [`problem`](Self::problem); `Display` is a sentence for people.
///
/// ```
/// use phong::{Field, Material, Problem, Spectrum};
/// let err = Material::new(Spectrum::splat(0.1_f32), Spectrum::from([0.5, -0.25, 0.5]),
///                         Spectrum::ZERO, 10.0).unwrap_err();
/// assert_eq!(err.field(), Field::MaterialDiffuse);
/// assert_eq!(err.index(), Some(1));
/// assert_eq!(err.value(), -0.25);
/// assert_eq!(err.problem(), Problem::Negative);
/// assert_eq!(
///     err.to_string(),
///     "the material's diffuse coefficient R_d in band 1 is -0.25, but it must not be negative"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Error {
    field: Field,
    index: Option<usize>,
    light: Option<usize>,
    value: f64,
    problem: Problem,
}

impl Error {
    pub(crate) const fn new(
        field: Field,
        index: Option<usize>,
        value: f64,
        problem: Problem,
    ) -> Self {
        Self {
            field,
            index,
            light: None,
            value,
            problem,
        }
    }

    /// The same error, about light `light` of a scene's slice.
    pub(crate) const fn of_light(self, light: usize) -> Self {
        Self {
            light: Some(light),
            ..self
        }
    }

    /// The same error about `to` where it is about `from` (a front end's parameter for the
    /// constructor's).
    pub(crate) fn renamed(self, from: Field, to: Field) -> Self {
        if self.field == from {
            Self { field: to, ..self }
        } else {
            self
        }
    }

    /// The rejected field.
    #[must_use]
    pub const fn field(&self) -> Field {
        self.field
    }

    /// The band of a [`Spectrum`] or the component of a [`Vec3`] (0 = x), where the field has
    /// several values.
    #[must_use]
    pub const fn index(&self) -> Option<usize> {
        self.index
    }

    /// The light at fault, as its index in the scene's slice ([`Field::SceneLights`]: the
    /// light whose addition took the band's sum over the limit).
    #[must_use]
    pub const fn light(&self) -> Option<usize> {
        self.light
    }

    /// The rejected value, converted exactly to `f64` (NaN stays NaN).
    #[must_use]
    pub const fn value(&self) -> f64 {
        self.value
    }

    /// Why it was rejected.
    #[must_use]
    pub const fn problem(&self) -> Problem {
        self.problem
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Problem::LengthMismatch {
            points,
            normals,
            out,
        } = self.problem
        {
            return write!(
                f,
                "shade_batch got {points} points, {normals} normals and {out} outputs, \
                 but the three slices must have the same length"
            );
        }
        f.write_str(self.field.words())?;
        match (self.field, self.index) {
            (
                Field::LightPosition
                | Field::LightDirection
                | Field::FixedPoint
                | Field::FixedDirection
                | Field::GlPosition
                | Field::GlSpotDirection,
                Some(i),
            ) => {
                write!(
                    f,
                    " has {} = ",
                    ["x", "y", "z", "w"].get(i).copied().unwrap_or("?")
                )?;
            }
            (_, Some(i)) => write!(f, " in band {i} is ")?,
            (_, None) => f.write_str(" is ")?,
        }
        write!(f, "{}", Short(self.value))?;
        if let Some(l) = self.light {
            write!(f, " with light {l}")?;
        }
        f.write_str(", but ")?;
        match self.problem {
            Problem::NotFinite => f.write_str("it must be finite"),
            Problem::Negative => f.write_str("it must not be negative"),
            Problem::AllZero => f.write_str("the three coefficients must not all be 0"),
            Problem::TooLarge { limit } => write!(f, "it must be at most {}", Short(limit)),
            Problem::TooSmall { min } => write!(f, "it must be at least {}", Short(min)),
            Problem::ZeroLength => f.write_str("a direction needs a non-zero length"),
            Problem::NotBelow { limit } => {
                write!(f, "its magnitude must be below {}", Short(limit))
            }
            Problem::NotInteger => f.write_str("it must be an integer"),
            Problem::OutOfRange { max } => write!(
                f,
                "it rounds to ±∞ in the scalar type, whose largest value is {}",
                Short(max)
            ),
            Problem::NotACutoff => f.write_str("it must be in [0, 90] or exactly 180"),
            Problem::NotPositive => f.write_str("it must be above 0"),
            Problem::NotBetween { min, max } => write!(
                f,
                "it must lie in [{}, {}] (0 ≤ inner < outer ≤ π/2)",
                Short(min),
                Short(max)
            ),
            Problem::Unsupported => f.write_str("the fixed-point path does not support it"),
            Problem::LengthMismatch { .. } => Ok(()), // written above
        }
    }
}

impl core::error::Error for Error {}

/// A number as a person reads it: a value that is exactly an f32 (every f32 input and limit
/// is) in f32's shortest form, so an f32 user reads back what they wrote; large and tiny
/// values in exponent form.
struct Short(f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        #[expect(clippy::cast_possible_truncation, reason = "compared back exactly")]
        let single = self.0 as f32;
        let v = self.0.abs();
        let exponent = v.is_finite() && (v >= 1e6 || (v < 1e-4 && v > 0.0));
        match (f64::from(single) == self.0, exponent) {
            (true, true) => write!(f, "{single:e}"),
            (true, false) => write!(f, "{single}"),
            (false, true) => write!(f, "{:e}", self.0),
            (false, false) => write!(f, "{}", self.0),
        }
    }
}

/// The largest accepted reflection coefficient, intensity, or per-band sum of a scene's
/// intensities: `2⁶²` ≈ 4.6·10¹⁸ for f32, `2⁵¹⁰` ≈ 3.4·10¹⁵³ for f64 (`½/√MIN_POSITIVE`, a power
/// of two within a rounding of `√MAX / 4`).
///
/// With every intensity sum and every coefficient sum at most this value, every product and
/// sum the evaluator forms stays below about `MAX/16`, so validated data can never produce ∞ or NaN
/// ([decision 7](crate#decisions-where-the-lecture-is-silent)).
///
/// ```
/// assert_eq!(phong::value_limit::<f32>(), 2.0_f32.powi(62));
/// assert_eq!(phong::value_limit::<f64>(), 2.0_f64.powi(510));
/// ```
#[must_use]
pub fn value_limit<T: Real>() -> T {
    T::HALF / T::MIN_POSITIVE.sqrt() // exact: MIN_POSITIVE is an even power of two
}

/// Why a coefficient `x` is refused against `limit`, if it is: NaN or ±∞, negative, or
/// above `limit`. The one rule behind [`check_coefficient`] (in `T`) and [`narrow`] (on the
/// `f64` a file wrote, against `T`'s limit).
pub(crate) fn coefficient_problem<U: Real>(x: U, limit: U) -> Option<Problem> {
    if !x.is_finite() {
        Some(Problem::NotFinite)
    } else if x < U::ZERO {
        Some(Problem::Negative)
    } else if x > limit {
        Some(Problem::TooLarge {
            limit: limit.to_f64(),
        })
    } else {
        None
    }
}

/// `value` finite and in `[0, value_limit]`.
pub(crate) fn check_coefficient<T: Real>(
    field: Field,
    index: Option<usize>,
    value: T,
) -> Result<T, Error> {
    match coefficient_problem(value, value_limit()) {
        Some(problem) => Err(Error::new(field, index, value.to_f64(), problem)),
        None => Ok(value + T::ZERO), // −0 + 0 = +0 under round-to-nearest
    }
}

/// A number as a file wrote it (parsed to `f64`, so `1e400` is ∞ and `-1e-50` is negative),
/// in `T`, checked **as written** before it is rounded to `T`
/// ([decision 11](crate#decisions-where-the-lecture-is-silent)): NaN and ±∞ are
/// [`Problem::NotFinite`]; for a field that must not be negative (every field but a light's
/// position and direction) a negative value is [`Problem::Negative`] even where it would round
/// to −0 in `T`, and a value above `value_limit::<T>()` is [`Problem::TooLarge`] with the value
/// written (not the ∞ it rounds to); for a position or a direction, a value that rounds to ±∞
/// in `T` is [`Problem::OutOfRange`]; for a range (glTF's, which must be above 0 and has no
/// upper limit), a value not above 0 or rounding to 0 in `T` is [`Problem::NotPositive`], one
/// that rounds to ∞ [`Problem::OutOfRange`]. The result then passes the constructor's own
/// checks again. The same input is thus rejected in f32 and f64 alike, except for a value between
/// the two types' limits.
pub(crate) fn narrow<T: Real>(field: Field, index: Option<usize>, x: f64) -> Result<T, Error> {
    let t = T::from_f64(x);
    let problem = if matches!(
        field,
        Field::LightPosition
            | Field::LightDirection
            | Field::SpotDirection
            | Field::AttenuationRange
    ) {
        if !x.is_finite() {
            Some(Problem::NotFinite)
        } else if field == Field::AttenuationRange && !(t > T::ZERO) {
            Some(Problem::NotPositive)
        } else if !t.is_finite() {
            Some(Problem::OutOfRange {
                max: T::MAX.to_f64(),
            })
        } else {
            None
        }
    } else {
        coefficient_problem(x, value_limit::<T>().to_f64())
    };
    match problem {
        Some(problem) => Err(Error::new(field, index, x, problem)),
        None => Ok(t),
    }
}

/// Every band finite and in `[0, value_limit]`.
pub(crate) fn check_spectrum<T: Real, const N: usize>(
    field: Field,
    mut s: Spectrum<T, N>,
) -> Result<Spectrum<T, N>, Error> {
    for band in 0..N {
        s[band] = check_coefficient(field, Some(band), s[band])?;
    }
    Ok(s)
}

/// Every component finite.
pub(crate) fn check_point<T: Real>(field: Field, p: Vec3<T>) -> Result<Vec3<T>, Error> {
    for (axis, v) in <[T; 3]>::from(p).into_iter().enumerate() {
        if !v.is_finite() {
            return Err(Error::new(
                field,
                Some(axis),
                v.to_f64(),
                Problem::NotFinite,
            ));
        }
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Attenuation, Light};

    /// Every kind of message reads as a sentence naming the parameter, the band or component,
    /// the value and the rule.
    #[test]
    fn messages_are_sentences() {
        let e = Light::point(
            Vec3::new(0.0, f32::NAN, 0.0),
            Spectrum::<f32, 1>::ONE,
            Attenuation::NONE,
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "the light's position has y = NaN, but it must be finite"
        );
        let e = Attenuation::clamped(0.0_f32, 0.0, 0.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "the attenuation's constant coefficient c0 is 0, but the three coefficients must not all be 0"
        );
        let e = Attenuation::opengl(0.0_f32, 1.0, 0.0).unwrap_err();
        assert!(
            e.to_string().starts_with(
                "the attenuation's constant coefficient c0 is 0, but it must be at least 2.1"
            ),
            "{e}"
        );
        let e = Light::directional(Vec3::<f64>::ZERO, Spectrum::<f64, 1>::ONE).unwrap_err();
        assert_eq!(
            e.to_string(),
            "the light's direction is 0, but a direction needs a non-zero length"
        );
        let e = Error::new(
            Field::ShadeBatch,
            None,
            0.0,
            Problem::LengthMismatch {
                points: 3,
                normals: 2,
                out: 3,
            },
        );
        assert_eq!(
            e.to_string(),
            "shade_batch got 3 points, 2 normals and 3 outputs, but the three slices must have the same length"
        );
        let e = Error::new(
            Field::MaterialShininess,
            None,
            1e30,
            Problem::TooLarge { limit: 4.6e18 },
        );
        assert_eq!(
            e.to_string(),
            "the material's shininess ν is 1e30, but it must be at most 4.6e18"
        );
    }
}
