//! A command's outputs, all or nothing: every path is checked before the work, every file is
//! written to a temporary beside its target, and the temporaries are renamed into place only
//! when all of them are written. A failure, or an interrupt, leaves nothing behind.
//!
//! What is checked before the work ([`Plan::check`]): the extension names the format written
//! (or there is none); the path is not a folder, not a block device or socket, and its folder
//! exists; it is not one of the command's inputs (by file identity, so a hard link or a symlink
//! to the input counts) nor another output of the same command. A symlink is written through:
//! the temporary goes beside the link's target, which the rename replaces (the link stays). A
//! character device or a pipe (`/dev/null`, `/dev/stdout` on a pipe) cannot be replaced, so it
//! is written directly, as the work goes. Every IO error names the file.
//!
//! Temporaries are named `.NAME.PID.N.tmp`; [`remove_temporaries_on_interrupt`] (called first
//! thing in `main`) removes them, and any folder a plan created, on SIGINT, SIGTERM or SIGHUP,
//! then lets the signal end the process as it would have.
//!
//! Rejected: writing each file in place as soon as it is ready (a later failure leaves the
//! earlier files, the issue this module fixes); a `ctrlc`-style handler that only sets a flag
//! (the render loops do not poll one); a handler that unlinks inside the signal handler (it
//! cannot take the lock that guards the list safely), so a thread waits with `sigwait` instead.

use std::collections::HashMap;
use std::ffi::CString;
use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::{FileTypeExt, MetadataExt};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Context, Result, bail};

/// A file format an output is written in, and the extensions that name it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Format {
    /// Its name in messages.
    pub name: &'static str,
    /// The extensions (lower case, without the dot) that name it, the usual one first.
    pub extensions: &'static [&'static str],
}

impl Format {
    /// A PNG image.
    pub const PNG: Format = Format { name: "PNG", extensions: &["png"] };
    /// A GIF animation.
    pub const GIF: Format = Format { name: "GIF", extensions: &["gif"] };
    /// JSON.
    pub const JSON: Format = Format { name: "JSON", extensions: &["json"] };
    /// Comma-separated values.
    pub const CSV: Format = Format { name: "CSV", extensions: &["csv"] };
    /// Plain text.
    pub const TEXT: Format = Format { name: "text", extensions: &["txt", "text", "log"] };
    /// An HTML page.
    pub const HTML: Format = Format { name: "HTML", extensions: &["html", "htm"] };
    /// Markdown.
    pub const MARKDOWN: Format = Format { name: "Markdown", extensions: &["md", "markdown"] };

    /// Whether `path`'s extension, if it has one, names this format.
    fn named_by(&self, path: &Path) -> bool {
        match path.extension() {
            None => true,
            Some(e) => self.extensions.iter().any(|x| e.to_string_lossy().eq_ignore_ascii_case(x)),
        }
    }
}

/// Where an output goes once checked.
#[derive(Debug, Clone)]
pub struct Target {
    /// The path as given (for messages).
    shown: PathBuf,
    /// The file the rename replaces (symlinks followed), or the device written directly.
    target: PathBuf,
    /// Written directly (a character device or a pipe): no temporary, no rename.
    direct: bool,
}

/// The outputs of one command: checked (and their temporaries created) before the work, and
/// committed together after it. Dropped uncommitted, it removes the folders it created.
#[derive(Debug)]
pub struct Plan {
    /// The inputs' identities: canonical paths and (device, inode).
    inputs: Vec<(PathBuf, Option<(u64, u64)>)>,
    /// Each planned output's target, and the flag that asked for it.
    outputs: HashMap<PathBuf, String>,
    /// Folders this plan created, outermost first.
    created: Vec<PathBuf>,
    committed: bool,
}

/// One output being written: a temporary file (or a device), removed if dropped unfinished.
/// Its IO errors name the file.
#[derive(Debug)]
pub struct Pending {
    written: Written,
    writer: Option<BufWriter<File>>,
    /// The first write that failed, kept for [`Pending::finish`] (an encoder may drop it).
    failed: Option<String>,
}

/// One output written to its temporary, waiting for [`Plan::commit`]; removed if dropped.
#[derive(Debug)]
pub struct Written {
    shown: PathBuf,
    target: PathBuf,
    tmp: Option<PathBuf>,
}

/// The temporaries and created folders of this process, for the interrupt and abort handlers
/// (kept as C strings, so a handler removes them without allocating).
static TEMPORARIES: Mutex<Vec<CString>> = Mutex::new(Vec::new());
static FOLDERS: Mutex<Vec<CString>> = Mutex::new(Vec::new());
/// Numbers temporaries, so two outputs with one target name never share one.
static NEXT: AtomicUsize = AtomicUsize::new(0);

fn c_path(path: &Path) -> CString {
    CString::new(path.as_os_str().as_bytes()).unwrap_or_default()
}

fn remember(m: &Mutex<Vec<CString>>, path: &Path) {
    m.lock().unwrap_or_else(|e| e.into_inner()).push(c_path(path));
}

fn forget(m: &Mutex<Vec<CString>>, path: &Path) {
    let path = c_path(path);
    let mut list = m.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(i) = list.iter().rposition(|p| *p == path) {
        list.swap_remove(i);
    }
}

/// Removes every registered temporary, then the created folders (innermost first). In a
/// signal handler: `unlink` and `rmdir` are async-signal-safe, and the lists are only tried,
/// never waited for.
fn remove_registered() {
    if let Ok(list) = TEMPORARIES.try_lock() {
        for p in list.iter() {
            // SAFETY: a NUL-terminated path owned by the list, which is locked.
            unsafe { libc::unlink(p.as_ptr()) };
        }
    }
    if let Ok(list) = FOLDERS.try_lock() {
        for p in list.iter().rev() {
            // SAFETY: as above.
            unsafe { libc::rmdir(p.as_ptr()) };
        }
    }
}

/// An IO error that names the file.
fn named(path: &Path, e: io::Error) -> io::Error {
    io::Error::new(e.kind(), format!("cannot write {}: {e}", path.display()))
}

/// A file's identity (device, inode), when it exists.
fn identity(path: &Path) -> Option<(u64, u64)> {
    fs::metadata(path).ok().map(|m| (m.dev(), m.ino()))
}

/// The file a path names once its symlinks are followed, for a path that does not exist yet
/// (a dangling link is written through to where it points).
fn follow_links(path: &Path) -> Result<PathBuf> {
    let mut at = path.to_path_buf();
    for _ in 0..40 {
        match fs::symlink_metadata(&at) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = fs::read_link(&at)?;
                at = match at.parent() {
                    Some(dir) => dir.join(to),
                    None => to,
                };
            }
            _ => return Ok(at),
        }
    }
    bail!("{}: too many levels of symbolic links", path.display())
}

/// The folder a file goes into (`.` for a bare name).
fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

impl Plan {
    /// A plan for a command that reads `inputs` (none of which may be written).
    pub fn new(inputs: &[&Path]) -> Plan {
        let inputs = inputs
            .iter()
            .map(|p| (fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf()), identity(p)))
            .collect();
        Plan { inputs, outputs: HashMap::new(), created: Vec::new(), committed: false }
    }

    /// Checks one output before the work (see the module's list) and reserves its target.
    pub fn check(&mut self, flag: &str, path: &Path, format: Format) -> Result<Target> {
        let shown = path.display();
        let (target, direct) = match fs::metadata(path) {
            Ok(m) if m.is_file() => {
                (fs::canonicalize(path).with_context(|| format!("{flag}: {shown}"))?, false)
            }
            Ok(m) if m.is_dir() => bail!("{flag}: {shown} is a folder, not a file"),
            Ok(m) if m.file_type().is_char_device() || m.file_type().is_fifo() => (path.to_path_buf(), true),
            Ok(_) => bail!("{flag}: {shown} is not a regular file (a block device or a socket)"),
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                let to = follow_links(path).with_context(|| format!("{flag}: cannot write {shown}"))?;
                let dir = folder_of(&to);
                if !dir.is_dir() {
                    bail!("{flag}: cannot write {shown}: the folder {} does not exist", dir.display());
                }
                let name = to.file_name().with_context(|| format!("{flag}: {shown} is not a file name"))?;
                (
                    fs::canonicalize(dir)
                        .with_context(|| format!("{flag}: cannot write {shown}"))?
                        .join(name),
                    false,
                )
            }
            Err(e) => bail!("{flag}: cannot write {shown}: {e}"),
        };
        let id = identity(&target);
        if self.inputs.iter().any(|(p, i)| *p == target || (id.is_some() && *i == id)) {
            bail!("{flag}: {shown} is an input of this command; write the output elsewhere");
        }
        if !direct && let Some(other) = self.outputs.get(&target) {
            bail!("{flag}: {shown} is also the output of {other}; give each output its own file");
        }
        if !format.named_by(path) {
            let ext = path.extension().map(|e| e.to_string_lossy().into_owned()).unwrap_or_default();
            bail!(
                "{flag}: {shown}: .{ext} names another format; this writes {} (give a .{} name)",
                format.name,
                format.extensions[0]
            );
        }
        if !direct {
            self.outputs.insert(target.clone(), flag.to_owned());
        }
        Ok(Target { shown: path.to_path_buf(), target, direct })
    }

    /// Checks one output and creates its temporary (or opens the device) now.
    pub fn file(&mut self, flag: &str, path: &Path, format: Format) -> Result<Pending> {
        let target = self.check(flag, path, format)?;
        Pending::create(target)
    }

    /// Makes sure `dir` is a folder, creating it (and any missing parents) if need be; a
    /// folder created here is removed again unless the plan is committed.
    pub fn folder(&mut self, flag: &str, dir: &Path) -> Result<()> {
        match fs::metadata(dir) {
            Ok(m) if m.is_dir() => return Ok(()),
            Ok(_) => bail!("{flag}: {} is not a folder", dir.display()),
            Err(e) if e.kind() == io::ErrorKind::NotFound => {}
            Err(e) => bail!("{flag}: cannot use the folder {}: {e}", dir.display()),
        }
        let mut missing = Vec::new();
        let mut at = Some(dir);
        while let Some(d) = at.filter(|d| !d.as_os_str().is_empty() && fs::symlink_metadata(d).is_err()) {
            missing.push(d.to_path_buf());
            at = d.parent();
        }
        for d in missing.into_iter().rev() {
            remember(&FOLDERS, &d);
            if let Err(e) = fs::create_dir(&d) {
                forget(&FOLDERS, &d);
                bail!("{flag}: cannot create the folder {}: {e}", d.display());
            }
            self.created.push(d);
        }
        Ok(())
    }

    /// Renames every written temporary onto its target, in order. A rename that fails (rare:
    /// the temporary sits beside its target) stops here, names the file, and removes the
    /// temporaries not yet renamed.
    pub fn commit(mut self, mut written: Vec<Written>) -> Result<()> {
        // The list is held throughout, so an interrupt waits until every rename is done.
        let mut temporaries = TEMPORARIES.lock().unwrap_or_else(|e| e.into_inner());
        let mut renamed = std::collections::HashSet::new();
        let mut failed = None;
        for w in written.iter_mut() {
            if let Some(tmp) = w.tmp.take() {
                let result = fs::rename(&tmp, &w.target);
                renamed.insert(c_path(&tmp));
                if let Err(e) = result {
                    let _ = fs::remove_file(&tmp);
                    failed = Some(named(&w.shown, e));
                    break;
                }
            }
        }
        temporaries.retain(|p| !renamed.contains(p));
        drop(temporaries);
        drop(written); // after a failure, the temporaries not renamed are removed here
        if let Some(e) = failed {
            return Err(e.into());
        }
        self.committed = true;
        for d in &self.created {
            forget(&FOLDERS, d);
        }
        Ok(())
    }
}

impl Drop for Plan {
    fn drop(&mut self) {
        if !self.committed {
            for d in self.created.iter().rev() {
                let _ = fs::remove_dir(d);
                forget(&FOLDERS, d);
            }
        }
    }
}

impl Pending {
    /// Creates the temporary beside the target (or opens the device).
    pub fn create(t: Target) -> Result<Pending> {
        let Target { shown, target, direct } = t;
        if direct {
            let file = OpenOptions::new().write(true).open(&target).map_err(|e| named(&shown, e))?;
            return Ok(Pending {
                written: Written { shown, target, tmp: None },
                writer: Some(BufWriter::new(file)),
                failed: None,
            });
        }
        let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let tmp = folder_of(&target).join(format!(".{name}.{}.{n}.tmp", std::process::id()));
        remember(&TEMPORARIES, &tmp);
        let file = match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(f) => f,
            Err(e) => {
                forget(&TEMPORARIES, &tmp);
                return Err(named(&shown, e).into());
            }
        };
        // A file replaced keeps its permissions.
        if let Ok(m) = fs::metadata(&target) {
            let _ = fs::set_permissions(&tmp, m.permissions());
        }
        Ok(Pending {
            written: Written { shown, target, tmp: Some(tmp) },
            writer: Some(BufWriter::new(file)),
            failed: None,
        })
    }

    /// Writes `bytes` and finishes.
    pub fn bytes(mut self, bytes: &[u8]) -> Result<Written> {
        self.write_all(bytes)?;
        self.finish()
    }

    /// Flushes and closes the file: the output waits for [`Plan::commit`].
    pub fn finish(mut self) -> Result<Written> {
        if let Some(e) = self.failed.take() {
            bail!("{e}");
        }
        if let Some(w) = self.writer.take() {
            // Closed here; not synced (chiaro promises no durability, and a sync per frame
            // doubled `animate`'s time): a full disk shows in the writes.
            w.into_inner().map_err(|e| named(&self.written.shown, e.into_error()))?;
        }
        let shown = self.written.shown.clone();
        let target = self.written.target.clone();
        Ok(Written { shown, target, tmp: self.written.tmp.take() })
    }
}

impl Pending {
    /// Names the file in an IO error and keeps the first one.
    fn failed(&mut self, e: io::Error) -> io::Error {
        let e = named(&self.written.shown, e);
        self.failed.get_or_insert_with(|| e.to_string());
        e
    }
}

impl Write for Pending {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let result = self.writer.as_mut().expect("written before finish").write(buf);
        result.map_err(|e| self.failed(e))
    }

    fn flush(&mut self) -> io::Result<()> {
        let result = self.writer.as_mut().expect("written before finish").flush();
        result.map_err(|e| self.failed(e))
    }
}

impl Drop for Written {
    fn drop(&mut self) {
        if let Some(tmp) = self.tmp.take() {
            let _ = fs::remove_file(&tmp);
            forget(&TEMPORARIES, &tmp);
        }
    }
}

/// How a PNG's 8-bit samples are laid out, one row after another from the top.
#[derive(Debug, Clone, Copy)]
pub enum PngPixels<'a> {
    Grey,
    Rgb,
    Rgba,
    /// Indices into this palette of RGB triples.
    Indexed(&'a [u8]),
}

/// The one PNG encoder of every command (renders, frames, halftones, figures, the pages'
/// pictures), writing into `w` as it goes. Direct colour is compressed fast (fdeflate) after the
/// Paeth filter: on a 1920×1080 render the quickest of the settings measured, many times faster
/// than zlib's default for a larger file (BENCHMARKS.md, PNG encoding). Indexed pictures, the
/// small pieces a page carries, take zlib at level 3, for the page's size (barely larger than
/// at the default 6 and quicker; fdeflate's were twice as large: BENCHMARKS.md, PNG encoding),
/// unfiltered: a filter predicts a sample's value, which means nothing for an index.
pub fn write_png(w: &mut dyn Write, width: u32, height: u32, pixels: PngPixels, data: &[u8]) -> Result<()> {
    write_png_for(w, width, height, pixels, data, false)
}

/// [`write_png`] for a piece of a page (`page`): direct colour at zlib level 3 too, for the
/// page's size (fdeflate made the painter's cycle's page 4.4 MB, near the 5 MB it must stay under).
pub fn write_png_for(
    w: &mut dyn Write,
    width: u32,
    height: u32,
    pixels: PngPixels,
    data: &[u8],
    page: bool,
) -> Result<()> {
    let mut encoder = png::Encoder::new(w, width, height);
    encoder.set_depth(png::BitDepth::Eight);
    match pixels {
        PngPixels::Indexed(palette) => {
            encoder.set_color(png::ColorType::Indexed);
            encoder.set_palette(palette.to_vec());
            encoder.set_deflate_compression(png::DeflateCompression::Level(3));
            encoder.set_filter(png::Filter::NoFilter);
        }
        direct => {
            encoder.set_color(match direct {
                PngPixels::Grey => png::ColorType::Grayscale,
                PngPixels::Rgb => png::ColorType::Rgb,
                _ => png::ColorType::Rgba,
            });
            if page {
                encoder.set_deflate_compression(png::DeflateCompression::Level(3));
            } else {
                encoder.set_compression(png::Compression::Fast);
            }
            encoder.set_filter(png::Filter::Paeth);
        }
    }
    let fail = |e: png::EncodingError| match e {
        png::EncodingError::IoError(e) => anyhow::Error::from(e),
        e => anyhow::anyhow!("cannot encode the PNG: {e}"),
    };
    let mut writer = encoder.write_header().map_err(fail)?;
    writer.write_image_data(data).map_err(fail)?;
    writer.finish().map_err(fail)
}

/// Encodes an 8-bit grey, RGB or RGBA image as PNG into `w` ([`write_png`]).
pub fn encode_png<P>(w: &mut dyn Write, image: &image::ImageBuffer<P, Vec<u8>>) -> Result<()>
where
    P: image::PixelWithColorType<Subpixel = u8>,
{
    let pixels = match P::COLOR_TYPE {
        image::ExtendedColorType::L8 => PngPixels::Grey,
        image::ExtendedColorType::Rgb8 => PngPixels::Rgb,
        image::ExtendedColorType::Rgba8 => PngPixels::Rgba,
        other => anyhow::bail!("cannot encode the PNG: {other:?} pixels"),
    };
    write_png(w, image.width(), image.height(), pixels, image.as_raw())
}

/// Blocks SIGINT, SIGTERM and SIGHUP in every thread and starts one that waits for them: it
/// removes this process's temporaries and the folders its plans created, then ends the process
/// by the same signal. An abort (an allocation that fails) removes them too, from a SIGABRT
/// handler. Call it first in `main`, before any other thread starts.
pub fn remove_temporaries_on_interrupt() {
    extern "C" fn on_abort(sig: libc::c_int) {
        remove_registered();
        // SAFETY: back to the default action, then the same signal again: the process ends.
        unsafe {
            libc::signal(sig, libc::SIG_DFL);
            libc::raise(sig);
        }
    }
    // SAFETY: plain libc calls on zeroed sigset_t/sigaction values that they initialise; the
    // waiting thread only removes files and re-raises the signal with its default action.
    unsafe {
        let mut abort: libc::sigaction = std::mem::zeroed();
        abort.sa_sigaction = on_abort as extern "C" fn(libc::c_int) as libc::sighandler_t;
        libc::sigemptyset(&mut abort.sa_mask);
        libc::sigaction(libc::SIGABRT, &abort, std::ptr::null_mut());

        let mut set: libc::sigset_t = std::mem::zeroed();
        libc::sigemptyset(&mut set);
        for s in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
            libc::sigaddset(&mut set, s);
        }
        if libc::pthread_sigmask(libc::SIG_BLOCK, &set, std::ptr::null_mut()) != 0 {
            return;
        }
        let spawned = std::thread::Builder::new().name("interrupt".into()).spawn(move || {
            let mut sig: libc::c_int = 0;
            if libc::sigwait(&set, &mut sig) != 0 {
                return;
            }
            // Hold the lists: no output is renamed (commit takes the list) after this point.
            let _temporaries = TEMPORARIES.lock().unwrap_or_else(|e| e.into_inner());
            for p in _temporaries.iter() {
                libc::unlink(p.as_ptr());
            }
            for p in FOLDERS.lock().unwrap_or_else(|e| e.into_inner()).iter().rev() {
                libc::rmdir(p.as_ptr());
            }
            libc::signal(sig, libc::SIG_DFL);
            let mut one: libc::sigset_t = std::mem::zeroed();
            libc::sigemptyset(&mut one);
            libc::sigaddset(&mut one, sig);
            libc::pthread_sigmask(libc::SIG_UNBLOCK, &one, std::ptr::null_mut());
            libc::raise(sig);
            libc::_exit(128 + sig);
        });
        if spawned.is_err() {
            libc::pthread_sigmask(libc::SIG_UNBLOCK, &set, std::ptr::null_mut());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("chiaro-output-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn nothing_is_renamed_until_every_output_is_written() {
        let dir = scratch("all");
        let mut plan = Plan::new(&[]);
        let a = plan.file("-o", &dir.join("a.png"), Format::PNG).unwrap();
        let b = plan.file("--ids", &dir.join("b.json"), Format::JSON).unwrap();
        let a = a.bytes(b"png").unwrap();
        assert_eq!(names(&dir).len(), 2, "two temporaries, no output yet");
        drop(b); // the second output failed
        drop(a);
        drop(plan);
        assert!(names(&dir).is_empty(), "{:?}", names(&dir));

        let mut plan = Plan::new(&[]);
        let a = plan.file("-o", &dir.join("a.png"), Format::PNG).unwrap().bytes(b"png").unwrap();
        let b = plan.file("--ids", &dir.join("b.json"), Format::JSON).unwrap().bytes(b"{}").unwrap();
        plan.commit(vec![a, b]).unwrap();
        assert_eq!(names(&dir), ["a.png", "b.json"]);
    }

    #[test]
    fn a_created_folder_goes_again_unless_committed() {
        let dir = scratch("folder");
        let frames = dir.join("new/frames");
        let mut plan = Plan::new(&[]);
        plan.folder("-o", &frames).unwrap();
        let f = plan.file("-o", &frames.join("frame-0000.png"), Format::PNG).unwrap().bytes(b"x").unwrap();
        drop(f);
        drop(plan);
        assert!(names(&dir).is_empty());
    }

    #[test]
    fn inputs_twins_extensions_and_folders_are_refused() {
        let dir = scratch("refused");
        let input = dir.join("scene.ron");
        fs::write(&input, "()").unwrap();
        std::os::unix::fs::symlink(&input, dir.join("link.png")).unwrap();
        let mut plan = Plan::new(&[&input]);
        let e = plan.check("-o", &input, Format::PNG).unwrap_err().to_string();
        assert!(e.contains("is an input"), "{e}");
        let e = plan.check("-o", &dir.join("link.png"), Format::PNG).unwrap_err().to_string();
        assert!(e.contains("is an input"), "{e}");
        plan.check("-o", &dir.join("x.png"), Format::PNG).unwrap();
        let e = plan.check("--ids", &dir.join("./x.png"), Format::JSON).unwrap_err().to_string();
        assert!(e.contains("also the output of -o"), "{e}");
        let e = plan.check("-o", &dir.join("x.jpg"), Format::PNG).unwrap_err().to_string();
        assert!(e.contains(".jpg names another format"), "{e}");
        let e = plan.check("-o", &dir, Format::PNG).unwrap_err().to_string();
        assert!(e.contains("is a folder"), "{e}");
        let e = plan.check("-o", &dir.join("no/x.png"), Format::PNG).unwrap_err().to_string();
        assert!(e.contains("does not exist"), "{e}");
        plan.check("-o", Path::new("/dev/null"), Format::PNG).unwrap();
    }
}
