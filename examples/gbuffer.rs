//! A renderer's deferred shading pass: a 1920×1080 G-buffer (positions, normals, material ids of
//! a procedurally built scene: spheres on a floor, three lights) shaded with
//! `Shader::shade_batch`, in parallel over rows with rayon, written as a PNG.
//!
//! ```sh
//! cargo run --release --example gbuffer                 # writes target/gbuffer.png
//! cargo run --release --example gbuffer -- out.png --runs 3
//! ```
//!
//! It prints Mpixel/s for one thread and for all threads (best of `--runs` passes, default 7),
//! and, for comparison, the same pass with `Shader::shade` per pixel on one thread. Every
//! pass's pixels are checked to be bit-identical.

#[path = "support/gbuffer.rs"]
mod gbuffer;
#[path = "support/mod.rs"]
mod support;

use gbuffer::{Camera, GBuffer, Sphere};
use phong::{Attenuation, Light, Material, Rgb, Scene, Shader, Spectrum, Vec3};
use rayon::prelude::*;
use std::time::Instant;

const WIDTH: usize = 1920;
const HEIGHT: usize = 1080;
const CAMERA: Camera = Camera {
    eye: Vec3::new(0.0, 1.6, 7.5),
    half: 0.42,
    tilt: 0.12,
    floor: 60.0,
};
const SKY: Rgb<f32> = Spectrum([0.08, 0.09, 0.12]);

/// Spheres on the floor `y = 0` (material 0).
const SPHERES: [Sphere; 6] = [
    ([0.0, 1.0, 0.0], 1.0, 1),
    ([-2.4, 0.7, 0.8], 0.7, 2),
    ([2.3, 0.8, 0.6], 0.8, 3),
    ([-1.0, 0.35, 2.2], 0.35, 3),
    ([1.1, 0.45, 2.4], 0.45, 2),
    ([3.6, 1.2, -2.5], 1.2, 1),
];

fn pass(shaders: &[Shader<'_, f32, 3>], g: &GBuffer, out: &mut [Rgb<f32>], batch: bool) {
    out.par_chunks_mut(WIDTH)
        .enumerate()
        .for_each(|(y, row)| g.shade_row(shaders, CAMERA.eye, SKY, y, row, batch));
}

/// Best Mpixel/s of `runs` passes in the given pool.
fn time(
    pool: &rayon::ThreadPool,
    runs: usize,
    shaders: &[Shader<'_, f32, 3>],
    g: &GBuffer,
    out: &mut [Rgb<f32>],
    batch: bool,
) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..runs {
        let start = Instant::now();
        pool.install(|| pass(shaders, g, out, batch));
        best = best.min(start.elapsed().as_secs_f64());
    }
    (WIDTH * HEIGHT) as f64 / best / 1e6
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut out_path = concat!(env!("CARGO_MANIFEST_DIR"), "/target/gbuffer.png").to_owned();
    let mut runs = 7;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--runs" => runs = args.next().ok_or("--runs N")?.parse()?,
            _ => out_path = a,
        }
    }

    let lights = [
        Light::point(
            Vec3::new(-4.0, 6.0, 5.0),
            Spectrum::from([1.0, 0.95, 0.85]),
            Attenuation::clamped(1.0, 0.02, 0.004)?,
        )?,
        Light::point(
            Vec3::new(3.5, 2.0, 3.0),
            Spectrum::from([0.35, 0.45, 0.9]),
            Attenuation::clamped(0.3, 0.1, 0.08)?,
        )?,
        Light::directional(Vec3::new(0.3, 1.0, -0.6), Spectrum::splat(0.15))?,
    ];
    let scene = Scene::new(Spectrum::splat(0.06), &lights)?;
    let materials = [
        // The floor: matte.
        Material::new(
            Spectrum::splat(0.5),
            Spectrum::splat(0.55),
            Spectrum::ZERO,
            1.0,
        )?,
        // Red plastic, a sharp highlight.
        Material::new(
            Spectrum::from([0.7, 0.1, 0.1]),
            Spectrum::from([0.75, 0.12, 0.1]),
            Spectrum::splat(0.6),
            60.0,
        )?,
        // Green, broad highlight.
        Material::new(
            Spectrum::from([0.1, 0.5, 0.2]),
            Spectrum::from([0.15, 0.6, 0.25]),
            Spectrum::splat(0.35),
            8.0,
        )?,
        // Gold-ish metal, Blinn–Phong.
        Material::new(
            Spectrum::from([0.6, 0.45, 0.1]),
            Spectrum::from([0.5, 0.38, 0.1]),
            Spectrum::from([0.9, 0.8, 0.4]),
            120.0,
        )?
        .with_specular_model(phong::Specular::BlinnPhong),
    ];
    let shaders: Vec<Shader<'_, f32, 3>> = materials.iter().map(|m| scene.shader(m)).collect();

    let g = GBuffer::cast(WIDTH, HEIGHT, &CAMERA, &SPHERES);
    let mut image = vec![Spectrum::ZERO; WIDTH * HEIGHT];
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let all = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;

    let per_point = time(&one, runs.min(3), &shaders, &g, &mut image, false);
    let reference = image.clone();
    let single = time(&one, runs, &shaders, &g, &mut image, true);
    let identical_single = image == reference;
    let parallel = time(&all, runs, &shaders, &g, &mut image, true);
    let identical = identical_single && image == reference;

    println!(
        "G-buffer {WIDTH}×{HEIGHT}, {} lights, {} materials",
        lights.len(),
        materials.len()
    );
    println!("shade per pixel, 1 thread:  {per_point:7.1} Mpixel/s");
    println!(
        "shade_batch,     1 thread:  {single:7.1} Mpixel/s ({:.2}× per pixel)",
        single / per_point
    );
    println!(
        "shade_batch, {threads:2} threads:   {parallel:7.1} Mpixel/s ({:.2}× one thread, {:.0} % of linear)",
        parallel / single,
        100.0 * parallel / single / threads as f64
    );
    println!("every pass bit-identical: {identical}");
    if !identical {
        return Err("batch and per-pixel shading differ".into());
    }

    support::write_png(
        &out_path,
        WIDTH,
        HEIGHT,
        &gbuffer::to_srgb(&image, WIDTH, 1),
    )?;
    println!("wrote {out_path}");
    Ok(())
}
