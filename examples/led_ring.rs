//! A ring of 60 LEDs lit by a point light orbiting it (clamped attenuation) and a dim fixed
//! directional light, drawn frame after frame as ANSI true-colour blocks in the terminal.
//!
//! The scene is `firmware/src/scene.rs`, the very file the firmware runs on the chip, so what
//! you see is what the LEDs get (converted from linear PWM duty to sRGB for the terminal).
//!
//! `cargo run --release --example led_ring [-- --frames N]` (default: 96 frames, about 4 s).

#[path = "../firmware/src/scene.rs"]
#[allow(dead_code, reason = "the firmware uses parts the example does not")]
mod scene;

use phong::Full;
use std::io::Write;
use std::time::Duration;

/// Terminal cells (each two characters wide, so the ring looks round); the ring's perimeter of
/// about 75 cells holds the 60 LEDs without two sharing a cell.
const ROWS: usize = 25;
const COLS: usize = 25;
const FRAME_TIME: Duration = Duration::from_millis(40);

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let frames = parse_frames()?;
    let cells: Vec<(usize, usize)> = (0..scene::LEDS).map(cell).collect();
    let distinct: std::collections::BTreeSet<_> = cells.iter().collect();
    assert_eq!(
        distinct.len(),
        scene::LEDS,
        "two LEDs share a terminal cell"
    );
    let mut out = std::io::stdout().lock();
    let mut ring: scene::Frame = [[0; 3]; scene::LEDS];
    for f in 0..frames {
        scene::shade_frame::<Full>(f, &mut ring);
        if f > 0 {
            write!(out, "\x1b[{}A", ROWS + 1)?; // back to the top of the previous frame
        }
        let mut grid = vec![vec![None; COLS]; ROWS];
        for (&(r, c), &px) in cells.iter().zip(&ring) {
            grid[r][c] = Some(px);
        }
        for row in &grid {
            for cell in row {
                match cell {
                    Some(px) => {
                        let [r, g, b] = px.map(duty_to_srgb);
                        write!(out, "\x1b[38;2;{r};{g};{b}m██")?;
                    }
                    None => write!(out, "  ")?,
                }
            }
            writeln!(out, "\x1b[0m")?;
        }
        let light = scene::moving_light(f);
        writeln!(
            out,
            "frame {:>4}/{frames}  light at ({:+.2}, {:+.2}, {:+.2})",
            f + 1,
            light.x,
            light.y,
            light.z
        )?;
        out.flush()?;
        std::thread::sleep(FRAME_TIME);
    }
    Ok(())
}

/// `--frames N`, default 96.
fn parse_frames() -> Result<u32, String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.as_slice() {
        [] => Ok(96),
        [flag, n] if flag == "--frames" => n.parse().map_err(|e| format!("--frames {n}: {e}")),
        _ => Err("usage: led_ring [--frames N]".to_owned()),
    }
}

/// The terminal cell of LED `i`.
fn cell(i: usize) -> (usize, usize) {
    let (p, _) = scene::led(i);
    let r = ((1.0 - p.y) * 0.5 * (ROWS - 1) as f32).round() as usize;
    let c = ((1.0 + p.x) * 0.5 * (COLS - 1) as f32).round() as usize;
    (r, c)
}

/// An LED's linear PWM duty as an sRGB terminal colour.
fn duty_to_srgb(duty: u8) -> u8 {
    phong::srgb::encode_u8(f32::from(duty) / 255.0)
}
