//! The evaluator (layer `shade`): composes the terms, evaluating only the effects a scene calls for.
//!
//! Data flows one way: [`Scene`] and [`Material`] (validated) → [`Effects`] (which terms can
//! be non-zero, settled from the data, or fixed as a type) → a kernel compiled for exactly
//! that set → per-band intensities. A kernel is an instance of one generic function with the
//! set as compile-time constants, so a term that is off is not skipped at run time: its code
//! is not there.
//!
//! One kernel serves one point and many: it is written over `L` lanes (arrays of `L` points)
//! as straight-line code, every case split a select, so that for a block of 64 points
//! the compiler turns each step into packed instructions, and for `L = 1` it is the per-point
//! shader. The
//! arithmetic of a lane does not depend on `L`, so [`Shader::shade_batch`] gives the bits of
//! [`Shader::shade`]. Rare inputs that need the overflow- and underflow-safe slow paths
//! (huge or tiny lengths, non-finite geometry) are detected per lane and redone by the same
//! kernel in its robust form, for one point.

mod kernel;
mod selection;
mod separate;
mod shader;
mod sums;
mod two_sided;

pub use selection::{FromData, Selection};
pub use separate::Separate;
pub(crate) use shader::Bound;
pub use shader::{Reference, Shader};
pub use sums::{Coefficients, LightSums};
pub use two_sided::{Side, TwoSided};
