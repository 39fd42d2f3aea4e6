//! The one error type of the `skills` crate. Every variant names where the problem is (file and
//! record, CSV line, demonstration and sample) and what was expected.

use std::path::PathBuf;

/// Everything that can go wrong reading demonstrations, learning, saving or loading a skill.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },

    /// The file is not a readable MCAP file (bad magic, truncated, corrupt record or chunk).
    #[error("{}: not a valid MCAP file: {reason}", path.display())]
    Mcap {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },

    /// The mcap crate cannot read or write the file (bad magic, truncated, corrupt record or
    /// chunk, CRC mismatch).
    #[error("{}: not a valid MCAP file", path.display())]
    McapFormat {
        /// The file (or the demonstration's origin when writing).
        path: PathBuf,
        /// The mcap crate's error.
        #[source]
        source: mcap::McapError,
    },

    /// The mcap crate cannot read a record of the file (a chunk whose compressed data is
    /// corrupt, a CRC mismatch inside it, a record that does not parse).
    #[error(
        "{}: not a valid MCAP file: record {index} (opcode 0x{opcode:02x}) at byte {offset}",
        path.display()
    )]
    McapRecord {
        /// The file.
        path: PathBuf,
        /// The record's index among the file's top-level records, from 0.
        index: usize,
        /// The record's opcode (0x06 a chunk).
        opcode: u8,
        /// The record's byte offset in the file.
        offset: u64,
        /// The mcap crate's error.
        #[source]
        source: mcap::McapError,
    },

    /// A valid MCAP file compressed with a compression this build does not read (zstd and
    /// uncompressed only: LZ4 would add a second C library to the build).
    #[error(
        "{}: the chunk at byte {offset} is compressed with `{compression}`, which this build does not read (zstd or none; re-save the file with zstd, as `mcap compress --compression zstd` does)",
        path.display()
    )]
    McapUnsupported {
        /// The file.
        path: PathBuf,
        /// The compression named by the chunk.
        compression: String,
        /// The chunk's byte offset.
        offset: u64,
    },

    /// A file holds bytes that are not UTF-8 (a CSV demonstration).
    #[error("{}:{}:{}: not UTF-8 text (byte {})", path.display(), .at.line, .at.column, .at.offset)]
    NotUtf8 {
        /// The file.
        path: PathBuf,
        /// Where the first invalid byte is.
        at: located_text::NotUtf8,
    },

    /// A JSON value in an MCAP demonstration (a message or a metadata field) does not parse.
    #[error("{}: {what} is not valid JSON", path.display())]
    McapJson {
        /// The file.
        path: PathBuf,
        /// Which value (`message 3 on channel /gripper`, `metadata field objects`).
        what: String,
        /// serde_json's error.
        #[source]
        source: serde_json::Error,
    },

    /// A size field of an MCAP record exceeds what the file holds (or may expand to): the file
    /// is corrupt, and is refused before anything is allocated by that size.
    #[error(
        "{}: not a valid MCAP file: record {index} (opcode 0x{opcode:02x}) at byte {offset}: {field} {value} exceeds {limit}",
        path.display()
    )]
    McapRecordSize {
        /// The file.
        path: PathBuf,
        /// The record's index among the file's top-level records, from 0.
        index: usize,
        /// The record's opcode.
        opcode: u8,
        /// The record's byte offset in the file.
        offset: u64,
        /// The size field (`record length`, `chunk uncompressed_size`).
        field: &'static str,
        /// Its value.
        value: u64,
        /// The most it may be here.
        limit: u64,
    },

    /// One message of an MCAP demonstration is wrong (bad JSON, wrong fields, misaligned time).
    #[error("{}: message {index} on channel `{channel}`: {reason}", path.display())]
    McapMessage {
        /// The file.
        path: PathBuf,
        /// The channel's topic.
        channel: String,
        /// The message's index on its channel, from 0.
        index: usize,
        /// What is wrong.
        reason: String,
    },

    /// A channel (or the metadata record) a demonstration needs is absent from the MCAP file.
    #[error("{}: missing {what}", path.display())]
    McapMissing {
        /// The file.
        path: PathBuf,
        /// The channel or metadata record.
        what: String,
    },

    /// A CSV demonstration has a malformed header or row.
    #[error("{}:{line}: {reason}", path.display())]
    Csv {
        /// The file.
        path: PathBuf,
        /// The line, from 1.
        line: usize,
        /// What is wrong.
        reason: String,
    },

    /// A demonstration has fewer than two samples.
    #[error("demonstration {origin}: {count} sample(s); at least 2 are needed")]
    TooFewSamples {
        /// The demonstration's origin (its file or name).
        origin: String,
        /// Its samples.
        count: usize,
    },

    /// A sample holds a NaN or infinite value, a negative time or a time before its predecessor.
    #[error("demonstration {origin}: sample {index}: {reason}")]
    InvalidSample {
        /// The demonstration's origin (its file or name).
        origin: String,
        /// The sample's index, from 0.
        index: usize,
        /// What is wrong.
        reason: String,
    },

    /// An object (the skill's reference object, or one named in the first sample) is absent.
    #[error("demonstration {origin}: sample {index} has no position for object `{object}`")]
    MissingObject {
        /// The demonstration's origin (its file or name).
        origin: String,
        /// The sample's index, from 0.
        index: usize,
        /// The object.
        object: String,
    },

    /// A high-level state the skill is conditioned on is absent from a sample.
    #[error("demonstration {origin}: sample {index} has no value for high-level state `{state}`")]
    MissingState {
        /// The demonstration's origin (its file or name).
        origin: String,
        /// The sample's index, from 0.
        index: usize,
        /// The state.
        state: String,
    },

    /// A parameter of a [`SkillConfig`](crate::SkillConfig) or rollout is out of range.
    #[error("invalid configuration: {reason}")]
    Config {
        /// What is wrong.
        reason: String,
    },

    /// Learning was given no demonstrations.
    #[error("no demonstrations to learn from")]
    NoDemonstrations,

    /// A [`crate::stop::Stop`] was requested (Ctrl-C): the learning or evaluation ended early and
    /// produced nothing.
    #[error("stopped before the work was done")]
    Stopped,

    /// A rollout or evaluation asks for an effect the skill has no demonstration of.
    #[error("the skill has no demonstration of `{effect}` (it knows {})", known.join(", "))]
    UnknownEffect {
        /// The effect asked for.
        effect: String,
        /// The effects the skill was demonstrated with.
        known: Vec<String>,
    },

    /// Learning needs a reference object, none is given and the demonstrations record none.
    #[error("the demonstrations record no object; nothing to learn a relation to")]
    NoReferenceObject,

    /// No reference object is given and the demonstrations record several.
    #[error("the demonstrations record several objects ({}); name the reference one", objects.join(", "))]
    AmbiguousReference {
        /// The objects recorded, sorted.
        objects: Vec<String>,
    },

    /// A parameter (of a skill, an evaluation or a rollout) is outside its documented range.
    #[error("invalid configuration: `{parameter}` = {value}, expected {expected}")]
    OutOfRange {
        /// The parameter's name as the config struct spells it.
        parameter: &'static str,
        /// The value given, as written.
        value: String,
        /// The range it must lie in.
        expected: String,
    },

    /// A skill file cannot be parsed or is inconsistent.
    #[error("{}: {reason}", path.display())]
    SkillFile {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },

    /// A skill file is not valid JSON of the skill file's shape.
    #[error("{}: {what}", path.display())]
    SkillFileJson {
        /// The file.
        path: PathBuf,
        /// What was expected (`a skill file (format and format_version)`, `the skill's fields`).
        what: &'static str,
        /// serde_json's error, with line and column.
        #[source]
        source: serde_json::Error,
    },

    /// A skill file's configuration is out of range.
    #[error("{}: the skill's `config` is invalid", path.display())]
    SkillFileConfig {
        /// The file.
        path: PathBuf,
        /// What is wrong in it.
        #[source]
        source: Box<Error>,
    },

    /// A skill file parses, but a value in it is out of range: the file was edited or corrupted.
    #[error("{}: `{field}` = {value}, expected {expected}", path.display())]
    SkillFileValue {
        /// The skill file.
        path: PathBuf,
        /// Where the value is (`demos[1].path_length`).
        field: String,
        /// The value found.
        value: String,
        /// What it must be.
        expected: &'static str,
    },

    /// A skill file was written in another format version.
    #[error("{}: skill file format version {found}, this build reads version {expected}", path.display())]
    SkillVersion {
        /// The file.
        path: PathBuf,
        /// The file's version.
        found: u32,
        /// The version this build reads.
        expected: u32,
    },

    /// A value could not be serialised to JSON (a skill file or an MCAP message); nothing was
    /// written.
    #[error("cannot serialise {what} to JSON: {source}")]
    Serialise {
        /// What was being serialised (`skill file`, `message on /gripper`, ...).
        what: String,
        /// serde_json's reason.
        #[source]
        source: serde_json::Error,
    },

    /// A skill's recorded demonstration hashes do not match the demonstrations it is checked
    /// against.
    #[error(
        "skill was learned from demonstrations {expected:?}, but the given ones hash to {found:?}"
    )]
    DemoHashMismatch {
        /// The hashes the skill records, sorted.
        expected: Vec<String>,
        /// The hashes of the given demonstrations, sorted.
        found: Vec<String>,
    },

    /// The vector field could not be fitted to a demonstration's end-effector path.
    #[error("demonstration {origin}: fitting the vector field failed: {reason}")]
    FieldFit {
        /// The demonstration's origin (its file or name).
        origin: String,
        /// What is wrong.
        reason: String,
    },

    /// A diffeomorphism fit was given fewer than two distinct points (zero spread).
    #[error(
        "diffeomorphism fit: {distinct} distinct point(s) among {points}; at least 2 are needed"
    )]
    DiffeomorphismTooFewPoints {
        /// The points given.
        points: usize,
        /// How many of them are distinct.
        distinct: usize,
    },

    /// A point or time stamp given to a diffeomorphism fit is NaN or infinite.
    #[error("diffeomorphism fit: {what} {index} is not finite")]
    DiffeomorphismNotFinite {
        /// `point` or `time`.
        what: &'static str,
        /// Its index, from 0.
        index: usize,
    },

    /// The time stamps given to a diffeomorphism fit do not match its points or go backwards.
    #[error("diffeomorphism fit: time stamp {index}: {reason}")]
    DiffeomorphismTimes {
        /// The time stamp's index, from 0.
        index: usize,
        /// What is wrong.
        reason: String,
    },

    /// The demonstration starts at its goal, so the straight-line source has zero length.
    #[error("diffeomorphism fit: the demonstration ({points} points) starts at its goal")]
    DiffeomorphismStartAtGoal {
        /// The points given.
        points: usize,
    },

    /// A parameter of a diffeomorphism fit or field rollout is out of range.
    #[error("diffeomorphism: `{name}` = {value}, expected {expected}")]
    DiffeomorphismParameter {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
}
