//! Paths into a scenario's JSON value: `plant.com_offset[0]`, `controller.params.kb[2]`.
//! A factor may address any field the scenario serialises, so new fields need no code here.

use crate::spec::SpecError;
use serde_json::Value;

#[derive(Debug, Clone, PartialEq)]
pub enum Segment {
    Key(String),
    Index(usize),
}

/// Split `a.b[2].c` into segments.
pub fn parse(path: &str) -> Result<Vec<Segment>, String> {
    let mut out = Vec::new();
    if path.is_empty() {
        return Err("empty path".into());
    }
    for part in path.split('.') {
        let (key, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if key.is_empty() && (out.is_empty() || rest.is_empty()) {
            return Err(format!("empty key in `{path}`"));
        }
        if !key.is_empty() {
            out.push(Segment::Key(key.to_string()));
        }
        while !rest.is_empty() {
            let close = rest.find(']').ok_or_else(|| format!("unclosed `[` in `{path}`"))?;
            let idx: usize =
                rest[1..close].parse().map_err(|_| format!("bad index in `{path}`"))?;
            out.push(Segment::Index(idx));
            rest = &rest[close + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return Err(format!("unexpected `{rest}` in `{path}`"));
            }
        }
    }
    Ok(out)
}

fn describe(v: &Value) -> String {
    match v {
        Value::Object(m) => {
            let keys: Vec<&str> = m.keys().map(String::as_str).collect();
            format!("allowed keys: {}", keys.join(", "))
        }
        Value::Array(a) => format!("allowed indices: 0..{}", a.len().saturating_sub(1)),
        _ => format!("`{v}` is a leaf value"),
    }
}

/// The value at `path`; the error names the first missing segment and what exists there.
pub fn get<'a>(root: &'a Value, path: &str) -> Result<&'a Value, SpecError> {
    let segs = parse(path).map_err(|m| SpecError::new(path, m))?;
    let mut v = root;
    for (k, s) in segs.iter().enumerate() {
        let next = match s {
            Segment::Key(key) => v.as_object().and_then(|m| m.get(key)),
            Segment::Index(i) => v.as_array().and_then(|a| a.get(*i)),
        };
        v = next.ok_or_else(|| {
            let at = match s {
                Segment::Key(key) => format!("no field `{key}`"),
                Segment::Index(i) => format!("no index {i}"),
            };
            SpecError::new(path, format!("{at} at segment {}: {}", k + 1, describe(v)))
        })?;
    }
    Ok(v)
}

/// Replace the value at an existing `path`.
pub fn set(root: &mut Value, path: &str, value: Value) -> Result<(), SpecError> {
    get(root, path)?;
    let segs = parse(path).map_err(|m| SpecError::new(path, m))?;
    let mut v = root;
    for s in &segs {
        let next = match s {
            Segment::Key(key) => v.as_object_mut().and_then(|m| m.get_mut(key)),
            Segment::Index(i) => v.as_array_mut().and_then(|a| a.get_mut(*i)),
        };
        v = next.ok_or_else(|| SpecError::new(path, "path vanished"))?;
    }
    *v = value;
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn parses_keys_and_indices() {
        assert_eq!(
            parse("plant.com_offset[0]").unwrap(),
            vec![
                Segment::Key("plant".into()),
                Segment::Key("com_offset".into()),
                Segment::Index(0)
            ]
        );
        assert!(parse("plant..x").is_err());
        assert!(parse("a[1").is_err());
        assert!(parse("a[x]").is_err());
    }

    #[test]
    fn set_replaces_and_missing_names_allowed_keys() {
        let mut v = json!({"plant": {"com_offset": [1.0, 2.0, 3.0], "mass": 4.0}});
        set(&mut v, "plant.com_offset[1]", json!(9.0)).unwrap();
        assert_eq!(v["plant"]["com_offset"][1], json!(9.0));
        let e = set(&mut v, "plant.masss", json!(1.0)).unwrap_err().to_string();
        assert!(e.contains("masss") && e.contains("com_offset, mass"), "{e}");
        let e = get(&v, "plant.com_offset[3]").unwrap_err().to_string();
        assert!(e.contains("0..2"), "{e}");
    }
}
