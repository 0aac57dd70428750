//! 7.2.4 distance attenuation, in the lecture's clamped variant and OpenGL's, and glTF's range
//! window ([decision 17](crate#decisions-where-the-lecture-is-silent)).

use crate::Real;
use crate::model::error::{Error, Field, Problem, check_coefficient, value_limit};

/// Which form of the attenuation factor a light uses (7.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum Falloff {
    /// The lecture's heuristic `min(1/(c0 + c1·d + c2·d²), 1)`: never amplifies.
    Clamped,
    /// OpenGL's `1/(c0 + c1·d + c2·d²)` without the min; amplifies near the light when `c0 < 1`.
    #[cfg_attr(feature = "serde", serde(rename = "opengl"))]
    OpenGl,
}

/// Distance attenuation coefficients `c_{l,0}`, `c_{l,1}`, `c_{l,2}` of one positional light
/// and its [`Falloff`] (7.2.4), validated at construction.
///
/// - `c2` alone gives the inverse-square law (7.1): [`INVERSE_SQUARE`](Self::INVERSE_SQUARE).
/// - `c0` keeps the intensity from varying too strongly near the light.
/// - `c1` increases the variation further away.
///
/// ```
/// use phong::Attenuation;
/// let a = Attenuation::clamped(1.0_f32, 0.0, 0.25).unwrap();
/// assert_eq!(a.factor(0.0), 1.0);
/// assert_eq!(a.factor(2.0), 0.5);
/// let gl = Attenuation::opengl(0.5_f32, 0.0, 0.0).unwrap();
/// assert_eq!(gl.factor(3.0), 2.0);                          // OpenGL amplifies
/// assert!(Attenuation::opengl(0.0_f32, 0.0, 1.0).is_err()); // would be 1/0 at d = 0
/// assert_eq!(Attenuation::<f64>::NONE.factor(1e300), 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attenuation<T> {
    constant: T,
    linear: T,
    quadratic: T,
    /// 1 for [`Falloff::Clamped`], `MAX` for [`Falloff::OpenGl`]: the lecture's min,
    /// applied branch-free (for OpenGL the factor never exceeds `1/c0 ≤ value_limit < MAX`).
    cap: T,
    /// glTF's range `r` (`KHR_lights_punctual`), if the light has one: the factor is then
    /// multiplied by the window `clamp(1 − (d/r)⁴, 0, 1)`.
    range: Option<T>,
}

/// Widening, exact, with the same [`Falloff`] (valid: f64's limits are wider).
///
/// ```
/// use phong::{Attenuation, Falloff};
/// let gl = Attenuation::<f64>::from(Attenuation::opengl(0.5_f32, 0.1, 0.0)?);
/// assert_eq!((gl.falloff(), gl.constant(), gl.factor(0.0)), (Falloff::OpenGl, 0.5, 2.0));
/// # Ok::<(), phong::Error>(())
/// ```
impl From<Attenuation<f32>> for Attenuation<f64> {
    fn from(a: Attenuation<f32>) -> Self {
        Self {
            constant: f64::from(a.constant),
            linear: f64::from(a.linear),
            quadratic: f64::from(a.quadratic),
            cap: if a.cap == 1.0 { 1.0 } else { f64::MAX },
            range: a.range.map(f64::from),
        }
    }
}

impl<T: Real> Attenuation<T> {
    /// No attenuation: `c = (1, 0, 0)`, the factor is exactly 1 at every distance.
    pub const NONE: Self = Self {
        constant: T::ONE,
        linear: T::ZERO,
        quadratic: T::ZERO,
        cap: T::ONE,
        range: None,
    };

    /// The inverse-square law (7.1) with the lecture's clamp: `c = (0, 0, 1)`, `min(1/d², 1)`.
    pub const INVERSE_SQUARE: Self = Self {
        constant: T::ZERO,
        linear: T::ZERO,
        quadratic: T::ONE,
        cap: T::ONE,
        range: None,
    };

    /// The lecture's clamped factor `min(1/(c0 + c1·d + c2·d²), 1)`.
    ///
    /// # Errors
    /// A coefficient that is NaN, ±∞, negative or above [`value_limit`]; all three 0.
    pub fn clamped(constant: T, linear: T, quadratic: T) -> Result<Self, Error> {
        Self::checked(constant, linear, quadratic, T::ONE)
    }

    /// OpenGL's factor `1/(c0 + c1·d + c2·d²)` without the clamp (OpenGL's
    /// `GL_CONSTANT_ATTENUATION`, `GL_LINEAR_ATTENUATION`, `GL_QUADRATIC_ATTENUATION`).
    /// Choose `c0 ≥ 1` to prevent amplification, as the lecture remarks.
    ///
    /// # Errors
    /// As [`clamped`](Self::clamped), and `c0` must be at least `1/value_limit` so that the
    /// largest factor, `1/c0` at `d = 0`, is finite and bounded (this rejects `c0 = 0`).
    pub fn opengl(constant: T, linear: T, quadratic: T) -> Result<Self, Error> {
        let a = Self::checked(constant, linear, quadratic, T::MAX)?;
        let min = T::ONE / value_limit::<T>();
        if !(constant >= min) {
            return Err(Error::new(
                Field::AttenuationConstant,
                None,
                constant.to_f64(),
                Problem::TooSmall { min: min.to_f64() },
            ));
        }
        Ok(a)
    }

    fn checked(constant: T, linear: T, quadratic: T, cap: T) -> Result<Self, Error> {
        let constant = check_coefficient(Field::AttenuationConstant, None, constant)?;
        let linear = check_coefficient(Field::AttenuationLinear, None, linear)?;
        let quadratic = check_coefficient(Field::AttenuationQuadratic, None, quadratic)?;
        if constant == T::ZERO && linear == T::ZERO && quadratic == T::ZERO {
            return Err(Error::new(
                Field::AttenuationConstant,
                None,
                0.0,
                Problem::AllZero,
            ));
        }
        Ok(Self {
            constant,
            linear,
            quadratic,
            cap,
            range: None,
        })
    }

    /// This attenuation with glTF's range `range` (`KHR_lights_punctual`'s `range`): the
    /// factor is multiplied by the window `clamp(1 − (d/r)⁴, 0, 1)` ([`window`](Self::window)),
    /// which is 1 at the light, falls smoothly and is 0 from `d = r` on. The window applies to
    /// either falloff (glTF's lights, [`gltf`](crate::gltf), take the lecture's inverse square),
    /// replacing any range it had
    /// ([decision 17](crate#decisions-where-the-lecture-is-silent)).
    ///
    /// # Errors
    /// A range that is NaN or ±∞ ([`Problem::NotFinite`]) or not above 0
    /// ([`Problem::NotPositive`]), as [`Field::AttenuationRange`].
    ///
    /// ```
    /// use phong::{Attenuation, Field, Problem};
    /// let a = Attenuation::clamped(1.0_f64, 0.0, 0.0)?.with_range(2.0)?;
    /// assert_eq!((a.factor(0.0), a.factor(1.0), a.factor(2.0)), (1.0, 1.0 - 1.0 / 16.0, 0.0));
    /// assert!(!a.is_none()); // the window lowers it
    /// let e = Attenuation::<f32>::NONE.with_range(0.0).unwrap_err();
    /// assert_eq!((e.field(), e.problem()), (Field::AttenuationRange, Problem::NotPositive));
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn with_range(self, range: T) -> Result<Self, Error> {
        let problem = if !range.is_finite() {
            Some(Problem::NotFinite)
        } else if !(range > T::ZERO) {
            Some(Problem::NotPositive)
        } else {
            None
        };
        if let Some(problem) = problem {
            return Err(Error::new(
                Field::AttenuationRange,
                None,
                range.to_f64(),
                problem,
            ));
        }
        Ok(Self {
            range: Some(range),
            ..self
        })
    }

    /// glTF's range, if this attenuation has one ([`with_range`](Self::with_range)).
    #[must_use]
    pub const fn range(&self) -> Option<T> {
        self.range
    }

    /// glTF's range window at distance `d`: `clamp(1 − (d/r)⁴, 0, 1)`, evaluated as
    /// `1 − t²·t²` with `t = d/r`; 1 without a range. Total like [`factor`](Self::factor): a
    /// negative or NaN `d` is taken as 0, a `d/r` that overflows gives 0.
    ///
    /// Accuracy: absolute, the [precision table](crate::precision)'s `Attenuation::window`
    /// row (`t` and its two squares rounded once each, `t⁴ ≤ 1` wherever the window is not
    /// 0, and the subtraction); the window is continuous, 0 at `d = r`, so a distance off by a
    /// relative `δ` moves it by at most `4δ`.
    #[inline]
    #[must_use]
    pub fn window(&self, distance: T) -> T {
        match self.range {
            Some(r) => window(distance, r),
            None => T::ONE,
        }
    }

    /// `c_{l,0}`.
    #[must_use]
    pub const fn constant(&self) -> T {
        self.constant
    }
    /// `c_{l,1}`.
    #[must_use]
    pub const fn linear(&self) -> T {
        self.linear
    }
    /// `c_{l,2}`.
    #[must_use]
    pub const fn quadratic(&self) -> T {
        self.quadratic
    }

    /// Which variant this is.
    #[must_use]
    pub fn falloff(&self) -> Falloff {
        if self.cap == T::ONE {
            Falloff::Clamped
        } else {
            Falloff::OpenGl
        }
    }

    /// `true` when the factor is exactly 1 at every distance (`c1 = c2 = 0`, the constant
    /// term cannot lower it and there is no range), so the evaluator can leave attenuation
    /// out.
    #[must_use]
    pub fn is_none(&self) -> bool {
        self.range.is_none()
            && self.linear == T::ZERO
            && self.quadratic == T::ZERO
            && (self.constant == T::ONE || (self.cap == T::ONE && self.constant <= T::ONE))
    }

    /// The largest value the factor takes: 1 for the clamped variant, `1/c0` for OpenGL's (a
    /// range's window, at most 1, does not raise it).
    #[must_use]
    pub fn max_factor(&self) -> T {
        (T::ONE / self.constant).min(self.cap)
    }

    /// The attenuation factor `f_l` at distance `d = ‖P − L_l‖₂` (7.2.4), times the range's
    /// [`window`](Self::window) if it has one.
    ///
    /// Precondition: `d ≥ 0`. Total for every input all the same: a negative or NaN `d` is
    /// taken as 0, `+∞` as `MAX`.
    ///
    /// - Clamped: in `(0, 1]` for finite `d` (0 only where the exact value underflows), 1
    ///   wherever `c0 + c1·d + c2·d² ≤ 1`, including `d = 0` with `c0 = 0`.
    /// - OpenGL: `1/(c0 + c1·d + c2·d²)`, at most `1/c0`.
    /// - Non-increasing in `d`.
    /// - Where `c0 + c1·d + c2·d²` overflows (inverse-square at `d = 10²⁰` in f32), it is
    ///   evaluated scaled by `ε²`, so the result is the correctly scaled tiny (possibly
    ///   subnormal) factor instead of 0.
    ///
    /// Accuracy: within 3 ulp of the exact factor for the given `d` where the result is normal;
    /// with a range, the window's error ([`window`](Self::window)) times the factor besides.
    #[inline]
    #[must_use]
    pub fn factor(&self, distance: T) -> T {
        // Without a range the window is 1, and `f·1 = f` exactly.
        self.unwindowed(distance) * self.window(distance)
    }

    /// The factor without the range's window ([`factor`](Self::factor) for an attenuation
    /// without a range).
    #[inline]
    pub(crate) fn unwindowed(&self, distance: T) -> T {
        self.factor_lane::<true>(distance).0
    }

    /// The factor without the range's window in the lane protocol of `crate::math::lane`: `(f, slow)`. `ROBUST = false`:
    /// the direct form only, straight-line; `slow` where its denominator overflowed (the robust
    /// path must decide). `ROBUST = true`: [`factor`](Self::factor), never `slow`. Same bits
    /// where both decide.
    #[inline]
    pub(crate) fn factor_lane<const ROBUST: bool>(&self, distance: T) -> (T, bool) {
        let d = distance.max(T::ZERO).min(T::MAX);
        let den = self.constant + d * (self.linear + self.quadratic * d);
        let direct = den <= T::MAX;
        let f = if ROBUST && !direct {
            self.factor_scaled(d)
        } else {
            T::ONE / den
        };
        (f.min(self.cap), !ROBUST && !direct)
    }

    /// `s / (s·c0 + d·(s·c1 + s·c2·d))` with `s = ε²`: the same value as the direct form, where
    /// that is finite (scaling by a power of two is exact), without its overflow.
    #[cold]
    #[inline(never)]
    fn factor_scaled(&self, d: T) -> T {
        let s = T::EPSILON * T::EPSILON;
        let den = self.constant * s + d * (self.linear * s + self.quadratic * s * d);
        s / den
    }
}

/// glTF's range window `clamp(1 − (d/r)⁴, 0, 1)` for `r > 0` ([`Attenuation::window`]);
/// straight-line, so that the kernel's loop of a light with a range vectorises.
#[inline]
pub(crate) fn window<T: Real>(distance: T, range: T) -> T {
    let t = distance.max(T::ZERO).min(T::MAX) / range;
    let t2 = t * t;
    (T::ONE - t2 * t2).max(T::ZERO)
}

/// The attenuation factor `f_l(P)` of `attenuation` at `distance` (7.2.4); the same as
/// [`Attenuation::factor`].
///
/// ```
/// use phong::{attenuation, Attenuation};
/// let a = Attenuation::clamped(0.0_f64, 0.0, 1.0).unwrap(); // inverse square
/// assert_eq!(attenuation(&a, 4.0), 1.0 / 16.0);
/// assert_eq!(attenuation(&a, 0.5), 1.0);                   // clamped
/// ```
#[inline]
#[must_use]
pub fn attenuation<T: Real>(attenuation: &Attenuation<T>, distance: T) -> T {
    attenuation.factor(distance)
}
