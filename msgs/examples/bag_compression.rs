//! What a bag's compression costs and saves: rewrites every message of an
//! uncompressed bag through the mcap writer `BagWriter` uses (same profile, chunking
//! and single-threaded compression) at another compression, level or chunk size, so
//! that levels can be held against each other on the same messages (BENCHMARKS.md,
//! "Trial bags"). Time it, or count its instructions with callgrind, against the
//! same command with `none`.
//!
//! ```sh
//! foraging-episode --genome G --robots 8 --seconds 60 --bag in.mcap --compression none
//! cargo run --release -p msgs --example bag_compression -- in.mcap out.mcap zstd 3 1048576
//! ```

use std::collections::HashMap;
use std::fs::File;
use std::io::BufWriter;
use std::process::ExitCode;

const USAGE: &str =
    "usage: bag_compression IN.mcap OUT.mcap none|lz4|zstd LEVEL CHUNK_BYTES [nocrc]
  LEVEL 0 is the compressor's default (LZ4's fast mode, zstd's 3); nocrc skips the
  chunk, data-section and summary CRCs (readers then check none).";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(bytes) => {
            println!("{bytes}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("bag_compression: {e}\n{USAGE}");
            ExitCode::from(2)
        }
    }
}

/// Rewrites the bag as asked; returns the new file's size in bytes.
fn run(args: &[String]) -> Result<u64, String> {
    let [input, output, compression, level, chunk, rest @ ..] = args else {
        return Err("expected 5 or 6 arguments".into());
    };
    let compression = match compression.as_str() {
        "none" => None,
        "lz4" => Some(mcap::Compression::Lz4),
        "zstd" => Some(mcap::Compression::Zstd),
        other => return Err(format!("unknown compression {other:?}")),
    };
    let level: u32 = level.parse().map_err(|e| format!("LEVEL {level:?}: {e}"))?;
    let chunk: u64 = chunk
        .parse()
        .map_err(|e| format!("CHUNK_BYTES {chunk:?}: {e}"))?;
    let crcs = match rest {
        [] => true,
        [flag] if flag == "nocrc" => false,
        _ => return Err(format!("unexpected arguments {rest:?}")),
    };
    let data = std::fs::read(input).map_err(|e| format!("{input}: {e}"))?;
    let file = File::create(output).map_err(|e| format!("{output}: {e}"))?;
    let mut writer = mcap::WriteOptions::new()
        .profile(msgs::bag::PROFILE)
        .compression(compression)
        .compression_level(level)
        .chunk_size(Some(chunk))
        .compression_threads(0)
        .calculate_chunk_crcs(crcs)
        .calculate_data_section_crc(crcs)
        .calculate_summary_section_crc(crcs)
        .create(BufWriter::new(file))
        .map_err(|e| e.to_string())?;
    let mut channels: HashMap<u16, u16> = HashMap::new();
    let stream = mcap::MessageStream::new(&data).map_err(|e| format!("{input}: {e}"))?;
    for message in stream {
        let message = message.map_err(|e| format!("{input}: {e}"))?;
        let channel = &message.channel;
        let id = match channels.get(&channel.id) {
            Some(&id) => id,
            None => {
                let schema = match &channel.schema {
                    Some(s) => writer.add_schema(&s.name, &s.encoding, &s.data),
                    None => Ok(0),
                }
                .map_err(|e| e.to_string())?;
                let id = writer
                    .add_channel(
                        schema,
                        &channel.topic,
                        &channel.message_encoding,
                        &channel.metadata,
                    )
                    .map_err(|e| e.to_string())?;
                channels.insert(channel.id, id);
                id
            }
        };
        let header = mcap::records::MessageHeader {
            channel_id: id,
            sequence: message.sequence,
            log_time: message.log_time,
            publish_time: message.publish_time,
        };
        writer
            .write_to_known_channel(&header, &message.data)
            .map_err(|e| e.to_string())?;
    }
    writer.finish().map_err(|e| e.to_string())?;
    drop(writer);
    std::fs::metadata(output)
        .map(|m| m.len())
        .map_err(|e| format!("{output}: {e}"))
}
