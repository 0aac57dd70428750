//! phong on the chip. Built for `thumbv6m-none-eabi` (Cortex-M0, soft float; QEMU `-M microbit`)
//! and `thumbv7em-none-eabihf` (Cortex-M4F; QEMU `-M mps2-an386`), run by `firmware/run`.
//!
//! Default build: shades the ring scene of `scene.rs` for `GOLDEN_FRAMES` frames with the full
//! effect set, compares every u8 with `golden/ring.bin` (written on the host by the library's
//! `tests/led_golden.rs` with the same crate), then measures instructions per shaded LED
//! (one point light, diffuse + specular, f32) with SysTick under `qemu -icount`, calibrated on
//! a loop of known length, and exits through semihosting: success only if every byte matched.
//!
//! `--features size-*` builds: a minimal program that shades one frame with one effect set,
//! for the code-size table.
#![no_std]
#![no_main]

#[cfg_attr(
    any(
        feature = "size-none",
        feature = "size-ambient-only",
        feature = "size-diffuse-only",
        feature = "size-full"
    ),
    allow(dead_code, reason = "the size probes use only part of the scene")
)]
mod scene;

use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
#[cfg(not(any(
    feature = "size-none",
    feature = "size-ambient-only",
    feature = "size-diffuse-only",
    feature = "size-full"
)))]
use cortex_m_semihosting::hprintln;

#[panic_handler]
fn panic(info: &core::panic::PanicInfo<'_>) -> ! {
    // The size probes do not format the message, so formatting code does not blur their sizes.
    #[cfg(not(any(
        feature = "size-none",
        feature = "size-ambient-only",
        feature = "size-diffuse-only",
        feature = "size-full"
    )))]
    hprintln!("panic: {}", info);
    let _ = info;
    debug::exit(debug::EXIT_FAILURE);
    loop {}
}

#[cfg(not(any(
    feature = "size-none",
    feature = "size-ambient-only",
    feature = "size-diffuse-only",
    feature = "size-full"
)))]
#[entry]
fn main() -> ! {
    check::run()
}

#[cfg(not(any(
    feature = "size-none",
    feature = "size-ambient-only",
    feature = "size-diffuse-only",
    feature = "size-full"
)))]
mod check {
    use super::*;
    use cortex_m::peripheral::{SYST, syst::SystClkSource};
    use phong::{Attenuation, DiffuseSpecular, Full, Light, Material, Rgb, Scene, Spectrum};
    use scene::{Frame, GOLDEN_FRAMES, GOLDEN_LEN, LEDS};

    static GOLDEN: &[u8; GOLDEN_LEN] = include_bytes!("../golden/ring.bin");

    pub fn run() -> ! {
        let target = if cfg!(target_abi = "eabihf") {
            "thumbv7em-none-eabihf (Cortex-M4F)"
        } else {
            "thumbv6m-none-eabi (Cortex-M0)"
        };
        hprintln!("phong firmware on {}", target);
        let mut mismatches = 0usize;
        let mut frame: Frame = [[0; 3]; LEDS];
        for f in 0..GOLDEN_FRAMES {
            scene::shade_frame::<Full>(f, &mut frame);
            for (i, px) in frame.iter().enumerate() {
                let at = (f as usize * LEDS + i) * 3;
                let want = &GOLDEN[at..at + 3];
                if px[..] != *want {
                    mismatches += 1;
                    if mismatches <= 5 {
                        hprintln!(
                            "MISMATCH frame {} led {}: got {:?}, golden {:?}",
                            f,
                            i,
                            px,
                            want
                        );
                    }
                }
            }
        }
        hprintln!(
            "golden: {} of {} LEDs differ",
            mismatches,
            GOLDEN_FRAMES as usize * LEDS
        );

        let mut p = cortex_m::Peripherals::take().unwrap();
        p.SYST.set_clock_source(SystClkSource::Core);
        p.SYST.set_reload(0x00ff_ffff);
        p.SYST.clear_current();
        p.SYST.enable_counter();

        // Calibration: a loop of exactly two instructions per iteration (subs, bne), run for
        // two counts, so that fixed overhead cancels in the difference.
        let (short, long) = (20_000u32, 220_000u32);
        let t_short = ticks(&p.SYST, || spin(short));
        let t_long = ticks(&p.SYST, || spin(long));
        let loop_instructions = 2 * (long - short);
        let ticks_delta = t_long - t_short;
        hprintln!(
            "calibration: {} loop instructions took {} SysTick ticks",
            loop_instructions,
            ticks_delta
        );

        // One point light, diffuse + specular, f32; the LED normals and positions of the ring.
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
        let empty = ticks(&p.SYST, || {
            for &(pt, n) in &leds {
                sink += black_box((pt, n)).0.x;
            }
        });
        let shaded = ticks(&p.SYST, || {
            for &(pt, n) in &leds {
                let (pt, n) = black_box((pt, n));
                sink += cost_scene
                    .shader(&m)
                    .effects::<DiffuseSpecular>()
                    .shade(pt, n, scene::EYE)[0];
            }
        });
        black_box(sink);
        let per_led = |t: u32| {
            // instructions = ticks · (loop instructions / loop ticks), per LED, in tenths.
            let x10 = (u64::from(t) * u64::from(loop_instructions) * 10)
                / (u64::from(ticks_delta) * LEDS as u64);
            (x10 / 10, x10 % 10)
        };
        let (i, f) = per_led(shaded - empty);
        hprintln!(
            "cost: {}.{} instructions per shaded LED (one point light, diffuse + specular, f32)",
            i,
            f
        );

        // The same scene with each power strategy (through a bound Shader, run-time selection).
        macro_rules! strategy {
            ($name:literal, $shader:expr) => {{
                let shader = $shader;
                let t = ticks(&p.SYST, || {
                    for &(pt, n) in &leds {
                        let (pt, n) = black_box((pt, n));
                        sink += shader.shade(pt, n, scene::EYE)[0];
                    }
                });
                let (i, f) = per_led(t.saturating_sub(empty));
                hprintln!(
                    "cost: {}.{} instructions per shaded LED with {} (Shader)",
                    i,
                    f,
                    $name
                );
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
        let light64 = [Light::point(
            scene::moving_light(5).into_f64(),
            Rgb::splat(1.0f64),
            Attenuation::NONE,
        )
        .unwrap()];
        let scene64 = Scene::new(Spectrum::ZERO, &light64).unwrap();
        let m64 = Material::new(
            Spectrum::ZERO,
            Spectrum::splat(0.9f64),
            Spectrum::splat(0.6),
            24.0,
        )
        .unwrap();
        let leds64 = leds.map(|(pt, n)| (pt.into_f64(), n.into_f64()));
        let mut sink64 = 0.0f64;
        let shaded64 = ticks(&p.SYST, || {
            for &(pt, n) in &leds64 {
                let (pt, n) = black_box((pt, n));
                sink64 += scene64.shader(&m64).effects::<DiffuseSpecular>().shade(
                    pt,
                    n,
                    scene::EYE.into_f64(),
                )[0];
            }
        });
        black_box(sink64);
        let (i, f) = per_led(shaded64.saturating_sub(empty));
        hprintln!(
            "cost: {}.{} instructions per shaded LED (the same in f64)",
            i,
            f
        );
        if mismatches == 0 {
            hprintln!("PASS");
            debug::exit(debug::EXIT_SUCCESS);
        } else {
            hprintln!("FAIL");
            debug::exit(debug::EXIT_FAILURE);
        }
        loop {}
    }

    /// SysTick ticks spent in `f` (SysTick counts down; intervals stay far below 2²⁴ ticks).
    fn ticks(_: &SYST, f: impl FnOnce()) -> u32 {
        let start = SYST::get_current();
        f();
        let end = SYST::get_current();
        start.wrapping_sub(end) & 0x00ff_ffff
    }

    /// Exactly `n` iterations of a two-instruction loop.
    fn spin(n: u32) {
        // SAFETY: a register-only countdown loop; touches no memory and no stack.
        unsafe {
            core::arch::asm!("2:", "subs {0}, #1", "bne 2b", inout(reg) n => _, options(nomem, nostack));
        }
    }

    /// f32 → f64 for a vector (exact).
    trait IntoF64 {
        fn into_f64(self) -> phong::Vec3<f64>;
    }
    impl IntoF64 for phong::Vec3<f32> {
        fn into_f64(self) -> phong::Vec3<f64> {
            phong::Vec3::new(f64::from(self.x), f64::from(self.y), f64::from(self.z))
        }
    }
}

/// The code-size probes: the same LEDs (hidden from the optimiser) and the same LED output
/// step in every probe. `size-none` only encodes a fixed colour per LED; the others build the
/// scene and shade with one effect set. So a probe's text minus `size-none`'s is the shading
/// path: scene set-up (validation) plus the kernel for that set and the libm routines it needs.
#[cfg(any(
    feature = "size-none",
    feature = "size-ambient-only",
    feature = "size-diffuse-only",
    feature = "size-full"
))]
#[entry]
fn main() -> ! {
    let mut frame: scene::Frame = [[0; 3]; scene::LEDS];
    let leds = black_box(scene::leds());
    #[cfg(feature = "size-full")]
    scene::shade_leds::<phong::Full>(black_box(1), &leds, &mut frame);
    #[cfg(feature = "size-diffuse-only")]
    scene::shade_leds::<phong::DiffuseOnly>(black_box(1), &leds, &mut frame);
    #[cfg(feature = "size-ambient-only")]
    scene::shade_leds::<phong::AmbientOnly>(black_box(1), &leds, &mut frame);
    #[cfg(feature = "size-none")]
    {
        let o = scene::output();
        for (px, led) in frame.iter_mut().zip(&leds) {
            black_box(led);
            *px = o.encode(black_box(phong::Spectrum::splat(scene::AMBIENT)));
        }
    }
    black_box(&frame);
    debug::exit(debug::EXIT_SUCCESS);
    loop {}
}
