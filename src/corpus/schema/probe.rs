//! The shape of a type read from its own `Deserialize`: a deserializer that answers every
//! request with what was asked for (a struct and its fields, an enum and its variants, a
//! number, a list of ..), walking down a path of field and variant names. The case reference
//! is written from these answers, so it cannot disagree with what the loader accepts.

use std::fmt;

use serde::de::{
    self, DeserializeSeed, Deserializer, EnumAccess, Expected, IntoDeserializer, MapAccess, SeqAccess,
    VariantAccess, Visitor,
};

/// What a type is, as its `Deserialize` asks for it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Shape {
    /// A struct (or a struct variant) and its fields, in order.
    Struct(&'static [&'static str]),
    /// An enum and its variants.
    Enum(&'static [&'static str]),
    /// A float.
    Number,
    /// An integer.
    Integer,
    /// A string.
    Text,
    /// A character.
    Char,
    /// `true` or `false`.
    Bool,
    /// A unit, or a variant that holds nothing.
    Unit,
    /// A list of these.
    List(Box<Shape>),
    /// These, or `None` (RON lets `Some(..)` be left out).
    Optional(Box<Shape>),
    /// A tuple of this many, the first of this shape.
    Tuple(usize, Box<Shape>),
    /// A hand-written `Deserialize`: what its visitor says it expects.
    Custom(String),
    /// The path does not lead anywhere (a name that is not a field or variant there).
    Missing(String),
}

/// The shape of the value of `T` at `path` (field names and variant names; lists, options
/// and tuples are passed through).
pub(crate) fn shape_of<'de, T: de::Deserialize<'de>>(path: &[&str]) -> Shape {
    match T::deserialize(Prober { path }) {
        Ok(_) => Shape::Missing("a value was made".to_owned()),
        Err(Found(shape)) => shape,
    }
}

/// The answer, carried out as the error that stops the deserialization.
#[derive(Debug)]
struct Found(Shape);

impl fmt::Display for Found {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}", self.0)
    }
}

impl std::error::Error for Found {}

impl de::Error for Found {
    fn custom<M: fmt::Display>(message: M) -> Self {
        Found(Shape::Missing(message.to_string()))
    }
}

fn found<V>(shape: Shape) -> Result<V, Found> {
    Err(Found(shape))
}

/// What a visitor expects, in its own words.
fn expecting(visitor: &dyn Expected) -> String {
    format!("{visitor}")
}

/// The methods that answer with a shape of their own.
macro_rules! leaves {
    ($($method:ident => $shape:ident),* $(,)?) => {
        $(fn $method<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Found> {
            found(Shape::$shape)
        })*
    };
}

struct Prober<'p> {
    path: &'p [&'p str],
}

impl<'de> Deserializer<'de> for Prober<'_> {
    type Error = Found;

    fn deserialize_any<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        found(Shape::Custom(expecting(&v)))
    }
    leaves! {
        deserialize_bool => Bool,
        deserialize_i8 => Integer, deserialize_i16 => Integer, deserialize_i32 => Integer, deserialize_i64 => Integer,
        deserialize_u8 => Integer, deserialize_u16 => Integer, deserialize_u32 => Integer, deserialize_u64 => Integer,
        deserialize_f32 => Number, deserialize_f64 => Number,
        deserialize_char => Char, deserialize_str => Text, deserialize_string => Text,
    }
    fn deserialize_bytes<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        found(Shape::Custom(expecting(&v)))
    }
    fn deserialize_byte_buf<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        found(Shape::Custom(expecting(&v)))
    }
    fn deserialize_option<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        let at_end = self.path.is_empty();
        v.visit_some(self)
            .map_err(|Found(s)| Found(if at_end { wrap(s, |s| Shape::Optional(Box::new(s))) } else { s }))
    }
    fn deserialize_unit<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Found> {
        found(Shape::Unit)
    }
    fn deserialize_unit_struct<V: Visitor<'de>>(self, _: &'static str, _: V) -> Result<V::Value, Found> {
        found(Shape::Unit)
    }
    fn deserialize_newtype_struct<V: Visitor<'de>>(self, _: &'static str, v: V) -> Result<V::Value, Found> {
        v.visit_newtype_struct(self)
    }
    fn deserialize_seq<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        v.visit_seq(Elements { path: self.path, len: None, skip: 0 })
    }
    fn deserialize_tuple<V: Visitor<'de>>(self, len: usize, v: V) -> Result<V::Value, Found> {
        v.visit_seq(Elements::tuple(self.path, len))
    }
    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        _: &'static str,
        len: usize,
        v: V,
    ) -> Result<V::Value, Found> {
        v.visit_seq(Elements::tuple(self.path, len))
    }
    fn deserialize_map<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        found(Shape::Custom(expecting(&v)))
    }
    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _: &'static str,
        fields: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, Found> {
        into_struct(self.path, fields, v)
    }
    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _: &'static str,
        variants: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, Found> {
        match self.path.split_first() {
            None => found(Shape::Enum(variants)),
            Some((name, rest)) if variants.contains(name) => v.visit_enum(Chosen { name, rest }),
            Some((name, _)) => found(Shape::Missing(format!("no variant {name}"))),
        }
    }
    fn deserialize_identifier<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        found(Shape::Custom(expecting(&v)))
    }
    fn deserialize_ignored_any<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        found(Shape::Custom(expecting(&v)))
    }
}

/// A shape found inside a list, option or tuple at the end of the path, wrapped; a missing
/// path stays missing. (On the way to a deeper shape they are passed through.)
fn wrap(s: Shape, f: impl FnOnce(Shape) -> Shape) -> Shape {
    if let Shape::Missing(_) = s { s } else { f(s) }
}

/// A struct at the end of the path answers with its fields; else the path's next name is
/// the one field given to the struct's visitor.
fn into_struct<'de, V: Visitor<'de>>(
    path: &[&str],
    fields: &'static [&'static str],
    v: V,
) -> Result<V::Value, Found> {
    match path.split_first() {
        None => found(Shape::Struct(fields)),
        Some((name, rest)) if fields.contains(name) => v.visit_map(OneField { name, rest, given: false }),
        Some((name, _)) => found(Shape::Missing(format!("no field {name}"))),
    }
}

/// The names of a tuple's elements in a path: `["a", "1"]` is the second element of `a`.
pub(crate) const ELEMENTS: [&str; 8] = ["0", "1", "2", "3", "4", "5", "6", "7"];

/// A list's first element, or a tuple's element the path names (the first if none), probed;
/// the elements before it are filled with placeholder values.
struct Elements<'p> {
    path: &'p [&'p str],
    /// `None` for a list; a tuple's length, or 0 when the path picked one of its elements.
    len: Option<usize>,
    skip: usize,
}

impl<'p> Elements<'p> {
    fn tuple(path: &'p [&'p str], len: usize) -> Elements<'p> {
        match path
            .split_first()
            .and_then(|(first, rest)| Some((ELEMENTS.iter().position(|e| e == first)?, rest)))
        {
            Some((skip, rest)) => Elements { path: rest, len: Some(0), skip },
            None => Elements { path, len: Some(len), skip: 0 },
        }
    }
}

impl<'de> SeqAccess<'de> for Elements<'_> {
    type Error = Found;
    fn next_element_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<Option<T::Value>, Found> {
        if self.skip > 0 {
            self.skip -= 1;
            return seed.deserialize(Filler).map(Some);
        }
        let Found(shape) = match seed.deserialize(Prober { path: self.path }) {
            Ok(_) => return found(Shape::Missing("an element was made".to_owned())),
            Err(e) => e,
        };
        if !self.path.is_empty() || self.len == Some(0) {
            return found(shape); // the list or tuple is on the way to the shape asked for
        }
        found(wrap(shape, |s| match self.len {
            None => Shape::List(Box::new(s)),
            Some(n) => Shape::Tuple(n, Box::new(s)),
        }))
    }
}

/// A placeholder value (0, "", a tuple of them) for the elements before the one probed.
struct Filler;

impl<'de> Deserializer<'de> for Filler {
    type Error = Found;
    fn deserialize_any<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        found(Shape::Missing(format!("no placeholder for {}", expecting(&v))))
    }
    fn deserialize_i64<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        v.visit_i64(0)
    }
    fn deserialize_u64<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        v.visit_u64(0)
    }
    fn deserialize_f64<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        v.visit_f64(0.0)
    }
    fn deserialize_str<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        v.visit_str("")
    }
    fn deserialize_string<V: Visitor<'de>>(self, v: V) -> Result<V::Value, Found> {
        v.visit_str("")
    }
    fn deserialize_tuple<V: Visitor<'de>>(self, len: usize, v: V) -> Result<V::Value, Found> {
        v.visit_seq(Fill(len))
    }
    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        _: &'static str,
        len: usize,
        v: V,
    ) -> Result<V::Value, Found> {
        v.visit_seq(Fill(len))
    }
    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 u8 u16 u32 f32 char bytes byte_buf option unit unit_struct newtype_struct seq
        map struct enum identifier ignored_any i128 u128
    }
}

/// `n` placeholder elements.
struct Fill(usize);

impl<'de> SeqAccess<'de> for Fill {
    type Error = Found;
    fn next_element_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<Option<T::Value>, Found> {
        if self.0 == 0 {
            return Ok(None);
        }
        self.0 -= 1;
        seed.deserialize(Filler).map(Some)
    }
}

/// A map of one field, whose value is probed.
struct OneField<'p> {
    name: &'p str,
    rest: &'p [&'p str],
    given: bool,
}

impl<'de> MapAccess<'de> for OneField<'_> {
    type Error = Found;
    fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> Result<Option<K::Value>, Found> {
        if std::mem::replace(&mut self.given, true) {
            return Ok(None);
        }
        seed.deserialize(IntoDeserializer::<Found>::into_deserializer(self.name)).map(Some)
    }
    fn next_value_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<T::Value, Found> {
        seed.deserialize(Prober { path: self.rest })
    }
}

/// The variant the path names.
struct Chosen<'p> {
    name: &'p str,
    rest: &'p [&'p str],
}

impl<'de, 'p> EnumAccess<'de> for Chosen<'p> {
    type Error = Found;
    type Variant = Prober<'p>;
    fn variant_seed<T: DeserializeSeed<'de>>(self, seed: T) -> Result<(T::Value, Prober<'p>), Found> {
        let name = seed.deserialize(IntoDeserializer::<Found>::into_deserializer(self.name))?;
        Ok((name, Prober { path: self.rest }))
    }
}

impl<'de> VariantAccess<'de> for Prober<'_> {
    type Error = Found;
    fn unit_variant(self) -> Result<(), Found> {
        found(Shape::Unit)
    }
    fn newtype_variant_seed<T: DeserializeSeed<'de>>(self, seed: T) -> Result<T::Value, Found> {
        seed.deserialize(self)
    }
    fn tuple_variant<V: Visitor<'de>>(self, len: usize, v: V) -> Result<V::Value, Found> {
        v.visit_seq(Elements::tuple(self.path, len))
    }
    fn struct_variant<V: Visitor<'de>>(
        self,
        fields: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, Found> {
        into_struct(self.path, fields, v)
    }
}

/// The shape at `path` in words, as a case writes it: `(number, number, number)`,
/// `[(position: .., normal: ..), ..]`, `Hsv | Rgb | ..`; structs and variants are opened
/// `depth` levels down.
pub(crate) fn describe<'de, T: de::Deserialize<'de>>(path: &[&str], depth: usize) -> String {
    describe_shape::<T>(&shape_of::<T>(path), path, depth)
}

/// [`describe`] of a shape already found at `path`.
pub(crate) fn describe_shape<'de, T: de::Deserialize<'de>>(
    shape: &Shape,
    path: &[&str],
    depth: usize,
) -> String {
    words::<T>(shape, path, depth)
}

fn words<'de, 'p, T: de::Deserialize<'de>>(shape: &Shape, path: &[&'p str], depth: usize) -> String {
    let at = |name: &'p str| -> Vec<&'p str> { path.iter().copied().chain([name]).collect() };
    match shape {
        Shape::Number => "number".to_owned(),
        Shape::Integer => "integer".to_owned(),
        Shape::Text => "text".to_owned(),
        Shape::Char => "character".to_owned(),
        Shape::Bool => "true | false".to_owned(),
        Shape::Unit => "()".to_owned(),
        Shape::Custom(e) => e.clone(),
        Shape::Missing(why) => format!("? ({why})"),
        Shape::List(s) => format!("[{}, ..]", words::<T>(s, path, depth)),
        Shape::Optional(s) => format!("{} or None", words::<T>(s, path, depth)),
        Shape::Tuple(n, s) if *n > ELEMENTS.len() => format!("({n} × {})", words::<T>(s, path, depth)),
        Shape::Tuple(n, _) => {
            let each: Vec<String> = ELEMENTS[..*n].iter().map(|e| describe::<T>(&at(e), depth)).collect();
            format!("({})", each.join(", "))
        }
        Shape::Struct(fields) if depth == 0 => format!("({})", fields.join(", ")),
        Shape::Struct(fields) => {
            let each: Vec<String> =
                fields.iter().map(|f| format!("{f}: {}", describe::<T>(&at(f), depth - 1))).collect();
            format!("({})", each.join(", "))
        }
        Shape::Enum(variants) => {
            let each: Vec<String> = variants
                .iter()
                .map(|v| match shape_of::<T>(&at(v)) {
                    Shape::Unit => (*v).to_owned(),
                    _ if depth == 0 => format!("{v}(..)"),
                    inner => {
                        let body = words::<T>(&inner, &at(v), depth - 1);
                        if body.starts_with('(') { format!("{v}{body}") } else { format!("{v}({body})") }
                    }
                })
                .collect();
            each.join(" | ")
        }
    }
}
