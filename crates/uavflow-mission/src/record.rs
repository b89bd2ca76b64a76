//! A mission's own trace columns ([`Column`]) and the values of one interval or of the run's
//! summary ([`Record`]): named JSON values in a fixed order.

use serde::de::{MapAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use serde_json::Value;

/// One column a mission adds to the trace.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Column {
    /// Name in the CSV header and the JSON Lines `mission` object, such as `uav0_lane`.
    pub name: String,
    /// What the column holds, with its unit.
    pub doc: String,
}

impl Column {
    /// A column `name` holding what `doc` says.
    pub fn new(name: impl Into<String>, doc: impl Into<String>) -> Column {
        Column {
            name: name.into(),
            doc: doc.into(),
        }
    }
}

/// Named values in order (serialised as a JSON object with the same key order).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Record {
    fields: Vec<(String, Value)>,
}

impl Record {
    /// An empty record.
    pub fn new() -> Record {
        Record::default()
    }

    /// Appends `name` = `value`.
    pub fn push(&mut self, name: impl Into<String>, value: impl Into<Value>) {
        self.fields.push((name.into(), value.into()));
    }

    /// The fields in order.
    pub fn fields(&self) -> &[(String, Value)] {
        &self.fields
    }

    /// The value of `name`, if present.
    pub fn get(&self, name: &str) -> Option<&Value> {
        self.fields.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }

    /// Whether the record has no field.
    pub fn is_empty(&self) -> bool {
        self.fields.is_empty()
    }

    /// The names in order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.fields.iter().map(|(n, _)| n.as_str())
    }
}

impl Serialize for Record {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.fields.len()))?;
        for (k, v) in &self.fields {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

impl<'de> Deserialize<'de> for Record {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Record, D::Error> {
        struct Fields;
        impl<'de> Visitor<'de> for Fields {
            type Value = Record;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("an object of named values")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Record, A::Error> {
                let mut r = Record::new();
                while let Some((k, v)) = map.next_entry::<String, Value>()? {
                    r.fields.push((k, v));
                }
                Ok(r)
            }
        }
        d.deserialize_map(Fields)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_its_order_through_json() {
        let mut r = Record::new();
        r.push("zeta", 1.5);
        r.push("alpha", "x");
        r.push("mid", Value::Null);
        let text = serde_json::to_string(&r).unwrap();
        assert_eq!(text, r#"{"zeta":1.5,"alpha":"x","mid":null}"#);
        let back: Record = serde_json::from_str(&text).unwrap();
        assert_eq!(back, r);
        assert_eq!(back.names().collect::<Vec<_>>(), ["zeta", "alpha", "mid"]);
    }
}
