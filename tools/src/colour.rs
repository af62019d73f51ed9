//! `chiaro colour ...`: conversions between the colour models and the CIE diagram's questions.
//!
//! `chiaro colour convert --from M --to M A B C [--json]`: the values in `M`'s letter order
//! (HLS is H, L, S), hue in degrees. Text output: the three values on one line; `--json`: one
//! object `{"model": "hsv", "values": [h, s, v]}`. Bad input (a value that is not a number,
//! NaN, inf, a component outside its range, the wrong number of values, an unknown model) is
//! one line naming the problem, exit 2. A hue is wrapped into [0, 360) instead; YIQ's ranges
//! are Y in [0, 1], I in [−0.596, 0.596], Q in [−0.523, 0.523] (`yiq-colour-science`: I in
//! [−0.595716, 0.595716], Q in [−0.522591, 0.522591]), and the triple must also map into the
//! RGB cube. XYZ (X, Y, Z, the white at Y = 1; X and Z in [0, 2]) and xyY go through an RGB
//! system: NTSC with Illuminant C, or `--rgb-system cie-rgb` (white E); a colour outside the
//! system's gamut is refused, naming the RGB channel that would leave the cube.
//!
//! The CIE diagram's subcommands (`dominant`, `gamut`, `xyz-to-xy`, `xy-to-xyz`) are in `cie.rs`.

use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use chiaro::colour::{self, Model};
use chiaro::trace::NoTrace;

/// The `colour` subcommands.
#[derive(clap::Subcommand)]
pub enum ColourCommand {
    /// Convert a colour between two models (rgb cmy hsv hls hls-tektronix yiq yiq-colour-science
    /// xyz xyy).
    Convert(ConvertArgs),
    /// The dominant (or complementary) wavelength and excitation purity of a chromaticity.
    Dominant(crate::cie::DominantArgs),
    /// Whether a chromaticity lies in the gamut of the CIE RGB or NTSC primaries.
    Gamut(crate::cie::GamutArgs),
    /// XYZ to chromaticity: X Y Z → x y Y.
    XyzToXy(crate::cie::TripleArgs),
    /// Chromaticity to XYZ: x y Y → X Y Z.
    XyToXyz(crate::cie::TripleArgs),
}

/// Arguments of `chiaro colour convert`.
#[derive(clap::Args)]
pub struct ConvertArgs {
    /// The model of the values: rgb, cmy, hsv, hls, hls-tektronix, yiq (NTSC, Foley et al.),
    /// yiq-colour-science (the colour-science library's matrix), xyz, xyy.
    #[arg(long, value_name = "M")]
    from: String,
    /// The model to convert to.
    #[arg(long, value_name = "M")]
    to: String,
    /// One object `{"model": .., "values": [..]}` on stdout.
    #[arg(long)]
    json: bool,
    /// The RGB system that XYZ and xyY go through: ntsc (Illuminant C, the default) or cie-rgb (white E).
    #[arg(long, default_value = "ntsc")]
    rgb_system: String,
    /// The three values, in the model's letter order (HLS is H, L, S), hue in degrees.
    /// Anything starting with a hyphen is a value (`-30 1 1`, `-inf` is refused as not finite
    /// rather than taken for a flag); a `--` before the values is allowed.
    #[arg(value_name = "A B C", num_args = 0.., allow_hyphen_values = true)]
    values: Vec<String>,
}

/// Runs a `colour` subcommand.
pub fn run(cmd: ColourCommand) -> Result<ExitCode> {
    match cmd {
        ColourCommand::Convert(args) => convert(args),
        ColourCommand::Dominant(args) => crate::cie::dominant(args),
        ColourCommand::Gamut(args) => crate::cie::gamut(args),
        ColourCommand::XyzToXy(args) => crate::cie::xyz_to_xy(args),
        ColourCommand::XyToXyz(args) => crate::cie::xy_to_xyz(args),
    }
}

fn model(name: &str, flag: &str) -> Result<Model> {
    name.parse::<Model>().with_context(|| format!("--{flag}"))
}

/// `chiaro colour convert`.
fn convert(args: ConvertArgs) -> Result<ExitCode> {
    let from = model(&args.from, "from")?;
    let to = model(&args.to, "to")?;
    let letters = from.letters();
    // `allow_hyphen_values` (so that `-inf` is a value, refused as not finite, rather than an
    // unknown flag) also takes a `--` separator and the options written after the values as
    // values: give them back their meaning. None of them is a number, so no value is lost.
    let mut as_json = args.json;
    let mut rgb_system = args.rgb_system.clone();
    let mut given: Vec<&String> = Vec::new();
    let mut tokens = args.values.iter().enumerate();
    while let Some((i, token)) = tokens.next() {
        match token.as_str() {
            "--" if i == 0 => {}
            "--json" => as_json = true,
            "--rgb-system" => {
                rgb_system = tokens.next().map(|(_, v)| v.clone()).context("--rgb-system needs a value")?;
            }
            t if t.starts_with("--rgb-system=") => rgb_system = t["--rgb-system=".len()..].to_owned(),
            _ => given.push(token),
        }
    }
    if given.len() != 3 {
        bail!("{} takes 3 values ({}), got {}", from.name(), letters.join(", "), given.len());
    }
    let mut values = [0.0; 3];
    for ((v, text), letter) in values.iter_mut().zip(given).zip(letters) {
        *v = text
            .trim()
            .parse::<f64>()
            .map_err(|_| anyhow::anyhow!("{} component {letter} = {text:?} is not a number", from.label()))?;
    }
    let system = crate::cie::rgb_system(&rgb_system)?;
    let out = colour::convert_in(from, to, values, system, &mut NoTrace)?;
    if as_json {
        println!("{}", json(to, out));
    } else {
        println!("{} {} {}", out[0], out[1], out[2]);
    }
    Ok(ExitCode::SUCCESS)
}

/// `{"model": "hsv", "values": [h, s, v]}`, a space after each colon and comma (the interface scripts read).
fn json(model: Model, values: [f64; 3]) -> String {
    let num = |v: f64| serde_json::to_string(&v).unwrap_or_else(|_| "null".to_owned());
    format!(
        "{{\"model\": {}, \"values\": [{}, {}, {}]}}",
        serde_json::to_string(model.name()).unwrap_or_default(),
        num(values[0]),
        num(values[1]),
        num(values[2])
    )
}
