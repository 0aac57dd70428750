//! Spot lights in fixed point ([decision 16](crate#decisions-where-the-lecture-is-silent)): a
//! light's cone in the kernel's formats, and its spot factor per point.

use super::Direction;
use super::arith::{dot, mul_uu, power, square};
use crate::model::error::{Error, Field, Problem};
use crate::{Cone, ConeShape, Real};

/// A light's cone as the fixed-point kernel evaluates it; `c = −r̂·â` is the cosine between
/// the cone's axis and the direction from the light to the point, in Q28.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Spot {
    /// OpenGL's cone: `c^e` where `c ≥ cos(cutoff)`, else 0.
    Gl {
        /// The unit axis, Q30.
        axis: [i32; 3],
        /// `cos(cutoff)` (the cone's own `T` value), Q28.
        cos_cutoff: i32,
        /// The exponent, an integer in `[0, 128]`.
        exponent: u32,
    },
    /// glTF's smooth cone: `t²`, `t = clamp((c − cos(outer))·scale, 0, 1)`.
    Smooth {
        /// The unit axis, Q30.
        axis: [i32; 3],
        /// `cos(outer)` (the cone's own `T` value), Q28.
        cos_outer: i32,
        /// `scale` (the cone's own `T` value, at most 1000), Q22.
        scale: u32,
    },
}

impl Spot {
    /// `cone`, if any, in fixed point (`None` without one).
    ///
    /// # Errors
    /// An OpenGL cone whose exponent is not an integer: [`Field::SpotExponent`],
    /// [`Problem::NotInteger`] (the kernel's power is repeated squaring, as for ν).
    pub(super) fn of<T: Real>(cone: Option<&Cone<T>>) -> Result<Option<Self>, Error> {
        let Some(cone) = cone else {
            return Ok(None);
        };
        // The stored unit axis, through the fixed-point normalisation (finite: validated).
        let axis = Direction::new(cone.axis())?.raw();
        // Cosines in [0, 1] (outer and cutoff at most 90°): below 2³¹ in Q28.
        #[expect(clippy::cast_possible_truncation, reason = "a cosine in [0, 1], Q28")]
        let cosine = |c: T| super::to_q(c.to_f64(), 28) as i32;
        match *cone.shape() {
            ConeShape::Gl {
                exponent,
                cos_cutoff,
                ..
            } => {
                let e = exponent.to_f64();
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "validated: in [0, 128]"
                )]
                let n = e as u32;
                if f64::from(n) != e {
                    return Err(Error::new(
                        Field::SpotExponent,
                        None,
                        e,
                        Problem::NotInteger,
                    ));
                }
                Ok(Some(Self::Gl {
                    axis,
                    cos_cutoff: cosine(cos_cutoff),
                    exponent: n,
                }))
            }
            ConeShape::Smooth {
                scale, cos_outer, ..
            } => Ok(Some(Self::Smooth {
                axis,
                cos_outer: cosine(cos_outer),
                // At most 1/0.001 (rounded): below 2³² in Q22.
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "scale in [1, 1000]: below 2³² in Q22"
                )]
                scale: super::to_q(scale.to_f64(), 22) as u32,
            })),
        }
    }

    /// The spot factor (Q31) for the unit vector `r` (Q30) from the point towards the light; 0
    /// outside the cone.
    #[inline(never)]
    pub(super) fn factor(self, r: [i32; 3]) -> u32 {
        match self {
            Self::Gl {
                axis,
                cos_cutoff,
                exponent,
            } => {
                let c = dot(r, axis).wrapping_neg(); // Q28
                if c < cos_cutoff {
                    return 0;
                }
                #[expect(clippy::cast_sign_loss, reason = "clamped to [0, 2²⁸]")]
                let t = (c.clamp(0, 1 << 28) as u32) << 2; // Q30
                power(t, exponent) << 1
            }
            Self::Smooth {
                axis,
                cos_outer,
                scale,
            } => {
                // c − cos(outer) is exact in Q28 (both within [−1 − 2⁻²⁷, 1 + 2⁻²⁷]).
                let d = dot(r, axis).wrapping_neg().wrapping_sub(cos_outer);
                if d <= 0 {
                    return 0;
                }
                #[expect(clippy::cast_sign_loss, reason = "clamped to (0, 2²⁸]")]
                let d = (d.min(1 << 28) as u32) << 2; // Q30
                // Q30·Q22 high word: Q20, then clamped to 1 and back in Q30.
                let t = mul_uu(d, scale).min(1 << 20) << 10;
                square(t) << 3 // Q28 → Q31
            }
        }
    }
}
