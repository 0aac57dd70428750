//! ns per shaded point (f32, 1024 fixed-seed points per iteration), in one run so every figure
//! is also a ratio:
//!
//! - `effects`: each effect set (ambient only, diffuse only, diffuse + specular, every term
//!   with attenuation) with 1, 4 and 16 point lights, for phong's run-time kernel selection
//!   (`Shader`), its compile-time selection (`shade_with`), and a hand-written glam
//!   implementation of the same formula (the code a user would write instead);
//! - `strategies`: the full model with one point light for every power strategy and knob;
//! - `power_step`: `t^40` alone for every strategy, beside std's and libm's `powf`.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use phong::{
    AmbientOnly, Attenuation, DiffuseOnly, DiffuseSpecular, EffectSet, Exact, ExactSqrt,
    FastInvSqrt, FastPow, Full, IntegerPower, Light, Material, Naive, Normalizer, Power, Powf, Rgb,
    Scene, Schlick, Spectrum, Table, Vec3,
};
use std::hint::black_box;

const POINTS: usize = 1024;
const EYE: [f32; 3] = [0.3, 0.2, 5.0];
const C: [f32; 3] = [1.0, 0.1, 0.02];
const NU: f32 = 40.0;
const IA: [f32; 3] = [0.1; 3];
const RA: [f32; 3] = [0.2, 0.1, 0.1];
const RD: [f32; 3] = [0.7, 0.2, 0.2];
const RW: [f32; 3] = [0.5; 3];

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

/// Points on the upper half of a unit sphere; the normal is the point (unnormalised input).
fn points() -> Vec<[f32; 3]> {
    let mut rng = Lcg(0x5eed);
    (0..POINTS)
        .map(|_| {
            let mut n = rng.vec();
            n[2] = n[2].abs() + 0.1;
            let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            n.map(|c| c / l)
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

/// The glam peer: SPEC's formula written directly for the terms `A`, `D`, `S`, `F`, with std's
/// `powf` and the seed's clamped attenuation.
mod peer {
    use glam::Vec3;

    pub struct Material {
        pub ambient: Vec3,
        pub diffuse: Vec3,
        pub specular: Vec3,
        pub shininess: f32,
    }

    #[inline]
    #[allow(
        clippy::too_many_arguments,
        reason = "the formula's inputs, as a user would pass them"
    )]
    pub fn shade<const A: bool, const D: bool, const S: bool, const F: bool>(
        ia: Vec3,
        lights: &[(Vec3, Vec3)],
        m: &Material,
        c: [f32; 3],
        p: Vec3,
        n: Vec3,
        eye: Vec3,
    ) -> Vec3 {
        let mut out = if A { ia * m.ambient } else { Vec3::ZERO };
        if !(D || S) {
            return out;
        }
        let n = n.normalize();
        let v = if S { (eye - p).normalize() } else { Vec3::ZERO };
        for &(position, intensity) in lights {
            let to = position - p;
            let d = to.length();
            let r = to / d;
            let ndr = n.dot(r);
            if ndr <= 0.0 {
                continue;
            }
            let mut reflected = if D {
                m.diffuse * ndr.min(1.0)
            } else {
                Vec3::ZERO
            };
            if S {
                let s = 2.0 * ndr * n - r;
                reflected += m.specular * v.dot(s).clamp(0.0, 1.0).powf(m.shininess);
            }
            let f = if F {
                (1.0 / (c[0] + c[1] * d + c[2] * d * d)).min(1.0)
            } else {
                1.0
            };
            out += f * intensity * reflected;
        }
        out
    }
}

fn bench_effects(c: &mut Criterion) {
    let pts = points();
    let eye = Vec3::from(EYE);
    let mut group = c.benchmark_group("effects");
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
        let peer_lights: Vec<(glam::Vec3, glam::Vec3)> = positions
            .iter()
            .map(|&p| (glam::Vec3::from(p), glam::Vec3::splat(0.8)))
            .collect();
        let none: [Light<f32, 3>; 0] = [];
        let with_ambient = Scene::new(Spectrum::from(IA), &none).unwrap();
        let unattenuated = Scene::new(Spectrum::ZERO, &plain).unwrap();
        let everything = Scene::new(Spectrum::from(IA), &attenuated).unwrap();
        let (ra, rd, rw): (Rgb<f32>, Rgb<f32>, Rgb<f32>) =
            (Spectrum::from(RA), Spectrum::from(RD), Spectrum::from(RW));
        let full = Material::new(ra, rd, rw, NU).unwrap();
        let diffuse = Material::new(Spectrum::ZERO, rd, Spectrum::ZERO, NU).unwrap();
        let diffuse_specular = Material::new(Spectrum::ZERO, rd, rw, NU).unwrap();
        let pm = peer::Material {
            ambient: glam::Vec3::from(RA),
            diffuse: glam::Vec3::from(RD),
            specular: glam::Vec3::from(RW),
            shininess: NU,
        };
        let ia = glam::Vec3::from(IA);

        macro_rules! set {
            ($name:literal, $scene:expr, $m:expr, $set:ty, $a:literal, $d:literal, $s:literal, $f:literal) => {{
                let (scene, m) = (&$scene, &$m);
                let shader = scene.shader(m);
                assert_eq!(
                    shader.terms(),
                    <$set as EffectSet>::EFFECTS,
                    "the data selects the set"
                );
                group.bench_with_input(
                    BenchmarkId::new(concat!($name, "/phong"), count),
                    &pts,
                    |b, pts| {
                        b.iter(|| {
                            for &p in pts {
                                let p = Vec3::from(black_box(p));
                                black_box(shader.shade(p, p, eye));
                            }
                        })
                    },
                );
                group.bench_with_input(
                    BenchmarkId::new(concat!($name, "/phong_fixed"), count),
                    &pts,
                    |b, pts| {
                        b.iter(|| {
                            for &p in pts {
                                let p = Vec3::from(black_box(p));
                                black_box(scene.shader(&m).effects::<$set>().shade(p, p, eye));
                            }
                        })
                    },
                );
                let lights = if $a && !$d && !$s {
                    &[][..]
                } else {
                    &peer_lights[..]
                };
                group.bench_with_input(
                    BenchmarkId::new(concat!($name, "/glam"), count),
                    &pts,
                    |b, pts| {
                        b.iter(|| {
                            for &p in pts {
                                let p = glam::Vec3::from(black_box(p));
                                black_box(peer::shade::<$a, $d, $s, $f>(
                                    ia,
                                    lights,
                                    &pm,
                                    C,
                                    p,
                                    p,
                                    glam::Vec3::from(EYE),
                                ));
                            }
                        })
                    },
                );
            }};
        }
        if count == 1 {
            set!(
                "ambient_only",
                with_ambient,
                full,
                AmbientOnly,
                true,
                false,
                false,
                false
            );
        }
        set!(
            "diffuse_only",
            unattenuated,
            diffuse,
            DiffuseOnly,
            false,
            true,
            false,
            false
        );
        set!(
            "diffuse_specular",
            unattenuated,
            diffuse_specular,
            DiffuseSpecular,
            false,
            true,
            true,
            false
        );
        set!("full", everything, full, Full, true, true, true, true);
    }
    group.finish();
}

fn bench_strategies(c: &mut Criterion) {
    let pts = points();
    let eye = Vec3::from(EYE);
    let positions = light_positions(1);
    let lights = [Light::point(
        Vec3::from(positions[0]),
        Spectrum::splat(0.8),
        Attenuation::clamped(C[0], C[1], C[2]).unwrap(),
    )
    .unwrap()];
    let scene = Scene::new(Spectrum::from(IA), &lights).unwrap();
    let m = Material::new(
        Spectrum::from(RA),
        Spectrum::from(RD),
        Spectrum::from(RW),
        NU,
    )
    .unwrap();
    let mut group = c.benchmark_group("strategies");
    group.throughput(Throughput::Elements(POINTS as u64));
    fn run<P: Power<f32>, R: Normalizer<f32>>(
        group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
        name: &str,
        scene: &Scene<'_, f32, 3>,
        m: &Material<f32, 3>,
        pts: &[[f32; 3]],
        eye: Vec3<f32>,
    ) {
        let shader = scene.shader(m).power::<P>().normalizer::<R>();
        group.bench_function(name, |b| {
            b.iter(|| {
                for &p in pts {
                    let p = Vec3::from(black_box(p));
                    black_box(shader.shade(p, p, eye));
                }
            })
        });
    }
    run::<Exact, ExactSqrt>(&mut group, "Exact", &scene, &m, &pts, eye);
    run::<Naive<Exact>, ExactSqrt>(&mut group, "Naive<Exact>", &scene, &m, &pts, eye);
    run::<Powf, ExactSqrt>(&mut group, "Powf", &scene, &m, &pts, eye);
    run::<IntegerPower, ExactSqrt>(&mut group, "IntegerPower", &scene, &m, &pts, eye);
    run::<Table<256>, ExactSqrt>(&mut group, "Table<256>", &scene, &m, &pts, eye);
    run::<Table<1024>, ExactSqrt>(&mut group, "Table<1024>", &scene, &m, &pts, eye);
    run::<Schlick, ExactSqrt>(&mut group, "Schlick", &scene, &m, &pts, eye);
    run::<FastPow, ExactSqrt>(&mut group, "FastPow", &scene, &m, &pts, eye);
    run::<Exact, FastInvSqrt>(&mut group, "Exact+FastInvSqrt", &scene, &m, &pts, eye);
    run::<FastPow, FastInvSqrt>(&mut group, "FastPow+FastInvSqrt", &scene, &m, &pts, eye);
    // f64, same scene.
    let lights64 = [Light::point(
        Vec3::new(
            positions[0][0].into(),
            positions[0][1].into(),
            positions[0][2].into(),
        ),
        Spectrum::splat(0.8),
        Attenuation::clamped(1.0, 0.1, 0.02).unwrap(),
    )
    .unwrap()];
    let scene64 = Scene::new(Spectrum::splat(0.1f64), &lights64).unwrap();
    let m64 = Material::new(
        Spectrum::from(RA.map(f64::from)),
        Spectrum::from(RD.map(f64::from)),
        Spectrum::from(RW.map(f64::from)),
        40.0,
    )
    .unwrap();
    let shader64 = scene64.shader(&m64);
    let eye64 = Vec3::new(0.3, 0.2, 5.0);
    group.bench_function("Exact f64", |b| {
        b.iter(|| {
            for &p in &pts {
                let p = black_box(p).map(f64::from);
                let p = Vec3::from(p);
                black_box(shader64.shade(p, p, eye64));
            }
        })
    });
    // The glam peer of the full model, in the same group for the ratio.
    let peer_lights = [(glam::Vec3::from(positions[0]), glam::Vec3::splat(0.8))];
    let pm = peer::Material {
        ambient: glam::Vec3::from(RA),
        diffuse: glam::Vec3::from(RD),
        specular: glam::Vec3::from(RW),
        shininess: NU,
    };
    group.bench_function("glam peer", |b| {
        b.iter(|| {
            for &p in &pts {
                let p = glam::Vec3::from(black_box(p));
                black_box(peer::shade::<true, true, true, true>(
                    glam::Vec3::from(IA),
                    &peer_lights,
                    &pm,
                    C,
                    p,
                    p,
                    glam::Vec3::from(EYE),
                ));
            }
        })
    });
    group.finish();
}

fn bench_power_step(c: &mut Criterion) {
    // 1024 highlight bases t = 1 − h, h in [0, 0.5): where t^40 is not negligible.
    let mut rng = Lcg(0x9a);
    let bases: Vec<phong::Base<f32>> = (0..POINTS)
        .map(|_| phong::Base::from_one_minus_cos((rng.next() + 1.0) * 0.25))
        .collect();
    let mut group = c.benchmark_group("power_step");
    group.throughput(Throughput::Elements(POINTS as u64));
    fn run<P: Power<f32>>(
        group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
        name: &str,
        bases: &[phong::Base<f32>],
    ) {
        let prepared = P::prepare(NU);
        group.bench_function(name, |b| {
            b.iter(|| {
                for &base in bases {
                    black_box(P::pow(&prepared, black_box(base)));
                }
            })
        });
    }
    run::<Exact>(&mut group, "Exact", &bases);
    run::<Powf>(&mut group, "Powf (libm powf)", &bases);
    run::<IntegerPower>(&mut group, "IntegerPower", &bases);
    run::<Table<256>>(&mut group, "Table<256>", &bases);
    run::<Table<1024>>(&mut group, "Table<1024>", &bases);
    run::<Schlick>(&mut group, "Schlick", &bases);
    run::<FastPow>(&mut group, "FastPow", &bases);
    group.bench_function("std powf", |b| {
        b.iter(|| {
            for &base in &bases {
                black_box(black_box(base).cos.powf(NU));
            }
        })
    });
    group.finish();
}

criterion_group!(benches, bench_effects, bench_strategies, bench_power_step);
criterion_main!(benches);
