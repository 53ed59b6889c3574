//! Time series in the CSV form of the FMI cross-check rules (Appendix B of
//! FMI-CROSS-CHECK-RULES.md 4.1): comma separated, the first line the variable names in
//! double quotes, the first column `time` (monotonically increasing), every other cell a
//! number in C floating-point literal form, no comments, no units row.
//!
//! Input signals are applied the way fmpy's `Input` does it (fmpy 0.3.32,
//! `simulation.Input.interpolate` for continuous inputs, `after_event=True` as in its
//! Co-Simulation loop), so a run of this harness and `fmpy.simulate_fmu(..., input=...)`
//! hand the FMU the same doubles.

/// A read CSV file: column names (without quotes) after `time`, the time column, and one
/// column of values per name.
#[derive(Debug, Clone)]
pub struct Table {
    pub names: Vec<String>,
    pub time: Vec<f64>,
    pub cols: Vec<Vec<f64>>,
}

fn unquote(s: &str) -> &str {
    let s = s.trim();
    s.strip_prefix('"').and_then(|r| r.strip_suffix('"')).unwrap_or(s)
}

/// Parse `text` (the contents of `file`, named in every error).
pub fn parse(file: &str, text: &str) -> Result<Table, String> {
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| format!("{file}: empty file (no header)"))?;
    let mut names: Vec<String> = header.split(',').map(|s| unquote(s).to_string()).collect();
    if names.first().map(String::as_str) != Some("time") {
        return Err(format!("{file}: line 1: the first column must be `time`, not {names:?}"));
    }
    names.remove(0);
    if let Some(n) = names.iter().find(|n| n.is_empty()) {
        return Err(format!("{file}: line 1: empty column name ({n:?}) in the header"));
    }
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(format!("{file}: line 1: column `{n}` appears twice"));
        }
    }
    let mut time = Vec::new();
    let mut cols = vec![Vec::new(); names.len()];
    for (i, line) in lines {
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != names.len() + 1 {
            return Err(format!(
                "{file}: line {}: {} cells, the header has {}",
                i + 1,
                cells.len(),
                names.len() + 1
            ));
        }
        let mut row = Vec::with_capacity(cells.len());
        for (j, c) in cells.iter().enumerate() {
            let col = if j == 0 { "time" } else { names[j - 1].as_str() };
            let v: f64 = c.trim().parse().map_err(|e| {
                format!("{file}: line {}: `{col}` = `{}` is not a number ({e})", i + 1, c.trim())
            })?;
            if !v.is_finite() {
                return Err(format!("{file}: line {}: `{col}` = {v} is not finite", i + 1));
            }
            row.push(v);
        }
        if let Some(&last) = time.last() {
            if row[0] < last {
                return Err(format!(
                    "{file}: line {}: time {} is before the previous row's {last} (time must \
                     increase)",
                    i + 1,
                    row[0]
                ));
            }
        }
        time.push(row[0]);
        for (c, v) in cols.iter_mut().zip(&row[1..]) {
            c.push(*v);
        }
    }
    if time.is_empty() {
        return Err(format!("{file}: no data rows after the header"));
    }
    Ok(Table { names, time, cols })
}

/// Python's `math.isclose(a, b)` with its defaults (rel_tol = 1e-9, abs_tol = 0).
fn isclose(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

impl Table {
    /// The value of column `c` at `time`: the first value before the first row, the last
    /// after the last, the right-hand value at a repeated time (a step), linear
    /// interpolation in between with fmpy's formula w0·v0 + w1·v1, w0 = (t1 − t)/(t1 − t0),
    /// w1 = 1 − w0 (evaluated in that order, so the doubles match).
    pub fn at(&self, c: usize, time: f64) -> f64 {
        let (t, v) = (&self.time, &self.cols[c]);
        let n = t.len();
        if n < 2 {
            return v[0];
        }
        // numpy.searchsorted(t, time), side "left".
        let mut i0 = t.partition_point(|x| *x < time);
        if i0 == 0 {
            return v[0];
        }
        if i0 == n {
            return v[n - 1];
        }
        if isclose(time, t[i0]) && i0 < n - 1 && isclose(t[i0], t[i0 + 1]) {
            while i0 < n - 1 && isclose(t[i0], t[i0 + 1]) {
                i0 += 1;
            }
            return v[i0];
        }
        let (t0, t1) = (t[i0 - 1], t[i0]);
        let w0 = (t1 - time) / (t1 - t0);
        let w1 = 1.0 - w0;
        w0 * v[i0 - 1] + w1 * v[i0]
    }
}

/// CSV text in the cross-check form: quoted names, then one row per entry of `rows`
/// (time first), every number in Rust's shortest round-trip exponent form (`1.5e-3`), which
/// is a C floating-point literal and reads back to the same double.
pub fn write(names: &[&str], rows: &[Vec<f64>]) -> String {
    let mut s = String::new();
    let header: Vec<String> =
        std::iter::once("time").chain(names.iter().copied()).map(|n| format!("\"{n}\"")).collect();
    s.push_str(&header.join(","));
    s.push('\n');
    for r in rows {
        let cells: Vec<String> = r.iter().map(|x| format!("{x:e}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn reads_quoted_and_plain_headers_and_round_trips() {
        let t = parse("a.csv", "\"time\",\"x\",y\n0,1,2\n0.5,3,4e-1\n").unwrap();
        assert_eq!(t.names, ["x", "y"]);
        assert_eq!(
            (t.time.clone(), t.cols.clone()),
            (vec![0.0, 0.5], vec![vec![1.0, 3.0], vec![2.0, 0.4]])
        );
        let text = write(&["x", "y"], &[vec![0.0, 1.0, 2.0], vec![0.5, 3.0, 0.4]]);
        assert_eq!(text, "\"time\",\"x\",\"y\"\n0e0,1e0,2e0\n5e-1,3e0,4e-1\n");
        let back = parse("b.csv", &text).unwrap();
        assert_eq!((back.time, back.cols), (t.time, t.cols));
    }

    #[test]
    fn errors_name_the_file_line_and_column() {
        let e = parse("in.csv", "\"t\",\"x\"\n0,1\n").unwrap_err();
        assert!(e.contains("in.csv: line 1") && e.contains("`time`"), "{e}");
        let e = parse("in.csv", "time,x\n0,1\n1,abc\n").unwrap_err();
        assert!(e.contains("in.csv: line 3: `x` = `abc` is not a number"), "{e}");
        let e = parse("in.csv", "time,x\n0,1\n1,2,3\n").unwrap_err();
        assert!(e.contains("line 3: 3 cells, the header has 2"), "{e}");
        let e = parse("in.csv", "time,x\n1,1\n0,2\n").unwrap_err();
        assert!(e.contains("line 3: time 0 is before"), "{e}");
        let e = parse("in.csv", "time,x\n0,nan\n").unwrap_err();
        assert!(e.contains("not finite"), "{e}");
        assert!(parse("in.csv", "time,x\n").unwrap_err().contains("no data rows"));
        assert!(parse("in.csv", "").unwrap_err().contains("empty file"));
        assert!(parse("in.csv", "time,x,x\n0,1,2\n").unwrap_err().contains("twice"));
    }

    #[test]
    fn interpolates_like_fmpy() {
        let t = parse("s.csv", "time,x\n0,0\n1,10\n1,20\n2,30\n").unwrap();
        assert_eq!(t.at(0, -1.0), 0.0, "before the first row: first value");
        assert_eq!(t.at(0, 0.25), 2.5);
        assert_eq!(t.at(0, 1.0), 20.0, "at a step: the value after it");
        assert_eq!(t.at(0, 1.5), 25.0);
        assert_eq!(t.at(0, 2.0), 30.0, "at a knot: the knot's value exactly");
        assert_eq!(t.at(0, 9.0), 30.0, "after the last row: last value");
        // At a knot the weights are exactly (0, 1): no rounding from the neighbour.
        let k = parse("k.csv", "time,x\n0,0.1\n0.025,0.30000000000000004\n").unwrap();
        assert_eq!(k.at(0, 0.025), 0.30000000000000004);
    }
}
