//! The content-addressed artifact store under `results/.cache/`.
//!
//! ```text
//! objects/ab/abcdef…   artifact bytes, named by their BLAKE3 hash
//! steps/<key>.json     what the run with cache key <key> produced
//! last/<step>.json     the key material of each step's last run (for `status`)
//! tmp/                 files being written (renamed into place when complete)
//! lock                 held by a running `mavpc run`
//! ```
//!
//! Every file is written to `tmp/` and renamed, so a run killed at any moment
//! leaves either the old file or the complete new one. A step record is written
//! only after all its objects, so a record is never trusted without its
//! content; objects are verified against their hash whenever they are used.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// How long [`Cache::lock`] waits for a busy lock before reporting another run.
const LOCK_GRACE: std::time::Duration = std::time::Duration::from_secs(2);

/// Part of every cache key; bump when artifact serialization, table or figure
/// rendering changes for all steps at once.
pub const ENGINE_KEY_VERSION: u32 = 4;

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

/// What the run with a given key produced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    pub key: String,
    pub material: KeyMaterial,
    pub produced_by: Producer,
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

/// The store.
pub struct Cache {
    dir: PathBuf,
    counter: AtomicU64,
}

impl Cache {
    /// Opens (creating if needed) the store in `dir`.
    pub fn open(dir: &Path) -> io::Result<Self> {
        for sub in ["objects", "steps", "last", "tmp"] {
            std::fs::create_dir_all(dir.join(sub))?;
        }
        Ok(Self {
            dir: dir.to_path_buf(),
            counter: AtomicU64::new(0),
        })
    }

    /// Opens the store only if it exists (read-only commands never create it).
    pub fn open_existing(dir: &Path) -> Option<Self> {
        dir.join("steps").is_dir().then(|| Self {
            dir: dir.to_path_buf(),
            counter: AtomicU64::new(0),
        })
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

    /// Stores `bytes`, returning their reference.
    pub fn put(&self, bytes: &[u8]) -> io::Result<ObjectRef> {
        let hash = hash_bytes(bytes);
        let path = self.object_path(&hash);
        let intact = std::fs::metadata(&path).is_ok_and(|m| m.len() == bytes.len() as u64);
        if !intact {
            std::fs::create_dir_all(path.parent().expect("objects have a parent"))?;
            self.write_atomic(&path, bytes)?;
        }
        Ok(ObjectRef {
            object: hash,
            size: bytes.len() as u64,
        })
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

    /// Checks that an object is present and intact.
    pub fn verify(&self, r: &ObjectRef) -> Result<(), ObjectError> {
        self.get(r).map(drop)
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
        let dir = tempdir("lock");
        let cache = Cache::open(&dir).unwrap();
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
        let dir = tempdir("objects");
        let cache = Cache::open(&dir).unwrap();
        let r = cache.put(b"hello").unwrap();
        assert_eq!(cache.get(&r).unwrap(), b"hello");
        std::fs::write(cache.object_path(&r.object), b"hellO").unwrap();
        assert!(matches!(cache.get(&r), Err(ObjectError::Corrupted(_))));
        // Putting the same content again repairs a damaged object of the same size
        // only if its size differs; verification is what guards use.
        std::fs::remove_file(cache.object_path(&r.object)).unwrap();
        assert!(matches!(cache.get(&r), Err(ObjectError::Missing(_))));
        cache.put(b"hello").unwrap();
        assert!(cache.verify(&r).is_ok());
        std::fs::remove_dir_all(&dir).unwrap();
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
        };
        let mut variants = vec![base.clone(); 4];
        variants[0].version = 2;
        variants[1].params = serde_json::json!({"order": 6});
        variants[2].inputs.get_mut("data").unwrap()[0].hash = "h2".into();
        variants[3].kind = "other".into();
        for v in &variants {
            assert_ne!(v.key(), base.key());
        }
        assert_eq!(base.clone().key(), base.key());
    }

    fn tempdir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("mavpc-cache-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        d
    }
}
