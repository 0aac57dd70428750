//! How close another implementation must come to phong: the bound `B` of [decision 9](crate#decisions-where-the-lecture-is-silent), phong's
//! own error bound at a point, and a comparison that explains a failure.
//!
//! A test suite that checks its lighting against phong asserts "my value is within my
//! tolerance plus phong's of phong's value". Both tolerances are in units of `ε·B` per band,
//! the unit of the crate's [`precision`](crate::precision) page, where
//! `B = E + I_a·R_a + Σ_l f_l·I_l·(R_d + R_w)` is the largest value the band can take at that point.

use crate::Selection;
use crate::precision::{column, figures};
use crate::{
    Attenuation, ConeShape, Falloff, Light, Normalizer, Power, Real, Shader, Source, Spectrum,
    Specular, Vec3, View, Viewer,
};
use core::fmt;

/// Where Blinn–Phong's half vector `normalize(r̂ + v̂)` is ill-conditioned: `‖r̂ + v̂‖` below
/// this amplifies the directions' rounding more than tenfold (the precision page's limit), and
/// the tolerance then allows the whole specular term.
pub(crate) const HALF_VECTOR: f64 = 0.1;

/// A band where another implementation and phong differ by more than both tolerances
/// together: what [`Shader::check`] reports, with the whole case, so that a shrunk
/// property-test failure can be pasted back into a test.
///
/// `Display` is a sentence — the band, both values, the difference and the allowance in `ε·B`
/// with as many digits as it takes to show the difference above the allowance, the shader's
/// power and normaliser — followed by the case as Rust code: the scene's `ambient`, its
/// `lights`, the `material` and the `(point, normal, eye)`, every number in its shortest form
/// that reads back to the same bits (a directional light through [`Light::from_source`], which
/// keeps its stored unit direction, [decision 12](crate#decisions-where-the-lecture-is-silent)). The ambient term, with the
/// material's emission ([decision 15](crate#decisions-where-the-lecture-is-silent)), is
/// written as the constant the shader keeps: `I_a = 1` and `R_a = E + I_a·R_a` (or both 0), which
/// shades, bounds and tolerates bit for bit alike; any code that forms `I_a·R_a` with one
/// multiplication fails on it as it failed on the original.
///
/// ```
/// use phong::{Light, Material, Mono, Scene, Spectrum, Vec3};
/// let sun = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Mono::splat(1.0))?];
/// let scene = Scene::new(Mono::splat(0.25), &sun)?;
/// let m = Material::new(Mono::splat(0.5), Mono::splat(0.75), Mono::ZERO, 1.0)?;
/// let wrong = scene.shader(&m).check(Vec3::ZERO, Vec3::Z, Vec3::Z, Spectrum::splat(1.0), 4.0)
///     .unwrap_err();
/// assert!(wrong.difference > wrong.allowed);
/// let shown = wrong.to_string();
/// assert!(shown.starts_with("band 0 differs: phong 0.875, theirs 1.0, by "), "{shown}");
/// // I_a·R_a = 0.125, written as R_a under I_a = 1.
/// assert!(shown.contains("let ambient = Spectrum([1.0]);"), "{shown}");
/// assert!(shown.contains(
///     "Light::from_source(Source::Directional { towards_light: Vec3::new(0.0, 0.0, 1.0) }, Spectrum([1.0]))?,"
/// ), "{shown}");
/// assert!(shown.contains("let material = Material::new(Spectrum([0.125]), Spectrum([0.75]), Spectrum([0.0]), 1.0)?"), "{shown}");
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Mismatch<'a, T, const N: usize> {
    /// The band.
    pub band: usize,
    /// Phong's value.
    pub phong: T,
    /// The other implementation's value.
    pub theirs: T,
    /// Decision 9's bound `B` for this band at this point.
    pub bound: T,
    /// `|theirs − phong|` in units of `ε·B`; always above [`allowed`](Self::allowed) (where
    /// the division by `ε·B` rounds it down onto the allowance, it is the next `f64` above).
    pub difference: f64,
    /// `their_error + phong_error`, in `ε·B`.
    pub allowed: f64,
    /// The other implementation's allowance, in `ε·B` (as passed to [`Shader::check`]).
    pub their_error: f64,
    /// Phong's own error bound here, in `ε·B` ([`Shader::tolerance`]).
    pub phong_error: f64,
    /// The shader's power strategy ([`Power`]), as its type's name.
    pub power: &'static str,
    /// The shader's normaliser ([`Normalizer`]), as its type's name.
    pub normalizer: &'static str,
    /// The constant part, `E + I_a·R_a` per band (the emission and the ambient light
    /// reflected): the shader keeps only this sum (so that shading costs nothing more), and
    /// the case's code writes it as the material's `R_a` under `I_a = 1` with no emission,
    /// which shades bit for bit alike (`1·x = x`).
    pub ambient: Spectrum<T, N>,
    /// The scene's lights.
    pub lights: &'a [Light<T, N>],
    /// The material's `R_d`.
    pub diffuse: Spectrum<T, N>,
    /// The material's `R_w`.
    pub specular: Spectrum<T, N>,
    /// The material's ν.
    pub shininess: T,
    /// The material's specular lobe.
    pub model: Specular,
    /// The point of the case.
    pub point: Vec3<T>,
    /// The normal.
    pub normal: Vec3<T>,
    /// The viewer: the eye's position, or a direction towards a viewer at infinity.
    pub eye: Viewer<T>,
}

/// A number as a Rust literal of `T`: the shortest decimal that reads back to the same bits
/// (Rust's `Debug`), or `f32::NAN`, `f64::INFINITY`, `-f32::INFINITY`.
struct Lit<T>(T);

impl<T: Real> fmt::Display for Lit<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let ty = if T::MANTISSA_DIGITS <= 24 {
            "f32"
        } else {
            "f64"
        };
        let x = self.0;
        if x.is_finite() {
            write!(f, "{x:?}")
        } else if x.partial_cmp(&T::ZERO).is_none() {
            write!(f, "{ty}::NAN")
        } else if x > T::ZERO {
            write!(f, "{ty}::INFINITY")
        } else {
            write!(f, "-{ty}::INFINITY")
        }
    }
}

/// `Vec3::new(x, y, z)`.
struct VecCode<T>(Vec3<T>);

impl<T: Real> fmt::Display for VecCode<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        write!(f, "Vec3::new({}, {}, {})", Lit(v.x), Lit(v.y), Lit(v.z))
    }
}

/// The eye's position as `Vec3::new(x, y, z)`, or `Viewer::Infinite(Vec3::new(x, y, z))`.
struct ViewerCode<T>(Viewer<T>);

impl<T: Real> fmt::Display for ViewerCode<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Viewer::Local(e) => write!(f, "{}", VecCode(e)),
            Viewer::Infinite(d) => write!(f, "Viewer::Infinite({})", VecCode(d)),
        }
    }
}

/// `Spectrum([b0, b1, …])`.
struct BandsCode<T, const N: usize>(Spectrum<T, N>);

impl<T: Real, const N: usize> fmt::Display for BandsCode<T, N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("Spectrum([")?;
        for (i, &b) in self.0.0.iter().enumerate() {
            let sep = if i == 0 { "" } else { ", " };
            write!(f, "{sep}{}", Lit(b))?;
        }
        f.write_str("])")
    }
}

/// The light through its constructor.
struct LightCode<'l, T, const N: usize>(&'l Light<T, N>);

impl<T: Real, const N: usize> fmt::Display for LightCode<'_, T, N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let intensity = BandsCode(self.0.intensity());
        match *self.0.source() {
            // The stored direction through `from_source`, which keeps it bit for bit
            // (decision 12; `Light::directional` would normalise it again).
            Source::Directional { towards_light } => write!(
                f,
                "Light::from_source(Source::Directional {{ towards_light: {} }}, {intensity})?",
                VecCode(towards_light)
            )?,
            Source::Point {
                position,
                attenuation: a,
            } => {
                write!(f, "Light::point({}, {intensity}, ", VecCode(position))?;
                if a == Attenuation::NONE {
                    f.write_str("Attenuation::NONE")?;
                } else {
                    let kind = match a.falloff() {
                        Falloff::OpenGl => "opengl",
                        _ => "clamped",
                    };
                    let (c0, c1, c2) = (a.constant(), a.linear(), a.quadratic());
                    write!(
                        f,
                        "Attenuation::{kind}({}, {}, {})?",
                        Lit(c0),
                        Lit(c1),
                        Lit(c2)
                    )?;
                    if let Some(r) = a.range() {
                        write!(f, ".with_range({})?", Lit(r))?;
                    }
                }
                f.write_str(")?")?;
            }
        }
        // OpenGL's colours apart (decision 20), before the cone.
        let (ambient, specular) = (self.0.ambient_intensity(), self.0.specular_intensity());
        if !ambient.is_zero() || specular != self.0.intensity() {
            write!(
                f,
                ".with_colors({}, {intensity}, {})?",
                BandsCode(ambient),
                BandsCode(specular)
            )?;
        }
        match self.0.cone().map(|c| (c.axis(), *c.shape())) {
            Some((
                axis,
                ConeShape::Gl {
                    exponent, cutoff, ..
                },
            )) => write!(
                f,
                ".with_cone(Cone::gl({}, {}, {})?)",
                VecCode(axis),
                Lit(exponent),
                Lit(cutoff)
            ),
            Some((axis, ConeShape::Smooth { inner, outer, .. })) => write!(
                f,
                ".with_cone(Cone::smooth({}, {}, {})?)",
                VecCode(axis),
                Lit(inner),
                Lit(outer)
            ),
            None => Ok(()),
        }
    }
}

/// A type's name without its paths (`Naive<FastPow>`, not `phong::math::power::Naive<…>`).
struct TypeName(&'static str);

impl fmt::Display for TypeName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut rest = self.0;
        while !rest.is_empty() {
            let end = rest.find(['<', '>', ',', ' ']).unwrap_or(rest.len());
            let (word, tail) = rest.split_at(end);
            f.write_str(word.rsplit("::").next().unwrap_or(word))?;
            let (sep, tail) = tail.split_at(tail.len().min(1));
            f.write_str(sep)?;
            rest = tail;
        }
        Ok(())
    }
}

/// A fixed buffer to format a number into, for comparing two numbers' printed forms without
/// allocating.
struct Buf {
    bytes: [u8; 64],
    len: usize,
}

impl fmt::Write for Buf {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let end = self.len + s.len();
        self.bytes
            .get_mut(self.len..end)
            .ok_or(fmt::Error)?
            .copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// The fewest digits (3 to 17 after the point) at which `x` and `y` print differently, so
/// that "by X where Y are allowed" always shows `X > Y`.
fn digits(x: f64, y: f64) -> usize {
    use fmt::Write as _;
    let print = |v: f64, p: usize| {
        let mut b = Buf {
            bytes: [0; 64],
            len: 0,
        };
        let _ = write!(b, "{v:.p$e}");
        b
    };
    (3..=17)
        .find(|&p| {
            let (a, b) = (print(x, p), print(y, p));
            a.bytes.get(..a.len) != b.bytes.get(..b.len)
        })
        .unwrap_or(17)
}

impl<T: Real, const N: usize> fmt::Display for Mismatch<'_, T, N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let p = digits(self.difference, self.allowed);
        writeln!(
            f,
            "band {} differs: phong {:?}, theirs {:?}, by {:.p$e} ε·B where {:.p$e} are allowed \
             ({:.3e} theirs + {:.3e} phong's; B = {:?}), shading with {} and {}. The case:",
            self.band,
            self.phong,
            self.theirs,
            self.difference,
            self.allowed,
            self.their_error,
            self.phong_error,
            self.bound,
            TypeName(self.power),
            TypeName(self.normalizer),
        )?;
        // I_a·R_a as R_a under I_a = 1 (zero stays zero).
        let lit = !self.ambient.is_zero();
        let ia: Spectrum<T, N> = if lit { Spectrum::ONE } else { Spectrum::ZERO };
        writeln!(f, "let ambient = {};", BandsCode(ia))?;
        f.write_str("let lights = [\n")?;
        for light in self.lights {
            writeln!(f, "    {},", LightCode(light))?;
        }
        f.write_str("];\n")?;
        write!(
            f,
            "let material = Material::new({}, {}, {}, {})?",
            BandsCode(self.ambient),
            BandsCode(self.diffuse),
            BandsCode(self.specular),
            Lit(self.shininess)
        )?;
        if self.model == Specular::BlinnPhong {
            f.write_str(".with_specular_model(Specular::BlinnPhong)")?;
        }
        write!(
            f,
            ";\nlet (point, normal, eye) = ({}, {}, {});\n\
             // Scene::new(ambient, &lights)?.shader(&material), or (features proptest, arbitrary) \
             phong::case::Case::new(ambient, lights.to_vec(), material, point, normal, eye)?",
            VecCode(self.point),
            VecCode(self.normal),
            ViewerCode(self.eye)
        )
    }
}

impl<T: Real, const N: usize> core::error::Error for Mismatch<'_, T, N> {}

/// `x ≥ 0` in `T`, never below `x`: nearest, or where that rounded down, `x·(1 + ε)` rounded
/// (then within 1.5 ε above `x`). A tolerance is a bound: rounded down by half a spacing it
/// would not hold where the error is a whole switchable term (a `reference` fuzz finding: a
/// cone with cutoff 0, lit in f64 and dark in f32, the f32 tolerance the term rounded down).
fn rounded_up<T: Real>(x: f64) -> T {
    let t = T::from_f64(x);
    if t.to_f64() < x {
        // x·ε is at least one spacing of `T` at x (x ≥ its binade's start), so the nearest
        // `T` of x·(1 + ε) is above x; a subnormal x gets one subnormal spacing more.
        let up = T::from_f64(x + x * T::EPSILON.to_f64());
        if up.to_f64() < x {
            t + T::MIN_POSITIVE * T::EPSILON
        } else {
            up
        }
    } else {
        t
    }
}

/// Per band: `B`, the specular part `Σ f·I·R_w`, the specular part of the lights whose
/// highlight the rounding may switch (the ill-conditioned ones), and the Blinn–Phong lights'
/// specular part times their half vector's extra amplification `2/‖r̂ + v̂‖ − 1`, all in f64.
struct Budget<const N: usize> {
    bound: [f64; N],
    specular: [f64; N],
    switchable: [f64; N],
    amplified: [f64; N],
    underflow: [f64; N],
    cone: [f64; N],
    window: [f64; N],
}

impl<'a, T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>
    Shader<'a, T, N, P, R, E>
{
    /// Decision 9's bound `B = E + I_a·R_a + Σ_l f_l(P)·I_l·(R_d + R_w)` at `point`, per band
    /// (a light with OpenGL's colours apart adds `f_l(P)·(a_l·R_a + I_l·R_d + s_l·R_w)`,
    /// decision 20),
    /// over the terms this shader evaluates (`f_l = 1` where attenuation is left out; a light exactly
    /// at `point` adds nothing). The unit of every error figure of the crate.
    ///
    /// ```
    /// use phong::{Attenuation, Light, Material, Mono, Scene, Spectrum, Vec3};
    /// let lamp = [Light::point(Vec3::new(0.0_f64, 0.0, 2.0), Mono::splat(1.0),
    ///                          Attenuation::opengl(1.0, 0.0, 0.25)?)?];
    /// let scene = Scene::new(Mono::splat(0.5), &lamp)?;
    /// let m = Material::new(Mono::splat(0.2), Mono::splat(0.6), Mono::splat(0.4), 10.0)?;
    /// // 0.5·0.2 + f(2)·1·(0.6 + 0.4) with f(2) = 1/(1 + 0.25·4) = 1/2.
    /// assert_eq!(scene.shader(&m).bound(Vec3::ZERO)[0], 0.6);
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[must_use]
    pub fn bound(&self, point: Vec3<T>) -> Spectrum<T, N> {
        Spectrum(self.budget(point, None).bound.map(T::from_f64))
    }

    /// Phong's own error bound for [`shade`](Self::shade)`(point, normal, eye)`, per band,
    /// absolute: the exact model on these very inputs is within it of phong's value.
    ///
    /// It is `ε·B·k·(S + H(ν)) + ε·k·H(ν)·A + e_P(ν)·Σ f·I·R_w + C + U + K + W`, every figure read from the
    /// [`precision`](crate::precision) page (the figures the repository's reference test
    /// enforces against a double-double evaluation):
    ///
    /// - `S`: the evaluator's figure for `T` (the larger of its random-scene and hard-case rows);
    /// - `H(ν)`: the highlight table's figure for this strategy's [`Highlight`](crate::Highlight)
    ///   at the next tabulated ν (beyond 10⁵ it grows like `√ν`, or `ν` for the naive form),
    ///   read in units of `T`'s ε also for f64;
    /// - `k`: the normaliser's error relative to the exact one's ([`Normalizer::error`]);
    /// - `A = Σ_l f·I·R_w·(2/‖r̂ + v̂‖ − 1)` over the Blinn–Phong lights: the half vector
    ///   `normalize(r̂ + v̂)` has the directions' errors `2/‖r̂ + v̂‖` times larger (its
    ///   conditioning; 1 where `r̂ = v̂`), so its highlight figure is that much larger;
    /// - `e_P(ν)`: the power strategy's own error ([`Power::error`]);
    /// - `C`, the model's conditioning: where a light grazes the surface (`|n̂·r̂| ≤ 2k·ε`
    ///   times the `lambert` figure) the highlight may switch either way, and so may
    ///   Blinn–Phong's where `‖r̂ + v̂‖ < 0.1`: their whole specular term `f·I·R_w` is allowed;
    ///   for `0 < ν < 1` (`x^ν` is not Lipschitz at 0) `f·I·R_w·(ε·k·S)^ν`; plus `4 + 4L`
    ///   spacings of subnormals `η = MIN_POSITIVE·ε` for `L` lights (one per operation of a
    ///   band's sum, for results that underflow);
    /// - `U = Σ_l (1 + f_l)·(1 + I_l·(R_d + R_w))·η`, underflow inside a light's term: the
    ///   factor `f`, the power `S`, the products `f·λ`, `f·S` and `I·R` may each round to a
    ///   subnormal, carrying up to `η/2` that the light's `I·R` (or, for `S` and `I·R`, its `f`)
    ///   multiplies afterwards. Negligible (below `ε·MIN_POSITIVE/f` of the light's share of
    ///   `B`) unless a factor is near `MIN_POSITIVE`: a light at 10¹⁸ with an inverse-square
    ///   factor of 10⁻⁴¹ and `I·R_d` of 10³¹ in f32 (a fuzzer's case, now a test) has `U` as
    ///   its whole tolerance;
    /// - `K = Σ_l att_l·I_l·(R_d + R_w)·e_spot`, the spot lights' cones ([decision
    ///   16](crate#decisions-where-the-lecture-is-silent)), with `att` the attenuation alone and
    ///   `δ = 2k·ε` times the `lambert` figure the largest error of a computed cosine
    ///   `c = −r̂·â`: for OpenGL's cone `e_spot = 1` within `δ` of `cos(cutoff)` (the cone edge
    ///   may switch either way, like grazing), else `s(e, c) + e_Exact(e)` inside and 0 outside,
    ///   with `s = e·δ` for `e ≥ 1`, 0 for `e = 0` and, for `0 < e < 1` where `c^e` is steep
    ///   near 0, `e·δ·(c − δ)^(e−1)` (Hölder's `δ^e` within `2δ` of 0); for
    ///   the smooth cone `e_spot = 2·(scale·δ + ε) + ε`;
    /// - `W = Σ_l u_l·min(spot_l + e_spot, 1)·I_l·(R_d + R_w)·e_w` over the lights with a
    ///   range ([decision 17](crate#decisions-where-the-lecture-is-silent)), `u_l` the
    ///   attenuation without its window and the spot factor as large as its error `e_spot`
    ///   (from `K`; 1 within `δ` of OpenGL's edge) lets it be: `e_w = (F_w + 4·(k·F_len + ½))·ε` with `F_w` the window's figure and `F_len`
    ///   the length's (the window's own rounding, and a distance off by `k·F_len + ½` ε
    ///   relative moving it by at most four times that).
    ///
    /// With a light's colours apart ([decision 20](crate#decisions-where-the-lecture-is-silent)),
    /// its `I_l·(R_d + R_w)` above reads `a_l·R_a + I_l·R_d + s_l·R_w` (its share of `B`) and
    /// its `I·R_w` reads `s_l·R_w`: the ambient part is one more product and sum per light,
    /// within the evaluator's figure `S` (its random scenes give every light colours in a
    /// third of the draws).
    ///
    /// Summed in f64 and rounded *up* to `T` (at most 1.5 ε above the f64 figure), so that the
    /// value returned is a bound too.
    ///
    /// A viewer at infinity ([decision 19](crate#decisions-where-the-lecture-is-silent)) takes
    /// the same formula: its `v̂` is its direction normalised, within the error the figures
    /// allow for `normalize(eye − P)` (one rounding fewer).
    ///
    /// For validated data. Non-finite geometry leaves what [decision
    /// 5](crate#decisions-where-the-lecture-is-silent) says (a non-finite eye, or a viewer at
    /// infinity with a zero or non-finite direction, removes the specular term, a non-finite point every positional light and the specular term, a
    /// non-finite normal every light's terms) and the tolerance covers the terms that are left. Checked over 10⁵ cases of the
    /// crate's proptest strategies per scalar and strategy (the repository's
    /// `tests/tolerance.rs`), which also reports how tight it is.
    ///
    /// ```
    /// use phong::{Light, Material, Rgb, Scene, Vec3};
    /// let sun = [Light::directional(Vec3::new(0.0_f32, 1.0, 1.0), Rgb::splat(1.0))?];
    /// let scene = Scene::new(Rgb::splat(0.1), &sun)?;
    /// let m = Material::new(Rgb::splat(0.5), Rgb::splat(0.5), Rgb::splat(0.5), 40.0)?;
    /// let shader = scene.shader(&m);
    /// let (p, n, e) = (Vec3::ZERO, Vec3::Z, Vec3::new(0.0, -1.0, 1.0));
    /// let tol = shader.tolerance(p, n, e);
    /// let b = shader.bound(p);
    /// // A few dozen ε of B: f32's ε·B is 1.2e-7 here.
    /// assert!(tol[0] > 0.0 && tol[0] < 100.0 * f32::EPSILON * b[0]);
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[must_use]
    pub fn tolerance(&self, point: Vec3<T>, normal: Vec3<T>, eye: impl View<T>) -> Spectrum<T, N> {
        Spectrum(self.errors(point, normal, eye.viewer()).0.map(rounded_up))
    }

    /// Compares another implementation's result for `(point, normal, eye)` with
    /// [`shade`](Self::shade): every band must be within `their_error·ε·B` plus
    /// [`tolerance`](Self::tolerance) of phong's value (a NaN never is).
    ///
    /// `their_error` is the other implementation's own error bound in units of `ε·B` (as
    /// phong states its own: f32 code that normalises and takes `powf` is typically within a
    /// few hundred at large ν).
    ///
    /// # Errors
    /// The first band outside, as a [`Mismatch`] whose `Display` names the band, both
    /// values, the difference in `ε·B` and the case.
    ///
    /// ```
    /// use phong::{Light, Material, Mono, Scene, Spectrum, Vec3};
    /// let sun = [Light::directional(Vec3::new(0.0_f64, 0.0, 1.0), Mono::splat(1.0))?];
    /// let scene = Scene::new(Mono::splat(0.0), &sun)?;
    /// let m = Material::new(Mono::splat(0.0), Mono::splat(0.8), Mono::splat(0.0), 1.0)?;
    /// let shader = scene.shader(&m);
    /// let (p, n, e) = (Vec3::ZERO, Vec3::new(0.0, 0.6, 0.8), Vec3::Z);
    /// assert!(shader.check(p, n, e, Spectrum::splat(0.8 * 0.8), 4.0).is_ok());
    /// let wrong = shader.check(p, n, e, Spectrum::splat(0.8), 4.0).unwrap_err();
    /// assert_eq!(wrong.band, 0);
    /// assert!(wrong.to_string().starts_with("band 0 differs: phong 0.64"), "{wrong}");
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn check(
        &self,
        point: Vec3<T>,
        normal: Vec3<T>,
        eye: impl View<T>,
        theirs: Spectrum<T, N>,
        their_error: f64,
    ) -> Result<(), Mismatch<'a, T, N>> {
        let eye = eye.viewer();
        let ours = self.shade(point, normal, eye);
        let (tolerance, bound) = self.errors(point, normal, eye);
        let unit = |b: f64| T::EPSILON.to_f64() * b;
        for band in 0..N {
            let (p, t) = (ours.0[band].to_f64(), theirs.0[band].to_f64());
            let allowed = their_error * unit(bound[band]) + tolerance[band];
            let difference = (t - p).abs();
            if !(difference <= allowed) {
                let phong_error = tolerance[band] / unit(bound[band]);
                let allowed = their_error + phong_error;
                let mut difference = difference / unit(bound[band]);
                if difference <= allowed {
                    // Rounded down onto the allowance: the next f64 above it.
                    difference = f64::from_bits(allowed.to_bits() + 1);
                }
                return Err(Mismatch {
                    band,
                    phong: ours.0[band],
                    theirs: theirs.0[band],
                    bound: T::from_f64(bound[band]),
                    difference,
                    allowed,
                    their_error,
                    phong_error,
                    power: core::any::type_name::<P>(),
                    normalizer: core::any::type_name::<R>(),
                    ambient: self.bound.ambient,
                    lights: self.bound.lights,
                    diffuse: self.bound.diffuse,
                    specular: self.bound.specular,
                    shininess: self.bound.shininess,
                    model: self.bound.model,
                    point,
                    normal,
                    eye,
                });
            }
        }
        Ok(())
    }

    /// Phong's tolerance and `B` per band, both in f64, from one pass over the lights.
    fn errors(&self, point: Vec3<T>, normal: Vec3<T>, eye: Viewer<T>) -> ([f64; N], [f64; N]) {
        let eps = T::EPSILON.to_f64();
        // The spacing of subnormals, once per operation of a band's sum.
        #[expect(clippy::cast_precision_loss, reason = "a light count, far below 2⁵³")]
        let lights = self.bound.lights.len() as f64;
        let tiny = (T::MIN_POSITIVE * T::EPSILON).to_f64() * (4.0 + 4.0 * lights);
        let budget = self.budget(point, Some((normal, eye)));
        let nu = self.bound.shininess;
        let k = normaliser_factor::<T, R>();
        let h = highlight(P::HIGHLIGHT, nu.to_f64());
        let geometry = eps * k * (evaluator_figure::<T>() + h);
        let power = P::error(nu);
        let tolerance = core::array::from_fn(|i| {
            geometry * budget.bound[i]
                + eps * k * h * budget.amplified[i]
                + power * budget.specular[i]
                + budget.switchable[i]
                + budget.underflow[i]
                + budget.cone[i]
                + budget.window[i]
                + tiny
        });
        (tolerance, budget.bound)
    }

    /// `B` per band and, given the normal and the eye, the specular parts for the tolerance.
    fn budget(&self, point: Vec3<T>, geometry: Option<(Vec3<T>, Viewer<T>)>) -> Budget<N> {
        let b = &self.bound;
        let on = self.terms();
        let eps = T::EPSILON.to_f64();
        let band = |s: Spectrum<T, N>, used: bool| s.0.map(|x| if used { x.to_f64() } else { 0.0 });
        let (rd, rw) = (band(b.diffuse, on.diffuse), band(b.specular, on.specular));
        // The lights' ambient parts (decision 20), where the binding adds them.
        let ra = b.lamps.map_or([0.0; N], |ra| band(ra, true));
        let mut budget = Budget {
            bound: band(b.ambient, on.ambient || on.emission),
            specular: [0.0; N],
            switchable: [0.0; N],
            amplified: [0.0; N],
            underflow: [0.0; N],
            cone: [0.0; N],
            window: [0.0; N],
        };
        let unit = |v: Vec3<T>| v.normalize_and_length().map(|(u, _)| u.to_f64());
        let (n, v) = geometry.map_or((None, None), |(n, e)| {
            (unit(n), e.toward(point).map(|(v, _)| v.to_f64()))
        });
        let k = normaliser_factor::<T, R>();
        let col = column::<T>();
        // The spacing of subnormals: where the factor, the power, `f·λ`, `f·S` or `I·R`
        // underflows, each carries up to half of it, which `I·R` or `f` multiplies afterwards.
        let eta = (T::MIN_POSITIVE * T::EPSILON).to_f64();
        // Where rounding may switch a light's highlight: within this of grazing.
        let grazing = 2.0 * k * eps * figures::LAMBERT[col];
        // For 0 < ν < 1, a cosine error of ε·k·S becomes (ε·k·S)^ν.
        let nu = b.shininess.to_f64();
        let steep = if nu > 0.0 && nu < 1.0 {
            libm::pow(eps * k * evaluator_figure::<T>(), nu)
        } else {
            0.0
        };
        // A range's window (decision 17): its own rounding, and a distance off by a relative
        // `k·LENGTH + ½` ε (the difference vector's rounding, the normaliser's length) moving
        // it by at most 4 times that.
        let window_error = eps * (figures::WINDOW[col] + 4.0 * (k * figures::LENGTH[col] + 0.5));
        for light in b.lights {
            let Some(seen) = light.reach(point) else {
                continue; // a light at P adds nothing
            };
            // The attenuation alone, where it is on (1 for a directional light), and the part
            // of it a range's window does not touch (the factor a window error multiplies).
            let (att, unwindowed) = match (*light.source(), seen.distance) {
                (Source::Point { attenuation, .. }, Some(d)) if on.attenuation => (
                    attenuation.factor(d).to_f64(),
                    attenuation
                        .range()
                        .map(|_| attenuation.unwindowed(d).to_f64()),
                ),
                _ => (1.0, None),
            };
            // f = att·spot (decision 16), each where it is on; `reach` gives the product.
            let r = seen.direction;
            let spot = if on.spot { light.spot(r).to_f64() } else { 1.0 };
            let f = match (on.attenuation, on.spot) {
                (true, true) => seen.factor.to_f64(),
                (false, true) => spot,
                _ => att,
            };
            // A cone's error, as a fraction of the light's unspotted share `att·I·(R_d + R_w)`;
            // the cosine in f64 from `T`'s vectors, so that the edge test does not depend on
            // how `T` rounds the dot product.
            let spot_error = match light.cone() {
                Some(cone) if on.spot => {
                    cone_error(cone, -r.to_f64().dot(cone.axis().to_f64()), grazing)
                }
                _ => 0.0,
            };
            let r = r.to_f64();
            // How much of this light's highlight the rounding may switch, as a fraction (of an
            // `R_w` that is 0 where the specular term is off).
            // Blinn–Phong's half vector `normalize(r̂ + v̂)` turns the directions' errors into
            // its own, `2/‖r̂ + v̂‖` times larger (1 where `r̂ = v̂`); below HALF_VECTOR the whole
            // term is switchable instead.
            let half = match v {
                Some(v) if b.model == Specular::BlinnPhong => Some((r + v).length()),
                _ => None,
            };
            let short = half.is_some_and(|h| h < HALF_VECTOR);
            let extra = match half {
                Some(h) if !short => (2.0 / h - 1.0).max(0.0),
                _ => 0.0,
            };
            let switch = match n {
                Some(n) => {
                    let cos = n.dot(r);
                    if cos.abs() <= grazing || short {
                        1.0
                    } else if cos > 0.0 {
                        steep
                    } else {
                        0.0
                    }
                }
                None => 0.0,
            };
            // The factor without the window: a window error multiplies it, with the spot factor
            // as large as its own error lets it be (a `reference` fuzz finding: a point at a
            // range's boundary and at the edge of a cone of cutoff 0, dark in f32 — outside the
            // cone and beyond the range — and lit in f64, where the cone's term `K` had the
            // f32 window's 0 and `W` the f32 spot factor's 0).
            let windowed = unwindowed.map_or(0.0, |a| a * (spot + spot_error).min(1.0));
            let (il, is, ia) = (
                light.intensity(),
                light.specular_intensity(),
                light.ambient_intensity(),
            );
            for i in 0..N {
                // The light's unattenuated share of B, `a·R_a + I·R_d + s·R_w`, and its
                // specular part `s·R_w` (I·R first: f·I may underflow where the product does
                // not).
                let specular = is.0[i].to_f64() * rw[i];
                let share = ia.0[i].to_f64() * ra[i] + il.0[i].to_f64() * rd[i] + specular;
                budget.bound[i] += share * f;
                budget.specular[i] += specular * f;
                budget.switchable[i] += specular * f * switch;
                budget.amplified[i] += specular * f * extra;
                budget.underflow[i] += (1.0 + f) * (1.0 + share) * eta;
                budget.cone[i] += share * att * spot_error;
                budget.window[i] += share * windowed * window_error;
            }
        }
        budget
    }
}

/// The spot factor's absolute error for a cone at the cosine `cos = −r̂·â` (in f64 from `T`'s
/// `r̂`), given `delta`, the largest error of a computed cosine (the grazing margin): OpenGL's
/// cone is switchable (1) within `delta` of `cos(cutoff)`, else off by at most [`slope`] (`e·δ`
/// for `e ≥ 1`) plus its power's error; the smooth cone's
/// `t = (c − cos(outer))·scale` is off by `scale·δ + ε` (two roundings of a `t ≤ 1`), its
/// square by twice that plus `ε`.
fn cone_error<T: Real>(cone: &crate::Cone<T>, cos: f64, delta: f64) -> f64 {
    let eps = T::EPSILON.to_f64();
    match *cone.shape() {
        ConeShape::Gl {
            exponent,
            cos_cutoff,
            ..
        } => {
            if (cos - cos_cutoff.to_f64()).abs() <= delta {
                1.0
            } else if cos < cos_cutoff.to_f64() {
                0.0
            } else {
                slope(exponent.to_f64(), cos, delta) + <crate::Exact as Power<T>>::error(exponent)
            }
        }
        ConeShape::Smooth { scale, .. } => 2.0 * (scale.to_f64() * delta + eps) + eps,
    }
}

/// How far `c^e` may move when `c ≥ 0` moves by up to `delta`: `e·δ` for `e ≥ 1` (the
/// derivative is at most `e` on `[0, 1]`); nothing for `e = 0`; for `0 < e < 1`, where the
/// derivative `e·c^(e−1)` grows without bound towards 0, `e·δ·(c − δ)^(e−1)` when `c > 2δ`,
/// else Hölder's `δ^e`.
pub(crate) fn slope(e: f64, c: f64, delta: f64) -> f64 {
    if e >= 1.0 {
        e * delta
    } else if e <= 0.0 {
        0.0
    } else if c > 2.0 * delta {
        e * delta * libm::pow(c - delta, e - 1.0)
    } else {
        libm::pow(delta, e)
    }
}

/// `S`: the evaluator's figure for `T` with the exact knobs, the larger of the page's
/// random-scene and hard-case rows for the reference grade (another normaliser enters through
/// `k`, another power through its own error).
fn evaluator_figure<T: Real>() -> f64 {
    let col = column::<T>();
    figures::REFERENCE_RANDOM[col].max(figures::REFERENCE_HARD[col])
}

/// `k`: how much larger the normaliser `R`'s direction error is than the exact one's (at
/// least 1).
fn normaliser_factor<T: Real, R: Normalizer<T>>() -> f64 {
    (R::error() / figures::NORMALIZE[column::<T>()] / T::EPSILON.to_f64()).max(1.0)
}

/// The highlight table's figure (in ε) at the next tabulated ν; beyond the last row it grows
/// like `√ν` (stable) or `ν` (naive), as the page derives.
fn highlight(form: crate::Highlight, nu: f64) -> f64 {
    let column = |row: &[f64; 4]| match form {
        crate::Highlight::Stable => row[0].max(row[3]),
        crate::Highlight::Naive => row[1].max(row[2]),
    };
    let rows = &figures::HIGHLIGHT;
    for (&at, row) in figures::HIGHLIGHT_NU.iter().zip(rows) {
        if nu <= at {
            return column(row);
        }
    }
    let last = figures::HIGHLIGHT_NU[rows.len() - 1];
    let growth = match form {
        crate::Highlight::Stable => libm::sqrt(nu / last),
        crate::Highlight::Naive => nu / last,
    };
    column(&rows[rows.len() - 1]) * growth
}

#[cfg(test)]
mod tests {
    use super::{Lit, TypeName, digits};

    /// Every number prints as a Rust literal that reads back to the same bits.
    #[test]
    fn numbers_print_as_literals() {
        assert_eq!(Lit(f32::NAN).to_string(), "f32::NAN");
        assert_eq!(Lit(f64::NEG_INFINITY).to_string(), "-f64::INFINITY");
        assert_eq!(Lit(f32::INFINITY).to_string(), "f32::INFINITY");
        for x in [0.1_f32, 4.656_613e-10, -0.0, 1e-45, f32::MAX] {
            assert_eq!(
                Lit(x).to_string().parse::<f32>().unwrap().to_bits(),
                x.to_bits()
            );
        }
        assert_eq!(Lit(0.1_f64 + 0.2).to_string(), "0.30000000000000004");
    }

    /// "by X where Y are allowed" shows X > Y however close they are (the issue: `by 1.000e2
    /// ε·B where 1.000e2 are allowed`, which reads as a pass).
    #[test]
    fn the_difference_prints_above_the_allowance() {
        let cases = [
            (100.000_000_01, 100.0),
            (1.0e2 + 1e-12, 1.0e2),
            (f64::from_bits(100f64.to_bits() + 1), 100.0),
            (3.426e6, 337.8),
            (f64::INFINITY, 4.0),
        ];
        for (x, y) in cases {
            let p = digits(x, y);
            let (sx, sy) = (format!("{x:.p$e}"), format!("{y:.p$e}"));
            assert!(sx != sy, "{x} vs {y}: both print {sx}");
            let read = |s: &str| s.parse::<f64>().unwrap();
            assert!(read(&sx) > read(&sy), "{sx} must read above {sy}");
        }
        assert_eq!(digits(3.426e6, 337.8), 3, "far apart: the short form");
    }

    #[test]
    fn type_names_lose_their_paths() {
        let name = |s| TypeName(s).to_string();
        assert_eq!(name("phong::math::power::FastPow"), "FastPow");
        assert_eq!(
            name("phong::math::power::Naive<phong::math::power::Exact>"),
            "Naive<Exact>"
        );
        assert_eq!(name("phong::Table<256>"), "Table<256>");
    }
}
