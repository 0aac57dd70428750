//! What accuracy costs in time: every power strategy and knob, and every effect set, measured
//! on one fixed, seeded set of scenes against the exact f64 evaluation.
//!
//! `cargo run --release --example accuracy [-- --quick] [--out DIR]` prints three Markdown tables
//! (strategy, scalar, max abs error, mean abs error, share of 8-bit outputs that differ from
//! the reference, ns per evaluation, speed-up against `Exact`) and writes `DIR/accuracy.svg`
//! and `DIR/effects.svg` (error against time, log-log, Pareto front marked). `DIR` defaults to
//! `target/`. Times are in-process: one warm-up pass, then the median of repeated passes.
//! `--quick` (for CI) uses fewer scenes and repeats.

#[path = "support/plot.rs"]
mod plot;

use phong::led::quantise;
use phong::{Exact, ExactSqrt, Full, Normalizer, Power, Real, Selection};
use phong_testkit::scene_set::{Built, EYE, scenes, sphere_points, v};
use phong_testkit::{for_each_effect_set, for_each_power, for_each_power_and_normalizer};
use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Instant;

/// Runs `pass` once to warm up and `repeats` times timed: every output band as f64 and the
/// median ns per evaluation.
fn time<T: Real>(
    b: &Built<T>,
    repeats: usize,
    mut pass: impl FnMut(&mut Vec<[T; 3]>),
) -> (Vec<f64>, f64) {
    let evaluations = b.materials.len() * b.points.len();
    let mut out = Vec::with_capacity(evaluations);
    pass(&mut out);
    let mut times: Vec<f64> = (0..repeats)
        .map(|_| {
            out.clear();
            let start = Instant::now();
            pass(&mut out);
            black_box(&out);
            start.elapsed().as_secs_f64() * 1e9 / evaluations as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    (
        out.into_iter().flatten().map(Real::to_f64).collect(),
        times[times.len() / 2],
    )
}

/// The three paths a renderer calls a shader on, each timed (`Timed::ns`, in this order).
const PATHS: [&str; 3] = ["per call", "plain loop", "shade_batch"];

/// Every output band as f64, and the median ns per evaluation on each of [`PATHS`] (a row that
/// has one path only repeats its figure).
type Timed = (Vec<f64>, [f64; 3]);

/// Strategy `P` with normaliser `R`, on each path; each scene is bound once, before timing, so
/// a strategy's per-material set-up (a table) is not counted per point. The three paths give
/// the same bits (`shade_batch` is bit-identical to `shade`); the values are the per-call ones.
fn strategy<T: Real, P: Power<T>, R: Normalizer<T>>(b: &Built<T>, repeats: usize) -> Timed {
    let scenes = b.scenes();
    let shaders: Vec<_> = scenes
        .iter()
        .zip(&b.materials)
        .map(|(s, m)| s.shader(m).power::<P>().normalizer::<R>())
        .collect();
    let eye = v(EYE);
    // Per call: each point an opaque value, as a rasteriser's fragment shader passes it.
    let (values, per_call) = time(b, repeats, |out| {
        for sh in &shaders {
            out.extend(
                b.points
                    .iter()
                    .map(|&p| <[T; 3]>::from(sh.shade(black_box(p), p, eye))),
            );
        }
    });
    // A plain loop over the points, which the compiler may inline and vectorise.
    let (_, plain) = time(b, repeats, |out| {
        for sh in &shaders {
            out.extend(
                b.points
                    .iter()
                    .map(|&p| <[T; 3]>::from(sh.shade(p, p, eye))),
            );
        }
    });
    let mut buffer = vec![phong::Spectrum::ZERO; b.points.len()];
    let (_, batch) = time(b, repeats, |out| {
        for sh in &shaders {
            sh.shade_batch(&b.points, &b.points, eye, &mut buffer)
                .expect("equal lengths");
            out.extend(buffer.iter().map(|&o| <[T; 3]>::from(o)));
        }
    });
    (values, [per_call, plain, batch])
}

/// One path's figure only (a measurement of one kind of call), as a [`Timed`].
fn one_path((values, ns): (Vec<f64>, f64)) -> Timed {
    (values, [ns; 3])
}

/// The fixed-point path (`phong::fixed`): the scenes bound from their f64 values, the points
/// converted once, before timing; each output converted back to f64 (Q8.24 / 2²⁴, exact).
fn fixed_point(b: &Built<f64>, repeats: usize) -> (Vec<f64>, f64) {
    use phong::fixed::{Direction, ONE, Point, Shader};
    let shaders: Vec<_> = b
        .scenes()
        .iter()
        .zip(&b.materials)
        .map(|(s, m)| Shader::<3, 4>::new(s, m).expect("the scene set fits the fixed-point ranges"))
        .collect();
    let points: Vec<_> = b
        .points
        .iter()
        .map(|&p| (Point::new(p).unwrap(), Direction::new(p).unwrap()))
        .collect();
    let eye = Point::new(v::<f64>(EYE)).unwrap();
    time(b, repeats, |out| {
        for sh in &shaders {
            out.extend(points.iter().map(|&(p, n)| {
                sh.shade(black_box(p), n, eye)
                    .map(|x| f64::from(x) / f64::from(ONE))
            }));
        }
    })
}

/// The compile-time effect set `E` with the default knobs, per call.
fn effect_set<T: Real, E: Selection>(b: &Built<T>, repeats: usize) -> (Vec<f64>, f64) {
    let scenes = b.scenes();
    let eye = v(EYE);
    time(b, repeats, |out| {
        for (s, m) in scenes.iter().zip(&b.materials) {
            out.extend(
                b.points.iter().map(|&p| {
                    <[T; 3]>::from(s.shader(m).effects::<E>().shade(black_box(p), p, eye))
                }),
            );
        }
    })
}

struct Row {
    name: String,
    scalar: &'static str,
    max: f64,
    mean: f64,
    share: f64,
    /// ns per evaluation on each of [`PATHS`].
    ns: [f64; 3],
}

fn row(name: &str, scalar: &'static str, (values, ns): Timed, reference: &[f64]) -> Row {
    let (mut max, mut sum, mut differ) = (0.0f64, 0.0, 0usize);
    for (&x, &r) in values.iter().zip(reference) {
        let e = (x - r).abs();
        max = max.max(e);
        sum += e;
        differ += usize::from(quantise(x) != quantise(r));
    }
    Row {
        name: name.to_owned(),
        scalar,
        max,
        mean: sum / values.len() as f64,
        share: differ as f64 / values.len() as f64,
        ns,
    }
}

/// The rows as a Markdown table; `paths` says which of [`PATHS`] were measured (all, or the
/// first only).
fn table(title: &str, rows: &[Row], baseline: &str, paths: usize) -> String {
    let base = rows
        .iter()
        .find(|r| r.name.starts_with(baseline) && r.scalar == "f32")
        .map_or([1.0; 3], |r| r.ns);
    let mut s = format!(
        "### {title}\n\n| strategy | scalar | max abs error | mean abs error | 8-bit outputs differing |"
    );
    for path in &PATHS[..paths] {
        let _ = write!(s, " ns, {path} | speed-up vs {baseline} f32 |");
    }
    let _ = writeln!(s, "\n|{}", " --- |".repeat(5 + 2 * paths));
    for r in rows {
        let _ = write!(
            s,
            "| {} | {} | {:.1e} | {:.1e} | {:.4} % |",
            r.name,
            r.scalar,
            r.max,
            r.mean,
            100.0 * r.share,
        );
        for (ns, base) in r.ns.iter().zip(base).take(paths) {
            let _ = write!(s, " {ns:.1} | {:.2}× |", base / ns);
        }
        s.push('\n');
    }
    s
}

/// The rows as points of the error-against-time plot on path `k` of [`PATHS`].
fn svg(title: &str, rows: &[Row], k: usize) -> String {
    let points: Vec<plot::Point<'_>> = rows
        .iter()
        .map(|r| plot::Point {
            label: &r.name,
            series: r.scalar,
            time: r.ns[k],
            error: r.max,
        })
        .collect();
    plot::error_against_time(title, &points)
}

/// The power step alone: `P::pow` on `2¹⁶` uniform cosines and `2¹⁶` highlight bases per ν in
/// {5, 10, 40, 128}, each against the exact f64 power of the same input; 8-bit mismatches
/// count `quantise(P(t)) ≠ quantise(t^ν)`.
fn power_step<P: Power<f32>>(name: &str, repeats: usize, quick: bool) -> Row {
    let n: u32 = if quick { 1 << 12 } else { 1 << 16 };
    let (mut max, mut sum, mut differ, mut count) = (0.0f64, 0.0, 0usize, 0usize);
    let mut ns = Vec::new();
    for nu in [5.0f32, 10.0, 40.0, 128.0] {
        let prepared = P::prepare(nu);
        let bases: Vec<phong::Base<f32>> = (0..=n)
            .map(|i| phong::Base::from_cos(i as f32 / n as f32))
            .chain((0..n).map(|i| phong::Base::from_one_minus_cos(30.0 * i as f32 / n as f32 / nu)))
            .collect();
        for b in &bases {
            let x = match P::HIGHLIGHT {
                phong::Highlight::Stable => 1.0 - f64::from(b.one_minus_cos),
                phong::Highlight::Naive => f64::from(b.cos),
                _ => unimplemented!("a highlight form this code does not know"),
            };
            let exact = x.powf(f64::from(nu));
            let got = f64::from(P::pow(&prepared, *b));
            let e = (got - exact).abs();
            max = max.max(e);
            sum += e;
            differ += usize::from(quantise(got) != quantise(exact));
            count += 1;
        }
        black_box(bases.iter().map(|&b| P::pow(&prepared, b)).sum::<f32>()); // warm-up
        let mut t: Vec<f64> = (0..repeats)
            .map(|_| {
                let start = Instant::now();
                black_box(
                    bases
                        .iter()
                        .map(|&b| P::pow(&prepared, black_box(b)))
                        .sum::<f32>(),
                );
                start.elapsed().as_secs_f64() * 1e9 / bases.len() as f64
            })
            .collect();
        t.sort_by(f64::total_cmp);
        ns.push(t[t.len() / 2]);
    }
    Row {
        name: name.to_owned(),
        scalar: "f32",
        max,
        mean: sum / count as f64,
        share: differ as f64 / count as f64,
        ns: [ns.iter().sum::<f64>() / ns.len() as f64; 3],
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let quick = args.iter().any(|a| a == "--quick");
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .cloned()
        .unwrap_or_else(|| concat!(env!("CARGO_MANIFEST_DIR"), "/target").to_owned());
    let (n_scenes, n_points, repeats) = if quick { (32, 64, 3) } else { (512, 256, 11) };
    let specs = scenes(n_scenes);
    let pts = sphere_points(n_points);
    let started = Instant::now();

    let (b32, b64) = (
        Built::<f32>::new(&specs, &pts),
        Built::<f64>::new(&specs, &pts),
    );
    let reference = strategy::<f64, Exact, ExactSqrt>(&b64, repeats);
    let r = &reference.0;
    let mut rows = vec![row(
        "Exact+ExactSqrt (the reference)",
        "f64",
        reference.clone(),
        r,
    )];
    // Every power strategy with every normaliser in f32, and every power in f64: the one list
    // (`testkit/src/knobs.rs`), so a new strategy cannot be left out of these tables. A name
    // without a normaliser has the default one (`ExactSqrt`).
    let label = |name: String| match name.as_str() {
        "FastPow" => "FastPow (the default)".to_owned(),
        "Exact" => "Exact (reference grade, with ExactSqrt)".to_owned(),
        _ => name,
    };
    macro_rules! with_both {
        ($p:ty, $pname:expr, $r:ty, $rname:expr) => {
            let name = label(phong_testkit::knobs::knob_name($pname, $rname));
            rows.push(row(&name, "f32", strategy::<f32, $p, $r>(&b32, repeats), r));
        };
    }
    for_each_power_and_normalizer!(with_both);
    macro_rules! in_f64 {
        ($p:ty, $name:expr) => {
            // f64 `Exact` with `ExactSqrt` is the reference row itself: not measured twice.
            if $name != "Exact" {
                rows.push(row(
                    &label($name.to_owned()),
                    "f64",
                    strategy::<f64, $p, ExactSqrt>(&b64, repeats),
                    r,
                ));
            }
        };
    }
    for_each_power!(in_f64);
    rows.push(row(
        "fixed point (`phong::fixed`, per call)",
        "Q8.24",
        one_path(fixed_point(&b64, repeats)),
        r,
    ));

    let mut effects = Vec::new();
    macro_rules! with_effects {
        ($e:ty, $name:expr) => {
            effects.push(row(
                $name,
                "f32",
                one_path(effect_set::<f32, $e>(&b32, repeats)),
                r,
            ));
        };
    }
    for_each_effect_set!(with_effects);
    effects.push(row(
        "Full",
        "f64",
        one_path(effect_set::<f64, Full>(&b64, repeats)),
        r,
    ));

    let mut steps = Vec::new();
    macro_rules! step {
        ($p:ty, $name:expr) => {
            steps.push(power_step::<$p>($name, repeats, quick));
        };
    }
    for_each_power!(step);

    let evaluations = n_scenes * n_points;
    println!(
        "{n_scenes} scenes × {n_points} sphere points = {evaluations} evaluations, 3 bands each; median of {repeats} passes after one warm-up.\n"
    );
    let target = if cfg!(target_feature = "avx2") {
        "AVX2"
    } else {
        "default target"
    };
    println!(
        "{}",
        table(
            &format!(
                "Power strategies and knobs (every term, 1–3 point lights; {target}; the fixed-point row is per call on every path)"
            ),
            &rows,
            "FastPow",
            PATHS.len()
        )
    );
    println!(
        "{}",
        table(
            "Effect sets (default knobs, per call; error is what leaving terms out changes)",
            &effects,
            "Full",
            1
        )
    );
    println!(
        "{}",
        table(
            "The power step alone (t^ν for ν in {5, 10, 40, 128}; error against the exact power of the same input)",
            &steps,
            "FastPow",
            1
        )
    );
    // Every file error names its path.
    let write = |path: String, text: String| {
        std::fs::write(&path, text).map_err(|e| format!("{path}: {e}"))
    };
    std::fs::create_dir_all(&out).map_err(|e| format!("{out}: {e}"))?;
    let files = ["accuracy.svg", "accuracy-loop.svg", "accuracy-batch.svg"];
    for (k, (file, path)) in files.iter().zip(PATHS).enumerate() {
        let title = format!("phong: error against time per strategy, {path} ({target})");
        write(format!("{out}/{file}"), svg(&title, &rows, k))?;
    }
    write(
        format!("{out}/effects.svg"),
        svg(
            "phong: error against time per effect set, per call",
            &effects,
            0,
        ),
    )?;
    println!(
        "wrote {out}/{} and {out}/effects.svg in {:.1} s",
        files.join(", {out}/").replace("{out}", &out),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
