//! [`Spectrum`]: one value per wavelength band (Remark 7.6 of the lecture).

use crate::Real;
use core::ops::{Add, AddAssign, Index, IndexMut, Mul};

/// One value per wavelength band: an intensity `I` or a reflection coefficient `R`.
///
/// Remark 7.6: every equation of section 7.2 holds separately for each band, and the
/// coefficients and intensities depend on the band. `N` is the band count: 1 for a monochrome
/// LED ([`Mono`]), 3 for [`Rgb`], 4 for [`Rgbw`], any `N` for spectral work. Bands never
/// influence each other: every operation here is band-wise.
///
/// ```
/// use phong::{Rgb, Spectrum};
/// let i: Rgb<f32> = Spectrum::from([1.0, 0.5, 0.0]);
/// let r = Spectrum::splat(0.5);
/// assert_eq!(<[f32; 3]>::from(i * r), [0.5, 0.25, 0.0]);
/// assert_eq!((i + r)[1], 1.0);
/// assert!(Rgb::<f64>::ZERO.is_zero() && !i.is_zero());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spectrum<T, const N: usize>(pub [T; N]);

/// A single band (monochrome LED, luminance).
pub type Mono<T> = Spectrum<T, 1>;
/// Red, green, blue.
pub type Rgb<T> = Spectrum<T, 3>;
/// Red, green, blue, white (RGBW LED strips).
pub type Rgbw<T> = Spectrum<T, 4>;

impl<T: Real, const N: usize> Spectrum<T, N> {
    /// Every band 0.
    pub const ZERO: Self = Self([T::ZERO; N]);
    /// Every band 1.
    pub const ONE: Self = Self([T::ONE; N]);

    /// Every band `v`.
    #[inline]
    #[must_use]
    pub const fn splat(v: T) -> Self {
        Self([v; N])
    }

    /// The bands as an array.
    #[inline]
    #[must_use]
    pub const fn bands(&self) -> &[T; N] {
        &self.0
    }

    /// Applies `f` to every band.
    #[inline]
    #[must_use]
    pub fn map(self, mut f: impl FnMut(T) -> T) -> Self {
        let mut out = self;
        for b in &mut out.0 {
            *b = f(*b);
        }
        out
    }

    /// The largest band (0 for `N = 0`, and never below 0).
    ///
    /// ```
    /// use phong::Spectrum;
    /// assert_eq!(Spectrum::from([0.25_f32, 0.75, 0.5]).max_band(), 0.75);
    /// assert_eq!(Spectrum::<f64, 0>::from([]).max_band(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn max_band(&self) -> T {
        self.0.iter().fold(T::ZERO, |m, &b| m.max(b))
    }

    /// Every band clamped to `[0, 1]`: OpenGL's final clamp of a lit colour (GL 2.1 §2.14.6,
    /// "Clamping or Masking"),
    /// which phong's own output does not have ([decision
    /// 18](crate#decisions-where-the-lecture-is-silent); values above 1 are light, decision
    /// 8). A NaN band gives 0.
    ///
    /// ```
    /// use phong::Spectrum;
    /// let hdr = Spectrum::from([1.7_f32, 0.25, -0.0]);
    /// assert_eq!(hdr.saturate(), Spectrum::from([1.0, 0.25, 0.0]));
    /// assert_eq!(Spectrum::from([f64::NAN]).saturate()[0], 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn saturate(self) -> Self {
        self.map(|b| b.clamp(T::ZERO, T::ONE))
    }

    /// `true` when every band is exactly 0.
    #[inline]
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.0.iter().all(|&b| b == T::ZERO)
    }
}

impl<T: Real, const N: usize> Default for Spectrum<T, N> {
    fn default() -> Self {
        Self::ZERO
    }
}

impl<T, const N: usize> From<[T; N]> for Spectrum<T, N> {
    #[inline]
    fn from(bands: [T; N]) -> Self {
        Self(bands)
    }
}

/// Widening, exact.
///
/// ```
/// use phong::Rgb;
/// assert_eq!(Rgb::<f64>::from(Rgb::from([0.5_f32, 0.25, 1.0])), Rgb::from([0.5, 0.25, 1.0]));
/// ```
impl<const N: usize> From<Spectrum<f32, N>> for Spectrum<f64, N> {
    #[inline]
    fn from(s: Spectrum<f32, N>) -> Self {
        Self(s.0.map(f64::from))
    }
}

impl<T, const N: usize> From<Spectrum<T, N>> for [T; N] {
    #[inline]
    fn from(s: Spectrum<T, N>) -> Self {
        s.0
    }
}

impl<T, const N: usize> Index<usize> for Spectrum<T, N> {
    type Output = T;
    #[inline]
    fn index(&self, band: usize) -> &T {
        &self.0[band]
    }
}

impl<T, const N: usize> IndexMut<usize> for Spectrum<T, N> {
    #[inline]
    fn index_mut(&mut self, band: usize) -> &mut T {
        &mut self.0[band]
    }
}

impl<T: Real, const N: usize> Add for Spectrum<T, N> {
    type Output = Self;
    #[inline]
    fn add(mut self, o: Self) -> Self {
        self += o;
        self
    }
}

impl<T: Real, const N: usize> AddAssign for Spectrum<T, N> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        for (a, b) in self.0.iter_mut().zip(o.0) {
            *a += b;
        }
    }
}

/// Band-wise product (an intensity times a reflection coefficient).
impl<T: Real, const N: usize> Mul for Spectrum<T, N> {
    type Output = Self;
    #[inline]
    fn mul(mut self, o: Self) -> Self {
        for (a, b) in self.0.iter_mut().zip(o.0) {
            *a *= b;
        }
        self
    }
}

/// Every band times a scalar.
impl<T: Real, const N: usize> Mul<T> for Spectrum<T, N> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        self.map(|b| b * s)
    }
}
