//! 7.2.2 diffuse reflection (Lambert's cosine law).

use crate::math::vec3::debug_assert_unit;
use crate::{Real, Vec3};

/// Lambert's cosine factor `max(0, n·r)`, limited to `[0, 1]` (7.2.2).
///
/// The diffuse light of one source is `lambert(n, r) · I_l · R_d`; it does not depend on the
/// eye. Lambert's law holds for φ ≤ 90°, so a light behind the surface gives 0 rather than
/// negative light ([decision 1](crate#decisions-where-the-lecture-is-silent)), and rounding above 1 for unit inputs is cut back to 1.
///
/// # Panics
/// In debug builds only (a `debug_assert!`), when a vector that must have unit length does not
/// (within [`UNIT_TOLERANCE`](crate::UNIT_TOLERANCE)); release builds never panic.
///
/// Preconditions: `normal` and `to_light` have unit length (`debug_assert!` within
/// [`UNIT_TOLERANCE`](crate::UNIT_TOLERANCE)).
///
/// - `r = n`: 1. `r ⊥ n` (grazing): 0. `n·r < 0` (behind): 0.
///
/// Accuracy: within `2ε` (absolute) of `max(0, cos φ)` of the given vectors.
///
/// ```
/// use phong::{lambert, Vec3};
/// let n = Vec3::new(0.0_f32, 0.0, 1.0);
/// assert_eq!(lambert(n, n), 1.0);
/// assert_eq!(lambert(n, Vec3::X), 0.0);
/// assert_eq!(lambert(n, -n), 0.0);
/// let r = Vec3::new(1.0, 0.0, 3.0_f32.sqrt()).normalize(); // 30° from the normal
/// assert!((lambert(n, r) - 0.866_025_4).abs() < 1e-6);
/// ```
#[inline]
#[must_use]
pub fn lambert<T: Real>(normal: Vec3<T>, to_light: Vec3<T>) -> T {
    debug_assert_unit(normal, "lambert: normal");
    debug_assert_unit(to_light, "lambert: to_light");
    cosine_factor(normal.dot(to_light))
}

/// `clamp(n·r, 0, 1)` for a known `n·r`.
#[inline]
pub(crate) fn cosine_factor<T: Real>(n_dot_r: T) -> T {
    n_dot_r.clamp(T::ZERO, T::ONE)
}
