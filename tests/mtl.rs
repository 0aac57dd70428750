//! The MTL reader on the 24 real files of `tests/data/mtl/` (tinyobjloader's regression
//! models, MIT licence beside them): every block's every value, in f32 and f64, against a
//! transcription of the files and against tobj's own reader.

use phong::Real;
use phong::mtl::{Entry, Map, Materials, TextureOptions};

/// (name, newmtl line, Ka, Kd, Ks, Ns as written, illum, unknown `map_*` statements, other
/// statements).
type Block = (
    &'static str,
    usize,
    [f64; 3],
    [f64; 3],
    [f64; 3],
    Option<f64>,
    Option<u8>,
    usize,
    usize,
);

include!("data/mtl/expected.rs");

fn read<T: Real>(text: &str) -> Vec<Entry<'_, T>> {
    Materials::<T>::new(text)
        .collect::<Result<_, _>>()
        .unwrap_or_else(|e| panic!("{e}"))
}

fn check<T: Real>(file: &str, text: &str, blocks: &[Block]) {
    let entries = read::<T>(text);
    assert_eq!(entries.len(), blocks.len(), "{file}: block count");
    for (e, &(name, line, ka, kd, ks, ns, illum, textures, other)) in entries.iter().zip(blocks) {
        let at = format!("{file}: {name}");
        assert_eq!((e.name, e.line, e.illum), (name, line, illum), "{at}");
        let m = &e.material;
        let s = |x: phong::Spectrum<T, 3>| x.0.map(Real::to_f64);
        // illum 0 and 1 switch terms (the module's table); none of these files uses them.
        assert!(
            illum.is_none_or(|i| i == 2),
            "{at}: the table's rule for illum {illum:?}"
        );
        let t = |a: [f64; 3]| a.map(|x| T::from_f64(x).to_f64());
        assert_eq!(
            (s(m.ambient()), s(m.diffuse()), s(m.specular())),
            (t(ka), t(kd), t(ks)),
            "{at}"
        );
        assert_eq!(
            m.shininess().to_f64(),
            T::from_f64(ns.unwrap_or(1.0)).to_f64(),
            "{at}"
        );
        assert_eq!(e.default_shininess, ns.is_none(), "{at}");
        assert_eq!(
            (e.ignored.textures, e.ignored.statements),
            (textures, other),
            "{at}"
        );
        assert!(!e.ignored.illum_extras, "{at}");
    }
}

fn files() -> Vec<(String, String)> {
    let mut out: Vec<_> = std::fs::read_dir("tests/data/mtl")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "mtl"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    out.sort();
    out
}

#[test]
fn every_real_file_reads_with_every_value() {
    let files = files();
    // The 24 files of ../shared/data/mtl (copied as they are; the issue counts 25).
    assert_eq!(files.len(), 24, "the 24 .mtl files of tests/data/mtl");
    let listed: Vec<_> = FILES.iter().map(|(f, _)| *f).collect();
    let found: Vec<_> = files.iter().map(|(f, _)| f.as_str()).collect();
    assert_eq!(listed, found, "every file is transcribed, and only those");
    for ((file, text), (_, blocks)) in files.iter().zip(FILES) {
        check::<f32>(file, text, blocks);
        check::<f64>(file, text, blocks);
    }
}

/// tobj (a maintained loader) reads the same names and values wherever it reports them.
#[test]
fn agrees_with_tobj() {
    for (file, text) in files() {
        let (theirs, _) = tobj::load_mtl_buf(&mut text.as_bytes()).unwrap();
        let ours = read::<f32>(&text);
        assert_eq!(ours.len(), theirs.len(), "{file}");
        for (o, t) in ours.iter().zip(&theirs) {
            assert_eq!(o.name, t.name, "{file}");
            let m = &o.material;
            for (mine, tobj) in [
                (m.ambient(), t.ambient),
                (m.diffuse(), t.diffuse),
                (m.specular(), t.specular),
            ] {
                assert_eq!(mine.0, tobj.unwrap_or([0.0; 3]), "{file}: {}", o.name);
            }
            assert_eq!(
                m.shininess(),
                t.shininess.unwrap_or(1.0),
                "{file}: {}",
                o.name
            );
            assert_eq!(
                m.emission().0,
                t.emissive.unwrap_or([0.0; 3]),
                "{file}: {} (Ke)",
                o.name
            );
        }
    }
}

/// A number as the transcription writes it: the shortest text that reads back to it in `T`.
fn num<T: Real>(x: T) -> String {
    let d = x.to_f64();
    #[expect(
        clippy::cast_possible_truncation,
        reason = "the f32 value, if it is one"
    )]
    let f = d as f32;
    if f64::from(f) == d {
        format!("{f}")
    } else {
        format!("{d}")
    }
}

/// The options that differ from the format's defaults, in the transcription's order.
fn written<T: Real>(o: &TextureOptions<'_, T>) -> String {
    let d = TextureOptions::<T>::new();
    let mut out = Vec::new();
    let switch = |b: bool| if b { "on" } else { "off" };
    for (flag, value, default) in [
        ("-blendu", o.blend_u, d.blend_u),
        ("-blendv", o.blend_v, d.blend_v),
        ("-cc", o.color_correction, d.color_correction),
        ("-clamp", o.clamp, d.clamp),
    ] {
        if value != default {
            out.push(format!("{flag} {}", switch(value)));
        }
    }
    let list = |v: &[T]| v.iter().map(|&x| num(x)).collect::<Vec<_>>().join(" ");
    if o.bump_multiplier != d.bump_multiplier {
        out.push(format!("-bm {}", num(o.bump_multiplier)));
    }
    if let Some(b) = o.boost {
        out.push(format!("-boost {}", num(b)));
    }
    for (flag, value, default) in [
        ("-mm", &o.base_gain[..], &d.base_gain[..]),
        ("-o", &o.offset[..], &d.offset[..]),
        ("-s", &o.scale[..], &d.scale[..]),
        ("-t", &o.turbulence[..], &d.turbulence[..]),
    ] {
        if value != default {
            out.push(format!("{flag} {}", list(value)));
        }
    }
    if let Some(r) = o.resolution {
        out.push(format!("-texres {r}"));
    }
    if let Some(c) = o.channel {
        out.push(format!("-imfchan {}", c.word()));
    }
    if let Some(p) = o.projection {
        out.push(format!("-type {}", p.word()));
    }
    if let Some(c) = o.colorspace {
        out.push(format!("-colorspace {c}"));
    }
    out.join(" ")
}

fn textures_and_dissolve<T: Real>(file: &str, text: &str) {
    let mut maps = Vec::new();
    for e in read::<T>(text) {
        for t in e.textures {
            assert_eq!(Map::from_keyword(t.keyword), Some(t.map), "{file}");
            maps.push((file, t.line, t.keyword, t.file, written(&t.options)));
        }
        let listed = DISSOLVE
            .iter()
            .find(|&&(f, name, _)| f == file && name == e.name)
            .map(|&(_, _, d)| T::from_f64(d));
        assert_eq!(e.dissolve, listed, "{file}: {}", e.name);
        let emits = EMISSION
            .iter()
            .find(|&&(f, name, _)| f == file && name == e.name)
            .map_or([0.0; 3], |&(_, _, k)| k.map(|x| T::from_f64(x).to_f64()));
        assert_eq!(
            e.material.emission().0.map(Real::to_f64),
            emits,
            "{file}: {}",
            e.name
        );
    }
    let listed: Vec<_> = TEXTURES
        .iter()
        .filter(|t| t.0 == file)
        .map(|&(f, l, k, name, o)| (f, l, k, name, o.to_owned()))
        .collect();
    assert_eq!(maps, listed, "{file}");
}

/// Every texture statement of every real file — map, line, file name (spaces kept), every
/// option — and every `d`/`Tr` and `Ke`, in f32 and f64, as the transcription has them.
#[test]
fn every_texture_statement_reads_as_transcribed() {
    for (file, text) in files() {
        textures_and_dissolve::<f32>(&file, &text);
        textures_and_dissolve::<f64>(&file, &text);
    }
}

/// tobj keeps a texture statement's arguments as the map's name (options included) and the
/// last statement of each kind; phong's `args` is that text for the same statement, and the
/// dissolve is tobj's `d`.
#[test]
fn textures_agree_with_tobj() {
    for (file, text) in files() {
        let (theirs, _) = tobj::load_mtl_buf(&mut text.as_bytes()).unwrap();
        for (o, t) in read::<f32>(&text).iter().zip(&theirs) {
            let last = |map: Map, keywords: &[&str]| {
                o.textures
                    .filter(|x| x.map == map && keywords.contains(&x.keyword))
                    .last()
                    .map(|x| x.args.to_owned())
            };
            let at = format!("{file}: {}", o.name);
            assert_eq!(last(Map::Ambient, &["map_Ka"]), t.ambient_texture, "{at}");
            assert_eq!(last(Map::Diffuse, &["map_Kd"]), t.diffuse_texture, "{at}");
            assert_eq!(last(Map::Specular, &["map_Ks"]), t.specular_texture, "{at}");
            let ns = ["map_Ns", "map_ns", "map_NS"];
            assert_eq!(last(Map::Shininess, &ns), t.shininess_texture, "{at}");
            let bump = ["map_Bump", "map_bump", "bump"];
            assert_eq!(last(Map::Bump, &bump), t.normal_texture, "{at}");
            assert_eq!(last(Map::Dissolve, &["map_d"]), t.dissolve_texture, "{at}");
            // tobj reads `d` only; where a block has `d`, both report it.
            if t.dissolve.is_some() {
                assert_eq!(o.dissolve, t.dissolve, "{at}");
            }
        }
    }
}

/// What real exporters write that the 25 files do not show: Blender's `Ns 0` with a non-zero
/// `Ks`, inline comments, tabs and blank lines of spaces, values above 1, `illum 0`, `1`, `3`,
/// one-value colours.
#[test]
fn exporter_habits() {
    let text = "# Blender MTL File: 'None'\n# Material Count: 2\n\nnewmtl Material.001\nNs 0.000000\nKa 1.000000 1.000000 1.000000\nKd 0.800000 0.800000 0.800000\nKs 0.500000 0.500000 0.500000\nKe 0.000000 0.000000 0.000000\nNi 1.450000\nd 1.000000\nillum 2\n   \n\tnewmtl glass # a comment\n\tKd 0.1 # grey\n\tKs 2.5 2.5 2.5\n\tillum 4\n\nnewmtl flat\nKa 0.2\nKd 0.7 0.1 0.1\nKs 1 1 1\nillum 1\n";
    let e = read::<f32>(text);
    assert_eq!(e.len(), 3);
    let blender = &e[0];
    assert_eq!(blender.name, "Material.001");
    assert_eq!(
        blender.material.shininess(),
        0.0,
        "Ns 0 is ν = 0: a flat specular term"
    );
    assert_eq!(blender.material.specular().0, [0.5; 3]);
    assert_eq!(blender.ignored.statements, 1); // Ni (Ke 0 0 0 is read: no emission)
    assert!(blender.material.emission().is_zero());
    assert_eq!(blender.dissolve, Some(1.0));
    // With ν = 0 the specular term is R_w·I wherever the light is in front, whatever the eye.
    let light = [phong::Light::directional(phong::Vec3::Z, phong::Spectrum::splat(1.0)).unwrap()];
    let scene = phong::Scene::new(phong::Spectrum::ZERO, &light).unwrap();
    let away = phong::Vec3::new(1.0, 0.0, 0.01);
    let out = scene.shade(&blender.material, phong::Vec3::ZERO, phong::Vec3::Z, away);
    assert_eq!(out.0, [0.8 + 0.5; 3]);
    let glass = &e[1];
    assert_eq!((glass.name, glass.line), ("glass", 14));
    assert_eq!(glass.material.diffuse().0, [0.1; 3]);
    assert_eq!(
        glass.material.specular().0,
        [2.5; 3],
        "values above 1 are kept"
    );
    assert!(glass.ignored.illum_extras);
    let flat = &e[2];
    assert_eq!(flat.material.ambient().0, [0.2; 3]);
    assert!(
        flat.material.specular().is_zero(),
        "illum 1: no specular term"
    );
}

/// The first error of `text` read as `T`.
fn first_error<T: Real>(text: &str) -> phong::mtl::MtlError<'_> {
    Materials::<T>::new(text)
        .find_map(Result::err)
        .expect("an error")
}

/// A rejected value stands at its own statement, quoted, with the word as written — in f32
/// and f64 alike (the issue: `Ns -5`, `Kd -0.5 0 0`, `Kd 1e400 0 0`, `Kd nan 0 0` pointed at
/// the `newmtl` line).
#[test]
fn a_rejected_value_stands_at_its_statement() {
    use phong::{Field, Problem, mtl::MtlProblem};
    let cases = [
        (
            "Ns -5",
            "-5",
            Field::MaterialShininess,
            None,
            Problem::Negative,
        ),
        (
            "Kd -0.5 0 0",
            "-0.5",
            Field::MaterialDiffuse,
            Some(0),
            Problem::Negative,
        ),
        (
            "Kd 0 1e400 0",
            "1e400",
            Field::MaterialDiffuse,
            Some(1),
            Problem::NotFinite,
        ),
        (
            "Ks 0 0 nan",
            "nan",
            Field::MaterialSpecular,
            Some(2),
            Problem::NotFinite,
        ),
        (
            "Ka -inf",
            "-inf",
            Field::MaterialAmbient,
            Some(0),
            Problem::NotFinite,
        ),
        (
            "Kd -1e-50 0 0",
            "-1e-50",
            Field::MaterialDiffuse,
            Some(0),
            Problem::Negative,
        ),
    ];
    for (statement, word, field, index, problem) in cases {
        let text = format!("newmtl a\nKa 0.1 0.1 0.1\n  {statement}  # here\nillum 2\n");
        for e in [first_error::<f32>(&text), first_error::<f64>(&text)] {
            assert_eq!(
                (e.line, e.statement, e.value),
                (3, statement, Some(word)),
                "{e}"
            );
            let MtlProblem::Invalid(inner) = e.problem else {
                panic!("{e}")
            };
            assert_eq!(
                (inner.field(), inner.index(), inner.problem()),
                (field, index, problem),
                "{e}"
            );
            let shown = e.to_string();
            assert!(
                shown.starts_with(&format!("line 3 (`{statement}`), `{word}`: the material's")),
                "{shown}"
            );
        }
    }
}

/// Values are checked as written (decision 11): `Ns 1e300` is 1e300 above the limit in f32
/// (it used to say "ν is inf"); `Kd -1e-50` is negative in f32 too (it used to read as 0).
#[test]
fn values_are_checked_as_written_in_both_types() {
    let text = "newmtl a\nNs 1e300\n";
    let [e32, e64] = [
        first_error::<f32>(text).to_string(),
        first_error::<f64>(text).to_string(),
    ];
    assert_eq!(
        e32,
        "line 2 (`Ns 1e300`), `1e300`: the material's shininess ν is 1e300, but it must be at most 4.611686e18"
    );
    assert!(e64.starts_with("line 2 (`Ns 1e300`), `1e300`: the material's shininess ν is 1e300, but it must be at most 3.3"), "{e64}");
    // A tiny positive value rounds to 0 in f32: valid in both.
    let tiny = read::<f32>("newmtl a\nKd 1e-50 0 0\n");
    assert_eq!(tiny[0].material.diffuse().0, [0.0; 3]);
    assert_eq!(
        read::<f64>("newmtl a\nKd 1e-50 0 0\n")[0]
            .material
            .diffuse()
            .0,
        [1e-50, 0.0, 0.0]
    );
}

/// The same file with a byte-order mark, with CR LF, lone CR or mixed line ends, and with
/// Unicode whitespace (no-break space, ideographic space, em space) in place of the ASCII
/// separators: the same blocks with the same values and line numbers (decision 13). Over every
/// real file of `tests/data/mtl/`.
#[test]
fn real_world_text_reads_as_written() {
    type Edit = fn(&str) -> String;
    let edits: [(&str, Edit); 6] = [
        ("a byte-order mark", |t| format!("\u{feff}{t}")),
        ("CR LF", |t| t.replace('\n', "\r\n")),
        ("lone CR", |t| t.replace('\n', "\r")),
        // A lone CR is never followed by an LF here (that would be one CR LF).
        ("mixed line ends", |t| {
            let mut out = String::new();
            for (i, line) in t.split('\n').enumerate() {
                if i > 0 {
                    out.push_str(["\n", "\r", "\r\n"][i % 3]);
                }
                out.push_str(line);
            }
            out
        }),
        ("no-break spaces", |t| {
            t.replace(' ', "\u{a0}").replace('\t', "\u{3000}")
        }),
        ("a BOM, CR and em spaces", |t| {
            format!("\u{feff}{}", t.replace('\n', "\r").replace(' ', "\u{2003}"))
        }),
    ];
    let files = files();
    for (file, text) in &files {
        let want = read::<f32>(text);
        for (what, edit) in edits {
            let edited = edit(text);
            let got = read::<f32>(&edited);
            assert_eq!(got.len(), want.len(), "{file} with {what}");
            for (g, w) in got.iter().zip(&want) {
                let same = (g.line, g.material, g.illum, g.ignored)
                    == (w.line, w.material, w.illum, w.ignored);
                // Names keep inner separators as written (a name may contain spaces).
                let name = g.name.replace(['\u{a0}', '\u{2003}', '\u{3000}'], " ");
                assert!(
                    same && name == w.name.replace('\t', " "),
                    "{file} with {what}: {g:?} vs {w:?}"
                );
            }
        }
    }
    // Line numbers count a lone CR as a line end: the error stands on line 3.
    let e = first_error::<f32>("newmtl a\rKd 1 1 1\rKs x\r");
    assert_eq!((e.line, e.statement), (3, "Ks x"));
    // tobj splits words on Unicode whitespace too: a no-break space after Kd is a separator
    // (the issue: it made the statement unknown and the colour silently 0).
    let nbsp = "newmtl a\nKd\u{a0}0.5 0.25 0.125\n";
    let (theirs, _) = tobj::load_mtl_buf(&mut nbsp.as_bytes()).unwrap();
    assert_eq!(theirs[0].diffuse, Some([0.5, 0.25, 0.125]));
    let ours = read::<f32>(nbsp);
    assert_eq!(
        (ours[0].material.diffuse().0, ours[0].ignored.statements),
        ([0.5, 0.25, 0.125], 0)
    );
}

/// A texture statement that is not understood is an error at its line that names the option
/// and the word at fault.
#[test]
fn texture_errors_name_the_line_and_the_option() {
    use phong::mtl::{MtlProblem, TextureOption as O};
    #[rustfmt::skip]
    let cases: [(&str, MtlProblem, Option<&str>); 12] = [
        ("map_Kd -clamp maybe x.png", MtlProblem::TextureOption(O::Clamp), Some("maybe")),
        ("map_Kd -s x.png", MtlProblem::TextureOption(O::Scale), Some("x.png")),
        ("map_Kd -bm", MtlProblem::TextureOption(O::BumpMultiplier), None),
        ("map_Kd -clmap on x.png", MtlProblem::UnknownTextureOption, Some("-clmap")),
        ("map_Kd -clamp on", MtlProblem::MissingTextureFile, None),
        ("map_Kd", MtlProblem::MissingTextureFile, None),
        ("map_Ks -texres 0 a.png", MtlProblem::TextureOption(O::Resolution), Some("0")),
        ("bump -imfchan q a.png", MtlProblem::TextureOption(O::Channel), Some("q")),
        ("refl -type cube a.png", MtlProblem::TextureOption(O::Projection), Some("cube")),
        ("map_Kd -boost -1 a.png", MtlProblem::TextureOption(O::Boost), Some("-1")),
        ("map_Kd -mm nan a.png", MtlProblem::TextureOption(O::Range), Some("nan")),
        ("d 1.5", MtlProblem::BadDissolve, Some("1.5")),
    ];
    for (statement, problem, value) in cases {
        let text = format!("newmtl a\nKd 1 1 1\n{statement}\n");
        let e = first_error::<f64>(&text);
        assert_eq!(
            (e.line, e.statement, e.problem, e.value),
            (3, statement, problem, value)
        );
    }
    let e = first_error::<f32>("newmtl a\nmap_Kd -clamp maybe x.png\n");
    assert_eq!(
        e.to_string(),
        "line 2 (`map_Kd -clamp maybe x.png`), `maybe`: -clamp takes on or off"
    );
    // Finite as written but not in f32: refused in f32 only.
    let text = "newmtl a\nmap_Kd -o 1e39 a.png\n";
    assert_eq!(
        first_error::<f32>(text).problem,
        MtlProblem::TextureOption(O::Offset)
    );
    assert!(Materials::<f64>::new(text).next().unwrap().is_ok());
    // The same for options after the name, and for a second component: f32 and f64 split the
    // statement alike (a fuzzer finding: f32 had read `a.png -o 1e39` as the name).
    for text in [
        "newmtl a\nmap_Kd a.png -o 1e39\n",
        "newmtl a\nmap_Kd -o 1 1e39 a.png\n",
    ] {
        assert_eq!(first_error::<f32>(text).value, Some("1e39"), "{text}");
        let e = read::<f64>(text);
        let mut maps = e[0].textures;
        assert_eq!(maps.next().unwrap().file, "a.png", "{text}");
    }
}

/// What the real files do not show: negative offsets, `-halo`, `Tr` alone, unknown `map_*`
/// keywords, a name with a word that looks like an option, and the iterator ending at its block.
#[test]
fn texture_statements_as_exporters_write_them() {
    let text = "newmtl a\nmap_Kd -o 0.5 -0.25 -blendu off my file.png\nd -halo 0.5\nmap_Kn x.png\n\
                map_Ks a -s b.png\nnewmtl b\nTr 0.25\nmap_Kd b.png\n";
    let e = read::<f32>(text);
    let mut a = e[0].textures;
    let kd = a.next().unwrap();
    assert_eq!(
        (kd.file, kd.options.offset, kd.options.blend_u),
        ("my file.png", [0.5, -0.25, 0.0], false)
    );
    let ks = a.next().unwrap();
    assert_eq!(
        ks.file, "a -s b.png",
        "-s b.png is no option: part of the name"
    );
    assert!(
        a.next().is_none(),
        "the next block's map is not this block's"
    );
    assert_eq!((e[0].dissolve, e[0].ignored.textures), (Some(0.5), 1));
    assert_eq!(e[1].dissolve, Some(0.75), "Tr alone: 1 − Tr");
    assert_eq!(e[1].textures.map(|t| t.file).collect::<Vec<_>>(), ["b.png"]);
}
