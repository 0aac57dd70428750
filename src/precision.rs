//! The crate's measured and enforced error bounds (documentation only).
#![doc = include_str!("precision.md")]
