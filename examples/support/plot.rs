//! A small SVG plotter for the accuracy example: error against time on log-log axes, with the
//! Pareto front marked. Kept here, not in a plotting crate: it needs lines, circles, text and
//! log ticks only, and `plotters` (even with only its SVG backend) would add a dozen crates to
//! the dev build for that.

use std::fmt::Write as _;

/// One measured configuration.
pub struct Point<'a> {
    /// Its name in the legend.
    pub label: &'a str,
    /// Its series (`"f32"` or `"f64"`: drawn black or blue).
    pub series: &'a str,
    /// ns per evaluation.
    pub time: f64,
    /// Its maximum error.
    pub error: f64,
}

/// Error against time on log-log axes; the Pareto front (no other point both faster and more
/// accurate) is drawn as a line and its points filled. Points are numbered; the legend on the
/// right names them with their figures.
pub fn error_against_time(title: &str, points: &[Point<'_>]) -> String {
    let (w, h, left, right, top, bottom) = (900.0, 500.0, 80.0, 330.0, 40.0, 60.0);
    let floor = 1e-17; // an error of 0 (the reference itself) is drawn here
    let pts: Vec<(f64, f64, &Point<'_>)> = points
        .iter()
        .map(|r| (r.time, r.error.max(floor), r))
        .collect();
    let (tmin, tmax) = pts
        .iter()
        .fold((f64::MAX, 0.0f64), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let (xl, xh) = ((tmin / 1.15).log10(), (tmax * 1.15).log10());
    let (el, eh) = (
        pts.iter()
            .map(|p| p.1)
            .fold(f64::MAX, f64::min)
            .log10()
            .floor(),
        pts.iter().map(|p| p.1).fold(0.0, f64::max).log10().ceil(),
    );
    let x = |t: f64| left + (t.log10() - xl) / (xh - xl) * (w - left - right);
    let y = |e: f64| top + (eh - e.log10()) / (eh - el) * (h - top - bottom);
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{left}\" y=\"22\" font-size=\"15\">{title}</text>\n"
    );
    // Time ticks on the 1-2-5 sequence (and every 10 in between when the range is narrow).
    let mut ticks = Vec::new();
    for d in (xl.floor() as i32)..=(xh.ceil() as i32) {
        for m in [1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0] {
            let t = m * 10f64.powi(d);
            if t.log10() >= xl && t.log10() <= xh {
                ticks.push(t);
            }
        }
    }
    for t in ticks {
        let px = x(t);
        let _ = writeln!(
            s,
            "<line x1=\"{px:.1}\" y1=\"{top}\" x2=\"{px:.1}\" y2=\"{}\" stroke=\"#ddd\"/><text x=\"{px:.1}\" y=\"{}\" text-anchor=\"middle\">{t}</text>",
            h - bottom,
            h - bottom + 18.0
        );
    }
    for d in el as i32..=eh as i32 {
        let py = y(10f64.powi(d));
        let _ = writeln!(
            s,
            "<line x1=\"{left}\" y1=\"{py:.1}\" x2=\"{}\" y2=\"{py:.1}\" stroke=\"#ddd\"/><text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">1e{d}</text>",
            w - right,
            left - 6.0,
            py + 4.0
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">ns per evaluation (log)</text>",
        (left + w - right) / 2.0,
        h - 14.0
    );
    let _ = writeln!(
        s,
        "<text x=\"16\" y=\"{0}\" transform=\"rotate(-90 16 {0})\" text-anchor=\"middle\">max abs error vs exact f64 (log; 0 drawn at 1e-17)</text>",
        (top + h - bottom) / 2.0
    );
    let mut front: Vec<&(f64, f64, &Point<'_>)> = pts
        .iter()
        .filter(|p| {
            !pts.iter()
                .any(|q| (q.0 < p.0 && q.1 <= p.1) || (q.0 <= p.0 && q.1 < p.1))
        })
        .collect();
    front.sort_by(|a, b| a.0.total_cmp(&b.0));
    let path: Vec<String> = front
        .iter()
        .map(|p| format!("{:.1},{:.1}", x(p.0), y(p.1)))
        .collect();
    let _ = writeln!(
        s,
        "<polyline points=\"{}\" fill=\"none\" stroke=\"#c33\" stroke-width=\"2\"/>",
        path.join(" ")
    );
    let legend_x = w - right + 20.0;
    let _ = writeln!(
        s,
        "<text x=\"{legend_x}\" y=\"{top}\" fill=\"#c33\">red line, filled: Pareto front</text>"
    );
    for (i, p) in pts.iter().enumerate() {
        let on = front.iter().any(|f| std::ptr::eq(f.2, p.2));
        let (px, py) = (x(p.0), y(p.1));
        let colour = if p.2.series == "f64" { "#36c" } else { "#333" };
        let fill = if on { colour } else { "white" };
        let text = if on { "white" } else { colour };
        let _ = writeln!(
            s,
            "<circle cx=\"{px:.1}\" cy=\"{py:.1}\" r=\"9\" fill=\"{fill}\" stroke=\"{colour}\" stroke-width=\"2\"/><text x=\"{px:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"10\" fill=\"{text}\">{}</text>",
            py + 3.5,
            i + 1
        );
        let name = p.2.label.replace('<', "&lt;").replace('>', "&gt;");
        let _ = writeln!(
            s,
            "<text x=\"{legend_x}\" y=\"{:.1}\" fill=\"{colour}\">{}. {} {}: {:.1} ns, {:.1e}</text>",
            top + 22.0 + 17.0 * i as f64,
            i + 1,
            name,
            p.2.series,
            p.2.time,
            p.2.error
        );
    }
    s.push_str("</svg>\n");
    s
}
