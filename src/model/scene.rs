//! A scene: its ambient light `I_a` and its light sources.

use crate::model::error::{Error, Field, Problem, check_spectrum, value_limit};
use crate::{Effects, Light, Material, Real, Spectrum};

/// The ambient light `I_a` of a scene and its lights, borrowed (no allocation), validated
/// once at construction.
///
/// Shading evaluates the model's total, per band:
///
/// `I(P) = E + I_a·R_a + Σ_l f_l(P) · I_l · ( R_d·max(0, n·r_l) + R_w·S_l )`
///
/// where a light with OpenGL's colours apart ([`Light::with_colors`], [decision
/// 20](crate#decisions-where-the-lecture-is-silent)) gives `f_l(P)·(a_l·R_a +
/// d_l·R_d·max(0, n·r_l) + s_l·R_w·S_l)` instead.
///
/// ```
/// use phong::{Rgb, Light, Material, Scene, Spectrum, Vec3};
/// let lights = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Rgb::splat(1.0)).unwrap()];
/// let scene = Scene::new(Rgb::splat(0.1), &lights).unwrap();
/// let matte = Material::new(Rgb::splat(1.0), Rgb::splat(0.5), Spectrum::ZERO, 1.0).unwrap();
/// let lit = scene.shade(&matte, Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 0.0, 5.0));
/// assert_eq!(<[f32; 3]>::from(lit), [0.6; 3]);             // 0.1·1 + 1·1·(0.5·1)
/// let back = scene.shade(&matte, Vec3::ZERO, -Vec3::Z, Vec3::new(0.0, 0.0, 5.0));
/// assert_eq!(<[f32; 3]>::from(back), [0.1; 3]);            // ambient only
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Scene<'a, T, const N: usize> {
    ambient: Spectrum<T, N>,
    lights: &'a [Light<T, N>],
    /// The terms the scene's light can make non-zero: `ambient` where some ambient band is
    /// non-zero, `diffuse` where some light's intensity has a non-zero band, `specular` where
    /// some light's specular intensity does, `light_ambient` where some light's ambient part
    /// does, `attenuation`
    /// where some emitting point light has an attenuation that is not identically 1, `spot`
    /// where some emitting light has a cone.
    terms: Effects,
}

impl<'a, T: Real, const N: usize> Scene<'a, T, N> {
    /// A scene with ambient intensity `ambient` (`I_a`) and the lights `lights`.
    ///
    /// # Errors
    /// An ambient band that is NaN, ±∞, negative or above [`value_limit`]; a band where
    /// `I_a + Σ_l max(f_l)·I_l` (the most light that can arrive; with a light's colours
    /// apart its `max(d_l, s_l) + a_l` in place of `I_l`) exceeds [`value_limit`]:
    /// [`Field::SceneLights`](crate::Field::SceneLights), `index()` the band and `light()` the
    /// index of the light whose addition took the sum over the limit.
    ///
    /// ```
    /// use phong::{Field, Light, Mono, Scene, Vec3, value_limit};
    /// let big = Mono::splat(0.75 * value_limit::<f32>());
    /// let lights = [Light::directional(Vec3::Z, big)?, Light::directional(Vec3::X, big)?];
    /// let e = Scene::new(Mono::splat(0.0), &lights).unwrap_err();
    /// assert_eq!((e.field(), e.index(), e.light()), (Field::SceneLights, Some(0), Some(1)));
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn new(ambient: Spectrum<T, N>, lights: &'a [Light<T, N>]) -> Result<Self, Error> {
        let ambient = check_spectrum(Field::SceneAmbient, ambient)?;
        for band in 0..N {
            // The running sum, so that the error can name the light that took it over.
            let mut total = ambient[band];
            for (l, light) in lights.iter().enumerate() {
                total += light.max_factor() * light.peak(band);
                if !(total <= value_limit()) {
                    let limit = value_limit::<T>().to_f64();
                    return Err(Error::new(
                        Field::SceneLights,
                        Some(band),
                        total.to_f64(),
                        Problem::TooLarge { limit },
                    )
                    .of_light(l));
                }
            }
        }
        // What the emitting lights call for, in one pass, as bits of one integer (five
        // `bool`s are cleared by a `memclr` call on a Cortex-M0, which pulls in the routine).
        const D: u8 = 1;
        const S: u8 = 2;
        const A: u8 = 4;
        const F: u8 = 8;
        const C: u8 = 16;
        let flag = |on: bool, bit: u8| u8::from(on) * bit;
        let mut seen = 0u8;
        for light in lights {
            // Each colour tested once; a dark light (all three 0) calls for nothing.
            let colours = flag(!light.intensity().is_zero(), D)
                | flag(!light.specular_intensity().is_zero(), S)
                | flag(!light.ambient_intensity().is_zero(), A);
            if colours != 0 {
                seen |= colours | flag(light.attenuates(), F) | flag(light.cone().is_some(), C);
            }
        }
        Ok(Self {
            ambient,
            lights,
            terms: Effects {
                ambient: !ambient.is_zero(),
                diffuse: seen & D != 0,
                specular: seen & S != 0,
                attenuation: seen & F != 0,
                emission: false,
                spot: seen & C != 0,
                light_ambient: seen & A != 0,
            },
        })
    }

    /// `I_a`, per band.
    #[must_use]
    pub const fn ambient(&self) -> Spectrum<T, N> {
        self.ambient
    }

    /// The lights.
    #[must_use]
    pub const fn lights(&self) -> &'a [Light<T, N>] {
        self.lights
    }

    /// The terms that can be non-zero for `material` in this scene (settled from the data,
    /// not per point).
    #[must_use]
    pub fn effects(&self, material: &Material<T, N>) -> Effects {
        reachable(self.terms, material.terms())
    }

    /// The terms the scene's light can make non-zero (before any material).
    pub(crate) const fn light_terms(&self) -> Effects {
        self.terms
    }
}

/// The terms that can be non-zero where the scene's light makes the terms `s` non-zero and a
/// material's coefficients the terms `m`: a term needs both (the lights' ambient parts the
/// material's `R_a`, decision 20), attenuation and cones need a lit term or a light's ambient
/// part, emission only the material.
#[inline(always)]
pub(crate) fn reachable(s: Effects, m: Effects) -> Effects {
    // `&` and `|`, not `&&` and `||`: straight-line code (the firmware's `scene.shade` binds
    // per LED).
    let (diffuse, specular) = (s.diffuse & m.diffuse, s.specular & m.specular);
    let light_ambient = s.light_ambient & m.ambient;
    let lit = diffuse | specular | light_ambient;
    Effects {
        ambient: s.ambient & m.ambient,
        diffuse,
        specular,
        attenuation: s.attenuation & lit,
        emission: m.emission,
        spot: s.spot & lit,
        light_ambient,
    }
}
