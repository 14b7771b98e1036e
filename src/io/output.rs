//! Writing outputs all or nothing: a single file through a temporary sibling and a rename, a whole
//! folder built under a temporary sibling folder and renamed into place. Nothing that is not a
//! regular file (a device node, a symbolic link, a folder) is ever replaced by a file, and a folder
//! is replaced only if everything in it is what the same command writes.
//!
//! Temporary names are `.NAME.ptzcov-tmp.PID` (and `.NAME.ptzcov-old.PID` for a folder being
//! replaced): a run that is killed leaves at most such a hidden entry, and the next run writing
//! NAME removes those whose process is gone.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// The tag in every temporary name.
const TAG: &str = "ptzcov";

/// An error whose message is `message`.
fn refused(message: String) -> io::Error {
    io::Error::new(io::ErrorKind::AlreadyExists, message)
}

/// What an existing entry is, in words, for messages.
fn kind(meta: &fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_file() {
        return "a regular file";
    }
    if t.is_symlink() {
        return "a symbolic link";
    }
    if t.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_fifo() {
            return "a named pipe";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "neither a file nor a folder"
}

/// The file name of `path` as text, or an error for paths such as `.` or `/`.
fn name_of(path: &Path) -> io::Result<String> {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidInput,
                "the path names no file or folder",
            )
        })
}

/// The folder holding `path` (`.` for a bare name).
fn parent_of(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// `.NAME.ptzcov-ROLE.PID[.N]` beside `path`.
fn sibling(path: &Path, role: &str, n: Option<u64>) -> io::Result<PathBuf> {
    let name = name_of(path)?;
    let pid = std::process::id();
    let tail = n.map_or(String::new(), |n| format!(".{n}"));
    Ok(parent_of(path).join(format!(".{name}.{TAG}-{role}.{pid}{tail}")))
}

/// Whether process `pid` may still be running (always true where that cannot be told).
fn alive(pid: u32) -> bool {
    let proc = Path::new("/proc");
    !proc.join("self").exists() || proc.join(pid.to_string()).exists()
}

/// Removes the temporary entries of runs that wrote `path` and were killed: `.NAME.ptzcov-*.PID…`
/// beside it whose process is gone. Errors are ignored: this only tidies up.
pub fn remove_stale(path: &Path) {
    let Ok(name) = name_of(path) else { return };
    let prefix = format!(".{name}.{TAG}-");
    let Ok(entries) = fs::read_dir(parent_of(path)) else {
        return;
    };
    for entry in entries.flatten() {
        let file = entry.file_name().to_string_lossy().into_owned();
        let Some(rest) = file.strip_prefix(&prefix) else {
            continue;
        };
        let pid = rest.split('.').nth(1).and_then(|p| p.parse::<u32>().ok());
        if pid.is_some_and(|p| p != std::process::id() && !alive(p)) {
            let p = entry.path();
            let _ = if p.is_dir() && !p.is_symlink() {
                fs::remove_dir_all(&p)
            } else {
                fs::remove_file(&p)
            };
        }
    }
}

/// Refuses to replace `path` unless it is absent or a regular file.
fn replaceable_file(path: &Path) -> io::Result<()> {
    match fs::symlink_metadata(path) {
        Ok(meta) if meta.file_type().is_file() => Ok(()),
        Ok(meta) => Err(refused(format!(
            "it exists and is {}; only regular files are replaced",
            kind(&meta)
        ))),
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(e),
    }
}

/// Writes `bytes` to a new file `path` and flushes it to disk.
fn create(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut f = fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}

/// Writes `bytes` to `path` atomically: to a temporary file in the same folder, flushed to disk,
/// then renamed over `path`. Refuses (before writing anything) if `path` exists and is not a
/// regular file. On failure nothing is left at `path` or beside it.
///
/// ```
/// let dir = std::env::temp_dir().join(format!("ptzcov-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// ptzcov::io::write_atomic(&dir.join("a.txt"), b"one").unwrap();
/// assert!(ptzcov::io::write_atomic(&dir, b"x").is_err()); // a folder is not replaced
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    replaceable_file(path)?;
    remove_stale(path);
    let tmp = sibling(path, "tmp", Some(COUNTER.fetch_add(1, Ordering::Relaxed)))?;
    let result = create(&tmp, bytes).and_then(|()| fs::rename(&tmp, path));
    if result.is_err() {
        // The temporary file may not exist (create failed); either way, nothing is left.
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// The first entry under `dir` that `files` (paths relative to the folder) does not account for:
/// a file not listed, or a listed name of the wrong kind. Folders that hold listed files are
/// accounted for when everything in them is.
fn foreign(dir: &Path, rel: &Path, files: &[PathBuf]) -> io::Result<Option<(PathBuf, String)>> {
    for entry in fs::read_dir(dir.join(rel))? {
        let entry = entry?;
        let path = rel.join(entry.file_name());
        let meta = fs::symlink_metadata(entry.path())?;
        let t = meta.file_type();
        let listed = files.contains(&path);
        let holds = files.iter().any(|f| f.starts_with(&path) && *f != path);
        if t.is_file() && listed {
            continue;
        }
        if t.is_dir() && holds {
            match foreign(dir, &path, files)? {
                None => continue,
                found => return Ok(found),
            }
        }
        let why = if listed || holds {
            format!("{} is {}", path.display(), kind(&meta))
        } else {
            format!("{} is not a file this command writes", path.display())
        };
        return Ok(Some((path, why)));
    }
    Ok(None)
}

/// Checks that folder `dir` may be replaced by a folder of `files`: it is absent, or a folder
/// (not a link to one) holding nothing but what `files` names.
fn replaceable_folder(dir: &Path, files: &[PathBuf]) -> io::Result<bool> {
    let meta = match fs::symlink_metadata(dir) {
        Ok(meta) => meta,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(false),
        Err(e) => return Err(e),
    };
    if !meta.file_type().is_dir() {
        return Err(refused(format!(
            "it exists and is {}, not a folder",
            kind(&meta)
        )));
    }
    match foreign(dir, Path::new(""), files)? {
        None => Ok(true),
        Some((_, why)) => Err(refused(format!(
            "it exists and holds other content ({why}); only a folder of this command's own \
             files is replaced: remove it or choose another"
        ))),
    }
}

/// Checks, before a long computation, that [`write_folder`] may write `files` into `dir`: the
/// same check it makes before writing.
pub fn check_folder(dir: &Path, files: &[PathBuf]) -> io::Result<()> {
    replaceable_folder(dir, files).map(|_| ())
}

/// The first ancestor of `dir` (itself included) that does not exist, if any.
fn first_missing(dir: &Path) -> Option<PathBuf> {
    let mut missing = None;
    for a in dir.ancestors().filter(|a| !a.as_os_str().is_empty()) {
        if fs::symlink_metadata(a).is_ok() {
            break;
        }
        missing = Some(a.to_path_buf());
    }
    missing
}

/// Writes the folder `dir` with `files` (relative paths and contents) all or nothing: every file
/// is written under `.NAME.ptzcov-tmp.PID` beside it, flushed, then that folder is renamed to
/// `dir`. An existing `dir` is replaced only if it holds nothing but files of the same names
/// (e.g. the previous run's output); anything else is refused before anything is written.
/// Missing parent folders are created, and removed again if the write fails.
pub fn write_folder(dir: &Path, files: &[(PathBuf, Vec<u8>)]) -> io::Result<()> {
    let names: Vec<PathBuf> = files.iter().map(|(p, _)| p.clone()).collect();
    let replace = replaceable_folder(dir, &names)?;
    remove_stale(dir);
    let parent = parent_of(dir);
    let created = first_missing(parent);
    fs::create_dir_all(parent)?;
    let tmp = sibling(dir, "tmp", None)?;
    let old = sibling(dir, "old", None)?;
    let result = fill(&tmp, files).and_then(|()| swap_in(&tmp, dir, replace.then_some(&*old)));
    if result.is_err() {
        let _ = fs::remove_dir_all(&tmp);
        if let Some(c) = created {
            let _ = fs::remove_dir_all(c);
        }
    }
    result
}

/// Creates folder `tmp` with `files`.
fn fill(tmp: &Path, files: &[(PathBuf, Vec<u8>)]) -> io::Result<()> {
    fs::create_dir(tmp)?;
    for (rel, bytes) in files {
        let path = tmp.join(rel);
        fs::create_dir_all(parent_of(&path))?;
        create(&path, bytes)?;
    }
    Ok(())
}

/// Renames `tmp` to `dir`; with `old`, the existing `dir` is first moved to `old`, then removed
/// (and moved back if the rename fails).
fn swap_in(tmp: &Path, dir: &Path, old: Option<&Path>) -> io::Result<()> {
    let Some(old) = old else {
        return fs::rename(tmp, dir);
    };
    fs::rename(dir, old)?;
    if let Err(e) = fs::rename(tmp, dir) {
        let _ = fs::rename(old, dir);
        return Err(e);
    }
    fs::remove_dir_all(old)
}
