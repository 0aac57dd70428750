//! The reflection properties of an object `O_k`.

use crate::model::error::{Error, Field, check_coefficient, check_spectrum};
use crate::{Effects, Real, Spectrum, Specular};

/// The reflection coefficients `R_{k,a}`, `R_{k,d}`, `R_{k,w}` per band and the specular
/// exponent `ν_k` of one object, validated at construction.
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
    /// Which of the three coefficients have a non-zero band, settled in [`new`](Self::new) so
    /// that [`Scene::effects`](crate::Scene::effects) costs a few ANDs per call, not a scan of
    /// the spectra per shaded point.
    /// The terms its coefficients can make non-zero (never attenuation: that is the lights').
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
        };
        Ok(Self {
            ambient,
            diffuse,
            specular,
            shininess,
            model: Specular::Phong,
            terms,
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
