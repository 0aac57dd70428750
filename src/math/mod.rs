//! Layer `math`: the numerics under the model — the [`Real`](crate::Real) scalar (the one
//! doorway to `libm`), the crate's own branch-free `exp` and `ln(1 + x)`, [`Vec3`](crate::Vec3)
//! with its overflow-safe lengths, [`Spectrum`](crate::Spectrum), and the strategies for the
//! two operations whose cost is a choice: normalisation ([`Normalizer`](crate::Normalizer))
//! and the power `t^ν` ([`Power`](crate::Power)). Nothing here knows the lecture's terms.

pub(crate) mod elementary;
pub(crate) mod lane;
pub(crate) mod normalizer;
pub(crate) mod power;
pub(crate) mod scalar;
pub(crate) mod spectrum;
pub(crate) mod vec3;
