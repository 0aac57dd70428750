//! The fixed LED scene, shared word for word by the firmware (`src/main.rs`), the host test
//! that writes the golden values (`tests/led_golden.rs` of the library) and the host example
//! `examples/led_ring.rs`: a ring of 60 LEDs lit by a point light orbiting it (clamped
//! attenuation) and a dim fixed directional light.
//!
//! `no_std`, f32 only, and every input computed with libm, so the host and the chip shade
//! bit-identical inputs.

use phong::led::LedOutput;
use phong::{
    Attenuation, EffectSet, Full, Light, Material, Rgb, Scene, Selection, Spectrum, Vec3, fixed,
};

/// LEDs on the ring.
pub const LEDS: usize = 60;
/// Frames held by the golden file: the light at four points of its orbit.
pub const GOLDEN_FRAMES: u32 = 4;
/// Frames for one orbit of the moving light.
pub const FRAMES_PER_TURN: u32 = 48;
/// The eye, on the ring's axis in front of it.
pub const EYE: Vec3<f32> = Vec3::new(0.0, 0.0, 4.0);

/// One frame of 8-bit RGB values.
pub type Frame = [[u8; 3]; LEDS];

const TAU: f32 = core::f32::consts::TAU;

/// LED `i`: on the unit circle in the xy plane, its (unnormalised) normal pointing outwards and
/// tilted towards the viewer.
pub fn led(i: usize) -> (Vec3<f32>, Vec3<f32>) {
    let a = TAU * i as f32 / LEDS as f32;
    let (s, c) = (libm::sinf(a), libm::cosf(a));
    (Vec3::new(c, s, 0.0), Vec3::new(c, s, 0.6))
}

/// Where the moving light is in `frame`: orbiting just outside the ring, above its plane.
pub fn moving_light(frame: u32) -> Vec3<f32> {
    let a = TAU * (frame % FRAMES_PER_TURN) as f32 / FRAMES_PER_TURN as f32;
    Vec3::new(1.4 * libm::cosf(a), 1.4 * libm::sinf(a), 0.6)
}

/// The warm moving point light and the dim blue directional light.
pub fn lights(frame: u32) -> [Light<f32, 3>; 2] {
    let falloff = Attenuation::clamped(0.4, 0.6, 1.2).unwrap();
    [
        Light::point(moving_light(frame), Rgb::from([1.0, 0.55, 0.2]), falloff).unwrap(),
        Light::directional(Vec3::new(0.0, 0.0, 1.0), Rgb::from([0.05, 0.08, 0.2])).unwrap(),
    ]
}

/// A white, slightly glossy diffuser.
pub fn material() -> Material<f32, 3> {
    Material::new(
        Spectrum::splat(1.0),
        Spectrum::splat(0.9),
        Spectrum::splat(0.6),
        24.0,
    )
    .unwrap()
}

/// Scene ambient light.
pub const AMBIENT: f32 = 0.03;

/// The LED output step: linear light, 80 % brightness, lit LEDs never black.
pub fn output() -> LedOutput<f32> {
    LedOutput::new()
        .with_brightness(0.8)
        .unwrap()
        .keep_lit(true)
}

/// Every LED's position and normal.
pub fn leds() -> [(Vec3<f32>, Vec3<f32>); LEDS] {
    core::array::from_fn(led)
}

/// Shades `frame` with the compile-time effect set `E` into `out`.
pub fn shade_frame<E: Selection>(frame: u32, out: &mut Frame) {
    shade_leds::<E>(frame, &leds(), out);
}

/// Shades the given LEDs in `frame` with the effect set `E` into `out`.
pub fn shade_leds<E: Selection>(
    frame: u32,
    leds: &[(Vec3<f32>, Vec3<f32>); LEDS],
    out: &mut Frame,
) {
    let lights = lights(frame);
    let scene = Scene::new(Spectrum::splat(AMBIENT), &lights).unwrap();
    let (m, o) = (material(), output());
    for (px, &(p, n)) in out.iter_mut().zip(leds) {
        *px = o.encode(scene.shader(&m).effects::<E>().shade(p, n, EYE));
    }
}

/// The golden file's bytes: `GOLDEN_FRAMES` frames of `LEDS` RGB triples, frame after frame.
pub const GOLDEN_LEN: usize = GOLDEN_FRAMES as usize * LEDS * 3;

/// Every LED's position and normal in the fixed-point path's formats.
pub fn fixed_leds() -> [(fixed::Point, fixed::Direction); LEDS] {
    core::array::from_fn(|i| {
        let (p, n) = led(i);
        (
            fixed::Point::new(p).unwrap(),
            fixed::Direction::new(n).unwrap(),
        )
    })
}

/// Shades `frame` with the fixed-point path (every term) into `out`.
pub fn shade_frame_fixed(frame: u32, out: &mut Frame) {
    shade_leds_fixed::<Full>(frame, &fixed_leds(), out);
}

/// Shades the given LEDs in `frame` with the fixed-point path and the effect set `E`: the
/// scene is bound once per frame (floating point), every LED is shaded in integers.
pub fn shade_leds_fixed<E: EffectSet>(
    frame: u32,
    leds: &[(fixed::Point, fixed::Direction); LEDS],
    out: &mut Frame,
) {
    let lights = lights(frame);
    let scene = Scene::new(Spectrum::splat(AMBIENT), &lights).unwrap();
    let shader = fixed::Shader::<3, 2, E>::new(&scene, &material()).unwrap();
    let o = fixed::Output::new(&output()).unwrap();
    let eye = fixed::Point::new(EYE).unwrap();
    for (px, &(p, n)) in out.iter_mut().zip(leds) {
        *px = o.encode(shader.shade(p, n, eye));
    }
}
