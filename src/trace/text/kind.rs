//! A step's kind, read from its serde shape, and the step as one line of RON.

use std::fmt;

use serde::Serialize;
use serde::ser::{self, Impossible};

use crate::trace::Step;

/// The kind of a step: its family and its variant, as in `Z.DepthTest`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct StepKind {
    /// The family (`"Z"`, `"Painter"`, ...).
    pub family: &'static str,
    /// The step within it (`"DepthTest"`, `"Swap"`, ...).
    pub name: &'static str,
}

impl fmt::Display for StepKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.name.is_empty() {
            f.write_str(self.family)
        } else {
            write!(f, "{}.{}", self.family, self.name)
        }
    }
}

/// The kind of a step, read from its serde shape without allocating.
pub fn kind_of(step: &Step) -> StepKind {
    let family = variant_name(step).unwrap_or("?");
    let name = match step {
        Step::Colour(s) => variant_name(s),
        Step::Cie(s) => variant_name(s),
        Step::Scene(s) => variant_name(s),
        Step::Raster(s) => variant_name(s),
        Step::BackFace(s) => variant_name(s),
        Step::Z(s) => variant_name(s),
        Step::Painter(s) => variant_name(s),
        Step::Warnock(s) => variant_name(s),
        Step::Light(s) => variant_name(s),
        Step::Shade(s) => variant_name(s),
        Step::Halftone(s) => variant_name(s),
        Step::Motion(s) => variant_name(s),
        Step::Truncated { .. } => Some(""),
    };
    StepKind { family, name: name.unwrap_or("?") }
}

/// One step as one line of RON, e.g. `Z(DepthTest(x: 0, y: 0, polygon: 1, z: 3.0, ...))`.
pub fn step_line(step: &Step) -> String {
    let config = ron::ser::PrettyConfig::new()
        .compact_arrays(true)
        .compact_structs(true)
        .compact_maps(true)
        .new_line("")
        .indentor("");
    ron::ser::to_string_pretty(step, config).unwrap_or_else(|e| format!("<unprintable step: {e}>"))
}

/// Writes a trace as RON lines: one step per line, numbered from 0.
///
/// # Errors
///
/// The writer's error.
pub fn write_text(steps: &[Step], out: &mut impl fmt::Write) -> fmt::Result {
    let width = steps.len().max(1).to_string().len();
    for (i, step) in steps.iter().enumerate() {
        writeln!(out, "{i:>width$}  {}", step_line(step))?;
    }
    Ok(())
}

/// The name of the variant of an enum value, found by letting serde describe it.
fn variant_name<T: Serialize + ?Sized>(value: &T) -> Option<&'static str> {
    match value.serialize(VariantName) {
        Err(Found::Variant(name)) => Some(name),
        _ => None,
    }
}

/// Serde "errors" used as an early exit carrying the variant name.
#[derive(Debug)]
enum Found {
    Variant(&'static str),
    NotAnEnum,
}

impl fmt::Display for Found {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{self:?}")
    }
}

impl std::error::Error for Found {}

impl ser::Error for Found {
    fn custom<M: fmt::Display>(_msg: M) -> Self {
        Found::NotAnEnum
    }
}

struct VariantName;

macro_rules! not_an_enum {
    ($($method:ident($($ty:ty),*)),* $(,)?) => {
        $(fn $method(self, $(_: $ty),*) -> Result<Self::Ok, Found> { Err(Found::NotAnEnum) })*
    };
}

impl ser::Serializer for VariantName {
    type Ok = ();
    type Error = Found;
    type SerializeSeq = Impossible<(), Found>;
    type SerializeTuple = Impossible<(), Found>;
    type SerializeTupleStruct = Impossible<(), Found>;
    type SerializeTupleVariant = Impossible<(), Found>;
    type SerializeMap = Impossible<(), Found>;
    type SerializeStruct = Impossible<(), Found>;
    type SerializeStructVariant = Impossible<(), Found>;

    not_an_enum!(
        serialize_bool(bool),
        serialize_i8(i8),
        serialize_i16(i16),
        serialize_i32(i32),
        serialize_i64(i64),
        serialize_u8(u8),
        serialize_u16(u16),
        serialize_u32(u32),
        serialize_u64(u64),
        serialize_f32(f32),
        serialize_f64(f64),
        serialize_char(char),
        serialize_str(&str),
        serialize_bytes(&[u8]),
        serialize_none(),
        serialize_unit(),
        serialize_unit_struct(&'static str),
    );

    fn serialize_some<T: Serialize + ?Sized>(self, _: &T) -> Result<(), Found> {
        Err(Found::NotAnEnum)
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, v: &'static str) -> Result<(), Found> {
        Err(Found::Variant(v))
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), Found> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        v: &'static str,
        _: &T,
    ) -> Result<(), Found> {
        Err(Found::Variant(v))
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, Found> {
        Err(Found::NotAnEnum)
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, Found> {
        Err(Found::NotAnEnum)
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeTupleStruct, Found> {
        Err(Found::NotAnEnum)
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        v: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, Found> {
        Err(Found::Variant(v))
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, Found> {
        Err(Found::NotAnEnum)
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeStruct, Found> {
        Err(Found::NotAnEnum)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        v: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, Found> {
        Err(Found::Variant(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn truncated_step_has_a_kind_and_a_line() {
        let step = Step::Truncated { after: 3 };
        assert_eq!(kind_of(&step).to_string(), "Truncated");
        assert_eq!(step_line(&step), "Truncated(after: 3)");
    }
}
