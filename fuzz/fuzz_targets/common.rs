//! Decoding raw fuzzer bytes into scene data, and the oracle every shaded result must pass.

use phong::{Attenuation, Light, Material, Power, Real, Scene, Spectrum, Specular, Vec3};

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
    pub fn spectrum<T: FromBits>(&mut self) -> Spectrum<T, 3> {
        Spectrum::from([self.real(), self.real(), self.real()])
    }
}

/// Every constructor, fed decoded values: each returns `Ok` or `Err` and never panics.
pub fn lights<T: FromBits>(b: &mut Bytes<'_>) -> Vec<Light<T, 3>> {
    let count = b.byte() % 5;
    (0..count)
        .filter_map(|_| {
            let kind = b.byte();
            let (p, i) = (b.vec::<T>(), b.spectrum::<T>());
            let (c0, c1, c2) = (b.real::<T>(), b.real::<T>(), b.real::<T>());
            let attenuation = match kind % 4 {
                0 => Ok(Attenuation::NONE),
                1 => Attenuation::clamped(c0, c1, c2),
                2 => Attenuation::opengl(c0, c1, c2),
                _ => return Light::directional(p, i).ok(),
            };
            Light::point(p, i, attenuation.ok()?).ok()
        })
        .collect()
}

pub fn material<T: FromBits>(b: &mut Bytes<'_>) -> Option<Material<T, 3>> {
    let model = if b.byte() % 2 == 0 {
        Specular::Phong
    } else {
        Specular::BlinnPhong
    };
    let m = Material::new(b.spectrum(), b.spectrum(), b.spectrum(), b.real()).ok()?;
    Some(m.with_specular_model(model))
}

/// SPEC decision 9 for one result: finite, ≥ 0 and at most `bound` (the crate's
/// `Shader::bound` at the point for the shader that produced `out`; `tests/tolerance.rs`
/// checks that bound against the double-double reference), with a relative slack for rounding
/// of 64 ε per light: far looser than the measured figures, and still tight enough to catch
/// any overflow, sign error or missing clamp.
pub fn check<T: Real>(out: Spectrum<T, 3>, bound: Spectrum<T, 3>, scene: &Scene<'_, T, 3>) {
    // Relative slack for normal results, plus one subnormal spacing η per operation for
    // results below MIN_POSITIVE (this target's first finding: a correctly rounded subnormal
    // ambient product lies up to η/2 above the exact one). (Since the third finding the
    // kernel forms I·R before any factor ≤ 1, so a subnormal intermediate can only be
    // amplified afterwards by an OpenGL factor f > 1: η·f_max.)
    let ops = 64.0 * (1 + scene.lights().len()) as f64;
    let f_max = scene
        .lights()
        .iter()
        .map(|l| match l.source() {
            phong::Source::Point { attenuation, .. } => attenuation.max_factor().to_f64(),
            phong::Source::Directional { .. } => 1.0,
        })
        .fold(1.0, f64::max);
    let eta = (T::MIN_POSITIVE * T::EPSILON).to_f64() * f_max;
    for band in 0..3 {
        let (o, b) = (out[band].to_f64(), bound[band].to_f64());
        assert!(o.is_finite() && o >= 0.0, "band {band} = {o}");
        assert!(
            o <= b + ops * (T::EPSILON.to_f64() * b + eta),
            "band {band} = {o} above the bound {b}"
        );
    }
}

/// Shades with every entry point and power strategy, checking each result.
pub fn shade_all<T: FromBits>(b: &mut Bytes<'_>) {
    let lights = lights::<T>(b);
    let Ok(scene) = Scene::new(b.spectrum(), &lights) else {
        return;
    };
    let Some(m) = material::<T>(b) else { return };
    let (p, n, e) = (b.vec::<T>(), b.vec::<T>(), b.vec::<T>());
    let full = scene.shade(&m, p, n, e);
    let bound = scene.shader(&m).bound(p);
    check(full, bound, &scene);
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
    check(reduced, unattenuated, &scene);
    check(
        scene.shader(&m).power::<phong::Powf>().shade(p, n, e),
        bound,
        &scene,
    );
    check(
        scene
            .shader(&m)
            .power::<phong::Naive<phong::Exact>>()
            .shade(p, n, e),
        bound,
        &scene,
    );
    let _ = <phong::Exact as Power<T>>::prepare(m.shininess());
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
    eye: Vec3<T>,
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
    let eye = b.vec::<T>();
    let count = usize::from(b.byte());
    let (points, normals): (Vec<_>, Vec<_>) = (0..count)
        .map(|_| (batch_vec::<T>(b), batch_vec::<T>(b)))
        .unzip();
    let s = scene.shader(&m);
    for (o, &p) in batch_matches("default", &s, &points, &normals, eye)
        .iter()
        .zip(&points)
    {
        check(*o, s.bound(p), &scene);
    }
    batch_matches(
        "FastPow + FastInvSqrt",
        &s.power::<phong::FastPow>()
            .normalizer::<phong::FastInvSqrt>(),
        &points,
        &normals,
        eye,
    );
    batch_matches(
        "Table<64>",
        &s.power::<phong::Table<64>>(),
        &points,
        &normals,
        eye,
    );
    batch_matches(
        "Schlick, Full",
        &s.power::<phong::Schlick>().effects::<phong::Full>(),
        &points,
        &normals,
        eye,
    );
    batch_matches(
        "IntegerPower, DiffuseSpecular",
        &s.power::<phong::IntegerPower>()
            .effects::<phong::DiffuseSpecular>(),
        &points,
        &normals,
        eye,
    );
    batch_matches(
        "Naive<Exact>, DiffuseOnly",
        &s.power::<phong::Naive<phong::Exact>>()
            .effects::<phong::DiffuseOnly>(),
        &points,
        &normals,
        eye,
    );
}
