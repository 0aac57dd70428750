//! The crate's measured and enforced error bounds.
#![doc = include_str!("precision.md")]

/// The page above, as the crate reads its figures from it: the tables are the one source of
/// every error figure the crate states in code ([`Shader::tolerance`](crate::Shader::tolerance)
/// and the strategies' error bounds), and the repository's `tests/reference.rs` enforces the
/// same cells against a double-double reference.
const PAGE: &[u8] = include_bytes!("precision.md");

/// The first `K` cells after the first of the table row `| key | …`, as numbers (a missing row
/// or a cell that is not a number stops the build).
pub(crate) const fn row<const K: usize>(key: &str) -> [f64; K] {
    row_in(PAGE, key)
}

/// [`row`] in the text `page`: the first line that starts with `| key |`.
const fn row_in<const K: usize>(page: &[u8], key: &str) -> [f64; K] {
    let key = key.as_bytes();
    let mut at = 0;
    loop {
        // At the start of a line: does it read "| key |"?
        if at + key.len() + 4 > page.len() {
            panic!("src/precision.md has no such row");
        }
        if page[at] == b'|' && page[at + 1] == b' ' && starts_with(page, at + 2, key) {
            let end = at + 2 + key.len();
            if page[end] == b' ' && page[end + 1] == b'|' {
                return cells(page, end + 2);
            }
        }
        // Next line.
        while at < page.len() && page[at] != b'\n' {
            at += 1;
        }
        at += 1;
    }
}

const fn starts_with(page: &[u8], at: usize, key: &[u8]) -> bool {
    let mut i = 0;
    while i < key.len() {
        if page[at + i] != key[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// `K` numeric cells `| 1.5 | 3.1e-8 | …` from `at` (just after a `|`).
const fn cells<const K: usize>(page: &[u8], mut at: usize) -> [f64; K] {
    let mut out = [0.0; K];
    let mut k = 0;
    while k < K {
        while page[at] == b' ' {
            at += 1;
        }
        let (value, next) = number(page, at);
        out[k] = value;
        at = next;
        while page[at] == b' ' {
            at += 1;
        }
        if page[at] != b'|' {
            panic!("src/precision.md: a cell is not a plain number");
        }
        at += 1;
        k += 1;
    }
    out
}

/// A decimal `d[.d][e[-]d]` at `at`, and the index after it.
const fn number(page: &[u8], mut at: usize) -> (f64, usize) {
    let (mut mantissa, mut any_digit, mut scale) = (0.0_f64, false, 0_i32);
    let mut fraction = false;
    loop {
        let c = page[at];
        if c.is_ascii_digit() {
            mantissa = mantissa * 10.0 + (c - b'0') as f64;
            any_digit = true;
            if fraction {
                scale -= 1;
            }
        } else if c == b'.' && !fraction {
            fraction = true;
        } else {
            break;
        }
        at += 1;
    }
    if !any_digit {
        panic!("src/precision.md: a cell is not a plain number");
    }
    if page[at] == b'e' {
        at += 1;
        let negative = page[at] == b'-';
        if negative {
            at += 1;
        }
        let mut e = 0;
        while page[at].is_ascii_digit() {
            e = e * 10 + (page[at] - b'0') as i32;
            at += 1;
        }
        scale += if negative { -e } else { e };
    }
    // mantissa·10^scale, rounded a few times: well within the figures' two digits.
    while scale > 0 {
        mantissa *= 10.0;
        scale -= 1;
    }
    while scale < 0 {
        mantissa /= 10.0;
        scale += 1;
    }
    (mantissa, at)
}

/// The figures the code uses, each a row of the page (column 0 f32, 1 f64 unless noted).
pub(crate) mod figures {
    use super::row;

    /// `Vec3::normalize`: each component of a unit vector, in ε.
    pub(crate) const NORMALIZE: [f64; 2] = row("`Vec3::normalize`");
    /// `FastInvSqrt`: each component of a unit vector, in ε.
    pub(crate) const FAST_INV_SQRT: [f64; 2] = row("`FastInvSqrt` normalisation");
    /// `Reciprocal`: each component of a unit vector, in ε.
    pub(crate) const RECIPROCAL: [f64; 2] = row("`Reciprocal` normalisation");
    /// `Vec3::length`: relative, in ε.
    pub(crate) const LENGTH: [f64; 2] = row("`Vec3::length`");
    /// `Attenuation::window`: absolute, in ε.
    pub(crate) const WINDOW: [f64; 2] = row("`Attenuation::window`");
    /// `lambert`: the cosine, in ε.
    pub(crate) const LAMBERT: [f64; 2] = row("`lambert`");
    /// The evaluator at the reference grade on well-posed random scenes, per band relative to
    /// B, in ε.
    pub(crate) const REFERENCE_RANDOM: [f64; 2] = row("`Shader::reference`, random scenes");
    /// The evaluator at the reference grade on the hard-case catalogue, per band relative to B,
    /// in ε.
    pub(crate) const REFERENCE_HARD: [f64; 2] = row("`Shader::reference`, hard cases");

    /// The exponents of the highlight table's rows.
    pub(crate) const HIGHLIGHT_NU: [f64; 6] = [1.0, 10.0, 100.0, 1e3, 1e4, 1e5];
    /// The highlight table (f32, in ε): stable (`Exact`), naive (`Naive<Exact>`), naive
    /// (`Powf`), stable (`FastPow`).
    pub(crate) const HIGHLIGHT: [[f64; 4]; 6] = [
        row("ν = 1"),
        row("ν = 10"),
        row("ν = 100"),
        row("ν = 1000"),
        row("ν = 10000"),
        row("ν = 100000"),
    ];

    /// The exponents of the strategies table's columns.
    pub(crate) const STRATEGY_NU: [f64; 6] = [1.0, 5.0, 10.0, 40.0, 128.0, 1000.0];
    /// `[f32, f64]` rows of the strategies table (absolute error).
    pub(crate) const EXACT: [[f64; 6]; 2] = [row("`Exact` f32"), row("`Exact` f64")];
    /// `Powf`.
    pub(crate) const POWF: [[f64; 6]; 2] = [row("`Powf` f32"), row("`Powf` f64")];
    /// `IntegerPower` (integral ν).
    pub(crate) const INTEGER: [[f64; 6]; 2] =
        [row("`IntegerPower` f32"), row("`IntegerPower` f64")];
    /// `Table<1024>`; other sizes scale by `(1023/(SIZE − 1))²` (the interpolation's `Δu²/8`).
    pub(crate) const TABLE_1024: [[f64; 6]; 2] =
        [row("`Table<1024>` f32"), row("`Table<1024>` f64")];
    /// `Table<256>` f32 (the LED default, measured itself).
    pub(crate) const TABLE_256_F32: [f64; 6] = row("`Table<256>` f32");
    /// `Schlick` (the approximation's own error; rounding is far below it in either type).
    pub(crate) const SCHLICK: [f64; 6] = row("`Schlick` f32");
    /// `FastPow`.
    pub(crate) const FAST_POW: [[f64; 6]; 2] = [row("`FastPow` f32"), row("`FastPow` f64")];
}

/// The column of the page's `[f32, f64]` pairs for `T`.
pub(crate) fn column<T: crate::Real>() -> usize {
    usize::from(T::MANTISSA_DIGITS > 24)
}

/// A strategy row's bound at exponent `nu`: the largest figure of the columns up to the first
/// one at or above `nu` (ν = 1 is exact for every strategy and is used only at ν = 1 itself);
/// beyond the last column, `growth(ν/1000)` times the last figure (`growth` is at least 1
/// there: the strategies' growths are 1 and `x`).
pub(crate) fn strategy_error(row: &[f64; 6], nu: f64, growth: fn(f64) -> f64) -> f64 {
    if nu == 1.0 || nu == 0.0 {
        return row[0];
    }
    let nus = &figures::STRATEGY_NU;
    let mut worst = 0.0_f64;
    for (k, (&column, &figure)) in nus.iter().zip(row).enumerate().skip(1) {
        worst = worst.max(figure);
        if column >= nu {
            return worst;
        }
        if k == nus.len() - 1 {
            return worst * growth(nu / column);
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::figures;

    /// A decimal with `k` digits and exponent `e` is read with at most `k + |e|` roundings,
    /// each of relative size `2⁻⁵³`: 40 of them cover every cell of the page.
    const PARSE_TOLERANCE: f64 = 40.0 * f64::EPSILON / 2.0;

    fn close(got: f64, want: f64) {
        assert!(
            (got - want).abs() <= PARSE_TOLERANCE * want,
            "{got} vs {want}"
        );
    }

    /// The parser reads the page's cells as written (these are the page's own numbers).
    #[test]
    fn reads_the_page() {
        assert_eq!(figures::REFERENCE_RANDOM, [32.0, 16.0]);
        assert_eq!(figures::HIGHLIGHT[5][..3], [480.0, 450_000.0, 450_000.0]);
        assert_eq!(figures::FAST_INV_SQRT, [40.0, 1.5e5]);
        close(figures::EXACT[0][1], 3.1e-8);
        close(figures::EXACT[0][0], 1.0e-29);
        close(figures::SCHLICK[5], 2.3e-1);
    }

    /// The reader on pages made for it: the row is the first *line* that starts with
    /// exactly `| key |` — not a line where the key is only a prefix of the first cell, nor
    /// one where `| key |` appears later in the line — and its cells are plain decimals
    /// with an optional fraction and exponent, spaces around them.
    #[test]
    fn reads_the_first_line_that_starts_with_the_key() {
        let page =
            b"intro | k | 9 |\n| k2 | 8 | 8 |\n| k 7 | 6 |\n| k | 1.5 | 25e-2 | 3e2 |\n| k | 7 |\n";
        assert_eq!(super::row_in::<3>(page, "k"), [1.5, 0.25, 300.0]);
        assert_eq!(super::row_in::<2>(page, "k2"), [8.0, 8.0]);
        let last = b"| a | 1 |\n| b |  0.125  |";
        assert_eq!(super::row_in::<1>(last, "b"), [0.125]);
        assert_eq!(super::row_in::<1>(last, "a"), [1.0]);
        let long = b"| a | 1 |\n| a longer key | 2 |";
        assert_eq!(super::row_in::<1>(long, "a longer key"), [2.0]);
        let (value, next) = super::number(b"12.5e-1 |", 0);
        assert_eq!((value, next), (1.25, 7));
        assert_eq!(super::number(b"3e12|", 0), (3e12, 4));
        assert_eq!(super::number(b"7.|", 0), (7.0, 2));
        assert_eq!(super::number(b".5|", 0), (0.5, 2));
        // An integer is read without scaling: 17 digits, where ×10 then ÷10 would round.
        let (big, _) = super::number(b"34423483389004869|", 0);
        assert_eq!(big, 34_423_483_389_004_868.0);
    }

    /// A page without the row stops with the reader's own message (in the crate: the build).
    #[test]
    #[should_panic(expected = "src/precision.md has no such row")]
    fn a_missing_row_is_reported_as_such() {
        let _: [f64; 1] = super::row_in(b"| a | 1 |\n| b | 2 |", "c");
    }

    #[test]
    fn strategy_error_takes_the_worst_column_up_to_nu() {
        let row = [0.0, 1.0, 3.0, 2.0, 5.0, 4.0];
        let flat = |_: f64| 1.0;
        assert_eq!(super::strategy_error(&row, 1.0, flat), 0.0);
        assert_eq!(super::strategy_error(&row, 0.5, flat), 1.0);
        assert_eq!(super::strategy_error(&row, 7.0, flat), 3.0);
        assert_eq!(super::strategy_error(&row, 40.0, flat), 3.0);
        assert_eq!(super::strategy_error(&row, 41.0, flat), 5.0);
        assert_eq!(super::strategy_error(&row, 1e4, flat), 5.0);
        assert_eq!(super::strategy_error(&row, 1e4, |x| x), 50.0);
    }
}
