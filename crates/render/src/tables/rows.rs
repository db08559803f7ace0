//! Tables whose columns are declared once, by a row type.
//!
//! A row is a `#[derive(Serialize, Deserialize)]` struct: its field names (as
//! serde spells them, so `#[serde(rename = "slope_N_per_deg")]` works) are the
//! columns in declaration order, and each field is one cell: numbers (any
//! integer or float, NaN included) become [`Cell::Number`], strings
//! [`Cell::Text`], `None` [`Cell::Missing`]. [`Table::rows`] reads a table back
//! into its row type, so the report and the tests look at a table through the
//! same struct the step filled.
//!
//! Written here rather than taken from a crate: serde's data formats (serde_json,
//! csv) either lose what a table needs (serde_json maps NaN to null and sorts
//! keys; csv yields text, not typed cells), and the mapping of one flat struct
//! to cells and back is small.

use super::{Cell, Column, Precision, Table};
use serde::de::{self, DeserializeOwned, IntoDeserializer, Visitor};
use serde::ser::{self, Impossible, Serialize};
use std::fmt;

/// Why a row type does not fit a table.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RowError(pub String);

impl fmt::Display for RowError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for RowError {}

impl ser::Error for RowError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        RowError(msg.to_string())
    }
}

impl de::Error for RowError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        RowError(msg.to_string())
    }
}

impl Table {
    /// A table with one row per element of `rows` and the columns of `R`
    /// (shown as [`Precision::Plain`]; set precisions with
    /// [`Table::with_precision`]).
    ///
    /// # Panics
    /// If `R` is not a struct of numbers, strings and options of them (a
    /// programming error in a step, caught by every run of it).
    pub fn from_rows<R: Serialize + DeserializeOwned>(
        caption: impl Into<String>,
        rows: &[R],
    ) -> Self {
        let columns = columns_of::<R>();
        let mut table = Table {
            caption: caption.into(),
            columns: columns
                .iter()
                .map(|c| Column {
                    name: (*c).to_owned(),
                    display: Precision::Plain,
                })
                .collect(),
            rows: Vec::with_capacity(rows.len()),
            notes: Vec::new(),
        };
        for row in rows {
            let mut cells = RowSerializer { cells: Vec::new() };
            row.serialize(&mut cells)
                .unwrap_or_else(|e| panic!("table `{}`: {e}", table.caption));
            table.push(cells.cells);
        }
        table
    }

    /// The rows read back into `R`, matching columns by name (extra columns
    /// are ignored; a missing one is an error unless the field is an `Option`).
    pub fn rows<R: DeserializeOwned>(&self) -> Result<Vec<R>, RowError> {
        self.rows
            .iter()
            .enumerate()
            .map(|(i, row)| {
                let fields = self
                    .columns
                    .iter()
                    .zip(row)
                    .map(|(c, cell)| (c.name.as_str(), CellDeserializer(cell)));
                R::deserialize(de::value::MapDeserializer::new(fields))
                    .map_err(|e: RowError| RowError(format!("row {}: {e}", i + 1)))
            })
            .collect()
    }
}

/// The column names of row type `R`, in declaration order.
///
/// # Panics
/// If `R` does not deserialize from a struct (a programming error).
pub fn columns_of<R: DeserializeOwned>() -> &'static [&'static str] {
    /// Asks `R` for its field list and stops there.
    struct FieldNames<'a>(&'a mut &'static [&'static str]);
    impl<'de> de::Deserializer<'de> for FieldNames<'_> {
        type Error = RowError;
        fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, RowError> {
            Err(RowError("a table row must be a struct".into()))
        }
        fn deserialize_struct<V: Visitor<'de>>(
            self,
            _: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> Result<V::Value, RowError> {
            *self.0 = fields;
            Err(RowError("field names read".into()))
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
            bytes byte_buf option unit unit_struct newtype_struct seq tuple
            tuple_struct map enum identifier ignored_any
        }
    }
    let mut fields: &'static [&'static str] = &[];
    let _ = R::deserialize(FieldNames(&mut fields));
    assert!(
        !fields.is_empty(),
        "`{}` is not a table row (a struct with named fields)",
        std::any::type_name::<R>()
    );
    fields
}

/// `Serializer` methods that reject their value with `$error()`.
macro_rules! reject {
    ($ok:ty, $error:ident: $($method:ident($ty:ty))*) => {
        $(fn $method(self, _: $ty) -> Result<$ok, RowError> {
            $error()
        })*
    };
}

/// `Serializer` methods that turn an integer into a number cell.
macro_rules! integer_cell {
    ($($method:ident($ty:ty))*) => {
        $(fn $method(self, v: $ty) -> Result<Cell, RowError> {
            Ok(Cell::Number(v as f64))
        })*
    };
}

/// Collects one struct's fields as cells.
struct RowSerializer {
    cells: Vec<Cell>,
}

impl ser::Serializer for &mut RowSerializer {
    type Ok = ();
    type Error = RowError;
    type SerializeStruct = Self;
    type SerializeSeq = Impossible<(), RowError>;
    type SerializeTuple = Impossible<(), RowError>;
    type SerializeTupleStruct = Impossible<(), RowError>;
    type SerializeTupleVariant = Impossible<(), RowError>;
    type SerializeMap = Impossible<(), RowError>;
    type SerializeStructVariant = Impossible<(), RowError>;

    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, RowError> {
        Ok(self)
    }

    reject! { (), not_a_struct:
        serialize_bool(bool) serialize_i8(i8) serialize_i16(i16) serialize_i32(i32)
        serialize_i64(i64) serialize_u8(u8) serialize_u16(u16) serialize_u32(u32)
        serialize_u64(u64) serialize_f32(f32) serialize_f64(f64) serialize_char(char)
        serialize_str(&str)
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<(), RowError> {
        not_a_struct()
    }
    fn serialize_none(self) -> Result<(), RowError> {
        not_a_struct()
    }
    fn serialize_some<T: ?Sized + Serialize>(self, _: &T) -> Result<(), RowError> {
        not_a_struct()
    }
    fn serialize_unit(self) -> Result<(), RowError> {
        not_a_struct()
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), RowError> {
        not_a_struct()
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<(), RowError> {
        not_a_struct()
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: &T,
    ) -> Result<(), RowError> {
        not_a_struct()
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<(), RowError> {
        not_a_struct()
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, RowError> {
        not_a_struct()
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, RowError> {
        not_a_struct()
    }
    fn serialize_tuple_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleStruct, RowError> {
        not_a_struct()
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, RowError> {
        not_a_struct()
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, RowError> {
        not_a_struct()
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, RowError> {
        not_a_struct()
    }
}

fn not_a_struct<T>() -> Result<T, RowError> {
    Err(RowError("a table row must be a struct".into()))
}

impl ser::SerializeStruct for &mut RowSerializer {
    type Ok = ();
    type Error = RowError;

    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), RowError> {
        let cell = value
            .serialize(CellSerializer)
            .map_err(|e| RowError(format!("column `{key}`: {e}")))?;
        self.cells.push(cell);
        Ok(())
    }

    fn end(self) -> Result<(), RowError> {
        Ok(())
    }
}

/// One field → one cell.
struct CellSerializer;

fn not_a_cell<T>() -> Result<T, RowError> {
    Err(RowError(
        "a cell must be a number, a string, a unit enum variant or an option of them".into(),
    ))
}

impl ser::Serializer for CellSerializer {
    type Ok = Cell;
    type Error = RowError;
    type SerializeSeq = Impossible<Cell, RowError>;
    type SerializeTuple = Impossible<Cell, RowError>;
    type SerializeTupleStruct = Impossible<Cell, RowError>;
    type SerializeTupleVariant = Impossible<Cell, RowError>;
    type SerializeMap = Impossible<Cell, RowError>;
    type SerializeStruct = Impossible<Cell, RowError>;
    type SerializeStructVariant = Impossible<Cell, RowError>;

    fn serialize_bool(self, _: bool) -> Result<Cell, RowError> {
        not_a_cell()
    }
    integer_cell! {
        serialize_i8(i8) serialize_i16(i16) serialize_i32(i32) serialize_i64(i64)
        serialize_u8(u8) serialize_u16(u16) serialize_u32(u32) serialize_u64(u64)
    }
    fn serialize_f64(self, v: f64) -> Result<Cell, RowError> {
        Ok(Cell::Number(v))
    }
    fn serialize_f32(self, v: f32) -> Result<Cell, RowError> {
        Ok(Cell::Number(f64::from(v)))
    }
    fn serialize_char(self, v: char) -> Result<Cell, RowError> {
        Ok(Cell::Text(v.to_string()))
    }
    fn serialize_str(self, v: &str) -> Result<Cell, RowError> {
        Ok(Cell::Text(v.to_owned()))
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<Cell, RowError> {
        not_a_cell()
    }
    fn serialize_none(self) -> Result<Cell, RowError> {
        Ok(Cell::Missing)
    }
    fn serialize_some<T: ?Sized + Serialize>(self, v: &T) -> Result<Cell, RowError> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<Cell, RowError> {
        Ok(Cell::Missing)
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<Cell, RowError> {
        Ok(Cell::Missing)
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
    ) -> Result<Cell, RowError> {
        Ok(Cell::Text(variant.to_owned()))
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<Cell, RowError> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<Cell, RowError> {
        not_a_cell()
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, RowError> {
        not_a_cell()
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, RowError> {
        not_a_cell()
    }
    fn serialize_tuple_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleStruct, RowError> {
        not_a_cell()
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, RowError> {
        not_a_cell()
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, RowError> {
        not_a_cell()
    }
    fn serialize_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStruct, RowError> {
        not_a_cell()
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, RowError> {
        not_a_cell()
    }
}

/// One cell → one field.
struct CellDeserializer<'a>(&'a Cell);

impl<'de> IntoDeserializer<'de, RowError> for CellDeserializer<'_> {
    type Deserializer = Self;
    fn into_deserializer(self) -> Self {
        self
    }
}

impl<'de> de::Deserializer<'de> for CellDeserializer<'_> {
    type Error = RowError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, RowError> {
        match self.0 {
            Cell::Number(x) => visitor.visit_f64(*x),
            Cell::Text(s) => visitor.visit_str(s),
            Cell::Missing => visitor.visit_none(),
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, RowError> {
        match self.0 {
            Cell::Missing => visitor.visit_none(),
            _ => visitor.visit_some(self),
        }
    }

    /// Integer fields: the cell's number, if it is whole.
    fn deserialize_u64<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, RowError> {
        match self.0 {
            Cell::Number(x) if x.fract() == 0.0 && *x >= 0.0 => visitor.visit_u64(*x as u64),
            _ => self.deserialize_any(visitor),
        }
    }

    fn deserialize_i64<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, RowError> {
        match self.0 {
            Cell::Number(x) if x.fract() == 0.0 => visitor.visit_i64(*x as i64),
            _ => self.deserialize_any(visitor),
        }
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _: &'static str,
        _: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, RowError> {
        match self.0 {
            Cell::Text(s) => visitor.visit_enum(s.as_str().into_deserializer()),
            _ => Err(de::Error::custom("expected the text of an enum variant")),
        }
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i128 u8 u16 u32 u128 f32 f64 char str string
        bytes byte_buf unit unit_struct newtype_struct seq tuple
        tuple_struct map struct identifier ignored_any
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, PartialEq, serde::Serialize, Deserialize)]
    #[serde(rename_all = "snake_case")]
    enum Statistic {
        Slope,
        Mean,
    }

    #[derive(Debug, PartialEq, serde::Serialize, Deserialize)]
    struct SlopeRow {
        statistic: Statistic,
        beta_deg: Option<f64>,
        #[serde(rename = "slope_N_per_deg")]
        slope: f64,
        runs: usize,
        label: String,
    }

    fn rows() -> Vec<SlopeRow> {
        vec![
            SlopeRow {
                statistic: Statistic::Slope,
                beta_deg: Some(-5.0),
                slope: 0.52104,
                runs: 4,
                label: "a,b".into(),
            },
            SlopeRow {
                statistic: Statistic::Mean,
                beta_deg: None,
                slope: f64::NAN,
                runs: 0,
                label: String::new(),
            },
        ]
    }

    #[test]
    fn columns_come_from_the_type_in_declaration_order() {
        assert_eq!(
            columns_of::<SlopeRow>(),
            ["statistic", "beta_deg", "slope_N_per_deg", "runs", "label"]
        );
        let empty = Table::from_rows::<SlopeRow>("none", &[]);
        assert_eq!(
            empty.to_csv(),
            "statistic,beta_deg,slope_N_per_deg,runs,label\n"
        );
    }

    #[test]
    fn the_same_cells_as_a_positional_table() {
        let mut positional = Table::new(
            "t",
            &["statistic", "beta_deg", "slope_N_per_deg", "runs", "label"],
        );
        positional.push(vec![
            "slope".into(),
            (-5.0).into(),
            0.52104.into(),
            4usize.into(),
            "a,b".into(),
        ]);
        positional.push(vec![
            "mean".into(),
            Cell::Missing,
            f64::NAN.into(),
            0usize.into(),
            "".into(),
        ]);
        let typed = Table::from_rows("t", &rows());
        assert_eq!(typed.to_csv(), positional.to_csv());
        assert_eq!(typed.to_markdown(), positional.to_markdown());
    }

    #[test]
    fn rows_read_back_into_their_type() {
        let back: Vec<SlopeRow> = Table::from_rows("t", &rows()).rows().unwrap();
        assert_eq!(back[0], rows()[0]);
        assert!(back[1].slope.is_nan() && back[1].beta_deg.is_none());
        #[derive(Debug, Deserialize)]
        struct Wrong {
            #[allow(dead_code)]
            missing_column: f64,
        }
        let err = Table::from_rows("t", &rows()).rows::<Wrong>().unwrap_err();
        assert!(
            err.0.contains("row 1") && err.0.contains("missing_column"),
            "{err}"
        );
    }
}
