//! Renders the effects of lecture section 7.2 on a sphere, left to right:
//!
//! 1. ambient light only (7.2.1): a flat disc;
//! 2. + diffuse reflection (7.2.2): Lambert's shading;
//! 3. + Phong reflection with ν = 5 (7.2.3): a large, soft highlight;
//! 4. + Phong reflection with ν = 40: a small, sharp highlight;
//! 5. + distance attenuation (7.2.4) from a light close to the sphere.
//!
//! `cargo run --release --example sphere [OUT.png]` writes the picture (by default
//! `target/sphere.png`) and prints its path.

#[path = "support/mod.rs"]
mod support;

use phong::{Attenuation, Light, Material, Rgb, Scene, Shader, Spectrum, Vec3};

const PANEL: usize = 320;
const PANELS: usize = 5;
const GAP: usize = 8;
const SAMPLES: usize = 2; // per axis: 2×2 supersampling

/// The camera sits on +z looking at the origin; the sphere has radius 1 at the origin.
const EYE: Vec3<f32> = Vec3::new(0.0, 0.0, 6.0);
const BACKGROUND: [f32; 3] = [0.06, 0.06, 0.08];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| concat!(env!("CARGO_MANIFEST_DIR"), "/target/sphere.png").to_owned());

    let ambient = Spectrum::splat(0.15);
    let key = Light::point(
        Vec3::new(-6.0, 6.0, 8.0),
        Spectrum::splat(1.0),
        Attenuation::NONE,
    )?;
    // Panel 5: a light just above the upper left of the sphere, inverse-square falloff with a
    // constant term, so the side facing it is bright and the far side fades.
    let near = Light::point(
        Vec3::new(-1.1, 1.1, 1.1),
        Spectrum::splat(1.6),
        Attenuation::clamped(0.3, 0.0, 1.0)?,
    )?;
    let no_lights: [Light<f32, 3>; 0] = [];
    let keys = [key];
    let nears = [near];
    let dark = Scene::new(ambient, &no_lights)?;
    let lit = Scene::new(ambient, &keys)?;
    let close = Scene::new(ambient, &nears)?;

    let red_ambient = Spectrum::from([0.8, 0.25, 0.2]);
    let red_diffuse = Spectrum::from([0.75, 0.2, 0.15]);
    let white = Spectrum::splat(0.6);
    let matte = Material::new(red_ambient, red_diffuse, Spectrum::ZERO, 1.0)?;
    let soft = Material::new(red_ambient, red_diffuse, white, 5.0)?;
    let sharp = Material::new(red_ambient, red_diffuse, white, 40.0)?;

    let panels: [(&str, Shader<'_, f32, 3>); PANELS] = [
        ("ambient only (7.2.1)", dark.shader(&matte)),
        ("+ diffuse (7.2.2)", lit.shader(&matte)),
        ("+ Phong, nu = 5 (7.2.3)", lit.shader(&soft)),
        ("+ Phong, nu = 40 (7.2.3)", lit.shader(&sharp)),
        ("+ attenuation, near light (7.2.4)", close.shader(&sharp)),
    ];

    let width = PANELS * PANEL + (PANELS - 1) * GAP;
    let mut rgb = vec![0u8; width * PANEL * 3];
    for (k, (name, shader)) in panels.iter().enumerate() {
        let x0 = k * (PANEL + GAP);
        for y in 0..PANEL {
            for x in 0..PANEL {
                let c = pixel(shader, x, y);
                let i = (y * width + x0 + x) * 3;
                rgb[i..i + 3].copy_from_slice(&c);
            }
        }
        println!("panel {}: {name}; effects {:?}", k + 1, shader.terms());
    }
    // The gaps stay black (zero-initialised).
    support::write_png(&out, width, PANEL, &rgb)?;
    println!("wrote {out}");
    Ok(())
}

/// The average of `SAMPLES²` rays through pixel `(x, y)`, tone-mapped to 8-bit sRGB.
fn pixel(shader: &Shader<'_, f32, 3>, x: usize, y: usize) -> [u8; 3] {
    let mut sum = [0.0f32; 3];
    for sy in 0..SAMPLES {
        for sx in 0..SAMPLES {
            let u = (x as f32 + (sx as f32 + 0.5) / SAMPLES as f32) / PANEL as f32;
            let v = (y as f32 + (sy as f32 + 0.5) / SAMPLES as f32) / PANEL as f32;
            let c = radiance(shader, u, v);
            for (s, c) in sum.iter_mut().zip(c) {
                *s += c;
            }
        }
    }
    sum.map(|s| phong::srgb::encode_u8(s / (SAMPLES * SAMPLES) as f32))
}

/// The light seen along the ray through `(u, v) ∈ [0, 1]²` of the image plane.
fn radiance(shader: &Shader<'_, f32, 3>, u: f32, v: f32) -> [f32; 3] {
    // A pinhole camera with a field of view that frames the sphere with a margin.
    let half = 0.2;
    let dir = Vec3::new((2.0 * u - 1.0) * half, (1.0 - 2.0 * v) * half, -1.0).normalize();
    match hit_unit_sphere(EYE, dir) {
        Some(p) => {
            let lit: Rgb<f32> = shader.shade(p, p, EYE); // on a unit sphere the normal is P
            lit.into()
        }
        None => BACKGROUND,
    }
}

/// The nearest intersection of the ray `o + t·d` (unit `d`) with the unit sphere.
fn hit_unit_sphere(o: Vec3<f32>, d: Vec3<f32>) -> Option<Vec3<f32>> {
    let b = o.dot(d);
    let c = o.dot(o) - 1.0;
    let disc = b * b - c;
    (disc >= 0.0).then(|| o + d * (-b - disc.sqrt()))
}
