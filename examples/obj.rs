//! What a renderer author recognises: an OBJ model and its MTL file, loaded with `tobj`,
//! rasterised by a small z-buffer rasteriser of this example's own (perspective-correct
//! position and normal per pixel: a G-buffer), and shaded per material with
//! `Shader::shade_batch`; the materials come from the MTL text through `phong::mtl`.
//!
//! `cargo run --release --example obj [-- OUT.png] [--model PATH.obj]` (default:
//! `examples/data/scene.obj`, CC0, and `target/obj.png`, both in the crate's directory, so it
//! runs from any directory; an error names the file it could not open or read).

mod support;

use phong::mtl::Materials;
use phong::{Attenuation, Light, Material, Rgb, Scene, Spectrum, Vec3};
use std::time::Instant;

const WIDTH: usize = 960;
const HEIGHT: usize = 720;
const EYE: [f32; 3] = [0.6, 2.4, 5.6];
const TARGET: [f32; 3] = [0.0, 0.45, 0.0];
const FOV_Y_DEGREES: f32 = 40.0;
const BACKGROUND: [u8; 3] = [18, 20, 28];

type V = [f32; 3];

fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V, b: V) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(a: V) -> V {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

/// A pinhole camera: world → (pixel x, pixel y, view depth).
struct Camera {
    eye: V,
    right: V,
    up: V,
    forward: V,
    focal: f32,
}

impl Camera {
    fn new() -> Self {
        let forward = unit(sub(TARGET, EYE));
        let right = unit(cross(forward, [0.0, 1.0, 0.0]));
        let up = cross(right, forward);
        let focal = (HEIGHT as f32 / 2.0) / (FOV_Y_DEGREES.to_radians() / 2.0).tan();
        Self {
            eye: EYE,
            right,
            up,
            forward,
            focal,
        }
    }

    fn project(&self, p: V) -> [f32; 3] {
        let d = sub(p, self.eye);
        let z = dot(d, self.forward);
        [
            WIDTH as f32 / 2.0 + self.focal * dot(d, self.right) / z,
            HEIGHT as f32 / 2.0 - self.focal * dot(d, self.up) / z,
            z,
        ]
    }
}

/// What the rasteriser leaves per pixel: the nearest surface's point, normal and material.
struct GBuffer {
    depth: Vec<f32>,
    point: Vec<Vec3<f32>>,
    normal: Vec<Vec3<f32>>,
    material: Vec<u32>,
}

const NONE: u32 = u32::MAX;

fn rasterise(camera: &Camera, models: &[tobj::Model]) -> GBuffer {
    let n = WIDTH * HEIGHT;
    let mut g = GBuffer {
        depth: vec![f32::INFINITY; n],
        point: vec![Vec3::ZERO; n],
        normal: vec![Vec3::ZERO; n],
        material: vec![NONE; n],
    };
    for model in models {
        let mesh = &model.mesh;
        let id = mesh.material_id.map_or(NONE, |m| m as u32);
        let at = |i: u32| -> (V, V) {
            let i = i as usize * 3;
            let p = [
                mesh.positions[i],
                mesh.positions[i + 1],
                mesh.positions[i + 2],
            ];
            let n = [mesh.normals[i], mesh.normals[i + 1], mesh.normals[i + 2]];
            (p, n)
        };
        for tri in mesh.indices.chunks_exact(3) {
            let v = [at(tri[0]), at(tri[1]), at(tri[2])];
            let s = v.map(|(p, _)| camera.project(p));
            if s.iter().any(|q| q[2] <= 0.05) {
                continue; // behind the camera (none here; a real renderer would clip)
            }
            let area = (s[1][0] - s[0][0]) * (s[2][1] - s[0][1])
                - (s[2][0] - s[0][0]) * (s[1][1] - s[0][1]);
            if area.abs() < 1e-9 {
                continue;
            }
            let (x0, x1) = (
                s.iter().map(|q| q[0]).fold(f32::MAX, f32::min),
                s.iter().map(|q| q[0]).fold(f32::MIN, f32::max),
            );
            let (y0, y1) = (
                s.iter().map(|q| q[1]).fold(f32::MAX, f32::min),
                s.iter().map(|q| q[1]).fold(f32::MIN, f32::max),
            );
            let (x0, x1) = (
                (x0.floor().max(0.0)) as usize,
                (x1.ceil().min(WIDTH as f32 - 1.0)) as usize,
            );
            let (y0, y1) = (
                (y0.floor().max(0.0)) as usize,
                (y1.ceil().min(HEIGHT as f32 - 1.0)) as usize,
            );
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let (px, py) = (x as f32 + 0.5, y as f32 + 0.5);
                    let edge = |a: [f32; 3], b: [f32; 3]| {
                        (b[0] - a[0]) * (py - a[1]) - (px - a[0]) * (b[1] - a[1])
                    };
                    let w = [
                        edge(s[1], s[2]) / area,
                        edge(s[2], s[0]) / area,
                        edge(s[0], s[1]) / area,
                    ];
                    if w.iter().any(|&wi| wi < 0.0) {
                        continue;
                    }
                    // Perspective-correct weights: interpolate attribute/z and 1/z.
                    let q = [w[0] / s[0][2], w[1] / s[1][2], w[2] / s[2][2]];
                    let inv_z = q[0] + q[1] + q[2];
                    let z = 1.0 / inv_z;
                    let i = y * WIDTH + x;
                    if z >= g.depth[i] {
                        continue;
                    }
                    let lerp = |f: &dyn Fn(usize) -> V| -> V {
                        let (a, b, c) = (f(0), f(1), f(2));
                        core::array::from_fn(|k| (q[0] * a[k] + q[1] * b[k] + q[2] * c[k]) * z)
                    };
                    g.depth[i] = z;
                    g.point[i] = Vec3::from(lerp(&|k| v[k].0));
                    g.normal[i] = Vec3::from(lerp(&|k| v[k].1)); // any length: phong normalises
                    g.material[i] = id;
                }
            }
        }
    }
    g
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    // Defaults from the crate's directory, so the example runs from any directory.
    let (mut out, mut model) = (
        concat!(env!("CARGO_MANIFEST_DIR"), "/target/obj.png").to_owned(),
        concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/scene.obj").to_owned(),
    );
    while let Some(a) = args.next() {
        match a.as_str() {
            "--model" => model = args.next().ok_or("--model needs a path")?,
            _ => out = a,
        }
    }
    let (models, tobj_materials) = tobj::load_obj(
        &model,
        &tobj::LoadOptions {
            triangulate: true,
            single_index: true,
            ..Default::default()
        },
    )
    .map_err(|e| format!("{model}: {e}"))?;
    let tobj_materials = tobj_materials.map_err(|e| format!("the MTL file of {model}: {e}"))?;
    // The MTL file the OBJ names, read by phong (tobj read it too; we use its names to map ids).
    let mtl_path = std::path::Path::new(&model).with_extension("mtl");
    let mtl_text =
        std::fs::read_to_string(&mtl_path).map_err(|e| format!("{}: {e}", mtl_path.display()))?;
    let mut by_name = std::collections::HashMap::new();
    for entry in Materials::<f32>::new(&mtl_text) {
        let e = entry.map_err(|e| format!("{}: {e}", mtl_path.display()))?;
        println!(
            "material {:>12}: Kd {:?}, Ks {:?}, ν {}, illum {:?}, {} textures, {} statements and {} unknown maps ignored",
            e.name,
            e.material.diffuse().0,
            e.material.specular().0,
            e.material.shininess(),
            e.illum,
            e.textures.count(),
            e.ignored.statements,
            e.ignored.textures
        );
        by_name.insert(e.name.to_owned(), e.material);
    }
    let materials: Vec<Material<f32, 3>> = tobj_materials
        .iter()
        .map(|m| {
            by_name.get(&m.name).copied().ok_or(format!(
                "{} is not in {}",
                m.name,
                mtl_path.display()
            ))
        })
        .collect::<Result<_, _>>()?;

    let camera = Camera::new();
    let t = Instant::now();
    let g = rasterise(&camera, &models);
    let raster = t.elapsed();
    let triangles: usize = models.iter().map(|m| m.mesh.indices.len() / 3).sum();

    let lights = [
        Light::point(
            Vec3::new(2.6_f32, 4.2, 3.4),
            Rgb::from([1.0, 0.93, 0.8]),
            Attenuation::clamped(0.4, 0.05, 0.02)?,
        )?,
        Light::directional(Vec3::new(-1.0, 0.8, -0.4), Rgb::from([0.12, 0.16, 0.25]))?,
    ];
    let scene = Scene::new(Rgb::splat(0.12), &lights)?;
    let eye = Vec3::from(EYE);

    // Sort the covered pixels by material in one pass, then shade each material's pixels in
    // one batch.
    let mut pixels: Vec<Vec<usize>> = vec![Vec::new(); materials.len()];
    for (i, &m) in g.material.iter().enumerate() {
        if let Some(list) = pixels.get_mut(m as usize) {
            list.push(i);
        }
    }
    let mut image = vec![Spectrum::<f32, 3>::ZERO; WIDTH * HEIGHT];
    let (mut shaded, mut shading) = (0, std::time::Duration::ZERO);
    for (material, pixels) in materials.iter().zip(&pixels) {
        let points: Vec<_> = pixels.iter().map(|&i| g.point[i]).collect();
        let normals: Vec<_> = pixels.iter().map(|&i| g.normal[i]).collect();
        let mut out = vec![Spectrum::ZERO; pixels.len()];
        let t = Instant::now();
        scene
            .shader(material)
            .shade_batch(&points, &normals, eye, &mut out)?;
        shading += t.elapsed();
        for (&i, o) in pixels.iter().zip(out) {
            image[i] = o;
        }
        shaded += pixels.len();
    }

    let mut rgb = Vec::with_capacity(WIDTH * HEIGHT * 3);
    for (px, &m) in image.iter().zip(&g.material) {
        if m == NONE {
            rgb.extend(BACKGROUND);
        } else {
            rgb.extend(px.bands().map(phong::srgb::encode_u8));
        }
    }
    support::write_png(&out, WIDTH, HEIGHT, &rgb)?;
    println!(
        "{triangles} triangles rasterised in {:.1} ms; {shaded} pixels shaded with shade_batch in {:.1} ms ({:.0} Mpixel/s)",
        raster.as_secs_f64() * 1e3,
        shading.as_secs_f64() * 1e3,
        shaded as f64 / shading.as_secs_f64() / 1e6
    );
    println!("wrote {out}");
    Ok(())
}
