//! 7.2.1 ambient light.

use crate::{Real, Spectrum};

/// Ambient light reflected at P: `I_a(P) = I_a · R_a` per band (7.2.1).
///
/// Independent of the point, the normal, the eye and every light: the same for all pixels of
/// an object. Exact up to one rounding per band.
///
/// ```
/// use phong::{ambient, Spectrum};
/// let scene_ambient = Spectrum::from([0.2_f32, 0.2, 0.4]);
/// let coefficient = Spectrum::from([1.0, 0.5, 0.0]);
/// assert_eq!(<[f32; 3]>::from(ambient(scene_ambient, coefficient)), [0.2, 0.1, 0.0]);
/// ```
#[inline]
#[must_use]
pub fn ambient<T: Real, const N: usize>(
    scene_ambient: Spectrum<T, N>,
    coefficient: Spectrum<T, N>,
) -> Spectrum<T, N> {
    scene_ambient * coefficient
}
