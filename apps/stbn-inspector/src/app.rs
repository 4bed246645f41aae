//! The app: persisted settings apart from runtime state, one `show` that polls the workers,
//! draws every panel and view from a read-only [`ViewCtx`], and applies the [`Action`]s
//! they return (used by eframe and by the egui_kittest tests alike).

use std::path::Path;
use std::time::{Duration, Instant};

use crossbeam_channel::Receiver;
use eframe::egui;
use stbn_core::{Ranks, ScalarMask};

use crate::budget::{FrameStats, Share, Wake, thread_cpu};
use crate::ctx::{Action, ViewCtx};
use crate::generation::Generation;
use crate::live::Live;
use crate::panels::{self, OpenDialog};
use crate::plane::Plane;
use crate::settings::{Settings, Stored};
use crate::slot::{A, B, Slot};
use crate::vectors::Vectors;
use crate::views::Views;

/// Time the UI spends per frame applying worker messages.
const DRAIN_BUDGET: Duration = Duration::from_millis(3);

/// The inspector: persisted settings plus runtime state.
pub struct Inspector {
    /// The app's persisted settings (the views hold their own).
    pub settings: Settings,
    pub(crate) views: Views,
    /// A and B.
    pub(crate) slots: [Slot; 2],
    /// Axes asked for before a mask was open (applied to the next mask that has them).
    plane_requested: Option<[usize; 2]>,
    plane: Plane,
    generation: Option<Generation>,
    live: Live,
    /// The vector mask shown as A, when it has several components.
    vectors: Option<Vectors>,
    error: Option<String>,
    notice: Option<String>,
    open_dialog: Option<OpenDialog>,
    saving: Option<Receiver<Result<String, String>>>,
    start_pending: bool,
    next_id: u64,
    /// Frames and UI CPU of the last generation.
    frames: Option<FrameStats>,
    /// CPU share of the UI thread and the live analyses during a generation.
    live_cost: Share,
}

impl Inspector {
    /// An inspector with `settings` (and the views' defaults) and nothing open.
    pub fn new(settings: Settings) -> Self {
        Self::restore(Stored {
            settings,
            ..Stored::default()
        })
    }

    /// An inspector with everything `stored` remembers and nothing open.
    pub fn restore(stored: Stored) -> Self {
        let mut views = Views::default();
        views.slice.settings = stored.slice;
        views.scenes.settings = stored.player;
        Self {
            settings: stored.settings,
            views,
            slots: Default::default(),
            plane_requested: None,
            plane: Plane::default_for(&[1, 1]),
            generation: None,
            live: Live::default(),
            vectors: None,
            error: None,
            notice: None,
            open_dialog: None,
            saving: None,
            start_pending: false,
            next_id: 1,
            frames: None,
            live_cost: Share::default(),
        }
    }

    /// What persists: the settings and the views' own.
    pub fn stored(&self) -> Stored {
        Stored {
            settings: self.settings.clone(),
            slice: self.views.slice.settings.clone(),
            player: self.views.scenes.settings.clone(),
        }
    }

    /// Starts loading `path` (any layout stbn-io reads) on a worker thread.
    pub fn open(&mut self, path: &Path) {
        self.slots[A].load(path);
        self.error = None;
    }

    /// Starts loading `path` as B, compared side by side with the mask shown (A).
    pub fn open_b(&mut self, path: &Path) {
        self.slots[B].load(path);
        self.error = None;
    }

    /// Closes B.
    pub fn close_b(&mut self) {
        self.slots[B].clear();
    }

    /// Shows an error in the status line.
    pub fn show_error(&mut self, e: String) {
        self.error = Some(e);
    }

    /// Loads and plays the player's scene at the next frame.
    pub fn play_scene_soon(&mut self) {
        self.views.scenes.play_soon = true;
    }

    /// Starts the generator set up in the settings at the next frame.
    pub fn start_generation_soon(&mut self) {
        self.start_pending = true;
    }

    /// Starts the generator set up in the settings; a bad setting becomes the error shown.
    fn start_generation(&mut self, ctx: &egui::Context) {
        match crate::generator::configure(&self.settings.generator) {
            Ok(job) => {
                self.error = None;
                self.live.reset();
                self.live_cost = Share::default();
                self.frames = Some(FrameStats::start());
                self.generation = Some(Generation::start(job, Wake::of(ctx)));
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// Shows the plane of axes `axes` (checked against each mask's axis count when drawn).
    pub fn set_plane_axes(&mut self, axes: [usize; 2]) {
        self.plane.axes = axes;
        self.plane_requested = Some(axes);
    }

    /// Brings the tile of `pane` to the front of its tab group.
    pub fn show_pane(&mut self, pane: crate::Pane) {
        self.settings
            .layout
            .make_active(|_, t| matches!(t, egui_tiles::Tile::Pane(p) if *p == pane));
    }

    /// Shows `mask` as A.
    fn show_mask(&mut self, name: String, mask: ScalarMask, ranks: Option<Ranks>) {
        if let Some(axes) = self.plane_requested
            && axes.iter().all(|&a| a < mask.dims().len())
        {
            self.plane.axes = axes;
            self.plane_requested = None;
        }
        self.plane.fit(mask.dims());
        self.next_id += 1;
        self.slots[A].show(name, mask, ranks, self.next_id);
    }

    /// Applies what the workers finished; never blocks.
    fn poll(&mut self, ctx: &egui::Context) {
        let wake = Wake::of(ctx);
        for slot in [A, B] {
            let Some((path, rx)) = &self.slots[slot].loading else {
                continue;
            };
            let Ok(r) = rx.try_recv() else { continue };
            let path = path.clone();
            self.slots[slot].loading = None;
            match r {
                Ok((mask, vectors)) if slot == A => {
                    self.settings.remember(path.clone());
                    self.show_mask(path.display().to_string(), mask, None);
                    self.vectors = vectors.map(|v| Vectors::new(v, &wake));
                }
                Ok((mask, _)) => {
                    self.next_id += 1;
                    let name = path.display().to_string();
                    self.slots[B].show(name, mask, None, self.next_id);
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
            if g.running() {
                self.live.update(g, self.settings.live_view, &wake);
                self.live_cost
                    .sample(Instant::now(), thread_cpu() + self.live.cpu.get());
            } else if let Some(f) = &mut self.frames {
                f.end();
            }
            if let Some((mask, ranks)) = g.result.take() {
                let name = format!("generated {}", self.settings.generator.kind.label());
                self.vectors = None;
                self.show_mask(name, mask, ranks);
            }
        }
        for slot in &mut self.slots {
            slot.jobs.poll();
        }
        if let Some(v) = &mut self.vectors {
            v.poll();
        }
        if std::mem::take(&mut self.start_pending) {
            self.start_generation(ctx);
        }
        let dropped = ctx.input(|i| i.raw.dropped_files.first().map(|f| f.path().to_path_buf()));
        if let Some(p) = dropped {
            self.open(&p);
        }
    }

    /// Draws the whole UI into `ui` (the window's root).
    pub fn show(&mut self, ui: &mut egui::Ui) {
        let t = Instant::now();
        let ctx = ui.ctx().clone();
        self.poll(&ctx);
        let live_cost = self
            .generation
            .as_ref()
            .filter(|g| g.running())
            .and_then(|_| self.live_cost.fraction());
        let view_ctx = ViewCtx {
            slots: &self.slots,
            plane: &self.plane,
            generation: self.generation.as_ref(),
            live: &self.live.results,
            live_view: self.settings.live_view,
            vectors: self.vectors.as_ref(),
            error: self.error.as_deref(),
            notice: self.notice.as_deref(),
            live_cost,
        };
        let mut actions = panels::menu::show(&mut self.settings, &view_ctx, ui);
        if self.settings.panels.generate {
            let s = &mut self.settings;
            let can_save = self.saving.is_none();
            actions.extend(panels::generate::show(
                &mut s.generator,
                &mut s.save,
                &view_ctx,
                can_save,
                ui,
            ));
        }
        let s = &mut self.settings;
        let views = &mut self.views;
        let dash = egui::CentralPanel::default().show(ui, |ui| {
            crate::dashboard::show(&mut s.layout, &s.panels, views, &view_ctx, ui)
        });
        actions.extend(dash.inner);
        for a in actions {
            self.apply(a, &ctx);
        }
        // After the actions: a dialog opened from the menu is drawn in the same frame.
        if let Some(d) = &mut self.open_dialog {
            let (open, action) = d.show(&self.settings.recent, &ctx);
            if !open {
                self.open_dialog = None;
            }
            if let Some(a) = action {
                self.apply(a, &ctx);
            }
        }
        if let Some(f) = &mut self.frames {
            f.frame(t.elapsed());
        }
    }

    /// Applies one action of a view or panel.
    fn apply(&mut self, action: Action, ctx: &egui::Context) {
        match action {
            Action::Request(slot, kind) => self.slots[slot].jobs.request(kind, &Wake::of(ctx)),
            Action::WantLive(w) => self.live.want(w),
            Action::SetPlane(p) => self.plane = p,
            Action::SetLiveView(v) => self.settings.live_view = v,
            Action::ShowChannel(c) => self.show_channel(c),
            Action::ShowPane(p) => self.show_pane(p),
            Action::Open(A, p) => self.open(&p),
            Action::Open(_, p) => self.open_b(&p),
            Action::OpenDialog(slot) => self.open_dialog = Some(OpenDialog::new(slot)),
            Action::CloseB => self.close_b(),
            Action::StartGeneration => self.start_generation(ctx),
            Action::CancelGeneration => {
                if let Some(g) = &mut self.generation {
                    g.cancel();
                }
            }
            Action::Save(format, dir) => match &self.slots[A].shown {
                Some(s) => self.saving = Some(panels::generate::save(s, format, dir)),
                None => self.error = Some("nothing to save: open or generate a mask".into()),
            },
            Action::DismissError => self.error = None,
        }
    }

    /// Shows channel `c` of the vector mask open (the views analyse it from now on).
    fn show_channel(&mut self, c: usize) {
        let Some(v) = self.vectors.as_mut() else {
            return;
        };
        v.channel = c;
        let mask = v.mask.channel(c);
        let name = self.slots[A]
            .shown
            .as_ref()
            .map(|s| s.name.clone())
            .unwrap_or_default();
        self.show_mask(name, mask, None);
    }

    /// Records eframe's measure of the last frame (its whole CPU time: the app's work,
    /// tessellation and painting).
    pub fn frame_cpu(&mut self, seconds: Option<f32>) {
        if let (Some(f), Some(s)) = (&mut self.frames, seconds) {
            f.worst = f.worst.max(Duration::from_secs_f32(s.max(0.0)));
        }
    }
}

impl eframe::App for Inspector {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.frame_cpu(frame.info().cpu_usage);
        self.show(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, eframe::APP_KEY, &self.stored());
    }
}

pub(crate) mod queries;
