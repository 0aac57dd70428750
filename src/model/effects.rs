//! Which terms of the model run: the run-time set [`Effects`] and the compile-time sets
//! ([`EffectSet`], [`Terms`] and its aliases).

/// Which terms of the model an evaluation runs.
///
/// ```
/// use phong::{DiffuseOnly, EffectSet, Effects, Full};
/// assert_eq!(DiffuseOnly::EFFECTS, Effects::NONE.with_diffuse(true));
/// assert!(DiffuseOnly::EFFECTS.diffuse && !DiffuseOnly::EFFECTS.ambient);
/// assert!(Full::EFFECTS.contains(DiffuseOnly::EFFECTS));
/// assert!(!DiffuseOnly::EFFECTS.contains(Effects::ALL));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct Effects {
    /// 7.2.1: `I_a·R_a`.
    pub ambient: bool,
    /// 7.2.2: `max(0, n·r_l)·I_l·R_d`.
    pub diffuse: bool,
    /// 7.2.3: `S_l·I_l·R_w` (needs the eye vector, the mirror or half vector and the power).
    pub specular: bool,
    /// 7.2.4: `f_l(P)` for positional lights (needs the distance polynomial and a division),
    /// with glTF's range window where a light has a range (decision 17).
    pub attenuation: bool,
    /// The material's emission `E` (OpenGL's `e_cm`, MTL's `Ke`; [decision 15](crate#decisions-where-the-lecture-is-silent)): light the
    /// surface gives off itself, added unchanged. A constant per binding, like the ambient
    /// product: it costs nothing per point.
    #[cfg_attr(feature = "serde", serde(default))]
    pub emission: bool,
    /// Spot lights' cones ([decision 16](crate#decisions-where-the-lecture-is-silent)): a
    /// light's spot factor `spot(c)` multiplies its `f_l`. Without it every cone is ignored
    /// (`spot = 1`); with it and without [`attenuation`](Self::attenuation), `f_l = spot(c)`.
    #[cfg_attr(feature = "serde", serde(default))]
    pub spot: bool,
    /// The lights' ambient parts `Σ f_l·a_l·R_a` (OpenGL's `a_cl` of a light with its colours
    /// apart, [decision 20](crate#decisions-where-the-lecture-is-silent)): attenuated and
    /// spotted like the light's other terms, with no cosine. A binding whose lights have none
    /// computes nothing for them.
    #[cfg_attr(feature = "serde", serde(default))]
    pub light_ambient: bool,
}

impl Effects {
    /// Every term.
    pub const ALL: Self = Self {
        ambient: true,
        diffuse: true,
        specular: true,
        attenuation: true,
        emission: true,
        spot: true,
        light_ambient: true,
    };
    /// No term: the result is 0.
    pub const NONE: Self = Self {
        ambient: false,
        diffuse: false,
        specular: false,
        attenuation: false,
        emission: false,
        spot: false,
        light_ambient: false,
    };

    /// `self` with the ambient term on or off (the struct is `#[non_exhaustive]`, so that a new
    /// term is not a breaking change: build a set from [`NONE`](Self::NONE) or
    /// [`ALL`](Self::ALL) with these).
    ///
    /// ```
    /// use phong::{DiffuseOnly, EffectSet, Effects};
    /// assert_eq!(Effects::NONE.with_diffuse(true), DiffuseOnly::EFFECTS);
    /// assert!(!Effects::ALL.with_specular(false).specular);
    /// ```
    #[must_use]
    pub const fn with_ambient(self, on: bool) -> Self {
        Self {
            ambient: on,
            ..self
        }
    }

    /// `self` with the diffuse term on or off.
    #[must_use]
    pub const fn with_diffuse(self, on: bool) -> Self {
        Self {
            diffuse: on,
            ..self
        }
    }

    /// `self` with the specular term on or off.
    #[must_use]
    pub const fn with_specular(self, on: bool) -> Self {
        Self {
            specular: on,
            ..self
        }
    }

    /// `self` with distance attenuation on or off.
    #[must_use]
    pub const fn with_attenuation(self, on: bool) -> Self {
        Self {
            attenuation: on,
            ..self
        }
    }

    /// `self` with the material's emission on or off.
    #[must_use]
    pub const fn with_emission(self, on: bool) -> Self {
        Self {
            emission: on,
            ..self
        }
    }

    /// `self` with spot lights' cones on or off.
    #[must_use]
    pub const fn with_spot(self, on: bool) -> Self {
        Self { spot: on, ..self }
    }

    /// `self` with the lights' ambient parts on or off.
    #[must_use]
    pub const fn with_light_ambient(self, on: bool) -> Self {
        Self {
            light_ambient: on,
            ..self
        }
    }

    /// `true` when every term of `other` is also in `self`.
    #[must_use]
    pub const fn contains(self, other: Self) -> bool {
        (self.ambient || !other.ambient)
            && (self.diffuse || !other.diffuse)
            && (self.specular || !other.specular)
            && (self.attenuation || !other.attenuation)
            && (self.emission || !other.emission)
            && (self.spot || !other.spot)
            && (self.light_ambient || !other.light_ambient)
    }
}

/// A set of terms fixed at compile time (see [`Terms`] and the aliases [`AmbientOnly`],
/// [`DiffuseOnly`], [`DiffuseSpecular`], [`Full`]), for [`Shader::effects`](crate::Shader::effects).
pub trait EffectSet {
    /// The terms.
    const EFFECTS: Effects;
}

/// The compile-time effect set with the given terms on: the lecture's four in its order,
/// then the material's emission, spot lights' cones and the lights' ambient parts (each off
/// unless named, so that a set written before it existed keeps its meaning).
///
/// ```
/// use phong::{EffectSet, Light, Material, Rgb, Scene, Spectrum, Terms, Vec3};
/// type AmbientDiffuse = Terms<true, true, false, false>;
/// let lights = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Rgb::splat(1.0)).unwrap()];
/// let scene = Scene::new(Rgb::splat(0.25), &lights).unwrap();
/// let m = Material::new(Rgb::splat(1.0), Rgb::splat(0.5), Spectrum::ZERO, 1.0).unwrap();
/// assert!(AmbientDiffuse::EFFECTS.contains(scene.effects(&m)));
/// let (p, n, eye) = (Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 0.0, 1.0));
/// let fixed = scene.shader(&m).effects::<AmbientDiffuse>();
/// assert_eq!(fixed.shade(p, n, eye), scene.shade(&m, p, n, eye));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Terms<
    const AMBIENT: bool,
    const DIFFUSE: bool,
    const SPECULAR: bool,
    const ATTENUATION: bool,
    const EMISSION: bool = false,
    const SPOT: bool = false,
    const LIGHT_AMBIENT: bool = false,
>;

impl<
    const A: bool,
    const D: bool,
    const S: bool,
    const F: bool,
    const M: bool,
    const C: bool,
    const LA: bool,
> EffectSet for Terms<A, D, S, F, M, C, LA>
{
    const EFFECTS: Effects = Effects {
        ambient: A,
        diffuse: D,
        specular: S,
        attenuation: F,
        emission: M,
        spot: C,
        light_ambient: LA,
    };
}

/// Ambient light only (7.2.1).
pub type AmbientOnly = Terms<true, false, false, false>;
/// Diffuse reflection only (7.2.2), unattenuated.
pub type DiffuseOnly = Terms<false, true, false, false>;
/// Diffuse and specular reflection (7.2.2, 7.2.3), unattenuated.
pub type DiffuseSpecular = Terms<false, true, true, false>;
/// Every term (7.2.1–7.2.4, the material's emission, spot lights' cones and the lights'
/// ambient parts).
pub type Full = Terms<true, true, true, true, true, true, true>;
