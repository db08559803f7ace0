//! The one place that parses YAML.
//!
//! The parser is serde-saphyr, chosen over the alternatives for what mavpc's
//! messages need (the user asked for serde_yaml, which is no longer maintained
//! upstream, so its maintained successor with serde support is used):
//! - serde_yaml 0.9 (deprecated) and its forks serde_norway / serde_yml: the
//!   same libyaml-derived core, which accepts duplicate mapping keys in
//!   visitor-driven maps and gives no position for a key, so mavpc needed a
//!   hand-written line scanner and a duplicate-key check on top;
//! - saphyr and yaml-rust2: maintained parsers, but no serde support;
//! - serde-saphyr: serde support, a position on every error, duplicate keys
//!   rejected by the parser itself, spans for any value or key
//!   ([`serde_saphyr::Spanned`]), and a budget against alias bombs (a document
//!   that expands to billions of nodes is refused, not allocated). Its build
//!   cost is a few CPU-seconds more than serde_yaml's.
//!
//! Everything else in mavpc goes through this module (typed deserialization,
//! the pipeline document, key locations for error messages), so replacing the
//! parser again means changing this file only.
//!
//! Scalars resolve as YAML 1.2 (`yes`, `on`, `y` are strings, as they were
//! with serde_yaml); a non-finite float written without a tag is an error.

use serde::de::{DeserializeOwned, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer};
use serde_saphyr::{DuplicateKeyPolicy, Options, Spanned};
use std::fmt;
use std::marker::PhantomData;

/// A YAML error with its position when the parser knows it.
#[derive(Debug, Clone)]
pub struct YamlError {
    pub line: Option<usize>,
    pub column: Option<usize>,
    pub message: String,
    /// The key, when the error is a mapping key written twice (located at
    /// its second occurrence).
    pub duplicate_key: Option<String>,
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

impl From<serde_saphyr::Error> for YamlError {
    fn from(e: serde_saphyr::Error) -> Self {
        let location = e.location().filter(|l| l.line() > 0);
        let duplicate_key = match &e {
            serde_saphyr::Error::DuplicateMappingKey { key, .. } => {
                Some(key.clone().unwrap_or_default())
            }
            _ => None,
        };
        let message = match &duplicate_key {
            Some(key) => format!("duplicate key `{key}` (each key may appear once)"),
            None => {
                // The rendered message ends with " at line L column C" when
                // the parser knows the position, which has its own fields.
                let message = e.to_string();
                match message.rfind(" at line ") {
                    Some(i) if location.is_some() => message[..i].to_owned(),
                    _ => message,
                }
            }
        };
        Self {
            line: location.map(|l| l.line() as usize),
            column: location.map(|l| l.column() as usize),
            message,
            duplicate_key,
        }
    }
}

/// The parser's settings: YAML 1.2 booleans, plain messages (mavpc prints
/// file, line and key itself), the default expansion budget, and what a
/// repeated key does.
fn options(duplicate_keys: DuplicateKeyPolicy) -> Options {
    let mut options = Options::default();
    options.duplicate_keys = duplicate_keys;
    options.strict_booleans = true;
    options.with_snippet = false;
    options
}

/// Deserializes a YAML document into `T`; a repeated mapping key is an error.
/// A type error's message starts with the key path where it happened
/// (`zones[0]: missing field `kind``), as well as carrying its line.
pub fn from_str<T: DeserializeOwned>(text: &str) -> Result<T, YamlError> {
    let mut path = String::new();
    serde_saphyr::with_deserializer_from_str_with_options(
        text,
        options(DuplicateKeyPolicy::Error),
        |de| {
            serde_path_to_error::deserialize(de).map_err(|e| {
                path = e.path().to_string();
                e.into_inner()
            })
        },
    )
    .map_err(|e| {
        let mut e = YamlError::from(e);
        if !path.is_empty() && path != "." && e.duplicate_key.is_none() {
            e.message = format!("{path}: {}", e.message);
        }
        e
    })
}

/// A YAML mapping kept in document order (the parser rejects repeated keys).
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
                let mut entries = Vec::new();
                while let Some(entry) = map.next_entry()? {
                    entries.push(entry);
                }
                Ok(OrderedMap(entries))
            }
        }
        d.deserialize_map(OrderedVisitor(PhantomData))
    }
}

/// An untyped YAML value as its JSON image, so that the rest of the program
/// never sees the YAML library's types.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(transparent)]
pub struct JsonImage(pub serde_json::Value);

/// The shape of a document with the position of every mapping key, read by
/// the parser itself (no line scanning): what [`KeyLines`] walks.
#[derive(Debug, Default)]
enum KeyTree {
    Mapping(Vec<(Spanned<String>, KeyTree)>),
    Sequence(Vec<KeyTree>),
    #[default]
    Scalar,
}

impl<'de> Deserialize<'de> for KeyTree {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct TreeVisitor;
        impl<'de> Visitor<'de> for TreeVisitor {
            type Value = KeyTree;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("any YAML value")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<KeyTree, A::Error> {
                let mut entries = Vec::new();
                while let Some(key) = map.next_key::<Spanned<KeyText>>()? {
                    let key = Spanned::new(key.value.0, key.referenced, key.defined);
                    entries.push((key, map.next_value()?));
                }
                Ok(KeyTree::Mapping(entries))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<KeyTree, A::Error> {
                let mut items = Vec::new();
                while let Some(item) = seq.next_element()? {
                    items.push(item);
                }
                Ok(KeyTree::Sequence(items))
            }
            fn visit_bool<E>(self, _: bool) -> Result<KeyTree, E> {
                Ok(KeyTree::Scalar)
            }
            fn visit_i64<E>(self, _: i64) -> Result<KeyTree, E> {
                Ok(KeyTree::Scalar)
            }
            fn visit_u64<E>(self, _: u64) -> Result<KeyTree, E> {
                Ok(KeyTree::Scalar)
            }
            fn visit_f64<E>(self, _: f64) -> Result<KeyTree, E> {
                Ok(KeyTree::Scalar)
            }
            fn visit_str<E>(self, _: &str) -> Result<KeyTree, E> {
                Ok(KeyTree::Scalar)
            }
            fn visit_unit<E>(self) -> Result<KeyTree, E> {
                Ok(KeyTree::Scalar)
            }
            fn visit_none<E>(self) -> Result<KeyTree, E> {
                Ok(KeyTree::Scalar)
            }
        }
        d.deserialize_any(TreeVisitor)
    }
}

/// A mapping key as text, whatever scalar it is written as (`5:`, `true:`).
struct KeyText(String);

impl<'de> Deserialize<'de> for KeyText {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        JsonImage::deserialize(d).map(|v| {
            KeyText(match v.0 {
                serde_json::Value::String(s) => s,
                other => other.to_string(),
            })
        })
    }
}

impl KeyTree {
    /// The line of the last key on `path` that the document has (numeric
    /// segments index sequences), and whether the whole path was found.
    fn line_of(&self, path: &[&str]) -> (Option<usize>, bool) {
        let Some((first, rest)) = path.split_first() else {
            return (None, true);
        };
        let found = match self {
            KeyTree::Mapping(entries) => entries
                .iter()
                .find(|(k, _)| k.value == *first)
                .map(|(key, child)| (Some(key.referenced.line() as usize), child)),
            KeyTree::Sequence(items) => first
                .parse::<usize>()
                .ok()
                .and_then(|i| items.get(i))
                .map(|child| (None, child)),
            KeyTree::Scalar => None,
        };
        let Some((line, child)) = found else {
            return (None, false);
        };
        let (deeper, exact) = child.line_of(rest);
        (deeper.or(line), exact)
    }
}

/// The line (1-based) of every mapping key of a YAML document, read once,
/// for semantic errors the parser cannot place (unknown step kind, missing
/// file, cycle). A document that does not parse has no lines.
pub struct KeyLines(Option<KeyTree>);

impl KeyLines {
    pub fn new(text: &str) -> Self {
        Self(serde_saphyr::from_str_with_options(text, options(DuplicateKeyPolicy::FirstWins)).ok())
    }

    /// The line of the key at `path`. Numeric path segments index sequences;
    /// when the full path is not found, the line of the deepest key found on
    /// the way is returned. A repeated key is located at its first occurrence.
    pub fn line(&self, path: &[&str]) -> Option<usize> {
        self.0.as_ref()?.line_of(path).0
    }

    /// The line of the first occurrence of the key at `path`, only if the
    /// document has that whole path.
    pub fn exact(&self, path: &[&str]) -> Option<usize> {
        match self.0.as_ref()?.line_of(path) {
            (line, true) => line,
            (_, false) => None,
        }
    }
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
        let keys = KeyLines::new(DOC);
        assert_eq!(keys.line(&["steps", "alpha", "params", "order"]), Some(6));
        assert_eq!(keys.line(&["steps", "beta", "kind"]), Some(8));
        // A sequence index is not a key: the enclosing key's line.
        assert_eq!(
            keys.line(&["steps", "beta", "inputs", "data", "0"]),
            Some(10)
        );
        // Flow style is located by the parser too.
        assert_eq!(keys.line(&["steps", "beta", "params", "sigma"]), Some(12));
        // A missing key: the deepest key found.
        assert_eq!(keys.line(&["steps", "beta", "params", "nu"]), Some(12));
        assert_eq!(keys.line(&["nothing"]), None);
        assert_eq!(keys.exact(&["steps", "beta", "params", "nu"]), None);
        assert_eq!(keys.exact(&["steps", "beta"]), Some(7));
        // A repeated key: its first occurrence.
        assert_eq!(
            KeyLines::new("a:\n  x: 1\nb: 2\na: 3\n").line(&["a"]),
            Some(1)
        );
    }

    #[test]
    fn repeated_keys_are_errors_with_their_line() {
        for doc in ["a: 1\nb: 2\na: 3\n", "m: {a: 1, b: 2, a: 3}\n"] {
            let err = from_str::<OrderedMap<serde_json::Value>>(doc).unwrap_err();
            assert_eq!(err.duplicate_key.as_deref(), Some("a"), "{err}");
            assert!(err.message.contains("duplicate key `a`"), "{err}");
            assert_eq!(err.line, Some(if doc.starts_with('m') { 1 } else { 3 }));
        }
        let ok = from_str::<OrderedMap<i32>>("b: 1\na: 2\n").unwrap();
        assert_eq!(ok.0, vec![("b".to_owned(), 1), ("a".to_owned(), 2)]);
    }

    #[test]
    fn an_alias_bomb_is_refused_not_expanded() {
        // Nine levels of ten aliases each: 10^9 nodes if expanded.
        let mut doc = String::from("a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n");
        for i in 1..=9 {
            let p = i - 1;
            doc.push_str(&format!(
                "a{i}: &a{i} [*a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}]\n"
            ));
        }
        assert!(from_str::<JsonImage>(&doc).is_err());
    }

    #[test]
    fn scalars_resolve_as_yaml_1_2() {
        let v: JsonImage =
            from_str("order: 5\nsigma: 1.5e-2\nnames: [u, w]\nflag: yes\non: off\nt: true\n")
                .unwrap();
        assert_eq!(v.0["order"], serde_json::json!(5));
        assert_eq!(v.0["sigma"], serde_json::json!(0.015));
        assert_eq!(v.0["names"], serde_json::json!(["u", "w"]));
        assert_eq!(v.0["flag"], serde_json::json!("yes"));
        assert_eq!(v.0["on"], serde_json::json!("off"));
        assert_eq!(v.0["t"], serde_json::json!(true));
        assert!(from_str::<JsonImage>("x: .inf\n").is_err());
    }

    #[test]
    fn type_errors_name_their_key_path() {
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct Zone {
            kind: String,
        }
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct Doc {
            zones: Vec<Zone>,
        }
        let err = from_str::<Doc>("zones:\n  - kind: a\n  - name: b\n").unwrap_err();
        assert!(err.message.starts_with("zones[1]: "), "{err}");
        assert!(err.message.contains("missing field `kind`"), "{err}");
        assert_eq!(err.line, Some(3), "{err}");
    }

    #[test]
    fn syntax_errors_carry_their_position() {
        let err = from_str::<JsonImage>("a: 1\nb: [1, 2\nc: 3\n").unwrap_err();
        assert!(err.line.is_some(), "{err}");
        assert!(!err.message.contains(" at line "), "{err}");
    }
}
