//! `Shader::bound` and `Shader::tolerance` are the formulas their docs state for every
//! combination of the knobs (each power strategy × each normaliser × each effect selection, on
//! the hand-built and the drawn cases of `phong_testkit::tolerance_formula`), and the
//! tolerance holds against the double-double reference for every power strategy × every
//! normaliser (`phong_testkit::tolerance_reference`). `tests/tolerance.rs`
//! runs each knob's every value with the others at their defaults; this is the matrix of all
//! their pairs.
//!
//! Its build takes minutes, so `cargo test` leaves it out (`test = false` in `Cargo.toml`);
//! run it with `cargo test --test tolerance_matrix` (CI does).

use phong_testkit::tolerance_formula::{compare_everywhere, tolerance_is_its_formula};
use phong_testkit::tolerance_reference::tolerance_holds;

#[test]
fn bound_and_tolerance_are_their_documented_formulas_for_every_knob_f32() {
    tolerance_is_its_formula::<f32>(compare_everywhere);
}

#[test]
fn bound_and_tolerance_are_their_documented_formulas_for_every_knob_f64() {
    tolerance_is_its_formula::<f64>(compare_everywhere);
}

#[test]
fn tolerance_holds_against_the_reference_for_every_knob_pair_f32() {
    tolerance_holds::<f32>(true);
}

#[test]
fn tolerance_holds_against_the_reference_for_every_knob_pair_f64() {
    tolerance_holds::<f64>(true);
}
