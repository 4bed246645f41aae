//! Scenes and noises persisted by the names the command line uses: typed in memory, and a
//! stored name the scenes crate does not know fails to load (the app then says so).

/// A registered [`stbn_scenes::Scene`] by name.
pub mod scene {
    use serde::{Deserialize, Deserializer, Serializer, de::Error};
    use stbn_scenes::Scene;

    /// Writes the name.
    pub fn serialize<S: Serializer>(s: &&'static dyn Scene, out: S) -> Result<S::Ok, S::Error> {
        out.serialize_str(s.name())
    }

    /// Reads a name of [`stbn_scenes::SCENES`].
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<&'static dyn Scene, D::Error> {
        let name = String::deserialize(d)?;
        parse(&name).map_err(D::Error::custom)
    }

    /// The scene named `name`.
    pub fn parse(name: &str) -> Result<&'static dyn Scene, String> {
        stbn_scenes::find_scene(name).map_err(|_| format!("'{name}' is not a scene"))
    }
}

/// Two [`stbn_scenes::NoiseKind`]s by name.
pub mod noises {
    use serde::{Deserialize, Deserializer, Serialize, Serializer, de::Error};
    use stbn_scenes::NoiseKind;

    /// Writes the names.
    pub fn serialize<S: Serializer>(n: &[NoiseKind; 2], out: S) -> Result<S::Ok, S::Error> {
        [n[0].name(), n[1].name()].serialize(out)
    }

    /// Reads two names the scenes crate parses.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[NoiseKind; 2], D::Error> {
        let [a, b] = <[String; 2]>::deserialize(d)?;
        let parse = |n: &str| {
            n.parse::<NoiseKind>()
                .map_err(|e| D::Error::custom(e.to_string()))
        };
        Ok([parse(&a)?, parse(&b)?])
    }
}

#[cfg(test)]
mod tests {
    use crate::views::PlayerSettings;

    #[test]
    fn names_round_trip_and_a_bad_one_is_refused_naming_it() {
        let s = PlayerSettings::default();
        let json = serde_json::to_string(&s).unwrap();
        assert!(
            json.contains("\"transparency\"") && json.contains("\"stbn\""),
            "{json}"
        );
        let back: PlayerSettings = serde_json::from_str(&json).unwrap();
        assert_eq!(back, s);
        let bad = json.replace("\"stbn\"", "\"bluish\"");
        let e = serde_json::from_str::<PlayerSettings>(&bad)
            .unwrap_err()
            .to_string();
        assert!(e.contains("bluish"), "{e}");
        let bad = json.replace("\"transparency\"", "\"teapot\"");
        let e = serde_json::from_str::<PlayerSettings>(&bad)
            .unwrap_err()
            .to_string();
        assert!(e.contains("'teapot' is not a scene"), "{e}");
    }
}
