//! `mavpc diff [A] [B]`: what changed between two runs or revisions — the
//! parameters of every step, and every table cell and model number whose value
//! changed beyond the printed-digit tolerance the report uses
//! ([`mavpc_report::comparison`]): a table cell is unchanged when B's value
//! rounds to A's printed text (at the column's display precision). Model
//! numbers and parameters are stored at full precision (the shortest text that
//! round-trips), where that rule reduces to equality, so they are compared as
//! numbers: any difference is a change.
//!
//! A side is a results directory (holding `manifest.json`) or a git revision
//! (its committed `results/`). Tables are compared through their JSON image
//! (`tables/<id>.json`), which holds the display precision.

use mavpc_render::tables::{format_display, Cell, Table};
use mavpc_report::comparison::{check, Printed, Tolerance};
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Where one side of a diff comes from.
pub enum Side {
    /// A results directory; the manifest's paths are relative to `root`.
    Dir { root: PathBuf, results: PathBuf },
    /// A git revision of the project at `root` (its `results/`).
    Rev { root: PathBuf, rev: String },
}

impl Side {
    /// A directory holding a manifest, else a git revision.
    pub fn parse(root: &Path, arg: &str) -> Self {
        let dir = root.join(arg);
        if dir.join("manifest.json").is_file() {
            Side::Dir {
                root: root.to_path_buf(),
                results: dir,
            }
        } else {
            Side::Rev {
                root: root.to_path_buf(),
                rev: arg.to_owned(),
            }
        }
    }

    fn read(&self, path: &str) -> anyhow::Result<Vec<u8>> {
        match self {
            Side::Dir { root, .. } => std::fs::read(root.join(path))
                .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", root.join(path).display())),
            Side::Rev { root, rev } => {
                let out = std::process::Command::new("git")
                    .arg("-C")
                    .arg(root)
                    .args(["show", &format!("{rev}:{path}")])
                    .output()?;
                anyhow::ensure!(
                    out.status.success(),
                    "`git show {rev}:{path}` failed: {}",
                    String::from_utf8_lossy(&out.stderr).trim()
                );
                Ok(out.stdout)
            }
        }
    }

    fn manifest(&self) -> anyhow::Result<Value> {
        let bytes = match self {
            Side::Dir { results, .. } => std::fs::read(results.join("manifest.json"))?,
            Side::Rev { .. } => self.read("results/manifest.json")?,
        };
        Ok(serde_json::from_slice(&bytes)?)
    }
}

/// One changed value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Change {
    /// `step.param`, a table file and cell, or a model file and index path.
    pub what: String,
    /// The value on side A (None: absent there).
    pub a: Option<String>,
    pub b: Option<String>,
}

/// Every difference between two sides.
#[derive(Debug, Default, Serialize)]
pub struct Diff {
    pub params: Vec<Change>,
    pub tables: Vec<Change>,
    pub models: Vec<Change>,
    /// Published tables or models present on only one side (path, side).
    pub only_in: Vec<Change>,
}

impl Diff {
    pub fn is_empty(&self) -> bool {
        self.params.is_empty()
            && self.tables.is_empty()
            && self.models.is_empty()
            && self.only_in.is_empty()
    }

    /// The human-readable listing.
    pub fn render(&self) -> String {
        if self.is_empty() {
            return "no changes in parameters, tables or models\n".into();
        }
        let mut out = String::new();
        for (title, changes) in [
            ("parameters", &self.params),
            ("tables", &self.tables),
            ("models", &self.models),
            ("published on one side only", &self.only_in),
        ] {
            if changes.is_empty() {
                continue;
            }
            out.push_str(&format!("{title} ({}):\n", changes.len()));
            for c in changes {
                let show = |v: &Option<String>| v.clone().unwrap_or_else(|| "(absent)".into());
                out.push_str(&format!("  {}: {} → {}\n", c.what, show(&c.a), show(&c.b)));
            }
        }
        out
    }
}

/// `mavpc diff A B [--json]`: the listing (or its JSON) of what changed.
pub fn command(root: &Path, a: &str, b: &str, json: bool) -> anyhow::Result<String> {
    let d = diff(&Side::parse(root, a), &Side::parse(root, b))?;
    Ok(if json {
        serde_json::to_string_pretty(&d)? + "\n"
    } else {
        d.render()
    })
}

/// Compares side `a` with side `b`.
pub fn diff(a: &Side, b: &Side) -> anyhow::Result<Diff> {
    let (ma, mb) = (a.manifest()?, b.manifest()?);
    let mut d = Diff {
        params: param_changes(&ma, &mb),
        ..Diff::default()
    };
    let (fa, fb) = (published(&ma), published(&mb));
    for (id, (path_a, hash_a)) in &fa {
        let Some((path_b, hash_b)) = fb.get(id) else {
            d.only_in.push(only(path_a, true));
            continue;
        };
        if hash_a == hash_b {
            continue;
        }
        let (bytes_a, bytes_b) = (a.read(path_a)?, b.read(path_b)?);
        if id.2 == "table" {
            let ta: Table = serde_json::from_slice(&bytes_a)?;
            let tb: Table = serde_json::from_slice(&bytes_b)?;
            d.tables.extend(table_changes(path_b, &ta, &tb));
        } else {
            let (va, vb): (Value, Value) = (
                serde_json::from_slice(&bytes_a)?,
                serde_json::from_slice(&bytes_b)?,
            );
            let mut changes = Vec::new();
            value_changes(path_b, &va, &vb, &mut changes);
            d.models.extend(changes);
        }
    }
    for (id, (path_b, _)) in &fb {
        if !fa.contains_key(id) {
            d.only_in.push(only(path_b, false));
        }
    }
    Ok(d)
}

fn only(path: &str, in_a: bool) -> Change {
    let present = Some("published".to_owned());
    Change {
        what: path.to_owned(),
        a: if in_a { present.clone() } else { None },
        b: if in_a { None } else { present },
    }
}

/// (step, artifact, "table" | "model") → (path, hash) of the tables' JSON
/// images and the models of a manifest.
fn published(manifest: &Value) -> BTreeMap<(String, String, &'static str), (String, String)> {
    let mut out = BTreeMap::new();
    let Some(artifacts) = manifest["artifacts"].as_object() else {
        return out;
    };
    for (path, entry) in artifacts {
        let class = if path.contains("/tables/") && path.ends_with(".json") {
            "table"
        } else if path.contains("/models/") && path.ends_with(".json") {
            "model"
        } else {
            continue;
        };
        let text = |k: &str| entry[k].as_str().unwrap_or_default().to_owned();
        out.insert(
            (text("step"), text("artifact"), class),
            (path.clone(), text("hash")),
        );
    }
    out
}

/// Changed parameters, as `step.key.path`.
fn param_changes(a: &Value, b: &Value) -> Vec<Change> {
    let steps = |m: &Value| -> BTreeMap<String, Value> {
        m["steps"]
            .as_object()
            .map(|s| {
                s.iter()
                    .map(|(k, v)| (k.clone(), v["params"].clone()))
                    .collect()
            })
            .unwrap_or_default()
    };
    let (sa, sb) = (steps(a), steps(b));
    let mut changes = Vec::new();
    for (name, pa) in &sa {
        if let Some(pb) = sb.get(name) {
            value_changes(name, pa, pb, &mut changes);
        }
    }
    changes
}

/// Changed leaves of two JSON values under `at` (numbers as numbers, so
/// `2` and `2.0` are equal).
fn value_changes(at: &str, a: &Value, b: &Value, out: &mut Vec<Change>) {
    match (a, b) {
        (Value::Object(oa), Value::Object(ob)) => {
            let keys: std::collections::BTreeSet<&String> = oa.keys().chain(ob.keys()).collect();
            for k in keys {
                let here = format!("{at}.{k}");
                match (oa.get(k), ob.get(k)) {
                    (Some(x), Some(y)) => value_changes(&here, x, y, out),
                    (x, y) => out.push(change(here, x, y)),
                }
            }
        }
        (Value::Array(xa), Value::Array(xb)) if xa.len() == xb.len() => {
            for (i, (x, y)) in xa.iter().zip(xb).enumerate() {
                value_changes(&format!("{at}[{i}]"), x, y, out);
            }
        }
        (Value::Number(x), Value::Number(y)) => {
            if x.as_f64() != y.as_f64() {
                out.push(change(at.to_owned(), Some(a), Some(b)));
            }
        }
        _ if a == b => {}
        _ => out.push(change(at.to_owned(), Some(a), Some(b))),
    }
}

fn change(what: String, a: Option<&Value>, b: Option<&Value>) -> Change {
    Change {
        what,
        a: a.map(Value::to_string),
        b: b.map(Value::to_string),
    }
}

/// Whether `b` rounds to the printed text `a` (the report's default tolerance:
/// half a unit of the last printed digit).
fn same_printed(a: &str, b: f64) -> bool {
    Printed::parse(a).is_some_and(|p| check(&p, b, Tolerance::default()).within)
}

/// Changed cells of two versions of a table, named by row label (its first
/// cell) and column.
fn table_changes(path: &str, a: &Table, b: &Table) -> Vec<Change> {
    let mut out = Vec::new();
    if a.rows.len() != b.rows.len() || a.columns.len() != b.columns.len() {
        out.push(Change {
            what: format!("{path} shape"),
            a: Some(format!("{}×{}", a.rows.len(), a.columns.len())),
            b: Some(format!("{}×{}", b.rows.len(), b.columns.len())),
        });
        return out;
    }
    for (r, (ra, rb)) in a.rows.iter().zip(&b.rows).enumerate() {
        let label = match ra.first() {
            Some(Cell::Text(t)) => format!("row {} ({t})", r + 1),
            _ => format!("row {}", r + 1),
        };
        for ((ca, cb), col) in ra.iter().zip(rb).zip(&a.columns) {
            let shown = |c: &Cell| match c {
                Cell::Number(x) => Some(format_display(*x, col.display)),
                Cell::Text(t) => Some(t.clone()),
                Cell::Missing => None,
            };
            let unchanged = match (ca, cb) {
                (Cell::Number(x), Cell::Number(y)) => {
                    same_printed(&format_display(*x, col.display), *y)
                }
                _ => ca == cb,
            };
            if !unchanged {
                out.push(Change {
                    what: format!("{path} {label}, {}", col.name),
                    a: shown(ca),
                    b: shown(cb),
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavpc_render::tables::Precision;

    /// A results directory with one table (value `x` at 3 decimals), one
    /// model and the `order` parameter of step `pc`.
    fn side(dir: &Path, order: u32, x: f64, model: f64) -> Side {
        let table =
            Table::new("t", &["quantity", "value"]).with_precision("value", Precision::Decimals(3));
        let mut table = table;
        table.push(vec!["mean".into(), x.into()]);
        table.push(vec!["sd".into(), 2.0.into()]);
        let table_json = serde_json::to_vec(&table).unwrap();
        let model_json = serde_json::to_vec(&serde_json::json!({"A": [[1.0, model]]})).unwrap();
        let hash = |b: &[u8]| mavpc_engine::cache::hash_bytes(b);
        std::fs::create_dir_all(dir.join("tables")).unwrap();
        std::fs::create_dir_all(dir.join("models")).unwrap();
        std::fs::write(dir.join("tables/table_1.json"), &table_json).unwrap();
        std::fs::write(dir.join("models/eq_1.json"), &model_json).unwrap();
        let rel = |f: &str| format!("{}/{f}", dir.file_name().unwrap().to_string_lossy());
        let manifest = serde_json::json!({
            "steps": {"pc": {"params": {"order": order, "basis": "hermite"}}},
            "artifacts": {
                rel("tables/table_1.json"): {"step": "pc", "artifact": "table_1", "hash": hash(&table_json)},
                rel("models/eq_1.json"): {"step": "pc", "artifact": "eq_1", "hash": hash(&model_json)},
            }
        });
        std::fs::write(dir.join("manifest.json"), manifest.to_string()).unwrap();
        Side::Dir {
            root: dir.parent().unwrap().to_path_buf(),
            results: dir.to_path_buf(),
        }
    }

    #[test]
    fn lists_exactly_the_values_that_changed_beyond_their_printed_digits() {
        let scratch = tempfile::tempdir().unwrap();
        let root = scratch.path();
        let a = side(&root.join("a"), 5, 0.5211, 0.25);
        // 0.52114 prints as 0.521 like 0.5211: no change; any change of a
        // model number is one.
        let same = side(&root.join("same"), 5, 0.52114, 0.25);
        let b = side(&root.join("b"), 7, 0.5226, 0.2500001);
        let unchanged = diff(&a, &same).unwrap();
        assert!(unchanged.is_empty(), "{}", unchanged.render());
        let d = diff(&a, &b).unwrap();
        let change = |what: &str, a: &str, b: &str| Change {
            what: what.into(),
            a: Some(a.into()),
            b: Some(b.into()),
        };
        assert_eq!(d.params, vec![change("pc.order", "5", "7")]);
        assert_eq!(
            d.tables,
            vec![change(
                "b/tables/table_1.json row 1 (mean), value",
                "0.521",
                "0.523"
            )]
        );
        assert_eq!(
            d.models,
            vec![change("b/models/eq_1.json.A[0][1]", "0.25", "0.2500001")]
        );
        assert!(d.only_in.is_empty());
    }
}
