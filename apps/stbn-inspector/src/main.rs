//! `stbn-inspector [PATH] [--compare PATH] [--plane zw] [--generate SIZE [--groups G]
//! [--exit-when-done]] [--scene ao [--noises white,stbn]]`.

use std::path::PathBuf;

use std::io::Write;

use clap::Parser;
use stbn_inspector::{Inspector, LiveStatus, Stored};
use stbn_scenes::{NoiseKind, Scene};

/// The stbn inspector: generate masks live and look at them from every side.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// A mask to open (any layout stbn-io reads: a folder with a manifest, PNG slices or
    /// strip, .npy, OpenEXR, DDS, KTX2, .bin).
    path: Option<PathBuf>,
    /// A second mask, shown beside the first (A/B).
    #[arg(long, value_name = "PATH")]
    compare: Option<PathBuf>,
    /// The plane of the slice view: two axis letters, e.g. xy, zw, xz.
    #[arg(long, value_parser = plane)]
    plane: Option<[usize; 2]>,
    /// Start generating an STBN mask of this size at once, e.g. 256x256x64.
    #[arg(long, value_name = "SIZE")]
    generate: Option<stbn_core::Shape>,
    /// Axis groups of the generated mask, e.g. 2Dx2D (default: the generator's).
    #[arg(long, value_name = "GROUPS", requires = "generate", value_parser = groups)]
    groups: Option<String>,
    /// Close the window when the generation ends and print its time (the generator's own
    /// clock, as `stbn generate` prints it), the UI thread's CPU share and the worst frame.
    #[arg(long, requires = "generate")]
    exit_when_done: bool,
    /// How far below the generator the window's own work runs (it cannot be raised again
    /// while the inspector runs).
    #[arg(long, value_enum, default_value = "lowest")]
    ui_priority: stbn_inspector::priority::UiPriority,
    /// Play a scene in the scenes player at once, e.g. transparency, ao, volume.
    #[arg(long, value_parser = scene)]
    scene: Option<&'static dyn Scene>,
    /// The two noises the player compares, e.g. white,stbn.
    #[arg(long, value_parser = noises, requires = "scene")]
    noises: Option<[NoiseKind; 2]>,
}

/// "white,stbn": two noises the scenes know.
fn noises(text: &str) -> Result<[NoiseKind; 2], String> {
    let names: Vec<&str> = text.split(',').map(str::trim).collect();
    let [a, b] = names[..] else {
        return Err(format!("'{text}': expected two noises, e.g. white,stbn"));
    };
    let parse = |n: &str| n.parse::<NoiseKind>().map_err(|e| e.to_string());
    Ok([parse(a)?, parse(b)?])
}

/// A scene the player renders frame by frame.
fn scene(text: &str) -> Result<&'static dyn Scene, String> {
    stbn_inspector::playable_scenes()
        .find(|s| s.name() == text)
        .ok_or_else(|| format!("'{text}' is not a scene the player renders frame by frame"))
}

/// "2Dx2D": checked now, kept as text for the generation panel.
fn groups(text: &str) -> Result<String, String> {
    stbn_core::AxisGroups::parse(text)
        .map(|_| text.to_string())
        .map_err(|e| e.to_string())
}

/// "zw" → [2, 3].
fn plane(text: &str) -> Result<[usize; 2], String> {
    let axes: Vec<usize> = text
        .chars()
        .map(|c| stbn_core::axis_index(c).ok_or(c))
        .collect::<Result<_, char>>()
        .map_err(|c| format!("'{c}' is not an axis; expected letters like x, y, z, w"))?;
    match axes[..] {
        [a, b] if a != b => Ok([a, b]),
        _ => Err(format!(
            "'{text}': expected two different axis letters, e.g. zw"
        )),
    }
}

/// The inspector, closing itself and printing its report once the generation ends when
/// asked to.
struct Bin {
    app: Inspector,
    exit_when_done: bool,
}

impl eframe::App for Bin {
    fn ui(&mut self, ui: &mut eframe::egui::Ui, frame: &mut eframe::Frame) {
        self.app.ui(ui, frame);
        if !self.exit_when_done {
            return;
        }
        match self.app.live_status() {
            Some(LiveStatus::Failed(e)) => {
                eprintln!("error: the generation failed: {e}");
                std::process::exit(1);
            }
            Some(LiveStatus::Cancelled) => {
                eprintln!("error: the generation was cancelled");
                std::process::exit(1);
            }
            _ => {}
        }
        if let Some(report) = self.app.watch_report() {
            // A closed pipe (`| head`) loses the report, nothing else.
            let _ = writeln!(std::io::stdout(), "{report}");
            self.exit_when_done = false;
            ui.ctx()
                .send_viewport_cmd(eframe::egui::ViewportCommand::Close);
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.app.save(storage);
    }
}

fn main() -> eframe::Result {
    let args = Args::parse();
    // The generator's thread first, at the process's priority; then the UI thread (and the
    // GL threads it will start) below it.
    stbn_inspector::priority::start_generator_host();
    let lowered = stbn_inspector::priority::lower_ui_thread(args.ui_priority);
    let options = eframe::NativeOptions {
        viewport: eframe::egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 800.0])
            .with_title("stbn inspector")
            .with_drag_and_drop(true),
        renderer: eframe::Renderer::Glow,
        ..Default::default()
    };
    eframe::run_native(
        "stbn-inspector",
        options,
        Box::new(move |cc| {
            stbn_inspector::install_fonts(&cc.egui_ctx);
            let raw = cc.storage.and_then(|s| s.get_string(eframe::APP_KEY));
            let stored: Option<Stored> = cc
                .storage
                .and_then(|s| eframe::get_value(s, eframe::APP_KEY));
            let unreadable = raw.is_some() && stored.is_none();
            let mut app = Inspector::restore(stored.unwrap_or_default());
            if unreadable {
                app.show_error(
                    "the stored settings could not be read (an unknown name?); defaults used"
                        .into(),
                );
            }
            if let Err(e) = lowered {
                app.show_error(e);
            }
            if let Some(p) = &args.path {
                app.open(p);
            }
            if let Some(p) = &args.compare {
                app.open_b(p);
            }
            if let Some(axes) = args.plane {
                app.set_plane_axes(axes);
            }
            if let Some(scene) = args.scene {
                let mut stored = app.stored();
                stored.player.scene = scene;
                if let Some(n) = args.noises {
                    stored.player.noises = n;
                }
                app = Inspector::restore(stored);
                app.play_scene_soon();
            }
            if let Some(size) = &args.generate {
                let g = &mut app.settings.generator;
                g.kind = stbn_inspector::GenKind::Stbn;
                g.size = size.size_string();
                if let Some(groups) = &args.groups {
                    g.groups = groups.clone();
                }
                app.start_generation_soon();
            }
            Ok(Box::new(Bin {
                app,
                exit_when_done: args.exit_when_done,
            }))
        }),
    )
}
