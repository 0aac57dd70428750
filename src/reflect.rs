//! 7.2.3 the mirror direction ("Spiegelgesetz": angle of incidence = angle of reflection).

use crate::vec3::debug_assert_unit;
use crate::{Real, Vec3};

/// Mirror direction of `to_light` about `normal`: `s = 2(n·r)n − r` (7.2.3).
///
/// Preconditions: `normal` has unit length (checked by `debug_assert!` within
/// [`UNIT_TOLERANCE`](crate::UNIT_TOLERANCE)). `to_light` may have any length: `|s| = |r|`.
///
/// - `r = n` gives `s = n`; `r ⊥ n` gives `s = −r` (grazing light).
/// - A light behind the surface (`n·r < 0`) gives a mirror direction below the surface too;
///   the evaluator never uses it (decision 1).
/// - Reflecting twice gives `r` back (within rounding).
///
/// Accuracy: each component within `3ε·|r|` of the exact mirror image of the given `r` about
/// the given `n`.
///
/// ```
/// use phong::{reflect, Vec3};
/// let n = Vec3::new(0.0_f64, 0.0, 1.0);
/// let r = Vec3::new(1.0, 0.0, 1.0).normalize();
/// let s = reflect(n, r);
/// assert!((s.x + r.x).abs() < 1e-15 && (s.z - r.z).abs() < 1e-15);
/// assert_eq!(reflect(n, n), n);
/// assert_eq!(reflect(n, Vec3::X), -Vec3::X);
/// ```
#[inline]
#[must_use]
pub fn reflect<T: Real>(normal: Vec3<T>, to_light: Vec3<T>) -> Vec3<T> {
    debug_assert_unit(normal, "reflect: normal");
    mirror(normal, to_light, normal.dot(to_light))
}

/// `s = 2(n·r)n − r` for a known `n·r` (the evaluator has it already from the diffuse term).
#[inline]
pub(crate) fn mirror<T: Real>(n: Vec3<T>, r: Vec3<T>, n_dot_r: T) -> Vec3<T> {
    n * (T::TWO * n_dot_r) - r
}
