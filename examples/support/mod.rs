//! What the examples share.

/// Linear intensity → 8-bit sRGB (IEC 61966-2-1's piecewise curve), clamped to `[0, 1]` first.
pub fn encode_srgb(linear: f32) -> u8 {
    let l = linear.clamp(0.0, 1.0);
    let s = if l <= 0.003_130_8 {
        12.92 * l
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    };
    (s * 255.0 + 0.5) as u8
}
