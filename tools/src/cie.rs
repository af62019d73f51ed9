//! `chiaro colour dominant | gamut | xyz-to-xy | xy-to-xyz`: the CIE chromaticity diagram's
//! questions on the command line.
//!
//! - `dominant X Y [--white C|D65|E|x,y] [--json]`: the dominant (or complementary) wavelength
//!   and excitation purity of chromaticity (X, Y), Illuminant C by default. JSON:
//!   `{"kind": "dominant" | "complementary" | "none", "wavelength_nm": f | null, "purity": f,
//!   "outside_locus": bool, "nearest_tabulated_nm": f | null}` — the last is the tabulated row
//!   nearest to the locus point, colour-science's convention (which also negates it for a
//!   complementary wavelength); `wavelength_nm` is interpolated along the crossed segment. The white point itself is kind `none`, `wavelength_nm` null,
//!   purity 0, with a `message`, exit 0. A colour outside the spectral locus gets its
//!   wavelength and a purity above 1, and `outside_locus: true` (text: a note says so).
//! - `gamut X Y --primaries cie-rgb|ntsc [--json]`: `{"inside": bool}`.
//! - `xyz-to-xy X Y Z [--json]`: `x y Y` (`{"x": .., "y": .., "Y": ..}`).
//! - `xy-to-xyz x y Y [--json]`: `X Y Z` (`{"X": .., "Y": .., "Z": ..}`).
//!
//! Bad input — a chromaticity outside [0, 1], x + y > 1, NaN or inf, a negative X, Y, Z or
//! luminance, black (X + Y + Z = 0), y = 0, an X or Z past the largest double, a malformed or
//! outside `--white` — is one line naming the field, exit 2. Numbers print short (`1e308`).

use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use chiaro::colour::cie::{self, Dominance, Gamut, RgbSystem, WhitePoint, Xyy};
use chiaro::number::Short;
use chiaro::trace::NoTrace;
use glam::{DVec2, DVec3};

/// Arguments of `chiaro colour dominant`.
#[derive(clap::Args)]
pub struct DominantArgs {
    /// The chromaticity x.
    #[arg(allow_hyphen_values = true)]
    x: String,
    /// The chromaticity y.
    #[arg(allow_hyphen_values = true)]
    y: String,
    /// The white point: C (default), D65, E, or x,y.
    #[arg(long, default_value = "C")]
    white: String,
    /// One JSON object on stdout.
    #[arg(long)]
    json: bool,
}

/// Arguments of `chiaro colour gamut`.
#[derive(clap::Args)]
pub struct GamutArgs {
    /// The chromaticity x.
    #[arg(allow_hyphen_values = true)]
    x: String,
    /// The chromaticity y.
    #[arg(allow_hyphen_values = true)]
    y: String,
    /// The gamut's primaries, from the notes' table: cie-rgb or ntsc.
    #[arg(long)]
    primaries: String,
    /// One JSON object on stdout.
    #[arg(long)]
    json: bool,
}

/// Arguments of `chiaro colour xyz-to-xy` and `xy-to-xyz`: three numbers.
#[derive(clap::Args)]
pub struct TripleArgs {
    /// The three values.
    #[arg(value_name = "A B C", num_args = 0.., allow_negative_numbers = true)]
    values: Vec<String>,
    /// One JSON object on stdout.
    #[arg(long)]
    json: bool,
}

/// A finite number, or an error naming the field.
fn number(text: &str, field: &str) -> Result<f64> {
    let v: f64 = text.trim().parse().map_err(|_| anyhow::anyhow!("{field} = {text:?} is not a number"))?;
    if !v.is_finite() {
        bail!("{field} must be a finite number, got {text}");
    }
    Ok(v)
}

fn chromaticity(x: &str, y: &str) -> Result<DVec2> {
    Ok(cie::check_chromaticity(number(x, "x")?, number(y, "y")?)?)
}

/// The RGB system named on the command line (`--rgb-system`): ntsc or cie-rgb.
pub fn rgb_system(name: &str) -> Result<RgbSystem> {
    match name.to_ascii_lowercase().as_str() {
        "ntsc" => Ok(RgbSystem::NTSC),
        "cie-rgb" => Ok(RgbSystem::CIE_RGB),
        other => bail!("--rgb-system: unknown RGB system {other:?} (known: ntsc, cie-rgb)"),
    }
}

fn num(v: f64) -> String {
    serde_json::to_string(&v).unwrap_or_else(|_| "null".to_owned())
}

/// `chiaro colour dominant`.
pub fn dominant(args: DominantArgs) -> Result<ExitCode> {
    let xy = chromaticity(&args.x, &args.y)?;
    let white: WhitePoint = args.white.parse().context("--white")?;
    let d = cie::dominant_wavelength(xy, white, &mut NoTrace)?;
    let message = match d {
        Dominance::White => {
            Some(format!("the colour is the white point {white}: it has no dominant wavelength (purity 0)"))
        }
        _ if d.outside_locus() => Some(format!(
            "purity {} > 1: the colour lies outside the spectral locus (not a visible colour)",
            d.purity()
        )),
        _ => None,
    };
    if args.json {
        let wavelength = d.wavelength_nm().map_or_else(|| "null".to_owned(), num);
        let tabulated = d
            .spectral_point()
            .map_or_else(|| "null".to_owned(), |p| num(cie::locus::nearest_tabulated_nm(p)));
        let mut s = format!(
            "{{\"kind\": \"{}\", \"wavelength_nm\": {wavelength}, \"purity\": {}, \"outside_locus\": {}, \"nearest_tabulated_nm\": {tabulated}",
            d.kind(),
            num(d.purity()),
            d.outside_locus()
        );
        if let Some(m) = &message {
            s.push_str(&format!(", \"message\": {}", serde_json::to_string(m)?));
        }
        s.push('}');
        println!("{s}");
    } else {
        match d {
            Dominance::White => {}
            Dominance::Dominant { wavelength_nm, purity, .. } => {
                println!("dominant wavelength {wavelength_nm} nm, purity {purity}")
            }
            Dominance::Complementary { wavelength_nm, purity, .. } => println!(
                "complementary wavelength {wavelength_nm} nm, purity {purity} (the colour lies between the white point and the purple line)"
            ),
        }
        if let Some(m) = message {
            println!("{m}");
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// `chiaro colour gamut`.
pub fn gamut(args: GamutArgs) -> Result<ExitCode> {
    let xy = chromaticity(&args.x, &args.y)?;
    let g = match args.primaries.to_ascii_lowercase().as_str() {
        "cie-rgb" => Gamut::CIE_RGB,
        "ntsc" => Gamut::NTSC,
        other => bail!("--primaries: unknown primaries {other:?} (known: cie-rgb, ntsc)"),
    };
    let inside = g.contains(xy, &mut NoTrace);
    if args.json {
        println!("{{\"inside\": {inside}}}");
    } else {
        println!("{} the {} gamut", if inside { "inside" } else { "outside" }, g.name);
    }
    Ok(ExitCode::SUCCESS)
}

fn triple(args: &TripleArgs, fields: [&str; 3], command: &str) -> Result<[f64; 3]> {
    if args.values.len() != 3 {
        bail!("{command} takes 3 values ({}), got {}", fields.join(", "), args.values.len());
    }
    let mut out = [0.0; 3];
    for ((v, text), field) in out.iter_mut().zip(&args.values).zip(fields) {
        *v = number(text, field)?;
    }
    Ok(out)
}

/// `chiaro colour xyz-to-xy`.
pub fn xyz_to_xy(args: TripleArgs) -> Result<ExitCode> {
    let v = triple(&args, ["X", "Y", "Z"], "xyz-to-xy")?;
    for (field, value) in ["X", "Y", "Z"].into_iter().zip(v) {
        if value < 0.0 {
            bail!("{field} must not be negative, got {}", Short(value));
        }
    }
    let c = cie::xyz_to_xyy(DVec3::from_array(v), &mut NoTrace)?;
    if args.json {
        println!("{{\"x\": {}, \"y\": {}, \"Y\": {}}}", num(c.x), num(c.y), num(c.luminance));
    } else {
        println!("{} {} {}", Short(c.x), Short(c.y), Short(c.luminance));
    }
    Ok(ExitCode::SUCCESS)
}

/// `chiaro colour xy-to-xyz`.
pub fn xy_to_xyz(args: TripleArgs) -> Result<ExitCode> {
    let v = triple(&args, ["x", "y", "Y"], "xy-to-xyz")?;
    let xy = cie::check_chromaticity(v[0], v[1])?;
    if v[2] < 0.0 {
        bail!("Y must not be negative, got {}", Short(v[2]));
    }
    let xyz = cie::xyy_to_xyz(Xyy { x: xy.x, y: xy.y, luminance: v[2] }, &mut NoTrace)?;
    if args.json {
        println!("{{\"X\": {}, \"Y\": {}, \"Z\": {}}}", num(xyz.x), num(xyz.y), num(xyz.z));
    } else {
        println!("{} {} {}", Short(xyz.x), Short(xyz.y), Short(xyz.z));
    }
    Ok(ExitCode::SUCCESS)
}
