//! Where artifacts are published, and their rendered forms.
//!
//! The naming scheme is fixed for reviewers and other tools:
//! `results/tables/<id>.{csv,md,tex,json}`, `results/models/<id>.json`,
//! `paper_figures/<id>.{png,svg}` with each figure's data and description in
//! `results/figures/<id>.{csv,json}`, `results/<path>` for documents, and
//! `results/artifacts/<step>/<name>.json` for data other steps consume.
//!
//! Every artifact's JSON image (what downstream steps receive) is itself one
//! of its published files — `<id>.json` for tables and figures, the file
//! itself for models, values and internal data, and the text for documents
//! (its JSON image is the JSON string of the file) — so a clone holding the
//! committed files can rebuild every cache object byte-exactly and verify it
//! against the manifest (see `rehydrate`).

use super::artifact::Artifact;
use super::ids::Publish;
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
            Publish::Figure(id) => {
                let mut paths: Vec<String> = ["png", "svg"]
                    .iter()
                    .map(|e| format!("{}/{id}.{e}", self.figures))
                    .collect();
                paths.extend(
                    ["csv", "json"]
                        .iter()
                        .map(|e| format!("{}/figures/{id}.{e}", self.results)),
                );
                paths
            }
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
                let data = figures::data_csv(f).into_bytes();
                Ok(paths
                    .into_iter()
                    .zip([png, svg.into_bytes(), data, json.to_vec()])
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

/// One figure of the contact sheet.
pub struct SheetEntry {
    pub id: String,
    pub step: String,
    pub figure: figures::Figure,
}

/// `paper_figures/README.md`: every figure as a thumbnail with its caption,
/// the step that made it, and one line on how it compares with the
/// publication (the figure's own comparison, else its footnote's first
/// sentence), so a reader can scan them all on one page.
pub fn contact_sheet(entries: &[SheetEntry]) -> String {
    let mut out = String::from(
        "# Figures\n\nGenerated by `mavpc run` (do not edit): every figure the pipeline \
         publishes, with the step that made it. Each figure's data is in \
         `results/figures/<id>.csv` (one row per point per series) and its full \
         description in `results/figures/<id>.json`; `results/REPORT.md` compares \
         every figure with the publication.\n\n\
         | figure | caption | step | against the publication |\n|---|---|---|---|\n",
    );
    for e in entries {
        let comparison = e
            .figure
            .comparison
            .clone()
            .or_else(|| e.figure.footnote.as_deref().map(first_sentence))
            .unwrap_or_else(|| "see REPORT.md".into());
        out.push_str(&format!(
            "| [<img src=\"{id}.png\" width=\"260\" alt=\"{id}\">]({id}.png)<br>`{id}` | {} | `{}` | {} |\n",
            cell(&figures::text::plain(&e.figure.caption)),
            e.step,
            cell(&figures::text::plain(&comparison)),
            id = e.id,
        ));
    }
    out
}

fn first_sentence(text: &str) -> String {
    match text.find(". ") {
        Some(i) => text[..=i].to_owned(),
        None => text.to_owned(),
    }
}

/// Text for a Markdown table cell.
fn cell(text: &str) -> String {
    text.replace('|', "\\|").replace('\n', " ")
}
