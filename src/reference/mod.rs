//! Layer `reference`: phong as a test reference — the per-point bound and tolerance
//! ([`Shader::bound`](crate::Shader::bound), [`Shader::tolerance`](crate::Shader::tolerance),
//! [`Shader::check`](crate::Shader::check)), the generator of valid hard cases (`case`), its
//! proptest strategies (`strategy`) and its `arbitrary` front end. Built on `shade`.

#[cfg(any(feature = "proptest", feature = "arbitrary"))]
pub mod case;
#[cfg(feature = "arbitrary")]
mod fuzzing;
#[cfg(feature = "proptest")]
pub mod strategy;
pub(crate) mod tolerance;
