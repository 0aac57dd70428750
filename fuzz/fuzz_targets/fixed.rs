//! The fixed-point path under the fuzzer: the oracle of `checks/fixed_oracle.rs` on raw bytes
//! (also run by `tests/fixed.rs` as a property test).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[macro_use]
#[path = "../../checks/strategies.rs"]
mod strategies;
#[path = "../../checks/fixed_oracle.rs"]
mod fixed_oracle;

fuzz_target!(|data: &[u8]| {
    let _ = fixed_oracle::run(&mut arbitrary::Unstructured::new(data));
});
