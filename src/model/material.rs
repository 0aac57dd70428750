//! The reflection properties of an object `O_k`.

use crate::model::error::{Error, Field, check_coefficient, check_spectrum};
use crate::{Effects, Real, Spectrum, Specular};

/// The reflection coefficients `R_{k,a}`, `R_{k,d}`, `R_{k,w}` per band and the specular
/// exponent `ν_k` of one object, validated at construction, and the light it emits itself,
/// `E` (0 unless set with [`with_emission`](Self::with_emission)).
///
/// ```
/// use phong::{Rgb, Material, Spectrum, Specular};
/// let plastic = Material::new(
///     Rgb::from([0.1_f32, 0.0, 0.0]),   // R_a
///     Rgb::from([0.7, 0.1, 0.1]),       // R_d
///     Rgb::splat(0.5),                  // R_w
///     40.0,                                  // ν: small, sharp highlight
/// ).unwrap();
/// assert_eq!(plastic.specular_model(), Specular::Phong);
/// let gl = plastic.with_specular_model(Specular::BlinnPhong);
/// assert_eq!(gl.shininess(), 40.0);
/// assert!(Material::new(Rgb::splat(0.1_f32), Spectrum::ZERO, Spectrum::ZERO, -1.0).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material<T, const N: usize> {
    ambient: Spectrum<T, N>,
    diffuse: Spectrum<T, N>,
    specular: Spectrum<T, N>,
    shininess: T,
    model: Specular,
    emission: Spectrum<T, N>,
    /// The terms its coefficients can make non-zero (never attenuation or cones: those are
    /// the lights'), settled in [`new`](Self::new) and [`with_emission`](Self::with_emission)
    /// so that [`Scene::effects`](crate::Scene::effects) costs a few ANDs per call, not a
    /// scan of the spectra per shaded point.
    terms: Effects,
}

/// Widening, exact (valid: f64's limits are wider).
///
/// ```
/// use phong::{Material, Rgb, Specular};
/// let m = Material::new(Rgb::splat(0.1_f32), Rgb::splat(0.7), Rgb::splat(0.2), 24.0)?
///     .with_specular_model(Specular::BlinnPhong);
/// let w = Material::<f64, 3>::from(m);
/// assert_eq!((w.shininess(), w.specular_model()), (24.0, Specular::BlinnPhong));
/// # Ok::<(), phong::Error>(())
/// ```
impl<const N: usize> From<Material<f32, N>> for Material<f64, N> {
    fn from(m: Material<f32, N>) -> Self {
        Self {
            ambient: m.ambient.into(),
            diffuse: m.diffuse.into(),
            specular: m.specular.into(),
            shininess: f64::from(m.shininess),
            model: m.model,
            emission: m.emission.into(),
            terms: m.terms,
        }
    }
}

impl<T: Real, const N: usize> Material<T, N> {
    /// A material with ambient, diffuse and specular reflection coefficients and the specular
    /// exponent ν (`shininess`): the lecture's Phong specular term. Pick Blinn–Phong with
    /// [`with_specular_model`](Self::with_specular_model).
    ///
    /// ν = 5 gives a broad, soft highlight, ν = 40 a small, sharp one (7.2.3); ν = 0 is legal
    /// (`x⁰ = 1`).
    ///
    /// # Errors
    /// A coefficient band or ν that is NaN, ±∞, negative or above
    /// [`value_limit`](crate::value_limit); a band where `R_d + R_w` exceeds that limit.
    pub fn new(
        ambient: Spectrum<T, N>,
        diffuse: Spectrum<T, N>,
        specular: Spectrum<T, N>,
        shininess: T,
    ) -> Result<Self, Error> {
        let ambient = check_spectrum(Field::MaterialAmbient, ambient)?;
        let diffuse = check_spectrum(Field::MaterialDiffuse, diffuse)?;
        let specular = check_spectrum(Field::MaterialSpecular, specular)?;
        let shininess = check_coefficient(Field::MaterialShininess, None, shininess)?;
        check_spectrum(Field::MaterialReflectance, diffuse + specular)?;
        let terms = Effects {
            ambient: !ambient.is_zero(),
            diffuse: !diffuse.is_zero(),
            specular: !specular.is_zero(),
            attenuation: false,
            emission: false,
            spot: false,
            light_ambient: false,
        };
        Ok(Self {
            ambient,
            diffuse,
            specular,
            shininess,
            model: Specular::Phong,
            emission: Spectrum::ZERO,
            terms,
        })
    }

    /// The same material emitting `E` per band ([decision 15](crate#decisions-where-the-lecture-is-silent)): light the surface gives off
    /// itself (OpenGL's `e_cm`, MTL's `Ke`), added to the result unchanged — not reflected,
    /// not attenuated, the same at every point and from every side. The lecture has no such
    /// term; without this call a material emits nothing, and the result is the lecture's.
    ///
    /// # Errors
    /// A band that is NaN, ±∞, negative or above [`value_limit`](crate::value_limit)
    /// ([`Field::MaterialEmission`]).
    ///
    /// ```
    /// use phong::{Light, Material, Rgb, Scene, Spectrum, Vec3};
    /// let lights = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Rgb::splat(1.0))?];
    /// let scene = Scene::new(Rgb::splat(0.0), &lights)?;
    /// let lamp = Material::new(Spectrum::ZERO, Rgb::splat(0.5), Spectrum::ZERO, 1.0)?
    ///     .with_emission(Rgb::from([0.25, 0.125, 0.0]))?;
    /// // Facing the light: E + R_d·cos 0° = 0.75 in red; facing away: E alone.
    /// assert_eq!(scene.shade(&lamp, Vec3::ZERO, Vec3::Z, Vec3::Z)[0], 0.75);
    /// assert_eq!(scene.shade(&lamp, Vec3::ZERO, -Vec3::Z, Vec3::Z)[1], 0.125);
    /// assert!(lamp.with_emission(Rgb::from([0.0, -1.0, 0.0])).is_err());
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn with_emission(self, emission: Spectrum<T, N>) -> Result<Self, Error> {
        let emission = check_spectrum(Field::MaterialEmission, emission)?;
        Ok(Self {
            emission,
            terms: self.terms.with_emission(!emission.is_zero()),
            ..self
        })
    }

    /// The same material with another specular lobe.
    #[must_use]
    pub const fn with_specular_model(self, model: Specular) -> Self {
        Self { model, ..self }
    }

    /// `R_{k,a}`.
    #[must_use]
    pub const fn ambient(&self) -> Spectrum<T, N> {
        self.ambient
    }
    /// `R_{k,d}`.
    #[must_use]
    pub const fn diffuse(&self) -> Spectrum<T, N> {
        self.diffuse
    }
    /// `R_{k,w}`.
    #[must_use]
    pub const fn specular(&self) -> Spectrum<T, N> {
        self.specular
    }
    /// `E`, the light the material emits itself (0 unless set).
    #[must_use]
    pub const fn emission(&self) -> Spectrum<T, N> {
        self.emission
    }
    /// `ν_k`.
    #[must_use]
    pub const fn shininess(&self) -> T {
        self.shininess
    }
    /// Which terms this material can contribute to.
    pub(crate) const fn terms(&self) -> Effects {
        self.terms
    }

    /// The specular lobe.
    #[must_use]
    pub const fn specular_model(&self) -> Specular {
        self.model
    }
}
