//! The evaluator: composes the terms, evaluating only the effects a scene calls for.
//!
//! Data flows one way: [`Scene`] and [`Material`] (validated) → [`Effects`] (which terms can
//! be non-zero, settled from the data) → a kernel compiled for exactly that set → per-band
//! intensities. A kernel is an instance of one generic function with the set as compile-time
//! constants, so a term that is off is not skipped at run time: its code is not there.

use crate::inv_sqrt::{ExactSqrt, InvSqrt};
use crate::lambert::cosine_factor;
use crate::light::Source;
use crate::power::{Exact, Power};
use crate::specular::{BlinnPhongLobe, Lobe, PhongLobe};
use crate::{Light, Material, Real, Scene, Spectrum, Specular, Vec3};

/// Which terms of the model an evaluation runs.
///
/// ```
/// use phong::{DiffuseOnly, EffectSet, Effects, Full};
/// assert_eq!(DiffuseOnly::EFFECTS, Effects { ambient: false, diffuse: true, specular: false, attenuation: false });
/// assert!(Full::EFFECTS.contains(DiffuseOnly::EFFECTS));
/// assert!(!DiffuseOnly::EFFECTS.contains(Effects::ALL));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Effects {
    /// 7.2.1: `I_a·R_a`.
    pub ambient: bool,
    /// 7.2.2: `max(0, n·r_l)·I_l·R_d`.
    pub diffuse: bool,
    /// 7.2.3: `S_l·I_l·R_w` (needs the eye vector, the mirror or half vector and the power).
    pub specular: bool,
    /// 7.2.4: `f_l(P)` for positional lights (needs the distance polynomial and a division).
    pub attenuation: bool,
}

impl Effects {
    /// Every term.
    pub const ALL: Self = Self {
        ambient: true,
        diffuse: true,
        specular: true,
        attenuation: true,
    };
    /// No term: the result is 0.
    pub const NONE: Self = Self {
        ambient: false,
        diffuse: false,
        specular: false,
        attenuation: false,
    };

    /// `true` when every term of `other` is also in `self`.
    #[must_use]
    pub const fn contains(self, other: Self) -> bool {
        (self.ambient || !other.ambient)
            && (self.diffuse || !other.diffuse)
            && (self.specular || !other.specular)
            && (self.attenuation || !other.attenuation)
    }
}

/// A set of terms fixed at compile time (see [`Terms`] and the aliases [`AmbientOnly`],
/// [`DiffuseOnly`], [`DiffuseSpecular`], [`Full`]), for [`Scene::shade_with`].
pub trait EffectSet {
    /// The terms.
    const EFFECTS: Effects;
}

/// The compile-time effect set with the given terms on.
///
/// ```
/// use phong::{EffectSet, Light, Material, Rgb, Scene, Spectrum, Terms, Vec3};
/// type AmbientDiffuse = Terms<true, true, false, false>;
/// let lights = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Rgb::splat(1.0)).unwrap()];
/// let scene = Scene::new(Rgb::splat(0.25), &lights).unwrap();
/// let m = Material::new(Rgb::splat(1.0), Rgb::splat(0.5), Spectrum::ZERO, 1.0).unwrap();
/// assert!(AmbientDiffuse::EFFECTS.contains(scene.effects(&m)));
/// let (p, n, eye) = (Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 0.0, 1.0));
/// assert_eq!(scene.shade_with::<AmbientDiffuse>(&m, p, n, eye), scene.shade(&m, p, n, eye));
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct Terms<
    const AMBIENT: bool,
    const DIFFUSE: bool,
    const SPECULAR: bool,
    const ATTENUATION: bool,
>;

impl<const A: bool, const D: bool, const S: bool, const F: bool> EffectSet for Terms<A, D, S, F> {
    const EFFECTS: Effects = Effects {
        ambient: A,
        diffuse: D,
        specular: S,
        attenuation: F,
    };
}

/// Ambient light only (7.2.1).
pub type AmbientOnly = Terms<true, false, false, false>;
/// Diffuse reflection only (7.2.2), unattenuated.
pub type DiffuseOnly = Terms<false, true, false, false>;
/// Diffuse and specular reflection (7.2.2, 7.2.3), unattenuated.
pub type DiffuseSpecular = Terms<false, true, true, false>;
/// Every term (7.2.1–7.2.4).
pub type Full = Terms<true, true, true, true>;

/// What a kernel reads: the scene and material data it needs, settled once per binding.
#[derive(Clone, Copy, Debug)]
struct Bound<'a, T: Real, const N: usize, P: Power<T>> {
    lights: &'a [Light<T, N>],
    /// `I_a·R_a` when the ambient term is on, else 0.
    ambient: Spectrum<T, N>,
    diffuse: Spectrum<T, N>,
    specular: Spectrum<T, N>,
    nu: P::Prepared,
}

impl<'a, T: Real, const N: usize, P: Power<T>> Bound<'a, T, N, P> {
    fn new(scene: &Scene<'a, T, N>, material: &Material<T, N>, effects: Effects) -> Self {
        Self {
            lights: scene.lights(),
            ambient: if effects.ambient {
                crate::ambient(scene.ambient(), material.ambient())
            } else {
                Spectrum::ZERO
            },
            diffuse: material.diffuse(),
            specular: material.specular(),
            nu: P::prepare(material.shininess()),
        }
    }
}

type Kernel<T, const N: usize, P> =
    fn(&Bound<'_, T, N, P>, Vec3<T>, Vec3<T>, Vec3<T>) -> Spectrum<T, N>;

/// A [`Material`] bound to a [`Scene`]: the effect set, the ambient product, the prepared power
/// and the kernel are settled once, so [`shade`](Self::shade) does per-point work only.
///
/// `P` is the power strategy ([`Exact`] by default), `R` the inverse square root used to
/// normalise directions ([`ExactSqrt`] by default).
///
/// ```
/// use phong::{Rgb, Attenuation, Effects, Light, Material, Scene, Spectrum, Vec3};
/// let lights = [Light::point(Vec3::new(0.0_f64, 0.0, 2.0), Rgb::splat(1.0), Attenuation::NONE).unwrap()];
/// let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
/// let m = Material::new(Spectrum::ZERO, Rgb::splat(0.8), Spectrum::ZERO, 1.0).unwrap();
/// let shader = scene.shader(&m);
/// assert_eq!(shader.effects(), Effects { diffuse: true, ..Effects::NONE });
/// assert_eq!(shader.shade(Vec3::ZERO, Vec3::Z, Vec3::Z)[0], 0.8);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Shader<'a, T: Real, const N: usize, P: Power<T> = Exact, R: InvSqrt<T> = ExactSqrt> {
    bound: Bound<'a, T, N, P>,
    kernel: Kernel<T, N, P>,
    effects: Effects,
    rsqrt: core::marker::PhantomData<R>,
}

impl<'a, T: Real, const N: usize, P: Power<T>, R: InvSqrt<T>> Shader<'a, T, N, P, R> {
    pub(crate) fn new(scene: &Scene<'a, T, N>, material: &Material<T, N>) -> Self {
        let effects = scene.effects(material);
        Self {
            bound: Bound::new(scene, material, effects),
            kernel: select::<T, N, P, R>(effects, material.specular_model()),
            effects,
            rsqrt: core::marker::PhantomData,
        }
    }

    /// The terms this shader evaluates.
    #[must_use]
    pub const fn effects(&self) -> Effects {
        self.effects
    }

    /// The light leaving `point` towards `eye`, per band; see [`Scene::shade`] for the
    /// contract.
    #[inline]
    #[must_use]
    pub fn shade(&self, point: Vec3<T>, normal: Vec3<T>, eye: Vec3<T>) -> Spectrum<T, N> {
        (self.kernel)(&self.bound, point, normal, eye)
    }
}

/// [`Scene::shade_with`]: the kernel for the compile-time set `E`, called directly.
#[inline]
pub(crate) fn shade_fixed<T: Real, const N: usize, E: EffectSet>(
    scene: &Scene<'_, T, N>,
    material: &Material<T, N>,
    point: Vec3<T>,
    normal: Vec3<T>,
    eye: Vec3<T>,
) -> Spectrum<T, N> {
    let bound = Bound::<T, N, Exact>::new(scene, material, E::EFFECTS);
    if E::EFFECTS.specular && material.specular_model() == Specular::BlinnPhong {
        kernel::<T, N, E, BlinnPhongLobe, Exact, ExactSqrt>(&bound, point, normal, eye)
    } else {
        kernel::<T, N, E, PhongLobe, Exact, ExactSqrt>(&bound, point, normal, eye)
    }
}

/// The kernel for a run-time effect set: one flag at a time, each turned into a constant.
fn select<T: Real, const N: usize, P: Power<T>, R: InvSqrt<T>>(
    e: Effects,
    m: Specular,
) -> Kernel<T, N, P> {
    if e.ambient {
        select_d::<T, N, P, R, true>(e, m)
    } else {
        select_d::<T, N, P, R, false>(e, m)
    }
}

fn select_d<T: Real, const N: usize, P: Power<T>, R: InvSqrt<T>, const A: bool>(
    e: Effects,
    m: Specular,
) -> Kernel<T, N, P> {
    if e.diffuse {
        select_s::<T, N, P, R, A, true>(e, m)
    } else {
        select_s::<T, N, P, R, A, false>(e, m)
    }
}

fn select_s<T: Real, const N: usize, P: Power<T>, R: InvSqrt<T>, const A: bool, const D: bool>(
    e: Effects,
    m: Specular,
) -> Kernel<T, N, P> {
    if e.specular {
        select_f::<T, N, P, R, A, D, true>(e, m)
    } else {
        select_f::<T, N, P, R, A, D, false>(e, m)
    }
}

fn select_f<
    T: Real,
    const N: usize,
    P: Power<T>,
    R: InvSqrt<T>,
    const A: bool,
    const D: bool,
    const S: bool,
>(
    e: Effects,
    m: Specular,
) -> Kernel<T, N, P> {
    if e.attenuation {
        select_lobe::<T, N, P, R, A, D, S, true>(m)
    } else {
        select_lobe::<T, N, P, R, A, D, S, false>(m)
    }
}

fn select_lobe<
    T: Real,
    const N: usize,
    P: Power<T>,
    R: InvSqrt<T>,
    const A: bool,
    const D: bool,
    const S: bool,
    const F: bool,
>(
    m: Specular,
) -> Kernel<T, N, P> {
    if S && m == Specular::BlinnPhong {
        kernel::<T, N, Terms<A, D, S, F>, BlinnPhongLobe, P, R>
    } else {
        kernel::<T, N, Terms<A, D, S, F>, PhongLobe, P, R>
    }
}

/// SPEC's total for the terms of `E`, with lobe `L` and power `P`.
///
/// Per band and light it adds `(I·R_d)·(f·λ) + (I·R_w)·(f·S)`. A term that is off contributes
/// exactly what the full formula gives for data that makes it zero (`x + 0·y = x`, `1·x = x`),
/// so results are bit-identical to evaluating every term.
#[inline]
fn kernel<T: Real, const N: usize, E: EffectSet, L: Lobe, P: Power<T>, R: InvSqrt<T>>(
    b: &Bound<'_, T, N, P>,
    point: Vec3<T>,
    normal: Vec3<T>,
    eye: Vec3<T>,
) -> Spectrum<T, N> {
    let fx = E::EFFECTS;
    let mut total = if fx.ambient {
        b.ambient
    } else {
        Spectrum::ZERO
    };
    if !(fx.diffuse || fx.specular) {
        return total;
    }
    let Some(n) = normal.try_normalize_with::<R>() else {
        return total; // SPEC decision 5: no normal, no diffuse, no specular
    };
    let to_eye = if fx.specular {
        point.direction_to_with::<R>(eye).map(|(v, _)| v)
    } else {
        None
    };
    for light in b.lights {
        let (r, f) = match *light.source() {
            Source::Directional { towards_light } => (towards_light, T::ONE),
            Source::Point {
                position,
                attenuation,
            } => {
                let Some((r, d)) = point.direction_to_with::<R>(position) else {
                    continue; // SPEC decision 5: a light at P contributes nothing
                };
                (
                    r,
                    if fx.attenuation {
                        attenuation.factor(d)
                    } else {
                        T::ONE
                    },
                )
            }
        };
        let n_dot_r = n.dot(r);
        // SPEC decision 1: a light behind or grazing gives neither diffuse nor specular light.
        // Diffuse needs no branch for it (the clamp gives 0, and adding 0 changes nothing),
        // which matters: about half the lights of a curved surface are behind it, at random,
        // and a mispredicted branch per light costs more than the diffuse term itself. With
        // a specular term the branch stays, as it skips the power.
        if fx.specular && !(n_dot_r > T::ZERO) {
            continue;
        }
        let lambert = cosine_factor(n_dot_r);
        let spec = match to_eye {
            Some(v) if fx.specular => {
                P::pow(&b.nu, L::base::<T, R>(n, r, v, n_dot_r, P::HIGHLIGHT))
            }
            _ => T::ZERO,
        };
        // The per-light factors, all in [0, 1] (or up to 1/c0 for OpenGL attenuation).
        let (w_diffuse, w_specular) = if fx.attenuation {
            (f * lambert, f * spec)
        } else {
            (lambert, spec)
        };
        let intensity = light.intensity();
        for band in 0..N {
            // I·R first: the two free-range values. Multiplying a factor ≤ 1 first could
            // round an intermediate into the subnormal range, where it has lost relative
            // accuracy, and a large R would then carry that loss into a normal result (a
            // fuzzer finding). Formed this way, an intermediate underflows only when the
            // result is that small too.
            let i = intensity[band];
            total[band] += match (fx.diffuse, fx.specular) {
                (true, true) => i * b.diffuse[band] * w_diffuse + i * b.specular[band] * w_specular,
                (true, false) => i * b.diffuse[band] * w_diffuse,
                (false, _) => i * b.specular[band] * w_specular,
            };
        }
    }
    total
}
