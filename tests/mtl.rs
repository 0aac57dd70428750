//! The MTL reader on the 24 real files of `tests/data/mtl/` (tinyobjloader's regression
//! models, MIT licence beside them): every block's every value, in f32 and f64, against a
//! transcription of the files and against tobj's own reader.

use phong::Real;
use phong::mtl::{Entry, Materials};

/// (name, newmtl line, Ka, Kd, Ks, Ns as written, illum, textures, other statements).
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
    assert_eq!(blender.ignored.statements, 3); // Ke, Ni, d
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
