//! ns per shaded point, in one run so every figure is also a ratio (`BENCHMARKS.md`).
//!
//! Workloads (f32 RGB, one attenuated point light unless said otherwise):
//! - `sphere`: 4096 points on the upper half of a unit sphere, the normal is the point;
//! - `box`: 4096 random points in a box with random, unnormalised normals tilted towards +z,
//!   so that a good share faces away from the light (branches cannot predict it);
//! - `box_sharp`: the same with ν = 1000.
//!
//! Peers: the crate docs' formula written with glam as a user would — `normalize()`, an early
//! `continue` when unlit, std's `powf` — called two ways: **per call** (inputs opaque to the
//! optimiser per call, as a rasteriser's fragment shader calls it) and as a **plain loop** over
//! the AoS slices (the compiler may vectorise it).
//!
//! Groups: `per_call` and `loop` on each workload; `lights` (1, 4, 16 lights); `strategies`
//! (every power strategy and normaliser through `shade_batch` and per call); `f64`;
//! `effects` (compile-time sets against their own peers); `power_step` (`t^40` alone).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use phong::{
    AmbientOnly, Attenuation, DiffuseOnly, DiffuseSpecular, EffectSet, Full, Light, Material,
    Normalizer, Power, Rgb, Scene, Spectrum, Vec3,
};
use phong_testkit::{for_each_power, for_each_power_and_normalizer};
use std::hint::black_box;

use phong_testkit::per_point_form;
use phong_testkit::workloads::*;

#[path = "common/setup.rs"]
mod setup;
use setup::{Setup, g3, setup, v3};

#[path = "common/peer.rs"]
mod peer;

type Group<'a> = criterion::BenchmarkGroup<'a, criterion::measurement::WallTime>;

/// The peer per call and in a plain loop, for the full model.
fn peer_benches(group: &mut Group<'_>, id: &str, s: &Setup, w: &Workload) {
    let (pts, nrm) = (g3(&w.points), g3(&w.normals));
    let (ia, eye) = (glam::Vec3::from(IA), glam::Vec3::from(EYE));
    let shade = |p, n| {
        peer::shade::<true, true, true, true>(ia, &s.peer_lights, &s.peer_material, C, p, n, eye)
    };
    group.bench_function(format!("{id}/glam per call"), |b| {
        b.iter(|| {
            for (&p, &n) in pts.iter().zip(&nrm) {
                black_box(shade(black_box(p), black_box(n)));
            }
        })
    });
    group.bench_function(format!("{id}/glam per call, by ref"), |b| {
        b.iter(|| {
            for (p, n) in pts.iter().zip(&nrm) {
                black_box(shade(*black_box(p), *black_box(n)));
            }
        })
    });
    let mut out = vec![glam::Vec3::ZERO; POINTS];
    group.bench_function(format!("{id}/glam loop"), |b| {
        b.iter(|| {
            for ((o, &p), &n) in out.iter_mut().zip(black_box(&pts)).zip(black_box(&nrm)) {
                *o = shade(p, n);
            }
            black_box(&mut out);
        })
    });
}

/// phong per call, in a plain loop, and batched, for the shader `shader`.
fn phong_benches<P: Power<f32>, R: Normalizer<f32>>(
    group: &mut Group<'_>,
    id: &str,
    shader: &phong::Shader<'_, f32, 3, P, R>,
    w: &Workload,
    forms: &[&str],
) {
    let (pts, nrm) = (v3(&w.points), v3(&w.normals));
    let eye = Vec3::from(EYE);
    let mut out = vec![Spectrum::ZERO; POINTS];
    for &form in forms {
        group.bench_function(format!("{id}/{form}"), |b| match form {
            "shade_batch" => b.iter(|| {
                shader
                    .shade_batch(black_box(&pts), black_box(&nrm), eye, &mut out)
                    .unwrap();
                black_box(&mut out);
            }),
            form => per_point_form!(b, form, shader, pts, nrm, eye, out),
        });
    }
}

fn bench_workloads(c: &mut Criterion) {
    for w in [
        sphere(),
        random_box("box", 40.0),
        random_box("box_sharp", 1000.0),
    ] {
        let mut group = c.benchmark_group(w.name);
        group.throughput(Throughput::Elements(POINTS as u64));
        let s = setup(1, w.nu);
        let scene = Scene::new(Spectrum::from(IA), &s.lights).unwrap();
        peer_benches(&mut group, "1 light", &s, &w);
        let shader = scene.shader(&s.material);
        phong_benches(
            &mut group,
            "1 light",
            &shader,
            &w,
            &[PER_POINT_FORMS.as_slice(), &["shade_batch"]].concat(),
        );
        let (pts, nrm, eye) = (v3(&w.points), v3(&w.normals), Vec3::from(EYE));
        group.bench_function("1 light/scene.shade per call", |b| {
            b.iter(|| {
                for (&p, &n) in pts.iter().zip(&nrm) {
                    black_box(scene.shade(&s.material, black_box(p), black_box(n), eye));
                }
            })
        });
        group.finish();
    }
}

fn bench_lights(c: &mut Criterion) {
    let w = random_box("box", 40.0);
    let mut group = c.benchmark_group("lights");
    group.throughput(Throughput::Elements(POINTS as u64));
    for count in [4usize, 16] {
        let s = setup(count, w.nu);
        let scene = Scene::new(Spectrum::from(IA), &s.lights).unwrap();
        let id = format!("{count} lights");
        peer_benches(&mut group, &id, &s, &w);
        phong_benches(
            &mut group,
            &id,
            &scene.shader(&s.material),
            &w,
            &["shade per call", "shade_batch"],
        );
    }
    group.finish();
}

fn bench_strategies(c: &mut Criterion) {
    let w = random_box("box", 40.0);
    let s = setup(1, w.nu);
    let scene = Scene::new(Spectrum::from(IA), &s.lights).unwrap();
    let mut group = c.benchmark_group("strategies");
    group.throughput(Throughput::Elements(POINTS as u64));
    let base = scene.shader(&s.material);
    let forms = ["shade per call", "shade_batch"];
    // Every power strategy with every normaliser: the one list (`testkit/src/knobs.rs`).
    macro_rules! with_both {
        ($p:ty, $pname:expr, $r:ty, $rname:expr) => {
            let name = phong_testkit::knobs::knob_name($pname, $rname);
            let shader = base.power::<$p>().normalizer::<$r>();
            phong_benches(&mut group, &name, &shader, &w, &forms);
        };
    }
    for_each_power_and_normalizer!(with_both);
    group.finish();
}

fn bench_f64(c: &mut Criterion) {
    let w = random_box("box", 40.0);
    let positions = light_positions(1);
    let d3 = |a: [f32; 3]| Vec3::new(a[0].into(), a[1].into(), a[2].into());
    let lights = [Light::point(
        d3(positions[0]),
        Spectrum::splat(f64::from(INTENSITY)),
        Attenuation::clamped(C[0].into(), C[1].into(), C[2].into()).unwrap(),
    )
    .unwrap()];
    let scene = Scene::new(Spectrum::from(IA.map(f64::from)), &lights).unwrap();
    let m = Material::new(
        Spectrum::from(RA.map(f64::from)),
        Spectrum::from(RD.map(f64::from)),
        Spectrum::from(RW.map(f64::from)),
        f64::from(w.nu),
    )
    .unwrap();
    let shader = scene.shader(&m);
    let pts: Vec<Vec3<f64>> = w.points.iter().map(|&p| d3(p)).collect();
    let nrm: Vec<Vec3<f64>> = w.normals.iter().map(|&p| d3(p)).collect();
    let eye = d3(EYE);
    let mut group = c.benchmark_group("f64");
    group.throughput(Throughput::Elements(POINTS as u64));
    let dv = |v: Vec3<f64>| glam::DVec3::new(v.x, v.y, v.z);
    let (gp, gn): (Vec<_>, Vec<_>) = (
        pts.iter().map(|&p| dv(p)).collect(),
        nrm.iter().map(|&n| dv(n)).collect(),
    );
    let peer_lights = [(
        dv(d3(positions[0])),
        glam::DVec3::splat(f64::from(INTENSITY)),
    )];
    let pm = peer::Material {
        ambient: dv(d3(RA)),
        diffuse: dv(d3(RD)),
        specular: dv(d3(RW)),
        shininess: f64::from(w.nu),
    };
    let cc = C.map(f64::from);
    let (gia, geye) = (dv(d3(IA)), dv(eye));
    let mut gout = vec![glam::DVec3::ZERO; POINTS];
    group.bench_function("1 light/glam per call", |b| {
        b.iter(|| {
            for (&p, &n) in gp.iter().zip(&gn) {
                black_box(peer::shade64::<true, true, true, true>(
                    gia,
                    &peer_lights,
                    &pm,
                    cc,
                    black_box(p),
                    black_box(n),
                    geye,
                ));
            }
        })
    });
    group.bench_function("1 light/glam loop", |b| {
        b.iter(|| {
            for ((o, &p), &n) in gout.iter_mut().zip(black_box(&gp)).zip(black_box(&gn)) {
                *o =
                    peer::shade64::<true, true, true, true>(gia, &peer_lights, &pm, cc, p, n, geye);
            }
            black_box(&mut gout);
        })
    });
    group.bench_function("1 light/shade per call", |b| {
        b.iter(|| {
            for (&p, &n) in pts.iter().zip(&nrm) {
                black_box(shader.shade(black_box(p), black_box(n), eye));
            }
        })
    });
    let mut out = vec![Spectrum::ZERO; POINTS];
    group.bench_function("1 light/shade_batch", |b| {
        b.iter(|| {
            shader
                .shade_batch(black_box(&pts), black_box(&nrm), eye, &mut out)
                .unwrap();
            black_box(&mut out);
        })
    });
    group.finish();
}

fn bench_effects(c: &mut Criterion) {
    let w = sphere();
    let (pts, eye) = (v3(&w.points), Vec3::from(EYE));
    let mut group = c.benchmark_group("effects");
    group.throughput(Throughput::Elements(POINTS as u64));
    let s = setup(1, w.nu);
    let plain: Vec<Light<f32, 3>> = s
        .lights
        .iter()
        .map(|l| match *l.source() {
            phong::Source::Point { position, .. } => {
                Light::point(position, l.intensity(), Attenuation::NONE).unwrap()
            }
            _ => *l, // directional: no attenuation to remove
        })
        .collect();
    let none: [Light<f32, 3>; 0] = [];
    let with_ambient = Scene::new(Spectrum::from(IA), &none).unwrap();
    let unattenuated = Scene::new(Spectrum::ZERO, &plain).unwrap();
    let everything = Scene::new(Spectrum::from(IA), &s.lights).unwrap();
    let (ra, rd, rw): (Rgb<f32>, Rgb<f32>, Rgb<f32>) =
        (Spectrum::from(RA), Spectrum::from(RD), Spectrum::from(RW));
    let full = Material::new(ra, rd, rw, w.nu).unwrap();
    let diffuse = Material::new(Spectrum::ZERO, rd, Spectrum::ZERO, w.nu).unwrap();
    let diffuse_specular = Material::new(Spectrum::ZERO, rd, rw, w.nu).unwrap();
    let (ia, geye) = (glam::Vec3::from(IA), glam::Vec3::from(EYE));
    let gpts = g3(&w.points);
    let mut out = vec![Spectrum::ZERO; POINTS];
    macro_rules! set {
        ($name:literal, $scene:expr, $m:expr, $set:ty, $a:literal, $d:literal, $s:literal, $f:literal) => {{
            let shader = $scene.shader(&$m);
            assert_eq!(
                shader.terms(),
                <$set as EffectSet>::EFFECTS,
                "the data selects the set"
            );
            let fixed = shader.effects::<$set>();
            group.bench_function(concat!($name, "/shade per call, from data"), |b| {
                b.iter(|| {
                    for &p in &pts {
                        black_box(shader.shade(black_box(p), p, eye));
                    }
                })
            });
            group.bench_function(concat!($name, "/shade per call, fixed set"), |b| {
                b.iter(|| {
                    for &p in &pts {
                        black_box(fixed.shade(black_box(p), p, eye));
                    }
                })
            });
            group.bench_function(concat!($name, "/shade_batch, fixed set"), |b| {
                b.iter(|| {
                    fixed
                        .shade_batch(black_box(&pts), &pts, eye, &mut out)
                        .unwrap();
                    black_box(&mut out);
                })
            });
            let lights = if $a && !$d && !$s {
                &[][..]
            } else {
                &s.peer_lights[..]
            };
            group.bench_function(concat!($name, "/glam per call"), |b| {
                b.iter(|| {
                    for &p in &gpts {
                        let p = black_box(p);
                        black_box(peer::shade::<$a, $d, $s, $f>(
                            ia,
                            lights,
                            &s.peer_material,
                            C,
                            p,
                            p,
                            geye,
                        ));
                    }
                })
            });
        }};
    }
    set!(
        "ambient only",
        with_ambient,
        full,
        AmbientOnly,
        true,
        false,
        false,
        false
    );
    set!(
        "diffuse only",
        unattenuated,
        diffuse,
        DiffuseOnly,
        false,
        true,
        false,
        false
    );
    set!(
        "diffuse specular",
        unattenuated,
        diffuse_specular,
        DiffuseSpecular,
        false,
        true,
        true,
        false
    );
    set!("full", everything, full, Full, true, true, true, true);
    group.finish();
}

fn bench_power_step(c: &mut Criterion) {
    // 4096 highlight bases t = 1 − h, h in [0, 0.5): where t^40 is not negligible.
    let mut rng = Lcg(0x9a);
    let bases: Vec<phong::Base<f32>> = (0..POINTS)
        .map(|_| phong::Base::from_one_minus_cos((rng.signed() + 1.0) * 0.25))
        .collect();
    let mut group = c.benchmark_group("power_step");
    group.throughput(Throughput::Elements(POINTS as u64));
    fn run<P: Power<f32>>(group: &mut Group<'_>, name: &str, bases: &[phong::Base<f32>]) {
        let prepared = P::prepare(40.0);
        group.bench_function(name, |b| {
            b.iter(|| {
                for &base in bases {
                    black_box(P::pow(&prepared, black_box(base)));
                }
            })
        });
    }
    macro_rules! step {
        ($p:ty, $name:expr) => {
            run::<$p>(&mut group, $name, &bases);
        };
    }
    for_each_power!(step);
    group.bench_function("std powf", |b| {
        b.iter(|| {
            for &base in &bases {
                black_box(black_box(base).cos.powf(40.0));
            }
        })
    });
    group.finish();
}

criterion_group!(
    benches,
    bench_workloads,
    bench_lights,
    bench_strategies,
    bench_f64,
    bench_effects,
    bench_power_step
);
criterion_main!(benches);
