//! The LED output step on fixed-point light: [`crate::led::LedOutput`]'s rule in integers.

use super::ONE;
use super::arith::{ONE_Q31, mul_uu};
use crate::Real;
use crate::led::{GAMMA_2_8, Gamma, LedOutput};
use crate::model::error::{Error, Field, Problem};

/// [`LedOutput`] for the Q8.24 light of [`Shader::shade`](super::Shader::shade): clamp to
/// `[0, 1]`, brightness, [`Gamma::Linear`] or [`Gamma::Table28`], `round(255·y)`, keep-lit —
/// the same rule, in integers.
///
/// ```
/// use phong::fixed::{Output, ONE};
/// use phong::led::{Gamma, LedOutput};
/// let out = Output::new(&LedOutput::<f32>::new())?;
/// assert_eq!(out.encode([0, ONE / 2, 2 * ONE]), [0, 128, 255]);
/// let dim = Output::new(&LedOutput::<f32>::new().with_brightness(0.25)?.keep_lit(true))?;
/// assert_eq!(dim.encode([ONE / 1000, ONE / 2, ONE]), [1, 32, 64]);
/// let table = Output::new(&LedOutput::<f32>::new().with_gamma(Gamma::Table28))?;
/// assert_eq!(table.encode([ONE / 10, ONE / 2, ONE]), [0, 37, 255]);
/// assert!(Output::new(&LedOutput::<f32>::new().with_gamma(Gamma::power(2.2)?)).is_err());
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Output {
    /// Q31.
    brightness: u32,
    table: bool,
    /// The keep-lit rule, on only where the brightness is not 0.
    keep_lit: bool,
}

impl Output {
    /// The integer form of `output` (its brightness rounded to Q31).
    ///
    /// # Errors
    /// [`Gamma::Power`]: an arbitrary power has no integer form here ([`Field::LedGamma`],
    /// [`Problem::Unsupported`]); use [`Gamma::Linear`] (right for shaded light) or
    /// [`Gamma::Table28`].
    pub fn new<T: Real>(output: &LedOutput<T>) -> Result<Self, Error> {
        let table = match output.gamma {
            Gamma::Linear => false,
            Gamma::Table28 => true,
            Gamma::Power(g) => {
                return Err(Error::new(
                    Field::LedGamma,
                    None,
                    g.value().to_f64(),
                    Problem::Unsupported,
                ));
            }
        };
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "brightness in [0, 1]"
        )]
        let brightness = (output.brightness.to_f64() * f64::from(ONE_Q31) + 0.5) as u32;
        Ok(Self {
            brightness,
            table,
            // Keep-lit needs light that arrives: with a zero brightness none does.
            keep_lit: output.keep_lit && brightness > 0,
        })
    }

    /// One band (Q8.24 light).
    #[inline]
    #[must_use]
    pub fn encode_band(&self, x: u32) -> u8 {
        let clamped = x.min(ONE); // Q24, ≤ 2²⁴
        let lit = mul_uu(clamped << 7, self.brightness) >> 6; // Q24
        let q = ((255 * lit + (1 << 23)) >> 24) as u8;
        let q = if self.table {
            GAMMA_2_8[usize::from(q)]
        } else {
            q
        };
        if self.keep_lit && q == 0 && clamped > 0 {
            1
        } else {
            q
        }
    }

    /// Every band.
    #[inline]
    #[must_use]
    pub fn encode<const N: usize>(&self, s: [u32; N]) -> [u8; N] {
        s.map(|x| self.encode_band(x))
    }

    /// RGB light for an RGBW LED: the common part `min(R, G, B)` moves to the white channel
    /// (as [`crate::led::rgb_to_rgbw`]), then every band.
    ///
    /// ```
    /// use phong::fixed::{Output, ONE};
    /// use phong::led::LedOutput;
    /// let out = Output::new(&LedOutput::<f32>::new())?;
    /// assert_eq!(out.encode_rgbw([ONE, ONE / 2, ONE / 4]), [191, 64, 0, 64]);
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn encode_rgbw(&self, [r, g, b]: [u32; 3]) -> [u8; 4] {
        let w = r.min(g).min(b);
        self.encode([r - w, g - w, b - w, w])
    }
}
