//! The scenes player's worker: it owns one [`stbn_scenes::Player`] per noise (their masks
//! and the scene's truth made on the worker), advances them when asked, and sends back the
//! images and curves; the UI never waits for it.

use crossbeam_channel::{Receiver, Sender, bounded};
use stbn_scenes::{Image, Noise, NoiseCache, Player, Scene, SceneConfig, to_srgb8};

use crate::budget::Wake;

/// What the worker sends after every request.
pub struct Update {
    /// Frames rendered so far.
    pub frames: u64,
    /// The truth's pixels (RGB), width and height.
    pub truth: Picture,
    /// Per noise: its name, the last frame, the Monte Carlo mean, the EMA.
    pub rows: Vec<(String, [Picture; 3])>,
    /// Per noise: (frames, MC RMSE, EMA RMSE) after every frame.
    pub curves: Vec<(String, Vec<f64>, Vec<f64>)>,
}

/// An sRGB picture.
#[derive(Clone)]
pub struct Picture {
    /// Width and height.
    pub size: [usize; 2],
    /// RGB bytes, row by row.
    pub rgb: Vec<u8>,
}

impl Picture {
    fn of(img: &Image) -> Self {
        let (_, h, w) = img.dim();
        Self {
            size: [w, h],
            rgb: to_srgb8(img.view()),
        }
    }
}

/// The worker of a running player.
pub struct PlayerWorker {
    tx: Sender<u32>,
    rx: Receiver<Result<Update, String>>,
    /// Requests sent and not answered.
    pub pending: usize,
    /// Frames asked for while a request was out, sent when it is answered.
    queued: u32,
    /// The latest answer.
    pub latest: Option<Result<Update, String>>,
    /// Whether the latest answer is not drawn yet.
    pub fresh: bool,
}

impl PlayerWorker {
    /// Starts a worker for `scene` with `noises` at `size`×`size`.
    pub fn start(scene: &'static dyn Scene, noises: Vec<Noise>, size: usize, wake: Wake) -> Self {
        let (tx, cmd) = bounded::<u32>(4);
        let (out, rx) = bounded(4);
        std::thread::spawn(move || {
            let players = SceneConfig::builder(size, size)
                .build()
                .and_then(|config| {
                    let mut cache = NoiseCache::default();
                    noises
                        .iter()
                        .map(|n| Player::new(scene, &config, n, &mut cache))
                        .collect::<Result<Vec<_>, _>>()
                })
                .map_err(|e| e.to_string());
            let mut players = match players {
                Ok(p) => p,
                Err(e) => {
                    let _ = out.send(Err(e));
                    wake.now();
                    return;
                }
            };
            let _ = out.send(Ok(update(&players)));
            wake.now();
            // Advance by what each request asks; stop when the UI drops its end.
            while let Ok(n) = cmd.recv() {
                for _ in 0..n {
                    for p in &mut players {
                        p.step();
                    }
                }
                if out.send(Ok(update(&players))).is_err() {
                    return;
                }
                wake.now();
            }
        });
        Self {
            tx,
            rx,
            pending: 1,
            queued: 0,
            latest: None,
            fresh: false,
        }
    }

    /// Asks for `n` more frames (queued while a request is being served).
    pub fn advance(&mut self, n: u32) {
        if self.pending > 0 {
            self.queued = self.queued.saturating_add(n);
        } else if self.tx.try_send(n).is_ok() {
            self.pending += 1;
        }
    }

    /// Whether nothing is asked for or queued (playing asks for one frame at a time).
    pub fn idle(&self) -> bool {
        self.pending == 0 && self.queued == 0
    }

    /// Takes the worker's answers and sends what was queued; never blocks.
    pub fn poll(&mut self) {
        while let Ok(u) = self.rx.try_recv() {
            self.pending = self.pending.saturating_sub(1);
            self.latest = Some(u);
            self.fresh = true;
        }
        if self.pending == 0 && self.queued > 0 && self.tx.try_send(self.queued).is_ok() {
            self.pending += 1;
            self.queued = 0;
        }
    }

    /// Frames shown so far.
    pub fn frames(&self) -> u64 {
        match &self.latest {
            Some(Ok(u)) => u.frames,
            _ => 0,
        }
    }
}

fn update(players: &[Player]) -> Update {
    Update {
        frames: players.first().map_or(0, Player::frames),
        truth: players
            .first()
            .map(|p| Picture::of(p.truth()))
            .unwrap_or(Picture {
                size: [0, 0],
                rgb: Vec::new(),
            }),
        rows: players
            .iter()
            .map(|p| {
                let pics = if p.frames() == 0 {
                    let blank = Picture::of(&Image::zeros(p.truth().dim()));
                    [blank.clone(), blank.clone(), blank]
                } else {
                    [
                        Picture::of(p.frame()),
                        Picture::of(&p.mean()),
                        Picture::of(&p.ema()),
                    ]
                };
                (p.name().to_string(), pics)
            })
            .collect(),
        curves: players
            .iter()
            .map(|p| (p.name().to_string(), p.mc_rmse.clone(), p.ema_rmse.clone()))
            .collect(),
    }
}
