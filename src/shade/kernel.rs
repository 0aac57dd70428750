//! The lane kernel: one straight-line evaluation of the model for `L` points at once.

use super::Bound;
use super::selection::Call;
use crate::math::lane;
use crate::math::normalizer::Normalizer;
use crate::math::power::Power;
use crate::model::attenuation::window;
use crate::model::lambert::cosine_factor;
use crate::model::light::Source;
use crate::model::specular::Lobe;
use crate::{EffectSet, LightSums, Real, Separate, Spectrum, Vec3, View, Viewer};
use core::marker::PhantomData;

/// What the kernel gives per point: the model's total ([`Spectrum`]), the light sums
/// ([`LightSums`]), which add each light's diffuse and specular light apart and without
/// coefficients (the binding's coefficients are then 1, so `I·R = I` exactly), or the total
/// as OpenGL's primary and secondary colours ([`Separate`], decision 21).
pub(super) trait Gather<T: Real, const N: usize>: Copy {
    /// Diffuse and specular light summed apart (the light sums, the separate colours), or into
    /// one total.
    const APART: bool;
    /// The diffuse sum (or the total) starts at the constant part, not at 0 (the light sums
    /// keep `I_a` apart).
    const FROM_AMBIENT: bool;
    /// A placeholder.
    const ZERO: Self;
    /// A point that no light reaches: its ambient part only (`ambient`, or 0 without the term).
    fn unlit(ambient: Spectrum<T, N>) -> Self;
    /// A lit point from its accumulators (for a total, `diffuse` holds it).
    fn lit(ambient: Spectrum<T, N>, diffuse: [T; N], specular: [T; N]) -> Self;
    /// `self` with the lights' ambient parts added by `add` (decision 20): to the total, or
    /// to the sums' `A` (from 0, then added to `I_a`).
    fn with_lamps(self, add: impl FnOnce([T; N]) -> [T; N]) -> Self;
}

impl<T: Real, const N: usize> Gather<T, N> for Spectrum<T, N> {
    const APART: bool = false;
    const FROM_AMBIENT: bool = true;
    const ZERO: Self = Spectrum::ZERO;

    #[inline(always)]
    fn unlit(ambient: Spectrum<T, N>) -> Self {
        ambient
    }

    #[inline(always)]
    fn lit(_: Spectrum<T, N>, total: [T; N], _: [T; N]) -> Self {
        Spectrum(total)
    }

    #[inline(always)]
    fn with_lamps(self, add: impl FnOnce([T; N]) -> [T; N]) -> Self {
        Spectrum(add(self.0))
    }
}

impl<T: Real, const N: usize> Gather<T, N> for LightSums<T, N> {
    const APART: bool = true;
    const FROM_AMBIENT: bool = false;
    const ZERO: Self = LightSums::ZERO;

    #[inline(always)]
    fn unlit(ambient: Spectrum<T, N>) -> Self {
        Self {
            ambient,
            ..Self::ZERO
        }
    }

    #[inline(always)]
    fn lit(ambient: Spectrum<T, N>, diffuse: [T; N], specular: [T; N]) -> Self {
        Self {
            ambient,
            diffuse: Spectrum(diffuse),
            specular: Spectrum(specular),
        }
    }

    #[inline(always)]
    fn with_lamps(self, add: impl FnOnce([T; N]) -> [T; N]) -> Self {
        let lamps = add([T::ZERO; N]);
        Self {
            ambient: Spectrum(core::array::from_fn(|b| self.ambient[b] + lamps[b])),
            ..self
        }
    }
}

impl<T: Real, const N: usize> Gather<T, N> for Separate<T, N> {
    const APART: bool = true;
    const FROM_AMBIENT: bool = true;
    const ZERO: Self = Separate::ZERO;

    #[inline(always)]
    fn unlit(ambient: Spectrum<T, N>) -> Self {
        Self {
            primary: ambient,
            secondary: Spectrum::ZERO,
        }
    }

    #[inline(always)]
    fn lit(_: Spectrum<T, N>, primary: [T; N], secondary: [T; N]) -> Self {
        Self {
            primary: Spectrum(primary),
            secondary: Spectrum(secondary),
        }
    }

    /// The lights' ambient parts are primary light (GL 2.1 §2.14.1).
    #[inline(always)]
    fn with_lamps(self, add: impl FnOnce([T; N]) -> [T; N]) -> Self {
        Self {
            primary: Spectrum(add(self.primary.0)),
            ..self
        }
    }
}

/// How many points the batch kernel shades at once. At 8, LLVM fully unrolls each lane loop
/// before its loop vectoriser runs, and then vectorises nothing (measured); at 64 the loops
/// stay loops and vectorise at the target's width (4 f32 lanes with SSE2, 8 with AVX2).
const LANES: usize = 64;

/// One point: the lane kernel for `L = 1`, redone by its robust form where needed; `O` is
/// what it gives.
pub(super) struct One<'s, 'a, T: Real, const N: usize, P: Power<T>, R, O, V> {
    pub(super) bound: &'s Bound<'a, T, N, P>,
    pub(super) point: Vec3<T>,
    pub(super) normal: Vec3<T>,
    pub(super) eye: V,
    pub(super) knob: PhantomData<(R, O)>,
}

impl<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, O: Gather<T, N>, V: View<T>> Call
    for One<'_, '_, T, N, P, R, O, V>
{
    type Output = O;

    #[inline(always)]
    fn call<E: EffectSet, Lb: Lobe>(self) -> O {
        let kernel = Kernel::<T, N, P, R, E, Lb> {
            b: self.bound,
            knobs: PhantomData,
        };
        kernel.one(self.point, self.normal, self.eye)
    }
}

/// A buffer of points.
pub(super) struct Batch<'s, 'a, T: Real, const N: usize, P: Power<T>, R, O, V> {
    pub(super) bound: &'s Bound<'a, T, N, P>,
    pub(super) points: &'s [Vec3<T>],
    pub(super) normals: &'s [Vec3<T>],
    pub(super) eye: V,
    pub(super) out: &'s mut [O],
    /// Shade with `−normals[i]` (two-sided lighting's back faces, decision 23): exact, a
    /// sign per component, so the bits of one point at a time with the negated normal.
    pub(super) flip: bool,
    pub(super) knob: PhantomData<R>,
}

impl<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, O: Gather<T, N>, V: View<T>> Call
    for Batch<'_, '_, T, N, P, R, O, V>
{
    type Output = ();

    fn call<E: EffectSet, Lb: Lobe>(self) {
        let kernel = Kernel::<T, N, P, R, E, Lb> {
            b: self.bound,
            knobs: PhantomData,
        };
        kernel.batch(self.points, self.normals, self.flip, self.eye, self.out);
    }
}

/// The inputs of one point as nine scalars, for the out-of-line robust form: a `Vec3` passed
/// by value is copied through the stack as an 8- and a 4-byte integer, and the fast path then
/// read its components back from that copy at other offsets, with a store-forwarding stall
/// on every call. Stored and loaded as scalars, nothing is re-split. The viewer's vector is
/// the third, its tag beside (nothing for an eye's position, whether it is at infinity for a
/// [`Viewer`]); the robust form rebuilds the caller's [`View`] from them.
struct Inputs<T: Real, V: View<T>>([T; 9], V::Tag);

impl<T: Real, V: View<T>> Inputs<T, V> {
    #[inline(always)]
    fn new(p: Vec3<T>, n: Vec3<T>, eye: V) -> Self {
        let (e, tag) = eye.split();
        Self([p.x, p.y, p.z, n.x, n.y, n.z, e.x, e.y, e.z], tag)
    }

    #[inline(always)]
    fn get(&self, k: usize) -> Vec3<T> {
        Vec3::new(self.0[3 * k], self.0[3 * k + 1], self.0[3 * k + 2])
    }

    #[inline(always)]
    fn eye(&self) -> V {
        V::join(self.get(2), self.1)
    }
}

/// The kernel of one binding: the bound data, and every knob once, as a type — the scalar
/// `T`, the `N` bands, the power `P`, the normaliser `R`, the terms `E` and the lobe `Lb`.
/// Its methods add only the lane count `L` and `ROBUST` (the lane protocol of
/// `crate::math::lane`).
struct Kernel<'s, 'a, T: Real, const N: usize, P: Power<T>, R, E, Lb> {
    b: &'s Bound<'a, T, N, P>,
    knobs: PhantomData<(R, E, Lb)>,
}

// `Copy` whatever the knobs: they are types only.
impl<T: Real, const N: usize, P: Power<T>, R, E, Lb> Clone for Kernel<'_, '_, T, N, P, R, E, Lb> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T: Real, const N: usize, P: Power<T>, R, E, Lb> Copy for Kernel<'_, '_, T, N, P, R, E, Lb> {}

/// The per-lane state of one evaluation: the point, the unit normal and, with a specular
/// term, the unit vector towards the eye (three arrays each, contiguous per component: packed
/// loads, no shuffles), and the running total per band (for the light sums, the diffuse sum
/// in `total` and the specular sum in `spec`).
///
/// For `L = 1` the eye's direction is found only when a light first reaches the point from in
/// front (`v_done`): a point that no light faces never needs it. Its arithmetic is the same
/// whenever it runs, so the bits are those of the batch, which finds it for every lane first.
/// A viewer at infinity ([`Viewer::Infinite`]) gives every lane the same direction, its
/// vector normalised.
struct State<T, const N: usize, const L: usize, V> {
    p: Soa<T, L>,
    eye: V,
    n: Soa<T, L>,
    v: Soa<T, L>,
    v_ok: [bool; L],
    v_done: bool,
    total: [[T; L]; N],
    spec: [[T; L]; N],
}

impl<'s, T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: EffectSet, Lb: Lobe>
    Kernel<'s, '_, T, N, P, R, E, Lb>
{
    /// One point: the direct form, redone by the robust form where needed; a point that every
    /// light certainly faces away from ([`unlit`](Self::unlit)) is its ambient part at once.
    #[inline(always)]
    fn one<O: Gather<T, N>, V: View<T>>(self, point: Vec3<T>, normal: Vec3<T>, eye: V) -> O {
        let out = self.one_lit(point, normal, eye);
        self.with_lamps(out, point)
    }

    /// [`one`](Self::one) without the lights' ambient parts.
    #[inline(always)]
    fn one_lit<O: Gather<T, N>, V: View<T>>(self, point: Vec3<T>, normal: Vec3<T>, eye: V) -> O {
        let fx = E::EFFECTS;
        if (fx.diffuse || fx.specular) && self.unlit(point, normal) {
            return O::unlit(self.ambient());
        }
        let mut out = [O::ZERO; 1];
        let slow = self.lanes::<1, false, O, V>(move |_| point, move |_| normal, eye, &mut out);
        if slow[0] {
            self.robust::<O, V>(&Inputs::new(point, normal, eye))
        } else {
            out[0]
        }
    }

    /// The constant part (`E + I_a·R_a` for the terms the binding selected, summed when it was
    /// made), or 0 at compile time where `E` has neither term: a point's whole light when no
    /// light reaches it.
    #[inline(always)]
    fn ambient(self) -> Spectrum<T, N> {
        if E::EFFECTS.ambient || E::EFFECTS.emission {
            self.b.ambient
        } else {
            Spectrum::ZERO
        }
    }

    /// `R_a` where the lights' ambient parts are added (decision 20): set per binding, `None`
    /// at compile time where `E` leaves them out.
    #[inline(always)]
    fn lamps(self) -> Option<&'s Spectrum<T, N>> {
        if E::EFFECTS.light_ambient {
            self.b.lamps.as_ref()
        } else {
            None
        }
    }

    /// Whether every light is behind the surface at `point` by a margin that no rounding of
    /// the kernel can cross, tested on the unnormalised vectors before anything is
    /// normalised: then the kernel (direct or robust) finds `n̂·r̂ ≤ 0` for each light, and
    /// the point's light is exactly its ambient part (decision 1; the same bits as the
    /// kernel's, which adds nothing for such a light). A point that faces away from every
    /// light then costs a few multiplications instead of two or more normalisations (on a
    /// chip with software floating point, most of its cost).
    ///
    /// The test, per light with `l = position − point` (as the kernel rounds it) or the stored
    /// unit `r` of a directional light: `fl(n·l) < −k·fl(‖n‖₁·‖l‖₁)` and
    /// `fl(‖n‖₁·‖l‖₁) ≥ MIN_POSITIVE/ε`, with `k = 4·e + 8ε` and `e` the normaliser's
    /// per-component error ([`Normalizer::error`]). Why it suffices: `fl(n·l)` is within
    /// `γ₃·Σ|nᵢlᵢ| ≤ γ₃·‖n‖₁‖l‖₁` of `n·l` (the second condition keeps every product's
    /// underflow far below that margin), so `n·l < −(k − 4ε)·‖n‖₁‖l‖₁`; as
    /// `|n|·|l| ≤ ‖n‖₁‖l‖₁`, the exact cosine is below `−(4e + 4ε)`; the kernel's computed
    /// `n̂·r̂` is within `2√3·e + e² + 3.1ε < 4e + 4ε` of it (each unit vector's components
    /// within `e`, then a dot product of three terms), so it is negative. A non-finite value
    /// fails the test (a comparison with NaN, or `∞ < ∞`), a light at the point or a zero
    /// normal too (`‖n‖₁‖l‖₁ = 0`): the kernel decides those. A normaliser whose error is not
    /// known (`e = 1`, the trait's default) never passes it.
    #[inline(always)]
    fn unlit(self, point: Vec3<T>, normal: Vec3<T>) -> bool {
        let margin = T::from_f64(4.0 * R::error() + 8.0 * T::EPSILON.to_f64());
        let least = T::MIN_POSITIVE / T::EPSILON;
        let l1 = |v: Vec3<T>| v.x.abs() + v.y.abs() + v.z.abs();
        let n1 = l1(normal);
        self.b.lights.iter().all(|light| {
            let l = match *light.source() {
                Source::Directional { towards_light } => towards_light,
                Source::Point { position, .. } => position - point,
            };
            let scale = n1 * l1(l);
            normal.dot(l) < -(margin * scale) && scale >= least
        })
    }

    /// The robust form for one point, out of line: the rare case.
    #[cold]
    #[inline(never)]
    fn robust<O: Gather<T, N>, V: View<T>>(self, inputs: &Inputs<T, V>) -> O {
        let mut out = [O::ZERO; 1];
        let (point, normal, eye) = (inputs.get(0), inputs.get(1), inputs.eye());
        self.lanes::<1, true, O, V>(move |_| point, move |_| normal, eye, &mut out);
        out[0]
    }

    /// A buffer, in blocks of [`LANES`] points; lanes that need it are redone one by one.
    /// With `flip` every normal is negated as it is read.
    fn batch<O: Gather<T, N>, V: View<T>>(
        self,
        points: &[Vec3<T>],
        normals: &[Vec3<T>],
        flip: bool,
        eye: V,
        out: &mut [O],
    ) {
        let side = |n: Vec3<T>| if flip { -n } else { n };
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
            let mut block = [O::ZERO; LANES];
            let slow = self.lanes::<LANES, false, O, V>(
                |i| points[at(i)],
                |i| side(normals[at(i)]),
                eye,
                &mut block,
            );
            // The block's real lanes; those that need it are redone by the robust form.
            let lanes = o.iter_mut().zip(block).zip(slow).zip(p.iter().zip(n));
            for (((o, r), slow), (&p, &n)) in lanes {
                *o = if slow {
                    self.robust::<O, V>(&Inputs::new(p, side(n), eye))
                } else {
                    r
                };
            }
            // The lights' ambient parts, where the binding has them, in a loop of their own:
            // a check per lane in the loop above cost the light sums' batch a fifth of its
            // speed for a scene without them (measured).
            if self.lamps().is_some() {
                for (o, &p) in o.iter_mut().zip(p) {
                    *o = self.with_lamps(*o, p);
                }
            }
            start += count;
        }
    }

    /// The model's total for the terms of `E`, for `L` points at once; returns which lanes need
    /// the robust form (always none when `ROBUST`).
    ///
    /// Per band and light it adds `(I·R_d)·(f·λ) + (I·R_w)·(f·S)`. A term that is off
    /// contributes exactly what the full formula gives for data that makes it zero
    /// (`x + 0·y = x`, `1·x = x`), so results are bit-identical to evaluating every term; a
    /// light that gives a lane nothing (behind it, or at the point) adds `+0` there, which
    /// changes no bit either.
    ///
    /// Every per-lane step is a loop over `0..L` of straight-line code on that lane's values,
    /// so each lane's arithmetic is the same whatever `L` is.
    #[inline(always)]
    #[allow(
        clippy::needless_range_loop,
        reason = "lane loops index several arrays in step"
    )]
    fn lanes<const L: usize, const ROBUST: bool, O: Gather<T, N>, V: View<T>>(
        self,
        points: impl Fn(usize) -> Vec3<T>,
        normals: impl Fn(usize) -> Vec3<T>,
        eye: V,
        out: &mut [O; L],
    ) -> [bool; L] {
        let (b, fx) = (self.b, E::EFFECTS);
        let ambient = self.ambient();
        let mut slow = [false; L];
        if !(fx.diffuse || fx.specular) {
            *out = [O::unlit(ambient); L];
            return slow;
        }
        // The point, the unit normal and, with a specular term, the unit vector towards the
        // eye, per lane (for one point, the eye's direction when a light first needs it).
        let mut st = State::<T, N, L, V> {
            p: Soa::ZERO,
            eye,
            n: Soa::ZERO,
            v: Soa::ZERO,
            v_ok: [false; L],
            v_done: !fx.specular,
            total: [[T::ZERO; L]; N],
            spec: [[T::ZERO; L]; N],
        };
        let mut n_ok = [false; L];
        let mut n_slow = [false; L];
        for i in 0..L {
            let point = points(i);
            st.p.set(i, point);
            let u = lane::unit::<T, R, ROBUST>(normals(i));
            st.n.set(i, u.dir);
            (n_ok[i], n_slow[i]) = (u.found, u.slow);
            if fx.specular && L > 1 {
                slow[i] = st.eye_direction::<R, ROBUST>(i);
            }
        }
        if O::FROM_AMBIENT {
            for band in 0..N {
                st.total[band] = [ambient[band]; L];
            }
        }
        for light in b.lights {
            let intensity = light.intensity();
            // I·R first: the two free-range values. Multiplying a factor ≤ 1 first could round
            // an intermediate into the subnormal range, where it has lost relative accuracy,
            // and a large R would then carry that loss into a normal result (a fuzzer finding).
            let id: [T; N] = core::array::from_fn(|band| intensity[band] * b.diffuse[band]);
            // OpenGL's specular intensity (decision 20): `I_l` for the lecture's light.
            let specular = light.specular_intensity();
            let is: [T; N] = core::array::from_fn(|band| specular[band] * b.specular[band]);
            // The light kind is settled outside the lane loop, so that each loop is straight
            // line; the loop itself is written once.
            match *light.source() {
                Source::Directional { towards_light } => {
                    let to = lane::Found {
                        dir: towards_light,
                        len: T::ONE,
                        found: true,
                        slow: false,
                    };
                    // A directional light's spot factor is the same at every point
                    // (decision 16): 1 without a cone, found once per call (per block in a
                    // batch) with one; the binding borrows the lights and has nowhere to keep
                    // a factor per light.
                    let spot = if E::EFFECTS.spot && light.cone().is_some() {
                        light.spot(towards_light)
                    } else {
                        T::ONE
                    };
                    let once = move |_: usize, _: &lane::Found<T>| (spot, false);
                    self.light::<L, ROBUST, O>(&mut st, &mut slow, &id, &is, |_| to, once);
                }
                Source::Point {
                    position,
                    attenuation,
                } => {
                    let toward = |p: Vec3<T>| lane::toward::<T, R, ROBUST>(p, position);
                    // A spot light's factors come first, in a loop of their own (one call
                    // per lane, out of line); the light's body is then one loop for every
                    // positional light, multiplying by 1 without a cone. So a light without a
                    // cone keeps the straight line the compiler vectorises, and the body is not
                    // written out twice per kernel (which did not fit the Cortex-M0's flash).
                    // glTF's range window (decision 17, part of the attenuation term) is found
                    // in the same pre-pass in a batch, from the same distance, so that the body
                    // stays straight line; one point at a time it comes from the body's own
                    // distance (a branch per light: the chips' flash has no room for a second
                    // distance). The same distance either way, so the same bits;
                    // `f = (att·window)·spot`, as `Attenuation::factor` and `Light::reach`. A
                    // light without a cone or a range computes nothing for them.
                    let cone = light.cone().filter(|_| E::EFFECTS.spot);
                    let range = attenuation.range().filter(|_| E::EFFECTS.attenuation);
                    let (mut spots, mut windows) = ([T::ONE; L], [T::ONE; L]);
                    match (cone, range.filter(|_| L > 1)) {
                        (Some(cone), Some(r)) => {
                            for i in 0..L {
                                let to = toward(st.p.get(i));
                                (spots[i], windows[i]) =
                                    (cone.factor_towards(to.dir), window(to.len, r));
                            }
                        }
                        (Some(cone), None) => {
                            for (i, s) in spots.iter_mut().enumerate() {
                                *s = cone.factor_towards(toward(st.p.get(i)).dir);
                            }
                        }
                        (None, Some(r)) => {
                            for (i, w) in windows.iter_mut().enumerate() {
                                *w = window(toward(st.p.get(i)).len, r);
                            }
                        }
                        (None, None) => {}
                    }
                    let factor = |i: usize, to: &lane::Found<T>| {
                        let (f, slow) = if E::EFFECTS.attenuation {
                            attenuation.factor_lane::<ROBUST>(to.len)
                        } else {
                            (T::ONE, false)
                        };
                        let f = match range {
                            Some(r) if L == 1 => f * window(to.len, r),
                            Some(_) => f * windows[i],
                            None => f,
                        };
                        (if E::EFFECTS.spot { f * spots[i] } else { f }, slow)
                    };
                    self.light::<L, ROBUST, O>(&mut st, &mut slow, &id, &is, toward, factor);
                }
            }
        }
        for i in 0..L {
            // decision 5: no normal, no diffuse, no specular.
            let diffuse = core::array::from_fn(|band| st.total[band][i]);
            let specular = core::array::from_fn(|band| st.spec[band][i]);
            out[i] = if n_ok[i] {
                O::lit(ambient, diffuse, specular)
            } else {
                O::unlit(ambient)
            };
            // Without a normal nothing else matters; with one that needs the slow path, all
            // does.
            slow[i] = n_slow[i] | (n_ok[i] & slow[i]);
        }
        slow
    }

    /// `out` with the lights' ambient parts at `point` added (decision 20), where the binding
    /// has them: after every light's other terms, for one point and for each lane of a batch
    /// alike.
    #[inline(always)]
    fn with_lamps<O: Gather<T, N>>(self, out: O, point: Vec3<T>) -> O {
        match self.lamps() {
            Some(ra) => {
                let lights = self.b.lights;
                // One copy per pair of flags, so that a set without attenuation or cones
                // carries no code for them.
                out.with_lamps(|sum| match (E::EFFECTS.attenuation, E::EFFECTS.spot) {
                    (true, true) => lamps::<T, N, R, true, true>(lights, ra, point, sum),
                    (true, false) => lamps::<T, N, R, true, false>(lights, ra, point, sum),
                    (false, true) => lamps::<T, N, R, false, true>(lights, ra, point, sum),
                    (false, false) => lamps::<T, N, R, false, false>(lights, ra, point, sum),
                })
            }
            None => out,
        }
    }

    /// Adds one light to every lane: `toward` finds the direction and distance from a lane's
    /// point, `factor` the attenuation for that distance times lane `i`'s spot factor (and
    /// whether it needs the robust form).
    #[inline(always)]
    fn light<const L: usize, const ROBUST: bool, O: Gather<T, N>>(
        self,
        st: &mut State<T, N, L, impl View<T>>,
        slow: &mut [bool; L],
        id: &[T; N],
        is: &[T; N],
        toward: impl Fn(Vec3<T>) -> lane::Found<T>,
        factor: impl Fn(usize, &lane::Found<T>) -> (T, bool),
    ) {
        for (i, slow) in slow.iter_mut().enumerate() {
            let to = toward(st.p.get(i));
            *slow |= to.slow | self.add::<L, ROBUST, O>(st, i, to, &factor, id, is);
        }
    }

    /// Adds a light's contribution to lane `i`'s total; returns whether the lane needs the
    /// robust form for it.
    #[inline(always)]
    fn add<const L: usize, const ROBUST: bool, O: Gather<T, N>>(
        self,
        st: &mut State<T, N, L, impl View<T>>,
        i: usize,
        to: lane::Found<T>,
        factor: &impl Fn(usize, &lane::Found<T>) -> (T, bool),
        id: &[T; N],
        is: &[T; N],
    ) -> bool {
        let fx = E::EFFECTS;
        let n = st.n.get(i);
        let n_dot_r = n.dot(to.dir);
        // decision 1: a light behind or grazing gives neither diffuse nor specular light.
        let front = to.found & (n_dot_r > T::ZERO);
        // One point at a time, a light that gives nothing is skipped (it would add +0) before
        // its attenuation factor and, for the first light, before the eye's direction; in a
        // batch the lanes run in step and select instead. Diffuse alone is not worth a branch
        // (about half the lights of a curved surface are behind it, at random).
        if L == 1 && !(if fx.specular { front } else { to.found }) {
            return false;
        }
        let mut slow = false;
        if L == 1 && !st.v_done {
            st.v_done = true;
            slow |= st.eye_direction::<R, ROBUST>(i);
        }
        let (f, f_slow) = factor(i, &to);
        slow |= f_slow & to.found;
        let (v, v_ok) = (st.v.get(i), st.v_ok[i]);
        let lambert = cosine_factor(n_dot_r);
        let spec = if fx.specular {
            let (base, s) = Lb::base::<T, R, ROBUST>(n, to.dir, v, n_dot_r, P::HIGHLIGHT);
            let lit = front & v_ok;
            let p = P::pow(&self.b.nu, base);
            slow |= s & lit;
            if lit { p } else { T::ZERO }
        } else {
            T::ZERO
        };
        // The per-light factors, all in [0, 1] (or up to 1/c0 for OpenGL attenuation); a lane
        // without the light gets 0 by a select (its f may be NaN).
        let (w_diffuse, w_specular) = if fx.attenuation || fx.spot {
            (f * lambert, f * spec)
        } else {
            (lambert, spec)
        };
        let (w_diffuse, w_specular) = if to.found {
            (w_diffuse, w_specular)
        } else {
            (T::ZERO, T::ZERO)
        };
        for band in 0..N {
            if O::APART {
                // For the light sums the binding's coefficients are 1: `id` and `is` are each
                // light's `I`.
                if fx.diffuse {
                    st.total[band][i] += id[band] * w_diffuse;
                }
                if fx.specular {
                    st.spec[band][i] += is[band] * w_specular;
                }
            } else {
                st.total[band][i] += match (fx.diffuse, fx.specular) {
                    (true, true) => id[band] * w_diffuse + is[band] * w_specular,
                    (true, false) => id[band] * w_diffuse,
                    (false, _) => is[band] * w_specular,
                };
            }
        }
        slow
    }
}

impl<T: Real, const N: usize, const L: usize, V: View<T>> State<T, N, L, V> {
    /// Finds lane `i`'s unit vector towards the viewer (decision 19: from the point to the
    /// eye, or the direction of a viewer at infinity); returns whether it needs the robust
    /// form.
    #[inline(always)]
    fn eye_direction<R: Normalizer<T>, const ROBUST: bool>(&mut self, i: usize) -> bool {
        let e = match self.eye.viewer() {
            Viewer::Local(eye) => lane::toward::<T, R, ROBUST>(self.p.get(i), eye),
            Viewer::Infinite(d) => lane::unit::<T, R, ROBUST>(d),
        };
        self.v.set(i, e.dir);
        self.v_ok[i] = e.found;
        e.slow
    }
}

/// The lights' ambient parts (decision 20) added to `sum` in light order: each light's
/// `(a·R_a)·f` with its factor `f` (the normaliser `R`'s direction and distance, then the
/// attenuation and the cone where `ATT` and `SPOT` say: the lit kernel's factor), nothing where the
/// light has no direction at `point` (it needs no normal). Out of line, one copy per scalar,
/// band count and normaliser, called once per point after the kernel: the kernels are many,
/// and the Cortex-M0's flash holds them only without a copy each (measured); one point and
/// a batch add the same numbers in the same order.
#[inline(never)]
fn lamps<T: Real, const N: usize, R: Normalizer<T>, const ATT: bool, const SPOT: bool>(
    lights: &[crate::Light<T, N>],
    ra: &Spectrum<T, N>,
    point: Vec3<T>,
    mut sum: [T; N],
) -> [T; N] {
    for light in lights {
        let a = light.ambient_intensity();
        if a.is_zero() {
            continue;
        }
        let f = match *light.source() {
            // Neither attenuation nor a cone: f = 1 wherever the light has a direction, which
            // `direction_to` finds exactly where the point is finite and not the light's
            // (validated, finite) position (two distinct floats never subtract to 0).
            Source::Point { position, .. } if !ATT && !SPOT => {
                if !(point.is_finite() && position != point) {
                    continue;
                }
                T::ONE
            }
            Source::Directional { towards_light } if SPOT => light.spot(towards_light),
            Source::Directional { .. } => T::ONE,
            Source::Point {
                position,
                attenuation,
            } => {
                let Some((dir, d)) = point.direction_to_with::<R>(position) else {
                    continue;
                };
                let f = if ATT { attenuation.factor(d) } else { T::ONE };
                if SPOT { f * light.spot(dir) } else { f }
            }
        };
        for band in 0..N {
            sum[band] += (a[band] * ra[band]) * f;
        }
    }
    sum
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
