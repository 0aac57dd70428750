//! Link-time proof that phong's evaluation path cannot panic.
//!
//! The panic handler calls `phong_evaluation_path_can_panic`, a symbol that exists nowhere.
//! Every shading entry point is called from `_start` with inputs the optimiser cannot see
//! (`black_box`). If any panic (a bounds check, an `unwrap`, an assertion, an overflow check)
//! were reachable from them, the linker would have to resolve the symbol and fail:
//!
//! `cargo build --release --target thumbv6m-none-eabi` succeeds ⇔ no panic is reachable.
//!
//! `--features self-test` builds one reachable panic (and one shading call) instead of the
//! evaluation path; then the build must fail: the check can fail at all.
#![no_std]
#![no_main]
// The self-test builds only its own few lines.
#![cfg_attr(feature = "self-test", allow(dead_code, unused_imports))]

#[macro_use]
#[path = "../../../testkit/src/knobs.rs"]
mod strategies;

use core::hint::black_box;
use core::panic::PanicInfo;
use phong::{
    AmbientOnly, Attenuation, Coefficients, DiffuseOnly, DiffuseSpecular, Exact, FastPow, Full,
    Light, LightSums, Material, Naive, Normalizer, Power, Powf, Real, Scene, Selection, Separate,
    Shader, Side, Spectrum, Specular, TwoSided, Vec3, Viewer, attenuation, blinn_phong, lambert,
    mirror, phong,
};

unsafe extern "C" {
    /// Deliberately undefined: referencing it makes the link fail.
    fn phong_evaluation_path_can_panic() -> !;
}

#[panic_handler]
fn panic(_: &PanicInfo<'_>) -> ! {
    // SAFETY: never runs; the symbol does not exist, which is the point.
    unsafe { phong_evaluation_path_can_panic() }
}

/// A viewer the optimiser cannot see: local or at infinity (decision 19), so that both arms
/// of the kernel's viewer are linked.
fn viewer<T: Real>() -> Viewer<T> {
    if black_box(true) {
        Viewer::Local(v())
    } else {
        Viewer::Infinite(v())
    }
}

fn v<T: Real>() -> Vec3<T> {
    black_box(Vec3::new(
        black_box(T::ONE),
        black_box(T::HALF),
        black_box(T::TWO),
    ))
}

fn s<T: Real, const N: usize>() -> Spectrum<T, N> {
    black_box(Spectrum::splat(black_box(T::HALF)))
}

/// Every evaluation entry point for one scalar type and band count.
fn exercise<T: Real, const N: usize>() -> T {
    let mut acc = T::ZERO;
    let att = Attenuation::clamped(black_box(T::ONE), black_box(T::HALF), black_box(T::HALF))
        .unwrap_or(Attenuation::NONE);
    let gl = Attenuation::opengl(black_box(T::ONE), black_box(T::HALF), black_box(T::ZERO))
        .unwrap_or(Attenuation::NONE);
    let (Ok(a), Ok(b), Ok(c)) = (
        Light::point(v(), s::<T, N>(), att),
        Light::point(v(), s(), gl),
        // OpenGL's colours apart (decision 20): the lights' ambient parts are added.
        Light::directional(v(), s()).and_then(|l| l.with_colors(s(), s(), s())),
    ) else {
        return acc;
    };
    let lights = black_box([a, b, c]);
    let Ok(scene) = Scene::new(s(), &lights) else {
        return acc;
    };
    let Ok(m) = Material::new(s(), s(), s(), black_box(T::TWO)) else {
        return acc;
    };
    // An emitting material (decision 15), checked like the others.
    let Ok(m) = m.with_emission(s()) else {
        return acc;
    };
    let blinn = m.with_specular_model(Specular::BlinnPhong);
    let (p, n, e) = (v::<T>(), v::<T>(), viewer::<T>());
    let outs = [
        scene.shade(&m, p, n, v::<T>()),
        scene.shade(&m, p, n, e),
        scene.shade(&blinn, p, n, e),
        scene.shader(&m).shade(p, n, e),
        scene.shader(&m).effects::<Full>().shade(p, n, e),
        scene.shader(&m).effects::<AmbientOnly>().shade(p, n, e),
        scene.shader(&m).effects::<DiffuseOnly>().shade(p, n, e),
        scene
            .shader(&blinn)
            .effects::<DiffuseSpecular>()
            .shade(p, n, e),
        scene.shader(&m).power::<Powf>().shade(p, n, e),
        scene.shader(&blinn).power::<Naive<Exact>>().shade(p, n, e),
    ];
    for o in outs {
        acc += black_box(o).max_band();
    }
    // The batch path: a full block, a tail, and mismatched lengths (an error, not a panic),
    // for every power strategy with every normaliser (the one list), both lobes, and every
    // effect set.
    let s0 = scene.shader(&m);
    let s1 = scene.shader(&blinn);
    macro_rules! with_both {
        ($p:ty, $pname:expr, $r:ty, $rname:expr) => {
            acc += batch(&s0.power::<$p>().normalizer::<$r>());
            acc += batch(&s1.power::<$p>().normalizer::<$r>());
            acc += s0
                .power::<$p>()
                .normalizer::<$r>()
                .shade(p, n, e)
                .max_band();
        };
    }
    for_each_power_and_normalizer!(with_both);
    macro_rules! with_effects {
        ($e:ty, $name:expr) => {
            acc += batch(&s0.effects::<$e>());
            acc += batch(&s1.effects::<$e>().power::<FastPow>());
        };
    }
    for_each_effect_set!(with_effects);
    // OpenGL's separate colours (decision 21): the same kernels, gathered apart.
    acc += separate(&s0) + separate(&s1.effects::<Full>());
    // Two-sided lighting (decision 23): a back face, one point and a batch.
    acc += two_sided(&scene.two_sided(&m, &blinn));
    acc += led::<T, N>(outs[0]);
    acc += T::from_f64(f64::from(
        fixed_point(&scene, &m) + fixed_point(&scene, &blinn),
    ));
    let w = v::<T>();
    acc += mirror(n, w).x
        + lambert(n, w)
        + phong(n, w, p, black_box(T::TWO))
        + blinn_phong(n, w, p, T::ONE);
    acc + attenuation(&att, black_box(T::TWO)) + p.normalize().x + p.length()
}

/// Every function of the `led` output step, with every gamma, keep-lit on and off, RGBW.
fn led<T: Real, const N: usize>(x: Spectrum<T, N>) -> T {
    use phong::led::{Gamma, LedOutput, clamp01, quantise, rgb_to_rgbw, rgb8_to_rgbw8};
    let power = Gamma::power(black_box(T::TWO)).unwrap_or(Gamma::Linear);
    let mut acc = 0u32;
    for gamma in [Gamma::Linear, Gamma::Table28, power] {
        for keep in [false, true] {
            let out = LedOutput::new()
                .with_brightness(black_box(T::HALF))
                .unwrap_or(LedOutput::new())
                .with_gamma(gamma)
                .keep_lit(keep);
            acc += out
                .encode(black_box(x))
                .iter()
                .map(|&q| u32::from(q))
                .sum::<u32>();
            acc += u32::from(out.encode_band(black_box(x.max_band())));
            let rgb = black_box(Spectrum::splat(x.max_band()));
            acc += out
                .encode_rgbw(rgb)
                .iter()
                .map(|&q| u32::from(q))
                .sum::<u32>();
        }
    }
    let w = rgb_to_rgbw(black_box(Spectrum::splat(x.max_band())));
    let q = rgb8_to_rgbw8(black_box([quantise(x.max_band()), 3, 200]));
    acc += u32::from(q[3]) + u32::from(phong::srgb::encode_u8(black_box(x.max_band())));
    clamp01(w.max_band()) + T::from_f64(f64::from(acc)) + phong::srgb::encode(x.max_band())
}

/// The fixed-point path: binding (an error, not a panic, when out of range), every
/// compile-time effect set, points and directions at the ends of their ranges (`i32::MIN`
/// included), the output step with both integer gammas, keep-lit, RGBW.
fn fixed_point<T: Real, const N: usize>(scene: &Scene<'_, T, N>, m: &Material<T, N>) -> u32 {
    use phong::fixed::{Direction, Output, Point, Shader};
    use phong::led::{Gamma, LedOutput};
    let Ok(shader) = Shader::<N, 4>::new(black_box(scene), black_box(m)) else {
        return 0;
    };
    let raw = || black_box([black_box(1 << 29), black_box(-(1 << 29) + 1), black_box(7)]);
    let (Ok(p), Ok(e)) = (Point::from_raw(raw()), Point::from_raw(raw())) else {
        return 0;
    };
    let normals = [
        Direction::from_raw(raw()),
        Direction::from_raw(black_box([i32::MIN; 3])),
    ];
    let mut acc = 0u32;
    for gamma in [Gamma::Linear, Gamma::Table28] {
        for keep in [false, true] {
            let Ok(out) = Output::new(&LedOutput::<T>::new().with_gamma(gamma).keep_lit(keep))
            else {
                continue;
            };
            for n in normals {
                macro_rules! with_set {
                    ($e:ty, $name:expr) => {
                        // Each set's own binding (it converts and checks only its terms).
                        if let Ok(set) = Shader::<N, 4, $e>::new(black_box(scene), black_box(m)) {
                            let light = set.shade(p, n, e);
                            acc += out.encode(light).iter().map(|&q| u32::from(q)).sum::<u32>();
                            acc += u32::from(out.encode_band(black_box(light[0])));
                        }
                    };
                }
                for_each_compile_time_effect_set!(with_set);
                let l = shader.shade(p, n, e);
                acc += out
                    .encode_rgbw(black_box([l[0], l[N / 2], l[N - 1]]))
                    .iter()
                    .map(|&q| u32::from(q))
                    .sum::<u32>();
            }
        }
    }
    acc
}

/// `shade_batch` on 70 points (one block of 64 and a tail of 6), and on slices that disagree.
fn batch<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>(
    shader: &Shader<'_, T, N, P, R, E>,
) -> T {
    let points = black_box([v::<T>(); 70]);
    let normals = black_box([v::<T>(); 70]);
    let short = black_box([v::<T>(); 69]);
    let mut out = [Spectrum::ZERO; 70];
    let ok = shader
        .shade_batch(&points, &normals, viewer(), &mut out)
        .is_ok();
    let err = shader
        .shade_batch(&points, &short, viewer(), &mut out)
        .is_err();
    black_box((ok, err));
    // The light sums: the batch, one point, and applied to checked and trusted coefficients.
    let mut sums = [LightSums::ZERO; 70];
    let ok = shader
        .light_sums_batch(&points, &normals, viewer(), &mut sums)
        .is_ok();
    let err = shader
        .light_sums_batch(&points, &short, viewer(), &mut sums)
        .is_err();
    sums[0] = shader.light_sums(v(), v(), viewer());
    let s = || Spectrum::splat(black_box(T::HALF));
    let texel =
        Coefficients::new(s(), s(), s(), s()).unwrap_or(Coefficients::trusted(s(), s(), s(), s()));
    let texels = black_box([texel; 70]);
    let applied = LightSums::apply_batch(&sums, &texels, &mut out).is_ok();
    black_box((ok, err, applied));
    out.iter().fold(T::ZERO, |a, o| a + o.max_band()) + sums[1].apply(&texel).max_band()
}

/// `shade_separate` on one point, and `shade_separate_batch` on 70 points and on slices that
/// disagree.
fn separate<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>(
    shader: &Shader<'_, T, N, P, R, E>,
) -> T {
    let points = black_box([v::<T>(); 70]);
    let short = black_box([v::<T>(); 69]);
    let mut out = [Separate::ZERO; 70];
    let ok = shader
        .shade_separate_batch(&points, &points, viewer(), &mut out)
        .is_ok();
    let err = shader
        .shade_separate_batch(&points, &short, viewer(), &mut out)
        .is_err();
    black_box((ok, err));
    out[0] = shader.shade_separate(v(), v(), viewer());
    out.iter().fold(T::ZERO, |a, o| a + o.sum().max_band()) + out[1].saturate().primary[0]
}

/// Both sides of a [`TwoSided`], one point and 70 (and slices that disagree).
fn two_sided<T: Real, const N: usize>(sides: &TwoSided<'_, T, N>) -> T {
    let points = black_box([v::<T>(); 70]);
    let short = black_box([v::<T>(); 69]);
    let mut out = [Spectrum::ZERO; 70];
    let mut parts = [Separate::ZERO; 70];
    let mut acc = T::ZERO;
    for side in [Side::Front, Side::Back] {
        let side = black_box(side);
        let ok = sides
            .shade_batch(side, &points, &points, viewer(), &mut out)
            .is_ok();
        let err = sides
            .shade_batch(side, &points, &short, viewer(), &mut out)
            .is_err();
        let sep = sides
            .shade_separate_batch(side, &points, &points, viewer(), &mut parts)
            .is_ok();
        black_box((ok, err, sep));
        acc += sides.shade(side, v(), v(), viewer()).max_band()
            + sides
                .shade_separate(side, v(), v(), viewer())
                .sum()
                .max_band()
            + sides.tolerance(side, v(), v(), viewer()).max_band()
            + sides.bound(side, v()).max_band();
    }
    acc + out[0].max_band() + parts[1].primary.max_band()
}

#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    loop {
        #[cfg(not(feature = "self-test"))]
        {
            black_box(exercise::<f32, 3>());
            black_box(exercise::<f32, 1>());
            black_box(exercise::<f32, 4>());
            black_box(exercise::<f64, 3>());
        }
        // The self-test: one shading call and one reachable panic (a bounds check), without
        // the whole evaluation path, whose build is what takes this check's time.
        #[cfg(feature = "self-test")]
        {
            black_box(v::<f32>().normalize());
            black_box([1u8, 2, 3][black_box(7usize)]);
        }
    }
}
