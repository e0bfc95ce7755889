//! Rerun output (the only module that uses `rerun`): recordings of simulations, loci and modes.
//!
//! Sinks are opened before any work so an unreachable viewer fails first; a recording always
//! ends with a bounded flush and a disconnect, so `.rrd` files get their footer and nothing hangs.

use std::path::PathBuf;
use std::time::Duration;

use rerun::{RecordingStream, RecordingStreamBuilder};

use crate::eigen::{C64, Label};
use crate::error::Error;
use crate::model::paper::Airframe as Geometry;
use crate::observe::Observer;
use crate::scenario::Scenario;
use crate::simulate::{Prepared, SimReport};
use nalgebra::DVector;

/// `--connect` without a URL.
pub const DEFAULT_URL: &str = "rerun+http://127.0.0.1:9876/proxy";
/// Default deformation exaggeration of the 3-D aircraft (plunge, pitch and bending alike).
pub const DEFAULT_EXAGGERATION: f64 = 5.0;
/// 3-D frames per simulated second.
pub const AIRCRAFT_FPS: f64 = 50.0;
/// How long a flush may wait for a viewer; after one timeout the recording is abandoned (no
/// further flush, no disconnect, which could wait forever on a viewer that accepts and never
/// answers).
pub const FLUSH_TIMEOUT: Duration = Duration::from_secs(10);
/// How long the start-up probe waits for a viewer to accept data.
pub const CONNECT_TIMEOUT: Duration = Duration::from_secs(5);

/// Where a recording goes.
#[derive(Debug, Clone, PartialEq)]
pub enum RerunSink {
    Spawn,
    Connect(String),
    Save(PathBuf),
    Stdout,
}

fn rr_err(context: &str, e: impl std::fmt::Display) -> Error {
    Error::Output(format!("rerun: {context}: {e}"))
}

/// An open recording; `finish` completes it.
pub struct Recording {
    rec: RecordingStream,
    /// (temporary file, final path) for `--save`: moved into place when complete, removed
    /// (on drop) on any error path.
    save: Option<(tempfile::TempPath, PathBuf)>,
    sink: RerunSink,
    /// A flush timed out: the viewer is not answering.
    dead: bool,
}

impl Recording {
    pub fn open(
        sink: &RerunSink,
        recording_name: &str,
        blueprint: rerun::blueprint::Blueprint,
    ) -> Result<Self, Error> {
        let b = RecordingStreamBuilder::new("flexfly").with_blueprint(blueprint);
        let mut save = None;
        let rec = match sink {
            RerunSink::Spawn => {
                // A spawned viewer listens on 0.0.0.0 unless told otherwise: keep it on loopback.
                let opts = rerun::SpawnOptions {
                    extra_args: vec!["--bind".into(), "127.0.0.1".into()],
                    ..Default::default()
                };
                b.spawn_opts(&opts)
                    .map_err(|e| rr_err("cannot spawn a viewer (is `rerun` on PATH?)", e))?
            }
            RerunSink::Connect(url) => b
                .connect_grpc_opts(url.clone())
                .map_err(|e| rr_err(&format!("cannot connect to {url}"), e))?,
            RerunSink::Save(path) => {
                // An unpredictable name created with O_EXCL beside the target (no planted
                // symlink is followed); deleted unless the recording completes.
                let tmp = crate::io::temp_beside(path, ".rrd.partial")?.into_temp_path();
                let rec = b
                    .save(&tmp)
                    .map_err(|e| rr_err(&format!("cannot write {}", path.display()), e))?;
                save = Some((tmp, path.clone()));
                rec
            }
            RerunSink::Stdout => b
                .stdout()
                .map_err(|e| rr_err("cannot write to stdout", e))?,
        };
        rec.send_recording_name(recording_name)
            .map_err(|e| rr_err("recording name", e))?;
        let r = Recording {
            rec,
            save,
            sink: sink.clone(),
            dead: false,
        };
        if matches!(sink, RerunSink::Connect(_) | RerunSink::Spawn) {
            // Probe: with nothing listening, data would only buffer; fail before any work.
            if let Err(e) = r.rec.flush_with_timeout(CONNECT_TIMEOUT) {
                let err = r.unreachable(e);
                r.abandon();
                return Err(err);
            }
        }
        Ok(r)
    }

    /// Drops the stream without a disconnect or a blocking drop (the SDK threads end with the
    /// process); a `--save` temporary is removed.
    fn abandon(self) {
        std::mem::forget(self.rec);
    }

    /// A bounded flush between chunks; a timeout marks the recording dead.
    fn flush_bounded(&mut self) -> Result<(), Error> {
        if self.dead {
            return Err(self.unreachable("an earlier flush timed out"));
        }
        self.rec.flush_with_timeout(FLUSH_TIMEOUT).map_err(|e| {
            self.dead = true;
            self.unreachable(e)
        })
    }

    fn unreachable(&self, e: impl std::fmt::Display) -> Error {
        match &self.sink {
            RerunSink::Connect(url) => rr_err(
                &format!(
                    "no viewer accepted data at {url} (start one with `rerun`, or save the recording to an .rrd file instead)"
                ),
                e,
            ),
            // rerun's file writer reports only that it stopped, not the OS error.
            RerunSink::Save(path) => rr_err(
                &format!(
                    "cannot write the recording {} (rerun's file writer stopped: disk full or I/O error)",
                    path.display()
                ),
                e,
            ),
            _ => rr_err("the viewer did not accept data", e),
        }
    }

    pub fn stream(&self) -> &RecordingStream {
        &self.rec
    }

    /// A simulation event on `/events` at `t` [s] on `sim_time`.
    fn log_event(&self, t: f64, warn: bool, msg: &str) -> Result<(), Error> {
        self.rec.set_duration_secs("sim_time", t);
        self.rec
            .log(
                "events",
                &rerun::TextLog::new(msg).with_level(rerun::TextLogLevel::from(if warn {
                    "WARN"
                } else {
                    "INFO"
                })),
            )
            .map_err(|e| rr_err("log", e))
    }

    /// Completes a simulation's recording: the detection verdict as its last event (a warning
    /// for flutter or divergence), then [`finish`](Self::finish).
    fn finish_run(self, report: Option<&SimReport>) -> Result<(), Error> {
        if let Some(r) = report {
            let d = &r.detection;
            let msg = if d.verdict == crate::detect::Verdict::Unexcited {
                "verdict: none (the response is zero: nothing excites the aircraft)".to_string()
            } else {
                format!(
                    "verdict: {} (sigma = {:+.4} 1/s, omega = {:.3} rad/s{})",
                    d.verdict.name(),
                    d.growth_rate,
                    d.frequency,
                    d.onset_time
                        .map_or(String::new(), |t| format!(", onset t = {t:.3} s"))
                )
            };
            let warn = matches!(
                d.verdict,
                crate::detect::Verdict::Flutter | crate::detect::Verdict::Divergence
            );
            self.log_event(r.t_end_s, warn, &msg)?;
        }
        self.finish()
    }

    /// Flushes (bounded), disconnects (writes the .rrd footer) and, only when that succeeded,
    /// moves a saved file into place: a failed recording never replaces an existing one.
    pub fn finish(self) -> Result<(), Error> {
        let flushed = if self.dead {
            Err(self.unreachable("an earlier flush timed out"))
        } else {
            self.rec
                .flush_with_timeout(FLUSH_TIMEOUT)
                .map_err(|e| self.unreachable(e))
        };
        if let Err(e) = flushed {
            self.abandon();
            return Err(e);
        }
        // A viewer that accepts and never answers can hold a disconnect forever: bound it.
        let (done_tx, done_rx) = std::sync::mpsc::channel();
        let rec = self.rec.clone();
        std::thread::spawn(move || {
            rec.disconnect();
            let _ = done_tx.send(());
        });
        if done_rx.recv_timeout(FLUSH_TIMEOUT).is_err() {
            let e = self.unreachable(format!(
                "the disconnect did not complete within {} s",
                FLUSH_TIMEOUT.as_secs()
            ));
            self.abandon();
            return Err(e);
        }
        if let Some((tmp, path)) = self.save {
            crate::io::persist(tmp, &path)?;
        }
        Ok(())
    }
}

fn label_color(l: Label) -> [u8; 3] {
    match l {
        Label::Pitch => [214, 39, 40],
        Label::Bending => [31, 119, 180],
        Label::Altitude => [127, 127, 127],
        Label::FlightPath => [90, 90, 90],
    }
}

const STRIP_COLORS: [[u8; 3]; 4] = [
    [170, 170, 170],
    [31, 119, 180],
    [31, 119, 180],
    [255, 127, 14],
];

/// Logs the airframe pose: plunge w/l (down) and pitch theta, exaggerated, at the current time.
/// The rigid-body pose of the airframe: plunge (down) and pitch (nose up), exaggerated.
fn pose(geo: &Geometry, state: &[f64; 7], ex: f64) -> ([f32; 3], rerun::RotationAxisAngle) {
    let z = -(state[0] * geo.l * ex) as f32;
    let theta = (state[2] * ex) as f32;
    // Nose-up pitch is a rotation about -y (y points left).
    (
        [0.0, 0.0, z],
        rerun::RotationAxisAngle::new([0.0, -1.0, 0.0], rerun::Angle::from_radians(theta)),
    )
}

/// The paper aircraft's stabilizer deflection [rad] as a row of the run's state: its surface's
/// deflection channel (in the surface's unit, without a gust's direct part) times the surface's
/// control units per unit. None without a loop on the stabilizer.
fn stabilizer_row(sc: &Scenario, p: &Prepared) -> Option<DVector<f64>> {
    let (lp, open) = sc.plant.control.as_ref()?;
    let s = lp
        .surfaces
        .iter()
        .find(|s| open.controls[s.control].name == "stabilizer")?;
    let ch = p.channels.iter().find(|c| c.name == s.name)?;
    Some(ch.row().0 * s.to_control)
}

/// Airframe frames at times `t_s` from `states`, as one column batch per entity (a row per
/// frame), instead of two `log` calls per frame through the batcher.
fn send_poses(
    rec: &RecordingStream,
    geo: &Geometry,
    t_s: &[f64],
    states: &[[f64; 7]],
    ex: f64,
) -> Result<(), Error> {
    if t_s.is_empty() {
        return Ok(());
    }
    let time = || {
        [rerun::TimeColumn::new_duration_secs(
            "sim_time",
            t_s.iter().copied(),
        )]
    };
    let (tr, rot): (Vec<[f32; 3]>, Vec<rerun::RotationAxisAngle>) =
        states.iter().map(|x| pose(geo, x, ex)).unzip();
    let cols = rerun::Transform3D::update_fields()
        .with_many_translation(tr)
        .with_many_rotation_axis_angle(rot)
        .columns_of_unit_batches()
        .map_err(|e| rr_err("columns", e))?;
    rec.send_columns("aircraft", time(), cols)
        .map_err(|e| rr_err("send_columns", e))?;
    let frames: Vec<Vec<Vec<[f32; 3]>>> = states
        .iter()
        .map(|x| geo.strips(x[1] * ex, x[6] * ex))
        .collect();
    let lengths: Vec<usize> = frames.iter().map(|f| f.len()).collect();
    let cols = rerun::LineStrips3D::update_fields()
        .with_strips(frames.into_iter().flatten())
        .columns(lengths)
        .map_err(|e| rr_err("columns", e))?;
    rec.send_columns("aircraft/airframe", time(), cols)
        .map_err(|e| rr_err("send_columns", e))
}

/// View coordinates, and the airframe's colours and line widths once (static) for all frames.
fn log_static_aircraft(rec: &RecordingStream) -> Result<(), Error> {
    rec.log_static("aircraft", &rerun::ViewCoordinates::RIGHT_HAND_Z_UP())
        .map_err(|e| rr_err("log", e))?;
    rec.log_static(
        "aircraft/airframe",
        &rerun::LineStrips3D::update_fields()
            .with_colors(STRIP_COLORS)
            .with_radii([rerun::Radius::new_ui_points(1.5)]),
    )
    .map_err(|e| rr_err("log", e))
}

/// A chunk of rows (`channels` values each, row-major) as scalar columns on `sim_time`, channel
/// i at the i-th of `paths` (the channels past the paths are not recorded).
fn send_signals(
    r: &RecordingStream,
    paths: impl Iterator<Item = String>,
    t_s: &[f64],
    values: &[f64],
    channels: usize,
) -> Result<(), Error> {
    for (i, path) in paths.enumerate().take(channels) {
        let v: Vec<f64> = (0..t_s.len()).map(|k| values[k * channels + i]).collect();
        r.send_columns(
            path,
            [rerun::TimeColumn::new_duration_secs(
                "sim_time",
                t_s.iter().copied(),
            )],
            rerun::Scalars::new(v)
                .columns_of_unit_batches()
                .map_err(|e| rr_err("columns", e))?,
        )
        .map_err(|e| rr_err("send_columns", e))?;
    }
    Ok(())
}

/// Chunks between bounded flushes: the SDK queues what a sink has not taken yet, so a long run
/// would otherwise hold much of its recording in memory (a 1 h run: ~220 MB without this).
const FLUSH_EVERY_CHUNKS: usize = 32;

/// Records a `validate` run: eigenvalues (large, by label) and the roots ERA identified from the
/// simulated free response (small, black) in the s-plane, and the check table as a document.
pub fn record_validation(
    sink: &RerunSink,
    sc: &Scenario,
    v: &crate::ident::validate::Validation,
    text: &str,
) -> Result<(), Error> {
    use rerun::blueprint::{Blueprint, Horizontal, Spatial2DView, TextDocumentView};
    let bp = Blueprint::new(Horizontal::new([
        Spatial2DView::new("s-plane (Re, Im) [1/s]: eigenvalues vs identified")
            .with_origin("/validation/roots")
            .into(),
        TextDocumentView::new("checks")
            .with_origin("/validation/table")
            .into(),
    ]));
    let rec = Recording::open(sink, &format!("{} — validation", sc.name), bp)?;
    let r = rec.stream();
    let pt = |c: &crate::ident::validate::Complex| [c.re as f32, c.im as f32];
    r.log_static(
        "validation/roots/eigen",
        &rerun::Points2D::new(v.modes.iter().map(|m| pt(&m.eigen)))
            .with_colors(
                v.modes
                    .iter()
                    .map(|m| Label::mode_from_name(&m.label).map_or([127, 127, 127], label_color)),
            )
            .with_labels(
                v.modes
                    .iter()
                    .map(|m| format!("{} eigen {:.4}{:+.4}i", m.label, m.eigen.re, m.eigen.im)),
            )
            .with_radii([rerun::Radius::new_ui_points(7.0)]),
    )
    .map_err(|e| rr_err("log", e))?;
    r.log_static(
        "validation/roots/identified",
        &rerun::Points2D::new(v.modes.iter().map(|m| pt(&m.identified)))
            .with_colors([[0, 0, 0]])
            .with_labels(v.modes.iter().map(|m| {
                format!(
                    "identified, rel. error {:.1e} ({})",
                    m.rel_error,
                    if m.pass { "pass" } else { "FAIL" }
                )
            }))
            .with_radii([rerun::Radius::new_ui_points(3.0)]),
    )
    .map_err(|e| rr_err("log", e))?;
    r.log_static(
        "validation/table",
        &rerun::TextDocument::new(format!("```\n{text}\n```"))
            .with_media_type(rerun::MediaType::markdown()),
    )
    .map_err(|e| rr_err("log", e))?;
    rec.finish()
}

/// The stabilization diagram of `identify`: every pole as (frequency [rad/s], model order),
/// stable ones (within the tolerances of the order below) large and green, the rest small and
/// grey, the physical modes marked above the highest order; and the text report.
pub fn record_identification(
    sink: &RerunSink,
    name: &str,
    id: &crate::ident::modal::Identification,
    text: &str,
) -> Result<(), Error> {
    use rerun::blueprint::{Blueprint, Horizontal, Spatial2DView, TextDocumentView};
    let bp = Blueprint::new(Horizontal::new([
        Spatial2DView::new("stabilization diagram: frequency [rad/s] vs model order")
            .with_origin("/identify/diagram")
            .into(),
        TextDocumentView::new("modes")
            .with_origin("/identify/table")
            .into(),
    ]));
    let rec = Recording::open(sink, &format!("{name} — identification"), bp)?;
    let r = rec.stream();
    for (path, stable, color, radius) in [
        ("identify/diagram/stable", true, [44, 160, 44], 3.0),
        ("identify/diagram/unstable", false, [150, 150, 150], 1.5),
    ] {
        let pts: Vec<[f32; 2]> = id
            .diagram
            .iter()
            .filter(|p| p.stable == stable)
            .map(|p| [p.frequency as f32, p.order as f32])
            .collect();
        r.log_static(
            path,
            &rerun::Points2D::new(pts)
                .with_colors([color])
                .with_radii([rerun::Radius::new_ui_points(radius)]),
        )
        .map_err(|e| rr_err("log", e))?;
    }
    let top = id.diagram.iter().map(|p| p.order).max().unwrap_or(0) as f32 + 2.0;
    r.log_static(
        "identify/diagram/modes",
        &rerun::Points2D::new(id.modes.iter().map(|m| [m.frequency as f32, top]))
            .with_colors([[214, 39, 40]])
            .with_labels(
                id.modes
                    .iter()
                    .map(|m| format!("{:.3} rad/s, zeta {:.4}", m.frequency, m.damping_ratio)),
            )
            .with_radii([rerun::Radius::new_ui_points(6.0)]),
    )
    .map_err(|e| rr_err("log", e))?;
    r.log_static(
        "identify/table",
        &rerun::TextDocument::new(format!("```\n{text}\n```"))
            .with_media_type(rerun::MediaType::markdown()),
    )
    .map_err(|e| rr_err("log", e))?;
    rec.finish()
}

/// A Rerun entity path part from a channel or label name (letters, digits, `_`, `-`).
fn entity_name(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// A fixed palette for the channels and labels of model files (tab10).
const PALETTE: [[u8; 3]; 10] = [
    [31, 119, 180],
    [214, 39, 40],
    [44, 160, 44],
    [255, 127, 14],
    [148, 103, 189],
    [140, 86, 75],
    [227, 119, 194],
    [127, 127, 127],
    [188, 189, 34],
    [23, 190, 207],
];

/// `[geometry]` deformed by the coordinates, exaggerated: p + ex sum_i xi_i shape_i.
struct Deformer {
    geometry: crate::model::GeometryDef,
    ex: f64,
}

impl Deformer {
    fn segments(&self, xi: &[f64]) -> Vec<Vec<[f32; 3]>> {
        let g = &self.geometry;
        let at = |k: usize| -> [f32; 3] {
            let mut p = g.points[k];
            for (i, s) in g.shapes.iter().enumerate() {
                let x = xi.get(i).copied().unwrap_or(0.0) * self.ex;
                if x != 0.0 {
                    for (c, pc) in p.iter_mut().enumerate() {
                        *pc += x * s[(k, c)];
                    }
                }
            }
            [p[0] as f32, p[1] as f32, p[2] as f32]
        };
        let pts: Vec<[f32; 3]> = (0..g.points.len()).map(at).collect();
        g.lines.iter().map(|l| vec![pts[l[0]], pts[l[1]]]).collect()
    }
}

/// What the 3-D view of a run animates: the paper aircraft's airframe (rigid-body pose and
/// bending, a paper extra) or a model's `[geometry]` deformed by its coordinates.
enum Animation {
    Airframe(Geometry),
    Lines(Deformer),
}

/// Records a simulation as it runs: every channel as a time series, the 3-D view at
/// AIRCRAFT_FPS, and the events.
pub struct SimRecorder {
    rec: Recording,
    paths: Vec<String>,
    n: usize,
    ex: f64,
    animation: Option<Animation>,
    next_frame_t: f64,
    frame_t: Vec<f64>,
    /// Coordinates of the airframe frames of the chunk to come (the paper aircraft): w/l, h/l,
    /// theta, their rates, and the stabilizer's deflection [rad].
    frame_x: Vec<[f64; 7]>,
    /// The stabilizer's deflection [rad] as a row of the state, when a loop drives it.
    stabilizer: Option<DVector<f64>>,
    /// Deformed geometry of the frames of the chunk to come (a model's `[geometry]`).
    frames: Vec<Vec<Vec<[f32; 3]>>>,
    chunks: usize,
}

impl SimRecorder {
    pub fn new(
        sink: &RerunSink,
        sc: &Scenario,
        p: &Prepared,
        exaggerate: f64,
    ) -> Result<Self, Error> {
        use crate::model::Aeroelastic;
        let model = &p.model;
        let n = model.n();
        let paths: Vec<String> = p
            .channels
            .iter()
            .map(|c| format!("signals/{}", entity_name(&c.name)))
            .collect();
        let airframe = sc.is_paper();
        let rec = Recording::open(
            sink,
            &sc.name,
            sim_blueprint(p, &paths, exaggerate, airframe, !sc.gusts.is_empty()),
        )?;
        let r = rec.stream();
        for (i, c) in p.channels.iter().enumerate() {
            let name = if c.unit.is_empty() {
                c.name.clone()
            } else {
                format!("{} [{}]", c.name, c.unit)
            };
            r.log_static(
                paths[i].as_str(),
                &rerun::SeriesLines::new()
                    .with_names([name])
                    .with_colors([PALETTE[i % PALETTE.len()]]),
            )
            .map_err(|e| rr_err("log", e))?;
        }
        log_sim_scenario(r, sc, p, exaggerate)?;
        let animation = if airframe {
            log_static_aircraft(r)?;
            Some(Animation::Airframe(Geometry::new(&sc.aircraft)))
        } else {
            model.geometry().cloned().map(|geometry| {
                Animation::Lines(Deformer {
                    geometry,
                    ex: exaggerate,
                })
            })
        };
        if matches!(animation, Some(Animation::Lines(_))) {
            r.log_static("geometry", &rerun::ViewCoordinates::RIGHT_HAND_Z_UP())
                .map_err(|e| rr_err("log", e))?;
            r.log_static(
                "geometry/lines",
                &rerun::LineStrips3D::update_fields()
                    .with_colors([[31, 119, 180]])
                    .with_radii([rerun::Radius::new_ui_points(1.5)]),
            )
            .map_err(|e| rr_err("log", e))?;
        }
        Ok(SimRecorder {
            rec,
            paths,
            n,
            ex: exaggerate,
            animation,
            next_frame_t: 0.0,
            frame_t: Vec::new(),
            frame_x: Vec::new(),
            frames: Vec::new(),
            stabilizer: stabilizer_row(sc, p),
            chunks: 0,
        })
    }

    /// Completes the recording: the verdict as a last event, then flush and footer.
    pub fn finish(self, report: Option<&SimReport>) -> Result<(), Error> {
        self.rec.finish_run(report)
    }
}

/// A run's recording layout: on the left time series of the coordinates and the rates (where
/// the model shows them), the outputs (one view per unit) and the gust (when the run has one)
/// at the entity `paths` of the channels, in two columns when there are more than four views
/// (each tall enough for its axis labels); on the right the 3-D view (the paper's `airframe`
/// or the model's geometry, if any), the events and the scenario.
fn sim_blueprint(
    p: &Prepared,
    paths: &[String],
    exaggerate: f64,
    airframe: bool,
    gusty: bool,
) -> rerun::blueprint::Blueprint {
    use crate::model::Aeroelastic;
    use rerun::blueprint::components::PanelState;
    use rerun::blueprint::{
        Blueprint, BlueprintPanel, Grid, Horizontal, SelectionPanel, Spatial3DView,
        TextDocumentView, TextLogView, TimePanel, Vertical,
    };
    let model = &p.model;
    let views = sim_time_series_views(p, paths, gusty);
    let left: rerun::blueprint::ContainerLike = if views.len() > 4 {
        Grid::new(views).with_grid_columns(2).into()
    } else {
        Vertical::new(views).into()
    };
    let mut right: Vec<rerun::blueprint::ContainerLike> = Vec::new();
    let mut shares = Vec::new();
    if airframe {
        right.push(
            Spatial3DView::new(format!("aircraft (deformation x{exaggerate})"))
                .with_origin("/aircraft")
                .into(),
        );
        shares.push(3.0);
    } else if model.geometry().is_some() {
        right.push(
            Spatial3DView::new(format!("geometry (deformation x{exaggerate})"))
                .with_origin("/geometry")
                .into(),
        );
        shares.push(3.0);
    }
    right.push(TextLogView::new("events").with_origin("/events").into());
    right.push(
        TextDocumentView::new("scenario")
            .with_origin("/scenario")
            .into(),
    );
    shares.extend([1.0, 1.0]);
    // The views get the window: the side panels and the time panel's stream tree start
    // collapsed (the viewer's top-right buttons open them), the timeline stays.
    Blueprint::new(Horizontal::new([
        left,
        Vertical::new(right).with_row_shares(shares).into(),
    ]))
    .with_blueprint_panel(BlueprintPanel::from_state(PanelState::Collapsed))
    .with_selection_panel(SelectionPanel::from_state(PanelState::Collapsed))
    .with_time_panel(
        TimePanel::new()
            .with_state(PanelState::Collapsed)
            .with_timeline("sim_time"),
    )
}

/// The left column of a run's layout: the coordinates and the rates (where the model shows
/// them), the outputs (one view per unit) and the gust if `gusty`, at the channels' entity
/// `paths`.
fn sim_time_series_views(
    p: &Prepared,
    paths: &[String],
    gusty: bool,
) -> Vec<rerun::blueprint::ContainerLike> {
    use crate::model::Aeroelastic;
    use rerun::blueprint::TimeSeriesView;
    let model = &p.model;
    let n = model.n();
    let contents = |r: std::ops::Range<usize>| -> Vec<String> {
        r.map(|i| format!("/{}", paths[i])).collect()
    };
    let first = p.first_output();
    let mut views: Vec<rerun::blueprint::ContainerLike> = Vec::new();
    if first > 0 {
        views.push(
            TimeSeriesView::new("coordinates")
                .with_contents(contents(0..n))
                .into(),
        );
        views.push(
            TimeSeriesView::new("rates [1/s]")
                .with_contents(contents(n..2 * n))
                .into(),
        );
    }
    // Outputs grouped by unit, one view per unit.
    let mut units: Vec<&str> = Vec::new();
    for o in model.outputs() {
        if !units.contains(&o.unit.as_str()) {
            units.push(&o.unit);
        }
    }
    for u in &units {
        let idx: Vec<String> = model
            .outputs()
            .iter()
            .enumerate()
            .filter(|(_, o)| o.unit == *u)
            .map(|(i, _)| format!("/{}", paths[first + i]))
            .collect();
        views.push(
            TimeSeriesView::new(format!("outputs [{u}]"))
                .with_contents(idx)
                .into(),
        );
    }
    if gusty {
        views.push(
            TimeSeriesView::new(format!("gust [{}]", model.units.speed()))
                .with_contents([format!("/{}", paths[paths.len() - 1])])
                .into(),
        );
    }
    views
}

/// The scenario document of a run's recording: the model, the flight and the resolved
/// scenario.
fn log_sim_scenario(
    r: &RecordingStream,
    sc: &Scenario,
    p: &Prepared,
    exaggerate: f64,
) -> Result<(), Error> {
    use crate::model::Aeroelastic;
    let model = &p.model;
    let n = model.n();
    let ratio = model.reference_speed.map_or(String::new(), |vr| {
        format!(" = {:.4} {}", p.speed / vr, model.reference_symbol)
    });
    let what = if sc.is_paper() {
        "The paper aircraft (Weisshaar & Zeiler 1983)".to_string()
    } else {
        format!("Model file `{}`", model.source.display())
    };
    let doc = format!(
        "# {}\n\n{}\n\n{what} ({n} DOF, {} states). V = {:.2} {}{ratio}, rho = {}; deformation exaggeration x{exaggerate}\n\n```toml\n{}\n```\n",
        sc.name,
        sc.description,
        p.sys.states(),
        p.speed,
        model.units.speed(),
        p.density,
        sc.resolved_text()
    );
    r.log_static(
        "scenario",
        &rerun::TextDocument::new(doc).with_media_type(rerun::MediaType::markdown()),
    )
    .map_err(|e| rr_err("log", e))
}

impl Observer for SimRecorder {
    fn chunk(&mut self, t_s: &[f64], values: &[f64], channels: usize) -> Result<(), Error> {
        if t_s.is_empty() {
            return Ok(());
        }
        let r = self.rec.stream();
        send_signals(r, self.paths.iter().cloned(), t_s, values, channels)?;
        if let Some(Animation::Airframe(geo)) = &self.animation {
            send_poses(r, geo, &self.frame_t, &self.frame_x, self.ex)?;
            self.frame_t.clear();
            self.frame_x.clear();
        } else if !self.frame_t.is_empty() {
            let frames = std::mem::take(&mut self.frames);
            let lengths: Vec<usize> = frames.iter().map(|f| f.len()).collect();
            let cols = rerun::LineStrips3D::update_fields()
                .with_strips(frames.into_iter().flatten())
                .columns(lengths)
                .map_err(|e| rr_err("columns", e))?;
            let times = std::mem::take(&mut self.frame_t);
            r.send_columns(
                "geometry/lines",
                [rerun::TimeColumn::new_duration_secs("sim_time", times)],
                cols,
            )
            .map_err(|e| rr_err("send_columns", e))?;
        }
        self.chunks += 1;
        if self.chunks.is_multiple_of(FLUSH_EVERY_CHUNKS) {
            self.rec.flush_bounded()?;
        }
        Ok(())
    }

    fn event(&mut self, t_s: f64, warn: bool, message: &str) -> Result<(), Error> {
        self.rec.log_event(t_s, warn, message)
    }

    /// Keeps the frames at AIRCRAFT_FPS for the next chunk.
    fn state(&mut self, t_s: f64, x: &nalgebra::DVector<f64>) -> Result<(), Error> {
        if t_s + 1e-12 < self.next_frame_t {
            return Ok(());
        }
        match &self.animation {
            None => return Ok(()),
            // The paper aircraft's coordinates w/l, h/l, theta and their rates.
            Some(Animation::Airframe(_)) => {
                let delta = self.stabilizer.as_ref().map_or(0.0, |row| row.dot(x));
                let (n, x) = (self.n, x.as_slice());
                self.frame_x
                    .push([x[0], x[1], x[2], x[n], x[n + 1], x[n + 2], delta]);
            }
            Some(Animation::Lines(d)) => self.frames.push(d.segments(&x.as_slice()[..self.n])),
        }
        self.frame_t.push(t_s);
        self.next_frame_t += 1.0 / AIRCRAFT_FPS;
        Ok(())
    }
    fn wants_state(&self) -> bool {
        self.animation.is_some()
    }
}

/// The `airspeed` timeline value of speed `v`: V / V_ref x 10^4 when the model has a reference
/// speed (as for the paper's V/V_DC), else V x 10^3 (V in the model's units).
fn airspeed_tick(model: &dyn crate::model::Aeroelastic, v: f64) -> i64 {
    match model.reference_speed() {
        Some(r) => (v / r * 1e4).round() as i64,
        None => (v * 1e3).round() as i64,
    }
}

/// Records a root locus on the `airspeed` timeline: the roots at each speed as
/// points in the s-plane coloured by label, and each label's upper root path (static).
pub fn record_locus_general(
    sink: &RerunSink,
    sc: &Scenario,
    model: &dyn crate::model::Aeroelastic,
    pts: &[crate::analysis::general::LocusPoint],
) -> Result<(), Error> {
    use crate::analysis::general::RootKind;
    use rerun::blueprint::{Blueprint, Horizontal, Spatial2DView};
    let bp = Blueprint::new(Horizontal::new([Spatial2DView::new(
        "s-plane (Re, Im) [1/s]",
    )
    .with_origin("/locus")
    .into()]));
    let rec = Recording::open(sink, &format!("{} — root locus", sc.name), bp)?;
    let r = rec.stream();
    let labels = locus_labels(pts);
    let color = |l: &str| PALETTE[labels.iter().position(|x| x == l).unwrap_or(0) % PALETTE.len()];
    let paths = locus_paths(pts, &labels);
    r.log_static(
        "locus/paths",
        &rerun::LineStrips2D::new(paths.iter().map(|p| p.1.clone()))
            .with_colors(paths.iter().map(|p| color(&p.0)))
            .with_labels(paths.iter().map(|p| p.0.clone())),
    )
    .map_err(|e| rr_err("log", e))?;
    let unit = model.units().speed();
    for p in pts {
        r.set_time_sequence("airspeed", airspeed_tick(model, p.speed));
        let shown: Vec<&crate::analysis::general::Root> = p
            .roots
            .iter()
            .filter(|x| x.kind != RootKind::Zero)
            .collect();
        r.log(
            "locus/roots",
            &rerun::Points2D::new(
                shown
                    .iter()
                    .map(|x| [x.lambda.re as f32, x.lambda.im as f32]),
            )
            .with_colors(shown.iter().map(|x| color(&x.label)))
            .with_labels(shown.iter().map(|x| {
                format!(
                    "{} {:.3}{:+.3}i @ V = {:.3} {unit}",
                    x.label, x.lambda.re, x.lambda.im, p.speed
                )
            }))
            .with_radii([rerun::Radius::new_ui_points(5.0)]),
        )
        .map_err(|e| rr_err("log", e))?;
        if !p.uncoupled.is_empty() {
            // The paper aircraft's uncoupled modes, grey as its figures' dashed loci.
            r.log(
                "locus/uncoupled",
                &rerun::Points2D::new(p.uncoupled.iter().map(|(_, z)| [z.re as f32, z.im as f32]))
                    .with_colors([[150u8, 150, 150]])
                    .with_labels(p.uncoupled.iter().map(|(l, _)| format!("{l} (uncoupled)")))
                    .with_radii([rerun::Radius::new_ui_points(3.0)]),
            )
            .map_err(|e| rr_err("log", e))?;
        }
    }
    rec.finish()
}

/// Each root label once, in the order they first appear: the index of a label's colour.
fn locus_labels(pts: &[crate::analysis::general::LocusPoint]) -> Vec<String> {
    let mut labels: Vec<String> = Vec::new();
    for p in pts {
        for x in &p.roots {
            if !labels.contains(&x.label) {
                labels.push(x.label.clone());
            }
        }
    }
    labels
}

/// Each label's upper root path (its mode root of largest Im at each speed), for the labels
/// with at least two such roots.
fn locus_paths(
    pts: &[crate::analysis::general::LocusPoint],
    labels: &[String],
) -> Vec<(String, Vec<[f32; 2]>)> {
    use crate::analysis::general::RootKind;
    labels
        .iter()
        .map(|l| {
            let path = pts
                .iter()
                .filter_map(|p| {
                    p.roots
                        .iter()
                        .filter(|x| &x.label == l && x.kind == RootKind::Mode && x.lambda.im > 0.0)
                        .max_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im))
                })
                .map(|x| [x.lambda.re as f32, x.lambda.im as f32])
                .collect();
            (l.clone(), path)
        })
        .filter(|(_, p): &(String, Vec<[f32; 2]>)| p.len() >= 2)
        .collect()
}

/// Records a model file's eigenvalue table and, with `animate` (a root label), that mode on the
/// `[geometry]` over two periods (timeline `mode_time`): xi(t) = Re(phi e^{i omega t}), the
/// largest coordinate scaled to `ex` x 0.01.
pub fn record_modes_general(
    sink: &RerunSink,
    sc: &Scenario,
    model: &crate::model::matrices::MatrixModel,
    roots: &[crate::analysis::general::Root],
    table: &str,
    animate: Option<&str>,
    ex: f64,
) -> Result<(), Error> {
    use rerun::blueprint::{Blueprint, Horizontal, Spatial3DView, TextDocumentView};
    let bp = Blueprint::new(Horizontal::new([
        Spatial3DView::new("mode shape")
            .with_origin("/geometry")
            .into(),
        TextDocumentView::new("eigenvalues")
            .with_origin("/modes")
            .into(),
    ]));
    let rec = Recording::open(sink, &format!("{} — modes", sc.name), bp)?;
    let r = rec.stream();
    r.log_static(
        "modes",
        &rerun::TextDocument::new(format!("```\n{table}\n```"))
            .with_media_type(rerun::MediaType::markdown()),
    )
    .map_err(|e| rr_err("log", e))?;
    let Some(name) = animate else {
        log_undeformed(r, model, ex)?;
        return rec.finish();
    };
    log_mode_animation(r, model, roots, name, ex)?;
    rec.finish()
}

/// The undeformed airframe beside the table, where the model has one.
fn log_undeformed(
    r: &RecordingStream,
    model: &crate::model::matrices::MatrixModel,
    ex: f64,
) -> Result<(), Error> {
    use crate::model::Aeroelastic;
    if let Some(g) = model.geometry() {
        r.log_static("geometry", &rerun::ViewCoordinates::RIGHT_HAND_Z_UP())
            .map_err(|e| rr_err("log", e))?;
        let d = Deformer {
            geometry: g.clone(),
            ex,
        };
        let xi = vec![0.0; model.dofs().len()];
        r.log_static(
            "geometry/lines",
            &rerun::LineStrips3D::new(d.segments(&xi))
                .with_colors([[214, 39, 40]])
                .with_radii([rerun::Radius::new_ui_points(1.5)]),
        )
        .map_err(|e| rr_err("log", e))?;
    }
    Ok(())
}

/// The root labelled `name` on the model's `[geometry]` over two periods, 120 frames on the
/// `mode_time` timeline; an error where there is no geometry or no such oscillatory root.
fn log_mode_animation(
    r: &RecordingStream,
    model: &crate::model::matrices::MatrixModel,
    roots: &[crate::analysis::general::Root],
    name: &str,
    ex: f64,
) -> Result<(), Error> {
    use crate::model::Aeroelastic;
    let g = model.geometry().ok_or_else(|| Error::Unsupported {
        parameter: "animate",
        reason: format!(
            "the model file {} has no [geometry] to draw",
            model.source.display()
        ),
    })?;
    let root = roots
        .iter()
        .filter(|x| x.label == name && x.lambda.im > 0.0)
        .max_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im))
        .ok_or_else(|| Error::InvalidParameter {
            parameter: "animate",
            expected: format!(
                "the label of an oscillatory root ({})",
                oscillatory_labels(roots).join(", ")
            ),
            found: format!("`{name}`"),
        })?;
    r.log_static("geometry", &rerun::ViewCoordinates::RIGHT_HAND_Z_UP())
        .map_err(|e| rr_err("log", e))?;
    r.log_static(
        "geometry/lines",
        &rerun::LineStrips3D::update_fields()
            .with_colors([[214, 39, 40]])
            .with_radii([rerun::Radius::new_ui_points(1.5)]),
    )
    .map_err(|e| rr_err("log", e))?;
    let d = Deformer {
        geometry: g.clone(),
        ex,
    };
    let omega = root.lambda.im;
    let period = 2.0 * std::f64::consts::PI / omega;
    let frames = 120;
    for i in 0..=frames {
        let t = 2.0 * period * i as f64 / frames as f64;
        let ph = C64::new(0.0, omega * t).exp();
        let xi: Vec<f64> = root.shape.iter().map(|c| (c * ph).re * 0.01).collect();
        r.set_duration_secs("mode_time", t);
        r.log("geometry/lines", &rerun::LineStrips3D::new(d.segments(&xi)))
            .map_err(|e| rr_err("log", e))?;
    }
    Ok(())
}

/// Labels of the oscillatory roots (upper half-plane), once each.
pub fn oscillatory_labels(roots: &[crate::analysis::general::Root]) -> Vec<String> {
    let mut v: Vec<String> = Vec::new();
    for r in roots
        .iter()
        .filter(|r| r.kind == crate::analysis::general::RootKind::Mode && r.lambda.im > 0.0)
    {
        if !v.contains(&r.label) {
            v.push(r.label.clone());
        }
    }
    v
}
