/// Every block of every file, transcribed by hand-checked rules (the module's table):
/// (file, [(name, newmtl line, Ka, Kd, Ks, Ns as written, illum, unknown `map_*` statements,
/// other statements)]); `d` and `Tr` are read (`DISSOLVE`), the maps of `phong::mtl::Map` too
/// (`TEXTURES`).
#[rustfmt::skip]
const FILES: &[(&str, &[Block])] = &[
    ("colorspace-issue-184.mtl", &[
        ("default", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 1),
    ]),
    ("cornell_box.mtl", &[
        ("white", 1, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("red", 6, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("green", 11, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("blue", 16, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("light", 21, [20.0, 20.0, 20.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("cube.mtl", &[
        ("white", 1, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("red", 6, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("green", 11, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("blue", 16, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("light", 21, [20.0, 20.0, 20.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("invalid-face-definition.mtl", &[
        ("white", 1, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("red", 6, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("green", 11, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("blue", 16, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("light", 21, [20.0, 20.0, 20.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("issue-138.mtl", &[
        ("test1", 1, [0.0, 0.0, 0.0], [0.5, 0.2, 0.2], [0.0, 0.0, 0.0], Some(10.0), Some(2), 0, 2),
        ("test2", 13, [0.0, 0.0, 0.0], [0.2, 0.5, 0.2], [0.0, 0.0, 0.0], Some(10.0), Some(2), 0, 2),
    ]),
    ("issue-140-zero-face-idx.mtl", &[
        ("main", 1, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("issue-162-smoothing-group.mtl", &[
        ("test1", 1, [0.0, 0.0, 0.0], [0.5, 0.2, 0.2], [0.0, 0.0, 0.0], Some(10.0), Some(2), 0, 2),
        ("test2", 13, [0.0, 0.0, 0.0], [0.2, 0.5, 0.2], [0.0, 0.0, 0.0], Some(10.0), Some(2), 0, 2),
    ]),
    ("issue-235.mtl", &[
        ("None", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("None1", 6, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("issue-246-usemtl-whitespace.mtl", &[
        ("1", 1, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("issue-248-texres-texopt.mtl", &[
        ("white", 1, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("red", 7, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("green", 12, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("blue", 17, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("light", 22, [20.0, 20.0, 20.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("issue-92.mtl", &[
        ("default", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("issue-95-2.mtl", &[
        ("default", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 1),
    ]),
    ("issue-95.mtl", &[
        ("default", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 1),
    ]),
    ("map-bump.mtl", &[
        ("Material.001", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("Material.003", 7, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("mtl filename with whitespace issue46.mtl", &[
        ("green", 1, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("mtllib-multiple-files-issue-112.mtl", &[
        ("default", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("norm-texopt.mtl", &[
        ("default", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 1),
    ]),
    ("pbr-mat-ext.mtl", &[
        ("pbr", 2, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 7),
    ]),
    ("refl.mtl", &[
        ("white", 1, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("red", 7, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("green", 12, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("blue", 17, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("light", 22, [20.0, 20.0, 20.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("smoothing-normal.mtl", &[
        ("white", 1, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("red", 6, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("green", 11, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("blue", 16, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("light", 21, [20.0, 20.0, 20.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("texture-filename-with-whitespace.mtl", &[
        ("white", 1, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("red", 8, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("green", 15, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("blue", 20, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("light", 25, [20.0, 20.0, 20.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("texture-options-issue-85.mtl", &[
        ("default", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 1),
        ("bm2", 12, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 1),
        ("bm3", 24, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 1),
    ]),
    ("tr-and-d-issue-43.mtl", &[
        ("Material.001", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("Material.002", 8, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
    ("usemtl-issue-68.mtl", &[
        ("Material.001", 1, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], None, None, 0, 0),
        ("Material.003", 6, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0], None, None, 0, 0),
    ]),
];

/// Every texture statement of every file, transcribed by hand from the files: (file, line,
/// keyword, file name, the options that differ from the format's defaults, written in the
/// order -blendu -blendv -cc -clamp -bm -boost -mm -o -s -t -texres -imfchan -type
/// -colorspace, each vector option with all its components).
#[rustfmt::skip]
const TEXTURES: &[(&str, usize, &str, &str, &str)] = &[
    ("colorspace-issue-184.mtl", 6, "map_Kd", "diffuse.jpg", "-o 0.1 0 0 -colorspace sRGB"),
    ("colorspace-issue-184.mtl", 7, "map_Ks", "specular.jpg", "-s 0.1 0.2 1"),
    ("colorspace-issue-184.mtl", 8, "map_bump", "bumpmap.jpg", "-bm 3 -colorspace linear"),
    ("issue-248-texres-texopt.mtl", 5, "map_Kd", "input.jpg", "-texres 512"),
    ("issue-92.mtl", 5, "map_Kd", "tmp.png", ""),
    ("map-bump.mtl", 5, "map_Bump", "bump.jpg", ""),
    ("mtllib-multiple-files-issue-112.mtl", 5, "map_Kd", "tmp.png", ""),
    ("norm-texopt.mtl", 6, "norm", "normalmap.jpg", "-bm 3"),
    ("pbr-mat-ext.mtl", 14, "map_Pr", "roughness.tex", ""),
    ("pbr-mat-ext.mtl", 15, "map_Pm", "metallic.tex", ""),
    ("pbr-mat-ext.mtl", 16, "map_Ps", "sheen.tex", ""),
    ("pbr-mat-ext.mtl", 17, "map_Ke", "emissive.tex", ""),
    ("pbr-mat-ext.mtl", 18, "norm", "normalmap.tex", ""),
    ("refl.mtl", 5, "refl", "reflection.tga", ""),
    ("texture-filename-with-whitespace.mtl", 6, "map_Kd", "texture 01.png", ""),
    ("texture-filename-with-whitespace.mtl", 13, "bump", "bump 01.png", "-bm 2"),
    ("texture-options-issue-85.mtl", 6, "map_Ka", "ambient.jpg", "-clamp on"),
    ("texture-options-issue-85.mtl", 7, "map_Kd", "diffuse.jpg", "-o 0.1 0 0"),
    ("texture-options-issue-85.mtl", 8, "map_Ks", "specular.jpg", "-s 0.1 0.2 1"),
    ("texture-options-issue-85.mtl", 9, "map_Ns", "specular_highlight.jpg", "-t 0.1 0.2 0.3"),
    ("texture-options-issue-85.mtl", 10, "map_bump", "bumpmap.jpg", "-bm 3"),
    ("texture-options-issue-85.mtl", 18, "map_Kd", "diffuse.jpg", ""),
    ("texture-options-issue-85.mtl", 19, "map_Ks", "specular.jpg", "-blendv off"),
    ("texture-options-issue-85.mtl", 20, "map_Ns", "specular_highlight.jpg", "-mm 0.1 0.3"),
    // The file's own comment says "-bm after filename": options after the name are read.
    ("texture-options-issue-85.mtl", 22, "map_bump", "bumpmap2.jpg", "-bm 1.5 -imfchan r"),
    ("texture-options-issue-85.mtl", 30, "map_Kd", "diffuse.jpg", "-type sphere"),
    ("texture-options-issue-85.mtl", 31, "map_Ks", "specular.jpg", "-type cube_top"),
    ("texture-options-issue-85.mtl", 32, "map_Ns", "specular_highlight.jpg", "-type cube_bottom"),
    ("texture-options-issue-85.mtl", 33, "map_Ka", "ambient.jpg", "-type cube_left"),
    ("texture-options-issue-85.mtl", 34, "map_d", "alpha.jpg", "-type cube_right"),
    ("texture-options-issue-85.mtl", 35, "map_bump", "bump.jpg", "-type cube_front"),
    ("texture-options-issue-85.mtl", 36, "disp", "displacement.jpg", "-type cube_back"),
];

/// Every block with `d` or `Tr`, transcribed by hand: (file, block, dissolve). `d` wins over
/// `Tr` in either order (tinyobjloader's rule for its issue 43).
#[rustfmt::skip]
const DISSOLVE: &[(&str, &str, f64)] = &[
    ("issue-138.mtl", "test1", 1.0),
    ("issue-138.mtl", "test2", 1.0),
    ("issue-162-smoothing-group.mtl", "test1", 1.0),
    ("issue-162-smoothing-group.mtl", "test2", 1.0),
    ("tr-and-d-issue-43.mtl", "Material.001", 0.75),
    ("tr-and-d-issue-43.mtl", "Material.002", 0.75),
];

/// Every `Ke` statement of the files: (file, block, `E`); every other block emits nothing.
const EMISSION: &[(&str, &str, [f64; 3])] = &[
    ("issue-138.mtl", "test1", [0.0, 0.0, 0.0]),
    ("issue-138.mtl", "test2", [0.0, 0.0, 0.0]),
    ("issue-162-smoothing-group.mtl", "test1", [0.0, 0.0, 0.0]),
    ("issue-162-smoothing-group.mtl", "test2", [0.0, 0.0, 0.0]),
    ("pbr-mat-ext.mtl", "pbr", [0.1, 0.1, 0.1]),
];
