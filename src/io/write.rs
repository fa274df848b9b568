//! Writing outputs atomically: every output is written to a temporary file beside its final name and renamed into
//! place only when complete, so a reader (or a later run) never sees half a file, and when a write fails the
//! earlier file under that name is left as it was.

use crate::error::HarnessError;
use std::io::Write;
use std::path::{Path, PathBuf};

/// `create_dir_all`, with a plain message when a part of the path is a file (the OS says "File exists").
pub fn create_folder(dir: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| match dir.ancestors().find(|a| a.is_file()) {
        Some(file) => std::io::Error::other(format!("{} is a file, not a folder", file.display())),
        None => e,
    })
}

pub(crate) fn write_error(path: &Path, e: impl std::fmt::Display) -> HarnessError {
    HarnessError::Write {
        file: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// An output being written: a temporary file in the target's folder (removed if this is dropped unfinished), and
/// the name it takes when [`AtomicFile::commit`] renames it into place.
#[derive(Debug)]
pub struct AtomicFile {
    tmp: tempfile::TempPath,
    target: PathBuf,
}

impl AtomicFile {
    /// A new empty temporary file for `target` (its folder created).
    pub fn new(target: &Path) -> Result<Self, HarnessError> {
        let dir = match target.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        create_folder(dir).map_err(|e| write_error(target, e))?;
        let name = target
            .file_name()
            .map_or_else(|| "output".into(), |n| n.to_string_lossy().into_owned());
        let prefix = format!(".{name}.");
        let mut builder = tempfile::Builder::new();
        builder.prefix(&prefix).suffix(".tmp");
        // An output is an ordinary file (rw for all, less the umask), not the private file a temporary one is.
        #[cfg(unix)]
        builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
        let tmp = builder
            .tempfile_in(dir)
            .map_err(|e| write_error(target, e))?
            .into_temp_path();
        Ok(AtomicFile {
            tmp,
            target: target.to_path_buf(),
        })
    }

    /// Where the content is written until [`Self::commit`].
    pub fn tmp_path(&self) -> &Path {
        &self.tmp
    }

    /// The final name.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Renames the complete file into place, replacing an earlier one in a single step.
    pub fn commit(self) -> Result<(), HarnessError> {
        let AtomicFile { tmp, target } = self;
        tmp.persist(&target)
            .map_err(|e| write_error(&target, e.error))
    }
}

/// Writes `bytes` to `path` through a temporary file and a rename, so a reader never sees half a file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), HarnessError> {
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// Writes what `write` streams to `path` through a temporary file and a rename (as [`write_atomic`]); when `write`
/// or the rename fails, the earlier file at `path` is intact and the temporary file is removed.
pub fn write_atomic_with(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), HarnessError> {
    let file = AtomicFile::new(path)?;
    let streamed = (|| {
        let mut out = std::io::BufWriter::new(std::fs::File::create(file.tmp_path())?);
        write(&mut out)?;
        out.flush()
    })();
    streamed.map_err(|e| write_error(path, e))?;
    file.commit()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Files in `dir` other than `keep`.
    fn others(dir: &Path, keep: &str) -> Vec<String> {
        std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n != keep)
            .collect()
    }

    #[test]
    fn a_stream_that_fails_leaves_the_earlier_file_and_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("timeseries.csv");
        std::fs::write(&path, "earlier").unwrap();
        let err = write_atomic_with(&path, |w| {
            w.write_all(b"half a row,")?;
            Err(std::io::Error::other("disk full"))
        })
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("timeseries.csv") && err.contains("disk full"),
            "{err}"
        );
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "earlier");
        assert!(others(dir.path(), "timeseries.csv").is_empty());
    }

    #[test]
    fn a_rename_that_fails_leaves_the_earlier_file() {
        // The target is a non-empty folder: the content is written, the rename onto it is refused.
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("summary.json");
        std::fs::create_dir(&path).unwrap();
        std::fs::write(path.join("earlier"), "earlier").unwrap();
        assert!(write_atomic(&path, b"{}").is_err());
        assert_eq!(
            std::fs::read_to_string(path.join("earlier")).unwrap(),
            "earlier"
        );
        assert!(others(dir.path(), "summary.json").is_empty());
    }

    #[test]
    fn a_write_replaces_the_earlier_file_whole() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("long.csv");
        std::fs::write(&path, "earlier").unwrap();
        let lines = 100_000;
        write_atomic_with(&path, |w| (0..lines).try_for_each(|k| writeln!(w, "{k}"))).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text
            .lines()
            .map(|l| l.parse::<usize>().unwrap())
            .eq(0..lines));
        assert!(others(dir.path(), "long.csv").is_empty());
    }

    /// An output has the permissions of any file the process creates (not a temporary file's owner-only ones).
    #[cfg(unix)]
    #[test]
    fn an_output_has_an_ordinary_files_permissions() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        std::fs::write(dir.path().join("plain"), "x").unwrap();
        write_atomic(&dir.path().join("atomic"), b"x").unwrap();
        assert_eq!(
            format!("{:o}", mode(&dir.path().join("atomic"))),
            format!("{:o}", mode(&dir.path().join("plain")))
        );
    }
}
