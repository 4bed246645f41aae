//! `stbn-inspector [PATH] [--compare PATH] [--plane zw] [--generate SIZE] [--scene ao]`.

use std::path::PathBuf;

use clap::Parser;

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
    /// Play a scene in the scenes player at once, e.g. transparency, ao, volume.
    #[arg(long, value_parser = scene)]
    scene: Option<stbn_scenes::SceneName>,
    /// The two noises the player compares, e.g. white,stbn.
    #[arg(long, value_parser = noises, requires = "scene")]
    noises: Option<[String; 2]>,
}

/// "white,stbn": two noise names the scenes know.
fn noises(text: &str) -> Result<[String; 2], String> {
    let names: Vec<&str> = text.split(',').map(str::trim).collect();
    let [a, b] = names[..] else {
        return Err(format!("'{text}': expected two noises, e.g. white,stbn"));
    };
    for n in [a, b] {
        n.parse::<stbn_scenes::NoiseKind>()
            .map_err(|e| e.to_string())?;
    }
    Ok([a.to_string(), b.to_string()])
}

/// A scene the player renders frame by frame.
fn scene(text: &str) -> Result<stbn_scenes::SceneName, String> {
    stbn_scenes::SceneName::ALL
        .into_iter()
        .filter(|s| *s != stbn_scenes::SceneName::HeitzBelcour)
        .find(|s| s.name() == text)
        .ok_or_else(|| format!("'{text}' is not a scene the player renders frame by frame"))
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

fn main() -> eframe::Result {
    let args = Args::parse();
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
            let settings = cc
                .storage
                .and_then(|s| eframe::get_value(s, eframe::APP_KEY))
                .unwrap_or_default();
            let mut app = stbn_inspector::Inspector::new(settings);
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
                app.settings.player.scene = scene.name().to_string();
                if let Some(n) = &args.noises {
                    app.settings.player.noises = n.clone();
                }
                app.play_scene_soon();
            }
            if let Some(size) = &args.generate {
                app.settings.generator.size = size.size_string();
                app.start_generation_soon();
            }
            Ok(Box::new(app))
        }),
    )
}
