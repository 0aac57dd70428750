//! Light sources `L_l`: positional (with distance attenuation) and directional.

use crate::model::error::{Error, Field, Problem, check_point, check_spectrum};
use crate::{Attenuation, Cone, Real, Spectrum, Vec3};

/// Where the light of a [`Light`] comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Source<T> {
    /// A light at a point (OpenGL's `w = 1`): `r_l = (L − P)/‖L − P‖`, attenuated with distance.
    Point {
        /// The light's position `L_l`.
        position: Vec3<T>,
        /// Its distance attenuation (7.2.4).
        attenuation: Attenuation<T>,
    },
    /// A light at infinity (OpenGL's `w = 0`, direct sunlight): fixed `r_l`, `f_l = 1`
    /// ([decision 4](crate#decisions-where-the-lecture-is-silent)).
    Directional {
        /// The unit vector towards the light, `r_l`.
        towards_light: Vec3<T>,
    },
}

/// Widening, exact (valid: f64's limits are wider).
///
/// ```
/// use phong::{Attenuation, Light, Rgb, Vec3};
/// let l = Light::point(Vec3::new(0.1_f32, 0.0, 1.0), Rgb::splat(0.3), Attenuation::NONE)?;
/// assert_eq!(Light::<f64, 3>::from(l).intensity(), Rgb::splat(f64::from(0.3_f32)));
/// # Ok::<(), phong::Error>(())
/// ```
impl<const N: usize> From<Light<f32, N>> for Light<f64, N> {
    fn from(l: Light<f32, N>) -> Self {
        Self {
            source: match l.source {
                Source::Point {
                    position,
                    attenuation,
                } => Source::Point {
                    position: position.into(),
                    attenuation: attenuation.into(),
                },
                Source::Directional { towards_light } => Source::Directional {
                    towards_light: towards_light.into(),
                },
            },
            intensity: l.intensity.into(),
            specular: l.specular.into(),
            ambient: l.ambient.into(),
            cone: l.cone.map(Into::into),
        }
    }
}

/// A light as a point sees it ([`Light::reach`]): the values every term of the model reads
/// from a light.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Reach<T> {
    /// `r_l`: the unit vector from the point towards the light.
    pub direction: Vec3<T>,
    /// `d_l = ‖L_l − P‖`, the distance to a positional light; `None` for a directional one
    /// (at infinity).
    pub distance: Option<T>,
    /// `f_l(P)`: the attenuation factor (1 for a directional light) times the spot factor
    /// of the light's cone, if it has one ([`Cone::factor`] at `−r_l·â`).
    pub factor: T,
}

/// A light source `L_l` with its intensity `I_l` per band, validated at construction.
///
/// ```
/// use phong::{Rgb, Attenuation, Light, Vec3};
/// let lamp = Light::point(Vec3::new(0.0_f32, 2.0, 0.0), Rgb::splat(1.0), Attenuation::NONE).unwrap();
/// let sun = Light::directional(Vec3::new(0.0, 10.0, 0.0), Rgb::from([1.0, 0.9, 0.8])).unwrap();
/// assert_eq!(sun.intensity()[2], 0.8);
/// assert!(Light::directional(Vec3::ZERO, Rgb::splat(1.0_f32)).is_err());
/// assert!(Light::point(Vec3::new(f32::NAN, 0.0, 0.0), Rgb::splat(1.0), Attenuation::NONE).is_err());
/// # let _ = lamp;
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light<T, const N: usize> {
    source: Source<T>,
    /// `I_l`, the diffuse intensity `d_cl` where the colours are set apart.
    intensity: Spectrum<T, N>,
    /// `s_cl`: `I_l` unless set apart.
    specular: Spectrum<T, N>,
    /// `a_cl`: 0 unless set.
    ambient: Spectrum<T, N>,
    cone: Option<Cone<T>>,
}

impl<T: Real, const N: usize> Light<T, N> {
    /// A positional light at `position` emitting `intensity`, attenuated by `attenuation`.
    ///
    /// # Errors
    /// A non-finite position component; an intensity band that is NaN, ±∞, negative or above
    /// [`value_limit`](crate::value_limit).
    pub fn point(
        position: Vec3<T>,
        intensity: Spectrum<T, N>,
        attenuation: Attenuation<T>,
    ) -> Result<Self, Error> {
        let source = Source::Point {
            position: check_point(Field::LightPosition, position)?,
            attenuation,
        };
        Self::lecture(source, intensity)
    }

    /// The lecture's light from `source` (checked by the caller) with intensity `intensity`
    /// (checked here): the same `I_l` for the diffuse and the specular term, no ambient part.
    #[inline(always)]
    fn lecture(source: Source<T>, intensity: Spectrum<T, N>) -> Result<Self, Error> {
        let intensity = check_spectrum(Field::LightIntensity, intensity)?;
        Ok(Self {
            source,
            intensity,
            specular: intensity,
            ambient: Spectrum::ZERO,
            cone: None,
        })
    }

    /// A directional light: `towards_light` points from the scene to the light and need not
    /// have unit length (it is normalised here, once).
    ///
    /// # Errors
    /// A non-finite or zero `towards_light`; an intensity band as for [`point`](Self::point).
    pub fn directional(towards_light: Vec3<T>, intensity: Spectrum<T, N>) -> Result<Self, Error> {
        let dir = check_point(Field::LightDirection, towards_light)?.try_normalize();
        Self::directional_towards(dir, intensity)
    }

    /// A directional light from a stored direction ([`Source::Directional`], a file): kept bit
    /// for bit when it is already unit length — its squared length within `4ε` of 1, which
    /// every result of [`Vec3::normalize`] is — and normalised otherwise
    /// ([decision 12](crate#decisions-where-the-lecture-is-silent)).
    pub(crate) fn directional_stored(
        towards_light: Vec3<T>,
        intensity: Spectrum<T, N>,
    ) -> Result<Self, Error> {
        let given = check_point(Field::LightDirection, towards_light)?;
        let unit = (given.length_squared() - T::ONE).abs() <= T::EPSILON * T::from_f64(4.0);
        let dir = if unit {
            Some(given)
        } else {
            given.try_normalize()
        };
        Self::directional_towards(dir, intensity)
    }

    /// The light towards the unit vector `dir` (`None`: no direction could be formed).
    fn directional_towards(dir: Option<Vec3<T>>, intensity: Spectrum<T, N>) -> Result<Self, Error> {
        let dir = dir.ok_or(Error::new(
            Field::LightDirection,
            None,
            0.0,
            Problem::ZeroLength,
        ))?;
        Self::lecture(Source::Directional { towards_light: dir }, intensity)
    }

    /// A light of any kind from a stored [`Source`], with the validation of the constructor
    /// for the kind: [`point`](Self::point)'s, or for a directional light
    /// [`directional`](Self::directional)'s — except that a `towards_light` that is already
    /// unit length (squared length within `4ε` of 1, as every stored one is) is kept bit for
    /// bit instead of normalised again ([decision 12](crate#decisions-where-the-lecture-is-silent)):
    /// a light rebuilt from its own source is the same light.
    ///
    /// # Errors
    /// As the constructor for the kind.
    ///
    /// ```
    /// use phong::{Light, Mono, Rgb, Vec3};
    /// let rgb = Light::directional(Vec3::new(1.0_f32, 1.0, 0.0), Rgb::splat(1.0))?;
    /// let mono = Light::from_source(*rgb.source(), Mono::splat(0.5))?;
    /// assert_eq!(mono.source(), rgb.source()); // (0.70710677, 0.70710677, 0), not renormalised
    /// let again = Light::from_source(*rgb.source(), rgb.intensity())?;
    /// assert_eq!(again, rgb);
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn from_source(source: Source<T>, intensity: Spectrum<T, N>) -> Result<Self, Error> {
        match source {
            Source::Point {
                position,
                attenuation,
            } => Self::point(position, intensity, attenuation),
            Source::Directional { towards_light } => {
                Self::directional_stored(towards_light, intensity)
            }
        }
    }

    /// This light as a spot light with the cone `cone` (replacing any it had): OpenGL's
    /// ([`Cone::gl`]) for a positional or a directional light — for a directional one the
    /// factor is the same at every point, as in GL — or glTF's smooth cone
    /// ([`Cone::smooth`]). A cone that lets every direction through (OpenGL's cutoff 180,
    /// [`Cone::is_open`]) leaves the light without one, as GL defines it
    /// ([decision 16](crate#decisions-where-the-lecture-is-silent)).
    ///
    /// ```
    /// use phong::{Attenuation, Cone, Light, Rgb, Vec3};
    /// let lamp = Light::point(Vec3::new(0.0_f32, 0.0, 2.0), Rgb::splat(1.0), Attenuation::NONE)?;
    /// let spot = lamp.with_cone(Cone::gl(-Vec3::Z, 1.0, 30.0)?);
    /// assert_eq!(spot.reach(Vec3::ZERO).unwrap().factor, 1.0);         // on the axis
    /// assert_eq!(spot.reach(Vec3::new(2.0, 0.0, 0.0)).unwrap().factor, 0.0); // 45° off it
    /// assert_eq!(lamp.with_cone(Cone::gl(-Vec3::Z, 1.0, 180.0)?), lamp);   // no cone
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[must_use]
    pub fn with_cone(self, cone: Cone<T>) -> Self {
        Self {
            cone: (!cone.is_open()).then_some(cone),
            ..self
        }
    }

    /// The light's cone, if it is a spot light.
    #[must_use]
    pub const fn cone(&self) -> Option<&Cone<T>> {
        self.cone.as_ref()
    }

    /// The spot factor for the unit direction `towards` from a point to the light: 1 without a
    /// cone.
    #[inline]
    pub(crate) fn spot(&self, towards: Vec3<T>) -> T {
        match &self.cone {
            None => T::ONE,
            Some(c) => c.factor_towards(towards),
        }
    }

    /// Where the light comes from.
    #[must_use]
    pub const fn source(&self) -> &Source<T> {
        &self.source
    }

    /// `I_l`, per band: the intensity the light was made with, which the diffuse term
    /// multiplies (OpenGL's `d_cl` where [`with_colors`](Self::with_colors) set the colours
    /// apart).
    #[must_use]
    pub const fn intensity(&self) -> Spectrum<T, N> {
        self.intensity
    }

    /// The intensity the specular term multiplies (OpenGL's `s_cl`): [`intensity`](Self::intensity)
    /// unless [`with_colors`](Self::with_colors) set it apart.
    #[must_use]
    pub const fn specular_intensity(&self) -> Spectrum<T, N> {
        self.specular
    }

    /// The light's ambient intensity (OpenGL's `a_cl`): 0 unless
    /// [`with_colors`](Self::with_colors) set it.
    #[must_use]
    pub const fn ambient_intensity(&self) -> Spectrum<T, N> {
        self.ambient
    }

    /// This light with OpenGL's three colours apart ([decision
    /// 20](crate#decisions-where-the-lecture-is-silent)): `ambient` (`a_cl`, `GL_AMBIENT`),
    /// `diffuse` (`d_cl`, `GL_DIFFUSE`, which becomes [`intensity`](Self::intensity)) and
    /// `specular` (`s_cl`, `GL_SPECULAR`). A point then receives, per band,
    ///
    /// `f_l(P)·(a_cl·R_a + d_cl·R_d·max(0, n̂·r̂_l) + s_cl·R_w·S_l)`
    ///
    /// (GL 2.1 §2.14.1): the ambient part is attenuated and spotted like the rest but needs
    /// no cosine — a light behind the surface still gives it — and no normal; it is a term of
    /// its own ([`Effects::light_ambient`](crate::Effects::light_ambient)). The lecture's light is
    /// `with_colors(0, I_l, I_l)`: the constructors' `intensity` is both `d_cl` and `s_cl`,
    /// and its result is the same bits as before the colours existed.
    ///
    /// # Errors
    /// A band of any of the three as for the constructors' intensity, naming
    /// [`Field::LightAmbient`](crate::Field::LightAmbient),
    /// [`Field::LightIntensity`](crate::Field::LightIntensity) or
    /// [`Field::LightSpecular`](crate::Field::LightSpecular).
    ///
    /// ```
    /// use phong::{Field, Light, Material, Mono, Scene, Vec3};
    /// let sun = Light::directional(Vec3::Z, Mono::splat(1.0_f64))?
    ///     .with_colors(Mono::splat(0.25), Mono::splat(0.5), Mono::splat(2.0))?;
    /// assert_eq!(sun.intensity()[0], 0.5);
    /// let lights = [sun];
    /// let scene = Scene::new(Mono::splat(0.0), &lights)?;
    /// let m = Material::new(Mono::splat(0.4), Mono::splat(1.0), Mono::splat(0.5), 1.0)?;
    /// let (eye, p) = (Vec3::new(0.0, 0.0, 1.0), Vec3::ZERO);
    /// // a·R_a + d·R_d·1 + s·R_w·1 facing the sun, a·R_a alone facing away.
    /// assert_eq!(scene.shade(&m, p, Vec3::Z, eye)[0], 0.25 * 0.4 + 0.5 + 2.0 * 0.5);
    /// assert_eq!(scene.shade(&m, p, -Vec3::Z, eye)[0], 0.25 * 0.4);
    /// let e = sun.with_colors(Mono::splat(-1.0), Mono::splat(0.0), Mono::splat(0.0)).unwrap_err();
    /// assert_eq!(e.field(), Field::LightAmbient);
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn with_colors(
        self,
        ambient: Spectrum<T, N>,
        diffuse: Spectrum<T, N>,
        specular: Spectrum<T, N>,
    ) -> Result<Self, Error> {
        Ok(Self {
            ambient: check_spectrum(Field::LightAmbient, ambient)?,
            intensity: check_spectrum(Field::LightIntensity, diffuse)?,
            specular: check_spectrum(Field::LightSpecular, specular)?,
            ..self
        })
    }

    /// This light with every band of its intensities multiplied by `k` (for linearity checks
    /// and dimmers): `I_l` and, where [`with_colors`](Self::with_colors) set them, the
    /// specular and ambient intensities.
    ///
    /// # Errors
    /// As for the constructors and [`with_colors`](Self::with_colors), for the scaled
    /// intensities.
    pub fn scaled(&self, k: T) -> Result<Self, Error> {
        Ok(Self {
            intensity: check_spectrum(Field::LightIntensity, self.intensity * k)?,
            specular: check_spectrum(Field::LightSpecular, self.specular * k)?,
            ambient: check_spectrum(Field::LightAmbient, self.ambient * k)?,
            ..*self
        })
    }

    /// The most light any one band can carry to a term, per band: `max(I_l, s_cl) + a_cl`
    /// (`I_l` for the lecture's light), which [`Scene::new`](crate::Scene::new) limits.
    /// Always inlined into its loop over `band < N`, so that no bounds check is left to
    /// prove away (the no-panic link check must not depend on the optimiser's mood).
    #[inline(always)]
    pub(crate) fn peak(&self, band: usize) -> T {
        self.intensity[band].max(self.specular[band]) + self.ambient[band]
    }

    /// The light as the point `point` sees it: the unit vector `r_l` towards it, the distance
    /// `d_l` and the attenuation factor `f_l(P)` (7.2.4) — exactly the values the evaluator
    /// uses with its default normaliser ([`ExactSqrt`](crate::ExactSqrt)), for every light
    /// kind, so that a test or a port can take the light geometry from here instead of
    /// deriving it again.
    ///
    /// `None` where the light gives the point nothing for want of a direction
    /// ([decision 5](crate#decisions-where-the-lecture-is-silent)): a positional light exactly
    /// at `point`, or any positional light seen from a non-finite `point`. A directional light
    /// reaches every point ([decision 4](crate#decisions-where-the-lecture-is-silent)), with
    /// no distance and `f_l = 1`.
    ///
    /// Accuracy: the direction and distance are [`Vec3::direction_to`]'s, the factor
    /// [`Attenuation::factor`]'s at that distance (the crate's precision table has both).
    ///
    /// ```
    /// use phong::{Attenuation, Light, Rgb, Vec3};
    /// let a = Attenuation::clamped(0.0_f64, 0.0, 1.0)?; // inverse square
    /// let lamp = Light::point(Vec3::new(0.0, 0.0, 4.0), Rgb::splat(1.0), a)?;
    /// let seen = lamp.reach(Vec3::ZERO).unwrap();
    /// assert_eq!((seen.direction, seen.distance, seen.factor), (Vec3::Z, Some(4.0), 1.0 / 16.0));
    /// assert!(lamp.reach(Vec3::new(0.0, 0.0, 4.0)).is_none()); // at the point
    /// let sun = Light::directional(Vec3::new(0.0, 3.0, 4.0), Rgb::splat(1.0))?;
    /// let seen = sun.reach(Vec3::splat(f64::NAN)).unwrap();
    /// assert_eq!((seen.direction, seen.distance, seen.factor), (Vec3::new(0.0, 0.6, 0.8), None, 1.0));
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[must_use]
    pub fn reach(&self, point: Vec3<T>) -> Option<Reach<T>> {
        match self.source {
            Source::Directional { towards_light } => Some(Reach {
                direction: towards_light,
                distance: None,
                factor: self.spot(towards_light),
            }),
            Source::Point {
                position,
                attenuation,
            } => point
                .direction_to(position)
                .map(|(direction, distance)| Reach {
                    direction,
                    distance: Some(distance),
                    factor: attenuation.factor(distance) * self.spot(direction),
                }),
        }
    }

    /// The largest attenuation factor this light can have: 1 for a directional light, the
    /// attenuation's [`max_factor`](Attenuation::max_factor) for a positional one. It is the
    /// `max(f_l)` of [decision 10](crate#decisions-where-the-lecture-is-silent)'s ranges and
    /// bounds [`reach`](Self::reach)'s factor everywhere.
    ///
    /// ```
    /// use phong::{Attenuation, Light, Rgb, Vec3};
    /// let gl = Light::point(Vec3::Z, Rgb::splat(1.0_f32), Attenuation::opengl(0.5, 0.0, 1.0)?)?;
    /// assert_eq!(gl.max_factor(), 2.0);
    /// assert_eq!(Light::directional(Vec3::Z, Rgb::splat(1.0_f32))?.max_factor(), 1.0);
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[must_use]
    pub fn max_factor(&self) -> T {
        match &self.source {
            Source::Point { attenuation, .. } => attenuation.max_factor(),
            Source::Directional { .. } => T::ONE,
        }
    }

    /// `true` when the light's attenuation (without its cone) can differ from 1 somewhere.
    pub(crate) fn attenuates(&self) -> bool {
        matches!(&self.source, Source::Point { attenuation, .. } if !attenuation.is_none())
    }
}
