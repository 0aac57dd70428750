//! Link-time proof that phong's evaluation path cannot panic.
//!
//! The panic handler calls `phong_evaluation_path_can_panic`, a symbol that exists nowhere.
//! Every shading entry point is called from `_start` with inputs the optimiser cannot see
//! (`black_box`). If any panic (a bounds check, an `unwrap`, an assertion, an overflow check)
//! were reachable from them, the linker would have to resolve the symbol and fail:
//!
//! `cargo build --release --target thumbv6m-none-eabi` succeeds ⇔ no panic is reachable.
//!
//! `--features self-test` adds one reachable panic; then the build must fail.
#![no_std]
#![no_main]

use core::hint::black_box;
use core::panic::PanicInfo;
use phong::{
    AmbientOnly, Attenuation, DiffuseOnly, DiffuseSpecular, Exact, FastInvSqrt, FastPow, Full,
    IntegerPower, Light, Material, Naive, Normalizer, Power, Powf, Real, Scene, Schlick, Selection,
    Shader, Spectrum, Specular, Table, Vec3, attenuation, blinn_phong, lambert, phong, reflect,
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
        Light::directional(v(), s()),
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
    let blinn = m.with_specular_model(Specular::BlinnPhong);
    let (p, n, e) = (v::<T>(), v::<T>(), v::<T>());
    let outs = [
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
    // The batch path: a full block, a tail, and mismatched lengths (an error, not a panic).
    let s0 = scene.shader(&m);
    acc += batch(&s0);
    acc += batch(&scene.shader(&blinn).effects::<Full>().power::<FastPow>());
    acc += batch(&s0.power::<Table<256>>().normalizer::<FastInvSqrt>());
    acc += batch(&s0.power::<IntegerPower>().effects::<DiffuseSpecular>());
    acc += batch(&s0.power::<Schlick>());
    acc += reflect(n, e).x
        + lambert(n, e)
        + phong(n, e, p, black_box(T::TWO))
        + blinn_phong(n, e, p, T::ONE);
    acc + attenuation(&att, black_box(T::TWO)) + p.normalize().x + p.length()
}

/// `shade_batch` on 70 points (one block of 64 and a tail of 6), and on slices that disagree.
fn batch<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>(
    shader: &Shader<'_, T, N, P, R, E>,
) -> T {
    let points = black_box([v::<T>(); 70]);
    let normals = black_box([v::<T>(); 70]);
    let short = black_box([v::<T>(); 69]);
    let mut out = [Spectrum::ZERO; 70];
    let ok = shader.shade_batch(&points, &normals, v(), &mut out).is_ok();
    let err = shader.shade_batch(&points, &short, v(), &mut out).is_err();
    black_box((ok, err));
    out.iter().fold(T::ZERO, |a, o| a + o.max_band())
}

#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    loop {
        black_box(exercise::<f32, 3>());
        black_box(exercise::<f32, 1>());
        black_box(exercise::<f32, 4>());
        black_box(exercise::<f64, 3>());
        #[cfg(feature = "self-test")]
        black_box([1u8, 2, 3][black_box(7usize)]);
    }
}
