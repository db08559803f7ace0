//! Where artifacts are published, and their rendered forms.
//!
//! The naming scheme is fixed for reviewers and other tools:
//! `results/tables/<id>.{csv,md,tex,json}`, `results/models/<id>.json`,
//! `paper_figures/<id>.{png,svg}` with the figure's data in
//! `results/figures/<id>.json`, `results/<path>` for documents, and
//! `results/artifacts/<step>/<name>.json` for data other steps consume.
//!
//! Every artifact's JSON image (what downstream steps receive) is itself one
//! of its published files — `<id>.json` for tables and figures, the file
//! itself for models, values and internal data, and the text for documents
//! (its JSON image is the JSON string of the file) — so a clone holding the
//! committed files can rebuild every cache object byte-exactly and verify it
//! against the manifest (see `rehydrate`).

use super::artifact::Artifact;
use super::step::Publish;
use mavpc_render::figures;

/// The rendered files of one artifact: (project-relative path, bytes).
pub type Rendered = Vec<(String, Vec<u8>)>;

/// Directories of a pipeline relative to its root (`/`-separated).
#[derive(Debug, Clone)]
pub struct Layout {
    pub results: String,
    pub figures: String,
}

impl Layout {
    /// The published paths (without rendering) — used to reject two steps
    /// publishing the same file.
    pub fn paths(&self, publish: &Publish, step: &str, name: &str) -> Vec<String> {
        match publish {
            Publish::Table(id) => ["csv", "md", "tex", "json"]
                .iter()
                .map(|e| format!("{}/tables/{id}.{e}", self.results))
                .collect(),
            Publish::Model(id) => vec![format!("{}/models/{id}.json", self.results)],
            Publish::Figure(id) => vec![
                format!("{}/{id}.png", self.figures),
                format!("{}/{id}.svg", self.figures),
                format!("{}/figures/{id}.json", self.results),
            ],
            Publish::Results(rel) => vec![format!("{}/{rel}", self.results)],
            Publish::Internal => vec![format!("{}/artifacts/{step}/{name}.json", self.results)],
        }
    }

    /// Renders `artifact` into its published files, checking that its kind
    /// fits the declared publication.
    pub fn render(
        &self,
        publish: &Publish,
        step: &str,
        name: &str,
        artifact: &Artifact,
        json: &[u8],
    ) -> Result<Rendered, String> {
        let paths = self.paths(publish, step, name);
        let mismatch = |expected: &str| {
            Err(format!(
                "artifact `{name}` is a {} but is declared as {expected}",
                artifact.kind_name()
            ))
        };
        match (publish, artifact) {
            (Publish::Table(_), Artifact::Table(t)) => Ok(paths
                .into_iter()
                .zip([
                    t.to_csv().into_bytes(),
                    t.to_markdown().into_bytes(),
                    t.to_latex().into_bytes(),
                    json.to_vec(),
                ])
                .collect()),
            (Publish::Table(_), _) => mismatch("a table"),
            (Publish::Figure(_), Artifact::Figure(f)) => {
                let png = figures::render_png(f).map_err(|e| e.to_string())?;
                let svg = figures::render_svg(f).map_err(|e| e.to_string())?;
                Ok(paths
                    .into_iter()
                    .zip([png, svg.into_bytes(), json.to_vec()])
                    .collect())
            }
            (Publish::Figure(_), _) => mismatch("a figure"),
            (Publish::Model(_), Artifact::Value(_)) => Ok(vec![(paths[0].clone(), json.to_vec())]),
            (Publish::Model(_), _) => mismatch("a model (value)"),
            (Publish::Results(_), Artifact::Text(t)) => {
                Ok(vec![(paths[0].clone(), t.clone().into_bytes())])
            }
            (Publish::Results(_), Artifact::Value(_)) => {
                Ok(vec![(paths[0].clone(), json.to_vec())])
            }
            (Publish::Results(_), _) => mismatch("a document (text or value)"),
            (Publish::Internal, _) => Ok(vec![(paths[0].clone(), json.to_vec())]),
        }
    }
}

/// The JSON image of an artifact (what downstream steps receive), pretty and
/// deterministic.
pub fn json_image(artifact: &Artifact) -> Result<Vec<u8>, String> {
    let mut bytes = match artifact {
        Artifact::Table(t) => serde_json::to_vec_pretty(t),
        Artifact::Figure(f) => serde_json::to_vec_pretty(f),
        Artifact::Value(v) => serde_json::to_vec_pretty(v),
        Artifact::Text(t) => serde_json::to_vec_pretty(t),
    }
    .map_err(|e| e.to_string())?;
    bytes.push(b'\n');
    Ok(bytes)
}
