//! Linear light → sRGB, for a renderer writing an image (IEC 61966-2-1's piecewise curve).
//!
//! The evaluator returns *linear* light; a PNG or a monitor wants sRGB-encoded values. This is
//! the standard's exact piecewise formula, not the `x^(1/2.2)` approximation:
//!
//! ```text
//! encode(L) = 12.92·L                  for L ≤ 0.0031308
//!             1.055·L^(1/2.4) − 0.055  otherwise        (L clamped to [0, 1] first)
//! ```
//!
//! (LEDs want the other output step, [`led`](crate::led): a PWM duty is linear in light.)
//!
//! ```
//! use phong::srgb;
//! assert_eq!(srgb::encode_u8(0.0_f32), 0);
//! assert_eq!(srgb::encode_u8(1.0_f32), 255);
//! assert_eq!(srgb::encode_u8(0.2140_f32), 127); // mid-grey: 21 % of the light
//! assert_eq!(srgb::encode_u8(2.5_f32), 255);    // HDR values clamp
//! assert!((srgb::encode(0.5_f64) - 0.735_356_983_052_449_4).abs() < 1e-15);
//! ```

use crate::Real;

/// The linear value below which the curve is the straight segment `12.92·L`.
const KNEE: f64 = 0.003_130_8;

/// `L` in `[0, 1]` (NaN and below 0 as 0, above 1 as 1) encoded by the sRGB curve, in `[0, 1]`.
///
/// Accuracy: libm's `powf` (1 ulp) and two roundings: within 3 ε of the formula in exact
/// arithmetic; `encode(1) = 1` exactly.
#[inline]
#[must_use]
pub fn encode<T: Real>(linear: T) -> T {
    let l = crate::led::clamp01(linear);
    if l <= T::from_f64(KNEE) {
        T::from_f64(12.92) * l
    } else {
        // 1 + 1.055·(L^(1/2.4) − 1) is the formula rearranged so that L = 1 gives exactly 1.
        T::ONE + T::from_f64(1.055) * (l.powf(T::from_f64(1.0 / 2.4)) - T::ONE)
    }
}

/// [`encode`] quantised to 8 bits: `round(255·encode(L))`, what a PNG holds.
///
/// At every one of the 255 boundaries between codes the result switches where the standard's
/// formula in exact arithmetic does (checked by the crate's tests a relative `10⁻⁵` on either
/// side of each boundary, and over every f32 in `[0, 1]` under `PHONG_EXHAUSTIVE`).
#[inline]
#[must_use]
pub fn encode_u8<T: Real>(linear: T) -> u8 {
    crate::led::quantise(encode(linear))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The linear value where code `k − 1` turns into `k`: the curve's inverse at
    /// `(k − ½)/255`, in f64.
    fn boundary(k: u8) -> f64 {
        let s = (f64::from(k) - 0.5) / 255.0;
        if s <= 12.92 * KNEE {
            s / 12.92
        } else {
            ((s + 0.055) / 1.055).powf(2.4)
        }
    }

    /// On either side of a boundary by this relative distance the code is decided: the curve's
    /// slope is at most 12.92, so the encoded value moves by at least `10⁻⁵·L·(1/2.4)·…`, far
    /// more than f32's rounding of it (≈ 2·10⁻⁷ relative).
    const SIDE: f64 = 1e-5;

    #[test]
    fn every_u8_boundary_falls_where_the_standard_puts_it() {
        for k in 1..=255u8 {
            let b = boundary(k);
            let (below, above) = (b * (1.0 - SIDE), b * (1.0 + SIDE));
            assert_eq!(encode_u8(below), k - 1, "f64 just below code {k}");
            assert_eq!(encode_u8(above), k, "f64 just above code {k}");
            #[expect(clippy::cast_possible_truncation)]
            let (lo, hi) = (below as f32, above as f32);
            assert_eq!(encode_u8(lo), k - 1, "f32 just below code {k}");
            assert_eq!(encode_u8(hi), k, "f32 just above code {k}");
        }
    }

    #[test]
    fn the_curve_is_the_standards() {
        assert_eq!(encode(KNEE), 12.92 * KNEE);
        // Continuous at the knee to the formula's own 4 digits (the standard's constants).
        let right = 1.055 * KNEE.powf(1.0 / 2.4) - 0.055;
        assert!((encode(KNEE) - right).abs() < 1e-7);
        assert_eq!(
            (encode(f64::NAN), encode(-1.0_f64), encode(7.0_f64)),
            (0.0, 0.0, 1.0)
        );
        for i in 0..=1000 {
            let l = f64::from(i) / 1000.0;
            let want = if l <= KNEE {
                12.92 * l
            } else {
                1.055 * l.powf(1.0 / 2.4) - 0.055
            };
            assert!((encode(l) - want).abs() <= 3.0 * f64::EPSILON, "{l}");
        }
    }
}
