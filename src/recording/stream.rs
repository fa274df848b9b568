//! A recording file written through rerun's own [`RecordingStream`] and its file sink: the stream's batcher and
//! writer threads encode (LZ4) and write the chunks while the caller goes on, and closing the stream writes the
//! footer (the chunk manifest `rerun rrd verify` checks). The file is written under a temporary name beside its
//! final one and renamed into place once the stream is closed, so a file under the final name is always complete.

use crate::error::HarnessError;
use crate::io::AtomicFile;
use nalgebra::{UnitQuaternion, Vector3};
use rerun::datatypes::Quaternion;
use rerun::{
    AsComponents, EntityPath, RecordingStream, RecordingStreamBuilder, SerializedComponentColumn,
    TimeColumn,
};
use std::path::Path;

/// What logging into a recording can fail with (serialising a column, building a chunk).
pub(crate) type RecError = Box<dyn std::error::Error + Send + Sync>;
pub(crate) type RecResult = Result<(), RecError>;

/// A recording being written.
pub(crate) struct Recording {
    stream: RecordingStream,
    file: AtomicFile,
}

impl Recording {
    /// Opens a recording for the file `path` (its folder created). `recording_id` is fixed by the caller, so two
    /// runs on the same input carry the same content (the bytes differ: chunk and row ids embed the wall clock).
    /// `layout` becomes the recording's default blueprint and `name` its name (the viewer's source list).
    pub(crate) fn create(
        path: &Path,
        recording_id: &str,
        name: &str,
        layout: rerun::blueprint::Blueprint,
    ) -> Result<Self, HarnessError> {
        Self::create_with_viewer(path, recording_id, name, layout, None)
    }

    /// As [`Self::create`], the stream also sent to the viewer at `viewer_url` (a `rerun+http://…/proxy` URL,
    /// checked by the command line) when there is one.
    pub(crate) fn create_with_viewer(
        path: &Path,
        recording_id: &str,
        name: &str,
        layout: rerun::blueprint::Blueprint,
        viewer_url: Option<&str>,
    ) -> Result<Self, HarnessError> {
        let file = AtomicFile::new(path)?;
        // `enabled(true)`: the `RERUN` environment variable may not turn an asked-for output off.
        let builder = RecordingStreamBuilder::new("helistab")
            .recording_id(recording_id)
            .enabled(true)
            .with_default_blueprint(layout);
        let stream = match viewer_url {
            None => builder.save(file.tmp_path()),
            Some(url) => {
                let uri = proxy_uri(url).map_err(|e| write_error(path, &e))?;
                let sink = rerun::sink::FileSink::new(file.tmp_path())
                    .map_err(|e| write_error(path, &e))?;
                builder.set_sinks((sink, rerun::sink::GrpcSink::new(uri)))
            }
        }
        .map_err(|e| write_error(path, &e))?;
        // A fixed recording id leaves the name and properties to be sent (they then embed no wall clock).
        stream
            .send_recording_name(name)
            .map_err(|e| write_error(path, &e))?;
        Ok(Recording { stream, file })
    }

    /// Recording properties (the viewer's selection panel shows them for the recording): named values, as text.
    pub(crate) fn properties(&self, name: &str, values: &[(&'static str, String)]) -> RecResult {
        let any = values
            .iter()
            .fold(rerun::AnyValues::default(), |any, (k, v)| {
                any.with_component::<rerun::components::Text>(*k, [v.as_str()])
            });
        Ok(self.stream.send_property(name, &any)?)
    }

    /// Temporal columns on `entity`, one row per entry of the time columns.
    pub(crate) fn send_columns(
        &self,
        entity: impl Into<EntityPath>,
        indexes: impl IntoIterator<Item = TimeColumn>,
        columns: impl IntoIterator<Item = SerializedComponentColumn>,
    ) -> RecResult {
        Ok(self.stream.send_columns(entity, indexes, columns)?)
    }

    /// Static components on `entity` (on every timeline).
    pub(crate) fn log_static(
        &self,
        entity: impl Into<EntityPath>,
        components: &dyn AsComponents,
    ) -> RecResult {
        Ok(self.stream.log_static(entity, components)?)
    }

    /// The final name of the file.
    pub(crate) fn path(&self) -> &Path {
        self.file.target()
    }

    /// Closes the stream (its footer written) and renames the file into place, whether or not the logging
    /// (`logged`) succeeded: what was logged is kept, and `logged`'s error reported. When the file itself could not
    /// be written, nothing is renamed into place and an earlier file of that name is left as it was.
    pub(crate) fn close(self, logged: RecResult) -> Result<(), HarnessError> {
        let Recording { stream, file } = self;
        let path = file.target().to_path_buf();
        let flushed = stream.flush_blocking();
        // The last handle: dropping it ends the batcher and the file writer, which writes the footer.
        drop(stream);
        flushed.map_err(|e| write_error(&path, &e))?;
        file.commit()?;
        logged.map_err(|e| write_error(&path, &*e))
    }
}

pub(crate) fn write_error(path: &Path, e: &dyn std::fmt::Display) -> HarnessError {
    HarnessError::Write {
        file: path.to_path_buf(),
        message: e.to_string(),
    }
}

pub(crate) fn f32x3(v: &Vector3<f64>) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

pub(crate) fn quat(q: &UnitQuaternion<f64>) -> Quaternion {
    let c = q.coords;
    Quaternion::from_xyzw([c.x as f32, c.y as f32, c.z as f32, c.w as f32])
}

/// A time in integer nanoseconds.
pub(crate) fn nanos(t: f64) -> i64 {
    (t * 1e9).round() as i64
}

/// A viewer's URL (`rerun+http://127.0.0.1:9876/proxy`) as the proxy endpoint a stream connects to.
pub(crate) fn proxy_uri(url: &str) -> Result<rerun::external::re_uri::ProxyUri, String> {
    match url.parse::<rerun::external::re_uri::RedapUri>() {
        Ok(rerun::external::re_uri::RedapUri::Proxy(uri)) => Ok(uri),
        Ok(_) => Err(format!(
            "{url:?} is not a viewer's proxy URL (rerun+http://HOST:PORT/proxy)"
        )),
        Err(e) => Err(format!("{url:?}: {e}")),
    }
}
