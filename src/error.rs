//! The construction error (SPEC decision 7) and the checks behind it.

use crate::{Real, Spectrum, Vec3};
use core::fmt;

/// What was wrong with a value passed to a constructor.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Problem {
    /// NaN or ±∞.
    NotFinite,
    /// Below 0.
    Negative,
    /// All three attenuation coefficients are 0 (the factor would be undefined everywhere).
    AllZero,
    /// Above the largest value that keeps every product of the model finite
    /// (see [`value_limit`]).
    TooLarge {
        /// The largest accepted value.
        limit: f64,
    },
    /// Below the smallest accepted value (OpenGL attenuation's `c0`, so that `1/c0` is finite).
    TooSmall {
        /// The smallest accepted value.
        min: f64,
    },
    /// A direction of length 0: no direction can be formed.
    ZeroLength,
    /// [`Shader::shade_batch`](crate::Shader::shade_batch) was given slices of different
    /// lengths (nothing was written).
    LengthMismatch {
        /// `points.len()`.
        points: usize,
        /// `normals.len()`.
        normals: usize,
        /// `out.len()`.
        out: usize,
    },
}

/// A rejected constructor argument: which field, which band or light, which value, and why.
///
/// ```
/// use phong::{Material, Problem, Spectrum};
/// let err = Material::new(Spectrum::splat(0.1_f32), Spectrum::from([0.5, -0.25, 0.5]),
///                         Spectrum::ZERO, 10.0).unwrap_err();
/// assert_eq!(err.field(), "Material::diffuse");
/// assert_eq!(err.index(), Some(1));
/// assert_eq!(err.value(), -0.25);
/// assert_eq!(err.problem(), Problem::Negative);
/// assert_eq!(err.to_string(), "Material::diffuse[1] = -0.25: must be >= 0");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Error {
    field: &'static str,
    index: Option<usize>,
    value: f64,
    problem: Problem,
}

impl Error {
    pub(crate) const fn new(
        field: &'static str,
        index: Option<usize>,
        value: f64,
        problem: Problem,
    ) -> Self {
        Self {
            field,
            index,
            value,
            problem,
        }
    }

    /// The rejected field, as `Type::field` (for example `"Attenuation::constant"`).
    #[must_use]
    pub const fn field(&self) -> &'static str {
        self.field
    }

    /// The band of a [`Spectrum`], the component of a [`Vec3`] (0 = x), or the light in a
    /// scene's slice, where the field has several values.
    #[must_use]
    pub const fn index(&self) -> Option<usize> {
        self.index
    }

    /// The rejected value, converted exactly to `f64` (NaN stays NaN).
    #[must_use]
    pub const fn value(&self) -> f64 {
        self.value
    }

    /// Why it was rejected.
    #[must_use]
    pub const fn problem(&self) -> Problem {
        self.problem
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Every problem but a length mismatch is about one value: "field[i] = value: what".
        let value = |f: &mut fmt::Formatter<'_>, what: fmt::Arguments<'_>| -> fmt::Result {
            f.write_str(self.field)?;
            if let Some(i) = self.index {
                write!(f, "[{i}]")?;
            }
            write!(f, " = {}: {what}", self.value)
        };
        match self.problem {
            Problem::NotFinite => value(f, format_args!("must be finite")),
            Problem::Negative => value(f, format_args!("must be >= 0")),
            Problem::AllZero => value(
                f,
                format_args!("the attenuation coefficients must not all be 0"),
            ),
            Problem::TooLarge { limit } => value(f, format_args!("must be <= {limit:e}")),
            Problem::TooSmall { min } => value(f, format_args!("must be >= {min:e}")),
            Problem::ZeroLength => value(f, format_args!("a direction needs a non-zero length")),
            Problem::LengthMismatch {
                points,
                normals,
                out,
            } => write!(
                f,
                "{}: {points} points, {normals} normals and {out} outputs; the three slices must have the same length",
                self.field
            ),
        }
    }
}

impl core::error::Error for Error {}

/// The largest accepted reflection coefficient, intensity, or per-band sum of a scene's
/// intensities: `2⁶²` ≈ 4.6·10¹⁸ for f32, `2⁵¹⁰` ≈ 3.4·10¹⁵³ for f64 (`½/√MIN_POSITIVE`, a power
/// of two within a rounding of `√MAX / 4`).
///
/// With every intensity sum and every coefficient sum at most this value, every product and
/// sum the evaluator forms stays below about `MAX/16`, so validated data can never produce ∞ or NaN
/// (SPEC decision 7).
///
/// ```
/// assert_eq!(phong::value_limit::<f32>(), 2.0_f32.powi(62));
/// assert_eq!(phong::value_limit::<f64>(), 2.0_f64.powi(510));
/// ```
#[must_use]
pub fn value_limit<T: Real>() -> T {
    T::HALF / T::MIN_POSITIVE.sqrt() // exact: MIN_POSITIVE is an even power of two
}

/// `value` finite and in `[0, value_limit]`.
pub(crate) fn check_coefficient<T: Real>(
    field: &'static str,
    index: Option<usize>,
    value: T,
) -> Result<T, Error> {
    let reject = |problem| Err(Error::new(field, index, value.to_f64(), problem));
    if !value.is_finite() {
        reject(Problem::NotFinite)
    } else if value < T::ZERO {
        reject(Problem::Negative)
    } else if value > value_limit() {
        reject(Problem::TooLarge {
            limit: value_limit::<T>().to_f64(),
        })
    } else {
        Ok(value + T::ZERO) // −0 + 0 = +0 under round-to-nearest
    }
}

/// Every band finite and in `[0, value_limit]`.
pub(crate) fn check_spectrum<T: Real, const N: usize>(
    field: &'static str,
    mut s: Spectrum<T, N>,
) -> Result<Spectrum<T, N>, Error> {
    for band in 0..N {
        s[band] = check_coefficient(field, Some(band), s[band])?;
    }
    Ok(s)
}

/// Every component finite.
pub(crate) fn check_point<T: Real>(field: &'static str, p: Vec3<T>) -> Result<Vec3<T>, Error> {
    for (axis, v) in <[T; 3]>::from(p).into_iter().enumerate() {
        if !v.is_finite() {
            return Err(Error::new(
                field,
                Some(axis),
                v.to_f64(),
                Problem::NotFinite,
            ));
        }
    }
    Ok(p)
}
