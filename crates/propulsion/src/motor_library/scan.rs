//! The reading of a motor folder: every `.eng` and `.rse` file of it and of its subfolders,
//! with its OpenRocket digest, within bounds on the entries looked at, the depth and the size
//! of a file; the files that cannot be used are listed, not fatal.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use super::{MotorLibrary, SkippedFile, MAX_SCANNED_ENTRIES};
use crate::digest::{openrocket_digest, MAX_FILE_BYTES};
use crate::error::PropulsionError;

/// Folders deeper than this below the scanned one are not entered.
const MAX_DEPTH: usize = 32;

impl MotorLibrary {
    /// Reads every `.eng` and `.rse` file (extension in any case) of `dir` and its subfolders.
    /// The scan looks at no more than [`MAX_SCANNED_ENTRIES`] entries, skips files over 16 MiB
    /// and never fails on a bad file; only an unreadable `dir` is an error.
    pub fn scan(dir: &Path) -> Result<Self, PropulsionError> {
        let top = std::fs::read_dir(dir).map_err(|e| PropulsionError::Io {
            path: dir.display().to_string(),
            message: format!("cannot list the motor folder: {e}"),
        })?;
        let mut lib = MotorLibrary {
            dir: dir.to_path_buf(),
            motors: Vec::new(),
            files_read: 0,
            skipped: Vec::new(),
            truncated: false,
        };
        let files = lib.walk(dir, top);
        for (path, size) in files {
            if size > MAX_FILE_BYTES {
                lib.skip(path, format!("{size} bytes, over the limit of 16 MiB"));
                continue;
            }
            match openrocket_digest(&path) {
                Ok(motors) if motors.is_empty() => lib.skip(path, "holds no motor".into()),
                Ok(motors) => {
                    lib.files_read += 1;
                    lib.motors
                        .extend(motors.into_iter().map(|m| (path.clone(), m)));
                }
                Err(e) => lib.skip(path, e.to_string()),
            }
        }
        Ok(lib)
    }

    fn skip(&mut self, path: PathBuf, reason: String) {
        self.skipped.push(SkippedFile { path, reason });
    }

    /// The motor files below `dir` (sorted, with their sizes), within the scan's bounds.
    /// Symbolic links are followed, each folder entered once.
    fn walk(&mut self, dir: &Path, top: std::fs::ReadDir) -> Vec<(PathBuf, u64)> {
        let mut files = Vec::new();
        let mut seen = HashSet::new();
        if let Ok(c) = std::fs::canonicalize(dir) {
            seen.insert(c);
        }
        let mut pending = vec![(top, dir.to_path_buf(), 0usize)];
        let mut entries = 0usize;
        while let Some((listing, folder, depth)) = pending.pop() {
            for entry in listing {
                entries += 1;
                if entries > MAX_SCANNED_ENTRIES {
                    self.truncated = true;
                    pending.clear();
                    break;
                }
                let entry = match entry {
                    Ok(e) => e,
                    Err(e) => {
                        self.skip(
                            folder.clone(),
                            format!("a folder entry cannot be read: {e}"),
                        );
                        continue;
                    }
                };
                let path = entry.path();
                // Follows a symbolic link to what it names.
                let meta = match std::fs::metadata(&path) {
                    Ok(m) => m,
                    Err(e) => {
                        if is_motor_file(&path) {
                            self.skip(path, format!("cannot read the file: {e}"));
                        }
                        continue;
                    }
                };
                if meta.is_dir() {
                    let fresh = std::fs::canonicalize(&path)
                        .map(|c| seen.insert(c))
                        .unwrap_or(false);
                    if !fresh || depth + 1 > MAX_DEPTH {
                        continue;
                    }
                    match std::fs::read_dir(&path) {
                        Ok(listing) => pending.push((listing, path, depth + 1)),
                        Err(e) => self.skip(path, format!("cannot list the folder: {e}")),
                    }
                } else if meta.is_file() && is_motor_file(&path) {
                    files.push((path, meta.len()));
                }
            }
        }
        files.sort();
        files
    }
}

/// A `.eng` or `.rse` extension, in any case.
fn is_motor_file(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("eng") || e.eq_ignore_ascii_case("rse"))
}
