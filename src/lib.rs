//! # phong — the classic illumination model as `no_std` shading math
//!
//! The lecture section 7.2 "Modellierung optischer Effekte" (ambient light, Lambert's diffuse
//! reflection, Phong's angle-dependent reflection around the mirror direction, distance
//! attenuation) as generic vector types and pure functions, composed into an evaluator that
//! runs only the terms a scene calls for. For renderers (any band count, `f32` or `f64`, no
//! allocation), for firmware shading LEDs (no `std`, no FPU needed), and for test suites that
//! use it as a reference (every clamp and degenerate case specified, errors documented).
//!
//! Per wavelength band (Remark 7.6), at a surface point `P`:
//!
//! ```text
//! I(P) = E + I_a·R_a + Σ_l f_l(P) · I_l · ( R_d·max(0, n·r_l) + R_w·S_l )
//!
//! (with OpenGL's colours apart, decision 20: f_l·(a_l·R_a + d_l·R_d·max(0, n·r_l) + s_l·R_w·S_l))
//!
//! S_l  = clamp(v·s_l, 0, 1)^ν  if n·r_l > 0, else 0         s_l = 2(n·r_l)n − r_l
//! f_l  = min(1/(c0 + c1·d + c2·d²), 1)  (lecture) or  1/(c0 + c1·d + c2·d²)  (OpenGL)
//! ```
//!
//! | lecture | meaning | here |
//! | --- | --- | --- |
//! | `P` | surface point | `point` |
//! | `n_P` | unit surface normal | `normal` (any length; normalised by the evaluator) |
//! | `r_l` | unit vector from `P` towards light `l` | `to_light` |
//! | `v` | unit vector from `P` towards the eye | `to_eye` (the evaluator takes the eye's position, or a [`Viewer`]: decision 19) |
//! | `s_l` | mirror direction | [`mirror`]`(normal, to_light)` |
//! | `I_a`, `I_l` | ambient and light intensities | [`Scene::ambient`], [`Light::intensity`] |
//! | — | OpenGL's `a_cl`, `d_cl`, `s_cl` per light (not in the lecture: [decision 20](#decisions-where-the-lecture-is-silent); `0`, `I_l`, `I_l` unless set) | [`Light::with_colors`] |
//! | `R_{k,a}`, `R_{k,d}`, `R_{k,w}` | reflection coefficients | [`Material::ambient`], [`Material::diffuse`], [`Material::specular`] |
//! | `ν_k` | specular exponent | [`Material::shininess`] |
//! | — | the material's emission `E` (not in the lecture: [decision 15](#decisions-where-the-lecture-is-silent); 0 unless set) | [`Material::emission`] |
//! | `d_l`, `c_{l,i}` | light distance, attenuation coefficients | [`Attenuation`] |
//! | `f_l(P)` | attenuation factor | [`attenuation`], [`Attenuation::factor`] |
//!
//! ```
//! use phong::{Attenuation, Light, Material, Scene, Spectrum, Vec3};
//!
//! let lights = [
//!     Light::point(Vec3::new(2.0_f32, 2.0, 2.0), Spectrum::from([1.0, 1.0, 0.9]),
//!                  Attenuation::clamped(1.0, 0.1, 0.01)?)?,
//!     Light::directional(Vec3::new(-1.0, 1.0, 0.5), Spectrum::splat(0.3))?,
//! ];
//! let scene = Scene::new(Spectrum::splat(0.1), &lights)?;
//! let red_plastic = Material::new(Spectrum::from([0.2, 0.0, 0.0]), Spectrum::from([0.8, 0.1, 0.1]),
//!                                 Spectrum::splat(0.5), 40.0)?;
//! let rgb = scene.shade(&red_plastic, Vec3::ZERO, Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 1.0, 5.0));
//! assert!(rgb[0] > rgb[1] && rgb[1] > 0.0);
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! ## Renderers: shade a buffer
//!
//! [`Scene::shader`] binds a material once; [`Shader::shade_batch`] shades a renderer's
//! buffers (a G-buffer's positions and normals) through a kernel that the compiler vectorises,
//! with exactly the bits of [`Shader::shade`] per point — for every knob, band count and
//! scalar:
//!
//! ```
//! use phong::{Light, Material, Rgb, Scene, Spectrum, Vec3};
//! let lights = [Light::directional(Vec3::new(1.0_f32, 2.0, 2.0), Rgb::splat(1.0))?];
//! let scene = Scene::new(Rgb::splat(0.05), &lights)?;
//! let m = Material::new(Rgb::splat(0.3), Rgb::from([0.2, 0.6, 0.2]), Rgb::splat(0.4), 30.0)?;
//! let shader = scene.shader(&m);
//! let points = vec![Vec3::new(0.0, 0.0, 0.0); 300];
//! let normals: Vec<Vec3<f32>> = (0..300).map(|i| Vec3::new(i as f32 / 300.0, 0.0, 1.0)).collect();
//! let mut out = vec![Spectrum::ZERO; 300];
//! shader.shade_batch(&points, &normals, Vec3::new(0.0, 0.0, 5.0), &mut out)?;
//! assert_eq!(out[299], shader.shade(points[299], normals[299], Vec3::new(0.0, 0.0, 5.0)));
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! Where the coefficients vary per pixel (textured materials, a deferred renderer's material
//! channels), [`Shader::light_sums_batch`] gives the light that reaches each point instead —
//! [`LightSums`]: `A = I_a`, `D = Σ f_l·I_l·max(0, n̂·r̂_l)`, `S = Σ f_l·I_l·S_l` per band, with
//! the material's ν and lobe, at the same speed — and [`LightSums::apply_batch`] multiplies
//! them by each pixel's [`Coefficients`] (`E + R_a·A + R_d·D + R_w·S`): checked once with
//! [`Coefficients::new`], or trusted as decoded ([`Coefficients::trusted`]), with no
//! validation per pixel. Their error is in the precision table too.
//! A renderer that textures its surfaces as OpenGL does with `GL_SEPARATE_SPECULAR_COLOR`
//! takes the light as two parts instead ([`Shader::shade_separate_batch`], [`Separate`]):
//! the primary colour that the texture multiplies and the specular colour added after it
//! ([decision 21](#decisions-where-the-lecture-is-silent)).
//!
//! ## Decisions where the lecture is silent
//!
//! Numbered, so that the rest of these docs can cite them; each is also stated where it applies.
//!
//! 1. **Back faces**: both cosines are clamped at 0, and a light with `n·r_l ≤ 0` (behind or
//!    exactly grazing) gives no specular light either (as OpenGL does).
//! 2. **Rounding above one**: `v·s_l` (and Lambert's `n·r_l`) is clamped to at most 1 before use.
//! 3. **ν = 0**: `x⁰ = 1` for every `x`, including 0.
//! 4. **Directional lights** ([`Light::directional`]) have a fixed `r_l` and `f_l = 1`.
//! 5. **Degenerate geometry** contributes nothing to the terms that need it: a zero (or
//!    non-finite) normal gives no diffuse and no specular light; a light exactly at `P`
//!    nothing; an eye exactly at `P` no specular light. Non-finite geometry is degenerate in
//!    the same way, term by term: a non-finite eye removes the specular light (the diffuse
//!    light stays); a non-finite point removes every positional light (no direction to it)
//!    and the specular light, while a directional light still lights it diffusely (its
//!    direction needs no point). Never NaN.
//! 6. **Unnormalised input**: the evaluator normalises normals and directions itself, without
//!    overflow or underflow for every representable length ([`Vec3::normalize_and_length`],
//!    [`Vec3::direction_to`]). The term functions ([`lambert`], [`phong`], …) take unit
//!    vectors as a precondition, checked by `debug_assert!` within [`UNIT_TOLERANCE`].
//! 7. **Validation** happens once, in the constructors, which return [`Error`] naming the
//!    field, the band or component, the value and the [`Problem`]. Beyond the lecture: every value
//!    and every per-band sum of a scene's light is limited to [`value_limit`] (`√MAX/4`) so
//!    that no product can overflow, and OpenGL attenuation needs `c0 ≥ 1/value_limit` (not
//!    just `c0 > 0`) so that `1/c0` is finite and bounded.
//! 8. **Output** is not clamped: values above 1 are legal (high dynamic range); OpenGL's clamp
//!    is [`Spectrum::saturate`] (decision 18).
//! 9. **Guarantee**: for validated data and finite geometry, every band is finite, `≥ 0`,
//!    and at most `B = E + I_a·R_a + Σ_l f_l·I_l·(R_d + R_w)` (up to rounding; with
//!    [`FastInvSqrt`] up to its error, as its docs say); for a light with OpenGL's colours
//!    apart (decision 20) its share is `f_l·(a_l·R_a + I_l·R_d + s_l·R_w)`.
//! 10. **Fixed point** ([`fixed`]): the same model in integers for chips without an FPU, on
//!     validated ranges — points in Q8.24 with every coordinate below 64 in magnitude, ν an
//!     integer up to 65 535, every band's `E + I_a·R_a + Σ_l max(f_l)·I_l·(R_d + R_w)` at most 63,
//!     `c_i·max(f_l)` below 256 — so that no integer operation can overflow; outside them
//!     [`fixed::Shader::new`] refuses with an [`Error`]. Decisions 1–5 and 9 hold. A
//!     shader bound for a compile-time set (`fixed::Shader::<N, L, E>`) converts and checks
//!     only `E`'s terms: the sum is of those terms, and a light's range, cone or ambient part
//!     is looked at only where `E` has attenuation, cones or the lights' ambient term.
//! 11. **Numbers from files** ([`mtl`], `serde`) are checked as written, before they are
//!     rounded to `T`: `-1e-50` is a negative coefficient in f32 too (not the 0 it rounds to),
//!     `Ns 1e300` is "1e300, above the limit" in f32 (not "∞"), and a position that rounds to
//!     ±∞ in f32 is [`Problem::OutOfRange`]. An input is therefore invalid in f32 and f64
//!     alike, except a value between the two types' limits ([`value_limit`], `f32::MAX`),
//!     which only f64 can hold. Every error names the field (and in a file the statement or
//!     the key path) and the value.
//! 12. **A stored direction is kept**: [`Light::directional`] always normalises its
//!     `towards_light`; where a stored direction is read back — [`Light::from_source`],
//!     deserialisation — one that is already unit length (squared length within `4ε` of 1,
//!     as every result of [`Vec3::normalize`] is) is kept bit for bit instead of normalised
//!     again, which would move its last bits. So a light rebuilt from its own source is the
//!     same light, and a serialised light reads back exactly. A hand-written direction that
//!     close to unit length is used as written: its length may be off by `2ε`, where a
//!     normalised one is off by `1.5ε` at most and mostly less, which a sharp Blinn–Phong
//!     highlight can turn into
//!     a few ε more than the [`precision`] table's figures (measured: 21.6 ε where the f64
//!     evaluator row says 16 ε, for ν = 182).
//! 13. **Text as real tools write it** ([`mtl`]): a UTF-8 byte-order mark is skipped, `\n`,
//!     `\r\n` and a lone `\r` each end a line, and every Unicode whitespace character
//!     separates words (line ends as tinyobjloader's `safeGetline` reads them, words as tobj's
//!     `split_whitespace` does), so no statement is silently lost to an editor's habits.
//! 14. **Texture statements** ([`mtl::Texture`]): options come before the file name, which
//!     runs to the end of the line with its spaces (`map_Kd texture 01.png`, as tinyobjloader
//!     and tobj read it), except for a tail of the line that reads entirely as options
//!     (`map_bump bump.png -bm 1.5`: tinyobjloader keeps `bump.png -bm 1.5` as the name);
//!     `-o`, `-s`, `-t` take one to three numbers and `-mm` one or two, the rest keeping their
//!     defaults (the format's text), where tinyobjloader always takes three words and so loses
//!     the file of `map_Kd -o 0.1 diffuse.jpg`; a word starting with `-` before the name that
//!     is no option is an error (a misspelt option is not read as a file name); every number
//!     must be finite in `T`. `d` wins over `Tr` in either order (tinyobjloader's rule).
//! 15. **Emission** ([`Material::with_emission`]): a material may emit light `E` per band
//!     (OpenGL's `e_cm`, GL 2.1 §2.14.1; MTL's `Ke`), which the lecture does not have. It is
//!     added unchanged, once: not multiplied by any light, not attenuated, the same at every
//!     point, on a back face, with a zero or non-finite normal and for a non-finite point
//!     (decision 5 keeps it as it keeps the ambient part). It is its own term
//!     ([`Effects::emission`]): a material without it computes nothing for it, and with it
//!     the kernel adds `E + I_a·R_a`, summed once per binding (one rounding more than the
//!     product alone, within the precision table's figures, whose bound `B` includes `E`).
//!     A compile-time [`Terms`] set leaves it out unless its fifth flag is on ([`Full`] has
//!     it), so that a set written before emission existed keeps its meaning. The light sums
//!     do not contain it: [`LightSums::apply`] adds a point's own `E`
//!     ([`Coefficients::of`] takes the material's).
//! 16. **Spot lights** ([`Light::with_cone`], [`Cone`]): a light may have a cone, which the
//!     lecture does not have. Its spot factor ([`spot`]) for `c = −r̂_l·â` (`â` the cone's
//!     unit axis, from the light into the scene) multiplies the attenuation factor, so that
//!     `f_l(P) = att(d_l)·spot(c)` everywhere `f_l` appears, including the bound `B`. The cone
//!     is its own term ([`Effects::spot`]): a scene whose lights have no cone computes
//!     nothing for it (one branch per light), and a compile-time [`Terms`] set leaves it out
//!     (`spot = 1`) unless its sixth flag is on ([`Full`] has it); a set with it and without
//!     attenuation takes `f_l = spot(c)`, one without both ([`DiffuseSpecular`], …) `f_l = 1`.
//!     OpenGL's cone (GL 2.1 §2.14.1): `spot = c^e` where `c ≥ cos(cutoff)`,
//!     else 0 — the test is `≥` against `cos(cutoff)` rounded to `T` once at construction,
//!     `c⁰ = 1` even for `c = 0` (GL §2.1.1), exponent in `[0, 128]`, cutoff in `[0, 90]` or
//!     180; cutoff 180 is "no cone" (factor 1 whatever the exponent) and a light built with it
//!     has none; as in GL, a directional light may have a cone too, whose factor is then the
//!     same at every point. glTF's smooth cone (`KHR_lights_punctual`): `spot = t²`,
//!     `t = clamp((c − cos(outer))·scale, 0, 1)`, `scale = 1/max(0.001, cos(inner) − cos(outer))`
//!     (glTF's `c·scale + offset` with `offset = −cos(outer)·scale`, in the form that does not
//!     cancel at the edge), `scale` and `cos(outer)` rounded to `T` once;
//!     `0 ≤ inner < outer ≤ π/2` (π/2 rounded up to [`MAX_OUTER_ANGLE`]).
//!     The fixed-point path shades both cones in integer arithmetic (OpenGL's exponent must
//!     then be an integer, [`Problem::NotInteger`]; its error is stated on
//!     [`fixed::Shader::shade`]).
//! 17. **glTF's lights** ([`gltf`], [`Attenuation::with_range`]): a positional light may have
//!     a range `r > 0` (`KHR_lights_punctual`), which the lecture does not have. Its window
//!     `clamp(1 − (d/r)⁴, 0, 1)` ([`Attenuation::window`]) multiplies the attenuation factor,
//!     `f_l = att(d)·window(d)·spot(c)`, with either falloff. It is glTF's formula as its
//!     specification recommends it, not the squared window some engines use. The window is
//!     part of the attenuation term ([`Effects::attenuation`]: a light with a range
//!     attenuates; a set without attenuation ignores ranges); a light without a range
//!     computes nothing for it (one branch per light). A directional light has no range (glTF
//!     defines none for it). glTF's `1/d²` is unbounded at the light, which no validated scene
//!     may be (decision 10's bound on `Σ max(f_l)·I_l`): [`gltf::PunctualLight::light`] makes
//!     it `min(1/d², 1/near²)` with `near` = [`gltf::NEAR`], as the lecture's clamped inverse
//!     square with `c2 = 1/near²` and the intensity divided by `near²` (both exact, `near`
//!     being a power of two): glTF's value wherever `d ≥ near`, and that of `d = near` inside.
//!     The fixed-point path refuses a range by name ([`Field::AttenuationRange`],
//!     [`Problem::Unsupported`]).
//! 18. **OpenGL's semantics** (GL 2.1 §2.14.1) where they differ from the lecture's text, each
//!     as phong has it: `0⁰ = 1` (GL §2.1.1) for ν = 0, also where the highlight's cosine is
//!     `≤ 0` (decision 3: `clamp(v·s, 0, 1)⁰ = 1`, for Blinn–Phong `clamp(n·h, 0, 1)⁰ = 1`),
//!     so that an attenuated or spot light with ν = 0 adds `f·I·R_w` wherever it reaches the
//!     point from in front — not `(n·VP)^(n·VP)·R_w` as Mesa's fixed-function vertex program
//!     gives (its `LIT` takes the exponent from the replicated dot product); specular light
//!     only where `n·VP > 0` (decision 1); attenuation only for positional lights
//!     (decision 4); the cone test `c ≥ cos(cutoff)` (decision 16); GL's final clamp of the
//!     colour to `[0, 1]` only where the caller asks for it ([`Spectrum::saturate`]; decision
//!     8 keeps values above 1).
//! 19. **The viewer** ([`Viewer`]): every shading call takes the eye's position (a [`Vec3`], the
//!     lecture's viewer: `v = normalize(eye − P)`) or a [`Viewer`]: [`Viewer::Local`] is the
//!     same, [`Viewer::Infinite`]`(d)` a viewer at infinity in direction `d`, so that
//!     `v = normalize(d)` at every point — OpenGL's infinite viewer
//!     (`GL_LIGHT_MODEL_LOCAL_VIEWER` false, its default; `d = (0, 0, 1)` in eye coordinates,
//!     [`Viewer::GL_INFINITE`]). `d` is normalised once per call, not validated: a zero or
//!     non-finite `d` is a degenerate viewer as in decision 5 (no specular light). Only the
//!     specular term reads `v`, so nothing else changes; the kernel is compiled per viewer type,
//!     so a call with a position carries no code for a viewer at infinity. The error is that of
//!     a local viewer or less (`d` is normalised as given; `eye − P` is rounded first), and the
//!     tolerance and the double-double reference take the same `v`. The fixed-point path
//!     ([`fixed`]) keeps its eye's position (an LED strip's viewer is near).
//! 20. **A light's colours** ([`Light::with_colors`]): OpenGL gives each light an ambient, a
//!     diffuse and a specular intensity (`a_cl`, `d_cl`, `s_cl`; GL 2.1 §2.14.1), the lecture
//!     one `I_l`. A light may have all three: its diffuse term takes `d_cl` (which is then
//!     [`Light::intensity`]), its specular term `s_cl` ([`Light::specular_intensity`]), and it
//!     adds an ambient part `f_l(P)·a_cl·R_a` ([`Light::ambient_intensity`]) — attenuated and
//!     spotted as GL says, with no cosine: a light behind the surface, or grazing it, still
//!     gives it. The lecture's constructors make `a_cl = 0` and `d_cl = s_cl = I_l`, and such a
//!     light's result is the same bits as before colours existed. The lights' ambient parts
//!     are a term of their own ([`Effects::light_ambient`]): a binding whose lights have none
//!     (or whose `R_a` is 0) computes nothing for them (one branch per call), and with them a
//!     light without one costs one branch; a compile-time [`Terms`] set leaves them out unless
//!     its seventh flag is on ([`Full`] has it), so that a set written before them keeps its
//!     meaning and its code (a set with them and without attenuation or cones takes
//!     `f_l = 1` or `spot` for them, as for the other terms). They need no normal: a point with a zero or
//!     non-finite normal, which decision 5 gives no diffuse and no specular light, keeps the
//!     lights' ambient parts (GL's zero normal keeps them too); a light that has no direction
//!     at the point (a positional light at `P`, or seen from a non-finite point) gives none,
//!     as it gives no other term. The ambient parts are added after every light's other
//!     terms, `(a_l·R_a)·f_l` one light after another (one point and a batch alike, out of
//!     line: one copy per scalar and normaliser, which is what fits the Cortex-M0's flash),
//!     so a light's share alone and among others may differ in the last bits of the sum.
//!     The light sums take it into `A`
//!     ([`LightSums::ambient`] `= I_a + Σ f_l·a_cl`). [`Scene::new`] limits
//!     `I_a + Σ max(f_l)·(max(d_cl, s_cl) + a_cl)` per band (decision 7's sum, which is
//!     `Σ max(f_l)·I_l` for the lecture's lights). The fixed-point path binds `s_cl` into its
//!     products (no cost per point) and refuses an ambient part by name
//!     ([`Field::LightAmbient`], [`Problem::Unsupported`]).
//! 21. **OpenGL's separate specular colour** ([`Shader::shade_separate`], [`Separate`]):
//!     `GL_SEPARATE_SPECULAR_COLOR` gives a point's light as a primary colour (emission,
//!     ambient — the lights' ambient parts included — and diffuse light) and a secondary one
//!     (the specular light), which GL adds after texturing. phong gives the same two parts,
//!     from the same kernel and terms as [`Shader::shade`], the diffuse and the specular
//!     products summed apart (as the light sums sum them): so `primary + secondary` is not
//!     bit-identical to `shade`, which adds each light's two products before its total, and
//!     each part has its own rows in the precision table. GL's single-colour light model
//!     (`GL_SINGLE_COLOR`, its default) is [`Shader::shade`]. The parts are not clamped
//!     (decision 8); [`Separate::saturate`] clamps each, as GL does where its output is
//!     clamped. The fixed-point path has no separate colours (an LED has no texture to put
//!     between them).
//! 22. **OpenGL's parameters** ([`gl`]): `glLight*`, `glMaterial*` and `glLightModel*`
//!     values with GL's defaults map onto lights with OpenGL's colours (decision 20), a
//!     Blinn–Phong material with emission, the scene's `I_a` and a viewer (decision 19), and
//!     the single or separate colours (decision 21), each checked against GL's range and
//!     named by its GL parameter in an error. Where phong's range is narrower than GL's it
//!     says so by name: colours must be `≥ 0` (GL takes any float), and a positional light's
//!     `GL_CONSTANT_ATTENUATION` at least `1/value_limit` (GL's factor is unbounded at the
//!     light with `k_0 = 0`). Alpha is not shaded (GL's lit alpha is the material's diffuse
//!     alpha); positions, directions and normals are in eye coordinates, the normal
//!     normalised as under `GL_NORMALIZE`; `GL_LIGHT_MODEL_TWO_SIDE` is decision 23.
//! 23. **Two-sided lighting** ([`Scene::two_sided`], [`TwoSided`], [`Side`]): OpenGL's
//!     `GL_LIGHT_MODEL_TWO_SIDE` shades a back face with the back material and `−n`. phong
//!     binds a front and a back material to one scene; the caller says which side it sees
//!     ([`Side`], as its rasteriser decides the facing: phong does not guess it from `n` and
//!     the eye), and a back face is exactly the back material's [`Shader`] with the negated
//!     normal (negation is exact, so every figure, bound and tolerance of that shader holds;
//!     a batch negates each normal as it reads it, copying nothing). Without two-sided
//!     lighting GL lights a back face with the front material and `n`
//!     ([`gl::LightModel::shade_sided`]). A scene of front faces only binds one [`Shader`] and
//!     runs nothing of this; the fixed-point path has no back material (an LED has one side).
//!
//! Also decided here: the model does not test `n·v` (an eye behind the surface still sees the
//! specular lobe wherever `v·s_l > 0`; visibility is the renderer's business), and
//! non-finite geometry is treated as degenerate ([decision 5](#decisions-where-the-lecture-is-silent)), so `shade` is total.
//!
//! ## Only the effects a scene calls for
//!
//! [`Scene::effects`] settles from the data which terms can be non-zero (no specular
//! coefficient: no eye vector, no mirror direction, no power; no emitting positional light
//! with a non-trivial [`Attenuation`]: no distance polynomial, and no range window unless a
//! light has a range; no light term at all: ambient only). [`Scene::shade`] and [`Shader`] run a kernel compiled for exactly that set
//! ([`FromData`]); [`Shader::effects`] takes the set as a type instead ([`AmbientOnly`],
//! [`DiffuseOnly`], [`DiffuseSpecular`], [`Full`], or any [`Terms`]) so that unused terms never
//! reach a firmware binary. Results are bit-identical to evaluating every term.
//!
//! ## Accuracy
//!
//! Every term function and the evaluator have a measured, enforced error bound in f32 and f64
//! against a double-double reference: see [`precision`]. In short, for well-posed scenes the
//! evaluator is within 32 ε (f32) and 16 ε (f64) of the exact model, per band, relative to
//! [decision 9](#decisions-where-the-lecture-is-silent)'s bound B. The highlight uses a cancellation-free form of `1 − cos` by default
//! ([`Highlight::Stable`]), so its error grows like `√ν·ε`, not `ν·ε`; the textbook form is
//! available as [`Naive`] and [`Powf`].
//!
//! ## Choosing accuracy and speed
//!
//! Costs are types the user picks, each with its measured error in [`precision`] and its time
//! in the repository's `BENCHMARKS.md`:
//!
//! - the power `t^ν` ([`Power`]): [`FastPow`] (the default: the crate's own logarithm and
//!   `2^y` on the stable `1 − cos`, in f32 arithmetic for f32, below one ε), [`Exact`] (the
//!   same formed in f64 for f32 and rounded once: half an ulp), [`IntegerPower`] (repeated
//!   squaring), [`Table`] (lookup with linear interpolation), [`Schlick`] (rational
//!   approximation), [`Powf`] (libm `powf`);
//! - the highlight formula ([`Highlight`]): stable by default, [`Naive`] on request;
//! - the normalisation ([`Normalizer`]): [`ExactSqrt`] (the default: a correctly rounded
//!   division per component), [`Reciprocal`] (one division per vector, then products: on a
//!   chip without a divider a little faster, half an ulp less accurate) or [`FastInvSqrt`]
//!   (no division, no square root);
//! - the scalar: `f32` or `f64`; the effect set ([`Shader::effects`]); and one point at a
//!   time ([`Shader::shade`]) or a buffer ([`Shader::shade_batch`], vectorised).
//!
//! Each is a builder method of [`Shader`] that changes one type parameter, in any order.
//!
//! **Which to pick.** The defaults are chosen for speed within the precision table's evaluator
//! rows, which they meet as the most accurate knobs do: a renderer, a game or firmware keeps
//! them. [`Shader::reference`] is the **reference grade** ([`Exact`] and [`ExactSqrt`], the
//! [`Reference`] shader): the tightest figure of every intermediate (the power within half an
//! ulp, every unit vector within 1.5 ε), for test suites that compare other implementations
//! with phong; in f32 it costs about a quarter more time in a batch and about the same per
//! call (`BENCHMARKS.md` in the repository has the figures per path). The faster knobs
//! ([`IntegerPower`], [`Table`], [`Schlick`], [`FastInvSqrt`]) give up stated accuracy for
//! speed on some paths and not on others: the benchmarks mark, per path (per call, a plain
//! loop, [`Shader::shade_batch`], the firmware chips), which knobs no other beats on both.
//!
//! ```
//! use phong::{FastInvSqrt, Light, Material, Rgb, Scene, Table, Vec3};
//! let lamp = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Rgb::splat(1.0))?];
//! let scene = Scene::new(Rgb::splat(0.0), &lamp)?;
//! let m = Material::new(Rgb::splat(0.0), Rgb::splat(0.5), Rgb::splat(0.5), 32.0)?;
//! let default = scene.shader(&m).shade(Vec3::ZERO, Vec3::Z, Vec3::Z);
//! let reference = scene.shader(&m).reference().shade(Vec3::ZERO, Vec3::Z, Vec3::Z);
//! let fast = scene.shader(&m).normalizer::<FastInvSqrt>().power::<Table<256>>().shade(Vec3::ZERO, Vec3::Z, Vec3::Z);
//! // Both within the precision table's 32 ε·B of the exact value (B = 1 here):
//! assert!((reference[0] - default[0]).abs() <= 2.0 * 32.0 * f32::EPSILON);
//! assert!((reference[0] - fast[0]).abs() < 1e-5);
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! ## Test suites: phong as the reference
//!
//! [`Shader::bound`] gives the per-band bound `B` that every error figure refers to,
//! [`Shader::tolerance`] phong's own error bound at a point (the [`precision`] table's figures
//! for the scalar, strategy and normaliser in use, times `B`, plus the model's conditioning),
//! and [`Shader::check`] compares another implementation's result with phong's: within the
//! other's stated error plus phong's, or a [`Mismatch`] naming the band, both values, the
//! difference in `ε·B` and the whole case, as Rust code that reproduces it. The optional features `proptest` (module `strategy`) and
//! `arbitrary` draw valid cases (module `case`) that reach the hard regions on purpose:
//!
//! ```
//! # #[cfg(feature = "proptest")] {
//! use phong::strategy;
//! use proptest::prelude::*;
//! // A port of the model under test (here: phong with libm's powf, the textbook form).
//! let theirs = |case: &phong::case::Case<f32, 3>| {
//!     case.scene().shader(case.material()).power::<phong::Powf>()
//!         .shade(case.point(), case.normal(), case.eye())
//! };
//! proptest!(|(case in strategy::case::<f32, 3>())| {
//!     let their_error = 64.0 + 4.5 * f64::from(case.material().shininess()); // in ε·B
//!     let shader = case.scene().shader(case.material());
//!     let verdict = shader.check(case.point(), case.normal(), case.eye(), theirs(&case), their_error);
//!     prop_assert!(verdict.is_ok(), "{}", verdict.unwrap_err());
//! });
//! # }
//! ```
//!
//! ## LEDs
//!
//! The output step is explicit and separate ([`led`]): clamp, brightness, gamma, quantisation,
//! keep-lit, RGB → RGBW. The repository's `firmware/` runs the crate on a Cortex-M0 and a
//! Cortex-M4F under QEMU; [`led`] has the figures for firmware authors.
//!
//! ## Features and platform
//!
//! `no_std`, no allocation, no `unsafe`; the only dependency is `libm`. Features: `std` (on by
//! default) takes the square root from the compiler instead of libm — the same, correctly
//! rounded bits, but a loop around it can be vectorised, which is what makes
//! [`Shader::shade_batch`] fast; without it (`default-features = false`, what firmware uses)
//! the crate is `no_std`. `rgb` adds conversions into the `rgb` crate's pixel types (what
//! smart-leds drivers take); `mint` converts [`Vec3`] and [`Rgb`] to and from `mint`'s types
//! (and so glam's, nalgebra's, cgmath's, euclid's); `serde` serialises the owned data,
//! deserialising through the validating constructors; `approx` implements its comparison
//! traits for [`Vec3`] and [`Spectrum`]; `proptest` adds the module `strategy` and `arbitrary`
//! the `Arbitrary` impls, both with the module `case` (they need `std`). Without features:
//! [`mtl`] reads Wavefront material files, [`srgb`] encodes linear light for images. MSRV:
//! Rust 1.85 (edition 2024).

#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
#![warn(missing_docs, rust_2018_idioms, unused_qualifications)]
#![deny(unconditional_recursion)]
// The pedantic cast lints that the library's `#[expect(…, reason = …)]` attributes name, turned
// on here for the library's own code (not its unit tests, which convert indices and measured
// figures freely), so that each such reason is checked: an expectation that no longer fires is
// itself a warning, and a new lossy cast needs a reason.
#![cfg_attr(
    not(test),
    warn(
        clippy::cast_possible_truncation,
        clippy::cast_possible_wrap,
        clippy::cast_sign_loss,
        clippy::cast_precision_loss
    )
)]
#![allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "`!(x > 0)` is deliberate throughout: unlike `x <= 0` it is also true for NaN"
)]

// The layers (ARCHITECTURE.md), lowest first: `precision` (data: the measured-error page,
// read by every layer and using none), `math`, `model`, `shade`, then `reference`, `output`,
// `formats` and `fixed` on top. Each uses only layers below it; rustfmt sorts the list.
pub mod fixed;
mod formats;
mod math;
mod model;
mod output;
pub mod precision;
mod reference;
mod shade;

pub use formats::{gl, gltf, mtl};
pub use math::normalizer::{ExactSqrt, FastInvSqrt, Normalizer, Reciprocal};
pub use math::power::{
    Base, Exact, FastPow, Highlight, IntegerPower, Naive, Power, Powf, Schlick, Table, TableValues,
};
pub use math::scalar::Real;
pub use math::spectrum::{Mono, Rgb, Rgbw, Spectrum};
pub use math::vec3::{Vec3, Vec3d, Vec3f};
pub use model::ambient::ambient;
pub use model::attenuation::{Attenuation, Falloff, attenuation};
pub use model::cone::{
    Cone, ConeShape, MAX_OUTER_ANGLE, MAX_SPOT_EXPONENT, SMOOTH_EDGE_FLOOR, spot,
};
pub use model::effects::{
    AmbientOnly, DiffuseOnly, DiffuseSpecular, EffectSet, Effects, Full, Terms,
};
pub use model::error::{Error, Field, Problem, value_limit};
pub use model::lambert::lambert;
pub use model::light::{Light, Reach, Source};
pub use model::material::Material;
pub use model::mirror::mirror;
#[allow(deprecated)]
pub use model::mirror::reflect;
pub use model::scene::Scene;
pub use model::specular::{Specular, blinn_phong, phong};
pub use model::viewer::{View, Viewer};
pub use output::{led, srgb};
#[cfg(any(feature = "proptest", feature = "arbitrary"))]
pub use reference::case;
#[cfg(feature = "proptest")]
pub use reference::strategy;
pub use reference::tolerance::Mismatch;
pub use shade::{
    Coefficients, FromData, LightSums, Reference, Selection, Separate, Shader, Side, TwoSided,
};

/// Unstable internals for the repository's own test kit (feature `unstable-internals`): the
/// constants it shares with the crate, so that it keeps no second copy. Not for users, and
/// outside every semver promise: it may change in any release.
#[cfg(feature = "unstable-internals")]
#[doc(hidden)]
pub mod internals {
    /// Below this `‖r̂ + v̂‖`, Blinn–Phong's half vector is ill-conditioned: [`Shader::tolerance`]
    /// allows the whole specular term there, and the precision page's "well-posed" excludes it.
    ///
    /// [`Shader::tolerance`]: crate::Shader::tolerance
    pub const HALF_VECTOR: f64 = crate::reference::tolerance::HALF_VECTOR;
    /// The exponents ν of the precision page's strategies table, column by column.
    pub const STRATEGY_NU: [f64; 6] = crate::precision::figures::STRATEGY_NU;
}

/// How far from 1 the length of a vector may be where a term function takes a unit vector
/// (`|‖v‖ − 1| ≤ 10⁻⁴`, checked by `debug_assert!` only).
///
/// It catches a forgotten normalisation, not rounding: a vector normalised in f32 is within
/// `2ε ≈ 2.4·10⁻⁷` of unit length, 400 times closer than this.
pub const UNIT_TOLERANCE: f64 = 1e-4;

#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
