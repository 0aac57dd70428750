//! 7.2.3 angle-dependent (specular) reflection: Phong, and the Blinn–Phong variant.

use crate::math::normalizer::{ExactSqrt, Normalizer};
use crate::math::power::{Base, Exact, Highlight, Power};
use crate::math::vec3::debug_assert_unit;
use crate::model::mirror::mirror_with;
use crate::{Real, Vec3};

/// Which specular lobe a [`Material`](crate::Material) uses.
///
/// - [`Phong`](Self::Phong) (the lecture, 7.2.3): `S = clamp(v·s, 0, 1)^ν`, `s = 2(n·r)n − r`.
/// - [`BlinnPhong`](Self::BlinnPhong) (an optional variant): `S = clamp(n·h, 0, 1)^ν`,
///   `h = normalize(r + v)` — what OpenGL's fixed-function pipeline uses. For the same ν its
///   highlight is broader than Phong's (roughly, Phong's ν matches Blinn–Phong's 4ν).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum Specular {
    /// The lecture's model, around the mirror direction.
    // (Discriminant 1, not 0: a new material's model sits beside its four `false` effect
    // flags, and five zero bytes in a row become a `memclr` call on a Cortex-M0, whose
    // routine is 192 bytes a fixed-point firmware otherwise does without.)
    #[default]
    Phong = 1,
    /// Around the half vector between light and eye.
    BlinnPhong,
}

/// Phong's specular factor `S = clamp(v·s, 0, 1)^ν` with `s = 2(n·r)n − r`, and `S = 0` when
/// the light is not in front of the surface (`n·r ≤ 0`) (7.2.3, [decisions 1–3](crate#decisions-where-the-lecture-is-silent)).
///
/// The specular light of one source is `S · I_l · R_w`.
///
/// # Panics
/// In debug builds only (a `debug_assert!`), when a vector that must have unit length does not
/// (within [`UNIT_TOLERANCE`](crate::UNIT_TOLERANCE)); release builds never panic.
///
/// Preconditions: `normal`, `to_light` and `to_eye` have unit length (`debug_assert!` within
/// [`UNIT_TOLERANCE`](crate::UNIT_TOLERANCE)); `shininess` ν finite and `≥ 0`.
///
/// - `v = s`: 1 (the centre of the highlight). `v·s ≤ 0`: 0 (for ν > 0).
/// - `v·s` rounded above 1 is clamped to 1 first, so a large ν cannot amplify light.
/// - ν = 0: 1 wherever the light is in front, including `v·s ≤ 0` (`x⁰ = 1`).
/// - light behind or grazing (`n·r ≤ 0`): 0, whatever ν.
///
/// Evaluated with the [`Stable`](Highlight::Stable) highlight and the [`Exact`] power:
/// `exp(ν·log1p(−h))` with `h = |v − s|²/(|v|² + |s|²)`, so the error grows like `√ν·ε`
/// rather than `ν·ε` (see the crate's precision table for measured figures).
///
/// ```
/// use phong::{phong, Vec3};
/// let n = Vec3::new(0.0_f64, 0.0, 1.0);
/// let r = Vec3::new(1.0, 0.0, 1.0).normalize();
/// let mirror = Vec3::new(-1.0, 0.0, 1.0).normalize();
/// assert!((phong(n, r, mirror, 40.0) - 1.0).abs() < 1e-13); // v = s, up to rounding
/// assert_eq!(phong(n, -r, mirror, 40.0), 0.0);            // light behind
/// assert_eq!(phong(n, r, r, 0.0), 1.0);                   // ν = 0
/// let half_way = phong(n, r, n, 5.0);                     // 45° off the mirror direction
/// assert!((half_way - 0.5_f64.sqrt().powi(5)).abs() < 1e-15);
/// ```
#[inline]
#[must_use]
pub fn phong<T: Real>(normal: Vec3<T>, to_light: Vec3<T>, to_eye: Vec3<T>, shininess: T) -> T {
    specular_factor::<T, Exact, PhongLobe>(normal, to_light, to_eye, shininess)
}

/// Blinn–Phong's specular factor `S = clamp(n·h, 0, 1)^ν` with `h = normalize(r + v)`, and
/// `S = 0` when `n·r ≤ 0` (the optional variant).
///
/// # Panics
/// As [`phong`]: in debug builds only, for a vector that is not of unit length.
///
/// Preconditions as for [`phong`].
///
/// - `v = r = n`: 1. Light and eye exactly opposite (`r + v = 0`, no half vector): the cosine
///   is taken as 0, so `S = 0` for ν > 0 and 1 for ν = 0.
///
/// ```
/// use phong::{blinn_phong, Vec3};
/// let n = Vec3::new(0.0_f32, 0.0, 1.0);
/// let r = Vec3::new(1.0, 0.0, 1.0).normalize();
/// let mirror = Vec3::new(-1.0, 0.0, 1.0).normalize();
/// assert!((blinn_phong(n, r, mirror, 40.0) - 1.0).abs() < 1e-5); // h = n
/// assert_eq!(blinn_phong(n, -r, mirror, 40.0), 0.0);
/// assert_eq!(blinn_phong(n, n, n, 128.0), 1.0);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong<T: Real>(
    normal: Vec3<T>,
    to_light: Vec3<T>,
    to_eye: Vec3<T>,
    shininess: T,
) -> T {
    specular_factor::<T, Exact, BlinnPhongLobe>(normal, to_light, to_eye, shininess)
}

/// The shared body of the two public factors.
#[inline]
fn specular_factor<T: Real, P: Power<T>, L: Lobe>(n: Vec3<T>, r: Vec3<T>, v: Vec3<T>, nu: T) -> T {
    debug_assert_unit(n, "normal");
    debug_assert_unit(r, "to_light");
    debug_assert_unit(v, "to_eye");
    let n_dot_r = n.dot(r);
    if !(n_dot_r > T::ZERO) {
        return T::ZERO;
    }
    P::pow(
        &P::prepare(nu),
        L::base::<T, ExactSqrt, true>(n, r, v, n_dot_r, P::HIGHLIGHT).0,
    )
}

/// The base of the power for the cosine between the unit directions `a` and `b`.
///
/// [`Highlight::Stable`]: `h = |a − b|²/(|a|² + |b|²)`. Since `|a − b|² = |a|² + |b|² − 2a·b`,
/// this is `1 − a·b/((|a|² + |b|²)/2)`, and `(|a|² + |b|²)/2 = |a||b| + (|a| − |b|)²/2`, so it
/// is `1 − cos∠(a, b)` up to `O(ε²)`: the lengths' rounding enters relatively, not absolutely.
/// The division by `x = |a|² + |b|² ≈ 2` is done as a multiplication by `1 − x/4`, exact to
/// `O((x − 2)²)`, which for unit vectors within [`UNIT_TOLERANCE`](crate::UNIT_TOLERANCE) is
/// below `3·10⁻⁹` relative.
#[inline]
fn cosine_base<T: Real>(a: Vec3<T>, b: Vec3<T>, formula: Highlight) -> Base<T> {
    match formula {
        Highlight::Stable => {
            // x = |a|² + |b|² = 2 + δ with |δ| of a few ε for unit inputs, and
            // 1/x = (1 − x/4)·(1 + O(δ²)): a multiplication instead of a division.
            let d = a - b;
            let x = a.dot(a) + b.dot(b);
            Base::from_one_minus_cos(d.dot(d) * (T::ONE - x * T::HALF * T::HALF))
        }
        Highlight::Naive => Base::from_cos(a.dot(b)),
    }
}

/// A specular lobe as a type, so the evaluator's kernel is compiled for one of them.
/// (Public in a private module: nameable by the crate's public traits, not by users.)
pub trait Lobe {
    /// The lobe's power base for unit `n`, `r`, `v` with `n·r > 0`, and whether the lane
    /// code's direct path could not decide it (see `Vec3::unit_lane`).
    fn base<T: Real, R: Normalizer<T>, const ROBUST: bool>(
        n: Vec3<T>,
        r: Vec3<T>,
        v: Vec3<T>,
        n_dot_r: T,
        formula: Highlight,
    ) -> (Base<T>, bool);
}

/// The cosine `v·s`, `s = 2(n·r)n − r`.
pub struct PhongLobe;

impl Lobe for PhongLobe {
    #[inline]
    fn base<T: Real, R: Normalizer<T>, const ROBUST: bool>(
        n: Vec3<T>,
        r: Vec3<T>,
        v: Vec3<T>,
        n_dot_r: T,
        formula: Highlight,
    ) -> (Base<T>, bool) {
        (cosine_base(v, mirror_with(n, r, n_dot_r), formula), false)
    }
}

/// The cosine `n·h`, `h = normalize(r + v)`; no half vector (`r = −v`) counts as cosine 0.
pub struct BlinnPhongLobe;

impl Lobe for BlinnPhongLobe {
    #[inline]
    fn base<T: Real, R: Normalizer<T>, const ROBUST: bool>(
        n: Vec3<T>,
        r: Vec3<T>,
        v: Vec3<T>,
        _n_dot_r: T,
        formula: Highlight,
    ) -> (Base<T>, bool) {
        let h = crate::math::lane::unit::<T, R, ROBUST>(r + v);
        let base = if h.found {
            cosine_base(n, h.dir, formula)
        } else {
            Base::from_cos(T::ZERO)
        };
        (base, h.slow)
    }
}
