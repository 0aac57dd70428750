//! Scenes decoded from raw f32/f64 bit patterns: whatever the constructors accept shades, at
//! any geometry (NaN and ∞ included), to finite values within decision 9's bound, with every
//! power strategy, normaliser and effect set of the one list; then the `led` output step on
//! raw values (brightness, every gamma, keep-lit, RGBW) against its contract.
#![no_main]

#[path = "common.rs"]
mod common;

use common::Bytes;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    if b.byte() % 2 == 0 {
        common::shade_all::<f32>(&mut b);
        common::led_all::<f32>(&mut b);
    } else {
        common::shade_all::<f64>(&mut b);
        common::led_all::<f64>(&mut b);
    }
});
