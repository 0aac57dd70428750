//! OpenGL's separate specular colour: a point's light as a primary and a secondary part.

use crate::{Real, Spectrum};

/// A point's light in two parts, as OpenGL's `GL_SEPARATE_SPECULAR_COLOR` light model gives it
/// (GL 2.1 §2.14.1, [decision 21](crate#decisions-where-the-lecture-is-silent)):
///
/// - `primary` = `E + I_a·R_a + Σ_l f_l·(a_l·R_a + I_l·R_d·max(0, n̂·r̂_l))` — emission,
///   ambient and diffuse light (the lecture's sections 1–2 with the attenuation of section 4);
/// - `secondary` = `Σ_l f_l·s_l·R_w·S_l` — the specular light (section 3), `s_l = I_l` for the
///   lecture's lights.
///
/// GL adds the secondary colour after texturing (its "colour sum", §3.9): a renderer
/// multiplies `primary` by a texture and then adds `secondary`, so that a highlight stays the
/// light's colour on a dark texel. [`sum`](Self::sum) adds them back;
/// [`saturate`](Self::saturate) clamps each part to `[0, 1]`, as GL clamps each colour.
///
/// Made by [`Shader::shade_separate`](crate::Shader::shade_separate) and
/// [`Shader::shade_separate_batch`](crate::Shader::shade_separate_batch), the same kernel as
/// [`Shader::shade`](crate::Shader::shade) summing the two parts apart.
///
/// **Accuracy.** Each part is within the precision table's `Shader::shade_separate` rows of
/// the exact part, per band against that band's bound `B` (decision 9;
/// [`precision`](crate::precision)). `sum()` is not bit-identical to `shade`: `shade` adds
/// each light's diffuse and specular products before adding them to the total, the parts add
/// them to two sums, so the two agree within their figures.
///
/// ```
/// use phong::{Light, Material, Rgb, Scene, Vec3};
/// let lights = [Light::directional(Vec3::new(0.0_f64, 0.0, 1.0), Rgb::splat(1.0))?];
/// let scene = Scene::new(Rgb::splat(0.1), &lights)?;
/// let m = Material::new(Rgb::splat(1.0), Rgb::from([0.5, 0.25, 0.0]), Rgb::splat(0.5), 10.0)?;
/// let parts = scene.shader(&m).shade_separate(Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 0.0, 3.0));
/// // Head-on: the cosine and the highlight are 1.
/// assert_eq!(parts.primary.0, [0.1 + 0.5, 0.1 + 0.25, 0.1]);
/// assert_eq!(parts.secondary.0, [0.5; 3]);
/// assert_eq!(parts.sum().0, [1.1, 0.85, 0.6]);
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Separate<T, const N: usize> {
    /// Emission, ambient and diffuse light (with the lights' ambient parts).
    pub primary: Spectrum<T, N>,
    /// Specular light.
    pub secondary: Spectrum<T, N>,
}

impl<T: Real, const N: usize> Separate<T, N> {
    /// No light.
    pub const ZERO: Self = Self {
        primary: Spectrum::ZERO,
        secondary: Spectrum::ZERO,
    };

    /// `primary + secondary` per band, rounded once per band: OpenGL's colour sum without
    /// a texture.
    ///
    /// ```
    /// use phong::{Separate, Spectrum};
    /// let parts = Separate { primary: Spectrum::from([0.25_f32, 1.0]), secondary: Spectrum::splat(0.5) };
    /// assert_eq!(parts.sum().0, [0.75, 1.5]);
    /// ```
    #[inline]
    #[must_use]
    pub fn sum(&self) -> Spectrum<T, N> {
        self.primary + self.secondary
    }

    /// Each part clamped to `[0, 1]` per band ([`Spectrum::saturate`]), as GL clamps the
    /// primary and the secondary colour where the caller asks for its output (decision 18).
    ///
    /// ```
    /// use phong::{Separate, Spectrum};
    /// let parts = Separate { primary: Spectrum::from([1.5_f32, 0.5]), secondary: Spectrum::from([0.25, 2.0]) };
    /// let gl = parts.saturate();
    /// assert_eq!((gl.primary.0, gl.secondary.0), ([1.0, 0.5], [0.25, 1.0]));
    /// ```
    #[inline]
    #[must_use]
    pub fn saturate(self) -> Self {
        Self {
            primary: self.primary.saturate(),
            secondary: self.secondary.saturate(),
        }
    }
}
