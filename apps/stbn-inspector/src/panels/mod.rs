//! The panels around the dashboard: the menu and status line, the generation panel, the
//! open dialog. Like the views, they read a [`crate::ctx::ViewCtx`] and return actions.

pub mod generate;
pub mod menu;
mod open_dialog;

pub use open_dialog::OpenDialog;
