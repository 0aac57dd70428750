//! Every constructor with raw f32/f64 bit patterns: `Ok` or `Err`, never a panic; every
//! accepted value is finite, ≥ 0 and within `value_limit`; and the GL front end's parameters
//! (`phong::gl`), whose accepted values shade to GL's clamped colours.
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

/// The GL front end (`phong::gl`) from raw values: `Ok` or `Err`, never a panic; an accepted
/// light, material and light model shade a vertex to GL's clamped colours, in `[0, 1]`.
fn gl<T: FromBits>(b: &mut Bytes<'_>) {
    use phong::gl::{ColorControl, LightModel, LightParams, MaterialParams};
    let mut four = || [b.real::<T>(), b.real(), b.real(), b.real()];
    let (ambient, diffuse, specular, position) = (four(), four(), four(), four());
    let params = LightParams {
        ambient,
        diffuse,
        specular,
        position,
        spot_direction: [b.real(), b.real(), b.real()],
        spot_exponent: b.real(),
        spot_cutoff: b.real(),
        constant_attenuation: b.real(),
        linear_attenuation: b.real(),
        quadratic_attenuation: b.real(),
    };
    let mut four = || [b.real::<T>(), b.real(), b.real(), b.real()];
    let (ambient, diffuse, specular, emission) = (four(), four(), four(), four());
    let material = MaterialParams {
        ambient,
        diffuse,
        specular,
        emission,
        shininess: b.real(),
    };
    let flags = b.byte();
    let model = LightModel {
        ambient: [b.real(), b.real(), b.real(), T::ONE],
        local_viewer: flags & 1 != 0,
        two_side: flags & 2 != 0,
        color_control: if flags & 4 != 0 {
            ColorControl::SeparateSpecularColor
        } else {
            ColorControl::SingleColor
        },
    };
    let (Ok(light), Ok(m), Ok(ambient)) =
        (params.light(), material.material(), model.scene_ambient())
    else {
        return;
    };
    let nu = m.shininess();
    assert!(
        nu >= T::ZERO && nu <= T::from_f64(128.0),
        "accepted GL_SHININESS {nu}"
    );
    let lights = [light];
    let Ok(scene) = phong::Scene::new(ambient, &lights) else {
        return;
    };
    let color = model.shade(&scene.shader(&m), b.vec(), b.vec());
    for &x in color.primary.bands().iter().chain(color.secondary.bands()) {
        assert!(x >= T::ZERO && x <= T::ONE, "GL's clamped colour {x}");
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    match b.byte() % 4 {
        0 => accepted::<f32>(&mut b),
        1 => accepted::<f64>(&mut b),
        2 => gl::<f32>(&mut b),
        _ => gl::<f64>(&mut b),
    }
});
