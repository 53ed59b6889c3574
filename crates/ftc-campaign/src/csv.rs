//! The full-log CSV of a run, fast: shortest round-trip float text from `ryu` (parses back
//! to the same f64 bits) into one buffer.

use ftc_core::sim::{Run, CHANNELS};
use std::io::Write;

/// The CSV text of a run: a header row, then one row per sample.
pub fn to_csv(run: &Run) -> Vec<u8> {
    let mut out = Vec::with_capacity(run.len() * CHANNELS.len() * 20 + 512);
    out.extend_from_slice(CHANNELS.join(",").as_bytes());
    out.push(b'\n');
    let mut buf = ryu::Buffer::new();
    for k in 0..run.len() {
        for (i, col) in run.data.iter().enumerate() {
            if i > 0 {
                out.push(b',');
            }
            out.extend_from_slice(buf.format(col[k]).as_bytes());
        }
        out.push(b'\n');
    }
    out
}

/// Write the CSV of a run to `path` (parent directories created).
pub fn write(run: &Run, path: &std::path::Path) -> Result<(), String> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let mut f = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    f.write_all(&to_csv(run)).map_err(|e| format!("{}: {e}", path.display()))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn every_value_parses_back_to_the_same_bits() {
        let s = ftc_core::scenario::resolve_preset("paper-case2-constrained").unwrap();
        let mut s = s[0].clone();
        s.duration = 1.0;
        let run = ftc_core::sim::simulate(&s).unwrap();
        let text = String::from_utf8(to_csv(&run)).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next().unwrap(), CHANNELS.join(","));
        let mut n = 0;
        for (k, line) in lines.enumerate() {
            for (i, cell) in line.split(',').enumerate() {
                let v: f64 = cell.parse().unwrap();
                assert_eq!(v.to_bits(), run.data[i][k].to_bits(), "row {k} col {i}: {cell}");
            }
            n += 1;
        }
        assert_eq!(n, run.len());
    }
}
