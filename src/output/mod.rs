//! Layer `output`: what happens to the light after shading — the LED output step
//! ([`led`](crate::led)) and linear → sRGB for images ([`srgb`](crate::srgb)). Built on
//! `math` and `model` (for validation errors).

pub mod led;
pub mod srgb;
