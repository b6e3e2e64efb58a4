//! Table columns read off a type: the field names serde sees for a struct,
//! so that every CSV the crate writes has its header even when it has no
//! rows, and no list of column names is kept beside the struct.

use serde::Deserialize;
use serde::de::{self, Visitor};

/// The field names of struct `T`, in declaration order.
///
/// ```
/// #[derive(serde::Deserialize)]
/// struct Row { t_s: f64, ship_id: u64 }
/// assert_eq!(fairway::columns::of::<Row>(), ["t_s", "ship_id"]);
/// ```
pub fn of<'de, T: Deserialize<'de>>() -> &'static [&'static str] {
    let mut fields: &'static [&'static str] = &[];
    let _ = T::deserialize(FieldNames(&mut fields));
    fields
}

/// A deserializer that only records the field names of the struct asked
/// for, so that the columns are read off the type itself.
struct FieldNames<'a>(&'a mut &'static [&'static str]);

impl<'de> serde::Deserializer<'de> for FieldNames<'_> {
    type Error = de::value::Error;

    fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Self::Error> {
        Err(de::Error::custom("not a struct"))
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        _visitor: V,
    ) -> Result<V::Value, Self::Error> {
        *self.0 = fields;
        Err(de::Error::custom("field names recorded"))
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map enum identifier ignored_any
    }
}

/// `rows` as CSV bytes, with the header of `T` even when there are none.
pub fn csv_bytes<'de, T>(rows: &[T]) -> Result<Vec<u8>, csv::Error>
where
    T: serde::Serialize + Deserialize<'de>,
{
    let mut writer = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    writer.write_record(of::<T>())?;
    for row in rows {
        writer.serialize(row)?;
    }
    writer
        .into_inner()
        .map_err(|e| csv::Error::from(e.into_error()))
}

/// A number as a CSV cell: as `Display` writes it (`25`, `0.5`,
/// `0.0000001`), or empty when it is not finite (not measured, or
/// unbounded), never `NaN` or `inf`.
///
/// ```
/// use fairway::columns::number_cell;
/// assert_eq!(number_cell(0.5), "0.5");
/// assert_eq!(number_cell(f64::NAN), "");
/// assert_eq!(number_cell(f64::INFINITY), "");
/// ```
pub fn number_cell(value: f64) -> String {
    if value.is_finite() {
        value.to_string()
    } else {
        String::new()
    }
}
