//! Layer `formats`: the model's data in other people's formats — Wavefront material files
//! ([`mtl`](crate::mtl)), OpenGL's lighting parameters ([`gl`](crate::gl)), glTF's punctual lights ([`gltf`](crate::gltf)), `serde`, and conversions to `mint` and `approx`. Everything read goes
//! through the `model` constructors.

pub mod gl;
pub mod gltf;
#[cfg(any(feature = "mint", feature = "approx"))]
mod interop;
pub mod mtl;
#[cfg(feature = "serde")]
mod serialization;
