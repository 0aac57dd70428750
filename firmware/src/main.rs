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
    use phong::{Attenuation, DiffuseSpecular, Full, Light, Material, Rgb, Scene, Spectrum, fixed};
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
        let leds: [_; LEDS] = core::array::from_fn(scene::led);
        let mut sink = 0.0f32;
        let empty = counter.tenths(|| {
            for &(pt, n) in &leds {
                sink += black_box((pt, n)).0.x;
            }
        });
        let per_led = |tenths: u64| {
            let x10 = tenths.saturating_sub(empty) / LEDS as u64;
            (x10 / 10, x10 % 10)
        };
        let report = |what: &str, tenths: u64| {
            let (i, f) = per_led(tenths);
            say!("cost: {}.{} instructions per shaded LED {}", i, f, what);
        };
        let t = counter.tenths(|| {
            for &(pt, n) in &leds {
                let (pt, n) = black_box((pt, n));
                sink += cost_scene
                    .shader(&m)
                    .effects::<DiffuseSpecular>()
                    .shade(pt, n, scene::EYE)[0];
            }
        });
        report("(one point light, diffuse + specular, f32)", t);

        // The same scene with each power strategy (through a bound Shader, run-time selection).
        macro_rules! strategy {
            ($name:literal, $shader:expr) => {{
                let shader = $shader;
                let t = counter.tenths(|| {
                    for &(pt, n) in &leds {
                        let (pt, n) = black_box((pt, n));
                        sink += shader.shade(pt, n, scene::EYE)[0];
                    }
                });
                report(concat!("with ", $name, " (Shader)"), t);
            }};
        }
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
            "DiffuseSpecular + FastPow (fixed set)",
            cost_scene
                .shader(&m)
                .effects::<DiffuseSpecular>()
                .power::<phong::FastPow>()
        );
        strategy!(
            "FastPow + FastInvSqrt",
            cost_scene
                .shader(&m)
                .power::<phong::FastPow>()
                .normalizer::<phong::FastInvSqrt>()
        );
        black_box(sink);

        // The same scene in f64, for the docs' "what f64 costs" figure.
        let light64 = light.map(Light::<f64, 3>::from);
        let scene64 = Scene::new(Spectrum::ZERO, &light64).unwrap();
        let m64 = Material::<f64, 3>::from(m);
        let leds64 = leds.map(|(pt, n)| (pt.into(), n.into()));
        let eye64 = scene::EYE.into();
        let mut sink64 = 0.0f64;
        let t = counter.tenths(|| {
            for &(pt, n) in &leds64 {
                let (pt, n) = black_box((pt, n));
                sink64 += scene64
                    .shader(&m64)
                    .effects::<DiffuseSpecular>()
                    .shade(pt, n, eye64)[0];
            }
        });
        black_box(sink64);
        report("(the same in f64)", t);

        // The same scene in fixed point: bound once (as per frame), then integers per LED.
        let mut bound = None;
        let t_bind = counter.tenths(|| {
            bound = Some(fixed::Shader::<3, 1>::new(
                black_box(&cost_scene),
                black_box(&m),
            ));
        });
        let shader = bound.unwrap().unwrap().effects::<DiffuseSpecular>();
        let fixed_leds = scene::fixed_leds();
        let eye = fixed::Point::new(scene::EYE).unwrap();
        let mut sink_fixed = 0u32;
        let t = counter.tenths(|| {
            for &(pt, n) in &fixed_leds {
                let (pt, n) = black_box((pt, n));
                sink_fixed = sink_fixed.wrapping_add(shader.shade(pt, n, eye)[0]);
            }
        });
        report("(the same in fixed point)", t);
        say!(
            "cost: {} instructions to bind the fixed-point shader (once per frame)",
            t_bind / 10
        );
        // The ring's own scene (two lights, attenuation, ambient) with the output step.
        let lights = scene::lights(5);
        let ring = Scene::new(Spectrum::splat(scene::AMBIENT), &lights).unwrap();
        let shader = fixed::Shader::<3, 2>::new(&ring, &scene::material()).unwrap();
        let out = fixed::Output::new(&scene::output()).unwrap();
        let mut sink8 = 0u8;
        let t = counter.tenths(|| {
            for &(pt, n) in &fixed_leds {
                let (pt, n) = black_box((pt, n));
                sink8 = sink8.wrapping_add(out.encode(shader.shade(pt, n, eye))[0]);
            }
        });
        report(
            "(the ring: two lights, attenuation, ambient, output step; fixed point)",
            t,
        );
        black_box((sink_fixed, sink8));

        let ok = mismatches == 0;
        say!("{}", if ok { "PASS" } else { "FAIL" });
        platform::exit(ok)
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
