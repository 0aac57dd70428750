//! Decoding raw fuzzer bytes into scene data, and the oracle every shaded result must pass.
// Each target includes this module and uses a part of it.
#![allow(dead_code)]

use phong::{Attenuation, Light, Material, Power, Real, Scene, Spectrum, Specular, Vec3, Viewer};

use phong_testkit::{check_bound, for_each_effect_set, for_each_power_and_normalizer};

/// Reads scalars from raw bytes as bit patterns: NaN payloads, subnormals and infinities all
/// occur. Missing bytes read as 0.
pub struct Bytes<'a>(pub &'a [u8]);

pub trait FromBits: Real {
    fn take(b: &mut Bytes<'_>) -> Self;
}

impl FromBits for f32 {
    fn take(b: &mut Bytes<'_>) -> f32 {
        let mut a = [0u8; 4];
        let n = b.0.len().min(4);
        a[..n].copy_from_slice(&b.0[..n]);
        b.0 = &b.0[n..];
        f32::from_bits(u32::from_le_bytes(a))
    }
}

impl FromBits for f64 {
    fn take(b: &mut Bytes<'_>) -> f64 {
        let mut a = [0u8; 8];
        let n = b.0.len().min(8);
        a[..n].copy_from_slice(&b.0[..n]);
        b.0 = &b.0[n..];
        f64::from_bits(u64::from_le_bytes(a))
    }
}

impl Bytes<'_> {
    pub fn byte(&mut self) -> u8 {
        let (first, rest) = self.0.split_first().map_or((0, &[][..]), |(f, r)| (*f, r));
        self.0 = rest;
        first
    }
    pub fn real<T: FromBits>(&mut self) -> T {
        T::take(self)
    }
    pub fn vec<T: FromBits>(&mut self) -> Vec3<T> {
        Vec3::new(self.real(), self.real(), self.real())
    }
    /// A vector, then a byte: odd makes it a viewer at infinity's direction (decision 19),
    /// even an eye's position.
    pub fn viewer<T: FromBits>(&mut self) -> Viewer<T> {
        let v = self.vec();
        if self.byte() % 2 == 1 {
            Viewer::Infinite(v)
        } else {
            Viewer::Local(v)
        }
    }
    pub fn spectrum<T: FromBits>(&mut self) -> Spectrum<T, 3> {
        Spectrum::from([self.real(), self.real(), self.real()])
    }
}

/// Every constructor, fed decoded values: each returns `Ok` or `Err` and never panics. The
/// kind byte's bits 0–1 choose the light, bit 2 gives it a cone (decision 16: OpenGL's where
/// bit 3 is clear, glTF's smooth one where it is set; an invalid cone leaves none), bit 4 a
/// positional light glTF's range (decision 17: read after the coefficients; an invalid range
/// leaves none), bit 5 OpenGL's colours apart (decision 20: an ambient and a specular
/// spectrum read after the light's own values, before the cone's; invalid ones leave the
/// light's colours as they were).
pub fn lights<T: FromBits>(b: &mut Bytes<'_>) -> Vec<Light<T, 3>> {
    let count = b.byte() % 5;
    (0..count)
        .filter_map(|_| {
            let kind = b.byte();
            let (p, i) = (b.vec::<T>(), b.spectrum::<T>());
            let (c0, c1, c2) = (b.real::<T>(), b.real::<T>(), b.real::<T>());
            let light = if kind % 4 == 3 {
                Light::directional(p, i).ok()?
            } else {
                let attenuation = match kind % 4 {
                    0 => Ok(Attenuation::NONE),
                    1 => Attenuation::clamped(c0, c1, c2),
                    _ => Attenuation::opengl(c0, c1, c2),
                }
                .ok()?;
                let attenuation = if kind & 16 == 0 {
                    attenuation
                } else {
                    let r = b.real::<T>();
                    attenuation.with_range(r).unwrap_or(attenuation)
                };
                Light::point(p, i, attenuation).ok()?
            };
            let light = if kind & 32 == 0 {
                light
            } else {
                let (a, s) = (b.spectrum::<T>(), b.spectrum::<T>());
                light.with_colors(a, i, s).unwrap_or(light)
            };
            if kind & 4 == 0 {
                return Some(light);
            }
            let (axis, x, y) = (b.vec::<T>(), b.real::<T>(), b.real::<T>());
            let cone = if kind & 8 == 0 {
                phong::Cone::gl(axis, x, y)
            } else {
                phong::Cone::smooth(axis, x, y)
            };
            Some(cone.map_or(light, |c| light.with_cone(c)))
        })
        .collect()
}

/// A material: its lobe from bit 0 of the first byte, an emission (decision 15, its bands
/// after the material's) where bit 1 is set.
pub fn material<T: FromBits>(b: &mut Bytes<'_>) -> Option<Material<T, 3>> {
    let choice = b.byte();
    let model = if choice % 2 == 0 {
        Specular::Phong
    } else {
        Specular::BlinnPhong
    };
    let m = Material::new(b.spectrum(), b.spectrum(), b.spectrum(), b.real()).ok()?;
    let m = m.with_specular_model(model);
    if choice & 2 == 0 {
        Some(m)
    } else {
        m.with_emission(b.spectrum()).ok()
    }
}

/// Shades with every entry point and power strategy, checking each result.
pub fn shade_all<T: FromBits>(b: &mut Bytes<'_>) {
    let lights = lights::<T>(b);
    let Ok(scene) = Scene::new(b.spectrum(), &lights) else {
        return;
    };
    let Some(m) = material::<T>(b) else { return };
    let (p, n, e) = (b.vec::<T>(), b.vec::<T>(), b.viewer::<T>());
    let full = scene.shade(&m, p, n, e);
    let bound = scene.shader(&m).bound(p);
    check_bound("default", full, bound, scene.lights(), &m, 0.0);
    assert_eq!(
        full,
        scene.shader(&m).effects::<phong::Full>().shade(p, n, e),
        "reduced and full evaluation differ"
    );
    // A compile-time set without attenuation takes f_l = 1 (its documented meaning): equal to
    // the full result where the set covers the scene's effects, else within the f = 1 bound.
    let reduced = scene
        .shader(&m)
        .effects::<phong::DiffuseSpecular>()
        .shade(p, n, e);
    if <phong::DiffuseSpecular as phong::EffectSet>::EFFECTS.contains(scene.effects(&m)) {
        assert_eq!(
            reduced, full,
            "a covering effect set differs from the full evaluation"
        );
    }
    let unattenuated = scene
        .shader(&m)
        .effects::<phong::DiffuseSpecular>()
        .bound(p);
    check_bound(
        "DiffuseSpecular",
        reduced,
        unattenuated,
        scene.lights(),
        &m,
        0.0,
    );
    // Every power strategy with every normaliser (the one list), and every effect set.
    macro_rules! with_both {
        ($p:ty, $pname:expr, $r:ty, $rname:expr) => {
            let out = scene
                .shader(&m)
                .power::<$p>()
                .normalizer::<$r>()
                .shade(p, n, e);
            let what = concat!($pname, " with ", $rname);
            let slack = 8.0 * <$r as phong::Normalizer<T>>::error();
            check_bound(what, out, bound, scene.lights(), &m, slack);
        };
    }
    for_each_power_and_normalizer!(with_both);
    macro_rules! with_effects {
        ($e:ty, $name:expr) => {
            let s = scene.shader(&m).effects::<$e>();
            check_bound($name, s.shade(p, n, e), s.bound(p), scene.lights(), &m, 0.0);
        };
    }
    for_each_effect_set!(with_effects);
    let _ = <phong::Exact as Power<T>>::prepare(m.shininess());
}

/// The `led` output step on raw values: brightness, every gamma, keep-lit and RGBW, against
/// its documented contract (`q = quantise(gamma(clamp(x)·b))`, a lit band ≥ 1 with keep-lit,
/// monotone in `x`, NaN as 0, RGBW moving `min(R, G, B)` into white).
pub fn led_all<T: FromBits>(b: &mut Bytes<'_>) {
    use phong::led::{Gamma, LedOutput, clamp01, quantise, rgb_to_rgbw, rgb8_to_rgbw8};
    let brightness = T::from_f64(f64::from(b.byte()) / 255.0);
    let gamma = match b.byte() % 3 {
        0 => Gamma::Linear,
        1 => Gamma::Table28,
        _ => Gamma::power(T::from_f64(0.1 + f64::from(b.byte()) / 32.0)).unwrap(),
    };
    let keep = b.byte() % 2 == 1;
    let out = LedOutput::new()
        .with_brightness(brightness)
        .unwrap()
        .with_gamma(gamma)
        .keep_lit(keep);
    let (x, y): (T, T) = (b.real(), b.real());
    let (qx, qy) = (out.encode_band(x), out.encode_band(y));
    let lit = clamp01(x) * brightness;
    if keep && lit > T::ZERO {
        assert!(qx >= 1, "keep-lit: {x} at brightness {brightness} gave 0");
    }
    if lit == T::ZERO || x != x {
        assert_eq!(qx, 0, "no light, yet {qx} (x = {x})");
    }
    let expected = |g: f64| (g * 255.0 + 0.5).floor().min(255.0);
    match gamma {
        Gamma::Linear => {
            let want = expected(lit.to_f64());
            assert!(
                (f64::from(qx) - want).abs() <= 1.0,
                "linear: {x} → {qx}, want {want}"
            );
            if !(keep && qx == 1) {
                assert_eq!(qx, quantise(lit), "linear: {x}");
            }
        }
        Gamma::Table28 => {
            let want = phong::led::GAMMA_2_8[usize::from(quantise(lit))];
            assert!(
                qx == want || (keep && qx == 1 && want == 0),
                "table: {x} → {qx}, want {want}"
            );
        }
        Gamma::Power(g) => {
            let want = expected(lit.to_f64().powf(g.value().to_f64()));
            assert!(
                (f64::from(qx) - want).abs() <= 1.0,
                "power: {x} → {qx}, want {want}"
            );
        }
        _ => unimplemented!("a gamma this fuzz oracle does not know"),
    }
    if x == x && y == y {
        let (lo, hi) = if x <= y { (qx, qy) } else { (qy, qx) };
        assert!(lo <= hi, "not monotone: {x} → {qx}, {y} → {qy}");
    }
    let rgb = b.spectrum::<T>();
    let w = rgb_to_rgbw(rgb);
    let q = out.encode_rgbw(rgb);
    if rgb.bands().iter().all(|&c| c.is_finite() && c >= T::ZERO) {
        // Shaded light is never negative; for it the split is too (the docs' promise).
        assert!(w.bands().iter().all(|&c| c >= T::ZERO), "{rgb:?} → {w:?}");
        // The smallest colour channel went into white entirely: it is 0, and stays 0.
        assert_eq!(q[0].min(q[1]).min(q[2]), 0, "{rgb:?} → {q:?}");
    }
    let [r8, g8, b8] = [b.byte(), b.byte(), b.byte()];
    let s8 = rgb8_to_rgbw8([r8, g8, b8]);
    assert_eq!(s8[3], r8.min(g8).min(b8));
    assert_eq!([s8[0] + s8[3], s8[1] + s8[3], s8[2] + s8[3]], [r8, g8, b8]);
}

/// A point or normal for a batch: a raw bit pattern (NaN, ∞, subnormal, huge) one time in
/// four, else a coordinate in [−4, 4] from two bytes (what real buffers hold, so that most
/// lanes take the vectorised path and the rare ones sit among them).
pub fn batch_vec<T: FromBits>(b: &mut Bytes<'_>) -> Vec3<T> {
    if b.byte() % 4 == 0 {
        return b.vec();
    }
    let mut c = || {
        let raw = u16::from_le_bytes([b.byte(), b.byte()]);
        T::from_f64(f64::from(raw) / 8192.0 - 4.0)
    };
    Vec3::new(c(), c(), c())
}

/// `shade_batch` against per-point `shade`, bit for bit, for one shader.
fn batch_matches<T: Real, P: Power<T>, R: phong::Normalizer<T>, E: phong::Selection>(
    what: &str,
    s: &phong::Shader<'_, T, 3, P, R, E>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: Viewer<T>,
) -> Vec<Spectrum<T, 3>> {
    let mut out = vec![Spectrum::ZERO; points.len()];
    s.shade_batch(points, normals, eye, &mut out)
        .expect("equal lengths");
    for (i, ((&p, &n), o)) in points.iter().zip(normals).zip(&out).enumerate() {
        let one = s.shade(p, n, eye);
        let same = (0..3).all(|k| one[k].to_f64().to_bits() == o[k].to_f64().to_bits());
        assert!(
            same,
            "{what}: point {i}: shade {one:?}, shade_batch {o:?} (p {p:?}, n {n:?})"
        );
    }
    // The light sums, from the same kernel: light_sums_batch against light_sums.
    let mut sums = vec![phong::LightSums::ZERO; points.len()];
    s.light_sums_batch(points, normals, eye, &mut sums)
        .expect("equal lengths");
    let bits = |x: Spectrum<T, 3>| x.0.map(|v| v.to_f64().to_bits());
    for (i, ((&p, &n), o)) in points.iter().zip(normals).zip(&sums).enumerate() {
        let one = s.light_sums(p, n, eye);
        let same = [
            (one.ambient, o.ambient),
            (one.diffuse, o.diffuse),
            (one.specular, o.specular),
        ]
        .into_iter()
        .all(|(a, b)| bits(a) == bits(b));
        assert!(
            same,
            "{what}: point {i}: light_sums {one:?}, light_sums_batch {o:?} (p {p:?}, n {n:?})"
        );
    }
    // OpenGL's separate colours (decision 21), from the same kernel again.
    let mut parts = vec![phong::Separate::ZERO; points.len()];
    s.shade_separate_batch(points, normals, eye, &mut parts)
        .expect("equal lengths");
    for (i, ((&p, &n), o)) in points.iter().zip(normals).zip(&parts).enumerate() {
        let one = s.shade_separate(p, n, eye);
        assert!(
            bits(one.primary) == bits(o.primary) && bits(one.secondary) == bits(o.secondary),
            "{what}: point {i}: shade_separate {one:?}, shade_separate_batch {o:?} (p {p:?}, n {n:?})"
        );
    }
    out
}

/// A decoded scene and up to 255 points, shaded as a batch with several knob combinations;
/// every result must equal per-point shading bit for bit, and pass the oracle.
pub fn batch_all<T: FromBits>(b: &mut Bytes<'_>) {
    let lights = lights::<T>(b);
    let Ok(scene) = Scene::new(b.spectrum(), &lights) else {
        return;
    };
    let Some(m) = material::<T>(b) else { return };
    let eye = b.viewer::<T>();
    let count = usize::from(b.byte());
    let (points, normals): (Vec<_>, Vec<_>) = (0..count)
        .map(|_| (batch_vec::<T>(b), batch_vec::<T>(b)))
        .unzip();
    let s = scene.shader(&m);
    for (o, &p) in batch_matches("default", &s, &points, &normals, eye)
        .iter()
        .zip(&points)
    {
        check_bound("batch", *o, s.bound(p), scene.lights(), &m, 0.0);
    }
    // Two-sided lighting (decision 23): the back face's batch against one point at a time,
    // and against the back material's shader with −n; the material's coefficients rotated
    // behind.
    if let Ok(back) = phong::Material::new(m.diffuse(), m.specular(), m.ambient(), m.shininess()) {
        let sides = scene.two_sided(&m, &back);
        let mut out = vec![Spectrum::ZERO; points.len()];
        sides
            .shade_batch(phong::Side::Back, &points, &normals, eye, &mut out)
            .expect("equal lengths");
        for (i, ((&p, &n), o)) in points.iter().zip(&normals).zip(&out).enumerate() {
            let one = sides.back().shade(p, -n, eye);
            let same = (0..3).all(|k| one[k].to_f64().to_bits() == o[k].to_f64().to_bits());
            assert!(
                same,
                "back face {i}: shade {one:?}, shade_batch {o:?} (p {p:?}, n {n:?})"
            );
        }
    }
    // Each separate colour is a share of the total: within the same bound.
    for (&p, &n) in points.iter().zip(&normals) {
        let parts = s.shade_separate(p, n, eye);
        for part in [parts.primary, parts.secondary] {
            check_bound("separate", part, s.bound(p), scene.lights(), &m, 0.0);
        }
    }
    macro_rules! with_both {
        ($p:ty, $pname:expr, $r:ty, $rname:expr) => {
            let shader = s.power::<$p>().normalizer::<$r>();
            batch_matches(
                concat!($pname, " with ", $rname),
                &shader,
                &points,
                &normals,
                eye,
            );
        };
    }
    for_each_power_and_normalizer!(with_both);
    macro_rules! with_effects {
        ($e:ty, $name:expr) => {
            batch_matches(
                $name,
                &s.effects::<$e>().power::<phong::Schlick>(),
                &points,
                &normals,
                eye,
            );
        };
    }
    for_each_effect_set!(with_effects);
}
