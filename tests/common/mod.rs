//! Helpers shared by the integration tests (each test binary uses a subset).
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The project root (the checkout under test).
pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A scratch directory for one test (`mavpc-<tag>-…` under the system's
/// temporary directory), removed when the guard drops, a failing test's too.
pub fn scratch_dir(tag: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("mavpc-{tag}-"))
        .tempdir()
        .expect("a scratch directory under the system's temporary directory")
}

/// Copies the tree `from` into `to` (created), e.g. the shipped `data/` into a
/// scratch project.
pub fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap().flatten() {
        let dest = to.join(entry.file_name());
        if entry.path().is_dir() {
            copy_dir(&entry.path(), &dest);
        } else {
            std::fs::copy(entry.path(), dest).unwrap();
        }
    }
}

/// Every file the pipeline published under `root` (`results/`, `paper_figures/`),
/// project-relative with `/` separators, with its bytes; the cache and any file
/// named in `skip` (e.g. `manifest.json`) left out.
pub fn published_files(root: &Path, skip: &[&str]) -> std::collections::BTreeMap<String, Vec<u8>> {
    fn walk(
        dir: &Path,
        root: &Path,
        skip: &[&str],
        out: &mut std::collections::BTreeMap<String, Vec<u8>>,
    ) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            let name = e.file_name();
            if name == ".cache" || skip.iter().any(|s| name == *s) {
                continue;
            }
            if p.is_dir() {
                walk(&p, root, skip, out);
            } else {
                let rel = p
                    .strip_prefix(root)
                    .unwrap()
                    .to_string_lossy()
                    .replace('\\', "/");
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = std::collections::BTreeMap::new();
    for top in ["results", "paper_figures"] {
        walk(&root.join(top), root, skip, &mut out);
    }
    out
}

/// One CSV line written by the render crate, split into cells (quoted cells
/// may hold commas and doubled quotes).
pub fn split_csv(line: &str) -> Vec<String> {
    let (mut cells, mut cell, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cell.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => cells.push(std::mem::take(&mut cell)),
            _ => cell.push(c),
        }
    }
    cells.push(cell);
    cells
}
