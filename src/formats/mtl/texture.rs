//! Texture statements: `map_Kd -s 2 2 1 wood grain.png` — which map, its options, its file.

use super::{Failure, MtlProblem};
use crate::Real;

/// Which map a texture statement gives, by its keyword.
///
/// | keyword | map |
/// | --- | --- |
/// | `map_Ka` | [`Ambient`](Self::Ambient): `R_a` per texel |
/// | `map_Kd` | [`Diffuse`](Self::Diffuse): `R_d` per texel |
/// | `map_Ks` | [`Specular`](Self::Specular): `R_w` per texel |
/// | `map_Ns` (also `map_ns`, `map_NS`, as tobj reads them) | [`Shininess`](Self::Shininess): ν per texel |
/// | `map_d` | [`Dissolve`](Self::Dissolve) |
/// | `map_bump`, `map_Bump`, `bump` | [`Bump`](Self::Bump): a height map (it changes `n`) |
/// | `disp` | [`Displacement`](Self::Displacement) |
/// | `decal` | [`Decal`](Self::Decal) |
/// | `refl` | [`Reflection`](Self::Reflection) |
/// | `map_Ke` | [`Emission`](Self::Emission) |
/// | `map_Pr`, `map_Pm`, `map_Ps` | [`Roughness`](Self::Roughness), [`Metallic`](Self::Metallic), [`Sheen`](Self::Sheen) (the PBR extension) |
/// | `norm` | [`Normal`](Self::Normal): a normal map (the PBR extension) |
///
/// ```
/// use phong::mtl::Map;
/// assert_eq!(Map::from_keyword("map_Bump"), Some(Map::Bump));
/// assert_eq!(Map::Bump.keyword(), "map_bump");
/// assert_eq!(Map::from_keyword("map_Kn"), None); // not a map of the format or its PBR extension
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Map {
    /// `map_Ka`.
    Ambient,
    /// `map_Kd`.
    Diffuse,
    /// `map_Ks`.
    Specular,
    /// `map_Ns`.
    Shininess,
    /// `map_d`.
    Dissolve,
    /// `map_bump` or `bump`.
    Bump,
    /// `disp`.
    Displacement,
    /// `decal`.
    Decal,
    /// `refl`.
    Reflection,
    /// `map_Ke`.
    Emission,
    /// `map_Pr`.
    Roughness,
    /// `map_Pm`.
    Metallic,
    /// `map_Ps`.
    Sheen,
    /// `norm`.
    Normal,
}

impl Map {
    /// The map a keyword names (the table above), or `None`.
    #[must_use]
    pub fn from_keyword(keyword: &str) -> Option<Self> {
        Some(match keyword {
            "map_Ka" => Self::Ambient,
            "map_Kd" => Self::Diffuse,
            "map_Ks" => Self::Specular,
            "map_Ns" | "map_ns" | "map_NS" => Self::Shininess,
            "map_d" => Self::Dissolve,
            "map_bump" | "map_Bump" | "bump" => Self::Bump,
            "disp" => Self::Displacement,
            "decal" => Self::Decal,
            "refl" => Self::Reflection,
            "map_Ke" => Self::Emission,
            "map_Pr" => Self::Roughness,
            "map_Pm" => Self::Metallic,
            "map_Ps" => Self::Sheen,
            "norm" => Self::Normal,
            _ => return None,
        })
    }

    /// The keyword as the format writes it (the first of the table's row).
    #[must_use]
    pub const fn keyword(self) -> &'static str {
        match self {
            Self::Ambient => "map_Ka",
            Self::Diffuse => "map_Kd",
            Self::Specular => "map_Ks",
            Self::Shininess => "map_Ns",
            Self::Dissolve => "map_d",
            Self::Bump => "map_bump",
            Self::Displacement => "disp",
            Self::Decal => "decal",
            Self::Reflection => "refl",
            Self::Emission => "map_Ke",
            Self::Roughness => "map_Pr",
            Self::Metallic => "map_Pm",
            Self::Sheen => "map_Ps",
            Self::Normal => "norm",
        }
    }
}

/// The channel of the image that a scalar map reads (`-imfchan`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Channel {
    /// `r`.
    Red,
    /// `g`.
    Green,
    /// `b`.
    Blue,
    /// `m`: matte.
    Matte,
    /// `l`: luminance.
    Luminance,
    /// `z`: depth.
    Depth,
}

impl Channel {
    const ALL: [Self; 6] = [
        Self::Red,
        Self::Green,
        Self::Blue,
        Self::Matte,
        Self::Luminance,
        Self::Depth,
    ];

    /// The letter as written after `-imfchan`.
    #[must_use]
    pub const fn word(self) -> &'static str {
        match self {
            Self::Red => "r",
            Self::Green => "g",
            Self::Blue => "b",
            Self::Matte => "m",
            Self::Luminance => "l",
            Self::Depth => "z",
        }
    }
}

/// How a reflection map is projected (`-type`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Projection {
    /// `sphere`.
    Sphere,
    /// `cube_top`.
    CubeTop,
    /// `cube_bottom`.
    CubeBottom,
    /// `cube_front`.
    CubeFront,
    /// `cube_back`.
    CubeBack,
    /// `cube_left`.
    CubeLeft,
    /// `cube_right`.
    CubeRight,
}

impl Projection {
    const ALL: [Self; 7] = [
        Self::Sphere,
        Self::CubeTop,
        Self::CubeBottom,
        Self::CubeFront,
        Self::CubeBack,
        Self::CubeLeft,
        Self::CubeRight,
    ];

    /// The word as written after `-type`.
    #[must_use]
    pub const fn word(self) -> &'static str {
        match self {
            Self::Sphere => "sphere",
            Self::CubeTop => "cube_top",
            Self::CubeBottom => "cube_bottom",
            Self::CubeFront => "cube_front",
            Self::CubeBack => "cube_back",
            Self::CubeLeft => "cube_left",
            Self::CubeRight => "cube_right",
        }
    }
}

/// A texture option, as an error names it ([`MtlProblem::TextureOption`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum TextureOption {
    /// `-blendu on|off`.
    BlendU,
    /// `-blendv on|off`.
    BlendV,
    /// `-cc on|off`.
    ColorCorrection,
    /// `-clamp on|off`.
    Clamp,
    /// `-bm mult`.
    BumpMultiplier,
    /// `-boost value`.
    Boost,
    /// `-mm base [gain]`.
    Range,
    /// `-o u [v [w]]`.
    Offset,
    /// `-s u [v [w]]`.
    Scale,
    /// `-t u [v [w]]`.
    Turbulence,
    /// `-texres resolution`.
    Resolution,
    /// `-imfchan r|g|b|m|l|z`.
    Channel,
    /// `-type sphere|cube_…`.
    Projection,
    /// `-colorspace name`.
    ColorSpace,
}

impl TextureOption {
    const ALL: [Self; 14] = [
        Self::BlendU,
        Self::BlendV,
        Self::ColorCorrection,
        Self::Clamp,
        Self::BumpMultiplier,
        Self::Boost,
        Self::Range,
        Self::Offset,
        Self::Scale,
        Self::Turbulence,
        Self::Resolution,
        Self::Channel,
        Self::Projection,
        Self::ColorSpace,
    ];

    /// The option as written: `-blendu`, `-bm`, ….
    #[must_use]
    pub const fn flag(self) -> &'static str {
        match self {
            Self::BlendU => "-blendu",
            Self::BlendV => "-blendv",
            Self::ColorCorrection => "-cc",
            Self::Clamp => "-clamp",
            Self::BumpMultiplier => "-bm",
            Self::Boost => "-boost",
            Self::Range => "-mm",
            Self::Offset => "-o",
            Self::Scale => "-s",
            Self::Turbulence => "-t",
            Self::Resolution => "-texres",
            Self::Channel => "-imfchan",
            Self::Projection => "-type",
            Self::ColorSpace => "-colorspace",
        }
    }

    /// What its value must be, as an error says it.
    #[must_use]
    pub const fn expects(self) -> &'static str {
        match self {
            Self::BlendU | Self::BlendV | Self::ColorCorrection | Self::Clamp => "on or off",
            Self::BumpMultiplier => "a finite number",
            Self::Boost => "a finite number, not negative",
            Self::Range => "one or two finite numbers (base, gain)",
            Self::Offset | Self::Scale | Self::Turbulence => "one to three finite numbers",
            Self::Resolution => "a whole number from 1",
            Self::Channel => "one of r, g, b, m, l, z",
            Self::Projection => {
                "sphere, cube_top, cube_bottom, cube_front, cube_back, cube_left or cube_right"
            }
            Self::ColorSpace => "a name",
        }
    }

    fn from_flag(word: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|o| o.flag() == word)
    }
}

/// A texture statement's options, with the format's defaults for those not given.
///
/// Numbers are read as written and rounded to `T` once; each must be finite in `T`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct TextureOptions<'a, T> {
    /// `-blendu`: blend textures horizontally (default on).
    pub blend_u: bool,
    /// `-blendv`: blend textures vertically (default on).
    pub blend_v: bool,
    /// `-cc`: colour correction (default off).
    pub color_correction: bool,
    /// `-clamp`: clamp texture coordinates to `[0, 1]` instead of repeating (default off).
    pub clamp: bool,
    /// `-bm`: the bump multiplier (default 1).
    pub bump_multiplier: T,
    /// `-boost`: mip-map sharpening, if given (not negative).
    pub boost: Option<T>,
    /// `-mm base gain`: the value range, texel `x` becomes `base + gain·x` (default 0 and 1).
    pub base_gain: [T; 2],
    /// `-o`: the texture coordinates' offset (default 0 0 0).
    pub offset: [T; 3],
    /// `-s`: the texture coordinates' scale (default 1 1 1).
    pub scale: [T; 3],
    /// `-t`: turbulence (default 0 0 0).
    pub turbulence: [T; 3],
    /// `-texres`: the resolution to create, if given.
    pub resolution: Option<u32>,
    /// `-imfchan`: the channel a scalar map reads, if given (the format's default is
    /// luminance for `bump` and matte for `decal`).
    pub channel: Option<Channel>,
    /// `-type`: a reflection map's projection, if given.
    pub projection: Option<Projection>,
    /// `-colorspace` (tinyobjloader's extension), if given, as written.
    pub colorspace: Option<&'a str>,
}

impl<T: Real> TextureOptions<'_, T> {
    /// The format's defaults.
    #[must_use]
    pub fn new() -> Self {
        Self {
            blend_u: true,
            blend_v: true,
            color_correction: false,
            clamp: false,
            bump_multiplier: T::ONE,
            boost: None,
            base_gain: [T::ZERO, T::ONE],
            offset: [T::ZERO; 3],
            scale: [T::ONE; 3],
            turbulence: [T::ZERO; 3],
            resolution: None,
            channel: None,
            projection: None,
            colorspace: None,
        }
    }
}

impl<T: Real> Default for TextureOptions<'_, T> {
    fn default() -> Self {
        Self::new()
    }
}

/// One texture statement of a block.
///
/// ```
/// use phong::mtl::{Map, Materials};
/// let text = "newmtl wood\nKd 1 1 1\nmap_Kd -s 2 2 -clamp on old oak.png\nbump floor.png -bm 0.5\n";
/// let wood = Materials::<f32>::new(text).next().unwrap()?;
/// let mut maps = wood.textures;
/// let kd = maps.next().unwrap();
/// assert_eq!((kd.map, kd.file, kd.line), (Map::Diffuse, "old oak.png", 3)); // spaces kept
/// assert_eq!(kd.options.scale, [2.0, 2.0, 1.0]);
/// assert!(kd.options.clamp);
/// let bump = maps.next().unwrap();
/// assert_eq!((bump.map, bump.file, bump.options.bump_multiplier), (Map::Bump, "floor.png", 0.5));
/// assert!(maps.next().is_none());
/// # Ok::<(), phong::mtl::MtlError<'static>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Texture<'a, T> {
    /// Which map.
    pub map: Map,
    /// The line of the statement, from 1.
    pub line: usize,
    /// The keyword as written (`map_Bump`, `bump`, …).
    pub keyword: &'a str,
    /// Everything after the keyword, as written (what tobj keeps as the texture's name).
    pub args: &'a str,
    /// The file name, spaces inside it kept.
    pub file: &'a str,
    /// The options.
    pub options: TextureOptions<'a, T>,
}

/// The next word of `s` and the text after it (any Unicode whitespace separates words).
fn word(s: &str) -> (&str, &str) {
    let s = s.trim_start();
    let end = s.find(char::is_whitespace).unwrap_or(s.len());
    s.split_at(end)
}

/// The error for `option` at `word` (none where the value is missing).
fn bad(option: TextureOption, word: &str) -> Failure<'_> {
    (
        MtlProblem::TextureOption(option),
        (!word.is_empty()).then_some(word),
    )
}

/// Whether `word` is a number: finite as written (in f64, whatever `T` is, so that f32 and
/// f64 split a statement the same way).
fn is_number(word: &str) -> bool {
    word.parse::<f64>().is_ok_and(f64::is_finite)
}

/// A number for `option`, finite in `T`.
fn number<T: Real>(option: TextureOption, word: &str) -> Result<T, Failure<'_>> {
    let bad = bad(option, word);
    let x: f64 = word.parse().map_err(|_| bad)?;
    let t = T::from_f64(x);
    if t.is_finite() { Ok(t) } else { Err(bad) }
}

/// The value of one option (its flag already read), into `o`; returns the text after it.
fn value<'a, T: Real>(
    option: TextureOption,
    rest: &'a str,
    o: &mut TextureOptions<'a, T>,
) -> Result<&'a str, Failure<'a>> {
    let (w, after) = word(rest);
    let bad = bad(option, w);
    let switch = || match w {
        "on" => Ok(true),
        "off" => Ok(false),
        _ => Err(bad),
    };
    // One to `N` numbers into `out` (the rest keep their defaults): the first must be one;
    // the others are taken while the words are numbers (each then finite in `T`).
    let numbers = |out: &mut [T], mut rest: &'a str| -> Result<&'a str, Failure<'a>> {
        for (k, slot) in out.iter_mut().enumerate() {
            let (w, after) = word(rest);
            if k > 0 && !is_number(w) {
                break;
            }
            *slot = number(option, w)?;
            rest = after;
        }
        Ok(rest)
    };
    match option {
        TextureOption::BlendU => o.blend_u = switch()?,
        TextureOption::BlendV => o.blend_v = switch()?,
        TextureOption::ColorCorrection => o.color_correction = switch()?,
        TextureOption::Clamp => o.clamp = switch()?,
        TextureOption::BumpMultiplier => o.bump_multiplier = number(option, w)?,
        TextureOption::Boost => {
            let x: T = number(option, w)?;
            if x < T::ZERO {
                return Err(bad);
            }
            o.boost = Some(x);
        }
        TextureOption::Range => return numbers(&mut o.base_gain, rest),
        TextureOption::Offset => return numbers(&mut o.offset, rest),
        TextureOption::Scale => return numbers(&mut o.scale, rest),
        TextureOption::Turbulence => return numbers(&mut o.turbulence, rest),
        TextureOption::Resolution => match w.parse::<u32>() {
            Ok(n) if n >= 1 => o.resolution = Some(n),
            _ => return Err(bad),
        },
        TextureOption::Channel => {
            let c = Channel::ALL.into_iter().find(|c| c.word() == w);
            o.channel = Some(c.ok_or(bad)?);
        }
        TextureOption::Projection => {
            let p = Projection::ALL.into_iter().find(|p| p.word() == w);
            o.projection = Some(p.ok_or(bad)?);
        }
        TextureOption::ColorSpace if !w.is_empty() => o.colorspace = Some(w),
        TextureOption::ColorSpace => return Err(bad),
    }
    Ok(after)
}

/// Options as long as the next word is a flag; returns the text from the first other word.
fn options<'a, T: Real>(
    mut rest: &'a str,
    o: &mut TextureOptions<'a, T>,
) -> Result<&'a str, Failure<'a>> {
    loop {
        let (w, after) = word(rest);
        let Some(option) = TextureOption::from_flag(w) else {
            if w.starts_with('-') && w.len() > 1 {
                return Err((MtlProblem::UnknownTextureOption, Some(w)));
            }
            return Ok(rest.trim_start());
        };
        rest = value(option, after, o)?;
    }
}

/// A texture statement's arguments: options, the file name (which may contain spaces), and
/// options after it. The options after the name are the shortest tail of the line that reads
/// entirely as options (decided in f64, so that the split does not depend on `T`; its
/// numbers must then be finite in `T`); without one, the name runs to the end of the line.
pub(super) fn parse<T: Real>(args: &str) -> Result<(&str, TextureOptions<'_, T>), Failure<'_>> {
    let mut o = TextureOptions::new();
    let file = options(args, &mut o)?;
    if file.is_empty() {
        return Err((MtlProblem::MissingTextureFile, None));
    }
    // Each later word that is a flag may start the trailing options.
    let mut at = word(file).0.len();
    while at < file.len() {
        let (w, _) = word(&file[at..]);
        let start = file.len() - file[at..].trim_start().len();
        let tail = &file[start..];
        if TextureOption::from_flag(w).is_some()
            && options(tail, &mut TextureOptions::<f64>::new()).is_ok_and(str::is_empty)
        {
            options(tail, &mut o)?;
            return Ok((file[..start].trim_end(), o));
        }
        at = start + w.len();
    }
    Ok((file, o))
}

/// The texture statements of one block, in order, without allocation: the block's text read
/// again (every statement was checked when the block was read).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Textures<'a, T> {
    pub(super) lines: super::Lines<'a>,
    pub(super) scalar: core::marker::PhantomData<T>,
}

impl<'a, T: Real> Iterator for Textures<'a, T> {
    type Item = Texture<'a, T>;

    fn next(&mut self) -> Option<Self::Item> {
        while let Some((line, statement)) = self.lines.next() {
            let (keyword, args) = super::split(statement);
            if keyword == "newmtl" {
                self.lines = super::Lines::EMPTY;
                return None;
            }
            let Some(map) = Map::from_keyword(keyword) else {
                continue;
            };
            if let Ok((file, options)) = parse(args) {
                return Some(Texture {
                    map,
                    line,
                    keyword,
                    args,
                    file,
                    options,
                });
            }
        }
        None
    }
}
