//! Two-sided lighting: a front and a back material bound to one scene, and the side the
//! viewer sees, as OpenGL's `GL_LIGHT_MODEL_TWO_SIDE`.

use super::shader::Shader;
use crate::math::normalizer::{ExactSqrt, Normalizer};
use crate::math::power::{FastPow, Power};
use crate::shade::selection::{FromData, Selection};
use crate::{Error, Material, Real, Scene, Separate, Spectrum, Vec3, View};

/// Which side of a surface the viewer sees: the front, which the normal points out of, or the
/// back. The caller knows (a rasteriser's facing, from the winding of the projected polygon,
/// as GL decides it); phong does not guess it from the normal and the eye.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// The side the normal points out of: the front material and `n`.
    Front,
    /// The other side: the back material and `−n`.
    Back,
}

/// Two-sided lighting (OpenGL's `GL_LIGHT_MODEL_TWO_SIDE`, [decision
/// 23](crate#decisions-where-the-lecture-is-silent)): a front and a back material bound to one
/// scene. A front face is shaded with the front material and its normal `n`, a back face with
/// the back material and `−n` (the normal of the side it shows), each with every knob and term
/// of a [`Shader`] and with exactly its bits: `shade(Side::Back, p, n, eye)` is
/// `back().shade(p, −n, eye)`.
///
/// Made by [`Scene::two_sided`]; the knobs apply to both sides. A scene with only front faces
/// (one-sided lighting, GL's default) is [`Scene::shader`]: nothing of this type runs.
///
/// ```
/// use phong::{Light, Material, Rgb, Scene, Side, Vec3};
/// let lights = [Light::directional(Vec3::new(0.0_f64, 0.0, -1.0), Rgb::splat(1.0))?];
/// let scene = Scene::new(Rgb::splat(0.0), &lights)?;
/// let outside = Material::new(Rgb::splat(0.0), Rgb::from([1.0, 0.0, 0.0]), Rgb::splat(0.0), 1.0)?;
/// let inside = Material::new(Rgb::splat(0.0), Rgb::from([0.0, 0.0, 0.5]), Rgb::splat(0.0), 1.0)?;
/// let sides = scene.two_sided(&outside, &inside);
/// // The light is below the surface (n = +z): the front gets nothing, the back all of it.
/// let eye = Vec3::new(0.0, 0.0, -3.0);
/// assert_eq!(sides.shade(Side::Front, Vec3::ZERO, Vec3::Z, eye).0, [0.0; 3]);
/// assert_eq!(sides.shade(Side::Back, Vec3::ZERO, Vec3::Z, eye).0, [0.0, 0.0, 0.5]);
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct TwoSided<
    'a,
    T: Real,
    const N: usize,
    P: Power<T> = FastPow,
    R: Normalizer<T> = ExactSqrt,
    E: Selection = FromData,
> {
    front: Shader<'a, T, N, P, R, E>,
    back: Shader<'a, T, N, P, R, E>,
}

impl<'a, T: Real, const N: usize> Scene<'a, T, N> {
    /// `front` and `back` bound to this scene with the default knobs, for two-sided lighting
    /// ([`TwoSided`]; each binding as [`shader`](Self::shader) makes it, settled once).
    #[must_use]
    pub fn two_sided(&self, front: &Material<T, N>, back: &Material<T, N>) -> TwoSided<'a, T, N> {
        TwoSided {
            front: self.shader(front),
            back: self.shader(back),
        }
    }
}

impl<'a, T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>
    TwoSided<'a, T, N, P, R, E>
{
    /// Both sides with the power strategy `Q` ([`Shader::power`]).
    #[must_use]
    pub fn power<Q: Power<T>>(self) -> TwoSided<'a, T, N, Q, R, E> {
        TwoSided {
            front: self.front.power(),
            back: self.back.power(),
        }
    }

    /// Both sides with the normaliser `Q` ([`Shader::normalizer`]).
    #[must_use]
    pub fn normalizer<Q: Normalizer<T>>(self) -> TwoSided<'a, T, N, P, Q, E> {
        TwoSided {
            front: self.front.normalizer(),
            back: self.back.normalizer(),
        }
    }

    /// Both sides evaluating the terms `F` ([`Shader::effects`]).
    #[must_use]
    pub fn effects<F: Selection>(self) -> TwoSided<'a, T, N, P, R, F> {
        TwoSided {
            front: self.front.effects(),
            back: self.back.effects(),
        }
    }

    /// Both sides at the reference grade ([`Shader::reference`]).
    #[must_use]
    pub fn reference(self) -> TwoSided<'a, T, N, crate::Exact, ExactSqrt, E> {
        TwoSided {
            front: self.front.reference(),
            back: self.back.reference(),
        }
    }

    /// The front material's binding (it takes the normal as given).
    #[must_use]
    pub const fn front(&self) -> &Shader<'a, T, N, P, R, E> {
        &self.front
    }

    /// The back material's binding (it takes the back face's own normal, `−n`).
    #[must_use]
    pub const fn back(&self) -> &Shader<'a, T, N, P, R, E> {
        &self.back
    }

    /// The side's binding.
    #[inline(always)]
    const fn binding(&self, side: Side) -> &Shader<'a, T, N, P, R, E> {
        match side {
            Side::Front => &self.front,
            Side::Back => &self.back,
        }
    }

    /// The side's binding and the normal it takes.
    #[inline(always)]
    fn at(&self, side: Side, normal: Vec3<T>) -> (&Shader<'a, T, N, P, R, E>, Vec3<T>) {
        let n = if side == Side::Back { -normal } else { normal };
        (self.binding(side), n)
    }

    /// The light leaving `point` of the side `side` towards `eye`: [`Shader::shade`] of that
    /// side's binding with `normal` for the front and `−normal` for the back (the same bits;
    /// the contract of [`Scene::shade`]).
    #[inline]
    #[must_use]
    pub fn shade(
        &self,
        side: Side,
        point: Vec3<T>,
        normal: Vec3<T>,
        eye: impl View<T>,
    ) -> Spectrum<T, N> {
        let (shader, n) = self.at(side, normal);
        shader.shade(point, n, eye)
    }

    /// [`Shader::shade_separate`] of the side, as [`shade`](Self::shade).
    #[inline]
    #[must_use]
    pub fn shade_separate(
        &self,
        side: Side,
        point: Vec3<T>,
        normal: Vec3<T>,
        eye: impl View<T>,
    ) -> Separate<T, N> {
        let (shader, n) = self.at(side, normal);
        shader.shade_separate(point, n, eye)
    }

    /// A buffer of one side's points: `out[i] = self.shade(side, points[i], normals[i],
    /// eye)`, with exactly those bits, at the speed of [`Shader::shade_batch`] (the back's
    /// normals are negated as the kernel reads them; nothing is copied).
    ///
    /// # Errors
    /// The three slices differ in length ([`Problem::LengthMismatch`](crate::Problem)); `out`
    /// is then left untouched.
    pub fn shade_batch(
        &self,
        side: Side,
        points: &[Vec3<T>],
        normals: &[Vec3<T>],
        eye: impl View<T>,
        out: &mut [Spectrum<T, N>],
    ) -> Result<(), Error> {
        self.binding(side)
            .gather_batch(points, normals, side == Side::Back, eye, out)
    }

    /// [`shade_separate`](Self::shade_separate) for a buffer of one side's points, with
    /// exactly those bits.
    ///
    /// # Errors
    /// As [`shade_batch`](Self::shade_batch).
    pub fn shade_separate_batch(
        &self,
        side: Side,
        points: &[Vec3<T>],
        normals: &[Vec3<T>],
        eye: impl View<T>,
        out: &mut [Separate<T, N>],
    ) -> Result<(), Error> {
        self.binding(side)
            .gather_batch(points, normals, side == Side::Back, eye, out)
    }

    /// Decision 9's bound at `point` for the side's material ([`Shader::bound`]).
    #[must_use]
    pub fn bound(&self, side: Side, point: Vec3<T>) -> Spectrum<T, N> {
        self.binding(side).bound(point)
    }

    /// The error bound of [`shade`](Self::shade) for the side ([`Shader::tolerance`] of its
    /// binding at its normal).
    #[must_use]
    pub fn tolerance(
        &self,
        side: Side,
        point: Vec3<T>,
        normal: Vec3<T>,
        eye: impl View<T>,
    ) -> Spectrum<T, N> {
        let (shader, n) = self.at(side, normal);
        shader.tolerance(point, n, eye)
    }

    /// Compares another implementation's result for the side with [`shade`](Self::shade)'s:
    /// [`Shader::check`] of the side's binding at its normal, so within `their_error·ε·B` plus
    /// [`tolerance`](Self::tolerance).
    ///
    /// # Errors
    /// The first band outside, as a [`Mismatch`](crate::Mismatch); for a back face its
    /// `normal` is `−normal`, the one shaded, so that the case replays on
    /// [`back()`](Self::back).
    ///
    /// ```
    /// use phong::{Light, Material, Rgb, Scene, Side, Vec3};
    /// let lights = [Light::directional(Vec3::new(0.0_f64, 0.0, -1.0), Rgb::splat(1.0))?];
    /// let scene = Scene::new(Rgb::splat(0.0), &lights)?;
    /// let outside = Material::new(Rgb::splat(0.0), Rgb::splat(0.5), Rgb::splat(0.0), 1.0)?;
    /// let inside = Material::new(Rgb::splat(0.0), Rgb::splat(0.25), Rgb::splat(0.0), 1.0)?;
    /// let sides = scene.two_sided(&outside, &inside);
    /// let (p, n, eye) = (Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 0.0, -3.0));
    /// // The back face, lit from below: 0.25, and a port that lit the front's 0 is caught.
    /// assert!(sides.check(Side::Back, p, n, eye, Rgb::splat(0.25), 4.0).is_ok());
    /// let wrong = sides.check(Side::Back, p, n, eye, Rgb::splat(0.0), 4.0).unwrap_err();
    /// assert_eq!((wrong.band, wrong.normal), (0, -n));
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn check(
        &self,
        side: Side,
        point: Vec3<T>,
        normal: Vec3<T>,
        eye: impl View<T>,
        theirs: Spectrum<T, N>,
        their_error: f64,
    ) -> Result<(), crate::Mismatch<'a, T, N>> {
        let (shader, n) = self.at(side, normal);
        shader.check(point, n, eye, theirs, their_error)
    }
}
