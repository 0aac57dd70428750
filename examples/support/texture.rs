//! Texture maps for the obj example: PNG images decoded to linear values, sampled with
//! bilinear filtering at texture coordinates transformed by an MTL statement's `-s`/`-o`
//! options and wrapped (or clamped, `-clamp on`).

use phong::mtl::{Channel, Texture};

/// A decoded map: `channels` 8-bit codes per texel, rows from the top, and the linear value
/// of each code (the codes stay 8-bit: a quarter of the memory traffic of floats).
pub struct Map {
    width: usize,
    height: usize,
    channels: usize,
    texels: Vec<u8>,
    linear: [f32; 256],
    scale: [f32; 2],
    offset: [f32; 2],
    clamp: bool,
    /// For a scalar read: which channel.
    channel: usize,
}

/// `⌊x⌋` for `|x| < 2³¹`, without a call to `floorf` (which the default x86-64 target has
/// no instruction for).
fn floor(x: f32) -> f32 {
    let i = x as i32 as f32;
    if i > x { i - 1.0 } else { i }
}

/// sRGB's transfer function, inverted: an 8-bit code to linear light.
fn srgb_to_linear(code: u8) -> f32 {
    let c = f32::from(code) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

impl Map {
    /// Loads the statement's file from `dir`, with its options. Colour maps (`srgb`) are
    /// decoded from sRGB unless the statement says `-colorspace linear`; data maps
    /// (specular, height) are linear unless it says `-colorspace sRGB`.
    pub fn load(
        dir: &std::path::Path,
        t: &Texture<'_, f32>,
        srgb: bool,
    ) -> Result<Self, Box<dyn std::error::Error>> {
        let path = dir.join(t.file);
        let file = std::fs::File::open(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut reader = png::Decoder::new(std::io::BufReader::new(file)).read_info()?;
        let mut buf = vec![0; reader.output_buffer_size().ok_or("image too large")?];
        let info = reader.next_frame(&mut buf)?;
        if info.bit_depth != png::BitDepth::Eight {
            return Err(format!("{}: only 8-bit images are read here", path.display()).into());
        }
        let channels = info.color_type.samples();
        let srgb = match t.options.colorspace {
            Some(c) if c.eq_ignore_ascii_case("linear") => false,
            Some(c) if c.eq_ignore_ascii_case("srgb") => true,
            _ => srgb,
        };
        let decode = |code: u8| {
            if srgb {
                srgb_to_linear(code)
            } else {
                f32::from(code) / 255.0
            }
        };
        let o = &t.options;
        let channel = match o.channel {
            Some(Channel::Green) => 1,
            Some(Channel::Blue) => 2,
            _ => 0, // red, luminance of a grey image, matte: the first channel
        };
        Ok(Self {
            width: info.width as usize,
            height: info.height as usize,
            channels,
            texels: buf[..info.buffer_size()].to_vec(),
            linear: core::array::from_fn(|c| decode(c as u8)),
            scale: [o.scale[0], o.scale[1]],
            offset: [o.offset[0], o.offset[1]],
            clamp: o.clamp,
            channel: channel.min(channels - 1),
        })
    }

    /// The texel coordinates of texture coordinates `uv` (`v` up, as OBJ writes it): the
    /// statement's scale and offset applied, wrapped or clamped.
    fn texel(&self, uv: [f32; 2]) -> (f32, f32) {
        let u = uv[0] * self.scale[0] + self.offset[0];
        let v = uv[1] * self.scale[1] + self.offset[1];
        let (u, v) = if self.clamp {
            (u.clamp(0.0, 1.0), v.clamp(0.0, 1.0))
        } else {
            (u - floor(u), v - floor(v))
        };
        (
            u * self.width as f32 - 0.5,
            (1.0 - v) * self.height as f32 - 0.5,
        )
    }

    /// Texel `(x, y)`'s channel `c` for `x`, `y` at most one texel outside the image,
    /// wrapped or clamped at the edges.
    fn at(&self, x: isize, y: isize, c: usize) -> f32 {
        let (w, h) = (self.width as isize, self.height as isize);
        let edge = |i: isize, n: isize| match (self.clamp, i) {
            (true, _) => i.clamp(0, n - 1),
            (false, i) if i < 0 => i + n,
            (false, i) if i >= n => i - n,
            (false, i) => i,
        };
        let (x, y) = (edge(x, w) as usize, edge(y, h) as usize);
        self.linear[usize::from(self.texels[(y * self.width + x) * self.channels + c])]
    }

    /// Bilinear filtering of channel `c` at `uv`.
    fn bilinear(&self, uv: [f32; 2], c: usize) -> f32 {
        let (x, y) = self.texel(uv);
        let (x0, y0) = (floor(x), floor(y));
        let (fx, fy) = (x - x0, y - y0);
        let (x0, y0) = (x0 as isize, y0 as isize);
        let top = self.at(x0, y0, c) * (1.0 - fx) + self.at(x0 + 1, y0, c) * fx;
        let bottom = self.at(x0, y0 + 1, c) * (1.0 - fx) + self.at(x0 + 1, y0 + 1, c) * fx;
        top * (1.0 - fy) + bottom * fy
    }

    /// The colour at `uv` (a grey image gives its value in every band).
    pub fn rgb(&self, uv: [f32; 2]) -> [f32; 3] {
        core::array::from_fn(|band| self.bilinear(uv, band.min(self.channels - 1)))
    }

    /// The scalar at `uv` (the `-imfchan` channel).
    pub fn scalar(&self, uv: [f32; 2]) -> f32 {
        self.bilinear(uv, self.channel)
    }

    /// The scalar's derivatives with respect to the texture coordinates at `uv` (central
    /// differences one texel apart), for a bump map; per unit of `u` and `v` before `-s`.
    pub fn gradient(&self, uv: [f32; 2]) -> [f32; 2] {
        let (du, dv) = (1.0 / self.width as f32, 1.0 / self.height as f32);
        let (su, sv) = (du / self.scale[0], dv / self.scale[1]);
        let h = |u: f32, v: f32| self.scalar([u, v]);
        [
            (h(uv[0] + su, uv[1]) - h(uv[0] - su, uv[1])) / (2.0 * su),
            (h(uv[0], uv[1] + sv) - h(uv[0], uv[1] - sv)) / (2.0 * sv),
        ]
    }
}
