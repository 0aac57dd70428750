//! Structured mutations for the untrusted-input targets: a base text edited by a script of
//! fuzzer bytes.

/// The base of `bases` that the first byte of `data` picks, edited by the rest: per 3 bytes,
/// at the position the first two give (moved to a character boundary), an insertion of one of
/// `words` (third byte even) or a deletion of up to 16 bytes (odd). `None` for empty `data`.
pub fn edited(data: &[u8], bases: &[impl AsRef<str>], words: &[&str]) -> Option<String> {
    let (&pick, mut ops) = data.split_first()?;
    let mut text = bases[usize::from(pick) % bases.len()].as_ref().to_owned();
    while let [a, b, c, rest @ ..] = ops {
        ops = rest;
        let mut at = (usize::from(*a) << 8 | usize::from(*b)) % (text.len() + 1);
        while !text.is_char_boundary(at) {
            at -= 1;
        }
        if c & 1 == 0 {
            text.insert_str(at, words[usize::from(c >> 1) % words.len()]);
        } else {
            let mut end = (at + usize::from(c >> 4) + 1).min(text.len());
            while !text.is_char_boundary(end) {
                end += 1;
            }
            text.replace_range(at..end, "");
        }
    }
    Some(text)
}
