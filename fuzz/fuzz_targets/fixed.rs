//! The fixed-point path under the fuzzer: the oracle of the test kit's `fixed_oracle` on raw bytes
//! (also run by `tests/fixed.rs` as a property test).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = phong_testkit::fixed_oracle::run(&mut arbitrary::Unstructured::new(data));
});
