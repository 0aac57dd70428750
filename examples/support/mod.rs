//! What the examples share.

/// Writes 8-bit RGB pixels (row-major, `width × height × 3` bytes) as a PNG file.
pub fn write_png(
    path: &str,
    width: usize,
    height: usize,
    rgb: &[u8],
) -> Result<(), Box<dyn std::error::Error>> {
    let file = std::fs::File::create(path).map_err(|e| format!("{path}: {e}"))?;
    let file = std::io::BufWriter::new(file);
    let mut encoder = png::Encoder::new(file, u32::try_from(width)?, u32::try_from(height)?);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.write_header()?.write_image_data(rgb)?;
    Ok(())
}
