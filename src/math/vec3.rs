//! [`Vec3`]: a point or direction in 3-space, with an overflow-safe length.

use crate::Real;
use crate::math::normalizer::{ExactSqrt, Normalizer};
use core::ops::{Add, Mul, Neg, Sub};

/// A 3-vector of [`Real`] components: a point (`P`, a light position, the eye) or a direction
/// (`n_P`, `r_l`, `v`, `s_l` of section 7.2).
///
/// ```
/// use phong::Vec3;
/// let v = Vec3::new(3.0_f32, 0.0, 4.0);
/// assert_eq!(v.length(), 5.0);
/// assert_eq!(v.normalize(), Vec3::new(0.6, 0.0, 0.8));
/// assert_eq!(Vec3::<f32>::ZERO.try_normalize(), None);
/// assert_eq!(<[f32; 3]>::from(Vec3::from([1.0, 2.0, 3.0])), [1.0, 2.0, 3.0]);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec3<T> {
    /// x component.
    pub x: T,
    /// y component.
    pub y: T,
    /// z component.
    pub z: T,
}

impl<T: Real> Vec3<T> {
    /// `(0, 0, 0)`.
    pub const ZERO: Self = Self::new(T::ZERO, T::ZERO, T::ZERO);
    /// `(1, 1, 1)`.
    pub const ONE: Self = Self::new(T::ONE, T::ONE, T::ONE);
    /// The unit x axis.
    pub const X: Self = Self::new(T::ONE, T::ZERO, T::ZERO);
    /// The unit y axis.
    pub const Y: Self = Self::new(T::ZERO, T::ONE, T::ZERO);
    /// The unit z axis.
    pub const Z: Self = Self::new(T::ZERO, T::ZERO, T::ONE);

    /// The vector `(x, y, z)`.
    #[inline]
    #[must_use]
    pub const fn new(x: T, y: T, z: T) -> Self {
        Self { x, y, z }
    }

    /// `(v, v, v)`.
    #[inline]
    #[must_use]
    pub const fn splat(v: T) -> Self {
        Self::new(v, v, v)
    }

    /// Dot product `a·b = aₓbₓ + a_yb_y + a_zb_z` (the lecture's `aᵀ·b`).
    #[inline]
    #[must_use]
    pub fn dot(self, other: Self) -> T {
        self.x * other.x + self.y * other.y + self.z * other.z
    }

    /// Each component converted exactly to f64 (for error bounds computed in f64).
    #[inline]
    pub(crate) fn to_f64(self) -> Vec3<f64> {
        Vec3::new(self.x.to_f64(), self.y.to_f64(), self.z.to_f64())
    }

    /// `‖v‖²` computed directly; overflows or underflows for extreme components (use
    /// [`length`](Self::length) when that matters).
    #[inline]
    #[must_use]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// The largest absolute component, `max(|x|, |y|, |z|)` (NaN components may be dropped).
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> T {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// `true` when every component is finite.
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// Euclidean length `‖v‖₂`, overflow- and underflow-safe.
    ///
    /// - Components whose squares stay in the normal range take the direct path `√(v·v)`.
    /// - Otherwise the vector is scaled by its largest component first, so the result is
    ///   accurate for every representable length, from the smallest subnormal to `MAX`
    ///   (a length above `MAX` gives `+∞`).
    /// - NaN in, NaN out.
    ///
    /// Accuracy: at most 2 ulp on the direct path, 3 ulp on the scaled path.
    #[inline]
    #[must_use]
    pub fn length(self) -> T {
        let l2 = self.length_squared();
        if in_direct_range(l2) {
            return l2.sqrt();
        }
        // A finite vector takes the scaled path's length (0 for the zero vector); for one that
        // is not finite, √(v·v) is already the answer (∞, or NaN where a component is NaN).
        if self.is_finite() {
            self.normalize_scaled().1
        } else {
            l2.sqrt()
        }
    }

    /// The unit direction from `self` to `target` and the distance between them, or `None`
    /// when they coincide (or either is not finite).
    ///
    /// Safe where `target − self` overflows (points near `±MAX`): the difference is then
    /// formed at half scale, so the direction stays exact and the distance may be `+∞`.
    ///
    /// ```
    /// use phong::Vec3;
    /// let (dir, d) = Vec3::new(1.0_f32, 1.0, 1.0).direction_to(Vec3::new(1.0, 1.0, 3.0)).unwrap();
    /// assert_eq!((dir, d), (Vec3::Z, 2.0));
    /// let far = Vec3::new(f32::MAX, 0.0, 0.0);
    /// assert_eq!(far.direction_to(-far).unwrap().0, -Vec3::X);
    /// assert!(Vec3::<f32>::ONE.direction_to(Vec3::ONE).is_none());
    /// ```
    #[inline]
    #[must_use]
    pub fn direction_to(self, target: Self) -> Option<(Self, T)> {
        self.direction_to_with::<ExactSqrt>(target)
    }

    /// [`direction_to`](Self::direction_to) with the inverse square root strategy `R`.
    #[inline]
    #[must_use]
    pub fn direction_to_with<R: Normalizer<T>>(self, target: Self) -> Option<(Self, T)> {
        let diff = target - self;
        let l2 = diff.length_squared();
        let (dir, len) = if in_direct_range(l2) {
            R::unit_and_length(diff, l2)
        } else {
            self.direction_to_slow(target)
        };
        found(dir, len)
    }

    /// The slow paths of [`direction_to`](Self::direction_to): the scaled normalisation and,
    /// where the difference overflowed, the same at half scale. Length 0 means "no direction".
    ///
    /// It returns a plain pair rather than an `Option`: an out-of-line function returning
    /// `Option<(Vec3<f32>, f32)>` does so through memory, and LLVM then routed the fast path's
    /// result through the same stack slot, with a store-forwarding stall on every call.
    #[cold]
    #[inline(never)]
    fn direction_to_slow(self, target: Self) -> (Self, T) {
        let (dir, len) = (target - self).normalize_scaled();
        if len > T::ZERO || !(self.is_finite() && target.is_finite()) {
            return (dir, len);
        }
        let (dir, half) = (target * T::HALF - self * T::HALF).normalize_scaled();
        (dir, half * T::TWO)
    }

    /// The unit vector in the direction of `self` together with the original length, or `None`
    /// when no direction can be formed (zero, infinite or NaN components).
    ///
    /// The robust core of [`try_normalize`](Self::try_normalize), used by the evaluator for
    /// `r_l = (L − P)/‖L − P‖` where the distance `d_l` is needed as well. Overflow- and
    /// underflow-safe like [`length`](Self::length); the returned length may be `+∞` when it
    /// exceeds `MAX` (the direction is still exact then).
    ///
    /// ```
    /// use phong::Vec3;
    /// let (dir, len) = Vec3::new(0.0_f32, 1e-40, 0.0).normalize_and_length().unwrap();
    /// assert_eq!(dir, Vec3::Y);
    /// assert!((len - 1e-40).abs() <= 1e-45);
    /// assert!(Vec3::new(f32::NAN, 0.0, 1.0).normalize_and_length().is_none());
    /// ```
    #[inline]
    #[must_use]
    pub fn normalize_and_length(self) -> Option<(Self, T)> {
        self.normalize_and_length_with::<ExactSqrt>()
    }

    /// [`normalize_and_length`](Self::normalize_and_length) with the inverse square root
    /// strategy `R` on the direct path (the scaled path is exact whatever `R`).
    #[inline]
    #[must_use]
    pub fn normalize_and_length_with<R: Normalizer<T>>(self) -> Option<(Self, T)> {
        let l2 = self.length_squared();
        let (dir, len) = if in_direct_range(l2) {
            R::unit_and_length(self, l2)
        } else {
            self.normalize_scaled()
        };
        found(dir, len)
    }

    /// The slow path of [`normalize_and_length`](Self::normalize_and_length), out of line so the
    /// common case stays small: scaled by the largest component first. Length 0 means "no
    /// direction" (zero, infinite or NaN input); a plain pair for the reason given at
    /// [`direction_to_slow`](Self::direction_to_slow).
    #[cold]
    #[inline(never)]
    fn normalize_scaled(self) -> (Self, T) {
        let none = (Self::ZERO, T::ZERO);
        let m = self.max_abs();
        if !(m > T::ZERO) || !m.is_finite() {
            return none;
        }
        let u = self.div_each(m);
        let lu2 = u.length_squared();
        // u has a component of magnitude 1, so lu2 is in [1, 3] unless a component was NaN.
        if !(lu2 >= T::ONE) {
            return none;
        }
        let lu = lu2.sqrt();
        (u.div_each(lu), m * lu)
    }

    /// The unit vector in the direction of `self`, or `None` for a zero, infinite or NaN vector.
    /// Overflow- and underflow-safe: every representable non-zero length normalises.
    ///
    /// Accuracy: each component within 1.5 ε of the exact unit vector (measured, see the
    /// precision table); the result's length is within `2ε` of 1.
    #[inline]
    #[must_use]
    pub fn try_normalize(self) -> Option<Self> {
        self.try_normalize_with::<ExactSqrt>()
    }

    /// [`try_normalize`](Self::try_normalize) with the inverse square root strategy `R`.
    #[inline]
    #[must_use]
    pub fn try_normalize_with<R: Normalizer<T>>(self) -> Option<Self> {
        self.normalize_and_length_with::<R>().map(|(dir, _)| dir)
    }

    /// The unit vector in the direction of `self`, or [`ZERO`](Self::ZERO) when there is none
    /// (zero, infinite or NaN input). Never NaN, never panics.
    #[inline]
    #[must_use]
    pub fn normalize(self) -> Self {
        self.try_normalize().unwrap_or(Self::ZERO)
    }

    /// `true` when `|‖v‖ − 1| ≤ tolerance`.
    #[inline]
    #[must_use]
    pub fn is_normalized_within(self, tolerance: T) -> bool {
        (self.length() - T::ONE).abs() <= tolerance
    }

    /// Divides each component by `d`, rounding once per component (correctly rounded, unlike
    /// a multiplication by `1/d`; dividing by the largest component makes it exactly ±1).
    #[inline]
    fn div_each(self, d: T) -> Self {
        Self::new(self.x / d, self.y / d, self.z / d)
    }
}

/// The term functions' precondition, checked in debug builds only: `v` has unit length
/// within [`UNIT_TOLERANCE`](crate::UNIT_TOLERANCE). `what` names the argument in the message.
#[inline]
#[track_caller]
pub(crate) fn debug_assert_unit<T: Real>(v: Vec3<T>, what: &str) {
    debug_assert!(
        v.is_normalized_within(T::from_f64(crate::UNIT_TOLERANCE)),
        "{what} must have unit length, got {v:?}"
    );
}

/// `Some((dir, len))` for a found direction (`len > 0`), else `None`.
#[inline]
fn found<T: Real>(dir: Vec3<T>, len: T) -> Option<(Vec3<T>, T)> {
    if len > T::ZERO {
        Some((dir, len))
    } else {
        None
    }
}

/// `true` when `√l2` of an unscaled vector is accurate: `l2` finite and large enough that its
/// dominant square is a normal number (`l2 ≥ MIN_POSITIVE/ε`), so no significant bits were lost
/// to underflow or overflow.
#[inline]
pub(crate) fn in_direct_range<T: Real>(l2: T) -> bool {
    l2.within(T::MIN_POSITIVE / T::EPSILON, T::MAX)
}

impl<T: Real> Add for Vec3<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<T: Real> Sub for Vec3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<T: Real> Neg for Vec3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

impl<T: Real> Mul<T> for Vec3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}

impl<T> From<[T; 3]> for Vec3<T> {
    #[inline]
    fn from([x, y, z]: [T; 3]) -> Self {
        Self { x, y, z }
    }
}

impl<T> From<Vec3<T>> for [T; 3] {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        [v.x, v.y, v.z]
    }
}

/// Widening, exact: every f32 is an f64.
///
/// ```
/// use phong::Vec3;
/// assert_eq!(Vec3::<f64>::from(Vec3::new(0.1_f32, 2.0, -3.0)), Vec3::new(f64::from(0.1_f32), 2.0, -3.0));
/// ```
impl From<Vec3<f32>> for Vec3<f64> {
    #[inline]
    fn from(v: Vec3<f32>) -> Self {
        Self::new(f64::from(v.x), f64::from(v.y), f64::from(v.z))
    }
}

/// `Vec3<f32>`.
pub type Vec3f = Vec3<f32>;
/// `Vec3<f64>`.
pub type Vec3d = Vec3<f64>;

#[cfg(test)]
mod tests {
    use super::Vec3;
    use crate::Real;

    fn extremes<T: Real>() {
        let tiny = T::MIN_POSITIVE * T::EPSILON; // smallest subnormal
        let v = Vec3::new(tiny, T::ZERO, T::ZERO);
        assert_eq!(v.length(), tiny);
        assert_eq!(v.try_normalize(), Some(Vec3::X));
        let big = Vec3::new(T::MAX, T::MAX, T::ZERO);
        assert_eq!(big.length(), T::from_f64(f64::INFINITY)); // √2·MAX is not representable
        let (dir, _) = big.normalize_and_length().unwrap();
        assert!(dir.is_normalized_within(T::TWO * T::EPSILON));
        assert_eq!(Vec3::<T>::ZERO.normalize(), Vec3::ZERO);
        assert_eq!(
            Vec3::new(T::from_f64(f64::NAN), T::ONE, T::ONE).try_normalize(),
            None
        );
        assert_eq!(
            Vec3::new(T::from_f64(f64::INFINITY), T::ONE, T::ONE).try_normalize(),
            None
        );
        assert!(
            !Vec3::new(T::from_f64(f64::NAN), T::ONE, T::ONE)
                .length()
                .is_finite()
        );
    }

    #[test]
    #[cfg(debug_assertions)]
    #[should_panic(expected = "lambert: to_light must have unit length")]
    fn term_functions_check_unit_length_in_debug_builds() {
        let _ = crate::lambert(Vec3::<f32>::Z, Vec3::new(0.0, 0.0, 2.0));
    }

    #[test]
    fn extremes_f32() {
        extremes::<f32>();
    }

    #[test]
    fn extremes_f64() {
        extremes::<f64>();
    }
}
