//! `shade_batch` bit-identical to per-point `shade` for every combination of the knobs: each
//! effect selection × each power strategy × every normaliser, for one, three and seven bands
//! in f32 and f64 (6 × 8 × 3 × 3 × 2 = 864 shaders, each with its kernels). `tests/batch.rs` runs each knob's
//! every value with the others at their defaults; this is the matrix of all their pairs.
//!
//! Its build takes minutes, so `cargo test` leaves it out (`test = false` in `Cargo.toml`);
//! run it with `cargo test --test batch_matrix` (CI does).

use phong_testkit::batch_properties;

batch_properties!(single, f32, every_knob, every_knob);
batch_properties!(double, f64, every_knob, every_knob);
