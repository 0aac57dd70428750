//! Light sums: the light that reaches a point, summed over the lights per band, for
//! coefficients that vary per pixel (textures, a G-buffer's material channels).

use crate::model::error::{Field, check_spectrum};
use crate::{Error, Material, Real, Spectrum};

/// The light that reaches a point, per band, summed over the scene's lights: what a
/// material's coefficients multiply (deferred shading, textured surfaces).
///
/// With `r̂_l`, `f_l` and `S_l` as in the model (lecture sections 1–4):
///
/// - `ambient` = `A = I_a` (plus `Σ_l f_l·a_l`, the lights' ambient parts, where lights have
///   OpenGL's colours apart: [decision 20](crate#decisions-where-the-lecture-is-silent));
/// - `diffuse` = `D = Σ_l f_l·I_l·max(0, n̂·r̂_l)` (the cosine factor capped at 1, as Lambert's);
/// - `specular` = `S = Σ_l f_l·I_l·S_l`, `S_l` the lobe of the binding's material (its ν and
///   [`Specular`](crate::Specular) model; 0 where the light is behind the surface), with a
///   light's specular intensity `s_l` in place of `I_l` where its colours are apart.
///
/// [`apply`](Self::apply) then gives `E + R_a·A + R_d·D + R_w·S` for a point's
/// [`Coefficients`]: the model's total for those coefficients. Made by
/// [`Shader::light_sums`](crate::Shader::light_sums) and
/// [`Shader::light_sums_batch`](crate::Shader::light_sums_batch).
///
/// **Accuracy.** Each sum is within the precision table's `LightSums` rows of the exact sums
/// (per band, against `Σ_l f_l·I_l`), and `apply` within its `LightSums::apply` rows of the
/// exact model (against decision 9's bound `B`; [`precision`](crate::precision)). It is
/// not bit-identical to [`Shader::shade`](crate::Shader::shade), which multiplies each light by
/// `I_l·R` before summing: the two agree within the sum of their figures.
///
/// ```
/// use phong::{Coefficients, Light, Material, Rgb, Scene, Vec3};
/// let lights = [Light::directional(Vec3::new(0.0_f64, 0.0, 1.0), Rgb::splat(2.0))?];
/// let scene = Scene::new(Rgb::splat(0.1), &lights)?;
/// let m = Material::new(Rgb::splat(1.0), Rgb::splat(1.0), Rgb::splat(1.0), 10.0)?;
/// let sums = scene.shader(&m).light_sums(Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 0.0, 3.0));
/// assert_eq!((sums.ambient[0], sums.diffuse[0], sums.specular[0]), (0.1, 2.0, 2.0));
/// // A texel's coefficients: E + R_a·A + R_d·D + R_w·S.
/// let texel = Coefficients::new(Rgb::splat(0.0), Rgb::splat(0.5), Rgb::from([0.8, 0.4, 0.2]), Rgb::splat(0.25))?;
/// assert_eq!(sums.apply(&texel).0, [0.05 + 1.6 + 0.5, 0.05 + 0.8 + 0.5, 0.05 + 0.4 + 0.5]);
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSums<T, const N: usize> {
    /// `A = I_a + Σ_l f_l·a_l` (0 where the binding's terms leave the ambient term out;
    /// `I_a` for the lecture's lights).
    pub ambient: Spectrum<T, N>,
    /// `D = Σ_l f_l·I_l·max(0, n̂·r̂_l)`.
    pub diffuse: Spectrum<T, N>,
    /// `S = Σ_l f_l·I_l·S_l`.
    pub specular: Spectrum<T, N>,
}

impl<T: Real, const N: usize> LightSums<T, N> {
    /// No light.
    pub const ZERO: Self = Self {
        ambient: Spectrum::ZERO,
        diffuse: Spectrum::ZERO,
        specular: Spectrum::ZERO,
    };

    /// `E + R_a·A + R_d·D + R_w·S` per band, summed in that order: the model's total for the
    /// coefficients `c` (within the precision table's `LightSums::apply` figure of the exact
    /// total). For coefficients that passed [`Coefficients::new`] and sums of a binding of
    /// finite geometry the result is finite and `≥ 0`; for [`Coefficients::trusted`] ones
    /// it is that arithmetic on whatever they hold (never a panic).
    #[inline]
    #[must_use]
    pub fn apply(&self, c: &Coefficients<T, N>) -> Spectrum<T, N> {
        let mut out = c.emission;
        for band in 0..N {
            out[band] = out[band]
                + c.ambient[band] * self.ambient[band]
                + c.diffuse[band] * self.diffuse[band]
                + c.specular[band] * self.specular[band];
        }
        out
    }

    /// [`apply`](Self::apply) for every point of a buffer: `out[i] =
    /// sums[i].apply(&coefficients[i])`, a plain loop that the compiler vectorises.
    ///
    /// # Errors
    /// The three slices differ in length: [`Problem::LengthMismatch`](crate::Problem::LengthMismatch) (`points` is the sums'
    /// length, `normals` the coefficients'); `out` is then left untouched.
    ///
    /// ```
    /// use phong::{Coefficients, LightSums, Rgb, Spectrum};
    /// let sums = [LightSums { ambient: Rgb::splat(1.0), diffuse: Rgb::splat(2.0), specular: Rgb::splat(4.0) }; 3];
    /// let texels = [Coefficients::trusted(Rgb::splat(0.0), Rgb::splat(0.5), Rgb::splat(0.25), Rgb::splat(0.125)); 3];
    /// let mut out = [Spectrum::ZERO; 3];
    /// LightSums::apply_batch(&sums, &texels, &mut out)?;
    /// assert_eq!(out[2].0, [1.5; 3]);
    /// assert!(LightSums::apply_batch(&sums[..2], &texels, &mut out).is_err());
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn apply_batch(
        sums: &[Self],
        coefficients: &[Coefficients<T, N>],
        out: &mut [Spectrum<T, N>],
    ) -> Result<(), Error> {
        super::shader::same_lengths(sums.len(), coefficients.len(), out.len())?;
        for ((o, s), c) in out.iter_mut().zip(sums).zip(coefficients) {
            *o = s.apply(c);
        }
        Ok(())
    }
}

/// A point's coefficients: emission `E`, `R_a`, `R_d`, `R_w` per band (a texel of a
/// material's maps, or a G-buffer's material channels), for [`LightSums::apply`].
///
/// [`new`](Self::new) checks them as [`Material::new`] checks a material's (each finite, not
/// negative, at most [`value_limit`](crate::value_limit), and `R_d + R_w` too; the emission
/// likewise), for values from untrusted input. [`trusted`](Self::trusted) checks nothing, for
/// values that are in range by construction (decoded from 8- or 16-bit texels and scaled by a
/// validated material's coefficients): no validation per pixel.
///
/// ```
/// use phong::{Coefficients, Field, Rgb};
/// assert!(Coefficients::new(Rgb::splat(0.0), Rgb::splat(0.1), Rgb::splat(0.5), Rgb::splat(0.5)).is_ok());
/// let e = Coefficients::<f32, 3>::new(Rgb::splat(-1.0), Rgb::splat(0.1), Rgb::splat(0.5), Rgb::splat(0.5)).unwrap_err();
/// assert_eq!(e.field(), Field::MaterialEmission);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients<T, const N: usize> {
    /// `E`: light the point emits (MTL's `Ke`), added as it is.
    pub emission: Spectrum<T, N>,
    /// `R_a`.
    pub ambient: Spectrum<T, N>,
    /// `R_d`.
    pub diffuse: Spectrum<T, N>,
    /// `R_w`.
    pub specular: Spectrum<T, N>,
}

impl<T: Real, const N: usize> Coefficients<T, N> {
    /// Checked coefficients.
    ///
    /// # Errors
    /// A value that [`Material::new`] or [`Material::with_emission`] would reject, naming the
    /// material's field and the band (the emission is checked first).
    pub fn new(
        emission: Spectrum<T, N>,
        ambient: Spectrum<T, N>,
        diffuse: Spectrum<T, N>,
        specular: Spectrum<T, N>,
    ) -> Result<Self, Error> {
        let emission = check_spectrum(Field::MaterialEmission, emission)?;
        let m = Material::new(ambient, diffuse, specular, T::ONE)?;
        Ok(Self {
            emission,
            ..Self::of(&m)
        })
    }

    /// Coefficients as given, unchecked: the caller promises what [`new`](Self::new) checks.
    /// Values that break the promise give whatever the arithmetic gives (possibly NaN or ∞),
    /// never a panic.
    #[must_use]
    pub const fn trusted(
        emission: Spectrum<T, N>,
        ambient: Spectrum<T, N>,
        diffuse: Spectrum<T, N>,
        specular: Spectrum<T, N>,
    ) -> Self {
        Self {
            emission,
            ambient,
            diffuse,
            specular,
        }
    }

    /// A material's coefficients, its emission included (then `apply` is the model that
    /// [`Scene::shade`](crate::Scene::shade) evaluates, within the precision table's figures).
    #[must_use]
    pub fn of(material: &Material<T, N>) -> Self {
        Self::trusted(
            material.emission(),
            material.ambient(),
            material.diffuse(),
            material.specular(),
        )
    }
}
