//! The app: persisted [`Settings`] apart from runtime state, one `show` that draws every
//! panel (used by eframe and by the egui_kittest tests alike).

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use crossbeam_channel::{Receiver, bounded};
use eframe::egui;
use stbn_core::{Ranks, ScalarMask, VectorMask};

use crate::generation::{Generation, LiveStatus};
use crate::jobs::Jobs;
use crate::live::Live;
use crate::panels;
use crate::settings::Settings;
use crate::vectors::Vectors;
use crate::view::Plane;

/// A mask being shown.
pub(crate) struct Shown {
    /// Where it came from (file path or "generated …").
    pub name: String,
    /// Its values in [0, 1).
    pub mask: Arc<ScalarMask>,
    /// Ranks, when it was generated here (saved exactly).
    pub ranks: Option<Ranks>,
    /// Changes whenever the mask does, so cached images refresh.
    pub id: u64,
}

/// The inspector: persisted settings plus runtime state.
pub struct Inspector {
    /// What persists between runs.
    pub settings: Settings,
    pub(crate) shown: Option<Shown>,
    /// A second mask compared with the first (A/B), and its analyses.
    pub(crate) b: Option<Shown>,
    pub(crate) b_jobs: Jobs,
    pub(crate) loading_b: Option<(PathBuf, Receiver<Result<Loaded, String>>)>,
    /// The open dialog opens B, not A.
    pub(crate) open_as_b: bool,
    /// Axes asked for before a mask was open (applied to the next mask that has them).
    pub(crate) plane_requested: Option<[usize; 2]>,
    pub(crate) plane: Plane,
    pub(crate) jobs: Jobs,
    pub(crate) generation: Option<Generation>,
    pub(crate) live: Live,
    pub(crate) error: Option<String>,
    pub(crate) notice: Option<String>,
    pub(crate) open_dialog: Option<String>,
    pub(crate) loading: Option<(PathBuf, Receiver<Result<Loaded, String>>)>,
    /// The scenes player, once a scene is loaded, and whether it plays.
    pub(crate) player: Option<crate::scene_player::ScenePlayer>,
    pub(crate) playing: bool,
    pub(crate) play_pending: bool,
    /// The vector mask shown as A, when it has several components.
    pub(crate) vectors: Option<Vectors>,
    pub(crate) vector_texture: Option<((u64, Plane), egui::TextureHandle)>,
    pub(crate) saving: Option<Receiver<Result<String, String>>>,
    pub(crate) start_pending: bool,
    pub(crate) slice_texture: Option<(SliceKey, egui::TextureHandle)>,
    pub(crate) slice_texture_b: Option<(SliceKey, egui::TextureHandle)>,
    /// DFT images by plane, mask id and slot (0 = A, 1 = B).
    pub(crate) dft_textures: Vec<([usize; 2], u64, u8, egui::TextureHandle)>,
    next_id: u64,
}

/// Everything the slice image depends on.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SliceKey {
    pub source: u64,
    pub plane: Plane,
    pub points: Option<u32>,
    pub tile: bool,
}

/// Time the UI spends per frame applying worker messages.
const DRAIN_BUDGET: Duration = Duration::from_millis(3);

impl Inspector {
    /// An inspector with `settings` and nothing open.
    pub fn new(settings: Settings) -> Self {
        Self {
            settings,
            shown: None,
            b: None,
            b_jobs: Jobs::default(),
            loading_b: None,
            open_as_b: false,
            plane_requested: None,
            plane: Plane::default_for(&[1, 1]),
            jobs: Jobs::default(),
            generation: None,
            live: Live::default(),
            error: None,
            notice: None,
            open_dialog: None,
            loading: None,
            player: None,
            playing: false,
            play_pending: false,
            vectors: None,
            vector_texture: None,
            saving: None,
            start_pending: false,
            slice_texture: None,
            slice_texture_b: None,
            dft_textures: Vec::new(),
            next_id: 1,
        }
    }

    /// Starts loading `path` (any layout stbn-io reads) on a worker thread.
    pub fn open(&mut self, path: &Path) {
        self.loading = Some((path.to_path_buf(), load(path)));
        self.error = None;
    }

    /// Starts loading `path` as B, compared side by side with the mask shown (A).
    pub fn open_b(&mut self, path: &Path) {
        self.loading_b = Some((path.to_path_buf(), load(path)));
        self.error = None;
    }

    /// Closes B.
    pub fn close_b(&mut self) {
        self.b = None;
        self.b_jobs.set_mask(None);
        self.slice_texture_b = None;
    }

    /// Axis sizes of B, if one is open.
    pub fn b_dims(&self) -> Option<&[usize]> {
        self.b.as_ref().map(|s| s.mask.dims())
    }

    /// Loads and plays the player's scene at the next frame.
    pub fn play_scene_soon(&mut self) {
        self.play_pending = true;
    }

    /// Starts the generator set up in the settings at the next frame.
    pub fn start_generation_soon(&mut self) {
        self.start_pending = true;
    }

    /// Starts the generator set up in the settings; a bad setting becomes the error shown.
    pub(crate) fn start_generation(&mut self, ctx: &egui::Context) {
        match crate::generation::configure(&self.settings.generator) {
            Ok(job) => {
                self.error = None;
                self.generation = Some(Generation::start(job, Self::repaint(ctx)));
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// Axis sizes of the mask shown, if any.
    pub fn mask_dims(&self) -> Option<&[usize]> {
        self.shown.as_ref().map(|s| s.mask.dims())
    }

    /// The last error message, if any.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Whether a mask is being loaded.
    pub fn is_loading(&self) -> bool {
        self.loading.is_some()
    }

    /// State of the live generation, if one was started.
    pub fn live_status(&self) -> Option<&LiveStatus> {
        self.generation.as_ref().map(|g| &g.status)
    }

    /// How long the last cancel took to stop the worker.
    pub fn cancel_latency(&self) -> Option<Duration> {
        self.generation.as_ref().and_then(|g| g.cancel_latency)
    }

    /// Shows the plane of axes `axes` (checked against each mask's axis count when drawn).
    pub fn set_plane_axes(&mut self, axes: [usize; 2]) {
        self.plane.axes = axes;
        self.plane_requested = Some(axes);
    }

    /// Index of the shown plane along every axis.
    pub fn slice_indices(&self) -> &[usize] {
        &self.plane.fixed
    }

    /// Analyses still running (of A and B).
    pub fn jobs_running(&self) -> usize {
        self.jobs.running() + self.b_jobs.running()
    }

    /// Whether a mask (A or B) is being loaded.
    pub fn is_loading_any(&self) -> bool {
        self.loading.is_some() || self.loading_b.is_some()
    }

    /// Live refreshes started during generations, and the cells ranked in the last one.
    pub fn live_refreshes(&self) -> (u64, usize) {
        (self.live.refreshes, self.live.ranked.0)
    }

    /// Shows channel `c` of the vector mask open (the views analyse it from now on).
    pub(crate) fn show_channel(&mut self, c: usize) {
        let Some(v) = self.vectors.as_mut() else {
            return;
        };
        v.channel = c;
        let mask = v.mask.channel(c);
        let name = self
            .shown
            .as_ref()
            .map(|s| s.name.clone())
            .unwrap_or_default();
        self.show_mask(name, mask, None);
    }

    /// Brings the tile of `pane` to the front of its tab group.
    pub fn show_pane(&mut self, pane: crate::Pane) {
        self.settings
            .layout
            .make_active(|_, t| matches!(t, egui_tiles::Tile::Pane(p) if *p == pane));
    }

    /// Loads the player's scene (its settings) and plays it.
    pub fn play_scene(&mut self, ctx: &egui::Context) {
        let s = &self.settings.player;
        let Some(scene) = stbn_scenes::SceneName::ALL
            .into_iter()
            .find(|x| x.name() == s.scene)
        else {
            self.error = Some(format!("unknown scene '{}'", s.scene));
            return;
        };
        let noises = s
            .noises
            .iter()
            .filter_map(|n| n.parse().ok().map(stbn_scenes::Noise::Kind))
            .collect();
        self.player = Some(crate::scene_player::ScenePlayer::start(
            scene,
            noises,
            s.size,
            Self::repaint(ctx),
        ));
        self.playing = true;
        self.show_pane(crate::Pane::Scenes);
    }

    /// Whether the scenes player's worker has a request out.
    pub fn player_busy(&self) -> bool {
        self.player.as_ref().is_some_and(|p| !p.idle())
    }

    /// Frames the scenes player has rendered (none before a scene is loaded).
    pub fn player_frames(&self) -> Option<u64> {
        self.player.as_ref().map(|p| p.frames())
    }

    /// The channel of the vector mask the views show (none for a scalar mask).
    pub fn vector_channel(&self) -> Option<usize> {
        self.vectors.as_ref().map(|v| v.channel)
    }

    /// Components of the vector mask open as A (none for a scalar mask).
    pub fn vector_channels(&self) -> Option<usize> {
        self.vectors.as_ref().map(|v| v.mask.channels())
    }

    pub(crate) fn show_mask(&mut self, name: String, mask: ScalarMask, ranks: Option<Ranks>) {
        if let Some(axes) = self.plane_requested
            && axes.iter().all(|&a| a < mask.dims().len())
        {
            self.plane.axes = axes;
            self.plane_requested = None;
        }
        self.plane.fit(mask.dims());
        let mask = Arc::new(mask);
        self.jobs.set_mask(Some(mask.clone()));
        self.shown = Some(Shown {
            name,
            mask,
            ranks,
            id: self.fresh_id(),
        });
    }

    pub(crate) fn fresh_id(&mut self) -> u64 {
        self.next_id += 1;
        self.next_id
    }

    /// A callback that wakes the UI from another thread.
    pub(crate) fn repaint(ctx: &egui::Context) -> Arc<dyn Fn() + Send + Sync> {
        let ctx = ctx.clone();
        Arc::new(move || ctx.request_repaint())
    }

    /// Applies what the workers finished; never blocks.
    fn poll(&mut self, ctx: &egui::Context) {
        if let Some((path, rx)) = &self.loading {
            if let Ok(r) = rx.try_recv() {
                let path = path.clone();
                self.loading = None;
                match r {
                    Ok((mask, vectors)) => {
                        self.settings.remember(path.clone());
                        self.show_mask(path.display().to_string(), mask, None);
                        self.vectors = vectors.map(|v| Vectors::new(v, Self::repaint(ctx)));
                    }
                    Err(e) => self.error = Some(format!("cannot open {}: {e}", path.display())),
                }
            } else {
                ctx.request_repaint_after(Duration::from_millis(30));
            }
        }
        if let Some((path, rx)) = &self.loading_b
            && let Ok(r) = rx.try_recv()
        {
            let path = path.clone();
            self.loading_b = None;
            match r {
                Ok((mask, _)) => {
                    let mask = Arc::new(mask);
                    self.b_jobs.set_mask(Some(mask.clone()));
                    self.b = Some(Shown {
                        name: path.display().to_string(),
                        mask,
                        ranks: None,
                        id: self.fresh_id(),
                    });
                }
                Err(e) => self.error = Some(format!("cannot open {}: {e}", path.display())),
            }
        }
        if let Some(r) = self.saving.as_ref().and_then(|rx| rx.try_recv().ok()) {
            self.saving = None;
            match r {
                Ok(msg) => self.notice = Some(msg),
                Err(e) => self.error = Some(e),
            }
        }
        if let Some(g) = &mut self.generation {
            g.drain(DRAIN_BUDGET);
            if g.status == LiveStatus::Running {
                ctx.request_repaint_after(Duration::from_millis(100));
            }
            if Live::follows(Some(g)) {
                self.live.update(g, self.settings.live_view);
            }
            if let Some((mask, ranks)) = g.result.take() {
                let name = format!("generated {}", self.settings.generator.kind.label());
                self.vectors = None;
                self.show_mask(name, mask, ranks);
            }
        }
        self.jobs.poll();
        self.b_jobs.poll();
        self.live.jobs.poll();
        if std::mem::take(&mut self.start_pending) {
            self.start_generation(ctx);
        }
        if std::mem::take(&mut self.play_pending) {
            self.play_scene(ctx);
        }
        let dropped = ctx.input(|i| i.raw.dropped_files.first().map(|f| f.path().to_path_buf()));
        if let Some(p) = dropped {
            self.open(&p);
        }
    }

    /// Draws the whole UI into `ui` (the window's root).
    pub fn show(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        self.poll(&ctx);
        panels::menu::show(self, ui);
        if self.settings.panels.generate {
            panels::generate::show(self, ui);
        }
        egui::CentralPanel::default().show(ui, |ui| crate::dashboard::show(self, ui));
        panels::open_dialog::show(self, &ctx);
    }
}

/// A loaded mask: the scalar the views analyse (channel 0 of a vector mask) and the
/// vectors, if it has several components.
pub(crate) type Loaded = (ScalarMask, Option<VectorMask>);

/// Loads `path` on a worker thread (every format stbn-io reads, vectors included).
fn load(path: &Path) -> Receiver<Result<Loaded, String>> {
    let (tx, rx) = bounded(1);
    let p = path.to_path_buf();
    std::thread::spawn(move || {
        let r = stbn_io::load_all(&p, &stbn_io::LoadOptions::default())
            .map_err(|e| e.to_string())
            .and_then(|m| {
                if m.channels > 1 {
                    let v = m.to_vectors().map_err(|e| e.to_string())?;
                    Ok((v.channel(0), Some(v)))
                } else {
                    Ok((m.to_scalar(), None))
                }
            });
        let _ = tx.send(r);
    });
    rx
}

impl eframe::App for Inspector {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, eframe::APP_KEY, &self.settings);
    }
}
