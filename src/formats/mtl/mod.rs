//! Wavefront `.mtl` material files, read without allocation: each `newmtl` block becomes a
//! name and a [`Material`].
//!
//! The format's illumination models 0–2 *are* this crate's model: `Ka` is `R_a`, `Kd` is
//! `R_d`, `Ks` is `R_w`, `Ns` is ν, and `illum` says which terms are on. The mapping, and what
//! is decided where the format or real files are loose:
//!
//! | statement | here |
//! | --- | --- |
//! | `Ka r g b`, `Kd …`, `Ks …` | the coefficients; one value `Ka r` means `r r r` (as the format says); values above 1 are kept (a file's "light" material may say `Ka 20 20 20`); a missing one is 0 |
//! | `Ke r g b` | the emission `E` ([`Material::emission`], [decision 15](crate#decisions-where-the-lecture-is-silent)), under every `illum`; one value means `r r r`; missing is 0 (Blender writes `Ke 0 0 0` for every material) |
//! | `Ka spectral …`, `Ka xyz …` | an error ([`MtlProblem::Unsupported`]): no conversion to RGB is guessed |
//! | `Ns ν` | ν; **missing `Ns` means ν = 1** (as tinyobjloader does); **`Ns 0` means ν = 0**: `x⁰ = 1`, a flat specular term `R_w·I_l` wherever the light is in front (Blender writes `Ns 0` with a non-zero `Ks`; that is what it asks for) |
//! | `illum 0` | "colour on, ambient off": the colour is `Kd`, unlit — here `R_a = Kd`, `R_d = R_w = 0`, so the point shades as `I_a·Kd` (the colour itself under `I_a = 1`) |
//! | `illum 1` | ambient and diffuse: `Ks` is set to 0 |
//! | `illum 2` | ambient, diffuse and specular |
//! | `illum 3`–`10` | as 2; their ray-traced reflection, transparency and glass terms are not this model: ignored and reported ([`Ignored::illum_extras`]) |
//! | no `illum` | as 2: every coefficient the file gives is used (most files without `illum` give `Ks 0` anyway) |
//! | `map_Kd`, `map_bump`, `bump`, `disp`, `decal`, `refl`, `norm`, the PBR maps, … ([`Map`]) | textures, read with their options and file names (which may contain spaces) and checked ([`Entry::textures`], [decision 14](crate#decisions-where-the-lecture-is-silent)); not applied: a renderer samples them and gives the per-pixel values to the shader |
//! | other `map_*` (`map_Kn`, `map_aat`, …) | skipped, counted ([`Ignored::textures`]) |
//! | `d f`, `d -halo f`, `Tr f` | the dissolve factor in `[0, 1]`, `d` before `1 − Tr` ([`Entry::dissolve`]); reported, not shaded |
//! | any other statement (`Ni`, `Tf`, PBR extensions, …) | skipped, counted ([`Ignored::statements`]) |
//! | `#` | a comment, also after a statement; blank lines, leading and trailing whitespace are nothing |
//!
//! The text as real tools write it ([decision 13](crate#decisions-where-the-lecture-is-silent)):
//!
//! | text | here |
//! | --- | --- |
//! | a UTF-8 byte-order mark (Windows editors) | skipped: it is no part of the text (tobj reads `\u{feff}newmtl` as an unknown statement and loses the first material) |
//! | line ends `\n`, `\r\n`, and a lone `\r` (classic Mac OS) | each ends a line, as tinyobjloader's `safeGetline` does; mixed in one file too |
//! | Unicode whitespace (no-break space U+00A0, ideographic space U+3000, …) | separates words like a space or a tab, as tobj's `split_whitespace` does |
//!
//! A statement that is not understood is an [`MtlError`] with **its own line number and
//! text**: a number that does not parse, a wrong count of numbers, a statement before the
//! first `newmtl`, a `newmtl` without a name, or a value that [`Material::new`] rejects
//! (negative, NaN written as `nan`, ∞ written as `inf` or `1e400`, above
//! [`value_limit`](crate::value_limit)). A value is checked as written, before it is rounded
//! to `T` ([decision 11](crate#decisions-where-the-lecture-is-silent)): `Kd -1e-50 0 0` is
//! negative in f32 as in f64, and `Ns 1e300` is "1e300, above the limit" in f32, not "∞".
//! A texture statement with an option it does not understand, a value an option does not
//! take, or no file name is an error too, naming the option ([`MtlProblem::TextureOption`]).
//! [`MtlError::value`] is the word at fault as written. Only `R_d + R_w` above the limit
//! (each valid alone) is a property of two statements; the error then stands at the later of
//! the block's `Kd` and `Ks`.
//!
//! ```
//! use phong::mtl::Materials;
//! let text = "# exported\nnewmtl red\n  Ka 0.1 0 0\n  Kd 0.8 0.1 0.1 # matte\n  Ks 0.5\n  Ns 40\n  illum 2\n\nnewmtl glow\nKd 1 1 1\nillum 0\n";
//! let mut read = Materials::<f32>::new(text);
//! let red = read.next().unwrap()?;
//! assert_eq!(red.name, "red");
//! assert_eq!(<[f32; 3]>::from(red.material.diffuse()), [0.8, 0.1, 0.1]);
//! assert_eq!(<[f32; 3]>::from(red.material.specular()), [0.5; 3]);
//! assert_eq!(red.material.shininess(), 40.0);
//! let glow = read.next().unwrap()?;
//! assert_eq!(<[f32; 3]>::from(glow.material.ambient()), [1.0; 3]); // illum 0: the colour, unlit
//! assert!(glow.material.diffuse().is_zero());
//! assert!(read.next().is_none());
//! # Ok::<(), phong::mtl::MtlError<'static>>(())
//! ```

mod texture;

pub use texture::{Channel, Map, Projection, Texture, TextureOption, TextureOptions, Textures};

use crate::model::error::narrow;
use crate::{Error, Field, Material, Real, Spectrum};
use core::fmt;

/// What was not understood in a statement.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum MtlProblem {
    /// A value that is not a decimal number.
    BadNumber,
    /// `Ka`/`Kd`/`Ks` need 1 or 3 numbers, `Ns` and `illum` one.
    WrongCount {
        /// How many numbers were found.
        found: usize,
    },
    /// `illum` must be an integer from 0 to 10.
    BadIllum,
    /// `Ka spectral …` or `Ka xyz …`: a colour form this reader does not convert.
    Unsupported,
    /// A material statement before the first `newmtl`.
    OutsideMaterial,
    /// `newmtl` without a name.
    MissingName,
    /// A value [`Material::new`] rejects, checked as written: the error names the field, the
    /// band and the value ([decision 11](crate#decisions-where-the-lecture-is-silent)).
    Invalid(Error),
    /// A texture option without its value, or with one it does not take
    /// ([`TextureOption::expects`]); [`MtlError::value`] is the word at fault.
    TextureOption(TextureOption),
    /// A word starting with `-` before a texture's file name that is no option of the format.
    UnknownTextureOption,
    /// A texture statement without a file name.
    MissingTextureFile,
    /// `d` or `Tr` outside `[0, 1]` (or not one number).
    BadDissolve,
}

/// A statement of an `.mtl` text that could not be read: its line number (from 1), the line
/// as written, the word at fault, and why.
///
/// ```
/// use phong::mtl::{Materials, MtlProblem};
/// let e = Materials::<f32>::new("newmtl a\nKd 0.5 0.5 0.5\nNs 1e300\n").next().unwrap().unwrap_err();
/// assert_eq!((e.line, e.statement, e.value), (3, "Ns 1e300", Some("1e300")));
/// assert!(matches!(e.problem, MtlProblem::Invalid(_)));
/// assert_eq!(
///     e.to_string(),
///     "line 3 (`Ns 1e300`), `1e300`: the material's shininess ν is 1e300, but it must be at most 4.611686e18"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct MtlError<'a> {
    /// The line number, counting from 1.
    pub line: usize,
    /// The line, without its comment and surrounding whitespace.
    pub statement: &'a str,
    /// The word at fault as written: the number that does not parse or the value that is
    /// rejected; `None` where the statement as a whole is (a wrong count, a missing name,
    /// `R_d + R_w` of two statements).
    pub value: Option<&'a str>,
    /// What was wrong.
    pub problem: MtlProblem,
}

impl fmt::Display for MtlError<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {} (`{}`)", self.line, self.statement)?;
        if let Some(word) = self.value {
            write!(f, ", `{word}`")?;
        }
        f.write_str(": ")?;
        match self.problem {
            MtlProblem::BadNumber => f.write_str("not a number"),
            MtlProblem::WrongCount { found } => {
                write!(
                    f,
                    "{found} numbers, where the statement takes 1 (or 3 for a colour)"
                )
            }
            MtlProblem::BadIllum => f.write_str("illum must be an integer from 0 to 10"),
            MtlProblem::Unsupported => {
                f.write_str("spectral and CIE XYZ colours are not converted; give r g b")
            }
            MtlProblem::OutsideMaterial => f.write_str("a statement before the first newmtl"),
            MtlProblem::MissingName => f.write_str("newmtl needs a name"),
            MtlProblem::Invalid(e) => write!(f, "{e}"),
            MtlProblem::TextureOption(o) => write!(f, "{} takes {}", o.flag(), o.expects()),
            MtlProblem::UnknownTextureOption => f.write_str(
                "not a texture option (-blendu, -blendv, -bm, -boost, -cc, -clamp, -colorspace, \
                 -imfchan, -mm, -o, -s, -t, -texres, -type)",
            ),
            MtlProblem::MissingTextureFile => f.write_str("a texture statement needs a file name"),
            MtlProblem::BadDissolve => f.write_str("dissolve must be one number from 0 to 1"),
        }
    }
}

impl core::error::Error for MtlError<'_> {}

/// What a block said that this model does not use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub struct Ignored {
    /// `map_*` statements that name no [`Map`] (such as `map_Kn` or `map_aat`); the maps of
    /// the table are read ([`Entry::textures`]).
    pub textures: usize,
    /// `illum` 3–10: their extra terms (ray-traced reflection, transparency, glass).
    pub illum_extras: bool,
    /// Other statements (`Ni`, `Tf`, PBR extensions, unknown ones).
    pub statements: usize,
}

/// One `newmtl` block.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Entry<'a, T> {
    /// The name after `newmtl` (may contain spaces).
    pub name: &'a str,
    /// The line of its `newmtl`, from 1.
    pub line: usize,
    /// The material, with the `illum` mapping of the module's table.
    pub material: Material<T, 3>,
    /// The `illum` given, if any.
    pub illum: Option<u8>,
    /// `Ns` was missing (ν = 1 was used).
    pub default_shininess: bool,
    /// Its texture statements, in order ([`Texture`]; each was checked when the block was
    /// read).
    pub textures: Textures<'a, T>,
    /// The dissolve (opacity) factor from `d`, or `1 − Tr` where the block has no `d` (as
    /// tinyobjloader reads them); `None` where it has neither. Reported, not shaded: the
    /// model has no transparency.
    pub dissolve: Option<T>,
    /// What the block said that is not used.
    pub ignored: Ignored,
}

/// An iterator over the `newmtl` blocks of an `.mtl` text, in order: each item a block's
/// [`Entry`] or the first error in it (the iterator then goes on with the next block).
#[derive(Clone, Debug)]
pub struct Materials<'a, T> {
    lines: Lines<'a>,
    /// A `newmtl` already read (its name, line and statement) whose block comes next.
    next_name: Option<(&'a str, usize, &'a str)>,
    started: bool,
    scalar: core::marker::PhantomData<T>,
}

impl<'a, T: Real> Materials<'a, T> {
    /// Reads `text` lazily: nothing is parsed before the first `next()`.
    #[must_use]
    pub const fn new(text: &'a str) -> Self {
        Self {
            lines: Lines {
                rest: text,
                line: 0,
            },
            next_name: None,
            started: false,
            scalar: core::marker::PhantomData,
        }
    }
}

/// The statements of a text: each line without comment and surrounding whitespace, with its
/// number; blank lines are skipped. A line ends at `\n`, `\r\n` or a lone `\r`; a
/// byte-order mark before the first line is skipped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Lines<'a> {
    rest: &'a str,
    /// The number of the line before `rest`.
    line: usize,
}

impl Lines<'_> {
    /// No statements.
    pub(crate) const EMPTY: Self = Self { rest: "", line: 0 };
}

impl<'a> Iterator for Lines<'a> {
    type Item = (usize, &'a str);

    fn next(&mut self) -> Option<(usize, &'a str)> {
        if self.line == 0 {
            self.rest = self.rest.strip_prefix('\u{feff}').unwrap_or(self.rest);
        }
        while !self.rest.is_empty() {
            let (line, rest) = match self.rest.find(['\n', '\r']) {
                Some(end) => {
                    let (line, rest) = self.rest.split_at(end);
                    let skip = if rest.starts_with("\r\n") { 2 } else { 1 };
                    (line, rest.get(skip..).unwrap_or(""))
                }
                None => (self.rest, ""),
            };
            self.rest = rest;
            self.line += 1;
            let code = line.split_once('#').map_or(line, |(code, _)| code).trim();
            if !code.is_empty() {
                return Some((self.line, code));
            }
        }
        None
    }
}

/// The keyword and the rest of a statement (any Unicode whitespace separates them).
fn split(statement: &str) -> (&str, &str) {
    statement
        .split_once(char::is_whitespace)
        .map_or((statement, ""), |(k, rest)| (k, rest.trim()))
}

/// Why a statement failed, and the word at fault.
type Failure<'a> = (MtlProblem, Option<&'a str>);

/// A number with the word it was read from.
type Word<'a> = (f64, &'a str);

/// The numbers of a statement's arguments with their words (at most 4 are kept; `found`
/// counts all).
fn numbers(args: &str) -> Result<([Word<'_>; 4], usize), Failure<'_>> {
    let mut out = [(0.0, ""); 4];
    let mut found = 0;
    for word in args.split_whitespace() {
        let x: f64 = word
            .parse()
            .map_err(|_| (MtlProblem::BadNumber, Some(word)))?;
        if let Some(slot) = out.get_mut(found) {
            *slot = (x, word);
        }
        found += 1;
    }
    Ok((out, found))
}

/// `value` as written for `field` in `T` ([`narrow`]).
fn checked<T: Real>(
    field: Field,
    index: Option<usize>,
    (x, word): Word<'_>,
) -> Result<T, Failure<'_>> {
    narrow(field, index, x).map_err(|e| (MtlProblem::Invalid(e), Some(word)))
}

/// `r g b`, or `r` for grey, each checked for `field`.
fn colour<T: Real>(field: Field, args: &str) -> Result<Spectrum<T, 3>, Failure<'_>> {
    if matches!(split(args).0, "spectral" | "xyz") {
        return Err((MtlProblem::Unsupported, None));
    }
    let rgb = match numbers(args)? {
        ([r, _, _, _], 1) => [r; 3],
        ([r, g, b, _], 3) => [r, g, b],
        (_, found) => return Err((MtlProblem::WrongCount { found }, None)),
    };
    let mut out = Spectrum::ZERO;
    for (band, value) in rgb.into_iter().enumerate() {
        out[band] = checked(field, Some(band), value)?;
    }
    Ok(out)
}

fn one(args: &str) -> Result<Word<'_>, Failure<'_>> {
    match numbers(args)? {
        ([x, ..], 1) => Ok(x),
        (_, found) => Err((MtlProblem::WrongCount { found }, None)),
    }
}

/// `d x` (also `d -halo x`) or `Tr x` (then `1 − x`, in f64 before `T`: f32 reads exactly
/// f64's value rounded), `x` in `[0, 1]`.
fn dissolve<T: Real>(args: &str, transparency: bool) -> Result<T, Failure<'_>> {
    let args = args.strip_prefix("-halo").map_or(args, str::trim_start);
    let bad = (MtlProblem::BadDissolve, Some(args));
    match numbers(args) {
        Ok(([(x, _), ..], 1)) if (0.0..=1.0).contains(&x) => {
            Ok(T::from_f64(if transparency { 1.0 - x } else { x }))
        }
        _ => Err(bad),
    }
}

/// A block's values while it is read, each checked at its statement.
struct Block<'a, T> {
    ka: Spectrum<T, 3>,
    kd: Spectrum<T, 3>,
    ks: Spectrum<T, 3>,
    ke: Spectrum<T, 3>,
    ns: Option<T>,
    illum: Option<u8>,
    d: Option<T>,
    tr: Option<T>,
    ignored: Ignored,
    /// The line and statement of the later of `Kd` and `Ks`, where `R_d + R_w` is refused.
    sum_at: Option<(usize, &'a str)>,
}

impl<'a, T: Real> Block<'a, T> {
    fn new() -> Self {
        Self {
            ka: Spectrum::ZERO,
            kd: Spectrum::ZERO,
            ks: Spectrum::ZERO,
            ke: Spectrum::ZERO,
            ns: None,
            illum: None,
            d: None,
            tr: None,
            ignored: Ignored::default(),
            sum_at: None,
        }
    }

    /// Takes one statement of the block.
    fn take(
        &mut self,
        line: usize,
        statement: &'a str,
        keyword: &str,
        args: &'a str,
    ) -> Result<(), Failure<'a>> {
        match keyword {
            "Ka" => self.ka = colour(Field::MaterialAmbient, args)?,
            "Kd" => self.kd = colour(Field::MaterialDiffuse, args)?,
            "Ks" => self.ks = colour(Field::MaterialSpecular, args)?,
            "Ke" => self.ke = colour(Field::MaterialEmission, args)?,
            "Ns" => self.ns = Some(checked(Field::MaterialShininess, None, one(args)?)?),
            "illum" => {
                let (x, word) = one(args)?;
                if !(0.0..=10.0).contains(&x) || x != libm::floor(x) {
                    return Err((MtlProblem::BadIllum, Some(word)));
                }
                #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                let n = x as u8; // an integer in [0, 10]
                self.illum = Some(n);
                self.ignored.illum_extras = n > 2;
            }
            "d" => self.d = Some(dissolve(args, false)?),
            "Tr" => self.tr = Some(dissolve(args, true)?),
            k if Map::from_keyword(k).is_some() => _ = texture::parse::<T>(args)?,
            k if k.starts_with("map_") => self.ignored.textures += 1,
            _ => self.ignored.statements += 1,
        }
        if matches!(keyword, "Kd" | "Ks") {
            self.sum_at = Some((line, statement));
        }
        Ok(())
    }

    fn finish(
        self,
        name: &'a str,
        line: usize,
        header: &'a str,
        lines: Lines<'a>,
    ) -> Result<Entry<'a, T>, MtlError<'a>> {
        let zero = Spectrum::ZERO;
        let (ka, kd, ks) = match self.illum {
            Some(0) => (self.kd, zero, zero),
            Some(1) => (self.ka, self.kd, zero),
            _ => (self.ka, self.kd, self.ks),
        };
        // Every value passed its statement's check (Ke's too); only R_d + R_w can be refused
        // here.
        let material = Material::new(ka, kd, ks, self.ns.unwrap_or(T::ONE))
            .and_then(|m| m.with_emission(self.ke));
        let material = material.map_err(|e| {
            let (line, statement) = self.sum_at.unwrap_or((line, header));
            MtlError {
                line,
                statement,
                value: None,
                problem: MtlProblem::Invalid(e),
            }
        })?;
        Ok(Entry {
            name,
            line,
            material,
            illum: self.illum,
            default_shininess: self.ns.is_none(),
            textures: Textures {
                lines,
                scalar: core::marker::PhantomData,
            },
            dissolve: self.d.or(self.tr),
            ignored: self.ignored,
        })
    }
}

impl<'a, T: Real> Iterator for Materials<'a, T> {
    type Item = Result<Entry<'a, T>, MtlError<'a>>;

    fn next(&mut self) -> Option<Self::Item> {
        let error = |line, statement, problem| MtlError {
            line,
            statement,
            value: None,
            problem,
        };
        // Find the block's newmtl (statements before the first one are errors; the block of
        // a nameless newmtl is skipped up to the next newmtl).
        let (name, line, header) = loop {
            let next = match self.next_name.take() {
                Some(next) => next,
                None => {
                    let (line, statement) = self.lines.next()?;
                    let (keyword, args) = split(statement);
                    if keyword != "newmtl" {
                        if self.started {
                            continue;
                        }
                        return Some(Err(error(line, statement, MtlProblem::OutsideMaterial)));
                    }
                    (args, line, statement)
                }
            };
            self.started = true;
            if next.0.is_empty() {
                return Some(Err(error(next.1, next.2, MtlProblem::MissingName)));
            }
            break next;
        };
        let start = self.lines;
        let mut block = Block::new();
        let mut failed = None;
        for (l, statement) in self.lines.by_ref() {
            let (keyword, args) = split(statement);
            if keyword == "newmtl" {
                self.next_name = Some((args, l, statement));
                break;
            }
            if let Err((problem, value)) = block.take(l, statement, keyword, args) {
                failed = failed.or(Some(MtlError {
                    line: l,
                    statement,
                    value,
                    problem,
                }));
            }
        }
        Some(match failed {
            Some(e) => Err(e),
            None => block.finish(name, line, header, start),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn errors(text: &str) -> MtlError<'_> {
        Materials::<f32>::new(text)
            .find_map(Result::err)
            .expect("an error")
    }

    #[test]
    fn every_problem_names_its_line_and_statement() {
        let e = errors("newmtl a\nKd 0.5 x 0.5\n");
        assert_eq!(
            (e.line, e.statement, e.problem),
            (2, "Kd 0.5 x 0.5", MtlProblem::BadNumber)
        );
        let e = errors("newmtl a\n\n  Ks 1 2  # two\n");
        assert_eq!(
            (e.line, e.problem),
            (3, MtlProblem::WrongCount { found: 2 })
        );
        assert_eq!(e.statement, "Ks 1 2");
        assert_eq!(errors("Kd 1 1 1\n").problem, MtlProblem::OutsideMaterial);
        assert_eq!(errors("newmtl\n").problem, MtlProblem::MissingName);
        assert_eq!(
            errors("newmtl a\nillum 2.5\n").problem,
            MtlProblem::BadIllum
        );
        assert_eq!(errors("newmtl a\nillum 11\n").problem, MtlProblem::BadIllum);
        assert_eq!(
            errors("newmtl a\nKa spectral x.rfl\n").problem,
            MtlProblem::Unsupported
        );
        let e = errors("newmtl a\nKs 0 0 0\nKd 0.5 -1 0\n");
        assert_eq!(
            (e.line, e.statement, e.value),
            (3, "Kd 0.5 -1 0", Some("-1")),
            "a rejected value stands at its own statement"
        );
        let MtlProblem::Invalid(inner) = e.problem else {
            panic!("{e}")
        };
        assert_eq!(
            (inner.field(), inner.index()),
            (Field::MaterialDiffuse, Some(1))
        );
        assert_eq!(
            e.to_string(),
            "line 3 (`Kd 0.5 -1 0`), `-1`: the material's diffuse coefficient R_d in band 1 is \
             -1, but it must not be negative"
        );
        let e = errors("newmtl a\nNs nan\n");
        assert!(
            matches!(e.problem, MtlProblem::Invalid(i) if i.field() == Field::MaterialShininess)
        );
        assert_eq!((e.line, e.value), (2, Some("nan")));
        // R_d + R_w above the limit, each valid alone: at the later of Kd and Ks.
        let e = errors("newmtl a\nKd 4e18\nNs 2\nKs 4e18 0 0\nillum 2\n");
        assert_eq!((e.line, e.statement, e.value), (4, "Ks 4e18 0 0", None));
        assert!(
            matches!(e.problem, MtlProblem::Invalid(i) if i.field() == Field::MaterialReflectance)
        );
    }

    /// A nameless `newmtl` is an error of its own, wherever it stands, and its statements
    /// belong to no material (not to the one before it).
    #[test]
    fn a_nameless_newmtl_ends_the_block_before_it() {
        let mut m = Materials::<f32>::new("newmtl a\nKd 1\nnewmtl\nKd 0.5\nnewmtl b\nKd 0.25\n");
        let a = m.next().unwrap().unwrap();
        assert_eq!((a.name, a.material.diffuse().0), ("a", [1.0; 3]));
        let e = m.next().unwrap().unwrap_err();
        assert_eq!((e.line, e.problem), (3, MtlProblem::MissingName));
        let b = m.next().unwrap().unwrap();
        assert_eq!((b.name, b.material.diffuse().0), ("b", [0.25; 3]));
        assert!(m.next().is_none());
    }

    #[test]
    fn a_failed_block_does_not_stop_the_next() {
        let mut m = Materials::<f64>::new("newmtl a\nKd x\nnewmtl b\nKd 0.25\n");
        assert!(m.next().unwrap().is_err());
        let b = m.next().unwrap().unwrap();
        assert_eq!((b.name, b.line), ("b", 3));
        assert_eq!(<[f64; 3]>::from(b.material.diffuse()), [0.25; 3]);
        assert!(m.next().is_none());
    }

    #[test]
    fn illum_decides_the_terms() {
        let read = |t: &'static str| Materials::<f32>::new(t).next().unwrap().unwrap();
        let base = "newmtl m\nKa 0.1 0.1 0.1\nKd 0.5 0.5 0.5\nKs 0.25 0.25 0.25\nNs 8\n";
        let zero = read("newmtl m\nKa 0.1 0.1 0.1\nKd 0.5 0.5 0.5\nKs 0.25 0.25 0.25\nillum 0\n");
        assert_eq!(<[f32; 3]>::from(zero.material.ambient()), [0.5; 3]);
        assert!(zero.material.diffuse().is_zero() && zero.material.specular().is_zero());
        let one = read("newmtl m\nKa 0.1 0.1 0.1\nKd 0.5 0.5 0.5\nKs 0.25 0.25 0.25\nillum 1\n");
        assert_eq!(<[f32; 3]>::from(one.material.ambient()), [0.1; 3]);
        assert!(one.material.specular().is_zero());
        let two = read("newmtl m\nKs 0.25 0.25 0.25\nillum 2\nNs 0\n");
        assert_eq!(
            (two.material.shininess(), two.default_shininess),
            (0.0, false)
        );
        let four = read("newmtl m\nKs 0.25 0.25 0.25\nillum 4\n");
        assert!(four.ignored.illum_extras && four.default_shininess);
        assert_eq!(four.material.shininess(), 1.0);
        let none = read(base);
        assert_eq!((none.illum, none.material.shininess()), (None, 8.0));
        assert_eq!(<[f32; 3]>::from(none.material.specular()), [0.25; 3]);
    }
}
