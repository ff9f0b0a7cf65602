//! What differs between the native app and the browser: saving and opening files, the URL
//! fragment, the clock and publishing frame statistics for the browser test.
//!
//! Native: file dialogs (rfd), no URL. Web: a download link for saving, a file input for opening,
//! `history.replaceState` for the fragment, and `window.__kickStudio` for the statistics.

use std::cell::RefCell;
use std::rc::Rc;

/// A file the user picked, as text, or why it could not be read.
pub type OpenedFile = Result<(String, String), String>;

/// A file being opened: native dialogs finish at once, the browser reports later.
#[derive(Clone, Default)]
pub struct PendingOpen(Rc<RefCell<Option<OpenedFile>>>);

impl PendingOpen {
    /// Takes the result if it has arrived.
    #[must_use]
    pub fn take(&self) -> Option<OpenedFile> {
        self.0.borrow_mut().take()
    }

    fn put(&self, result: OpenedFile) {
        *self.0.borrow_mut() = Some(result);
    }
}

/// Offers `text` to the user as a file called `name` of MIME type `mime`.
///
/// # Errors
/// A readable reason when the file could not be written.
#[cfg(not(target_arch = "wasm32"))]
pub fn save_text(name: &str, mime: &str, text: &str) -> Result<Option<String>, String> {
    let _ = mime;
    let extension = name.rsplit('.').next().unwrap_or("txt");
    let Some(path) = rfd::FileDialog::new()
        .set_file_name(name)
        .add_filter(extension, &[extension])
        .save_file()
    else {
        return Ok(None);
    };
    std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(Some(path.display().to_string()))
}

/// Asks the user for a JSON file; the result arrives in `pending`.
#[cfg(not(target_arch = "wasm32"))]
pub fn open_text(pending: &PendingOpen) {
    if let Some(path) = rfd::FileDialog::new()
        .add_filter("Kick Studio design", &["json"])
        .pick_file()
    {
        let name = path.display().to_string();
        pending.put(
            std::fs::read_to_string(&path)
                .map(|text| (name.clone(), text))
                .map_err(|e| format!("cannot read {name}: {e}")),
        );
    }
}

/// A file dropped on the window or page.
pub type Dropped = std::sync::Arc<dyn egui::DroppedFile + Send + Sync>;

fn dropped_name(file: &Dropped) -> String {
    let path = file.path().display().to_string();
    if path.is_empty() {
        "dropped file".to_owned()
    } else {
        path
    }
}

fn utf8(name: &str, bytes: Result<Vec<u8>, String>) -> OpenedFile {
    let bytes = bytes.map_err(|e| format!("cannot read {name}: {e}"))?;
    String::from_utf8(bytes)
        .map(|text| (name.to_owned(), text))
        .map_err(|_| format!("{name} is not UTF-8 text"))
}

/// Reads a dropped file; the result arrives in `pending`.
#[cfg(not(target_arch = "wasm32"))]
pub fn read_dropped(file: &Dropped, pending: &PendingOpen) {
    let name = dropped_name(file);
    pending.put(utf8(&name, file.bytes()));
}

/// Reads a dropped file; the result arrives in `pending`.
#[cfg(target_arch = "wasm32")]
pub fn read_dropped(file: &Dropped, pending: &PendingOpen) {
    let name = dropped_name(file);
    let slot = pending.clone();
    let file = file.clone();
    wasm_bindgen_futures::spawn_local(async move {
        let bytes = file.bytes_async().await;
        slot.put(utf8(&name, bytes));
    });
}

/// The page's URL fragment now, without `#` (web only; polled every frame, so a link pasted
/// into an open tab opens its design).
#[cfg(not(target_arch = "wasm32"))]
#[must_use]
pub fn current_fragment() -> Option<String> {
    None
}

/// Replaces the URL fragment without a navigation (web only).
#[cfg(not(target_arch = "wasm32"))]
pub fn set_fragment(_fragment: &str) {}

/// Publishes named numbers (frame statistics, screen positions) as `window.__kickStudio` for the
/// browser test (web only).
#[cfg(not(target_arch = "wasm32"))]
pub fn publish(_values: &[(&str, f64)]) {}

#[cfg(target_arch = "wasm32")]
mod web {
    use super::PendingOpen;
    use wasm_bindgen::JsCast as _;
    use wasm_bindgen::prelude::*;

    fn describe(e: &JsValue) -> String {
        e.as_string().unwrap_or_else(|| format!("{e:?}"))
    }

    /// See the native version.
    ///
    /// # Errors
    /// A readable reason when the download could not be started.
    pub fn save_text(name: &str, mime: &str, text: &str) -> Result<Option<String>, String> {
        let window = web_sys::window().ok_or("no window")?;
        let document = window.document().ok_or("no document")?;
        let parts = js_sys::Array::of1(&JsValue::from_str(text));
        let options = web_sys::BlobPropertyBag::new();
        options.set_type(mime);
        let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options)
            .map_err(|e| describe(&e))?;
        let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|e| describe(&e))?;
        let anchor: web_sys::HtmlAnchorElement = document
            .create_element("a")
            .map_err(|e| describe(&e))?
            .dyn_into()
            .map_err(|_| "not an anchor element")?;
        anchor.set_href(&url);
        anchor.set_download(name);
        anchor.click();
        web_sys::Url::revoke_object_url(&url).map_err(|e| describe(&e))?;
        Ok(Some(name.to_owned()))
    }

    /// See the native version.
    pub fn open_text(pending: &PendingOpen) {
        let result = (|| -> Result<(), String> {
            let window = web_sys::window().ok_or("no window")?;
            let document = window.document().ok_or("no document")?;
            let input: web_sys::HtmlInputElement = document
                .create_element("input")
                .map_err(|e| describe(&e))?
                .dyn_into()
                .map_err(|_| "not an input element")?;
            input.set_type("file");
            input.set_accept(".json,application/json");
            let slot = pending.clone();
            let target = input.clone();
            let on_change = Closure::once(move || {
                let Some(file) = target.files().and_then(|f| f.get(0)) else {
                    return;
                };
                let name = file.name();
                wasm_bindgen_futures::spawn_local(async move {
                    let text = wasm_bindgen_futures::JsFuture::from(file.text()).await;
                    slot.put(match text {
                        Ok(v) => v
                            .as_string()
                            .map(|t| (name.clone(), t))
                            .ok_or_else(|| format!("{name} is not text")),
                        Err(e) => Err(format!("cannot read {name}: {}", describe(&e))),
                    });
                });
            });
            input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
            // The input element keeps the handler alive for as long as it lives.
            on_change.forget();
            input.click();
            Ok(())
        })();
        if let Err(e) = result {
            pending.put(Err(e));
        }
    }

    /// See the native version.
    #[must_use]
    pub fn current_fragment() -> Option<String> {
        let hash = web_sys::window()?.location().hash().ok()?;
        let hash = hash.trim_start_matches('#');
        (!hash.is_empty()).then(|| hash.to_owned())
    }

    /// See the native version.
    pub fn set_fragment(fragment: &str) {
        if let Some(window) = web_sys::window()
            && let Ok(history) = window.history()
        {
            let _ =
                history.replace_state_with_url(&JsValue::NULL, "", Some(&format!("#{fragment}")));
        }
    }

    /// See the native version.
    pub fn publish(values: &[(&str, f64)]) {
        let Some(window) = web_sys::window() else {
            return;
        };
        let object = js_sys::Object::new();
        for (key, value) in values {
            let _ =
                js_sys::Reflect::set(&object, &JsValue::from_str(key), &JsValue::from_f64(*value));
        }
        let _ = js_sys::Reflect::set(&window, &JsValue::from_str("__kickStudio"), &object);
    }
}

#[cfg(target_arch = "wasm32")]
pub use web::{current_fragment, open_text, publish, save_text, set_fragment};
