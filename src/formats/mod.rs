//! Layer `formats`: the model's data in other people's formats — Wavefront material files
//! ([`mtl`](crate::mtl)), `serde`, and conversions to `mint` and `approx`. Everything read goes
//! through the `model` constructors.

#[cfg(any(feature = "mint", feature = "approx"))]
mod interop;
pub mod mtl;
#[cfg(feature = "serde")]
mod serialization;
