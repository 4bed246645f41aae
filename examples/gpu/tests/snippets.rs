//! The shader snippets compile, and docs/formats.md quotes each of them word for word.

use std::path::Path;
use std::process::Command;

use stbn_gpu::{GLSL, HLSL, WGSL};

/// The module naga makes of `source`, validated, or the error's text.
fn wgsl_module(source: &str) -> Result<naga::Module, String> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| e.emit_to_string(source))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(&module)
    .map_err(|e| e.emit_to_string(source))?;
    Ok(module)
}

#[test]
fn the_wgsl_snippets_validate_with_every_function() {
    let module = wgsl_module(WGSL).unwrap();
    let names: Vec<&str> = module
        .functions
        .iter()
        .filter_map(|(_, f)| f.name.as_deref())
        .collect();
    for f in [
        "stbn_unorm8",
        "stbn_unorm16",
        "stbn_value",
        "stbn_value_array",
        "stbn_layer",
        "stbn_vec2",
    ] {
        assert!(names.contains(&f), "{f} missing from {names:?}");
    }
    // The scenes' shaders, built on the snippets, validate too.
    for scene in [stbn_gpu::Scene::Transparency(None), stbn_gpu::Scene::Ao] {
        wgsl_module(&scene.source(false)).unwrap();
        let array = scene.source(true);
        assert!(array.contains("var stbn_mask: texture_2d_array<f32>;"));
        assert_eq!(array.matches("textureNumLayers(stbn_mask)").count(), 2);
        wgsl_module(&array).unwrap();
    }
    // The check can fail: a snippet that loads from a 2-D texture with 3-D coordinates.
    let broken = WGSL.replace("texture_3d<f32>", "texture_2d<f32>");
    assert!(wgsl_module(&broken).is_err());
}

/// `glslangValidator`, or `None` outside CI when it is not installed (said on stderr);
/// under `CI=true` a missing compiler fails the test.
fn glslang() -> Option<&'static str> {
    const TOOL: &str = "glslangValidator";
    if Command::new(TOOL).arg("--version").output().is_ok() {
        return Some(TOOL);
    }
    let why = "glslangValidator is not installed (Debian: apt-get install glslang-tools)";
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!("{why}");
    }
    eprintln!("skipped: {why}");
    None
}

/// Compiles `source` (written to a file named `name`) with `args`; the compiler's output
/// on failure.
fn compile(tool: &str, name: &str, source: &str, args: &[&str]) -> Result<(), String> {
    let dir = std::env::temp_dir().join(format!("stbn-gpu-snippets-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(name);
    std::fs::write(&file, source).unwrap();
    let out = Command::new(tool)
        .args(args)
        .arg(&file)
        .current_dir(&dir)
        .output()
        .unwrap();
    if out.status.success() {
        Ok(())
    } else {
        Err(format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ))
    }
}

#[test]
fn the_glsl_snippet_compiles_in_a_fragment_shader() {
    let Some(tool) = glslang() else { return };
    let shader = |body: &str| {
        format!(
            "#version 330\n{body}\nout vec4 colour;\n\
             void main() {{ colour = vec4(stbnValue(ivec2(gl_FragCoord.xy), 3)); }}\n"
        )
    };
    compile(tool, "stbn.frag", &shader(GLSL), &[]).unwrap();
    // The check can fail: the function called with a float frame index.
    let broken = GLSL.replace("int frame", "float frame");
    assert!(compile(tool, "broken.frag", &shader(&broken), &[]).is_err());
}

#[test]
fn the_hlsl_snippet_compiles_in_a_pixel_shader() {
    let Some(tool) = glslang() else { return };
    let shader = |body: &str| {
        format!(
            "{body}\nfloat4 main(float4 pos : SV_Position) : SV_Target {{\n    \
             return StbnValue(uint2(pos.xy), 3).xxxx;\n}}\n"
        )
    };
    let args = ["-D", "-V", "-e", "main", "-S", "frag", "-o", "stbn.spv"];
    compile(tool, "stbn.hlsl", &shader(HLSL), &args).unwrap();
    let broken = HLSL.replace(
        "GetDimensions(size.x, size.y, size.z)",
        "GetDimensions(size)",
    );
    assert!(compile(tool, "broken.hlsl", &shader(&broken), &args).is_err());
}

#[test]
fn docs_formats_quotes_every_snippet_word_for_word() {
    let doc = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/formats.md"),
    )
    .unwrap();
    for (lang, source) in [("wgsl", WGSL), ("glsl", GLSL), ("hlsl", HLSL)] {
        let block = format!("```{lang}\n{source}```");
        assert!(
            doc.contains(&block),
            "docs/formats.md has no ```{lang} block equal to examples/gpu/shaders/stbn.{lang}"
        );
    }
}
