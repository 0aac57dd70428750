//! The evaluator: composes the terms, evaluating only the effects a scene calls for.
//!
//! Data flows one way: [`Scene`] and [`Material`] (validated) → [`Effects`] (which terms can
//! be non-zero, settled from the data, or fixed as a type) → a kernel compiled for exactly
//! that set → per-band intensities. A kernel is an instance of one generic function with the
//! set as compile-time constants, so a term that is off is not skipped at run time: its code
//! is not there.
//!
//! One kernel serves one point and many: it is written over `L` lanes (arrays of `L` points)
//! as straight-line code, every case split a select, so that for a block of 64 points
//! the compiler turns each step into packed instructions, and for `L = 1` it is the per-point
//! shader. The
//! arithmetic of a lane does not depend on `L`, so [`Shader::shade_batch`] gives the bits of
//! [`Shader::shade`]. Rare inputs that need the overflow- and underflow-safe slow paths
//! (huge or tiny lengths, non-finite geometry) are detected per lane and redone by the same
//! kernel in its robust form, for one point.

use crate::error::{Error, Field, Problem};
use crate::lambert::cosine_factor;
use crate::light::Source;
use crate::normalizer::{ExactSqrt, Normalizer};
use crate::power::{Exact, Power};
use crate::specular::{BlinnPhongLobe, Lobe, PhongLobe};
use crate::{Light, Material, Real, Scene, Spectrum, Specular, Vec3};
use core::marker::PhantomData;

/// Which terms of the model an evaluation runs.
///
/// ```
/// use phong::{DiffuseOnly, EffectSet, Effects, Full};
/// assert_eq!(DiffuseOnly::EFFECTS, Effects { ambient: false, diffuse: true, specular: false, attenuation: false });
/// assert!(Full::EFFECTS.contains(DiffuseOnly::EFFECTS));
/// assert!(!DiffuseOnly::EFFECTS.contains(Effects::ALL));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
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
/// [`DiffuseOnly`], [`DiffuseSpecular`], [`Full`]), for [`Shader::effects`].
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
/// let fixed = scene.shader(&m).effects::<AmbientDiffuse>();
/// assert_eq!(fixed.shade(p, n, eye), scene.shade(&m, p, n, eye));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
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

/// How a [`Shader`] chooses the terms it evaluates: from the data ([`FromData`], the
/// default) or fixed at compile time (any [`EffectSet`]: [`Terms`], [`Full`], [`DiffuseOnly`],
/// …), chosen with [`Shader::effects`].
///
/// Implemented for [`FromData`] and every [`EffectSet`] (so for every [`Terms`]); its hidden
/// methods name crate-private types, so it cannot be implemented elsewhere.
pub trait Selection {
    /// The terms evaluated when the data can make `data` non-zero.
    fn terms(data: Effects) -> Effects;
    /// The kernel to run, settled once per binding.
    #[doc(hidden)]
    fn plan(data: Effects, model: Specular) -> Plan;
    /// Runs `call` with the kernel's compile-time parameters for `plan`.
    #[doc(hidden)]
    fn run<C: Call>(plan: Plan, call: C) -> C::Output;
}

/// The default [`Selection`]: the terms are settled from the scene's and the material's data
/// ([`Scene::effects`]), once per binding, and the kernel compiled for them runs. The results
/// are bit-identical to evaluating every term.
///
/// The choice is made among six kernels: no light term (ambient only), or Lambert with no
/// specular term, Phong or Blinn–Phong, each with or without attenuation. The ambient product
/// and the diffuse term cost nothing to leave on (a constant, and one product per band next to
/// the specular one), so they are not kernel dimensions.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct FromData;

/// Which kernel a binding runs (crate-internal; public in a private module).
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Plan {
    /// No light term.
    Unlit,
    /// Light terms: the specular lobe, if any, and whether attenuation is evaluated.
    Lit {
        /// `None`: no specular term.
        specular: Option<Specular>,
        /// Distance attenuation on.
        attenuation: bool,
    },
}

/// A kernel invocation, generic over the compile-time parameters (crate-internal).
#[doc(hidden)]
pub trait Call {
    /// What the kernel returns.
    type Output;
    /// Runs the kernel for the terms `E` and the lobe `L`.
    fn call<E: EffectSet, L: Lobe>(self) -> Self::Output;
}

impl Selection for FromData {
    #[inline]
    fn terms(data: Effects) -> Effects {
        data
    }

    fn plan(data: Effects, model: Specular) -> Plan {
        if data.diffuse || data.specular {
            Plan::Lit {
                specular: data.specular.then_some(model),
                attenuation: data.attenuation,
            }
        } else {
            Plan::Unlit
        }
    }

    #[inline(always)]
    fn run<C: Call>(plan: Plan, call: C) -> C::Output {
        /// The lit kernel with specular term `S`, lobe `L` and attenuation as the plan says.
        #[inline(always)]
        fn lit<C: Call, const S: bool, L: Lobe>(attenuation: bool, call: C) -> C::Output {
            if attenuation {
                call.call::<Terms<true, true, S, true>, L>()
            } else {
                call.call::<Terms<true, true, S, false>, L>()
            }
        }
        match plan {
            Plan::Unlit => call.call::<AmbientOnly, PhongLobe>(),
            Plan::Lit {
                specular,
                attenuation,
            } => match specular {
                None => lit::<C, false, PhongLobe>(attenuation, call),
                Some(Specular::Phong) => lit::<C, true, PhongLobe>(attenuation, call),
                Some(Specular::BlinnPhong) => lit::<C, true, BlinnPhongLobe>(attenuation, call),
            },
        }
    }
}

impl<E: EffectSet> Selection for E {
    #[inline]
    fn terms(_data: Effects) -> Effects {
        Self::EFFECTS
    }

    fn plan(_data: Effects, model: Specular) -> Plan {
        Plan::Lit {
            specular: Self::EFFECTS.specular.then_some(model),
            attenuation: Self::EFFECTS.attenuation,
        }
    }

    #[inline(always)]
    fn run<C: Call>(plan: Plan, call: C) -> C::Output {
        let blinn = matches!(
            plan,
            Plan::Lit {
                specular: Some(Specular::BlinnPhong),
                ..
            }
        );
        if Self::EFFECTS.specular && blinn {
            call.call::<Self, BlinnPhongLobe>()
        } else {
            call.call::<Self, PhongLobe>()
        }
    }
}

/// What a kernel reads: the scene and material data it needs, settled once per binding.
#[derive(Debug)]
pub(crate) struct Bound<'a, T: Real, const N: usize, P: Power<T>> {
    pub(crate) lights: &'a [Light<T, N>],
    /// `I_a·R_a` (0 where the data has no ambient term).
    pub(crate) ambient: Spectrum<T, N>,
    pub(crate) diffuse: Spectrum<T, N>,
    pub(crate) specular: Spectrum<T, N>,
    pub(crate) shininess: T,
    pub(crate) model: Specular,
    /// The terms the data can make non-zero.
    data: Effects,
    nu: P::Prepared,
}

impl<T: Real, const N: usize, P: Power<T>> Clone for Bound<'_, T, N, P> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T: Real, const N: usize, P: Power<T>> Copy for Bound<'_, T, N, P> {}

impl<'a, T: Real, const N: usize, P: Power<T>> Bound<'a, T, N, P> {
    /// The same binding with the power strategy `Q` (prepared anew).
    fn with_power<Q: Power<T>>(&self) -> Bound<'a, T, N, Q> {
        Bound {
            lights: self.lights,
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular,
            shininess: self.shininess,
            model: self.model,
            data: self.data,
            nu: Q::prepare(self.shininess),
        }
    }
}

/// A [`Material`] bound to a [`Scene`], with every knob of the evaluation chosen by type:
/// [`shade`](Self::shade) shades one point, [`shade_batch`](Self::shade_batch) a buffer of
/// them with the same bits.
///
/// [`Scene::shader`] binds with the defaults, and type-changing builder methods choose each
/// knob independently, in any order:
///
/// - [`power::<P>()`](Self::power): how `t^ν` is computed ([`Exact`] by default; [`FastPow`](crate::FastPow),
///   [`IntegerPower`](crate::IntegerPower), [`Table`](crate::Table), [`Schlick`](crate::Schlick),
///   [`Powf`](crate::Powf), [`Naive`](crate::Naive));
/// - [`normalizer::<R>()`](Self::normalizer): how directions are normalised ([`ExactSqrt`] by
///   default, [`FastInvSqrt`](crate::FastInvSqrt));
/// - [`effects::<E>()`](Self::effects): which terms run — [`FromData`] by default (settled from
///   the data, bit-identical to every term), or a compile-time [`EffectSet`] such as
///   [`DiffuseOnly`]: then the kernel is called directly (no dispatch) and the terms outside
///   `E` are not compiled in, which is what firmware wants.
///
/// The effect set, the ambient product, the prepared power and the kernel are settled once,
/// here, so shading does per-point work only. A `Shader` is `Copy` and borrows the scene's
/// lights.
///
/// ```
/// use phong::{Attenuation, DiffuseOnly, Effects, FastInvSqrt, FastPow, Light, Material, Rgb, Scene, Spectrum, Vec3};
/// let lights = [Light::point(Vec3::new(0.0_f64, 0.0, 2.0), Rgb::splat(1.0), Attenuation::NONE).unwrap()];
/// let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
/// let m = Material::new(Spectrum::ZERO, Rgb::splat(0.8), Spectrum::ZERO, 1.0).unwrap();
/// let shader = scene.shader(&m);
/// assert_eq!(shader.terms(), Effects { diffuse: true, ..Effects::NONE });
/// assert_eq!(shader.shade(Vec3::ZERO, Vec3::Z, Vec3::Z)[0], 0.8);
/// // Every knob, in any order; the result here is the same.
/// let tuned = shader.effects::<DiffuseOnly>().power::<FastPow>().normalizer::<FastInvSqrt>();
/// assert!((tuned.shade(Vec3::ZERO, Vec3::Z, Vec3::Z)[0] - 0.8).abs() < 1e-9);
/// ```
#[derive(Debug)]
pub struct Shader<
    'a,
    T: Real,
    const N: usize,
    P: Power<T> = Exact,
    R: Normalizer<T> = ExactSqrt,
    E: Selection = FromData,
> {
    pub(crate) bound: Bound<'a, T, N, P>,
    plan: Plan,
    knobs: PhantomData<(R, E)>,
}

// `Copy` whatever the knobs: they are types only (`PhantomData`).
impl<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection> Clone
    for Shader<'_, T, N, P, R, E>
{
    fn clone(&self) -> Self {
        *self
    }
}

impl<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection> Copy
    for Shader<'_, T, N, P, R, E>
{
}

impl<'a, T: Real, const N: usize> Shader<'a, T, N> {
    pub(crate) fn new(scene: &Scene<'a, T, N>, material: &Material<T, N>) -> Self {
        let data = scene.effects(material);
        let model = material.specular_model();
        Self {
            bound: Bound {
                lights: scene.lights(),
                ambient: crate::ambient(scene.ambient(), material.ambient()),
                diffuse: material.diffuse(),
                specular: material.specular(),
                shininess: material.shininess(),
                model,
                data,
                nu: Exact::prepare(material.shininess()),
            },
            plan: FromData::plan(data, model),
            knobs: PhantomData,
        }
    }
}

impl<'a, T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>
    Shader<'a, T, N, P, R, E>
{
    /// The same binding with the power strategy `Q` for `t^ν` (the exponent is prepared for
    /// `Q` here, once).
    #[must_use]
    pub fn power<Q: Power<T>>(self) -> Shader<'a, T, N, Q, R, E> {
        Shader {
            bound: self.bound.with_power::<Q>(),
            plan: self.plan,
            knobs: PhantomData,
        }
    }

    /// The same binding with the normalisation strategy `Q` (for example
    /// [`FastInvSqrt`](crate::FastInvSqrt)).
    #[must_use]
    pub fn normalizer<Q: Normalizer<T>>(self) -> Shader<'a, T, N, P, Q, E> {
        Shader {
            bound: self.bound,
            plan: self.plan,
            knobs: PhantomData,
        }
    }

    /// The same binding evaluating the terms chosen by `F`: a compile-time [`EffectSet`]
    /// (for example [`DiffuseOnly`]) or [`FromData`] again.
    ///
    /// With a compile-time set, the terms outside it are left out even where the data would
    /// make them non-zero, and their code is never compiled in; the result equals the
    /// run-time selection whenever the set contains [`Scene::effects`]. Leaving out
    /// *attenuation* means `f_l = 1` for every light: the result is then the unattenuated
    /// light and can exceed decision 9's bound for the scene's own attenuation (it stays
    /// within the bound with `f_l = 1`). Leaving out the other terms only removes light.
    #[must_use]
    pub fn effects<F: Selection>(self) -> Shader<'a, T, N, P, R, F> {
        Shader {
            plan: F::plan(self.bound.data, self.bound.model),
            bound: self.bound,
            knobs: PhantomData,
        }
    }

    /// The terms this shader evaluates.
    #[must_use]
    pub fn terms(&self) -> Effects {
        E::terms(self.bound.data)
    }

    /// The light leaving `point` towards `eye`, per band; see [`Scene::shade`] for the
    /// contract (it holds for every knob).
    #[inline]
    #[must_use]
    pub fn shade(&self, point: Vec3<T>, normal: Vec3<T>, eye: Vec3<T>) -> Spectrum<T, N> {
        E::run(
            self.plan,
            One::<'_, 'a, T, N, P, R> {
                bound: &self.bound,
                point,
                normal,
                eye,
                knob: PhantomData,
            },
        )
    }

    /// Shades a buffer: `out[i] = self.shade(points[i], normals[i], eye)` for every `i`, with
    /// exactly those bits, at SIMD speed.
    ///
    /// The slices are what a renderer holds (arrays of structs, a G-buffer's positions and
    /// normals). Points are shaded eight at a time by the same straight-line kernel as
    /// [`shade`](Self::shade), which the compiler vectorises for the target (SSE2 by default
    /// on x86-64, wider with `-C target-cpu`); a point that needs a slow path (huge or tiny
    /// lengths, non-finite geometry) is redone alone. Any length works; the tail is shaded
    /// point by point. No allocation, no panic, no validation per point.
    ///
    /// For the default knobs and the straight-line strategies ([`Exact`], [`FastPow`](crate::FastPow),
    /// [`Schlick`](crate::Schlick)) the whole kernel vectorises; [`IntegerPower`](crate::IntegerPower)
    /// (a loop), [`Table`](crate::Table) (a gather) and [`Powf`](crate::Powf) (libm) keep their
    /// power scalar, with the same bits.
    ///
    /// # Errors
    /// The three slices differ in length: [`Problem::LengthMismatch`] with all three lengths;
    /// `out` is then left untouched.
    ///
    /// ```
    /// use phong::{Light, Material, Rgb, Scene, Spectrum, Vec3};
    /// let lights = [Light::directional(Vec3::new(1.0_f32, 1.0, 1.0), Rgb::splat(1.0))?];
    /// let scene = Scene::new(Rgb::splat(0.05), &lights)?;
    /// let m = Material::new(Rgb::splat(1.0), Rgb::from([0.8, 0.2, 0.2]), Rgb::splat(0.4), 20.0)?;
    /// let shader = scene.shader(&m);
    /// let points: Vec<Vec3<f32>> = (0..100).map(|i| Vec3::new(i as f32 * 0.01, 0.0, 0.0)).collect();
    /// let normals = vec![Vec3::new(0.0, 0.3, 1.0); 100];
    /// let eye = Vec3::new(0.0, 0.0, 4.0);
    /// let mut out = vec![Spectrum::ZERO; 100];
    /// shader.shade_batch(&points, &normals, eye, &mut out)?;
    /// assert!(out.iter().zip(&points).all(|(o, &p)| *o == shader.shade(p, normals[0], eye)));
    /// assert!(shader.shade_batch(&points, &normals[..99], eye, &mut out).is_err());
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn shade_batch(
        &self,
        points: &[Vec3<T>],
        normals: &[Vec3<T>],
        eye: Vec3<T>,
        out: &mut [Spectrum<T, N>],
    ) -> Result<(), Error> {
        if points.len() != normals.len() || points.len() != out.len() {
            return Err(Error::new(
                Field::ShadeBatch,
                None,
                f64::NAN,
                Problem::LengthMismatch {
                    points: points.len(),
                    normals: normals.len(),
                    out: out.len(),
                },
            ));
        }
        E::run(
            self.plan,
            Batch::<'_, 'a, T, N, P, R> {
                bound: &self.bound,
                points,
                normals,
                eye,
                out,
                knob: PhantomData,
            },
        );
        Ok(())
    }
}

/// How many points the batch kernel shades at once. At 8, LLVM fully unrolls each lane loop
/// before its loop vectoriser runs, and then vectorises nothing (measured); at 64 the loops
/// stay loops and vectorise at the target's width (4 f32 lanes with SSE2, 8 with AVX2).
const LANES: usize = 64;

/// One point: the lane kernel for `L = 1`, redone by its robust form where needed.
struct One<'s, 'a, T: Real, const N: usize, P: Power<T>, R> {
    bound: &'s Bound<'a, T, N, P>,
    point: Vec3<T>,
    normal: Vec3<T>,
    eye: Vec3<T>,
    knob: PhantomData<R>,
}

impl<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>> Call for One<'_, '_, T, N, P, R> {
    type Output = Spectrum<T, N>;

    #[inline(always)]
    fn call<E: EffectSet, L: Lobe>(self) -> Spectrum<T, N> {
        shade_one::<T, N, E, L, P, R>(self.bound, self.point, self.normal, self.eye)
    }
}

#[inline(always)]
fn shade_one<T: Real, const N: usize, E: EffectSet, L: Lobe, P: Power<T>, R: Normalizer<T>>(
    b: &Bound<'_, T, N, P>,
    point: Vec3<T>,
    normal: Vec3<T>,
    eye: Vec3<T>,
) -> Spectrum<T, N> {
    let mut out = [Spectrum::ZERO; 1];
    let slow =
        lanes::<T, N, 1, false, E, L, P, R>(b, move |_| point, move |_| normal, eye, &mut out);
    if slow[0] {
        shade_robust::<T, N, E, L, P, R>(b, &Inputs::new(point, normal, eye))
    } else {
        out[0]
    }
}

/// The inputs of one point as nine scalars, for the out-of-line robust form: a `Vec3` passed
/// by value is copied through the stack as an 8- and a 4-byte integer, and the fast path then
/// read its components back from that copy at other offsets, with a store-forwarding stall
/// on every call. Stored and loaded as scalars, nothing is re-split.
struct Inputs<T>([T; 9]);

impl<T: Real> Inputs<T> {
    #[inline(always)]
    fn new(p: Vec3<T>, n: Vec3<T>, e: Vec3<T>) -> Self {
        Self([p.x, p.y, p.z, n.x, n.y, n.z, e.x, e.y, e.z])
    }

    #[inline(always)]
    fn get(&self, k: usize) -> Vec3<T> {
        Vec3::new(self.0[3 * k], self.0[3 * k + 1], self.0[3 * k + 2])
    }
}

/// The robust form for one point, out of line: the rare case.
#[cold]
#[inline(never)]
fn shade_robust<T: Real, const N: usize, E: EffectSet, L: Lobe, P: Power<T>, R: Normalizer<T>>(
    b: &Bound<'_, T, N, P>,
    inputs: &Inputs<T>,
) -> Spectrum<T, N> {
    let mut out = [Spectrum::ZERO; 1];
    let (point, normal, eye) = (inputs.get(0), inputs.get(1), inputs.get(2));
    lanes::<T, N, 1, true, E, L, P, R>(b, move |_| point, move |_| normal, eye, &mut out);
    out[0]
}

/// A buffer of points.
struct Batch<'s, 'a, T: Real, const N: usize, P: Power<T>, R> {
    bound: &'s Bound<'a, T, N, P>,
    points: &'s [Vec3<T>],
    normals: &'s [Vec3<T>],
    eye: Vec3<T>,
    out: &'s mut [Spectrum<T, N>],
    knob: PhantomData<R>,
}

impl<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>> Call for Batch<'_, '_, T, N, P, R> {
    type Output = ();

    fn call<E: EffectSet, L: Lobe>(self) {
        let (b, eye) = (self.bound, self.eye);
        let (points, normals, out) = (self.points, self.normals, self.out);
        let mut start = 0;
        while start < points.len() {
            // A full block, or the tail padded with copies of its last point (each lane is
            // independent of the others, so padding changes no bit of the real ones).
            let count = (points.len() - start).min(LANES);
            let last = start + count - 1;
            let at = |i: usize| (start + i).min(last);
            let (Some(p), Some(n), Some(o)) = (
                points.get(start..=last),
                normals.get(start..=last),
                out.get_mut(start..=last),
            ) else {
                return; // never: the lengths were checked equal
            };
            let mut block = [Spectrum::ZERO; LANES];
            let slow = lanes::<T, N, LANES, false, E, L, P, R>(
                b,
                |i| points[at(i)],
                |i| normals[at(i)],
                eye,
                &mut block,
            );
            // The block's real lanes; those that need it are redone by the robust form.
            let lanes = o.iter_mut().zip(block).zip(slow).zip(p.iter().zip(n));
            for (((o, r), slow), (&p, &n)) in lanes {
                *o = if slow {
                    shade_robust::<T, N, E, L, P, R>(b, &Inputs::new(p, n, eye))
                } else {
                    r
                };
            }
            start += count;
        }
    }
}

/// The model's total for the terms of `E`, with lobe `Lb` and power `P`, for `L` points at once;
/// returns which lanes need the robust form (always none when `ROBUST`).
///
/// Per band and light it adds `(I·R_d)·(f·λ) + (I·R_w)·(f·S)`. A term that is off contributes
/// exactly what the full formula gives for data that makes it zero (`x + 0·y = x`, `1·x = x`),
/// so results are bit-identical to evaluating every term; a light that gives a lane nothing
/// (behind it, or at the point) adds `+0` there, which changes no bit either.
///
/// Every per-lane step is a loop over `0..L` of straight-line code on that lane's values, so
/// each lane's arithmetic is the same whatever `L` is.
#[inline(always)]
#[allow(
    clippy::needless_range_loop,
    reason = "lane loops index several arrays in step"
)]
fn lanes<
    T: Real,
    const N: usize,
    const L: usize,
    const ROBUST: bool,
    E: EffectSet,
    Lb: Lobe,
    P: Power<T>,
    R: Normalizer<T>,
>(
    b: &Bound<'_, T, N, P>,
    points: impl Fn(usize) -> Vec3<T>,
    normals: impl Fn(usize) -> Vec3<T>,
    eye: Vec3<T>,
    out: &mut [Spectrum<T, N>; L],
) -> [bool; L] {
    let fx = E::EFFECTS;
    let ambient = if fx.ambient {
        b.ambient
    } else {
        Spectrum::ZERO
    };
    let mut slow = [false; L];
    if !(fx.diffuse || fx.specular) {
        *out = [ambient; L];
        return slow;
    }
    // The point, the unit normal and, with a specular term, the unit vector towards the eye,
    // per lane, as three arrays each (contiguous per component: packed loads, no shuffles).
    let mut p = Soa::<T, L>::ZERO;
    let mut n = Soa::<T, L>::ZERO;
    let mut n_ok = [false; L];
    let mut n_slow = [false; L];
    let mut v = Soa::<T, L>::ZERO;
    let mut v_ok = [false; L];
    for i in 0..L {
        let point = points(i);
        p.set(i, point);
        let u = normals(i).unit_lane::<R, ROBUST>();
        n.set(i, u.dir);
        (n_ok[i], n_slow[i]) = (u.found, u.slow);
        if fx.specular {
            let e = point.toward_lane::<R, ROBUST>(eye);
            v.set(i, e.dir);
            (v_ok[i], slow[i]) = (e.found, e.slow);
        }
    }
    let mut total = [[T::ZERO; L]; N];
    for band in 0..N {
        total[band] = [ambient[band]; L];
    }
    for light in b.lights {
        let intensity = light.intensity();
        // I·R first: the two free-range values. Multiplying a factor ≤ 1 first could round an
        // intermediate into the subnormal range, where it has lost relative accuracy, and a
        // large R would then carry that loss into a normal result (a fuzzer finding).
        let id: [T; N] = core::array::from_fn(|band| intensity[band] * b.diffuse[band]);
        let is: [T; N] = core::array::from_fn(|band| intensity[band] * b.specular[band]);
        match *light.source() {
            Source::Directional { towards_light } => {
                for i in 0..L {
                    let to = Reach {
                        r: towards_light,
                        f: T::ONE,
                        found: true,
                    };
                    slow[i] |= add::<T, N, L, ROBUST, E, Lb, P, R>(
                        b,
                        &mut total,
                        i,
                        n.get(i),
                        v.get(i),
                        v_ok[i],
                        to,
                        &id,
                        &is,
                    );
                }
            }
            Source::Point {
                position,
                attenuation,
            } => {
                for i in 0..L {
                    let d = p.get(i).toward_lane::<R, ROBUST>(position);
                    let (f, f_slow) = if fx.attenuation {
                        attenuation.factor_lane::<ROBUST>(d.len)
                    } else {
                        (T::ONE, false)
                    };
                    let to = Reach {
                        r: d.dir,
                        f,
                        found: d.found,
                    };
                    slow[i] |= d.slow
                        | (f_slow & d.found)
                        | add::<T, N, L, ROBUST, E, Lb, P, R>(
                            b,
                            &mut total,
                            i,
                            n.get(i),
                            v.get(i),
                            v_ok[i],
                            to,
                            &id,
                            &is,
                        );
                }
            }
        }
    }
    for i in 0..L {
        for band in 0..N {
            // decision 5: no normal, no diffuse, no specular.
            out[i][band] = if n_ok[i] {
                total[band][i]
            } else {
                ambient[band]
            };
        }
        // Without a normal nothing else matters; with one that needs the slow path, all does.
        slow[i] = n_slow[i] | (n_ok[i] & slow[i]);
    }
    slow
}

/// `L` vectors as three arrays, one per component.
struct Soa<T, const L: usize> {
    x: [T; L],
    y: [T; L],
    z: [T; L],
}

impl<T: Real, const L: usize> Soa<T, L> {
    const ZERO: Self = Self {
        x: [T::ZERO; L],
        y: [T::ZERO; L],
        z: [T::ZERO; L],
    };

    #[inline(always)]
    fn get(&self, i: usize) -> Vec3<T> {
        Vec3::new(self.x[i], self.y[i], self.z[i])
    }

    #[inline(always)]
    fn set(&mut self, i: usize, v: Vec3<T>) {
        (self.x[i], self.y[i], self.z[i]) = (v.x, v.y, v.z);
    }
}

/// The light `l` as lane `i` sees it: the unit vector towards it, its attenuation factor, and
/// whether the direction exists (decision 5: a light at the point contributes nothing).
#[derive(Clone, Copy)]
struct Reach<T> {
    r: Vec3<T>,
    f: T,
    found: bool,
}

/// Adds light `l`'s contribution to lane `i`'s total; returns whether the lane needs the
/// robust form for it.
#[inline(always)]
#[allow(
    clippy::too_many_arguments,
    reason = "the lane's state, passed apart so the lane loop stays flat"
)]
fn add<
    T: Real,
    const N: usize,
    const L: usize,
    const ROBUST: bool,
    E: EffectSet,
    Lb: Lobe,
    P: Power<T>,
    R: Normalizer<T>,
>(
    b: &Bound<'_, T, N, P>,
    total: &mut [[T; L]; N],
    i: usize,
    n: Vec3<T>,
    v: Vec3<T>,
    v_ok: bool,
    to: Reach<T>,
    id: &[T; N],
    is: &[T; N],
) -> bool {
    let fx = E::EFFECTS;
    let n_dot_r = n.dot(to.r);
    // decision 1: a light behind or grazing gives neither diffuse nor specular light.
    let front = to.found & (n_dot_r > T::ZERO);
    // One point at a time, a light that gives nothing is skipped (it would add +0); in a
    // batch the lanes run in step and select instead. Diffuse alone is not worth a branch
    // (about half the lights of a curved surface are behind it, at random).
    if L == 1 && !(if fx.specular { front } else { to.found }) {
        return false;
    }
    let lambert = cosine_factor(n_dot_r);
    let (spec, lobe_slow) = if fx.specular {
        let (base, s) = Lb::base::<T, R, ROBUST>(n, to.r, v, n_dot_r, P::HIGHLIGHT);
        let lit = front & v_ok;
        let p = P::pow(&b.nu, base);
        (if lit { p } else { T::ZERO }, s & lit)
    } else {
        (T::ZERO, false)
    };
    // The per-light factors, all in [0, 1] (or up to 1/c0 for OpenGL attenuation); a lane
    // without the light gets 0 by a select (its f may be NaN).
    let (w_diffuse, w_specular) = if fx.attenuation {
        (to.f * lambert, to.f * spec)
    } else {
        (lambert, spec)
    };
    let (w_diffuse, w_specular) = if to.found {
        (w_diffuse, w_specular)
    } else {
        (T::ZERO, T::ZERO)
    };
    for band in 0..N {
        total[band][i] += match (fx.diffuse, fx.specular) {
            (true, true) => id[band] * w_diffuse + is[band] * w_specular,
            (true, false) => id[band] * w_diffuse,
            (false, _) => is[band] * w_specular,
        };
    }
    lobe_slow
}
