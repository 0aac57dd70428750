//! phong on the chip. Built for `thumbv6m-none-eabi` (Cortex-M0, soft float; QEMU `-M microbit`),
//! `thumbv7em-none-eabihf` (Cortex-M4F; QEMU `-M mps2-an386`) and `riscv32imc-unknown-none-elf`
//! (RV32IMC, soft float; QEMU `-M virt`), run by `firmware/run`.
//!
//! Default build: shades the ring scene of `scene.rs` for `GOLDEN_FRAMES` frames, in f32 and in
//! the fixed-point path, compares every u8 with `golden/ring.bin` and `golden/ring-fixed.bin`
//! (written on the host by the library's `tests/led_golden.rs` with the same crate), then
//! measures instructions per shaded LED (one point light, diffuse + specular) for f32, its
//! power strategies, f64 and fixed point, and exits with success only if every byte matched.
//!
//! `--features size-*` builds: a minimal program that shades one frame with one effect set,
//! for the code-size table.
#![no_std]
#![no_main]

#[cfg_attr(
    probe,
    allow(dead_code, reason = "the size probes use only part of the scene")
)]
mod scene;

#[cfg_attr(target_arch = "arm", path = "platform/arm.rs")]
#[cfg_attr(target_arch = "riscv32", path = "platform/riscv.rs")]
#[cfg_attr(
    probe,
    allow(dead_code, reason = "the size probes neither count nor print")
)]
mod platform;

use core::fmt::{self, Write as _};
use core::hint::black_box;

/// `format!`-style text to the host, one line.
#[macro_export]
macro_rules! say {
    ($($arg:tt)*) => {
        $crate::line(format_args!($($arg)*))
    };
}

/// Writes one line (the size probes print nothing, so formatting code does not blur them).
pub fn line(args: fmt::Arguments<'_>) {
    struct Out;
    impl fmt::Write for Out {
        fn write_str(&mut self, s: &str) -> fmt::Result {
            platform::write(s);
            Ok(())
        }
    }
    if !cfg!(probe) {
        let _ = Out.write_fmt(args);
        platform::write("\n");
    }
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo<'_>) -> ! {
    say!("panic: {}", info);
    platform::exit(false)
}

/// The program: the golden check and the costs, or a size probe.
fn main() -> ! {
    #[cfg(not(probe))]
    check::run();
    #[cfg(probe)]
    probe::run();
}

#[cfg(not(probe))]
mod check {
    use super::*;
    use phong::{
        Attenuation, Cone, DiffuseSpecular, Full, Light, Material, Rgb, Scene, Spectrum, fixed,
    };
    use platform::Counter;
    use scene::{Frame, GOLDEN_FRAMES, GOLDEN_LEN, LEDS};

    static GOLDEN: &[u8; GOLDEN_LEN] = include_bytes!("../golden/ring.bin");
    static GOLDEN_FIXED: &[u8; GOLDEN_LEN] = include_bytes!("../golden/ring-fixed.bin");

    /// LEDs of the golden frames that differ from `golden`, shading each frame with `shade`.
    fn compare(name: &str, golden: &[u8; GOLDEN_LEN], shade: impl Fn(u32, &mut Frame)) -> usize {
        let mut mismatches = 0usize;
        let mut frame: Frame = [[0; 3]; LEDS];
        for f in 0..GOLDEN_FRAMES {
            shade(f, &mut frame);
            for (i, px) in frame.iter().enumerate() {
                let at = (f as usize * LEDS + i) * 3;
                let want = &golden[at..at + 3];
                if px[..] != *want {
                    mismatches += 1;
                    if mismatches <= 5 {
                        say!(
                            "MISMATCH {} frame {} led {}: got {:?}, golden {:?}",
                            name,
                            f,
                            i,
                            px,
                            want
                        );
                    }
                }
            }
        }
        say!(
            "golden {}: {} of {} LEDs differ",
            name,
            mismatches,
            GOLDEN_FRAMES as usize * LEDS
        );
        mismatches
    }

    pub fn run() -> ! {
        say!("phong firmware on {}", platform::CHIP);
        let mismatches = compare("f32", GOLDEN, scene::shade_frame::<Full>)
            + compare("fixed", GOLDEN_FIXED, scene::shade_frame_fixed);
        let counter = Counter::new();

        // One point light, diffuse + specular; the LED normals and positions of the ring.
        let light =
            [Light::point(scene::moving_light(5), Rgb::splat(1.0), Attenuation::NONE).unwrap()];
        let cost_scene = Scene::new(Spectrum::ZERO, &light).unwrap();
        let m = Material::new(
            Spectrum::ZERO,
            Spectrum::splat(0.9),
            Spectrum::splat(0.6),
            24.0,
        )
        .unwrap();
        // The LEDs that face the cost light (n·(light − p) > 0) first, then those that face
        // away: the two cost apart (a light behind the surface is skipped after n·r). One
        // array, partitioned, so that the M0's 16 KiB of RAM hold every copy.
        let light_at = scene::moving_light(5);
        let faces = |&(pt, n): &(phong::Vec3<f32>, phong::Vec3<f32>)| n.dot(light_at - pt) > 0.0;
        let mut leds: [_; LEDS] = core::array::from_fn(scene::led);
        leds.sort_unstable_by_key(|l| !faces(l));
        let k = leds.iter().filter(|l| faces(l)).count();
        let (facing, away) = leds.split_at(k);
        let report = |what: &str, (tenths, count): (u64, usize)| {
            let x10 = tenths / count.max(1) as u64;
            say!(
                "cost: {}.{} instructions per shaded LED {} [{} LEDs]",
                x10 / 10,
                x10 % 10,
                what,
                count
            );
        };
        let shade_f32 = |pt, n| {
            cost_scene
                .shader(&m)
                .effects::<DiffuseSpecular>()
                .shade(pt, n, scene::EYE)[0]
                .to_bits()
        };
        report(
            "(one point light, diffuse + specular, f32)",
            net(&counter, &leds, shade_f32),
        );
        report("(f32, facing the light)", net(&counter, facing, shade_f32));
        report("(f32, facing away)", net(&counter, away, shade_f32));

        // The same scene with each power strategy (through a bound Shader, run-time selection).
        macro_rules! strategy {
            ($name:literal, $shader:expr) => {{
                let shader = $shader;
                let t = net(&counter, &leds, |pt, n| {
                    shader.shade(pt, n, scene::EYE)[0].to_bits()
                });
                report(concat!("with ", $name, " (Shader)"), t);
            }};
        }
        strategy!(
            "the reference grade",
            cost_scene.shader(&m).reference()
        );
        strategy!("Exact", cost_scene.shader(&m).power::<phong::Exact>());
        strategy!("FastPow", cost_scene.shader(&m).power::<phong::FastPow>());
        strategy!(
            "IntegerPower",
            cost_scene.shader(&m).power::<phong::IntegerPower>()
        );
        strategy!(
            "Table<256>",
            cost_scene.shader(&m).power::<phong::Table<256>>()
        );
        strategy!("Schlick", cost_scene.shader(&m).power::<phong::Schlick>());
        strategy!("Powf", cost_scene.shader(&m).power::<phong::Powf>());
        strategy!(
            "DiffuseSpecular (fixed set)",
            cost_scene.shader(&m).effects::<DiffuseSpecular>()
        );
        strategy!(
            "Reciprocal",
            cost_scene.shader(&m).normalizer::<phong::Reciprocal>()
        );
        strategy!(
            "FastInvSqrt",
            cost_scene.shader(&m).normalizer::<phong::FastInvSqrt>()
        );

        // The same scene in f64, for the docs' "what f64 costs" figure.
        let light64 = light.map(Light::<f64, 3>::from);
        let scene64 = Scene::new(Spectrum::ZERO, &light64).unwrap();
        let m64 = Material::<f64, 3>::from(m);
        let leds64 = leds.map(|(pt, n)| (pt.into(), n.into()));
        let eye64: phong::Vec3<f64> = scene::EYE.into();
        let t = net(&counter, &leds64, |pt, n| {
            let out = scene64
                .shader(&m64)
                .effects::<DiffuseSpecular>()
                .shade(pt, n, eye64)[0];
            // The high word: an integer fold of the result, as every measured loop does.
            (out.to_bits() >> 32) as u32
        });
        report("(the same in f64)", t);

        // The same scene in fixed point: bound once (as per frame), then integers per LED.
        // (The cost of binding every term; the LEDs are shaded by the set's own binding.)
        let (t_bind, bound) = bind_cost(&counter, &cost_scene, &m);
        bound.unwrap();
        let shader = fixed::Shader::<3, 1, DiffuseSpecular>::new(&cost_scene, &m).unwrap();
        let eye = fixed::Point::new(scene::EYE).unwrap();
        // The same LEDs in the same order (facing first), in fixed point.
        let fixed_leds: [_; LEDS] = core::array::from_fn(|i| {
            let (p, n) = leds[i];
            (fixed::Point::new(p).unwrap(), fixed::Direction::new(n).unwrap())
        });
        let (fixed_facing, fixed_away) = fixed_leds.split_at(k);
        let shade_fixed = |pt, n| shader.shade(pt, n, eye)[0];
        report(
            "(the same in fixed point)",
            net(&counter, &fixed_leds, shade_fixed),
        );
        report(
            "(fixed point, facing the light)",
            net(&counter, fixed_facing, shade_fixed),
        );
        report(
            "(fixed point, facing away)",
            net(&counter, fixed_away, shade_fixed),
        );
        let output = fixed::Output::new(&scene::output()).unwrap();
        let encode = |pt, n| u32::from(output.encode(shader.shade(pt, n, eye))[0]);
        report(
            "(fixed point, facing the light, with the output step)",
            net(&counter, fixed_facing, encode),
        );
        say!(
            "cost: {} instructions to bind the fixed-point shader (once per frame)",
            t_bind / 10
        );
        ring_costs(&counter, &leds, &fixed_leds, eye, &report);

        let ok = mismatches == 0 && baseline_is_linear(&counter, &leds);
        say!("{}", if ok { "PASS" } else { "FAIL" });
        platform::exit(ok)
    }

    /// The ring's own scene (two lights, attenuation, ambient), and what a cone costs when it
    /// is on: the same with its moving light a spot light aimed at the ring's centre
    /// (decision 16), OpenGL's and glTF's; each in fixed point with the output step and in
    /// f32 bound once (no output step).
    #[inline(never)]
    fn ring_costs(
        counter: &Counter,
        leds: &[(phong::Vec3<f32>, phong::Vec3<f32>)],
        fixed_leds: &[(fixed::Point, fixed::Direction)],
        eye: fixed::Point,
        report: &impl Fn(&str, (u64, usize)),
    ) {
        let [moving, sun] = scene::lights(5);
        let aim = -scene::moving_light(5);
        let rings = [
            (
                "(the ring: two lights, attenuation, ambient, output step; fixed point)",
                "(the ring: two lights, attenuation, ambient; f32, Shader)",
                moving,
            ),
            (
                "(the ring, its point light an OpenGL spot light; fixed point)",
                "(the ring, its point light an OpenGL spot light; f32, Shader)",
                moving.with_cone(Cone::gl(aim, 8.0, 60.0).unwrap()),
            ),
            (
                "(the ring, its point light a smooth spot light; fixed point)",
                "(the ring, its point light a smooth spot light; f32, Shader)",
                moving.with_cone(Cone::smooth(aim, 0.5, 1.0).unwrap()),
            ),
        ];
        let out = fixed::Output::new(&scene::output()).unwrap();
        for (fixed_label, f32_label, moving) in rings {
            let lights = [moving, sun];
            let ring = Scene::new(Spectrum::splat(scene::AMBIENT), &lights).unwrap();
            let shader = fixed::Shader::<3, 2>::new(&ring, &scene::material()).unwrap();
            let t = net(counter, fixed_leds, |pt, n| {
                u32::from(out.encode(shader.shade(pt, n, eye))[0])
            });
            report(fixed_label, t);
            let shader = ring.shader(&scene::material());
            let t = net(counter, leds, |pt, n| {
                shader.shade(pt, n, scene::EYE)[0].to_bits()
            });
            report(f32_label, t);
        }
    }

    /// Instructions (in tenths) to bind the fixed-point shader, and the binding. Out of line,
    /// as [`net`]: the figure does not depend on the rest of `run`.
    #[inline(never)]
    fn bind_cost(
        counter: &Counter,
        scene: &Scene<'_, f32, 3>,
        m: &Material<f32, 3>,
    ) -> (u64, Result<fixed::Shader<3, 1>, phong::Error>) {
        let mut bound = None;
        let t = counter.tenths(|| {
            bound = Some(fixed::Shader::<3, 1>::new(black_box(scene), black_box(m)));
        });
        (t, bound.expect("the timed closure ran"))
    }

    /// The loop every cost is measured in: each input through `black_box`, the result folded
    /// into an integer (integer work only: an f32 addition is a software routine on the M0 and
    /// RV32IMC, which would blur the figure).
    #[inline(always)]
    fn fold<P: Copy, N: Copy>(leds: &[(P, N)], shade: &impl Fn(P, N) -> u32) -> u32 {
        let mut sink = 0u32;
        // The length is opaque: no loop is specialised for a known LED count.
        for &(pt, n) in black_box(leds) {
            let (pt, n) = black_box((pt, n));
            sink ^= shade(pt, n);
        }
        sink
    }

    /// Instructions (in tenths) spent by `shade` over `leds`, net of the same loop with an
    /// integer-only body that returns a constant, and the LED count. Out of line, one copy per
    /// measured closure: inlined into `run`, a measurement's code depended on the rest of
    /// `run` (a new measurement elsewhere moved the M4F's bound `Shader` by 8 instructions per
    /// LED).
    #[inline(never)]
    fn net<P: Copy, N: Copy>(
        counter: &Counter,
        leds: &[(P, N)],
        shade: impl Fn(P, N) -> u32,
    ) -> (u64, usize) {
        let t = counter.tenths(|| {
            black_box(fold(leds, &shade));
        });
        let empty = counter.tenths(|| {
            black_box(fold(leds, &|_, _| black_box(0u32)));
        });
        (t.saturating_sub(empty), leds.len())
    }

    /// The baseline loop is what it should be: its cost is linear in the LED count (20 more
    /// LEDs cost the same from 20 to 40 as from 40 to 60, within 2 instructions and twice the
    /// counter's resolution: the loop is the same integer-only code whatever the count), so
    /// that subtracting it removes the loop and nothing else; the per-LED slope is reported.
    fn baseline_is_linear(counter: &Counter, leds: &[(phong::Vec3<f32>, phong::Vec3<f32>)]) -> bool {
        let loop_cost = |l: &[(phong::Vec3<f32>, phong::Vec3<f32>)]| {
            counter.tenths(|| {
                black_box(fold(l, &|_, _| black_box(0u32)));
            })
        };
        let third = leds.len() / 3;
        let [c1, c2, c3] = [1, 2, 3].map(|k| loop_cost(&leds[..k * third]));
        let (a, b) = (c2.saturating_sub(c1), c3.saturating_sub(c2));
        let slope = b / third as u64;
        say!(
            "cost: {}.{} instructions per LED of the integer-only baseline loop ({}, {}, {} for {}, {}, {} LEDs)",
            slope / 10,
            slope % 10,
            c1 / 10,
            c2 / 10,
            c3 / 10,
            third,
            2 * third,
            3 * third
        );
        let ok = a.abs_diff(b) <= 20 + 2 * counter.resolution_tenths();
        if !ok {
            say!("the baseline loop is not linear in the LED count");
        }
        ok
    }
}

/// The code-size probes: the same LEDs (hidden from the optimiser) and the same LED output
/// step in every probe. `size-none` and `size-fixed-none` only encode a fixed colour per LED;
/// the others build the scene and shade with one effect set. So a probe's text minus its
/// `none` probe's is the shading path: scene set-up (validation, and for fixed point the
/// conversion) plus the kernel for that set and the routines it needs.
#[cfg(probe)]
mod probe {
    use super::*;
    #[allow(unused_imports, reason = "each probe uses one")]
    use phong::{AmbientOnly, DiffuseOnly, Full};

    /// One probe family: the frame shaded by `$shade::<set>` for the compile-time set its
    /// feature names, or with the shading call left out (`$none`: the output step alone).
    macro_rules! probes {
        ($frame:ident, $leds:expr, $($shade:ident)::+,
         [$full:literal, $diffuse:literal, $ambient:literal, $none_feature:literal],
         $o:ident = $output:expr => $none:expr) => {
            #[cfg(any(
                feature = $full,
                feature = $diffuse,
                feature = $ambient,
                feature = $none_feature
            ))]
            {
                let leds = black_box($leds);
                #[cfg(feature = $full)]
                $($shade)::+::<Full>(black_box(1), &leds, &mut $frame);
                #[cfg(feature = $diffuse)]
                $($shade)::+::<DiffuseOnly>(black_box(1), &leds, &mut $frame);
                #[cfg(feature = $ambient)]
                $($shade)::+::<AmbientOnly>(black_box(1), &leds, &mut $frame);
                #[cfg(feature = $none_feature)]
                {
                    let $o = $output;
                    for (px, led) in $frame.iter_mut().zip(&leds) {
                        black_box(led);
                        *px = $none;
                    }
                }
            }
        };
    }

    pub fn run() -> ! {
        let mut frame: scene::Frame = [[0; 3]; scene::LEDS];
        // One set in f32 and in fixed point, each under its own feature.
        macro_rules! set_probes {
            ($set:ty, $f32:literal, $fixed:literal) => {
                #[cfg(feature = $f32)]
                {
                    let leds = black_box(scene::leds());
                    scene::shade_leds::<$set>(black_box(1), &leds, &mut frame);
                }
                #[cfg(feature = $fixed)]
                {
                    let leds = black_box(scene::fixed_leds());
                    scene::shade_leds_fixed::<$set>(black_box(1), &leds, &mut frame);
                }
            };
        }
        // Firmware without spot lights: every term but the cones (which `Full` has).
        set_probes!(
            phong::Terms<true, true, true, true, true>,
            "size-no-cones",
            "size-fixed-no-cones"
        );
        // Firmware with the lecture's terms only (ambient, diffuse, specular, attenuation):
        // what `Full` was before OpenGL's and glTF's terms, to hold its size against.
        set_probes!(
            phong::Terms<true, true, true, true>,
            "size-lecture",
            "size-fixed-lecture"
        );
        probes!(
            frame,
            scene::leds(),
            scene::shade_leds,
            ["size-full", "size-diffuse-only", "size-ambient-only", "size-none"],
            o = scene::output() => o.encode(black_box(phong::Spectrum::splat(scene::AMBIENT)))
        );
        probes!(
            frame,
            scene::fixed_leds(),
            scene::shade_leds_fixed,
            [
                "size-fixed-full",
                "size-fixed-diffuse-only",
                "size-fixed-ambient-only",
                "size-fixed-none"
            ],
            o = phong::fixed::Output::new(&scene::output()).unwrap() =>
                o.encode(black_box([phong::fixed::ONE / 32; 3]))
        );
        black_box(&frame);
        platform::exit(true)
    }
}
