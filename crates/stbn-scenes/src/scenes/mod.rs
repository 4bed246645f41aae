//! The one list of scenes. Each scene is one file of this folder (what it reads, its default
//! noises, its renderer and its own report section); a new scene is that file plus its line in
//! the registry below.

use crate::{Scene, SceneError};

/// Declares each scene's module and lists the scenes, in the order `all` runs them.
macro_rules! registry {
    ($($module:ident :: $scene:ident),* $(,)?) => {
        $(pub mod $module;)*
        /// Every scene, in the order `all` runs them.
        pub static SCENES: &[&dyn Scene] = &[$(&$module::$scene),*];
    };
}

registry! {
    transparency::Transparency,
    dither::Dither,
    albedo::Albedo,
    golden_strobe::GoldenStrobe,
    stratified::Stratified,
    points::Points,
    pointsets::Pointsets,
    ao::Ao,
    curves::Curves,
    volume::Volume,
    heitz_belcour::HeitzBelcour,
}

/// The scene named `name` (or one of its aliases).
pub fn find_scene(name: &str) -> Result<&'static dyn Scene, SceneError> {
    SCENES
        .iter()
        .copied()
        .find(|s| s.name() == name || s.aliases().contains(&name))
        .ok_or_else(|| {
            let names: Vec<&str> = SCENES.iter().map(|s| s.name()).collect();
            SceneError::parameter("scene", format!("'{name}'"), names.join(", "))
        })
}
