//! The one place that parses YAML.
//!
//! serde_yaml is what the project was asked to use, but it is no longer
//! maintained upstream; everything else in mavpc goes through this module
//! (typed deserialization, the pipeline document, key locations for error
//! messages), so replacing the parser means changing this file only.

use serde::de::{DeserializeOwned, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};
use std::fmt;
use std::marker::PhantomData;

/// A YAML error with its position when the parser knows it.
#[derive(Debug, Clone)]
pub struct YamlError {
    pub line: Option<usize>,
    pub column: Option<usize>,
    pub message: String,
}

impl fmt::Display for YamlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.column) {
            (Some(l), Some(c)) => write!(f, "line {l} column {c}: {}", self.message),
            (Some(l), None) => write!(f, "line {l}: {}", self.message),
            _ => f.write_str(&self.message),
        }
    }
}

impl From<serde_yaml::Error> for YamlError {
    fn from(e: serde_yaml::Error) -> Self {
        let location = e.location();
        // serde_yaml appends " at line L column C" to the message; keep it once.
        let message = e.to_string();
        let message = match message.rfind(" at line ") {
            Some(i) if location.is_some() => message[..i].to_owned(),
            _ => message,
        };
        Self {
            line: location.as_ref().map(|l| l.line()),
            column: location.as_ref().map(|l| l.column()),
            message,
        }
    }
}

/// Deserializes a YAML document into `T`.
pub fn from_str<T: DeserializeOwned>(text: &str) -> Result<T, YamlError> {
    serde_yaml::from_str(text).map_err(YamlError::from)
}

/// A YAML mapping kept in document order, with duplicate keys rejected.
#[derive(Debug, Clone)]
pub struct OrderedMap<V>(pub Vec<(String, V)>);

impl<V> Default for OrderedMap<V> {
    fn default() -> Self {
        Self(Vec::new())
    }
}

impl<'de, V: Deserialize<'de>> Deserialize<'de> for OrderedMap<V> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct OrderedVisitor<V>(PhantomData<V>);
        impl<'de, V: Deserialize<'de>> Visitor<'de> for OrderedVisitor<V> {
            type Value = OrderedMap<V>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a mapping")
            }
            fn visit_unit<E>(self) -> Result<Self::Value, E> {
                Ok(OrderedMap(Vec::new()))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
                let mut entries: Vec<(String, V)> = Vec::new();
                while let Some(key) = map.next_key::<String>()? {
                    if entries.iter().any(|(k, _)| *k == key) {
                        return Err(serde::de::Error::custom(format!(
                            "duplicate key `{key}` (each key may appear once)"
                        )));
                    }
                    let value = map.next_value()?;
                    entries.push((key, value));
                }
                Ok(OrderedMap(entries))
            }
        }
        d.deserialize_map(OrderedVisitor(PhantomData))
    }
}

/// An untyped YAML value, converted to its JSON image so that the rest of the
/// program never sees the YAML library's types.
#[derive(Debug, Clone, Default)]
pub struct JsonImage(pub serde_json::Value);

impl<'de> Deserialize<'de> for JsonImage {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = serde_yaml::Value::deserialize(d)?;
        serde_json::to_value(&v).map(JsonImage).map_err(|e| {
            serde::de::Error::custom(format!("value cannot be represented as data: {e}"))
        })
    }
}

/// Best-effort line (1-based) of the key at `path` in a block-style YAML
/// document, for semantic errors the parser cannot place (unknown step kind,
/// missing file, cycle). Numeric path segments (sequence indices) are skipped;
/// when the full path is not found (flow style), the deepest found prefix is
/// returned.
pub fn locate(text: &str, path: &[&str]) -> Option<usize> {
    let (exact, best) = scan(text, path);
    exact.first().copied().or(best)
}

/// Every line (1-based) where the key at `path` occurs — more than one when a
/// mapping repeats a key.
pub fn locate_all(text: &str, path: &[&str]) -> Vec<usize> {
    scan(text, path).0
}

/// Exact matches of `path`, and the line of the deepest matching prefix.
fn scan(text: &str, path: &[&str]) -> (Vec<usize>, Option<usize>) {
    let path: Vec<&str> = path
        .iter()
        .copied()
        .filter(|s| s.parse::<usize>().is_err())
        .collect();
    let mut stack: Vec<(usize, String)> = Vec::new();
    let mut best: Option<(usize, usize)> = None;
    let mut exact = Vec::new();
    for (index, raw) in text.lines().enumerate() {
        let line = strip_comment(raw);
        if line.trim().is_empty() || line.trim_start().starts_with("---") {
            continue;
        }
        let mut indent = line.len() - line.trim_start().len();
        let mut rest = line.trim_start();
        while let Some(r) = rest.strip_prefix("- ") {
            rest = r;
            indent += 2;
        }
        let Some(key) = mapping_key(rest) else {
            continue;
        };
        while stack.last().is_some_and(|(i, _)| *i >= indent) {
            stack.pop();
        }
        stack.push((indent, key));
        let depth = stack.len();
        if depth <= path.len() && stack.iter().zip(&path).all(|((_, k), p)| k == p) {
            if depth == path.len() {
                exact.push(index + 1);
            } else if best.is_none_or(|(d, _)| depth > d) {
                best = Some((depth, index + 1));
            }
        }
    }
    (exact, best.map(|(_, line)| line))
}

fn strip_comment(line: &str) -> &str {
    let mut in_single = false;
    let mut in_double = false;
    for (i, c) in line.char_indices() {
        match c {
            '\'' if !in_double => in_single = !in_single,
            '"' if !in_single => in_double = !in_double,
            '#' if !in_single && !in_double && (i == 0 || line[..i].ends_with(' ')) => {
                return &line[..i]
            }
            _ => {}
        }
    }
    line
}

fn mapping_key(rest: &str) -> Option<String> {
    let (key, _) = rest
        .split_once(':')
        .filter(|(_, after)| after.is_empty() || after.starts_with(' '))?;
    let key = key.trim();
    let key = key
        .strip_prefix('"')
        .and_then(|k| k.strip_suffix('"'))
        .or_else(|| key.strip_prefix('\'').and_then(|k| k.strip_suffix('\'')))
        .unwrap_or(key);
    (!key.is_empty() && !key.contains(' ')).then(|| key.to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOC: &str = "\
# comment
steps:
  alpha:
    kind: a   # trailing
    params:
      order: 5
  beta:
    kind: b
    inputs:
      data:
        - data/x.csv
    params: {sigma: 2}
";

    #[test]
    fn locates_keys_by_path() {
        assert_eq!(locate(DOC, &["steps", "alpha", "params", "order"]), Some(6));
        assert_eq!(locate(DOC, &["steps", "beta", "kind"]), Some(8));
        assert_eq!(
            locate(DOC, &["steps", "beta", "inputs", "data", "0"]),
            Some(10)
        );
        // Flow style: falls back to the enclosing key.
        assert_eq!(locate(DOC, &["steps", "beta", "params", "sigma"]), Some(12));
        assert_eq!(locate(DOC, &["nothing"]), None);
        assert_eq!(locate_all("a:\n  x: 1\nb: 2\na: 3\n", &["a"]), vec![1, 4]);
    }

    #[test]
    fn ordered_map_rejects_duplicates_and_keeps_order() {
        let err = from_str::<OrderedMap<i32>>("a: 1\nb: 2\na: 3\n").unwrap_err();
        assert!(err.message.contains("duplicate key `a`"), "{err}");
        let ok = from_str::<OrderedMap<i32>>("b: 1\na: 2\n").unwrap();
        assert_eq!(ok.0, vec![("b".to_owned(), 1), ("a".to_owned(), 2)]);
    }

    #[test]
    fn json_image_keeps_numbers_and_structure() {
        let v: JsonImage = from_str("order: 5\nsigma: 1.5e-2\nnames: [u, w]\n").unwrap();
        assert_eq!(v.0["order"], serde_json::json!(5));
        assert_eq!(v.0["sigma"], serde_json::json!(0.015));
        assert_eq!(v.0["names"], serde_json::json!(["u", "w"]));
    }
}
