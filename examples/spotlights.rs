//! A scene lit the way OpenGL's fixed-function pipeline lights one: spot lights on a floor,
//! spheres of several materials, one of them emissive (a lamp), written as a PNG.
//!
//! ```sh
//! cargo run --release --example spotlights              # writes target/spotlights.png
//! cargo run --release --example spotlights -- docs/spotlights.png
//! ```
//!
//! - Two OpenGL spot lights (`Cone::gl`: a cutoff and an exponent, the hard-edged pools of
//!   `GL_SPOT_CUTOFF`, softer inside as the exponent grows), with OpenGL's attenuation;
//! - one glTF spot light (`Cone::smooth`: inner and outer angle, the soft-edged pool);
//! - a lamp: an emissive sphere (`Material::with_emission`, GL's `GL_EMISSION`) with a point
//!   light at its centre, which lights the floor around it (the sphere itself glows by its
//!   emission alone: its surface faces away from the light inside it);
//! - a dim directional fill light and a little ambient light.
//!
//! The G-buffer is cast at twice the picture's size and shaded with `shade_batch`, every pixel
//! checked to be bit-identical to `shade` point by point, then averaged 2×2.

#[path = "support/gbuffer.rs"]
mod gbuffer;
#[path = "support/mod.rs"]
mod support;

use gbuffer::{Camera, GBuffer, Sphere};
use phong::{Attenuation, Cone, Light, Material, Rgb, Scene, Shader, Spectrum, Specular, Vec3};

const WIDTH: usize = 960;
const HEIGHT: usize = 540;
const SUPERSAMPLE: usize = 2;
const CAMERA: Camera = Camera {
    eye: Vec3::new(0.0, 2.4, 8.5),
    half: 0.38,
    tilt: 0.16,
    floor: 40.0,
};
const SKY: Rgb<f32> = Spectrum([0.01, 0.01, 0.015]);

/// Where the lamp (the emissive sphere and its light) stands.
const LAMP: [f32; 3] = [-0.9, 0.35, 2.3];

/// Spheres on the floor (material 0); materials as in `materials` below.
const SPHERES: [Sphere; 5] = [
    ([-2.7, 0.8, 0.0], 0.8, 1),
    ([0.0, 1.0, -0.6], 1.0, 2),
    ([2.7, 0.8, 0.0], 0.8, 3),
    (LAMP, 0.35, 4),
    ([1.3, 0.45, 2.2], 0.45, 5),
];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out_path = std::env::args().nth(1).unwrap_or_else(|| {
        concat!(env!("CARGO_MANIFEST_DIR"), "/target/spotlights.png").to_owned()
    });

    // A spot light at `from` aimed at `at`.
    let aim = |from: [f32; 3], at: [f32; 3]| Vec3::from(at) - Vec3::from(from);
    let red_spot = [-2.7, 5.5, 1.8];
    let gold_spot = [0.2, 6.5, 2.6];
    let blue_spot = [2.7, 5.5, 1.8];
    let lights = [
        // OpenGL: a narrow cone, a high exponent (the pool brightest at its centre).
        Light::point(
            Vec3::from(red_spot),
            Spectrum::from([1.1, 0.85, 0.7]),
            Attenuation::opengl(1.0, 0.05, 0.01)?,
        )?
        .with_cone(Cone::gl(aim(red_spot, [-2.7, 0.4, 0.2]), 20.0, 17.0)?),
        // OpenGL: a wider cone, a low exponent (an even pool, a hard rim).
        Light::point(
            Vec3::from(gold_spot),
            Spectrum::splat(1.0),
            Attenuation::opengl(1.0, 0.02, 0.01)?,
        )?
        .with_cone(Cone::gl(aim(gold_spot, [0.0, 0.5, -0.4]), 2.0, 15.0)?),
        // glTF: a smooth cone from 0.12 to 0.34 rad.
        Light::point(
            Vec3::from(blue_spot),
            Spectrum::from([0.55, 0.7, 1.2]),
            Attenuation::opengl(1.0, 0.0, 0.02)?,
        )?
        .with_cone(Cone::smooth(aim(blue_spot, [2.7, 0.4, 0.2]), 0.12, 0.34)?),
        // The lamp's light, at the emissive sphere's centre: a short reach.
        Light::point(
            Vec3::from(LAMP),
            Spectrum::from([1.6, 0.9, 0.35]),
            Attenuation::opengl(1.0, 0.0, 2.0)?,
        )?,
        // A dim fill from behind the camera, so that nothing is black.
        Light::directional(Vec3::new(0.2, 0.6, 1.0), Spectrum::splat(0.035))?,
    ];
    let scene = Scene::new(Spectrum::splat(0.02), &lights)?;
    let materials = [
        // The floor: grey, a faint broad sheen.
        Material::new(
            Spectrum::splat(0.5),
            Spectrum::splat(0.6),
            Spectrum::splat(0.12),
            12.0,
        )?,
        // Red plastic.
        Material::new(
            Spectrum::from([0.7, 0.1, 0.1]),
            Spectrum::from([0.75, 0.1, 0.08]),
            Spectrum::splat(0.6),
            60.0,
        )?,
        // Gold, Blinn–Phong.
        Material::new(
            Spectrum::from([0.6, 0.45, 0.1]),
            Spectrum::from([0.55, 0.4, 0.1]),
            Spectrum::from([0.9, 0.8, 0.45]),
            90.0,
        )?
        .with_specular_model(Specular::BlinnPhong),
        // Blue glaze.
        Material::new(
            Spectrum::from([0.1, 0.2, 0.6]),
            Spectrum::from([0.12, 0.25, 0.7]),
            Spectrum::splat(0.5),
            30.0,
        )?,
        // The lamp's shade: emissive (GL_EMISSION), little reflection of its own.
        Material::new(
            Spectrum::splat(0.2),
            Spectrum::splat(0.2),
            Spectrum::ZERO,
            1.0,
        )?
        .with_emission(Spectrum::from([1.0, 0.62, 0.25]))?,
        // Green, matte.
        Material::new(
            Spectrum::from([0.15, 0.5, 0.2]),
            Spectrum::from([0.15, 0.55, 0.2]),
            Spectrum::splat(0.05),
            4.0,
        )?,
    ];
    let shaders: Vec<Shader<'_, f32, 3>> = materials.iter().map(|m| scene.shader(m)).collect();
    for (k, s) in shaders.iter().enumerate() {
        println!("material {k}: effects {:?}", s.terms());
    }

    let (w, h) = (WIDTH * SUPERSAMPLE, HEIGHT * SUPERSAMPLE);
    let g = GBuffer::cast(w, h, &CAMERA, &SPHERES);
    let mut image = vec![Spectrum::ZERO; w * h];
    let mut one = vec![Spectrum::ZERO; w];
    for (y, row) in image.chunks_mut(w).enumerate() {
        g.shade_row(&shaders, CAMERA.eye, SKY, y, row, true);
        g.shade_row(&shaders, CAMERA.eye, SKY, y, &mut one, false);
        if one != row {
            return Err(format!("row {y}: shade_batch and shade differ").into());
        }
    }
    println!(
        "{w}×{h} G-buffer, {} lights: shade_batch = shade at every pixel",
        lights.len()
    );

    support::write_png(
        &out_path,
        WIDTH,
        HEIGHT,
        &gbuffer::to_srgb(&image, w, SUPERSAMPLE),
    )?;
    println!("wrote {out_path}");
    Ok(())
}
