//! Where the viewer is: at a position (the lecture's eye, OpenGL's local viewer) or at
//! infinity in a fixed direction (OpenGL's default, `GL_LIGHT_MODEL_LOCAL_VIEWER` false).

use crate::{Real, Vec3};

/// The viewer of a shading call: the eye's position, or a direction towards a viewer at
/// infinity ([decision 19](crate#decisions-where-the-lecture-is-silent)).
///
/// The unit vector `v` towards the viewer (7.2.3) is `normalize(eye − P)` for
/// [`Local`](Self::Local), different at every point, and `normalize(d)` for
/// [`Infinite`](Self::Infinite), the same at every point: OpenGL's infinite viewer, whose
/// `d = (0, 0, 1)` in eye coordinates ([`Viewer::GL_INFINITE`]). Each shading call takes
/// either a plain [`Vec3`] (the eye's position, as before) or a `Viewer` ([`View`]).
///
/// Preconditions: none. `d` need not have unit length (the evaluator normalises it, once per
/// call, as it normalises `eye − P` per point); a zero or non-finite `d` is a degenerate
/// viewer, as an eye at `P` or a non-finite eye is ([decision
/// 5](crate#decisions-where-the-lecture-is-silent)): no specular light, the other terms stay.
///
/// Accuracy: the same as for an eye's position, which rounds `eye − P` before normalising;
/// `d` is normalised as given.
///
/// ```
/// use phong::{Light, Material, Rgb, Scene, Vec3, Viewer};
/// let sun = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Rgb::splat(1.0))?];
/// let scene = Scene::new(Rgb::splat(0.0), &sun)?;
/// let m = Material::new(Rgb::splat(0.0), Rgb::splat(0.0), Rgb::splat(1.0), 50.0)?;
/// let shader = scene.shader(&m);
/// // A viewer at infinity straight above: the highlight of an overhead sun on a flat floor
/// // is everywhere, where a near eye sees it at one spot only.
/// let (n, far) = (Vec3::Z, Viewer::GL_INFINITE);
/// for x in [-100.0, 0.0, 100.0] {
///     assert!((shader.shade(Vec3::new(x, 0.0, 0.0), n, far)[0] - 1.0).abs() < 1e-5);
/// }
/// let eye = Vec3::new(0.0, 0.0, 1.0);
/// assert!(shader.shade(Vec3::new(100.0, 0.0, 0.0), n, eye)[0] < 1e-6);
/// // An infinite viewer in direction d is a local one at P + d, bit for bit, where
/// // `(P + d) − P` rounds to d.
/// let p = Vec3::new(0.25, 0.5, 0.0);
/// let d = Vec3::new(0.5, 0.0, 1.0);
/// assert_eq!(shader.shade(p, n, Viewer::Infinite(d)), shader.shade(p, n, p + d));
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Viewer<T> {
    /// The eye at this position (the lecture's viewer; OpenGL's local viewer).
    Local(Vec3<T>),
    /// A viewer at infinity in this direction from every point (OpenGL's infinite viewer).
    Infinite(Vec3<T>),
}

impl<T: Real> Viewer<T> {
    /// OpenGL's infinite viewer: the direction `(0, 0, 1)` in eye coordinates (GL 2.1
    /// §2.14.1, `GL_LIGHT_MODEL_LOCAL_VIEWER` false, the default).
    ///
    /// ```
    /// use phong::{Vec3, Viewer};
    /// assert_eq!(Viewer::<f32>::GL_INFINITE, Viewer::Infinite(Vec3::Z));
    /// ```
    pub const GL_INFINITE: Self = Self::Infinite(Vec3::Z);

    /// The unit vector `v` towards the viewer from `point` and the distance (1 for a viewer
    /// at infinity), or `None` for a degenerate viewer ([decision
    /// 5](crate#decisions-where-the-lecture-is-silent)): what the evaluator uses, in `T`.
    ///
    /// ```
    /// use phong::{Vec3, Viewer};
    /// let p = Vec3::new(1.0_f64, 0.0, 0.0);
    /// assert_eq!(Viewer::Local(Vec3::new(1.0, 0.0, 2.0)).toward(p), Some((Vec3::Z, 2.0)));
    /// assert_eq!(Viewer::Infinite(Vec3::new(0.0, 0.0, 3.0)).toward(p), Some((Vec3::Z, 1.0)));
    /// assert_eq!(Viewer::Infinite(Vec3::ZERO).toward(p), None);
    /// ```
    #[must_use]
    pub fn toward(self, point: Vec3<T>) -> Option<(Vec3<T>, T)> {
        match self {
            Self::Local(eye) => point.direction_to(eye),
            Self::Infinite(d) => d.normalize_and_length().map(|(v, _)| (v, T::ONE)),
        }
    }
}

impl From<Viewer<f32>> for Viewer<f64> {
    /// The same viewer in f64, exactly.
    fn from(viewer: Viewer<f32>) -> Self {
        match viewer {
            Viewer::Local(e) => Self::Local(e.into()),
            Viewer::Infinite(d) => Self::Infinite(d.into()),
        }
    }
}

impl<T> From<Vec3<T>> for Viewer<T> {
    /// The eye at this position.
    fn from(eye: Vec3<T>) -> Self {
        Self::Local(eye)
    }
}

/// What a shading call takes for its viewer: a [`Vec3`] (the eye's position, the lecture's
/// form) or a [`Viewer`]. Sealed; the kernel is compiled per type, so a call with a plain
/// position carries no code for a viewer at infinity.
pub trait View<T: Real>: Copy + sealed::Sealed {
    /// The viewer this value stands for.
    fn viewer(self) -> Viewer<T>;

    /// What the value holds beside its vector: nothing for a [`Vec3`], whether it is at
    /// infinity for a [`Viewer`] (the kernel's robust form carries the vector as scalars and
    /// this beside them, so that a position costs it nothing more).
    #[doc(hidden)]
    type Tag: Copy;

    /// The vector and the tag.
    #[doc(hidden)]
    fn split(self) -> (Vec3<T>, Self::Tag);

    /// The value back from [`split`](Self::split)'s parts.
    #[doc(hidden)]
    fn join(vector: Vec3<T>, tag: Self::Tag) -> Self;
}

impl<T: Real> View<T> for Vec3<T> {
    #[inline(always)]
    fn viewer(self) -> Viewer<T> {
        Viewer::Local(self)
    }

    type Tag = ();

    #[inline(always)]
    fn split(self) -> (Vec3<T>, ()) {
        (self, ())
    }

    #[inline(always)]
    fn join(vector: Vec3<T>, (): ()) -> Self {
        vector
    }
}

impl<T: Real> View<T> for Viewer<T> {
    #[inline(always)]
    fn viewer(self) -> Viewer<T> {
        self
    }

    /// Whether the viewer is at infinity.
    type Tag = bool;

    #[inline(always)]
    fn split(self) -> (Vec3<T>, bool) {
        match self {
            Self::Local(e) => (e, false),
            Self::Infinite(d) => (d, true),
        }
    }

    #[inline(always)]
    fn join(vector: Vec3<T>, infinite: bool) -> Self {
        if infinite {
            Self::Infinite(vector)
        } else {
            Self::Local(vector)
        }
    }
}

mod sealed {
    /// Only the crate's viewer types.
    pub trait Sealed {}
    impl<T> Sealed for crate::Vec3<T> {}
    impl<T> Sealed for super::Viewer<T> {}
}
