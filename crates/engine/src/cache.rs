//! The content-addressed artifact store under `results/.cache/`.
//!
//! ```text
//! objects/ab/abcdef…   artifact bytes, named by their BLAKE3 hash
//! steps/<key>.json     what the run with cache key <key> produced
//! last/<step>.json     the key material of each step's last run (for `status`)
//! tmp/                 files being written (renamed into place when complete)
//! lock                 held by a running `mavpc run`
//! stat.json            fingerprints of files whose content was verified
//! ```
//!
//! Verifying a file hashes it, unless its fingerprint — size, mtime, ctime and
//! inode — equals the one recorded when its content last verified. Any write
//! to a file moves its ctime, which no tool can set back, so an object edited
//! in place (even with its size and mtime restored) is hashed again and
//! caught. What the fingerprint cannot see is damage below the file system
//! (bit rot, a disk written behind its back): `mavpc run --verify` hashes
//! everything regardless.
//!
//! Every file is written to `tmp/` and renamed, so a run killed at any moment
//! leaves either the old file or the complete new one. A step record is written
//! only after all its objects, so a record is never trusted without its
//! content; objects are verified against their hash whenever they are used.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Mutex;

/// How long [`Cache::lock`] waits for a busy lock before reporting another run.
const LOCK_GRACE: std::time::Duration = std::time::Duration::from_secs(2);

/// Part of every cache key; bump when artifact serialization, table or figure
/// rendering changes for all steps at once (5: figures drawn as SVG and
/// rasterized, with their data published beside them).
pub const ENGINE_KEY_VERSION: u32 = 5;

/// Hex BLAKE3 hash of `bytes`.
pub fn hash_bytes(bytes: &[u8]) -> String {
    blake3::hash(bytes).to_hex().to_string()
}

/// Everything a step's cache key is computed from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KeyMaterial {
    pub engine: u32,
    pub step: String,
    pub kind: String,
    pub version: u32,
    pub params: serde_json::Value,
    /// Per input slot, each source (`data/x.csv` or `step.artifact`) with the
    /// hash of its content.
    pub inputs: BTreeMap<String, Vec<InputHash>>,
    /// The directories the run publishes into (results, figures), only for a
    /// step whose outputs depend on them (the report links our figures
    /// relative to the results directory): a `--results` run must not leave
    /// its links in the cache for the default layout. Absent for every other
    /// step, so their keys do not depend on where they are published.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layout: Option<[String; 2]>,
}

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct InputHash {
    pub source: String,
    pub hash: String,
    /// Whether `source` is an upstream artifact (`step.name`) rather than a file.
    pub artifact: bool,
}

impl KeyMaterial {
    /// The cache key: the hash of the canonical JSON of the material (object
    /// keys sorted, parameters in their typed, defaults-filled form).
    pub fn key(&self) -> String {
        hash_bytes(&serde_json::to_vec(self).expect("key material serializes"))
    }
}

/// Which program produced a record.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Producer {
    pub mavpc_version: String,
    pub git_revision: Option<String>,
}

/// A stored object: its hash and size.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ObjectRef {
    pub object: String,
    pub size: u64,
}

/// A published file of an artifact: project-relative path and content.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PublishedFile {
    pub path: String,
    #[serde(flatten)]
    pub content: ObjectRef,
}

/// One artifact of a run.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ArtifactRecord {
    pub kind: String,
    /// Identity of the artifact's content (value and rendered files).
    pub hash: String,
    /// The artifact's JSON image, which downstream steps receive.
    pub value: ObjectRef,
    pub files: Vec<PublishedFile>,
}

/// What a step's run took: its own wall time from the moment it started on a
/// worker (no queueing), and the CPU time of the thread that ran it (work it
/// spreads over the pool's other threads is not counted). Both in seconds,
/// rounded to milliseconds so that they read back from JSON exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepCost {
    pub wall_s: f64,
    pub cpu_s: f64,
}

impl StepCost {
    pub fn new(wall_s: f64, cpu_s: f64) -> Self {
        let ms = |s: f64| (s * 1e3).round() / 1e3;
        Self {
            wall_s: ms(wall_s),
            cpu_s: ms(cpu_s),
        }
    }
}

/// What the run with a given key produced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    pub key: String,
    pub material: KeyMaterial,
    pub produced_by: Producer,
    /// What the run took (None for a record rebuilt from committed files).
    #[serde(default)]
    pub cost: Option<StepCost>,
    pub artifacts: BTreeMap<String, ArtifactRecord>,
}

/// A cache object that is not usable.
#[derive(Debug, thiserror::Error)]
pub enum ObjectError {
    #[error("cache object {0} is missing")]
    Missing(String),
    #[error("cache object {0} is corrupted (content does not match its hash)")]
    Corrupted(String),
    #[error("cache object {0}: {1}")]
    Io(String, io::Error),
}

/// What identifies a file's content without reading it: (size, mtime ns,
/// ctime ns, inode), with the hash its content had.
type Fingerprint = (u64, i128, i128, u64);

/// Fingerprints of verified files, by path.
#[derive(Default, Serialize, Deserialize)]
struct StatIndex {
    files: BTreeMap<String, (Fingerprint, String)>,
}

/// The store.
pub struct Cache {
    dir: PathBuf,
    counter: AtomicU64,
    stats: Mutex<StatIndex>,
    /// Whether `stats` gained entries since it was read.
    stats_changed: AtomicBool,
    /// Hash every file, trusting no fingerprint (`run --verify`).
    verify_all: AtomicBool,
}

/// The fingerprint of the file at `path`.
fn fingerprint(path: &Path) -> Option<Fingerprint> {
    let m = std::fs::metadata(path).ok()?;
    let ns = |t: std::io::Result<std::time::SystemTime>| -> Option<i128> {
        let d = t.ok()?.duration_since(std::time::UNIX_EPOCH).ok()?;
        Some(d.as_nanos() as i128)
    };
    #[cfg(unix)]
    let (ctime, ino) = {
        use std::os::unix::fs::MetadataExt;
        (
            m.ctime() as i128 * 1_000_000_000 + m.ctime_nsec() as i128,
            m.ino(),
        )
    };
    // Without a ctime every file is hashed: no fingerprint is recorded.
    #[cfg(not(unix))]
    return None;
    #[cfg(unix)]
    Some((m.len(), ns(m.modified())?, ctime, ino))
}

impl Cache {
    /// Opens (creating if needed) the store in `dir`.
    pub fn open(dir: &Path) -> io::Result<Self> {
        for sub in ["objects", "steps", "last", "tmp"] {
            std::fs::create_dir_all(dir.join(sub))?;
        }
        Ok(Self::at(dir))
    }

    /// Opens the store only if it exists (read-only commands never create it).
    pub fn open_existing(dir: &Path) -> Option<Self> {
        dir.join("steps").is_dir().then(|| Self::at(dir))
    }

    fn at(dir: &Path) -> Self {
        let stats = std::fs::read(dir.join("stat.json"))
            .ok()
            .and_then(|b| serde_json::from_slice(&b).ok())
            .unwrap_or_default();
        Self {
            dir: dir.to_path_buf(),
            counter: AtomicU64::new(0),
            stats: Mutex::new(stats),
            stats_changed: AtomicBool::new(false),
            verify_all: AtomicBool::new(false),
        }
    }

    /// Hash every file from now on, trusting no recorded fingerprint.
    pub fn verify_everything(&self) {
        self.verify_all.store(true, Ordering::Relaxed);
    }

    /// Whether the file at `path` has the content `object`: by its fingerprint
    /// when that is unchanged since its content last verified, else by hashing
    /// it (and recording the fingerprint if it matches).
    pub fn file_matches(&self, path: &Path, object: &ObjectRef) -> bool {
        let key = path.to_string_lossy().into_owned();
        let print = fingerprint(path);
        if !self.verify_all.load(Ordering::Relaxed) {
            let stats = self.stats.lock().expect("stat index lock");
            if let (Some(p), Some((known, hash))) = (print, stats.files.get(&key)) {
                if *known == p && *hash == object.object && p.0 == object.size {
                    return true;
                }
            }
        }
        let intact = std::fs::read(path)
            .is_ok_and(|b| b.len() as u64 == object.size && hash_bytes(&b) == object.object);
        if let (true, Some(p)) = (intact, print) {
            let mut stats = self.stats.lock().expect("stat index lock");
            stats.files.insert(key, (p, object.object.clone()));
            self.stats_changed.store(true, Ordering::Relaxed);
        }
        intact
    }

    /// Writes the fingerprints learnt in this session (call holding the lock).
    pub fn save_stats(&self) -> io::Result<()> {
        if !self.stats_changed.load(Ordering::Relaxed) {
            return Ok(());
        }
        let mut stats = self.stats.lock().expect("stat index lock");
        stats.files.retain(|p, _| Path::new(p).exists());
        let bytes = serde_json::to_vec(&*stats).map_err(io::Error::other)?;
        self.write_atomic(&self.dir.join("stat.json"), &bytes)
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Holds the store's lock for as long as the returned file lives; a second
    /// `mavpc run` on the same results directory fails instead of racing.
    ///
    /// A lock that is busy is retried for [`LOCK_GRACE`] before giving up: a
    /// process forked by this one (git, for the code version) shares the lock's
    /// open file until it execs, so a lock just released can look held for a
    /// moment on a loaded machine.
    pub fn lock(&self) -> io::Result<std::fs::File> {
        let f = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(self.dir.join("lock"))?;
        let started = std::time::Instant::now();
        loop {
            match f.try_lock() {
                Ok(()) => return Ok(f),
                Err(std::fs::TryLockError::WouldBlock) if started.elapsed() < LOCK_GRACE => {
                    std::thread::sleep(std::time::Duration::from_millis(20));
                }
                Err(std::fs::TryLockError::WouldBlock) => {
                    return Err(io::Error::other(format!(
                        "another mavpc run holds {}; wait for it to finish",
                        self.dir.join("lock").display()
                    )))
                }
                Err(std::fs::TryLockError::Error(e)) => return Err(e),
            }
        }
    }

    /// Removes leftovers of interrupted runs; call while holding the lock.
    pub fn clear_tmp(&self) -> io::Result<()> {
        for entry in std::fs::read_dir(self.dir.join("tmp"))? {
            let _ = std::fs::remove_file(entry?.path());
        }
        Ok(())
    }

    fn object_path(&self, hash: &str) -> PathBuf {
        self.dir.join("objects").join(&hash[..2]).join(hash)
    }

    /// A fresh temporary path inside the store (same file system as every
    /// destination under the results directory, so renames are atomic).
    pub fn tmp_path(&self) -> PathBuf {
        let n = self.counter.fetch_add(1, Ordering::Relaxed);
        self.dir
            .join("tmp")
            .join(format!("{}-{n}", std::process::id()))
    }

    /// Stores `bytes`, returning their reference; an existing object of that
    /// hash is kept if it verifies, and rewritten if it is damaged.
    pub fn put(&self, bytes: &[u8]) -> io::Result<ObjectRef> {
        let r = ObjectRef {
            object: hash_bytes(bytes),
            size: bytes.len() as u64,
        };
        if self.verify(&r).is_err() {
            let path = self.object_path(&r.object);
            std::fs::create_dir_all(path.parent().expect("objects have a parent"))?;
            self.write_atomic(&path, bytes)?;
        }
        Ok(r)
    }

    /// The bytes of an object, verified against its hash.
    pub fn get(&self, r: &ObjectRef) -> Result<Vec<u8>, ObjectError> {
        let bytes = std::fs::read(self.object_path(&r.object)).map_err(|e| match e.kind() {
            io::ErrorKind::NotFound => ObjectError::Missing(r.object.clone()),
            _ => ObjectError::Io(r.object.clone(), e),
        })?;
        if bytes.len() as u64 != r.size || hash_bytes(&bytes) != r.object {
            return Err(ObjectError::Corrupted(r.object.clone()));
        }
        Ok(bytes)
    }

    /// Checks that an object is present and intact (by its fingerprint when
    /// that is unchanged since it last verified).
    pub fn verify(&self, r: &ObjectRef) -> Result<(), ObjectError> {
        let path = self.object_path(&r.object);
        if self.file_matches(&path, r) {
            return Ok(());
        }
        match std::fs::metadata(&path) {
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                Err(ObjectError::Missing(r.object.clone()))
            }
            Err(e) => Err(ObjectError::Io(r.object.clone(), e)),
            Ok(_) => Err(ObjectError::Corrupted(r.object.clone())),
        }
    }

    /// Writes `bytes` to `dest` through a temporary file and a rename.
    pub fn write_atomic(&self, dest: &Path, bytes: &[u8]) -> io::Result<()> {
        let tmp = self.tmp_path();
        std::fs::write(&tmp, bytes)?;
        std::fs::rename(&tmp, dest).inspect_err(|_| {
            let _ = std::fs::remove_file(&tmp);
        })
    }

    /// The record of the run with `key`, if it exists and parses.
    pub fn record(&self, key: &str) -> Option<StepRecord> {
        let bytes = std::fs::read(self.dir.join("steps").join(format!("{key}.json"))).ok()?;
        serde_json::from_slice::<StepRecord>(&bytes)
            .ok()
            .filter(|r| r.key == key)
    }

    pub fn put_record(&self, record: &StepRecord) -> io::Result<()> {
        let bytes = serde_json::to_vec_pretty(record).map_err(io::Error::other)?;
        self.write_atomic(
            &self.dir.join("steps").join(format!("{}.json", record.key)),
            &bytes,
        )
    }

    /// The key material of `step`'s last successful run.
    pub fn last_run(&self, step: &str) -> Option<KeyMaterial> {
        let bytes = std::fs::read(self.last_path(step)).ok()?;
        serde_json::from_slice(&bytes).ok()
    }

    pub fn put_last_run(&self, material: &KeyMaterial) -> io::Result<()> {
        let bytes = serde_json::to_vec_pretty(material).map_err(io::Error::other)?;
        self.write_atomic(&self.last_path(&material.step), &bytes)
    }

    fn last_path(&self, step: &str) -> PathBuf {
        self.dir.join("last").join(format!("{step}.json"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_lock_is_waited_for_then_reported() {
        let dir = tempfile::tempdir().unwrap();
        let cache = Cache::open(dir.path()).unwrap();
        let held = cache.lock().unwrap();
        let t0 = std::time::Instant::now();
        let err = cache.lock().unwrap_err();
        assert!(
            t0.elapsed() >= LOCK_GRACE,
            "gave up after {:?}",
            t0.elapsed()
        );
        assert!(err.to_string().contains("another mavpc run holds"), "{err}");
        // Released within the grace period: the waiting run gets it.
        let releaser = std::thread::spawn(move || {
            std::thread::sleep(std::time::Duration::from_millis(200));
            drop(held);
        });
        assert!(cache.lock().is_ok());
        releaser.join().unwrap();
    }

    #[test]
    fn objects_round_trip_and_corruption_is_detected() {
        let dir = tempfile::tempdir().unwrap();
        let cache = Cache::open(dir.path()).unwrap();
        let r = cache.put(b"hello").unwrap();
        assert_eq!(cache.get(&r).unwrap(), b"hello");
        std::fs::write(cache.object_path(&r.object), b"hellO").unwrap();
        assert!(matches!(cache.get(&r), Err(ObjectError::Corrupted(_))));
        // Putting the same content again repairs a damaged object.
        cache.put(b"hello").unwrap();
        assert_eq!(cache.get(&r).unwrap(), b"hello");
        std::fs::remove_file(cache.object_path(&r.object)).unwrap();
        assert!(matches!(cache.get(&r), Err(ObjectError::Missing(_))));
        cache.put(b"hello").unwrap();
        assert!(cache.verify(&r).is_ok());
    }

    #[test]
    fn key_depends_on_every_part_of_the_material() {
        let base = KeyMaterial {
            engine: ENGINE_KEY_VERSION,
            step: "s".into(),
            kind: "k".into(),
            version: 1,
            params: serde_json::json!({"order": 5}),
            inputs: BTreeMap::from([(
                "data".to_owned(),
                vec![InputHash {
                    source: "data/x.csv".into(),
                    hash: "h".into(),
                    artifact: false,
                }],
            )]),
            layout: None,
        };
        let mut variants = vec![base.clone(); 5];
        variants[4].layout = Some(["results".into(), "paper_figures".into()]);
        variants[0].version = 2;
        variants[1].params = serde_json::json!({"order": 6});
        variants[2].inputs.get_mut("data").unwrap()[0].hash = "h2".into();
        variants[3].kind = "other".into();
        for v in &variants {
            assert_ne!(v.key(), base.key());
        }
        assert_eq!(base.clone().key(), base.key());
    }
}
