//! What a renderer author recognises: an OBJ model and its MTL file, loaded with `tobj`,
//! rasterised by a small z-buffer rasteriser of this example's own (perspective-correct
//! position, normal and texture coordinates per pixel: a G-buffer), and shaded per material;
//! the materials and their texture maps come from the MTL text through `phong::mtl`.
//!
//! A material without maps is shaded with `Shader::shade_batch`. A textured one goes the
//! deferred way: `Shader::light_sums_batch` gives the light that reaches each pixel, the maps
//! give each pixel's coefficients (`map_Kd` times `Kd` for `R_d` and, without a `map_Ka`,
//! for `R_a` too, as most renderers do; `map_Ks` times `Ks` for `R_w`; 8-bit texels, colour
//! maps decoded from sRGB; bilinear filtering; `-s`, `-o`, `-clamp`, `-imfchan` and
//! `-colorspace` obeyed), and `LightSums::apply_batch` combines them. A `map_bump` height map
//! tilts each pixel's normal by its gradient (`-bm` scales the height, in scene units), which
//! the light sums take per point.
//!
//! `cargo run --release --example obj [-- OUT.png] [--model PATH.obj]` (default:
//! `examples/data/textured.obj`, CC0, built by `examples/data/make_textured.py`, and
//! `target/obj.png`, both in the crate's directory, so it runs from any directory; an error
//! names the file it could not open or read). `--model examples/data/scene.obj` renders the
//! untextured scene.

mod support;
#[path = "support/texture.rs"]
mod texture;

use phong::mtl::{Map, Materials};
use phong::{Attenuation, Coefficients, Light, LightSums, Material, Rgb, Scene, Spectrum, Vec3};
use std::time::{Duration, Instant};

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

/// What the rasteriser leaves per pixel: the nearest surface's point, normal, texture
/// coordinates, the triangle's `∂P/∂u` and `∂P/∂v` (for a bump map), and material.
struct GBuffer {
    depth: Vec<f32>,
    point: Vec<Vec3<f32>>,
    normal: Vec<Vec3<f32>>,
    uv: Vec<[f32; 2]>,
    tangents: Vec<(V, V)>,
    material: Vec<u32>,
}

/// A triangle's `∂P/∂u` and `∂P/∂v` from its positions and texture coordinates (zero
/// without texture coordinates or with a degenerate mapping).
fn tangents(p: [V; 3], t: [[f32; 2]; 3]) -> (V, V) {
    let (e1, e2) = (sub(p[1], p[0]), sub(p[2], p[0]));
    let (du1, dv1, du2, dv2) = (
        t[1][0] - t[0][0],
        t[1][1] - t[0][1],
        t[2][0] - t[0][0],
        t[2][1] - t[0][1],
    );
    let det = du1 * dv2 - du2 * dv1;
    if det.abs() < 1e-12 {
        return ([0.0; 3], [0.0; 3]);
    }
    let r = 1.0 / det;
    (
        core::array::from_fn(|k| (e1[k] * dv2 - e2[k] * dv1) * r),
        core::array::from_fn(|k| (e2[k] * du1 - e1[k] * du2) * r),
    )
}

const NONE: u32 = u32::MAX;

/// A material's maps, as this example uses them.
#[derive(Default)]
struct Maps {
    diffuse: Option<texture::Map>,
    specular: Option<texture::Map>,
    /// The height map and its `-bm`.
    bump: Option<(texture::Map, f32)>,
}

impl Maps {
    fn is_empty(&self) -> bool {
        self.diffuse.is_none() && self.specular.is_none() && self.bump.is_none()
    }

    /// Pixel `i`'s normal: the interpolated one, tilted by the height map's gradient (the
    /// height `bm·h` in scene units along the surface's `∂P/∂u`, `∂P/∂v`).
    fn normal(&self, g: &GBuffer, i: usize) -> Vec3<f32> {
        let n = g.normal[i];
        let Some((map, bm)) = &self.bump else {
            return n;
        };
        let n = <[f32; 3]>::from(n.normalize());
        let (t, b) = g.tangents[i];
        let [hu, hv] = map.gradient(g.uv[i]);
        // The height's gradient in space: the dual basis of (∂P/∂u, ∂P/∂v) in the tangent
        // plane, scaled by -bm.
        let (tt, tb, bb) = (dot(t, t), dot(t, b), dot(b, b));
        let det = tt * bb - tb * tb;
        if det.abs() < 1e-12 {
            return Vec3::from(n);
        }
        let (a, c) = ((hu * bb - hv * tb) / det, (hv * tt - hu * tb) / det);
        Vec3::from(core::array::from_fn(|k| n[k] - bm * (a * t[k] + c * b[k])))
    }

    /// The coefficients at `uv`: `Kd·map_Kd` (also for `R_a`, scaled by `Ka`), `Ks·map_Ks`.
    fn texel(&self, m: &Material<f32, 3>, uv: [f32; 2]) -> Coefficients<f32, 3> {
        let kd = self.diffuse.as_ref().map_or([1.0; 3], |t| t.rgb(uv));
        let ks = self.specular.as_ref().map_or(1.0, |t| t.scalar(uv));
        let (ka, d, s) = (m.ambient(), m.diffuse(), m.specular());
        // In range by construction: products of a validated material's values and texels in
        // [0, 1], so no check per pixel.
        Coefficients::trusted(
            Spectrum::ZERO,
            Spectrum(core::array::from_fn(|k| ka[k] * kd[k])),
            Spectrum(core::array::from_fn(|k| d[k] * kd[k])),
            Spectrum(core::array::from_fn(|k| s[k] * ks)),
        )
    }
}

/// Pixels shaded and the time it took (the shading calls, and the map sampling apart).
#[derive(Default)]
struct Timing {
    pixels: usize,
    shading: Duration,
    maps: Duration,
}

impl Timing {
    fn report(&self, what: &str) {
        if self.pixels > 0 {
            println!(
                "{} pixels, {what}: {:.1} ms ({:.0} Mpixel/s)",
                self.pixels,
                self.shading.as_secs_f64() * 1e3,
                self.pixels as f64 / self.shading.as_secs_f64() / 1e6
            );
        }
    }
}

fn rasterise(camera: &Camera, models: &[tobj::Model]) -> GBuffer {
    let n = WIDTH * HEIGHT;
    let mut g = GBuffer {
        depth: vec![f32::INFINITY; n],
        point: vec![Vec3::ZERO; n],
        normal: vec![Vec3::ZERO; n],
        uv: vec![[0.0; 2]; n],
        tangents: vec![([0.0; 3], [0.0; 3]); n],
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
        let uv = |i: u32| -> [f32; 2] {
            let i = i as usize * 2;
            match mesh.texcoords.get(i..i + 2) {
                Some(&[u, v]) => [u, v],
                _ => [0.0; 2],
            }
        };
        for tri in mesh.indices.chunks_exact(3) {
            let v = [at(tri[0]), at(tri[1]), at(tri[2])];
            let t = [uv(tri[0]), uv(tri[1]), uv(tri[2])];
            let frame = tangents(v.map(|(p, _)| p), t);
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
                    let tc = lerp(&|k| [t[k][0], t[k][1], 0.0]);
                    g.uv[i] = [tc[0], tc[1]];
                    g.tangents[i] = frame;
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
        concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/textured.obj").to_owned(),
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
    let dir = mtl_path.parent().unwrap_or(std::path::Path::new("."));
    let mut by_name = std::collections::HashMap::new();
    for entry in Materials::<f32>::new(&mtl_text) {
        let e = entry.map_err(|e| format!("{}: {e}", mtl_path.display()))?;
        let mut maps = Maps::default();
        for t in e.textures {
            if !dir.join(t.file).exists() {
                // As renderers do: a missing map is reported, and the material shades without it.
                println!(
                    "  {}: `{}` names {}, which is not there: not used",
                    e.name, t.keyword, t.file
                );
                continue;
            }
            match t.map {
                Map::Diffuse => maps.diffuse = Some(texture::Map::load(dir, &t, true)?),
                Map::Specular => maps.specular = Some(texture::Map::load(dir, &t, false)?),
                Map::Bump => {
                    maps.bump = Some((
                        texture::Map::load(dir, &t, false)?,
                        t.options.bump_multiplier,
                    ));
                }
                _ => println!("  {}: `{}` not used by this example", e.name, t.keyword),
            }
        }
        println!(
            "material {:>12}: Kd {:?}, Ks {:?}, ν {}, illum {:?}, {} texture statements, {} statements and {} unknown maps ignored",
            e.name,
            e.material.diffuse().0,
            e.material.specular().0,
            e.material.shininess(),
            e.illum,
            e.textures.count(),
            e.ignored.statements,
            e.ignored.textures
        );
        by_name.insert(e.name.to_owned(), (e.material, maps));
    }
    let materials: Vec<(Material<f32, 3>, Maps)> = tobj_materials
        .iter()
        .map(|m| {
            by_name
                .remove(&m.name)
                .ok_or(format!("{} is not in {}", m.name, mtl_path.display()))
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
        // Low and behind, so that its mirror image on the floor is in view.
        Light::point(
            Vec3::new(-3.0_f32, 2.0, -3.0),
            Rgb::from([0.5, 0.55, 0.6]),
            Attenuation::clamped(0.5, 0.05, 0.01)?,
        )?,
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
    let mut plain = Timing::default();
    let mut textured = Timing::default();
    for ((material, maps), pixels) in materials.iter().zip(&pixels) {
        let points: Vec<_> = pixels.iter().map(|&i| g.point[i]).collect();
        let shader = scene.shader(material);
        let mut out = vec![Spectrum::ZERO; pixels.len()];
        if maps.is_empty() {
            let normals: Vec<_> = pixels.iter().map(|&i| g.normal[i]).collect();
            let t = Instant::now();
            shader.shade_batch(&points, &normals, eye, &mut out)?;
            plain.shading += t.elapsed();
            plain.pixels += pixels.len();
        } else {
            // Per-pixel normals (a bump map tilts them), then the light sums, then the texels.
            let t = Instant::now();
            let normals: Vec<_> = pixels.iter().map(|&i| maps.normal(&g, i)).collect();
            let mut sums = vec![LightSums::ZERO; pixels.len()];
            textured.maps += t.elapsed();
            let t = Instant::now();
            shader.light_sums_batch(&points, &normals, eye, &mut sums)?;
            textured.shading += t.elapsed();
            let t = Instant::now();
            let texels: Vec<_> = pixels
                .iter()
                .map(|&i| maps.texel(material, g.uv[i]))
                .collect();
            textured.maps += t.elapsed();
            let t = Instant::now();
            LightSums::apply_batch(&sums, &texels, &mut out)?;
            textured.shading += t.elapsed();
            textured.pixels += pixels.len();
        }
        for (&i, o) in pixels.iter().zip(out) {
            image[i] = o;
        }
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
        "{triangles} triangles rasterised in {:.1} ms",
        raster.as_secs_f64() * 1e3
    );
    plain.report("untextured: shade_batch");
    textured.report("textured: light_sums_batch + apply_batch");
    if textured.pixels > 0 {
        println!(
            "  and the maps sampled (bump normals, bilinear texels; this example's code) in {:.1} ms: {:.0} Mpixel/s in all",
            textured.maps.as_secs_f64() * 1e3,
            textured.pixels as f64 / (textured.shading + textured.maps).as_secs_f64() / 1e6
        );
    }
    println!("wrote {out}");
    Ok(())
}
