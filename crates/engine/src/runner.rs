//! Freshness, execution and materialization.
//!
//! A step is *fresh* when a record exists for its current cache key and every
//! object of that record is intact; then its artifacts are materialized (copied
//! to their published paths where those differ) and it does not run. Otherwise
//! it runs once all its upstream steps are done, up to `jobs` at a time. Keys
//! use upstream *artifact* hashes, so a rerun that reproduces the same
//! artifacts does not invalidate anything downstream.
//!
//! A record missing from the cache but listed in the committed manifest is
//! rebuilt from the committed files ([`rehydrate`](super::rehydrate)), so a
//! fresh clone is fresh.
//!
//! Ready steps start in order of their critical path (the longest chain of
//! last-run costs below them), and run as tasks of the one rayon pool their own
//! parallel work uses: a step's parallel work goes first to its own worker's
//! queue, so a small step is not queued behind a large one's tasks.

use super::artifact::{Outputs, UpstreamArtifact};
use super::cache::{
    hash_bytes, ArtifactRecord, Cache, InputHash, KeyMaterial, Producer, PublishedFile, StepCost,
    StepRecord, ENGINE_KEY_VERSION,
};
use super::config::{Pipeline, Source, StepInstance};
use super::dag;
use super::ids::Publish;
use super::manifest;
use super::progress::{Outcome, Reporter};
use super::publish::{self, json_image, Layout};
use super::rehydrate::{self, Committed};
use super::step::{Input, InputFile, Inputs, StepContext};
use rayon::prelude::*;
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::sync::{mpsc, Arc, OnceLock};
use std::time::Instant;

/// What `mavpc run` was asked to do.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Run only these steps (and whatever stale steps they need).
    pub only: Vec<String>,
    /// Run only these steps and everything downstream of them (and whatever
    /// stale steps those need).
    pub downstream: Vec<String>,
    /// Rerun these steps even if their cache is current.
    pub force: Vec<String>,
    pub force_all: bool,
    /// Parallel steps (0: available cores).
    pub jobs: usize,
    /// Hash every cache object and published file, trusting no fingerprint.
    pub verify: bool,
}

/// The state of one step before running.
#[derive(Debug, Clone)]
pub enum Freshness {
    /// Its record for the current key is intact.
    Fresh { key: String },
    /// It would run; `reasons` say why.
    Stale { reasons: Vec<String> },
}

/// Status of every step, in execution order.
#[derive(Debug, Clone)]
pub struct Status {
    pub steps: Vec<(String, Freshness)>,
}

/// Outcome of a run.
#[derive(Debug, Clone)]
pub struct RunSummary {
    pub outcomes: Vec<(String, Outcome)>,
    pub manifest: PathBuf,
}

impl RunSummary {
    pub fn failed(&self) -> Vec<&str> {
        self.outcomes
            .iter()
            .filter(|(_, o)| matches!(o, Outcome::Failed { .. } | Outcome::Skipped { .. }))
            .map(|(n, _)| n.as_str())
            .collect()
    }
}

/// The pipeline bound to its cache.
pub struct Engine<'p> {
    pipeline: &'p Pipeline,
    layout: Layout,
    cache_dir: PathBuf,
    deps: Vec<Vec<usize>>,
    /// The records of the committed manifest (the lock file).
    committed: Committed,
}

/// Input files read once per invocation, by project-relative path.
type FileTable = HashMap<String, Arc<InputFile>>;

impl<'p> Engine<'p> {
    pub fn new(pipeline: &'p Pipeline) -> Self {
        Self {
            layout: pipeline.layout(),
            cache_dir: pipeline.cache_dir.clone(),
            deps: pipeline.steps.iter().map(StepInstance::upstream).collect(),
            committed: Committed::read(&pipeline.lock_manifest()),
            pipeline,
        }
    }

    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// Indices of the steps named in `names`, or an error naming the unknown one.
    fn indices(&self, names: &[String]) -> anyhow::Result<Vec<usize>> {
        names
            .iter()
            .map(|n| {
                self.pipeline.index_of(n).ok_or_else(|| {
                    let known: Vec<&str> = self
                        .pipeline
                        .steps
                        .iter()
                        .map(|s| s.name.as_str())
                        .collect();
                    anyhow::anyhow!(
                        "no step `{n}` in {}{}; steps: {}",
                        self.pipeline.file,
                        super::config::did_you_mean(n, &known),
                        known.join(", ")
                    )
                })
            })
            .collect()
    }

    /// Freshness of every step without running anything (`mavpc status`,
    /// `mavpc run --dry-run`).
    pub fn status(&self, forced: &[String], force_all: bool) -> anyhow::Result<Status> {
        Ok(self.status_records(forced, force_all)?.0)
    }

    /// [`status`](Self::status) with the fresh steps' records.
    fn status_records(
        &self,
        forced: &[String],
        force_all: bool,
    ) -> anyhow::Result<(Status, Vec<Option<StepRecord>>)> {
        let forced: BTreeSet<usize> = self.indices(forced)?.into_iter().collect();
        let files = self.read_files(&(0..self.pipeline.steps.len()).collect())?;
        let cache = Cache::open_existing(&self.cache_dir);
        let mut records: Vec<Option<StepRecord>> = vec![None; self.pipeline.steps.len()];
        let mut steps = Vec::new();
        for &i in &self.pipeline.order {
            let step = &self.pipeline.steps[i];
            let freshness = match self.material(i, &files, &records) {
                Err(pending) => Freshness::Stale {
                    reasons: self.explain_partial(i, &files, cache.as_ref(), &pending),
                },
                Ok(material) => {
                    let key = material.key();
                    let valid = self.fresh_record(cache.as_ref(), &key, false);
                    match valid {
                        Some(record) if !force_all && !forced.contains(&i) => {
                            records[i] = Some(record);
                            Freshness::Fresh { key }
                        }
                        _ if force_all || forced.contains(&i) => Freshness::Stale {
                            reasons: vec!["forced".into()],
                        },
                        _ => Freshness::Stale {
                            reasons: self.explain(&material, cache.as_ref(), &key),
                        },
                    }
                }
            };
            steps.push((step.name.clone(), freshness));
        }
        Ok((Status { steps }, records))
    }

    /// The intact record for `key`: the cache's, or else the committed one whose
    /// files all verify — stored into the cache when `store` is set.
    fn fresh_record(&self, cache: Option<&Cache>, key: &str, store: bool) -> Option<StepRecord> {
        if let Some(record) = cache.and_then(|c| valid_record(c, key).ok()) {
            if self.holds_every_output(&record) {
                return Some(self.relocate(record));
            }
        }
        let record = self.committed.get(key)?;
        if !self.holds_every_output(record) {
            return None;
        }
        let objects = rehydrate::objects(&self.pipeline.root, record).ok()?;
        if store {
            let cache = cache?;
            for bytes in &objects {
                cache.put(bytes).ok()?;
            }
            cache.put_record(record).ok()?;
        }
        Some(self.relocate(record.clone()))
    }

    /// Whether `record` holds every artifact its step declares, each with all
    /// of its published files: a record made before a step gained an output
    /// (or a publication kind gained a file) is not fresh, whatever its key.
    fn holds_every_output(&self, record: &StepRecord) -> bool {
        let Some(step) = self
            .pipeline
            .index_of(&record.material.step)
            .map(|i| &self.pipeline.steps[i])
        else {
            return false;
        };
        step.outputs.iter().all(|spec| {
            record.artifacts.get(&spec.name).is_some_and(|a| {
                a.files.len()
                    == self
                        .layout
                        .paths(&spec.publish, &step.name, &spec.name)
                        .len()
            })
        })
    }

    /// `record` with its files at this pipeline's published paths: the cache is
    /// shared by runs that publish elsewhere (`--results`), and a key does not
    /// depend on where its artifacts are published.
    fn relocate(&self, mut record: StepRecord) -> StepRecord {
        let Some(step) = self
            .pipeline
            .index_of(&record.material.step)
            .map(|i| &self.pipeline.steps[i])
        else {
            return record;
        };
        for spec in &step.outputs {
            if let Some(a) = record.artifacts.get_mut(&spec.name) {
                let paths = self.layout.paths(&spec.publish, &step.name, &spec.name);
                for (file, path) in a.files.iter_mut().zip(paths) {
                    file.path = path;
                }
            }
        }
        record
    }

    /// The key material of `step`'s last run: the cache's, else the committed one.
    fn last_run(&self, cache: Option<&Cache>, step: &str) -> Option<KeyMaterial> {
        cache
            .and_then(|c| c.last_run(step))
            .or_else(|| self.committed.last_run(step).cloned())
    }

    /// Runs every stale step (or the `only` selection), materializes every
    /// artifact and writes the manifest.
    pub fn run(&self, options: &RunOptions, reporter: &dyn Reporter) -> anyhow::Result<RunSummary> {
        let n = self.pipeline.steps.len();
        let selected = self.selection(options)?;
        let forced: BTreeSet<usize> = if options.force_all {
            (0..n).collect()
        } else {
            self.indices(&options.force)?.into_iter().collect()
        };
        let jobs = match options.jobs {
            0 => std::thread::available_parallelism().map_or(1, |p| p.get()),
            j => j,
        };

        let cache = Cache::open(&self.cache_dir)?;
        let _lock = cache.lock()?;
        cache.clear_tmp()?;
        if options.verify {
            cache.verify_everything();
        }
        let session = Session {
            files: &self.read_files(&selected)?,
            cache: &cache,
            // Asked of git only if something runs: a no-op run stays fast.
            producer: &OnceLock::new(),
            reporter,
        };

        reporter.begin(selected.len());
        let mut schedule = Schedule::new(self, selected, forced);
        self.run_scheduled(&mut schedule, jobs, &session)?;
        reporter.end();

        let mut records = schedule.records;
        // Unselected steps keep whatever fresh records they have.
        if schedule.selected.len() < n {
            self.add_fresh_records(&mut records)?;
        }
        let complete = schedule.selected.len() == n
            && schedule
                .outcomes
                .values()
                .all(|o| matches!(o, Outcome::Cached | Outcome::Ran { .. }));
        let manifest = manifest::write(self.pipeline, &cache, &records, complete)?;
        cache.save_stats()?;
        if complete {
            self.write_contact_sheet(&cache, &records)?;
        }
        let outcomes = self
            .pipeline
            .order
            .iter()
            .filter_map(|i| {
                schedule
                    .outcomes
                    .get(i)
                    .map(|o| (self.pipeline.steps[*i].name.clone(), o.clone()))
            })
            .collect();
        Ok(RunSummary { outcomes, manifest })
    }

    /// The steps a run considers: all of them, or the `only` steps and what they
    /// need, or the `downstream` steps, their dependents and what those need.
    fn selection(&self, options: &RunOptions) -> anyhow::Result<BTreeSet<usize>> {
        let mut roots = self.indices(&options.only)?;
        if !options.downstream.is_empty() {
            let below = dag::downstream_closure(&self.deps, &self.indices(&options.downstream)?);
            roots.extend(below);
        }
        Ok(if roots.is_empty() {
            (0..self.pipeline.steps.len()).collect()
        } else {
            dag::upstream_closure(&self.deps, &roots)
        })
    }

    /// Runs the selected steps as they become ready, up to `jobs` at a time, as
    /// tasks of the rayon pool; cached steps are materialized instead.
    fn run_scheduled(
        &self,
        schedule: &mut Schedule,
        jobs: usize,
        session: &Session,
    ) -> anyhow::Result<()> {
        let (tx, rx) = mpsc::channel::<(usize, Result<StepRecord, String>, StepCost)>();
        rayon::in_place_scope(|scope| -> anyhow::Result<()> {
            let mut running = 0usize;
            loop {
                // Launch ready steps, longest critical path first, up to `jobs` at once.
                while running < jobs {
                    let Some(i) = schedule.next_ready() else {
                        break;
                    };
                    let Some(material) = self.reuse_or_start(i, schedule, session)? else {
                        continue;
                    };
                    let upstream: Vec<StepRecord> = self.deps[i]
                        .iter()
                        .map(|&d| schedule.records[d].clone().expect("upstream done"))
                        .collect();
                    let tx = tx.clone();
                    running += 1;
                    scope.spawn(move |_| {
                        let (wall, cpu) = (Instant::now(), thread_cpu_seconds());
                        let mut result = self.execute(i, material, &upstream, session);
                        let cost =
                            StepCost::new(wall.elapsed().as_secs_f64(), thread_cpu_seconds() - cpu);
                        if let Ok(record) = &mut result {
                            record.cost = Some(cost.clone());
                            if let Err(e) = session.cache.put_record(record) {
                                result = Err(cache_write_error(session.cache, e));
                            }
                        }
                        let _ = tx.send((i, result, cost));
                    });
                }
                if running == 0 {
                    break;
                }
                let (i, result, cost) = rx.recv().expect("a worker reports");
                running -= 1;
                match result {
                    Ok(record) => schedule.done(i, record, Outcome::Ran { cost }, session),
                    Err(message) => schedule.failed(i, message, session),
                }
            }
            Ok(())
        })
    }

    /// Materializes step `i` from the cache when its record is valid and it is
    /// not forced (None); otherwise reports it started and returns its key
    /// material, to run it.
    fn reuse_or_start(
        &self,
        i: usize,
        schedule: &mut Schedule,
        session: &Session,
    ) -> anyhow::Result<Option<KeyMaterial>> {
        let step = &self.pipeline.steps[i];
        let material = self
            .material(i, session.files, &schedule.records)
            .expect("all upstream steps are done");
        let key = material.key();
        let forced = schedule.forced.contains(&i);
        if !forced {
            if let Some(record) = self.fresh_record(Some(session.cache), &key, true) {
                self.materialize(session.cache, &record)?;
                session.cache.put_last_run(&record.material)?;
                schedule.done(i, record, Outcome::Cached, session);
                return Ok(None);
            }
        }
        let why = if forced {
            "forced".to_owned()
        } else {
            self.explain(&material, Some(session.cache), &key)
                .join("; ")
        };
        session.reporter.started(&step.name, &why);
        Ok(Some(material))
    }

    /// Fills in the records of the steps that are fresh but have none yet.
    fn add_fresh_records(&self, records: &mut [Option<StepRecord>]) -> anyhow::Result<()> {
        let (_, fresh) = self.status_records(&[], false)?;
        for (record, fresh) in records.iter_mut().zip(fresh) {
            if record.is_none() {
                *record = fresh;
            }
        }
        Ok(())
    }

    /// Reads and hashes the input files of the given steps.
    fn read_files(&self, steps: &BTreeSet<usize>) -> anyhow::Result<FileTable> {
        let mut table = FileTable::new();
        for &i in steps {
            for path in self.pipeline.steps[i].input_files() {
                if table.contains_key(path) {
                    continue;
                }
                let bytes = std::fs::read(self.pipeline.root.join(path)).map_err(|e| {
                    anyhow::anyhow!(
                        "step `{}`: cannot read input file `{path}`: {e}",
                        self.pipeline.steps[i].name
                    )
                })?;
                let hash = hash_bytes(&bytes);
                table.insert(
                    path.to_owned(),
                    Arc::new(InputFile {
                        path: path.to_owned(),
                        bytes,
                        hash,
                    }),
                );
            }
        }
        Ok(table)
    }

    /// The key material of step `i`, or the names of upstream steps whose
    /// artifacts are not known yet.
    fn material(
        &self,
        i: usize,
        files: &FileTable,
        records: &[Option<StepRecord>],
    ) -> Result<KeyMaterial, Vec<String>> {
        let step = &self.pipeline.steps[i];
        let mut pending = Vec::new();
        let mut inputs = BTreeMap::new();
        for binding in &step.inputs {
            let mut hashes = Vec::new();
            for source in &binding.sources {
                match source {
                    Source::File(path) => hashes.push(InputHash {
                        source: path.clone(),
                        hash: files.get(path).map_or_else(String::new, |f| f.hash.clone()),
                        artifact: false,
                    }),
                    Source::Artifact { step: s, name } => {
                        let upstream = &self.pipeline.steps[*s].name;
                        match &records[*s] {
                            Some(r) => hashes.push(InputHash {
                                source: format!("{upstream}.{name}"),
                                hash: r.artifacts[name].hash.clone(),
                                artifact: true,
                            }),
                            None if !pending.contains(upstream) => pending.push(upstream.clone()),
                            None => {}
                        }
                    }
                }
            }
            inputs.insert(binding.slot.clone(), hashes);
        }
        if !pending.is_empty() {
            return Err(pending);
        }
        Ok(key_material(step, inputs, &self.layout))
    }

    /// Why a step whose upstream is not fresh would run: its own changes
    /// against its last run, plus the stale upstream steps.
    fn explain_partial(
        &self,
        i: usize,
        files: &FileTable,
        cache: Option<&Cache>,
        pending: &[String],
    ) -> Vec<String> {
        let step = &self.pipeline.steps[i];
        let mut reasons: Vec<String> = pending
            .iter()
            .map(|u| format!("upstream `{u}` is stale"))
            .collect();
        let Some(last) = self.last_run(cache, &step.name) else {
            reasons.insert(0, "never run".into());
            return reasons;
        };
        let partial = key_material(step, last.inputs.clone(), &self.layout);
        let mut own = diff_material(&partial, &last);
        for binding in &step.inputs {
            for source in &binding.sources {
                if let Source::File(path) = source {
                    let now = files.get(path).map(|f| f.hash.as_str());
                    let before = last
                        .inputs
                        .get(&binding.slot)
                        .and_then(|v| v.iter().find(|h| h.source == *path))
                        .map(|h| h.hash.as_str());
                    match before {
                        None => own.push(format!("input `{}` gained `{path}`", binding.slot)),
                        Some(b) if now != Some(b) => {
                            own.push(format!("input file `{path}` changed"))
                        }
                        Some(_) => {}
                    }
                }
            }
        }
        own.extend(reasons);
        own
    }

    /// Runs step `i` in a worker thread: inputs, the computation, rendering,
    /// storage, publication.
    fn execute(
        &self,
        i: usize,
        material: KeyMaterial,
        upstream: &[StepRecord],
        session: &Session,
    ) -> Result<StepRecord, String> {
        let cache = session.cache;
        let step = &self.pipeline.steps[i];
        let inputs = self.inputs(step, upstream, session.files, cache)?;
        let ctx = StepContext {
            step_name: &step.name,
            progress: session.reporter,
        };
        let outputs = run_guarded(step, &inputs, &ctx)?;
        let declared: BTreeSet<&str> = step.outputs.iter().map(|o| o.name.as_str()).collect();
        let produced: BTreeSet<&str> = outputs.names().collect();
        if declared != produced {
            return Err(format!(
                "produced artifacts {:?} but declares {:?} (a bug in the step)",
                produced, declared
            ));
        }
        let io = |e| cache_write_error(cache, e);
        let record = StepRecord {
            key: material.key(),
            material,
            produced_by: session
                .producer
                .get_or_init(|| Producer {
                    mavpc_version: env!("CARGO_PKG_VERSION").to_owned(),
                    git_revision: git_revision(&self.pipeline.root),
                })
                .clone(),
            cost: None,
            artifacts: self.store_artifacts(step, &outputs, cache)?,
        };
        cache.put_record(&record).map_err(io)?;
        cache.put_last_run(&record.material).map_err(io)?;
        self.materialize(cache, &record)
            .map_err(|e| e.to_string())?;
        Ok(record)
    }

    /// Renders each declared output of `step` and stores its value and files in
    /// the cache; an artifact's hash covers its kind, value and files.
    fn store_artifacts(
        &self,
        step: &StepInstance,
        outputs: &Outputs,
        cache: &Cache,
    ) -> Result<BTreeMap<String, ArtifactRecord>, String> {
        let io = |e| cache_write_error(cache, e);
        let mut artifacts = BTreeMap::new();
        for spec in &step.outputs {
            let artifact = &outputs.items[&spec.name];
            let json = json_image(artifact)?;
            let rendered =
                self.layout
                    .render(&spec.publish, &step.name, &spec.name, artifact, &json)?;
            let value = cache.put(&json).map_err(io)?;
            let mut published = Vec::new();
            let mut identity = format!("{}:{}", artifact.kind_name(), value.object);
            for (path, bytes) in rendered {
                let content = cache.put(&bytes).map_err(io)?;
                identity.push(':');
                identity.push_str(&content.object);
                published.push(PublishedFile { path, content });
            }
            artifacts.insert(
                spec.name.clone(),
                ArtifactRecord {
                    kind: artifact.kind_name().to_owned(),
                    hash: hash_bytes(identity.as_bytes()),
                    value,
                    files: published,
                },
            );
        }
        Ok(artifacts)
    }

    /// The typed inputs of a step.
    fn inputs(
        &self,
        step: &StepInstance,
        upstream: &[StepRecord],
        files: &FileTable,
        cache: &Cache,
    ) -> Result<Inputs, String> {
        let mut inputs = Inputs::default();
        for binding in &step.inputs {
            let mut resolved = Vec::new();
            for source in &binding.sources {
                resolved.push(match source {
                    Source::File(path) => Input::File(files[path].as_ref().clone()),
                    Source::Artifact { step: s, name } => {
                        let producer = &self.pipeline.steps[*s].name;
                        let record = upstream
                            .iter()
                            .find(|r| r.material.step == *producer)
                            .expect("upstream record present");
                        let a = &record.artifacts[name];
                        let bytes = cache
                            .get(&a.value)
                            .map_err(|e| format!("input `{producer}.{name}`: {e}"))?;
                        let value = serde_json::from_slice(&bytes).map_err(|e| {
                            format!("input `{producer}.{name}`: stored value does not parse: {e}")
                        })?;
                        Input::Artifact(UpstreamArtifact {
                            reference: format!("{producer}.{name}"),
                            hash: a.hash.clone(),
                            producer_key: record.key.clone(),
                            kind: a.kind.clone(),
                            value,
                            published: a.files.iter().map(|f| f.path.clone()).collect(),
                        })
                    }
                });
            }
            inputs.slots.insert(binding.slot.clone(), resolved);
        }
        Ok(inputs)
    }

    /// Writes `paper_figures/README.md`, the contact sheet of every figure
    /// in pipeline order (after a complete run only, so it lists them all).
    fn write_contact_sheet(
        &self,
        cache: &Cache,
        records: &[Option<StepRecord>],
    ) -> anyhow::Result<()> {
        let mut entries = Vec::new();
        for &i in &self.pipeline.order {
            let (step, Some(record)) = (&self.pipeline.steps[i], &records[i]) else {
                continue;
            };
            for spec in &step.outputs {
                let Publish::Figure(id) = &spec.publish else {
                    continue;
                };
                let bytes = cache.get(&record.artifacts[&spec.name].value)?;
                entries.push(publish::SheetEntry {
                    id: id.to_string(),
                    step: step.name.clone(),
                    figure: serde_json::from_slice(&bytes)?,
                });
            }
        }
        let dest = self.pipeline.figures_dir.join("README.md");
        let bytes = publish::contact_sheet(&entries).into_bytes();
        if std::fs::read(&dest).ok().as_deref() != Some(bytes.as_slice()) {
            std::fs::create_dir_all(&self.pipeline.figures_dir)?;
            cache.write_atomic(&dest, &bytes)?;
        }
        Ok(())
    }

    /// Copies a record's files to their published paths where they differ.
    /// Publishes the files of `record` that are missing or differ. Files are
    /// checked in parallel: a no-op run hashes every published file, and the
    /// figures alone are tens of megabytes.
    fn materialize(&self, cache: &Cache, record: &StepRecord) -> anyhow::Result<()> {
        let files: Vec<_> = record.artifacts.values().flat_map(|a| &a.files).collect();
        files.par_iter().try_for_each(|file| {
            let dest = self.pipeline.root.join(&file.path);
            if cache.file_matches(&dest, &file.content) {
                return Ok(());
            }
            let bytes = cache.get(&file.content)?;
            if let Some(parent) = dest.parent() {
                std::fs::create_dir_all(parent)?;
            }
            cache
                .write_atomic(&dest, &bytes)
                .map_err(|e| anyhow::anyhow!("cannot publish {}: {e}", dest.display()))
        })
    }
}

/// What every step of one run shares.
struct Session<'a> {
    /// The input files, read and hashed once.
    files: &'a FileTable,
    cache: &'a Cache,
    /// Who produced the records (asked of git on first use).
    producer: &'a OnceLock<Producer>,
    reporter: &'a dyn Reporter,
}

/// The bookkeeping of one run: which steps are selected and forced, what each
/// finished step produced, and which are ready to start.
struct Schedule<'s> {
    steps: &'s [StepInstance],
    deps: &'s [Vec<usize>],
    selected: BTreeSet<usize>,
    forced: BTreeSet<usize>,
    records: Vec<Option<StepRecord>>,
    outcomes: BTreeMap<usize, Outcome>,
    /// Per step, the number of its upstream steps not done yet.
    waiting: Vec<usize>,
    /// Selected steps whose upstream steps are all done.
    ready: BTreeSet<usize>,
    /// Position of each step in the pipeline's execution order.
    position: HashMap<usize, usize>,
    /// Per step, its critical path in seconds (last-run costs).
    priority: Vec<f64>,
}

impl<'s> Schedule<'s> {
    fn new(engine: &'s Engine, selected: BTreeSet<usize>, forced: BTreeSet<usize>) -> Self {
        let n = engine.pipeline.steps.len();
        let waiting: Vec<usize> = (0..n).map(|i| engine.deps[i].len()).collect();
        let ready = selected
            .iter()
            .copied()
            .filter(|&i| waiting[i] == 0)
            .collect();
        let position = engine
            .pipeline
            .order
            .iter()
            .enumerate()
            .map(|(p, &i)| (i, p))
            .collect();
        let costs: Vec<f64> = engine
            .pipeline
            .steps
            .iter()
            .map(|s| engine.committed.cost(&s.name).unwrap_or(UNKNOWN_COST_S))
            .collect();
        let priority = dag::critical_path(engine.deps.as_slice(), &engine.pipeline.order, &costs);
        Self {
            steps: &engine.pipeline.steps,
            deps: &engine.deps,
            selected,
            forced,
            records: vec![None; n],
            outcomes: BTreeMap::new(),
            waiting,
            ready,
            position,
            priority,
        }
    }

    /// The ready step with the longest critical path (the earliest in pipeline
    /// order among equals), taken off the ready list.
    fn next_ready(&mut self) -> Option<usize> {
        let &i = self.ready.iter().min_by(|&&a, &&b| {
            self.priority[b]
                .total_cmp(&self.priority[a])
                .then(self.position[&a].cmp(&self.position[&b]))
        })?;
        self.ready.remove(&i);
        Some(i)
    }

    /// Records step `i` as done and moves dependents whose inputs are all done to
    /// `ready`.
    fn done(&mut self, i: usize, record: StepRecord, outcome: Outcome, session: &Session) {
        self.records[i] = Some(record);
        session.reporter.finished(&self.steps[i].name, &outcome);
        self.outcomes.insert(i, outcome);
        for (j, ds) in self.deps.iter().enumerate() {
            if ds.contains(&i) {
                self.waiting[j] -= 1;
                if self.waiting[j] == 0 && self.selected.contains(&j) {
                    self.ready.insert(j);
                }
            }
        }
    }

    /// Records step `i` as failed and skips the selected steps downstream of it.
    fn failed(&mut self, i: usize, message: String, session: &Session) {
        let name = &self.steps[i].name;
        let outcome = Outcome::Failed { message };
        session.reporter.finished(name, &outcome);
        self.outcomes.insert(i, outcome);
        for d in dag::downstream_closure(self.deps, &[i]) {
            if d != i && self.selected.contains(&d) && !self.outcomes.contains_key(&d) {
                let skipped = Outcome::Skipped {
                    upstream: name.clone(),
                };
                session.reporter.finished(&self.steps[d].name, &skipped);
                self.outcomes.insert(d, skipped);
                self.ready.remove(&d);
            }
        }
    }
}

/// The cost assumed for a step that has no recorded run (seconds).
const UNKNOWN_COST_S: f64 = 1.0;

/// CPU time of the calling thread, in seconds (0 where the clock is missing).
fn thread_cpu_seconds() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid, writable timespec; the call only writes it.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    if rc == 0 {
        t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
    } else {
        0.0
    }
}

/// The key material of `step` as configured, with `inputs` as its input
/// hashes (and the publication directories if its outputs depend on them).
fn key_material(
    step: &StepInstance,
    inputs: BTreeMap<String, Vec<InputHash>>,
    layout: &Layout,
) -> KeyMaterial {
    KeyMaterial {
        engine: ENGINE_KEY_VERSION,
        step: step.name.clone(),
        kind: step.kind.to_owned(),
        version: step.version,
        params: step.params.clone(),
        inputs,
        layout: step
            .reads_layout
            .then(|| [layout.results.clone(), layout.figures.clone()]),
    }
}

/// A failed write to the cache, as a step error.
fn cache_write_error(cache: &Cache, e: std::io::Error) -> String {
    format!("cannot write to the cache {}: {e}", cache.dir().display())
}

/// The step's computation, with a panic turned into an error naming it a bug.
fn run_guarded(step: &StepInstance, inputs: &Inputs, ctx: &StepContext) -> Result<Outputs, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| (step.run)(inputs, ctx)))
        .map_err(|panic| {
            let what = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                .unwrap_or_else(|| "unknown panic".into());
            format!("the step panicked (a bug in mavpc, please report it): {what}")
        })?
        .map_err(|e| format!("{e:#}"))
}

/// The record for `key` if it exists and all its objects are intact.
fn valid_record(cache: &Cache, key: &str) -> Result<StepRecord, String> {
    let record = cache
        .record(key)
        .ok_or_else(|| "no cached result".to_owned())?;
    // Every object is re-hashed before it is trusted; in parallel, since a
    // step's objects can be many megabytes of figures.
    let objects: Vec<_> = record
        .artifacts
        .values()
        .flat_map(|a| std::iter::once(&a.value).chain(a.files.iter().map(|f| &f.content)))
        .collect();
    objects
        .par_iter()
        .try_for_each(|o| cache.verify(o))
        .map_err(|e| e.to_string())?;
    Ok(record)
}

impl Engine<'_> {
    /// Why a step with key material `material` is not fresh.
    fn explain(&self, material: &KeyMaterial, cache: Option<&Cache>, key: &str) -> Vec<String> {
        if let Some(cache) = cache.filter(|c| c.record(key).is_some()) {
            if let Err(e) = valid_record(cache, key) {
                return vec![format!("cached result unusable: {e}")];
            }
        }
        if let Some(record) = self.committed.get(key) {
            if let Err(e) = rehydrate::objects(&self.pipeline.root, record) {
                return vec![e];
            }
        }
        explain_against(material, self.last_run(cache, &material.step).as_ref())
    }
}

/// Why a step with key material `material` is not fresh, given its last run.
fn explain_against(material: &KeyMaterial, last: Option<&KeyMaterial>) -> Vec<String> {
    match last {
        None => vec!["never run".into()],
        Some(last) => {
            let reasons = diff_material(material, last);
            if reasons.is_empty() {
                vec!["cached result missing".into()]
            } else {
                reasons
            }
        }
    }
}

/// Human-readable differences between two key materials.
fn show_layout(layout: &Option<[String; 2]>) -> String {
    layout.as_ref().map_or_else(
        || "an unrecorded place".into(),
        |[r, f]| format!("`{r}` and `{f}`"),
    )
}

fn diff_material(now: &KeyMaterial, before: &KeyMaterial) -> Vec<String> {
    let mut reasons = Vec::new();
    if now.engine != before.engine {
        reasons.push(format!("engine format {} → {}", before.engine, now.engine));
    }
    if now.kind != before.kind {
        reasons.push(format!("kind `{}` → `{}`", before.kind, now.kind));
    } else if now.version != before.version {
        reasons.push(format!(
            "step version {} → {} (algorithm changed)",
            before.version, now.version
        ));
    }
    if now.layout != before.layout {
        reasons.push(format!(
            "published into {} instead of {}",
            show_layout(&now.layout),
            show_layout(&before.layout)
        ));
    }
    if now.params != before.params {
        let (a, b) = (now.params.as_object(), before.params.as_object());
        match (a, b) {
            (Some(a), Some(b)) => {
                let keys: BTreeSet<&String> = a.keys().chain(b.keys()).collect();
                for k in keys {
                    if a.get(k) != b.get(k) {
                        reasons.push(format!(
                            "param `{k}`: {} → {}",
                            show(b.get(k)),
                            show(a.get(k))
                        ));
                    }
                }
            }
            _ => reasons.push("params changed".into()),
        }
    }
    let slots: BTreeSet<&String> = now.inputs.keys().chain(before.inputs.keys()).collect();
    for slot in slots {
        let (a, b) = (now.inputs.get(slot), before.inputs.get(slot));
        match (a, b) {
            (Some(a), Some(b)) if a == b => {}
            (Some(a), Some(b)) => {
                let (mut files, mut artifacts, mut gained) = (Vec::new(), Vec::new(), Vec::new());
                for h in a {
                    match b.iter().find(|x| x.source == h.source) {
                        Some(x) if x.hash == h.hash => {}
                        Some(_) if !h.artifact => files.push(h.source.as_str()),
                        Some(_) => artifacts.push(h.source.as_str()),
                        None => gained.push(h.source.as_str()),
                    }
                }
                let lost: Vec<&str> = b
                    .iter()
                    .filter(|x| !a.iter().any(|h| h.source == x.source))
                    .map(|x| x.source.as_str())
                    .collect();
                reasons.extend(listed("input file", "changed", &files));
                reasons.extend(listed("upstream artifact", "changed", &artifacts));
                reasons.extend(listed(&format!("input `{slot}` gained"), "", &gained));
                reasons.extend(listed(&format!("input `{slot}` no longer has"), "", &lost));
            }
            (Some(_), None) => reasons.push(format!("input `{slot}` added")),
            (None, _) => reasons.push(format!("input `{slot}` removed")),
        }
    }
    reasons
}

/// One reason line for a group of sources, naming at most three of them so a
/// step reading dozens of artifacts stays readable:
/// "upstream artifact `a`, `b`, `c` and 5 more changed".
fn listed(what: &str, verb: &str, sources: &[&str]) -> Option<String> {
    const SHOWN: usize = 3;
    if sources.is_empty() {
        return None;
    }
    let mut names: Vec<String> = sources
        .iter()
        .take(SHOWN)
        .map(|s| format!("`{s}`"))
        .collect();
    if sources.len() > SHOWN {
        let rest = format!(
            "{} and {} more",
            names.pop().unwrap_or_default(),
            sources.len() - SHOWN
        );
        names.push(rest);
    }
    let verb = if verb.is_empty() {
        String::new()
    } else {
        format!(" {verb}")
    };
    Some(format!("{what} {}{verb}", names.join(", ")))
}

fn show(v: Option<&serde_json::Value>) -> String {
    v.map_or_else(|| "(absent)".into(), |v| v.to_string())
}

/// `git rev-parse HEAD`, with `-dirty` when tracked files have changes; None
/// outside a git checkout.
fn git_revision(root: &Path) -> Option<String> {
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .arg("-C")
            .arg(root)
            .args(args)
            .stderr(std::process::Stdio::null())
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
    };
    let rev = git(&["rev-parse", "HEAD"])?;
    let dirty =
        git(&["status", "--porcelain", "--untracked-files=no"]).is_some_and(|s| !s.is_empty());
    Some(if dirty { format!("{rev}-dirty") } else { rev })
}

#[cfg(test)]
mod tests {
    use super::listed;

    #[test]
    fn long_source_lists_are_summarized() {
        assert_eq!(listed("input file", "changed", &[]), None);
        assert_eq!(
            listed("input file", "changed", &["a.csv"]).as_deref(),
            Some("input file `a.csv` changed")
        );
        assert_eq!(
            listed("input `x` gained", "", &["a", "b", "c", "d", "e"]).as_deref(),
            Some("input `x` gained `a`, `b`, `c` and 2 more")
        );
    }
}
