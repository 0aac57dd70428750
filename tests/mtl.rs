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
