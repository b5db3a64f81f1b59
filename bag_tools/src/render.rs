//! `bag render`: the trial drawn for people who would rather look than read — an
//! animated GIF of the arena (areas in their floor grey, objects, robots coloured
//! by role with their heading) and a strip of frames as one PNG.

use std::fmt::Write as _;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use controller::Behaviour;
use msgs::atomic_file::{persist, remove_temporaries, temporary_beside, write_atomically};
use msgs::geometry_msgs::Quaternion;
use resvg::{tiny_skia, usvg};
use simulation::arena::{ARENA_LENGTH, ARENA_WIDTH, Area, LIGHTS};
use simulation::body::{OBJECT_RADIUS, ROBOT_RADIUS};
use simulation::trial::{TRIAL_METADATA, TrialMetadata};

use super::decode::AnyMessage;
use super::error::BagToolError;
use super::info::{open, scan_intact};
use report::figures::font;

/// How to draw.
#[derive(Debug, Clone)]
pub struct RenderOptions {
    /// Output path without extension: writes `<stem>.gif` and `<stem>-strip.png`.
    pub stem: PathBuf,
    /// One GIF frame every this many recorded ticks.
    pub every: usize,
    /// Playback speed: simulated seconds per second of GIF.
    pub speed: f64,
    /// Frames in the strip (evenly spaced from the first state to the last).
    pub strip_frames: usize,
    /// Pixels per metre.
    pub scale: f64,
}

impl RenderOptions {
    /// Defaults for `bag`: beside the bag, a frame per 0.5 s at 4× speed, 6 strip
    /// frames, 60 px/m.
    pub fn beside(bag: &Path) -> RenderOptions {
        RenderOptions {
            stem: bag.with_extension(""),
            every: 5,
            speed: 4.0,
            strip_frames: 6,
            scale: 60.0,
        }
    }
}

/// What `bag render` wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RenderOutput {
    /// The animation.
    pub gif: PathBuf,
    /// The frame strip.
    pub strip: PathBuf,
    /// Frames in the animation.
    pub frames: usize,
}

/// One recorded state: robots and objects at one log time.
#[derive(Debug, Clone, Default)]
struct Snapshot {
    time_ns: u64,
    robots: Vec<(f64, f64, f64)>,
    objects: Vec<(f64, f64)>,
    deliveries: u32,
}

/// Most pixels per metre (`--scale`): a frame of the 2 m × 6 m arena is then about
/// 1 000 × 3 000 px, 12 MB as RGBA, and the strip of 6 frames 72 MB; a GIF frame
/// cannot exceed 65 535 px a side. `--scale 100000` (600 000 px tall) aborted on its
/// allocation and left a 0-byte GIF.
pub const MAX_SCALE: f64 = 500.0;

/// Draws the trial of the bag at `path`.
pub fn render(path: &Path, options: &RenderOptions) -> Result<RenderOutput, BagToolError> {
    if options.every == 0
        || options.strip_frames == 0
        || !(options.speed.is_finite() && options.speed > 0.0)
        || !(options.scale.is_finite() && (10.0..=MAX_SCALE).contains(&options.scale))
    {
        return Err(BagToolError::Usage(format!(
            "--every and --strip-frames must be at least 1, --speed positive, --scale from 10 to {MAX_SCALE} pixels per metre (a frame of the arena is then up to {} × {} px)",
            (ARENA_WIDTH * MAX_SCALE) as u32,
            (ARENA_LENGTH * MAX_SCALE) as u32
        )));
    }
    let reader = open(path)?;
    let not_a_bag = |source| BagToolError::NotABag {
        path: path.to_owned(),
        source,
    };
    let scan = scan_intact(path, &reader)?;
    let roles: Vec<Behaviour> = scan
        .metadata_named(TRIAL_METADATA)
        .and_then(|e| TrialMetadata::from_entries(e).ok())
        .map(|m| m.roles)
        .unwrap_or_default();
    let snapshots = snapshots(&reader).map_err(not_a_bag)?;
    if snapshots.is_empty() {
        return Err(BagToolError::Render(format!(
            "{} has no /tf messages: nothing to draw",
            path.display()
        )));
    }
    let font = font::load().map_err(|e| BagToolError::Render(e.to_string()))?;
    let frames: Vec<&Snapshot> = snapshots
        .iter()
        .enumerate()
        .filter(|(i, _)| i % options.every == 0 || *i == snapshots.len() - 1)
        .map(|(_, s)| s)
        .collect();
    let gif = with_suffix(&options.stem, ".gif");
    let strip = with_suffix(&options.stem, "-strip.png");
    for path in [&gif, &strip] {
        // What a killed render left of these two.
        remove_temporaries(path)
            .map_err(|e| BagToolError::Render(format!("{}: {e}", path.display())))?;
    }
    write_gif(&gif, &frames, &roles, options, font, &snapshots)?;
    let picks: Vec<&Snapshot> = (0..options.strip_frames)
        .map(|k| {
            let last = snapshots.len() - 1;
            let at = if options.strip_frames == 1 {
                last
            } else {
                k * last / (options.strip_frames - 1)
            };
            &snapshots[at]
        })
        .collect();
    let svg = svg_of(&picks, &roles, options.scale);
    let pixmap = rasterise(&svg, font)?;
    let png = pixmap
        .encode_png()
        .map_err(|e| BagToolError::Render(format!("{}: {e}", strip.display())))?;
    write_atomically(&strip, &png)
        .map_err(|e| BagToolError::Render(format!("{}: {e}", strip.display())))?;
    Ok(RenderOutput {
        gif,
        strip,
        frames: frames.len(),
    })
}

fn with_suffix(stem: &Path, suffix: &str) -> PathBuf {
    let mut name = stem.as_os_str().to_owned();
    name.push(suffix);
    PathBuf::from(name)
}

/// Every state of the trial: a snapshot per `/tf` message, with the objects and
/// deliveries last seen at that log time.
fn snapshots(reader: &msgs::bag::BagReader) -> Result<Vec<Snapshot>, msgs::bag::BagError> {
    let (messages, _) = reader.recover_messages()?;
    let mut out: Vec<Snapshot> = Vec::new();
    let mut objects = Vec::new();
    let mut deliveries = 0;
    for message in &messages {
        let topic = message.topic();
        let Ok(decoded) = AnyMessage::decode(message.schema_name(), message.cdr()) else {
            continue;
        };
        match decoded {
            AnyMessage::TFMessage(tf) if topic.ends_with("/tf") => {
                let robots = tf
                    .transforms
                    .iter()
                    .map(|t| {
                        let p = &t.transform.translation;
                        (p.x, p.y, yaw(&t.transform.rotation))
                    })
                    .collect();
                // A state's objects follow its /tf: patched in below.
                out.push(Snapshot {
                    time_ns: message.log_time(),
                    robots,
                    objects: objects.clone(),
                    deliveries,
                });
            }
            AnyMessage::PoseArray(poses) if topic.ends_with("/objects") => {
                objects = poses
                    .poses
                    .iter()
                    .map(|p| (p.position.x, p.position.y))
                    .collect();
                if let Some(last) = out.last_mut().filter(|s| s.time_ns == message.log_time()) {
                    last.objects.clone_from(&objects);
                }
            }
            AnyMessage::EpisodeStatus(status) if topic.ends_with("/episode/status") => {
                deliveries = status.deliveries;
                if let Some(last) = out.last_mut().filter(|s| s.time_ns == message.log_time()) {
                    last.deliveries = deliveries;
                }
            }
            _ => {}
        }
    }
    // The final state is published twice (running, then finished): keep one.
    out.dedup_by(|b, a| a.time_ns == b.time_ns);
    Ok(out)
}

fn yaw(q: &Quaternion) -> f64 {
    2.0 * q.z.atan2(q.w)
}

fn role_colour(role: Option<&Behaviour>) -> &'static str {
    match role {
        Some(Behaviour::Generalist) => "#1f77b4",
        Some(Behaviour::Dropper) => "#e377c2",
        Some(Behaviour::Collector) => "#ff7f0e",
        None => "#7f7f7f",
    }
}

const MARGIN: f64 = 6.0;
const HEADER: f64 = 30.0;

/// An SVG with one panel per snapshot, side by side.
fn svg_of(snapshots: &[&Snapshot], roles: &[Behaviour], scale: f64) -> String {
    let panel_w = ARENA_WIDTH * scale + 2.0 * MARGIN;
    let panel_h = ARENA_LENGTH * scale + 2.0 * MARGIN + HEADER;
    let width = panel_w * snapshots.len() as f64;
    let mut svg = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{panel_h:.0}" font-family="sans-serif"><rect width="100%" height="100%" fill="white"/>"#
    );
    for (k, snapshot) in snapshots.iter().enumerate() {
        let x0 = k as f64 * panel_w + MARGIN;
        let y0 = HEADER + MARGIN;
        let px = |x: f64| x0 + x * scale;
        let py = |y: f64| y0 + (ARENA_LENGTH - y) * scale;
        let _ = write!(
            svg,
            r#"<text x="{:.1}" y="13" font-size="11" text-anchor="middle">t = {:.1} s</text><text x="{:.1}" y="26" font-size="11" text-anchor="middle">{} delivered</text>"#,
            x0 + ARENA_WIDTH * scale / 2.0,
            snapshot.time_ns as f64 * 1e-9,
            x0 + ARENA_WIDTH * scale / 2.0,
            snapshot.deliveries
        );
        for area in Area::ALL {
            let (a, b) = area.y_range();
            let grey = (area.floor_grey() * 255.0).round() as u8;
            let _ = write!(
                svg,
                r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="rgb({grey},{grey},{grey})"/><text x="{:.1}" y="{:.1}" font-size="9" fill="{}">{}</text>"#,
                px(0.0),
                py(b),
                ARENA_WIDTH * scale,
                (b - a) * scale,
                px(0.05),
                py(b) + 10.0,
                if grey > 140 { "#555" } else { "#ddd" },
                area.name()
            );
        }
        let _ = write!(
            svg,
            r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#664d33" stroke-width="2"/>"##,
            px(0.0),
            py(ARENA_LENGTH),
            ARENA_WIDTH * scale,
            ARENA_LENGTH * scale
        );
        for light in &LIGHTS {
            let _ = write!(
                svg,
                r##"<circle cx="{:.1}" cy="{:.1}" r="3" fill="#ffe600" stroke="#997f00"/>"##,
                px(light.x),
                py(light.y)
            );
        }
        for &(x, y) in &snapshot.objects {
            let _ = write!(
                svg,
                r##"<circle cx="{:.1}" cy="{:.1}" r="{:.1}" fill="#2e7d32"/>"##,
                px(x),
                py(y),
                OBJECT_RADIUS * scale
            );
        }
        for (i, &(x, y, heading)) in snapshot.robots.iter().enumerate() {
            let r = ROBOT_RADIUS * scale;
            let (hx, hy) = (px(x) + r * heading.cos(), py(y) - r * heading.sin());
            let _ = write!(
                svg,
                r#"<circle cx="{:.1}" cy="{:.1}" r="{r:.1}" fill="{}" stroke="black" stroke-width="1"/><line x1="{:.1}" y1="{:.1}" x2="{hx:.1}" y2="{hy:.1}" stroke="black" stroke-width="1.5"/>"#,
                px(x),
                py(y),
                role_colour(roles.get(i)),
                px(x),
                py(y)
            );
        }
    }
    svg.push_str("</svg>");
    svg
}

fn rasterise(svg: &str, font: &font::Font) -> Result<tiny_skia::Pixmap, BagToolError> {
    let mut options = usvg::Options::default();
    let fonts = options.fontdb_mut();
    fonts.load_font_data(font.bytes.to_vec());
    fonts.set_sans_serif_family(font.family.clone());
    let tree =
        usvg::Tree::from_str(svg, &options).map_err(|e| BagToolError::Render(e.to_string()))?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| BagToolError::Render(format!("cannot allocate a {size:?} image")))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    Ok(pixmap)
}

fn write_gif(
    path: &Path,
    frames: &[&Snapshot],
    roles: &[Behaviour],
    options: &RenderOptions,
    font: &font::Font,
    all: &[Snapshot],
) -> Result<(), BagToolError> {
    let io = |e: std::io::Error| BagToolError::Render(format!("{}: {e}", path.display()));
    let gif_error =
        |e: gif::EncodingError| BagToolError::Render(format!("{}: {e}", path.display()));
    // Written beside `path` and renamed over it when whole: a kill or a full disk
    // leaves the earlier GIF, if any, and a temporary the next render sweeps.
    let file = BufWriter::new(temporary_beside(path).map_err(io)?);
    let tick_s = match all {
        [a, b, ..] => (b.time_ns - a.time_ns) as f64 * 1e-9,
        _ => 0.1,
    };
    let delay = ((options.every as f64 * tick_s / options.speed) * 100.0)
        .round()
        .clamp(2.0, 6000.0) as u16;
    let mut encoder = None;
    let mut file = Some(file);
    for snapshot in frames {
        let pixmap = rasterise(&svg_of(&[snapshot], roles, options.scale), font)?;
        let (w, h) = (pixmap.width() as u16, pixmap.height() as u16);
        if encoder.is_none() {
            let Some(f) = file.take() else { break };
            let mut e = gif::Encoder::new(f, w, h, &[]).map_err(gif_error)?;
            e.set_repeat(gif::Repeat::Infinite).map_err(gif_error)?;
            encoder = Some(e);
        }
        let mut rgba = pixmap.take();
        let mut frame = gif::Frame::from_rgba_speed(w, h, &mut rgba, 10);
        frame.delay = delay;
        if let Some(e) = encoder.as_mut() {
            e.write_frame(&frame).map_err(gif_error)?;
        }
    }
    let Some(encoder) = encoder else {
        return Ok(());
    };
    let file = encoder
        .into_inner()
        .map_err(gif_error)?
        .into_inner()
        .map_err(|e| io(e.into_error()))?;
    persist(file, path).map_err(io)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scale_past_the_maximum_is_refused_before_anything_is_read_or_written() {
        let tmp = tempfile::tempdir().unwrap();
        let bag = tmp.path().join("absent.mcap");
        for scale in [100_000.0, 501.0, 9.0, f64::INFINITY] {
            let options = RenderOptions {
                scale,
                ..RenderOptions::beside(&bag)
            };
            let error = render(&bag, &options).unwrap_err();
            assert!(
                error
                    .to_string()
                    .contains("--scale from 10 to 500 pixels per metre (a frame of the arena is then up to 1000 × 3000 px)"),
                "{scale}: {error}"
            );
        }
        assert!(std::fs::read_dir(tmp.path()).unwrap().next().is_none());
    }
}
