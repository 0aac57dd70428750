//! How `x^ν` is computed: the strategy is a type the user picks.

use crate::Real;

/// A way to compute the highlight power `t^ν` for `t ∈ [0, 1]`, `ν ≥ 0`.
///
/// The evaluator is generic over it; [`Exact`] is the default. Per-exponent work (a table, an
/// integer split) is done once in [`prepare`](Self::prepare), when a material is bound to a
/// scene, never per point.
///
/// Contract every implementation keeps: for `t ∈ [0, 1]` and a prepared `ν ≥ 0`, `pow`
/// returns a finite value in `[0, 1]`, and `t^0 = 1` for every `t` including 0.
pub trait Power<T: Real> {
    /// What [`prepare`](Self::prepare) settles for one exponent.
    type Prepared: Copy + core::fmt::Debug;
    /// Settles the per-exponent state for `ν` (precondition: finite, `≥ 0`).
    fn prepare(exponent: T) -> Self::Prepared;
    /// `t^ν` for `t ∈ [0, 1]`.
    fn pow(prepared: &Self::Prepared, base: T) -> T;
}

/// `t^ν` by libm's `powf`/`pow`, clamped into `[0, 1]`.
///
/// Accuracy: libm's `pow` error (below 1 ulp in f64, libm's `powf` below 1 ulp in f32) of the
/// given base; see the crate's precision table for what that means for the whole term.
///
/// ```
/// use phong::{Exact, Power};
/// let nu = <Exact as Power<f32>>::prepare(2.0);
/// assert_eq!(Exact::pow(&nu, 0.5_f32), 0.25);
/// let zero = <Exact as Power<f32>>::prepare(0.0);
/// assert_eq!(Exact::pow(&zero, 0.0_f32), 1.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Exact;

impl<T: Real> Power<T> for Exact {
    type Prepared = T;

    #[inline]
    fn prepare(exponent: T) -> T {
        exponent
    }

    #[inline]
    fn pow(nu: &T, base: T) -> T {
        base.powf(*nu).min(T::ONE)
    }
}
