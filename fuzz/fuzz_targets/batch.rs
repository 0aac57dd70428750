//! `Shader::shade_batch` against per-point `Shader::shade`, `Shader::light_sums_batch`
//! against `Shader::light_sums` and `Shader::shade_separate_batch` against
//! `Shader::shade_separate`, bit for bit, on decoded scenes and buffers of up to 255
//! points (raw bit patterns among ordinary ones), for several knobs.
#![no_main]

#[path = "common.rs"]
mod common;

use common::Bytes;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    if b.byte() % 2 == 0 {
        common::batch_all::<f32>(&mut b);
    } else {
        common::batch_all::<f64>(&mut b);
    }
});
