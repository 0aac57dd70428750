//! The MTL reader under the fuzzer, on untrusted text: the input bytes as text (lossy UTF-8),
//! and the same bytes as an edit script on a real file of `tests/data/mtl/` (dictionary words
//! inserted, ranges deleted: structured mutations of what exporters write). For every text:
//!
//! - no panic;
//! - every `Ok` passes `Material::new` again, unchanged;
//! - f32 and f64 agree: the same blocks with the same names, lines and flags, f32's values
//!   exactly f64's rounded to f32; f32 refuses only what is above its own `value_limit`
//!   (decision 11 of the crate docs), and nothing f64 accepts otherwise;
//!   the same texture statements (map, line, keyword, file name) with f32's options exactly
//!   f64's rounded to f32 (f32 may also refuse an option finite in f64 only), the same
//!   dissolve rounded;
//! - a successful read, written back as MTL (shortest round-trip decimals, every texture
//!   option written out), reads back to the same materials, textures and dissolve.
#![no_main]

#[path = "edits.rs"]
mod edits;

use libfuzzer_sys::fuzz_target;
use phong::mtl::{Entry, Materials, MtlError, MtlProblem, Texture, TextureOptions};
use phong::{Material, Problem, Real, Spectrum, value_limit};
use std::fmt::Write;
use std::sync::OnceLock;

/// The real files, read once.
fn files() -> &'static [String] {
    static FILES: OnceLock<Vec<String>> = OnceLock::new();
    FILES.get_or_init(|| {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/mtl");
        let mut paths: Vec<_> = std::fs::read_dir(dir)
            .expect("tests/data/mtl")
            .map(|e| e.expect("an entry").path())
            .filter(|p| p.extension().is_some_and(|x| x == "mtl"))
            .collect();
        paths.sort();
        paths
            .iter()
            .map(|p| std::fs::read_to_string(p).expect("a real file"))
            .collect()
    })
}

/// Words an edit inserts (the dictionary's, in short).
const WORDS: &[&str] = &[
    "newmtl ",
    "Ka ",
    "Kd ",
    "Ks ",
    "Ke ",
    "Ns ",
    "illum ",
    "map_Kd ",
    "bump ",
    "map_Ks ",
    "d ",
    "Tr ",
    " -halo",
    " -bm",
    " -o",
    " -s",
    " -mm",
    " -clamp",
    " on",
    " off",
    " -imfchan",
    " r",
    " -type",
    " cube_top",
    " -texres",
    " -colorspace",
    " -boost",
    " 1e39",
    " file.png",
    "spectral ",
    "#",
    "\n",
    "\r",
    "\r\n",
    "\t",
    "\u{feff}",
    "\u{a0}",
    "\u{3000}",
    " 1e400",
    " -1e-50",
    " 1e300",
    " 4e18",
    " 4.6e18",
    " nan",
    " -inf",
    " -0",
    " 0",
    " 1",
    " 11",
    " 2.5",
    " x",
];

/// The material again through its constructors (`Ke` through `with_emission`): the same value.
fn constructs_again<T: Real>(m: &Material<T, 3>) {
    let again = Material::new(m.ambient(), m.diffuse(), m.specular(), m.shininess())
        .and_then(|again| again.with_emission(m.emission()))
        .expect("an accepted material passes the constructors again");
    assert_eq!(&again, m);
}

/// A texture statement written back with every option explicit, then the file name.
fn write_texture<T: Real + std::fmt::Debug>(out: &mut String, t: &Texture<'_, T>) {
    let o = &t.options;
    let on = |b: bool| if b { "on" } else { "off" };
    let _ = write!(
        out,
        "{} -blendu {} -blendv {} -cc {} -clamp {} -bm {:?}",
        t.keyword,
        on(o.blend_u),
        on(o.blend_v),
        on(o.color_correction),
        on(o.clamp),
        o.bump_multiplier
    );
    let [base, gain] = o.base_gain;
    let _ = write!(out, " -mm {base:?} {gain:?}");
    for (flag, [u, v, w]) in [("-o", o.offset), ("-s", o.scale), ("-t", o.turbulence)] {
        let _ = write!(out, " {flag} {u:?} {v:?} {w:?}");
    }
    if let Some(b) = o.boost {
        let _ = write!(out, " -boost {b:?}");
    }
    if let Some(r) = o.resolution {
        let _ = write!(out, " -texres {r}");
    }
    if let Some(c) = o.channel {
        let _ = write!(out, " -imfchan {}", c.word());
    }
    if let Some(p) = o.projection {
        let _ = write!(out, " -type {}", p.word());
    }
    if let Some(c) = o.colorspace {
        let _ = write!(out, " -colorspace {c}");
    }
    let _ = writeln!(out, " {}", t.file);
}

/// Where a texture statement stands and what it names.
fn place<T: Real>(t: Texture<'_, T>) -> (phong::mtl::Map, usize, &str, &str, &str) {
    (t.map, t.line, t.keyword, t.args, t.file)
}

/// What a texture statement says, without where it stands.
fn said<'a, T: Real>(t: Texture<'a, T>) -> (&'a str, &'a str, TextureOptions<'a, T>) {
    (t.keyword, t.file, t.options)
}

/// The block written back as MTL: every coefficient explicit, no `illum` (all terms used),
/// every texture statement, the dissolve.
fn write_back<T: Real + std::fmt::Debug>(entries: &[Entry<'_, T>]) -> String {
    let mut out = String::new();
    for e in entries {
        let m = &e.material;
        let _ = writeln!(out, "newmtl {}", e.name);
        for (key, s) in [
            ("Ka", m.ambient()),
            ("Kd", m.diffuse()),
            ("Ks", m.specular()),
            ("Ke", m.emission()),
        ] {
            let [r, g, b] = s.0;
            let _ = writeln!(out, "{key} {r:?} {g:?} {b:?}");
        }
        let _ = writeln!(out, "Ns {:?}", m.shininess());
        for t in e.textures {
            write_texture(&mut out, &t);
        }
        if let Some(d) = e.dissolve {
            let _ = writeln!(out, "d {d:?}");
        }
    }
    out
}

fn round_trips<T: Real + std::fmt::Debug>(entries: &[Entry<'_, T>]) {
    let text = write_back(entries);
    let back: Vec<_> = Materials::<T>::new(&text)
        .collect::<Result<_, _>>()
        .unwrap_or_else(|e| panic!("written back: {e}\n{text}"));
    assert_eq!(back.len(), entries.len(), "{text}");
    for (b, e) in back.iter().zip(entries) {
        assert_eq!((b.name, &b.material), (e.name, &e.material), "{text}");
        assert!(b.textures.map(said).eq(e.textures.map(said)), "{text}");
        assert_eq!(b.dissolve, e.dissolve, "{text}");
    }
}

/// f32's refusal of something f64 holds: a value (or `R_d + R_w`) above f32's limit, or a
/// texture option's number that is ∞ in f32.
fn above_f32_limit(e: &MtlError<'_>) -> bool {
    let limit = value_limit::<f32>().to_f64();
    let infinite = |w: Option<&str>| {
        w.and_then(|w| w.parse::<f32>().ok())
            .is_some_and(f32::is_infinite)
    };
    match e.problem {
        MtlProblem::Invalid(i) => {
            matches!(i.problem(), Problem::TooLarge { limit: l } if l == limit) && i.value() > limit
        }
        MtlProblem::TextureOption(_) => infinite(e.value),
        _ => false,
    }
}

/// f64's texture options rounded to f32.
fn narrowed_options<'a>(o: &TextureOptions<'a, f64>) -> TextureOptions<'a, f32> {
    let mut n = TextureOptions::<f32>::new();
    let v = |x: [f64; 3]| x.map(|x| x as f32);
    (n.blend_u, n.blend_v, n.color_correction, n.clamp) =
        (o.blend_u, o.blend_v, o.color_correction, o.clamp);
    (n.bump_multiplier, n.boost) = (o.bump_multiplier as f32, o.boost.map(|b| b as f32));
    n.base_gain = o.base_gain.map(|x| x as f32);
    (n.offset, n.scale, n.turbulence) = (v(o.offset), v(o.scale), v(o.turbulence));
    (n.resolution, n.channel, n.projection, n.colorspace) =
        (o.resolution, o.channel, o.projection, o.colorspace);
    n
}

fn narrowed(m: &Material<f64, 3>) -> [[f32; 3]; 4] {
    let s = |x: Spectrum<f64, 3>| x.0.map(|v| v as f32);
    [
        s(m.ambient()),
        s(m.diffuse()),
        s(m.specular()),
        s(m.emission()),
    ]
}

fn check(text: &str) {
    let r32: Vec<_> = Materials::<f32>::new(text).collect();
    let r64: Vec<_> = Materials::<f64>::new(text).collect();
    assert_eq!(r32.len(), r64.len(), "f32 and f64 read as many blocks");
    let mut ok32 = Vec::new();
    let mut ok64 = Vec::new();
    for (a, b) in r32.into_iter().zip(r64) {
        match (a, b) {
            (Ok(a), Ok(b)) => {
                constructs_again(&a.material);
                constructs_again(&b.material);
                assert_eq!(
                    (a.name, a.line, a.illum, a.default_shininess, a.ignored),
                    (b.name, b.line, b.illum, b.default_shininess, b.ignored)
                );
                let m = &a.material;
                assert_eq!(
                    [m.ambient().0, m.diffuse().0, m.specular().0, m.emission().0],
                    narrowed(&b.material)
                );
                assert_eq!(m.shininess(), b.material.shininess() as f32);
                assert!(a.textures.map(place).eq(b.textures.map(place)));
                assert!(
                    a.textures
                        .map(|t| t.options)
                        .eq(b.textures.map(|t| narrowed_options(&t.options)))
                );
                assert_eq!(a.dissolve, b.dissolve.map(|d| d as f32));
                ok32.push(a);
                ok64.push(b);
            }
            (Err(a), Ok(b)) => {
                assert!(above_f32_limit(&a), "f32 refused {a} where f64 read {b:?}");
                constructs_again(&b.material);
                ok64.push(b);
            }
            (Ok(a), Err(b)) => panic!("f64 refused {b} where f32 read {a:?}"),
            (Err(a), Err(b)) => {
                let same = (a.line, a.statement, a.value) == (b.line, b.statement, b.value);
                assert!(
                    same || (above_f32_limit(&a) && a.line <= b.line),
                    "f32: {a}\nf64: {b}"
                );
            }
        }
    }
    round_trips(&ok32);
    round_trips(&ok64);
}

fuzz_target!(|data: &[u8]| {
    check(&String::from_utf8_lossy(data));
    if let Some(text) = edits::edited(data, files(), WORDS) {
        check(&text);
    }
});
