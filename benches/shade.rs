//! ns per shaded point: phong's evaluator for each effect set and light count, beside a
//! hand-written glam implementation of the same formula (the code a user would write
//! instead), in one run so that every figure is also a ratio.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use phong::{Attenuation, Light, Material, Rgb, Scene, Spectrum, Vec3};
use std::hint::black_box;

const POINTS: usize = 1024;

/// A fixed-seed linear congruential generator: the same inputs in every run.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((self.0 >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
    }
    fn vec(&mut self) -> [f32; 3] {
        [self.next(), self.next(), self.next()]
    }
}

/// Points on the upper half of a unit sphere with their normals, and an eye above.
fn inputs() -> Vec<([f32; 3], [f32; 3])> {
    let mut rng = Lcg(0x5eed);
    (0..POINTS)
        .map(|_| {
            let mut n = rng.vec();
            n[2] = n[2].abs() + 0.1;
            let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            let n = n.map(|c| c / l);
            (n, n)
        })
        .collect()
}

fn light_positions(count: usize) -> Vec<[f32; 3]> {
    let mut rng = Lcg(0x11);
    (0..count)
        .map(|_| rng.vec().map(|c| c * 4.0))
        .map(|[x, y, z]| [x, y, z.abs() + 2.0])
        .collect()
}

const EYE: [f32; 3] = [0.3, 0.2, 5.0];
const C: [f32; 3] = [1.0, 0.1, 0.02];

/// The glam peer: SPEC's formula written directly, full model with clamped attenuation.
mod peer {
    use glam::Vec3;

    pub struct Light {
        pub position: Vec3,
        pub intensity: Vec3,
    }

    pub struct Material {
        pub ambient: Vec3,
        pub diffuse: Vec3,
        pub specular: Vec3,
        pub shininess: f32,
    }

    #[inline]
    pub fn shade(
        ia: Vec3,
        lights: &[Light],
        m: &Material,
        c: [f32; 3],
        p: Vec3,
        n: Vec3,
        eye: Vec3,
    ) -> Vec3 {
        let n = n.normalize();
        let v = (eye - p).normalize();
        let mut out = ia * m.ambient;
        for l in lights {
            let to = l.position - p;
            let d = to.length();
            let r = to / d;
            let ndr = n.dot(r);
            if ndr <= 0.0 {
                continue;
            }
            let s = 2.0 * ndr * n - r;
            let spec = v.dot(s).clamp(0.0, 1.0).powf(m.shininess);
            let f = (1.0 / (c[0] + c[1] * d + c[2] * d * d)).min(1.0);
            out += f * l.intensity * (m.diffuse * ndr.min(1.0) + m.specular * spec);
        }
        out
    }
}

fn bench(c: &mut Criterion) {
    let points = inputs();
    let eye = Vec3::from(EYE);
    let mut group = c.benchmark_group("shade_f32");
    group.throughput(Throughput::Elements(POINTS as u64));
    for count in [1usize, 4, 16] {
        let positions = light_positions(count);
        let attenuated: Vec<Light<f32, 3>> = positions
            .iter()
            .map(|&p| {
                Light::point(
                    Vec3::from(p),
                    Spectrum::splat(0.8),
                    Attenuation::clamped(C[0], C[1], C[2]).unwrap(),
                )
                .unwrap()
            })
            .collect();
        let plain: Vec<Light<f32, 3>> = positions
            .iter()
            .map(|&p| Light::point(Vec3::from(p), Spectrum::splat(0.8), Attenuation::NONE).unwrap())
            .collect();
        let ambient: Rgb<f32> = Spectrum::splat(0.1);
        let full_scene = Scene::new(ambient, &attenuated).unwrap();
        let plain_scene = Scene::new(Spectrum::ZERO, &plain).unwrap();
        let ambient_scene = Scene::new(ambient, &[]).unwrap();
        let (ra, rd, rw) = (
            Spectrum::from([0.2, 0.1, 0.1]),
            Spectrum::from([0.7, 0.2, 0.2]),
            Spectrum::splat(0.5),
        );
        let full = Material::new(ra, rd, rw, 40.0).unwrap();
        let diffuse = Material::new(Spectrum::ZERO, rd, Spectrum::ZERO, 1.0).unwrap();
        let diffuse_specular = Material::new(Spectrum::ZERO, rd, rw, 40.0).unwrap();
        let sets = [
            ("ambient_only", ambient_scene.shader(&full)),
            ("diffuse_only", plain_scene.shader(&diffuse)),
            ("diffuse_specular", plain_scene.shader(&diffuse_specular)),
            ("full_attenuated", full_scene.shader(&full)),
        ];
        for (name, shader) in &sets {
            group.bench_with_input(
                BenchmarkId::new(format!("phong/{name}"), count),
                &points,
                |b, pts| {
                    b.iter(|| {
                        for &(p, n) in pts {
                            black_box(shader.shade(Vec3::from(black_box(p)), Vec3::from(n), eye));
                        }
                    })
                },
            );
        }
        let peer_lights: Vec<peer::Light> = positions
            .iter()
            .map(|&p| peer::Light {
                position: glam::Vec3::from(p),
                intensity: glam::Vec3::splat(0.8),
            })
            .collect();
        let peer_m = peer::Material {
            ambient: glam::Vec3::new(0.2, 0.1, 0.1),
            diffuse: glam::Vec3::new(0.7, 0.2, 0.2),
            specular: glam::Vec3::splat(0.5),
            shininess: 40.0,
        };
        let (ia, geye) = (glam::Vec3::splat(0.1), glam::Vec3::from(EYE));
        group.bench_with_input(
            BenchmarkId::new("glam_peer/full_attenuated", count),
            &points,
            |b, pts| {
                b.iter(|| {
                    for &(p, n) in pts {
                        let p = glam::Vec3::from(black_box(p));
                        black_box(peer::shade(
                            ia,
                            &peer_lights,
                            &peer_m,
                            C,
                            p,
                            glam::Vec3::from(n),
                            geye,
                        ));
                    }
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
