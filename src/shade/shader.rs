//! [`Shader`]: a material bound to a scene, with every knob chosen by type.

use super::kernel::{Batch, Gather, One};
use super::selection::{FromData, Plan, Selection};
use crate::math::normalizer::{ExactSqrt, Normalizer};
use crate::math::power::{Exact, FastPow, Power};
use crate::model::error::{Error, Field, Problem};
use crate::{
    Effects, Light, LightSums, Material, Real, Scene, Separate, Spectrum, Specular, Vec3, View,
};
use core::marker::PhantomData;

/// A batch's three lengths, equal, or [`Problem::LengthMismatch`] with all three.
pub(super) fn same_lengths(points: usize, normals: usize, out: usize) -> Result<(), Error> {
    if points == normals && points == out {
        Ok(())
    } else {
        Err(Error::new(
            Field::ShadeBatch,
            None,
            f64::NAN,
            Problem::LengthMismatch {
                points,
                normals,
                out,
            },
        ))
    }
}

/// What a kernel reads: the scene and material data it needs, settled once per binding.
#[derive(Debug)]
pub(crate) struct Bound<'a, T: Real, const N: usize, P: Power<T>> {
    pub(crate) lights: &'a [Light<T, N>],
    /// The constant part: `E + I_a·R_a` over the terms selected and the data can make
    /// non-zero ([`Parts::constant`]).
    pub(crate) ambient: Spectrum<T, N>,
    pub(crate) diffuse: Spectrum<T, N>,
    pub(crate) specular: Spectrum<T, N>,
    /// `R_a`, which the lights' ambient parts multiply (decision 20), where the kernel adds
    /// them: some light has one, the material's `R_a` is not 0 and the selected terms include
    /// the ambient term. `None` otherwise, which a binding writes as one tag (the firmware's
    /// `scene.shade` binds per LED).
    pub(crate) lamps: Option<Spectrum<T, N>>,
    pub(crate) shininess: T,
    pub(crate) model: Specular,
    /// The terms the data can make non-zero.
    data: Effects,
    pub(super) nu: P::Prepared,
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
            lamps: self.lamps,
            shininess: self.shininess,
            model: self.model,
            data: self.data,
            nu: Q::prepare(self.shininess),
        }
    }

    /// The light sums' binding: the same lights, ν and lobe with every coefficient 1 (then
    /// `I·R = I` and `I_a·R_a = I_a` exactly), and the terms of that data; the lights'
    /// ambient parts where the scene has them and `E` selects them.
    fn for_sums<E: Selection>(&self, parts: &Parts<T, N>) -> Self {
        let data = crate::model::scene::reachable(
            parts.light_terms,
            Effects::ALL.with_attenuation(false).with_emission(false),
        );
        Self {
            ambient: parts.light_ambient,
            diffuse: Spectrum::splat(T::ONE),
            specular: Spectrum::splat(T::ONE),
            lamps: E::terms(data)
                .light_ambient
                .then(|| Spectrum::splat(T::ONE)),
            data,
            ..*self
        }
    }

    /// One point through the kernel that `plan` names, giving `O`.
    #[inline(always)]
    fn run_one<R: Normalizer<T>, E: Selection, O: Gather<T, N>, V: View<T>>(
        &self,
        plan: Plan,
        point: Vec3<T>,
        normal: Vec3<T>,
        eye: V,
    ) -> O {
        let call = One::<'_, '_, T, N, P, R, O, V> {
            bound: self,
            point,
            normal,
            eye,
            knob: PhantomData,
        };
        E::run(plan, call)
    }

    /// A buffer through the kernel that `plan` names, after the lengths' check; with `flip`
    /// each normal negated (a back face, decision 23).
    #[allow(
        clippy::too_many_arguments,
        reason = "the kernel's inputs, passed through"
    )]
    fn run_batch<R: Normalizer<T>, E: Selection, O: Gather<T, N>, V: View<T>>(
        &self,
        plan: Plan,
        points: &[Vec3<T>],
        normals: &[Vec3<T>],
        flip: bool,
        eye: V,
        out: &mut [O],
    ) -> Result<(), Error> {
        same_lengths(points.len(), normals.len(), out.len())?;
        let call = Batch::<'_, '_, T, N, P, R, O, V> {
            bound: self,
            points,
            normals,
            eye,
            out,
            flip,
            knob: PhantomData,
        };
        E::run(plan, call);
        Ok(())
    }
}

/// The binding's constant parts apart — the material's `E` and the ambient product `I_a·R_a`,
/// from which [`Bound::ambient`] is summed for the terms a selection keeps — and what the
/// light sums need: the scene's `I_a` and the terms its light can make non-zero. The sums'
/// terms and kernel are settled per `light_sums` call (a few boolean operations beside the
/// kernel): settled here instead, they cost the firmware's `scene.shade`, which binds per
/// LED, 8–15 instructions on the Cortex-M4F (measured). Kept beside the
/// `Bound`, not in it: one more spectrum in the struct the kernel reads cost `scene.shade`
/// about 100 instructions per call on a Cortex-M4F (measured with the firmware), where the
/// binding is redone per call.
#[derive(Clone, Copy, Debug)]
struct Parts<T: Real, const N: usize> {
    emission: Spectrum<T, N>,
    product: Spectrum<T, N>,
    light_ambient: Spectrum<T, N>,
    light_terms: Effects,
    /// The material's `R_a` where a light's ambient part reaches it (decision 20).
    lamps: Option<Spectrum<T, N>>,
}

impl<T: Real, const N: usize> Parts<T, N> {
    /// The constant the kernel adds for the terms `on` where the data `data` can make them
    /// non-zero: `E + I_a·R_a` rounded once, or the one part present (exact), or 0. The
    /// product is exactly 0 where the data has no ambient term. Each part alone is taken
    /// as it is rather than added to a zero (the same bits): the addition, when `on` is only
    /// known at run time, costs `scene.shade` 6 instructions per call on the Cortex-M4F.
    #[inline(always)]
    fn constant(&self, data: Effects, on: Effects) -> Spectrum<T, N> {
        let product = if on.ambient {
            self.product
        } else {
            Spectrum::ZERO
        };
        if on.emission && data.emission {
            if on.ambient {
                self.emission + product
            } else {
                self.emission
            }
        } else {
            product
        }
    }
}

/// A [`Shader`] at the reference grade ([`Shader::reference`]): [`Exact`] power, [`ExactSqrt`]
/// normalisation, terms `E`.
pub type Reference<'a, T, const N: usize, E = FromData> = Shader<'a, T, N, Exact, ExactSqrt, E>;

/// A [`Material`] bound to a [`Scene`], with every knob of the evaluation chosen by type:
/// [`shade`](Self::shade) shades one point, [`shade_batch`](Self::shade_batch) a buffer of
/// them with the same bits.
///
/// [`Scene::shader`] binds with the defaults, and type-changing builder methods choose each
/// knob independently, in any order:
///
/// - [`power::<P>()`](Self::power): how `t^ν` is computed ([`FastPow`] by default; [`Exact`],
///   [`IntegerPower`](crate::IntegerPower), [`Table`](crate::Table), [`Schlick`](crate::Schlick),
///   [`Powf`](crate::Powf), [`Naive`](crate::Naive));
/// - [`normalizer::<R>()`](Self::normalizer): how directions are normalised ([`ExactSqrt`] by
///   default, [`Reciprocal`](crate::Reciprocal), [`FastInvSqrt`](crate::FastInvSqrt));
/// - [`reference()`](Self::reference): both at once, the reference grade ([`Exact`] and
///   [`ExactSqrt`]);
/// - [`effects::<E>()`](Self::effects): which terms run — [`FromData`] by default (settled from
///   the data, bit-identical to every term), or a compile-time [`EffectSet`](crate::EffectSet) such as
///   [`DiffuseOnly`](crate::DiffuseOnly): then the kernel is called directly (no dispatch) and the terms outside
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
/// assert_eq!(shader.terms(), Effects::NONE.with_diffuse(true));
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
    P: Power<T> = FastPow,
    R: Normalizer<T> = ExactSqrt,
    E: Selection = FromData,
> {
    pub(crate) bound: Bound<'a, T, N, P>,
    plan: Plan,
    parts: Parts<T, N>,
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
    #[inline(always)]
    pub(crate) fn new(scene: &Scene<'a, T, N>, material: &Material<T, N>) -> Self {
        let data = scene.effects(material);
        let lamps = data.light_ambient.then(|| material.ambient());
        let model = material.specular_model();
        let parts = Parts {
            emission: material.emission(),
            product: crate::ambient(scene.ambient(), material.ambient()),
            light_ambient: scene.ambient(),
            light_terms: scene.light_terms(),
            lamps,
        };
        Self {
            bound: Bound {
                lights: scene.lights(),
                ambient: parts.constant(data, data),
                diffuse: material.diffuse(),
                specular: material.specular(),
                lamps,
                shininess: material.shininess(),
                model,
                data,
                nu: FastPow::prepare(material.shininess()),
            },
            plan: FromData::plan(data, model),
            parts,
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
            parts: self.parts,
            knobs: PhantomData,
        }
    }

    /// The same binding at the **reference grade**: [`Exact`] power and [`ExactSqrt`]
    /// normalisation, the crate's most accurate knobs, for test suites that use phong as their
    /// reference ([`Reference`]). The terms `E` are kept.
    ///
    /// It costs about a quarter more time than the default in a batch, about the same per
    /// call, and about four times the default on a Cortex-M4F (the
    /// default's figures and the reference grade's are both rows of the precision table in
    /// [`precision`](crate::precision); `BENCHMARKS.md` in the repository has the times).
    ///
    /// ```
    /// use phong::{Light, Material, Rgb, Scene, Vec3};
    /// let lights = [Light::directional(Vec3::new(0.0_f32, 1.0, 1.0), Rgb::splat(1.0))?];
    /// let scene = Scene::new(Rgb::splat(0.0), &lights)?;
    /// let m = Material::new(Rgb::splat(0.0), Rgb::splat(0.5), Rgb::splat(0.5), 40.0)?;
    /// let (p, n, eye) = (Vec3::ZERO, Vec3::Z, Vec3::new(0.0, -1.0, 1.0));
    /// let fast = scene.shader(&m).shade(p, n, eye)[0];
    /// let reference = scene.shader(&m).reference().shade(p, n, eye)[0];
    /// // Both within the precision table's 32 ε·B (B = 1 here) of the exact
    /// // 0.5·cos 45° + 0.5·cos⁴⁰ 0° = 0.853553…
    /// let exact = 0.5 * core::f64::consts::FRAC_1_SQRT_2 + 0.5;
    /// let figure = 32.0 * f64::from(f32::EPSILON);
    /// assert!((f64::from(reference) - exact).abs() <= figure);
    /// assert!((f64::from(fast) - exact).abs() <= figure);
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[must_use]
    pub fn reference(self) -> Reference<'a, T, N, E> {
        self.power::<Exact>().normalizer::<ExactSqrt>()
    }

    /// The same binding with the normalisation strategy `Q` (for example
    /// [`FastInvSqrt`](crate::FastInvSqrt)).
    #[must_use]
    pub fn normalizer<Q: Normalizer<T>>(self) -> Shader<'a, T, N, P, Q, E> {
        Shader {
            bound: self.bound,
            plan: self.plan,
            parts: self.parts,
            knobs: PhantomData,
        }
    }

    /// The same binding evaluating the terms chosen by `F`: a compile-time [`EffectSet`](crate::EffectSet)
    /// (for example [`DiffuseOnly`](crate::DiffuseOnly)) or [`FromData`] again.
    ///
    /// With a compile-time set, the terms outside it are left out even where the data would
    /// make them non-zero, and their code is never compiled in; the result equals the
    /// run-time selection whenever the set contains [`Scene::effects`]. Leaving out
    /// *attenuation* means an attenuation factor of 1 for every light, leaving out *cones*
    /// ([`Effects::spot`](crate::Effects::spot)) a spot factor of 1: the result is then the
    /// unattenuated or unspotted light and can exceed [decision 9](crate#decisions-where-the-lecture-is-silent)'s
    /// bound for the scene's own factors (it stays within the bound with those factors 1, which
    /// [`bound`](Self::bound) of this shader gives). Leaving out the other terms only removes
    /// light.
    #[must_use]
    #[inline(always)]
    pub fn effects<F: Selection>(self) -> Shader<'a, T, N, P, R, F> {
        let data = self.bound.data;
        let lamps = self.parts.lamps.filter(|_| F::terms(data).light_ambient);
        Shader {
            plan: F::plan(data, self.bound.model),
            bound: Bound {
                ambient: self.parts.constant(data, F::terms(data)),
                lamps,
                ..self.bound
            },
            parts: self.parts,
            knobs: PhantomData,
        }
    }

    /// The terms this shader evaluates.
    #[must_use]
    pub fn terms(&self) -> Effects {
        E::terms(self.bound.data)
    }

    /// The light leaving `point` towards `eye` (the eye's position, or a [`Viewer`](crate::Viewer)),
    /// per band; see [`Scene::shade`] for the contract (it holds for every knob).
    #[inline]
    #[must_use]
    pub fn shade(&self, point: Vec3<T>, normal: Vec3<T>, eye: impl View<T>) -> Spectrum<T, N> {
        self.bound
            .run_one::<R, E, _, _>(self.plan, point, normal, eye)
    }

    /// Shades a buffer: `out[i] = self.shade(points[i], normals[i], eye)` for every `i`, with
    /// exactly those bits, at SIMD speed.
    ///
    /// The slices are what a renderer holds (arrays of structs, a G-buffer's positions and
    /// normals). Points are shaded 64 at a time by the same straight-line kernel as
    /// [`shade`](Self::shade), which the compiler vectorises for the target (SSE2 by default
    /// on x86-64, wider with `-C target-cpu`); a point that needs a slow path (huge or tiny
    /// lengths, non-finite geometry) is redone alone. Any length works; the tail is shaded
    /// point by point. No allocation, no panic, no validation per point.
    ///
    /// For the default knobs and the straight-line strategies ([`FastPow`], [`Exact`],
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
        eye: impl View<T>,
        out: &mut [Spectrum<T, N>],
    ) -> Result<(), Error> {
        self.gather_batch(points, normals, false, eye, out)
    }

    /// The light leaving `point` towards `eye` as OpenGL's primary and secondary colours
    /// ([`Separate`], `GL_SEPARATE_SPECULAR_COLOR`, [decision
    /// 21](crate#decisions-where-the-lecture-is-silent)): emission, ambient and diffuse light
    /// in `primary`, specular light in `secondary`, for the same terms, knobs and degenerate
    /// cases as [`shade`](Self::shade) (each part is 0 where the terms leave it nothing: a
    /// material with `R_w = 0` has no secondary colour, and computes none).
    ///
    /// Accuracy: the precision table's `Shader::shade_separate` rows, each part against `B`.
    /// The parts' sum agrees with `shade` within the two rows' figures, not bit for bit (the
    /// parts are summed apart). Never panics, allocates or returns NaN for finite geometry;
    /// each part is then in `[0, B]`.
    ///
    /// ```
    /// use phong::{Light, Material, Rgb, Scene, Vec3};
    /// let lights = [Light::directional(Vec3::new(0.0_f32, 3.0, 4.0), Rgb::splat(1.0))?];
    /// let scene = Scene::new(Rgb::splat(0.0), &lights)?;
    /// let m = Material::new(Rgb::splat(0.0), Rgb::splat(0.5), Rgb::splat(0.25), 20.0)?;
    /// let shader = scene.shader(&m);
    /// let (p, n, eye) = (Vec3::ZERO, Vec3::Z, Vec3::new(0.0, -3.0, 4.0));
    /// let parts = shader.shade_separate(p, n, eye);
    /// assert!((parts.primary[0] - 0.4).abs() < 1e-6); // 0.5·cos φ, cos φ = 4/5
    /// assert!((parts.secondary[0] - 0.25).abs() < 1e-6); // the eye on the mirror direction
    /// assert!((parts.sum()[0] - shader.shade(p, n, eye)[0]).abs() < 1e-6);
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn shade_separate(
        &self,
        point: Vec3<T>,
        normal: Vec3<T>,
        eye: impl View<T>,
    ) -> Separate<T, N> {
        self.bound
            .run_one::<R, E, _, _>(self.plan, point, normal, eye)
    }

    /// [`shade_separate`](Self::shade_separate) for a buffer, with exactly those bits, at the
    /// speed of [`shade_batch`](Self::shade_batch) (the same kernel, 64 points at a time).
    ///
    /// # Errors
    /// The three slices differ in length: [`Problem::LengthMismatch`]; `out` is then left
    /// untouched.
    ///
    /// ```
    /// use phong::{Light, Material, Rgb, Scene, Separate, Vec3};
    /// let lights = [Light::directional(Vec3::new(1.0_f32, 1.0, 1.0), Rgb::splat(1.0))?];
    /// let scene = Scene::new(Rgb::splat(0.05), &lights)?;
    /// let m = Material::new(Rgb::splat(1.0), Rgb::from([0.8, 0.2, 0.2]), Rgb::splat(0.4), 20.0)?;
    /// let shader = scene.shader(&m);
    /// let points: Vec<Vec3<f32>> = (0..100).map(|i| Vec3::new(i as f32 * 0.01, 0.0, 0.0)).collect();
    /// let normals = vec![Vec3::new(0.0, 0.3, 1.0); 100];
    /// let eye = Vec3::new(0.0, 0.0, 4.0);
    /// let mut out = vec![Separate::ZERO; 100];
    /// shader.shade_separate_batch(&points, &normals, eye, &mut out)?;
    /// assert!(out.iter().zip(&points).all(|(o, &p)| *o == shader.shade_separate(p, normals[0], eye)));
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn shade_separate_batch(
        &self,
        points: &[Vec3<T>],
        normals: &[Vec3<T>],
        eye: impl View<T>,
        out: &mut [Separate<T, N>],
    ) -> Result<(), Error> {
        self.gather_batch(points, normals, false, eye, out)
    }

    /// The model's per-point output `O` (the total, or the separate colours) for a buffer,
    /// with every normal negated where `flip` (a back face, [`TwoSided`](crate::TwoSided)):
    /// what the public batches of this binding call.
    pub(super) fn gather_batch<O: Gather<T, N>>(
        &self,
        points: &[Vec3<T>],
        normals: &[Vec3<T>],
        flip: bool,
        eye: impl View<T>,
        out: &mut [O],
    ) -> Result<(), Error> {
        self.bound
            .run_batch::<R, E, _, _>(self.plan, points, normals, flip, eye, out)
    }

    /// The light that reaches `point` ([`LightSums`]): `A = I_a`, `D = Σ f_l·I_l·max(0, n̂·r̂_l)`
    /// and `S = Σ f_l·I_l·S_l` per band, with this binding's ν, lobe and knobs, for
    /// coefficients that vary per point ([`LightSums::apply`]). The material's own
    /// coefficients are not used, and its terms do not switch the sums off: a material with
    /// `R_w = 0` still gets `S` (a specular map gives it per pixel); a compile-time
    /// [`effects`](Self::effects) set does leave its terms out (`S = 0` without the specular
    /// term). Degenerate geometry as in [`Scene::shade`]: no normal, no `D` and `S`.
    ///
    /// Accuracy: the precision table's `LightSums` rows. Never panics, allocates or returns
    /// NaN for finite geometry.
    ///
    /// ```
    /// use phong::{Light, Material, Rgb, Scene, Vec3};
    /// let lights = [Light::directional(Vec3::new(0.0_f32, 3.0, 4.0), Rgb::splat(1.0))?];
    /// let scene = Scene::new(Rgb::splat(0.0), &lights)?;
    /// let matte = Material::new(Rgb::splat(0.0), Rgb::splat(0.5), Rgb::splat(0.0), 20.0)?;
    /// let sums = scene.shader(&matte).light_sums(Vec3::ZERO, Vec3::Z, Vec3::new(0.0, -3.0, 4.0));
    /// assert!((sums.diffuse[0] - 0.8).abs() < 1e-6); // cos φ = 4/5
    /// assert!((sums.specular[0] - 1.0).abs() < 1e-5); // the eye on the mirror direction, although R_w = 0
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn light_sums(
        &self,
        point: Vec3<T>,
        normal: Vec3<T>,
        eye: impl View<T>,
    ) -> LightSums<T, N> {
        let sums = self.bound.for_sums::<E>(&self.parts);
        let plan = E::plan(sums.data, sums.model);
        sums.run_one::<R, E, _, _>(plan, point, normal, eye)
    }

    /// [`light_sums`](Self::light_sums) for a buffer, with exactly those bits, at the speed of
    /// [`shade_batch`](Self::shade_batch) (the same kernel, 64 points at a time).
    ///
    /// # Errors
    /// The three slices differ in length: [`Problem::LengthMismatch`]; `out` is then left
    /// untouched.
    ///
    /// ```
    /// use phong::{Coefficients, LightSums, Light, Material, Rgb, Scene, Spectrum, Vec3};
    /// // A textured quad: one material (ν and lobe), coefficients per pixel from its maps.
    /// let sun = [Light::directional(Vec3::new(0.0_f32, 1.0, 2.0), Rgb::splat(1.0))?];
    /// let shader = Scene::new(Rgb::splat(0.1), &sun)?.shader(&Material::new(Rgb::splat(1.0), Rgb::splat(1.0), Rgb::splat(1.0), 30.0)?);
    /// let quad: Vec<Vec3<f32>> = (0..64).map(|i| Vec3::new((i % 8) as f32, (i / 8) as f32, 0.0)).collect();
    /// let up = [Vec3::Z; 64];
    /// let mut sums = [LightSums::ZERO; 64];
    /// shader.light_sums_batch(&quad, &up, Vec3::new(3.5, -4.0, 6.0), &mut sums)?;
    /// assert_eq!(sums[9], shader.light_sums(quad[9], up[9], Vec3::new(3.5, -4.0, 6.0)));
    /// let checker: Vec<_> = (0..64)
    ///     .map(|i| Coefficients::trusted(Spectrum::ZERO, Rgb::splat(1.0), Rgb::splat(if i % 2 == 0 { 0.8 } else { 0.2 }), Rgb::splat(0.3)))
    ///     .collect();
    /// let mut pixels = [Spectrum::ZERO; 64];
    /// LightSums::apply_batch(&sums, &checker, &mut pixels)?;
    /// assert!(pixels[0][0] > pixels[1][0]);
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn light_sums_batch(
        &self,
        points: &[Vec3<T>],
        normals: &[Vec3<T>],
        eye: impl View<T>,
        out: &mut [LightSums<T, N>],
    ) -> Result<(), Error> {
        let sums = self.bound.for_sums::<E>(&self.parts);
        let plan = E::plan(sums.data, sums.model);
        sums.run_batch::<R, E, _, _>(plan, points, normals, false, eye, out)
    }
}

/// Shading: binding a material to the scene ([`Scene::shader`]), and one point with the
/// default knobs ([`Scene::shade`]).
impl<'a, T: Real, const N: usize> Scene<'a, T, N> {
    /// The light leaving `point` towards `eye`, per band (the model's total).
    ///
    /// `normal` need not have unit length; `eye` is the eye's position (a [`Vec3`]), or a
    /// [`Viewer`](crate::Viewer): [`Viewer::Infinite`](crate::Viewer::Infinite) for a viewer at
    /// infinity in a fixed direction (OpenGL's infinite viewer, [decision
    /// 19](crate#decisions-where-the-lecture-is-silent)). Evaluates only the
    /// terms of [`effects`](Self::effects), with the default knobs; the result is identical to
    /// evaluating every term, and to `self.shader(material).shade(point, normal, eye)`. To
    /// shade many points with one material, bind it once with [`shader`](Self::shader) and
    /// use [`Shader::shade_batch`].
    ///
    /// Never panics, never allocates, never returns NaN or ∞: for finite geometry every band
    /// is in `[0, E + I_a·R_a + Σ f_l·I_l·(R_d + R_w)]`. Degenerate geometry ([decision 5](crate#decisions-where-the-lecture-is-silent)): a
    /// zero or non-finite normal leaves only the constant part (`E + I_a·R_a`); a light at the point
    /// contributes nothing; an eye at the point, or a non-finite one (or a viewer at infinity
    /// with a zero or non-finite direction), removes the specular part; a non-finite point keeps only the constant part and directional lights' diffuse
    /// light.
    #[inline]
    #[must_use]
    pub fn shade(
        &self,
        material: &Material<T, N>,
        point: Vec3<T>,
        normal: Vec3<T>,
        eye: impl View<T>,
    ) -> Spectrum<T, N> {
        self.shader(material).shade(point, normal, eye)
    }

    /// `material` bound to this scene with the default knobs ([`FastPow`](crate::FastPow)
    /// power, [`ExactSqrt`](crate::ExactSqrt) normalisation, terms
    /// [`FromData`](crate::FromData)): the effect set, the ambient product and the kernel are
    /// settled once, here. Choose other knobs with the [`Shader`]'s builder methods (the
    /// reference grade with [`Shader::reference`]); shade a buffer with
    /// [`Shader::shade_batch`].
    #[must_use]
    #[inline(always)]
    pub fn shader(&self, material: &Material<T, N>) -> Shader<'a, T, N> {
        Shader::new(self, material)
    }
}
