//! 7.2.3 the mirror direction ("Spiegelgesetz": angle of incidence = angle of reflection).

use crate::math::vec3::debug_assert_unit;
use crate::{Real, Vec3};

/// Mirror direction of `to_light` about `normal`: `s = 2(n·r)n − r` (7.2.3).
///
/// Both vectors point *away* from the surface: `to_light` towards the light, the result
/// towards where the mirrored light goes. This is not GLSL's or glam's `reflect(I, N) =
/// I − 2(N·I)N`, which takes the *incident* direction (towards the surface) first: for the same
/// geometry `mirror(n, r) = −reflect(r, n)`.
///
/// # Panics
/// In debug builds only, when `normal` is not of unit length within
/// [`UNIT_TOLERANCE`](crate::UNIT_TOLERANCE) (a `debug_assert!`; release builds never panic).
///
/// Preconditions: `normal` has unit length. `to_light` may have any length: `|s| = |r|`.
///
/// - `r = n` gives `s = n`; `r ⊥ n` gives `s = −r` (grazing light).
/// - A light behind the surface (`n·r < 0`) gives a mirror direction below the surface too;
///   the evaluator never uses it ([decision 1](crate#decisions-where-the-lecture-is-silent)).
/// - Mirroring twice gives `r` back (within rounding).
///
/// Accuracy: each component within `3ε·|r|` of the exact mirror image of the given `r` about
/// the given `n`.
///
/// ```
/// use phong::{mirror, Vec3};
/// let n = Vec3::new(0.0_f64, 0.0, 1.0);
/// let r = Vec3::new(1.0, 0.0, 1.0).normalize();
/// let s = mirror(n, r);
/// assert!((s.x + r.x).abs() < 1e-15 && (s.z - r.z).abs() < 1e-15);
/// assert_eq!(mirror(n, n), n);
/// assert_eq!(mirror(n, Vec3::X), -Vec3::X);
/// ```
#[inline]
#[must_use]
pub fn mirror<T: Real>(normal: Vec3<T>, to_light: Vec3<T>) -> Vec3<T> {
    debug_assert_unit(normal, "mirror: normal");
    mirror_with(normal, to_light, normal.dot(to_light))
}

/// The former name of [`mirror`], which reads like GLSL's `reflect(I, N)` with its opposite
/// sign and argument order.
///
/// # Panics
/// As [`mirror`]: in debug builds only, for a `normal` that is not of unit length.
///
/// ```
/// #![allow(deprecated)]
/// use phong::{mirror, reflect, Vec3};
/// let r = Vec3::new(0.6_f32, 0.0, 0.8);
/// assert_eq!(reflect(Vec3::Z, r), mirror(Vec3::Z, r));
/// ```
#[deprecated(
    since = "0.2.0",
    note = "renamed to `mirror`: GLSL's `reflect(I, N)` has the opposite sign and argument order"
)]
#[inline]
#[must_use]
pub fn reflect<T: Real>(normal: Vec3<T>, to_light: Vec3<T>) -> Vec3<T> {
    mirror(normal, to_light)
}

/// `s = 2(n·r)n − r` for a known `n·r` (the evaluator has it already from the diffuse term).
#[inline]
pub(crate) fn mirror_with<T: Real>(n: Vec3<T>, r: Vec3<T>, n_dot_r: T) -> Vec3<T> {
    n * (T::TWO * n_dot_r) - r
}
