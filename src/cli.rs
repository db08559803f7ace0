//! The `mavpc` command line.

mod diff;

use mavpc_engine::{
    default_reporter, Accepts, ConfigError, Engine, Freshness, Outcome, Overrides, Pipeline,
    Publish, Registry, RunOptions, Source, StepInstance, StepKind,
};

use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const ABOUT: &str =
    "Regenerate every figure and table of Roberts (2012), 'Polynomial Chaos Analysis of \
Micro Air Vehicles in Turbulence', and the gust study of Case (1967) from raw data.";

const LONG_ABOUT: &str = "Regenerate every figure and table of Roberts (2012), 'Polynomial Chaos Analysis of \
Micro Air Vehicles in Turbulence', and the gust study of Case (1967) from raw data.

A pipeline file (pipeline.yaml) names the steps, their inputs (data files, or artifacts of other steps) and \
their parameters. Each step's results are cached under a key made of its kind and version, its parameters, the \
content of its input files and the artifacts it consumes: a step reruns only when one of these changes, and a \
step whose upstream reran but reproduced the same artifacts stays cached.

Results: tables in results/tables/ (CSV, Markdown, LaTeX), matrix models in results/models/, figures in \
paper_figures/ (PNG and SVG), the comparison with the publications in results/REPORT.md, and the provenance of \
every file in results/manifest.json.

Typical session:
  mavpc run pipeline.yaml          run what is stale (all of it, the first time)
  mavpc status pipeline.yaml       what is fresh, what would rerun and why
  mavpc run --set pc_expand.order=7 --results experiments/order7
                                   an exploration, published beside the paper's results
  mavpc dag pipeline.yaml          the step graph
  mavpc steps avl_scaling          a step kind's inputs, parameters and artifacts";

#[derive(Parser)]
#[command(name = "mavpc", version, about = ABOUT, long_about = LONG_ABOUT)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run every stale step of a pipeline, in parallel where the graph allows.
    #[command(long_about = "Run every stale step of a pipeline.

Steps run in dependency order, independent ones in parallel (up to --jobs). A step whose cached artifacts are \
current is not run; its artifacts are copied to their published paths if those are missing or were edited. A \
failing step stops only the steps that depend on it: independent work finishes, and the exit code is 1.

A fresh clone is fresh: the committed results/manifest.json is the lock file, and a step whose committed files match it is rebuilt into the cache from them (each file verified by its hash) instead of rerunning.

--set STEP.KEY=VALUE overrides a parameter (VALUE is YAML), checked like pipeline.yaml; the manifest records the overrides. With --results DIR the run publishes into DIR (figures in DIR/paper_figures) and leaves the committed results untouched; the cache is shared, so only what the override changes reruns.

Examples:
  mavpc run pipeline.yaml
  mavpc run pipeline.yaml --only pc_expand        pc_expand and whatever stale steps it needs
  mavpc run pipeline.yaml --downstream pc_expand  pc_expand, everything that consumes it, and what they need
  mavpc run pipeline.yaml -f avl_scaling          recompute avl_scaling even if cached
  mavpc run pipeline.yaml -n                      say what would run and why
  mavpc run --set pc_expand.order=7 --set lqr.r_diagonal=[2,1,1] --results experiments/a")]
    Run {
        /// The pipeline file.
        #[arg(default_value = "pipeline.yaml")]
        pipeline: PathBuf,
        /// Run only these steps, plus the stale steps they need (nothing downstream).
        #[arg(long, num_args = 1.., value_name = "STEP")]
        only: Vec<String>,
        /// Run these steps and everything downstream of them (plus the stale steps
        /// those need).
        #[arg(long, num_args = 1.., value_name = "STEP")]
        downstream: Vec<String>,
        /// Rerun these steps even if their cache is current (dependents rerun only if
        /// the artifacts change).
        #[arg(long, short = 'f', num_args = 1.., value_name = "STEP")]
        force: Vec<String>,
        /// Rerun every step.
        #[arg(long, conflicts_with = "force")]
        force_all: bool,
        /// Steps to run at once (default: the number of cores).
        #[arg(long, short, value_name = "N")]
        jobs: Option<usize>,
        /// Print what would run and why, without running anything.
        #[arg(long, short = 'n')]
        dry_run: bool,
        /// Hash every cache object and published file. Without it a file whose size,
        /// mtime, ctime and inode are those recorded when it last verified is trusted.
        #[arg(long)]
        verify: bool,
        #[command(flatten)]
        overrides: OverrideArgs,
    },
    /// Show every step as fresh or stale, and why a stale step would rerun.
    #[command(long_about = "Show every step as fresh or stale, and why.

fresh: the cache holds intact artifacts for the step's current inputs, parameters and version.
stale: it would run; the reason names what changed since its last run (an input file, a parameter with its old \
and new value, the step version, an upstream step that is itself stale), or 'never run'.")]
    Status {
        #[arg(default_value = "pipeline.yaml")]
        pipeline: PathBuf,
        /// Print the status as JSON: {"pipeline", "fresh", "stale", "steps": [{"name",
        /// "fresh", "key" | "reasons"}]}.
        #[arg(long, conflicts_with = "quiet")]
        json: bool,
        /// Print nothing; exit 1 if any step is stale (for scripts and CI).
        #[arg(long, short = 'q')]
        quiet: bool,
        #[command(flatten)]
        overrides: OverrideArgs,
    },
    /// Draw the step graph as a text tree, or as Graphviz with --dot.
    #[command(long_about = "Draw the step graph.

Each step is shown with its kind and input files; steps that consume its artifacts are indented below it (a step \
with several upstream steps appears under each, marked ↑ after the first). --artifacts lists what each step \
publishes. --dot prints Graphviz: mavpc dag --dot | dot -Tsvg > dag.svg")]
    Dag {
        #[arg(default_value = "pipeline.yaml")]
        pipeline: PathBuf,
        /// Graphviz output.
        #[arg(long, conflicts_with = "mermaid")]
        dot: bool,
        /// Mermaid flowchart (renders on GitHub and in most Markdown editors).
        #[arg(long)]
        mermaid: bool,
        /// List each step's artifacts and where they are published.
        #[arg(long)]
        artifacts: bool,
    },
    /// What changed between two runs or revisions: parameters, table cells, model numbers.
    #[command(long_about = "What changed between two runs or revisions.

Each side is a results directory (holding manifest.json, e.g. results or experiments/a) or a git revision (its \
committed results/). Default: A = HEAD, B = results (the working tree). Lists the changed parameters of every \
step, and every table cell and model number whose value changed: a number is unchanged when B's value rounds \
to A's printed text (the column's display precision for tables, the shortest representation for models) — \
the tolerance the report uses against the publications.

Examples:
  mavpc diff                          committed results against the working tree
  mavpc diff results experiments/a    the paper's results against an exploration
  mavpc diff HEAD~3 HEAD --json")]
    Diff {
        /// Side A: a results directory or a git revision.
        #[arg(default_value = "HEAD")]
        a: String,
        /// Side B: a results directory or a git revision.
        #[arg(default_value = "results")]
        b: String,
        /// Print the changes as JSON: {"params", "tables", "models", "only_in"}, each a
        /// list of {"what", "a", "b"}.
        #[arg(long)]
        json: bool,
        /// Project directory (where git revisions and manifest paths are resolved).
        #[arg(long, default_value = ".")]
        root: PathBuf,
    },
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell).
    #[command(
        long_about = "Print a shell completion script generated from this command line.

  mavpc completions bash > ~/.local/share/bash-completion/completions/mavpc
  mavpc completions zsh  > ~/.zfunc/_mavpc
  mavpc completions fish > ~/.config/fish/completions/mavpc.fish"
    )]
    Completions { shell: clap_complete::Shell },
    /// Print the man page (roff), generated from this command line: mavpc man | man -l -
    Man,
    /// Print the JSON Schema of pipeline.yaml (for editors; committed as pipeline.schema.json).
    #[command(
        long_about = "Print the JSON Schema of pipeline.yaml, generated from the registered step kinds.

Every step kind with its inputs and typed parameters (defaults, units, enum variants). The project commits it \
as pipeline.schema.json (a test keeps it current), and pipeline.yaml names it for editors with the \
yaml-language-server comment on its first line:
  mavpc schema > pipeline.schema.json"
    )]
    Schema,
    /// List the registered step kinds, or describe one (inputs, parameters, artifacts).
    Steps {
        /// A step kind to describe in full.
        kind: Option<String>,
    },
    /// Rebuild the unpublished Chapter 4 tunnel data from the published statistics.
    #[command(
        long_about = "Rebuild the unpublished Chapter 4 tunnel data from the published statistics.

The dissertation's raw tunnel measurements were never published. This command writes data sets on which \
mavpc's own analyses return the published statistics (Tables 4-1...4-16), deterministically:
  data/tunnel/static_rmit.csv           80 static runs (constructive recipe, no random numbers)
  data/tunnel/dynamic_reef_sweep.csv    48-run face-centred central composite design
  data/tunnel/dynamic_reef_dihedral.csv 48-run face-centred central composite design
Each file starts with a comment block saying it is reconstructed, how, and how to regenerate it. It reads \
data/published/roberts2012_ch4.yaml and data/reconstruction/ch4_reconciled_coefficients.json; the pipeline \
itself never reads data/published/."
    )]
    ReconstructData {
        /// Project directory (holding data/).
        #[arg(long, default_value = ".")]
        root: PathBuf,
        /// Where to write the CSV files (relative to --root).
        #[arg(long, default_value = "data/tunnel")]
        out: PathBuf,
        /// Seed of the dynamic data sets' noise pattern (the fitted models do not depend on it).
        #[arg(long, default_value_t = mavpc_reconstruct::DEFAULT_DYNAMIC_SEED)]
        seed: u64,
        /// Do not write: fail if the files on disk differ from what would be written.
        #[arg(long)]
        check: bool,
    },
    /// Write a synthetic example data set from its truth.yaml (data/examples/*/).
    #[command(
        long_about = "Write a synthetic example data set from the known truth in DIR/truth.yaml.

truth.yaml states the coefficients of CL, CD and CM (natural units), the factor levels, a design (full or half \
factorial, face points, centre runs, extra runs, replicates), the noise (orthogonal to the full quadratic \
model, seeded) and the flow; the data file it names is written beside it, the same bytes every time. See \
data/examples/README.md.

Examples:
  mavpc generate-example data/examples/turbulent_slopes
  mavpc generate-example data/examples/turbulent_slopes --check"
    )]
    GenerateExample {
        /// The example directory (holding truth.yaml).
        dir: PathBuf,
        /// Do not write: fail if the file on disk differs from what would be written.
        #[arg(long)]
        check: bool,
    },
    /// Check tunnel data files against their schema and design, without running anything.
    #[command(
        long_about = "Check tunnel data files against their schema and design, without running anything.

For each file: its kind (dynamic REEF or static RMIT data, from its columns), the number of runs, the \
levels of every factor with their run counts, the rank of the full quadratic model of the dynamic \
tests, replicates and off-design points (a value of a factor no other run uses). Schema errors name \
file, line and column. Exit code 1 if any file cannot be used."
    )]
    CheckData {
        /// The CSV files to check.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Measure the performance targets: engine overhead, step compute times, special cases.
    #[command(long_about = "Measure the performance targets.

engine: median wall time of a no-op `mavpc run` and of `mavpc status` on the cached pipeline (fresh processes).
steps:  compute time of every step in one forced, serial run of the pipeline in a scratch copy of the project.
Other cases are contributed by steps (e.g. polynomial chaos against Monte Carlo at equal accuracy).
Prints a Markdown table with each measurement, its target and whether it meets it. Build with --release.")]
    Bench {
        #[arg(default_value = "pipeline.yaml")]
        pipeline: PathBuf,
        /// Repetitions of each engine timing (the median is reported).
        #[arg(long, default_value_t = 11)]
        repeat: usize,
        /// Only the benchmarks whose name contains this text (engine, steps, …).
        #[arg(long)]
        only: Option<String>,
    },
    /// Delete what a pipeline published (per its manifest) and its cache.
    Clean {
        #[arg(default_value = "pipeline.yaml")]
        pipeline: PathBuf,
        /// Keep the cache (results/.cache), delete only the published files.
        #[arg(long)]
        keep_cache: bool,
    },
}

/// `--set` and `--results`, shared by `run` and `status`.
#[derive(clap::Args)]
struct OverrideArgs {
    /// Override a parameter: STEP.KEY=VALUE, VALUE in YAML (`7`, `[2, 1, 1]`, `thesis`);
    /// repeatable.
    #[arg(long = "set", short = 'S', value_name = "STEP.KEY=VALUE")]
    set: Vec<String>,
    /// Publish into DIR (figures in DIR/paper_figures) instead of the pipeline's
    /// results; the cache stays shared.
    #[arg(long, value_name = "DIR")]
    results: Option<PathBuf>,
}

impl OverrideArgs {
    fn load(self, pipeline: &Path, registry: &Registry) -> Result<Pipeline, ConfigError> {
        Pipeline::load_with(
            pipeline,
            registry,
            &Overrides {
                set: self.set,
                results: self.results,
            },
        )
    }
}

/// Entry point of the binary.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let registry = crate::registry();
    match dispatch(cli.command, &registry) {
        Ok(code) => code,
        Err(e) => {
            if let Some(config) = e.downcast_ref::<ConfigError>() {
                eprintln!("error: {config}");
            } else {
                eprintln!("error: {e:#}");
            }
            ExitCode::from(2)
        }
    }
}

/// `mavpc completions`, `man` and `schema`: documents generated from the
/// command line and the registry.
fn generated(command: &Command, registry: &Registry) -> anyhow::Result<()> {
    use clap::CommandFactory;
    let mut out = std::io::stdout();
    match command {
        Command::Completions { shell } => {
            clap_complete::generate(*shell, &mut Cli::command(), "mavpc", &mut out);
        }
        Command::Man => clap_mangen::Man::new(Cli::command()).render(&mut out)?,
        _ => {
            let schema = mavpc_engine::schema::pipeline_schema(registry);
            println!("{}", serde_json::to_string_pretty(&schema)?);
        }
    }
    Ok(())
}

fn dispatch(command: Command, registry: &Registry) -> anyhow::Result<ExitCode> {
    match command {
        Command::Run {
            pipeline,
            only,
            downstream,
            force,
            force_all,
            jobs,
            dry_run,
            verify,
            overrides,
        } => {
            let pipeline = overrides.load(&pipeline, registry)?;
            let options = RunOptions {
                only,
                downstream,
                force,
                force_all,
                jobs: jobs.unwrap_or(0),
                verify,
            };
            run(&pipeline, &options, dry_run)
        }
        Command::Status {
            pipeline,
            json,
            quiet,
            overrides,
        } => status(&overrides.load(&pipeline, registry)?, json, quiet),
        Command::Dag {
            pipeline,
            dot,
            mermaid,
            artifacts,
        } => {
            let pipeline = Pipeline::load(&pipeline, registry)?;
            print!("{}", dag(&pipeline, dot, mermaid, artifacts));
            Ok(ExitCode::SUCCESS)
        }
        Command::Diff { a, b, json, root } => {
            print!("{}", diff::command(&root, &a, &b, json)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Completions { .. } | Command::Man | Command::Schema => {
            generated(&command, registry)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Steps { kind } => {
            print!("{}", describe_steps(registry, kind.as_deref())?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Bench {
            pipeline,
            repeat,
            only,
        } => {
            let report = crate::bench::run(&pipeline, registry, repeat, only.as_deref())?;
            print!("{report}");
            Ok(ExitCode::SUCCESS)
        }
        Command::ReconstructData {
            root,
            out,
            seed,
            check,
        } => reconstruct_data(&root, &out, seed, check),
        Command::GenerateExample { dir, check } => generate_example_data(&dir, check),
        Command::CheckData { files } => check_data(&files),
        Command::Clean {
            pipeline,
            keep_cache,
        } => {
            let pipeline = Pipeline::load(&pipeline, registry)?;
            clean(&pipeline, keep_cache)?;
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// `mavpc dag`: the tree (with `--artifacts` each step's outputs), Graphviz
/// (`--dot`) or Mermaid (`--mermaid`).
fn dag(pipeline: &Pipeline, dot: bool, mermaid: bool, artifacts: bool) -> String {
    match (dot, mermaid) {
        (true, _) => dag_dot(pipeline),
        (_, true) => dag_mermaid(pipeline),
        _ => dag_tree(pipeline, artifacts),
    }
}

/// `mavpc status`: the text listing, `--json`, or (`-q`) only the exit code:
/// 1 when any step is stale.
fn status(pipeline: &Pipeline, json: bool, quiet: bool) -> anyhow::Result<ExitCode> {
    let status = Engine::new(pipeline).status(&[], false)?;
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(&status_json(pipeline, &status))?
        );
    } else if !quiet {
        print_status(pipeline, &status, "stale");
    }
    let all_fresh = status
        .steps
        .iter()
        .all(|(_, f)| matches!(f, Freshness::Fresh { .. }));
    Ok(if quiet && !all_fresh {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

/// `mavpc check-data`: the summary of every file; exit code 1 if one is unusable.
fn check_data(files: &[PathBuf]) -> anyhow::Result<ExitCode> {
    let mut usable = true;
    for path in files {
        let name = path.display().to_string();
        let checked = match std::fs::read(path) {
            Ok(bytes) => mavpc_steps_ch4::check_data::check_file(&name, bytes),
            Err(e) => mavpc_steps_ch4::check_data::CheckedFile {
                lines: vec![format!("{name}: ERROR cannot read the file: {e}")],
                usable: false,
            },
        };
        usable &= checked.usable;
        println!("{}", checked.lines.join("\n"));
    }
    Ok(if usable {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

/// `mavpc run`: runs the pipeline (or says what would run) and summarizes the
/// outcome; exit code 1 if a step failed or was skipped.
fn run(pipeline: &Pipeline, options: &RunOptions, dry_run: bool) -> anyhow::Result<ExitCode> {
    let engine = Engine::new(pipeline);
    if dry_run {
        print_status(
            pipeline,
            &engine.status(&options.force, options.force_all)?,
            "would run",
        );
        return Ok(ExitCode::SUCCESS);
    }
    let summary = engine.run(options, default_reporter().as_ref())?;
    let count = |f: fn(&Outcome) -> bool| summary.outcomes.iter().filter(|(_, o)| f(o)).count();
    let ran = count(|o| matches!(o, Outcome::Ran { .. }));
    let cached = count(|o| matches!(o, Outcome::Cached));
    let failed = summary.failed();
    println!(
        "{ran} ran, {cached} cached{}; provenance in {}",
        if failed.is_empty() {
            String::new()
        } else {
            format!(", {} failed or skipped", failed.len())
        },
        summary.manifest.display()
    );
    for (name, outcome) in &summary.outcomes {
        if let Outcome::Failed { message } = outcome {
            eprintln!("error: step `{name}` failed: {message}");
        }
    }
    Ok(if failed.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// `mavpc status --json`.
fn status_json(pipeline: &Pipeline, status: &mavpc_engine::Status) -> serde_json::Value {
    let steps: Vec<serde_json::Value> = status
        .steps
        .iter()
        .map(|(name, f)| match f {
            Freshness::Fresh { key } => {
                serde_json::json!({"name": name, "fresh": true, "key": key})
            }
            Freshness::Stale { reasons } => {
                serde_json::json!({"name": name, "fresh": false, "reasons": reasons})
            }
        })
        .collect();
    let fresh = steps.iter().filter(|s| s["fresh"] == true).count();
    serde_json::json!({
        "pipeline": pipeline.file,
        "fresh": fresh,
        "stale": steps.len() - fresh,
        "steps": steps,
    })
}

fn print_status(pipeline: &Pipeline, status: &mavpc_engine::Status, stale_word: &str) {
    let fresh = status
        .steps
        .iter()
        .filter(|(_, f)| matches!(f, Freshness::Fresh { .. }))
        .count();
    println!(
        "{}: {} steps, {fresh} fresh, {} {stale_word}",
        pipeline.file,
        status.steps.len(),
        status.steps.len() - fresh
    );
    let width = status.steps.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
    for (name, freshness) in &status.steps {
        match freshness {
            Freshness::Fresh { key } => println!("  fresh  {name:<width$}  key {}", &key[..12]),
            Freshness::Stale { reasons } => {
                println!("  stale  {name:<width$}  {}", reasons.join("; "))
            }
        }
    }
}

/// The text tree of `mavpc dag`: roots first, consumers indented below their
/// producers; a step reached again is shown once more with `↑`.
fn dag_tree(pipeline: &Pipeline, artifacts: bool) -> String {
    let mut tree = Tree {
        pipeline,
        deps: pipeline.steps.iter().map(|s| s.upstream()).collect(),
        layout: pipeline.layout(),
        artifacts,
        printed: vec![false; pipeline.steps.len()],
        out: String::new(),
    };
    let roots: Vec<usize> = pipeline
        .order
        .iter()
        .copied()
        .filter(|&i| tree.deps[i].is_empty())
        .collect();
    for i in roots {
        tree.node(i, "", "");
    }
    tree.out
}

/// The text tree being drawn: which steps are printed already, and the text.
struct Tree<'a> {
    pipeline: &'a Pipeline,
    deps: Vec<Vec<usize>>,
    layout: mavpc_engine::Layout,
    /// Whether to list each step's artifacts.
    artifacts: bool,
    printed: Vec<bool>,
    out: String,
}

impl Tree<'_> {
    /// Step `i` on a line of its own after `prefix` and `branch` (`├── `, `└── `
    /// or nothing for a root), then its artifacts and the steps consuming them.
    fn node(&mut self, i: usize, prefix: &str, branch: &str) {
        let step = &self.pipeline.steps[i];
        if self.printed[i] {
            self.out
                .push_str(&format!("{prefix}{branch}{} ↑\n", step.name));
            return;
        }
        self.printed[i] = true;
        self.out.push_str(&format!(
            "{prefix}{branch}{} [{}]{}\n",
            step.name,
            step.kind,
            input_files_note(step)
        ));
        let child_prefix = match branch {
            "├── " => format!("{prefix}│   "),
            "└── " => format!("{prefix}    "),
            _ => prefix.to_owned(),
        };
        if self.artifacts {
            for o in &step.outputs {
                let paths = self.layout.paths(&o.publish, &step.name, &o.name);
                self.out.push_str(&format!(
                    "{child_prefix}  · {} → {}\n",
                    o.name,
                    paths.join(", ")
                ));
            }
        }
        let children: Vec<usize> = self
            .pipeline
            .order
            .iter()
            .copied()
            .filter(|&j| self.deps[j].contains(&i))
            .collect();
        for (k, &j) in children.iter().enumerate() {
            let b = if k + 1 == children.len() {
                "└── "
            } else {
                "├── "
            };
            self.node(j, &child_prefix, b);
        }
    }
}

/// ` ← file, …`: a step's input files as written (a glob stays a glob; artifacts
/// are the tree's edges), or nothing.
fn input_files_note(step: &StepInstance) -> String {
    let files: Vec<&str> = step
        .inputs
        .iter()
        .filter(|b| b.sources.iter().any(|s| matches!(s, Source::File(_))))
        .flat_map(|b| b.written.iter().map(String::as_str))
        .collect();
    if files.is_empty() {
        String::new()
    } else {
        format!(" ← {}", files.join(", "))
    }
}

/// Graphviz of `mavpc dag --dot`: steps as boxes, input files as notes,
/// edges labelled with the artifacts they carry.
fn dag_dot(pipeline: &Pipeline) -> String {
    let mut out =
        String::from("digraph mavpc {\n  rankdir=LR;\n  node [fontname=\"sans-serif\"];\n");
    let mut files: Vec<&str> = pipeline
        .steps
        .iter()
        .flat_map(|s| s.input_files())
        .collect();
    files.sort_unstable();
    files.dedup();
    for f in &files {
        out.push_str(&format!("  \"{f}\" [shape=note];\n"));
    }
    for step in &pipeline.steps {
        out.push_str(&format!(
            "  \"{}\" [shape=box, label=\"{}\\n[{}]\"];\n",
            step.name, step.name, step.kind
        ));
    }
    for step in &pipeline.steps {
        for binding in &step.inputs {
            for source in &binding.sources {
                match source {
                    Source::File(f) => out.push_str(&format!("  \"{f}\" -> \"{}\";\n", step.name)),
                    Source::Artifact { step: s, name } => out.push_str(&format!(
                        "  \"{}\" -> \"{}\" [label=\"{name}\"];\n",
                        pipeline.steps[*s].name, step.name
                    )),
                }
            }
        }
    }
    out.push_str("}\n");
    out
}

/// Mermaid flowchart of `mavpc dag --mermaid`: steps as boxes (name and
/// kind), edges from producer to consumer labelled with the artifacts carried
/// (several artifacts on one edge are counted).
fn dag_mermaid(pipeline: &Pipeline) -> String {
    let mut out = String::from("flowchart LR\n");
    for step in &pipeline.steps {
        out.push_str(&format!(
            "  {}[\"{}<br/><small>{}</small>\"]\n",
            step.name, step.name, step.kind
        ));
    }
    for &i in &pipeline.order {
        let step = &pipeline.steps[i];
        let mut carried: std::collections::BTreeMap<usize, Vec<&str>> = Default::default();
        for source in step.inputs.iter().flat_map(|b| &b.sources) {
            if let Source::Artifact { step: s, name } = source {
                carried.entry(*s).or_default().push(name);
            }
        }
        for (s, names) in carried {
            let label = match names.as_slice() {
                [one] => (*one).to_owned(),
                many => format!("{} artifacts", many.len()),
            };
            out.push_str(&format!(
                "  {} -->|{label}| {}\n",
                pipeline.steps[s].name, step.name
            ));
        }
    }
    out
}

/// `mavpc steps [KIND]`.
fn describe_steps(registry: &Registry, kind: Option<&str>) -> anyhow::Result<String> {
    let Some(kind) = kind else {
        return Ok(list_step_kinds(registry));
    };
    let k = registry.get(kind).ok_or_else(|| {
        let known: Vec<&str> = registry.kinds().iter().map(|k| k.kind()).collect();
        anyhow::anyhow!(
            "no step kind `{kind}`; registered kinds: {}",
            known.join(", ")
        )
    })?;
    let mut out = format!(
        "{} (version {})\n  {}\n\nInputs:\n",
        k.kind(),
        k.version(),
        k.summary()
    );
    for i in k.inputs() {
        let accepts = match i.accepts {
            Accepts::File { extensions } => format!("file ({})", extensions.join(", ")),
            Accepts::Artifact => "artifact of another step".to_owned(),
        };
        let arity = match (i.many, i.optional) {
            (true, true) => "list, optional",
            (true, false) => "list",
            (false, true) => "optional",
            (false, false) => "required",
        };
        out.push_str(&format!(
            "  {:<16} {accepts}, {arity}\n  {:<16} {}\n",
            i.name, "", i.doc
        ));
    }
    out.push_str(&describe_params(k));
    out.push_str(&describe_artifacts(k));
    Ok(out)
}

/// `mavpc steps`: every registered kind with its version and summary.
fn list_step_kinds(registry: &Registry) -> String {
    let mut out = String::from("Registered step kinds (mavpc steps KIND for details):\n\n");
    let width = registry
        .kinds()
        .iter()
        .map(|k| k.kind().len())
        .max()
        .unwrap_or(0);
    for k in registry.kinds() {
        out.push_str(&format!(
            "  {:<width$}  v{}  {}\n",
            k.kind(),
            k.version(),
            k.summary()
        ));
    }
    out
}

/// The parameters section of `mavpc steps KIND`.
fn describe_params(k: &dyn StepKind) -> String {
    let params = k.param_docs();
    let mut out = String::from("\nParameters (all optional; defaults shown):\n");
    if params.is_empty() {
        out.push_str("  (none)\n");
    }
    for p in params {
        let unit = if p.unit.is_empty() || p.unit == "1" {
            String::new()
        } else {
            format!(" [{}]", p.unit)
        };
        out.push_str(&format!(
            "  {}: {} = {}{unit}\n      {}\n",
            p.name, p.ty, p.default, p.doc
        ));
    }
    out
}

/// The artifacts section of `mavpc steps KIND`, published under the default
/// directories.
fn describe_artifacts(k: &dyn StepKind) -> String {
    let mut out = String::from("\nArtifacts (with default parameters):\n");
    let layout = mavpc_engine::Layout {
        results: "results".into(),
        figures: "paper_figures".into(),
    };
    for o in k.default_outputs() {
        let published = match &o.publish {
            Publish::Internal => {
                "(data for other steps) ".to_owned()
                    + &layout.paths(&o.publish, "<step>", &o.name).join(", ")
            }
            p => layout.paths(p, "<step>", &o.name).join(", "),
        };
        out.push_str(&format!("  {}: {}\n      {published}\n", o.name, o.doc));
    }
    out
}

/// `mavpc reconstruct-data`.
fn reconstruct_data(root: &Path, out: &Path, seed: u64, check: bool) -> anyhow::Result<ExitCode> {
    let data = mavpc_reconstruct::reconstruct_chapter_4(
        &root.join("data/published/roberts2012_ch4.yaml"),
        &root.join("data/reconstruction/ch4_reconciled_coefficients.json"),
        seed,
    )?;
    let dir = root.join(out);
    let files = [
        ("static_rmit.csv", &data.static_rmit),
        ("dynamic_reef_sweep.csv", &data.dynamic_sweep),
        ("dynamic_reef_dihedral.csv", &data.dynamic_dihedral),
    ];
    write_or_check(
        &dir,
        &files,
        check,
        "the reconstructed data files are up to date",
        "mavpc reconstruct-data",
    )
}

/// `mavpc generate-example`.
fn generate_example_data(dir: &Path, check: bool) -> anyhow::Result<ExitCode> {
    use mavpc_reconstruct::example::{generate_example, ExampleTruth, TRUTH_FILE};
    let path = dir.join(TRUTH_FILE);
    let file = path.display().to_string();
    let text =
        std::fs::read_to_string(&path).map_err(|e| anyhow::anyhow!("cannot read {file}: {e}"))?;
    let data = generate_example(&ExampleTruth::parse(&text, &file)?, &file)?;
    write_or_check(
        dir,
        &[(data.file_name.as_str(), &data.csv)],
        check,
        "the example data file is up to date",
        &format!("mavpc generate-example {}", dir.display()),
    )
}

/// Writes each `(name, text)` into `dir` (through a temporary file), or with
/// `check` compares them with the files there: exit code 1 naming the stale
/// files and `regenerate`, the command that rewrites them.
fn write_or_check(
    dir: &Path,
    files: &[(&str, &String)],
    check: bool,
    up_to_date: &str,
    regenerate: &str,
) -> anyhow::Result<ExitCode> {
    let mut stale = Vec::new();
    for (name, text) in files {
        let path = dir.join(name);
        if check {
            if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
                stale.push(path.display().to_string());
            }
        } else {
            std::fs::create_dir_all(dir)?;
            let tmp = dir.join(format!(".{name}.tmp"));
            std::fs::write(&tmp, text)?;
            std::fs::rename(&tmp, &path)?;
            println!("wrote {}", path.display());
        }
    }
    if stale.is_empty() {
        if check {
            println!("{up_to_date}");
        }
        Ok(ExitCode::SUCCESS)
    } else {
        eprintln!(
            "error: out of date (run `{regenerate}`): {}",
            stale.join(", ")
        );
        Ok(ExitCode::from(1))
    }
}

/// Deletes the files the manifest lists, the manifest, and (unless kept) the cache.
fn clean(pipeline: &Pipeline, keep_cache: bool) -> anyhow::Result<()> {
    let mut removed = 0;
    if let Some(manifest) = mavpc_engine::manifest::read(pipeline) {
        for path in manifest.artifacts.keys() {
            if std::fs::remove_file(pipeline.root.join(path)).is_ok() {
                removed += 1;
            }
        }
    }
    let _ = std::fs::remove_file(mavpc_engine::manifest::path(pipeline));
    let _ = std::fs::remove_dir_all(pipeline.results_dir.join("artifacts"));
    let cache = pipeline.results_dir.join(".cache");
    if !keep_cache && cache.exists() {
        std::fs::remove_dir_all(&cache)?;
    }
    remove_empty_dirs(&pipeline.results_dir);
    println!(
        "removed {removed} published files{}",
        if keep_cache { "" } else { " and the cache" }
    );
    Ok(())
}

fn remove_empty_dirs(dir: &Path) {
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            if e.path().is_dir() {
                remove_empty_dirs(&e.path());
                let _ = std::fs::remove_dir(e.path());
            }
        }
    }
}
