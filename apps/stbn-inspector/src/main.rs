//! `stbn-inspector [PATH]` opens a mask; `stbn-inspector --generate SIZE` starts generating
//! an STBN mask of that size right away.

use std::path::PathBuf;

fn main() -> eframe::Result {
    let mut args = std::env::args_os().skip(1);
    let (mut path, mut generate) = (None, None);
    while let Some(a) = args.next() {
        if a == "--generate" {
            generate = args.next().and_then(|s| s.into_string().ok());
        } else if a == "--help" || a == "-h" {
            println!("usage: stbn-inspector [PATH] [--generate SIZE]");
            return Ok(());
        } else {
            path = Some(PathBuf::from(a));
        }
    }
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
            if let Some(p) = path {
                app.open(&p);
            }
            if let Some(size) = generate {
                app.settings.generator.size = size;
                app.start_generation_soon();
            }
            Ok(Box::new(app))
        }),
    )
}
