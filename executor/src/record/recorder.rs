//! Records a run as MCAP that opens in Foxglove as a 3D scene (see `record/mod.rs` for the
//! channel list): the MCAP sink of the run's channels.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::error::{Error, RecordError, Result};
use crate::facts::FactSet;
use crate::observer::{MovementRecord, RunObserver, RunStart};
use crate::pending_file::PendingFile;
use crate::record::channels::{ChannelSink, RunChannels, nanos, run_channels};
use crate::report::{ActionReport, PerturbationReport, Replan, RunReport};
use crate::snapshot::Snapshot;

/// The MCAP file a run is written into.
struct McapSink {
    /// The MCAP file being written, renamed onto its target by `finish`.
    file: PendingFile,
    writer: Option<mcap::Writer<BufWriter<File>>>,
    channels: BTreeMap<&'static str, u16>,
    sequence: u32,
    /// The first write error; later events are dropped and `finish` reports it.
    error: Option<RecordError>,
}

impl std::fmt::Debug for McapSink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("McapSink")
            .field("path", &self.file.target())
            .field("error", &self.error)
            .finish()
    }
}

impl ChannelSink for McapSink {
    fn publish(&mut self, topic: &'static str, time: f64, message: &Value) {
        if self.error.is_some() {
            return;
        }
        let (Some(writer), Some(&channel_id)) = (self.writer.as_mut(), self.channels.get(topic))
        else {
            return;
        };
        self.sequence += 1;
        let header = mcap::records::MessageHeader {
            channel_id,
            sequence: self.sequence,
            log_time: nanos(time),
            publish_time: nanos(time),
        };
        let result = serde_json::to_vec(message).map_err(RecordError::from).and_then(|data| {
            writer.write_to_known_channel(&header, &data).map_err(RecordError::from)
        });
        if let Err(e) = result {
            self.error = Some(e);
        }
    }

    fn attach(&mut self, time: f64, name: &str, media_type: &str, data: &[u8]) {
        if self.error.is_some() {
            return;
        }
        let Some(writer) = self.writer.as_mut() else { return };
        let attachment = mcap::Attachment {
            log_time: nanos(time),
            create_time: nanos(time),
            name: name.to_string(),
            media_type: media_type.to_string(),
            data: std::borrow::Cow::Borrowed(data),
        };
        if let Err(e) = writer.attach(&attachment) {
            self.error = Some(e.into());
        }
    }
}

/// A run recorder: create it, pass it to the run as an observer, then [`RunRecorder::finish`].
#[derive(Debug)]
pub struct RunRecorder {
    channels: RunChannels<McapSink>,
    /// Control cycles recorded.
    steps: usize,
}

impl RunRecorder {
    /// Creates the file and declares every channel.
    pub fn create(path: &Path) -> Result<Self> {
        let err = |e: RecordError| Error::Record { path: path.to_path_buf(), source: e };
        let pending = PendingFile::new(path);
        let file = File::create(pending.path())
            .map_err(|source| Error::Write { path: path.to_path_buf(), source })?;
        let mut writer = mcap::WriteOptions::new()
            .compression(Some(mcap::Compression::Zstd))
            .profile("")
            .create(BufWriter::new(file))
            .map_err(|e| err(e.into()))?;
        let mut channels = BTreeMap::new();
        for def in run_channels() {
            let data = serde_json::to_vec(&def.schema).map_err(|e| err(e.into()))?;
            let schema_id = writer
                .add_schema(def.schema_name, "jsonschema", &data)
                .map_err(|e| err(e.into()))?;
            let id = writer
                .add_channel(schema_id, def.topic, "json", &BTreeMap::new())
                .map_err(|e| err(e.into()))?;
            channels.insert(def.topic, id);
        }
        let sink =
            McapSink { file: pending, writer: Some(writer), channels, sequence: 0, error: None };
        Ok(Self { channels: RunChannels::new(sink), steps: 0 })
    }

    /// The control cycles recorded so far: 0 when the run never moved (a run stopped before
    /// its first cycle, whose recording should not replace an earlier one).
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Writes the summary, closes the file and puts it in place; reports the first error met
    /// while recording (then no file replaces what was at the path).
    pub fn finish(self) -> Result<PathBuf> {
        let mut sink = self.channels.into_sink();
        let path = sink.file.target().to_path_buf();
        let writer = sink.writer.take();
        if let Some(e) = sink.error.take() {
            return Err(Error::Record { path, source: e });
        }
        if let Some(mut w) = writer {
            w.finish().map_err(|e| Error::Record { path: path.clone(), source: e.into() })?;
            let file = w
                .into_inner()
                .into_inner()
                .map_err(|e| Error::Write { path: path.clone(), source: e.into_error() })?;
            // On the disk before the rename, so a crash never leaves an empty file in place.
            file.sync_all().map_err(|source| Error::Write { path: path.clone(), source })?;
        }
        sink.file.commit()
    }
}

/// Every event goes to the run's channels, which write it into the file.
impl RunObserver for RunRecorder {
    fn started(&mut self, start: &RunStart<'_>) {
        self.channels.started(start);
    }
    fn step(&mut self, world: &Snapshot, action: usize, movement: Option<&MovementRecord>) {
        self.steps += 1;
        self.channels.step(world, action, movement);
    }
    fn facts_changed(&mut self, time: f64, facts: &FactSet) {
        self.channels.facts_changed(time, facts);
    }
    fn action_started(&mut self, time: f64, index: usize, name: &str) {
        self.channels.action_started(time, index, name);
    }
    fn action_ended(&mut self, report: &ActionReport) {
        self.channels.action_ended(report);
    }
    fn replanned(&mut self, replan: &Replan) {
        self.channels.replanned(replan);
    }
    fn perturbed(&mut self, perturbation: &PerturbationReport) {
        self.channels.perturbed(perturbation);
    }
    fn finished(&mut self, report: &RunReport) {
        self.channels.finished(report);
    }
}
