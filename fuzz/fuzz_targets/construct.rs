//! Every constructor with raw f32/f64 bit patterns: `Ok` or `Err`, never a panic; every
//! accepted value is finite, ≥ 0 and within `value_limit`.
#![no_main]

#[path = "common.rs"]
mod common;

use common::{Bytes, FromBits};
use libfuzzer_sys::fuzz_target;
use phong::value_limit;

fn accepted<T: FromBits>(b: &mut Bytes<'_>) {
    let lights = common::lights::<T>(b);
    for l in &lights {
        for &i in l.intensity().bands() {
            assert!(
                i.is_finite() && i >= T::ZERO && i <= value_limit(),
                "accepted intensity {i}"
            );
        }
        if let phong::Source::Point { attenuation, .. } = l.source() {
            let f = attenuation.max_factor();
            assert!(
                f.is_finite() && f > T::ZERO && f <= value_limit(),
                "accepted attenuation {attenuation:?}"
            );
        }
    }
    if let Ok(scene) = phong::Scene::new(b.spectrum(), &lights) {
        assert_eq!(scene.lights().len(), lights.len());
    }
    if let Some(m) = common::material::<T>(b) {
        let nu = m.shininess();
        assert!(nu.is_finite() && nu >= T::ZERO);
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    if b.byte() % 2 == 0 {
        accepted::<f32>(&mut b);
    } else {
        accepted::<f64>(&mut b);
    }
});
