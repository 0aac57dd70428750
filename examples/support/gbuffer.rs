//! A deferred renderer's first two passes, shared by the `gbuffer` and `spotlights` examples:
//! the geometry pass (a pinhole camera's rays against spheres on the floor `y = 0`) and the
//! shading of one row through `Shader::shade_batch`, a run of pixels with one material per call.

use phong::{Rgb, Shader, Spectrum, Vec3};

/// A sphere `(centre, radius, material)`; the floor is material 0.
pub type Sphere = ([f32; 3], f32, u8);

/// A pinhole camera at `eye` looking down −z: `half` is the tangent of half the vertical field
/// of view, `tilt` shifts the image plane down (a camera looking slightly down at the floor).
pub struct Camera {
    pub eye: Vec3<f32>,
    pub half: f32,
    pub tilt: f32,
    /// How far the floor reaches from the eye before it is sky.
    pub floor: f32,
}

/// What the geometry pass leaves per pixel.
pub struct GBuffer {
    pub width: usize,
    pub points: Vec<Vec3<f32>>,
    pub normals: Vec<Vec3<f32>>,
    /// 0: sky; `k ≥ 1`: material `k − 1`.
    pub material: Vec<u8>,
}

impl GBuffer {
    /// The geometry pass: per pixel the nearest sphere or floor point, its normal (not unit
    /// length, as a G-buffer may hold it) and material.
    pub fn cast(width: usize, height: usize, camera: &Camera, spheres: &[Sphere]) -> Self {
        let n = width * height;
        let mut g = Self {
            width,
            points: vec![Vec3::ZERO; n],
            normals: vec![Vec3::ZERO; n],
            material: vec![0; n],
        };
        let eye = camera.eye;
        let aspect = width as f32 / height as f32;
        for y in 0..height {
            for x in 0..width {
                let u = ((x as f32 + 0.5) / width as f32 * 2.0 - 1.0) * camera.half * aspect;
                let v = (1.0 - (y as f32 + 0.5) / height as f32 * 2.0) * camera.half - camera.tilt;
                let d = Vec3::new(u, v, -1.0).normalize();
                let mut best = (f32::INFINITY, Vec3::ZERO, Vec3::ZERO, 0u8);
                for &(c, r, m) in spheres {
                    let c = Vec3::from(c);
                    let oc = eye - c;
                    let b = oc.dot(d);
                    let disc = b * b - (oc.dot(oc) - r * r);
                    if disc > 0.0 {
                        let t = -b - disc.sqrt();
                        if t > 0.0 && t < best.0 {
                            let p = eye + d * t;
                            best = (t, p, (p - c) * 3.0, m + 1);
                        }
                    }
                }
                if d.y < 0.0 {
                    let t = -eye.y / d.y;
                    if t < best.0 && t < camera.floor {
                        best = (t, eye + d * t, Vec3::Y, 1);
                    }
                }
                let i = y * width + x;
                (g.points[i], g.normals[i], g.material[i]) = (best.1, best.2, best.3);
            }
        }
        g
    }

    /// Shades row `y` into `out` (one row): every run of pixels with the same material in one
    /// `shade_batch` call (`batch`), or point by point with `shade`; the sky is `sky`.
    pub fn shade_row(
        &self,
        shaders: &[Shader<'_, f32, 3>],
        eye: Vec3<f32>,
        sky: Rgb<f32>,
        y: usize,
        out: &mut [Rgb<f32>],
        batch: bool,
    ) {
        let row = y * self.width..(y + 1) * self.width;
        let (ids, pts, nrm) = (
            &self.material[row.clone()],
            &self.points[row.clone()],
            &self.normals[row],
        );
        let mut x = 0;
        while x < self.width {
            let id = ids[x];
            let end = x + ids[x..].iter().take_while(|&&m| m == id).count();
            if id == 0 {
                out[x..end].fill(sky);
            } else {
                let s = &shaders[usize::from(id - 1)];
                if batch {
                    s.shade_batch(&pts[x..end], &nrm[x..end], eye, &mut out[x..end])
                        .expect("equal lengths");
                } else {
                    for ((o, &p), &n) in out[x..end].iter_mut().zip(&pts[x..end]).zip(&nrm[x..end])
                    {
                        *o = s.shade(p, n, eye);
                    }
                }
            }
            x = end;
        }
    }
}

/// Linear RGB pixels to 8-bit sRGB, each output pixel the mean of a `k × k` block (`k = 1`: as
/// they are).
pub fn to_srgb(image: &[Rgb<f32>], width: usize, k: usize) -> Vec<u8> {
    let height = image.len() / width;
    let mut rgb = Vec::with_capacity(image.len() / (k * k) * 3);
    for y in (0..height - height % k).step_by(k) {
        for x in (0..width - width % k).step_by(k) {
            let mut sum = Spectrum::<f32, 3>::ZERO;
            for dy in 0..k {
                for dx in 0..k {
                    sum += image[(y + dy) * width + x + dx];
                }
            }
            let mean = sum * (1.0 / (k * k) as f32);
            rgb.extend(mean.bands().map(phong::srgb::encode_u8));
        }
    }
    rgb
}
