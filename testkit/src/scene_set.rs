//! The accuracy example's fixed scene set (seeded, the same on every machine): used by the
//! example and by the test that checks the `led` module's 8-bit figures against it.

use crate::Rng;
use phong::{Attenuation, Light, Material, Real, Scene, Spectrum, Vec3};

/// One scene: lights, a material, and the points (with normals) of a unit sphere seen by it.
pub struct SceneSpec {
    lights: Vec<([f64; 3], [f64; 3], [f64; 3])>, // position, intensity, attenuation c
    ambient: [f64; 3],
    material: [[f64; 3]; 3],
    shininess: f64,
}

pub const EYE: [f64; 3] = [0.0, 0.0, 5.0];

pub fn scenes(count: usize) -> Vec<SceneSpec> {
    let mut rng = Rng(0x6163_6375_7261_6379);
    const NUS: [f64; 6] = [5.0, 10.0, 20.0, 40.0, 80.0, 128.0];
    (0..count)
        .map(|_| {
            let lights = (0..1 + (rng.unit() * 3.0) as usize)
                .map(|_| {
                    let pos = [
                        rng.range(-4.0, 4.0),
                        rng.range(-4.0, 4.0),
                        rng.range(1.0, 6.0),
                    ];
                    let i = [0; 3].map(|_| rng.range(0.2, 1.0));
                    (pos, i, [1.0, rng.range(0.0, 0.2), rng.range(0.0, 0.05)])
                })
                .collect();
            SceneSpec {
                lights,
                ambient: [0; 3].map(|_| rng.range(0.0, 0.15)),
                material: [
                    [0; 3].map(|_| rng.range(0.0, 0.3)),
                    [0; 3].map(|_| rng.range(0.2, 0.8)),
                    [0; 3].map(|_| rng.range(0.1, 0.6)),
                ],
                shininess: NUS[(rng.unit() * NUS.len() as f64) as usize],
            }
        })
        .collect()
}

/// Points on the visible half of the unit sphere, on a fixed spiral.
pub fn sphere_points(count: usize) -> Vec<[f64; 3]> {
    (0..count)
        .map(|i| {
            let z = 1.0 - (i as f64 + 0.5) / count as f64; // visible hemisphere, z in (0, 1)
            let r = (1.0 - z * z).sqrt();
            let a = i as f64 * 2.399_963_229_728_653;
            [r * a.cos(), r * a.sin(), z]
        })
        .collect()
}

pub fn v<T: Real>(a: [f64; 3]) -> Vec3<T> {
    Vec3::new(T::from_f64(a[0]), T::from_f64(a[1]), T::from_f64(a[2]))
}

pub fn sp<T: Real>(a: [f64; 3]) -> Spectrum<T, 3> {
    Spectrum::from(a.map(T::from_f64))
}

/// The scenes of the set, built in `T`, and the sphere points.
pub struct Built<T> {
    pub lights: Vec<Vec<Light<T, 3>>>,
    pub materials: Vec<Material<T, 3>>,
    pub ambient: Vec<Spectrum<T, 3>>,
    pub points: Vec<Vec3<T>>,
}

impl<T: Real> Built<T> {
    pub fn new(specs: &[SceneSpec], pts: &[[f64; 3]]) -> Self {
        let light = |&(p, i, c): &([f64; 3], [f64; 3], [f64; 3])| {
            let a = Attenuation::clamped(T::from_f64(c[0]), T::from_f64(c[1]), T::from_f64(c[2]))
                .unwrap();
            Light::point(v(p), sp(i), a).unwrap()
        };
        Self {
            lights: specs
                .iter()
                .map(|s| s.lights.iter().map(light).collect())
                .collect(),
            materials: specs
                .iter()
                .map(|s| {
                    Material::new(
                        sp(s.material[0]),
                        sp(s.material[1]),
                        sp(s.material[2]),
                        T::from_f64(s.shininess),
                    )
                    .unwrap()
                })
                .collect(),
            ambient: specs.iter().map(|s| sp(s.ambient)).collect(),
            points: pts.iter().map(|&p| v(p)).collect(),
        }
    }

    pub fn scenes(&self) -> Vec<Scene<'_, T, 3>> {
        self.lights
            .iter()
            .zip(&self.ambient)
            .map(|(l, a)| Scene::new(*a, l).unwrap())
            .collect()
    }
}
