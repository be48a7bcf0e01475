//! The closed choices of a mission file as enums: a value outside the list is refused when
//! the file is read, with a message naming the key and the allowed values (no silent
//! fallback, no string matched later).

/// Declares a closed-choice enum read from and written as its kebab-case id: `IDS`, `id`,
/// `Display`, comparison with `&str`, and `TryFrom<String>` with an error that names `key`.
macro_rules! closed_choice {
    (
        $(#[$meta:meta])*
        $name:ident, key = $key:literal, what = $what:literal,
        { $( $(#[$vmeta:meta])* $variant:ident => $id:literal ),+ $(,)? }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
        #[serde(try_from = "String", into = "&'static str")]
        pub enum $name {
            $( $(#[$vmeta])* $variant ),+
        }

        impl $name {
            /// Every variant, in the order of [`Self::IDS`].
            pub const ALL: &'static [Self] = &[$(Self::$variant),+];
            /// The ids a file may give.
            pub const IDS: &'static [&'static str] = &[$($id),+];
            /// The mission key this choice is read from.
            pub const KEY: &'static str = $key;

            /// The id, as in a mission file.
            pub fn id(self) -> &'static str {
                match self {
                    $(Self::$variant => $id),+
                }
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.id())
            }
        }

        impl From<$name> for &'static str {
            fn from(v: $name) -> Self {
                v.id()
            }
        }

        impl PartialEq<&str> for $name {
            fn eq(&self, other: &&str) -> bool {
                self.id() == *other
            }
        }

        impl TryFrom<String> for $name {
            type Error = String;

            fn try_from(s: String) -> Result<Self, String> {
                Self::ALL.iter().copied().find(|v| v.id() == s).ok_or_else(|| {
                    format!(
                        "{}: unknown {} '{s}' (allowed: {})",
                        $key,
                        $what,
                        Self::IDS.join(", ")
                    )
                })
            }
        }
    };
}

closed_choice! {
    /// A built-in propellant pair of thesis chapter 4 (`launcher.propellants`).
    PropellantChoice, key = "launcher.propellants", what = "propellant pair", {
        /// Liquid oxygen / RP-1 kerosene.
        LoxRp1 => "lox-rp1",
        /// Liquid oxygen / liquid methane.
        LoxCh4 => "lox-ch4",
        /// Liquid oxygen / liquid hydrogen.
        LoxLh2 => "lox-lh2",
        /// Liquid oxygen / ethanol.
        LoxEthanol => "lox-ethanol",
    }
}

closed_choice! {
    /// A built-in tank material of `launcher-sizing` (`launcher.tank_material`).
    TankMaterialChoice, key = "launcher.tank_material", what = "tank material", {
        /// Aluminium 2219 (the thesis's tank alloy).
        Al2219 => "al-2219",
        /// Aluminium-lithium 2195.
        AlLi2195 => "al-li-2195",
        /// Aluminium 2014.
        Al2014 => "al-2014",
        /// Stainless steel 301.
        Ss301 => "ss-301",
        /// Carbon-fibre reinforced polymer.
        Cfrp => "cfrp",
        /// Titanium Ti-6Al-4V.
        Ti6Al4V => "ti-6al-4v",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_choices_are_the_discipline_crates_builtins() {
        assert_eq!(
            PropellantChoice::IDS,
            liquid_propulsion::PropellantPair::BUILTIN_IDS
        );
        assert_eq!(
            TankMaterialChoice::IDS,
            launcher_sizing::Material::BUILTIN_IDS
        );
        for p in PropellantChoice::ALL {
            assert!(
                liquid_propulsion::SurfaceModel::builtin(p.id()).is_ok(),
                "{p}"
            );
        }
        for m in TankMaterialChoice::ALL {
            assert!(launcher_sizing::Material::builtin(m.id()).is_some(), "{m}");
        }
    }

    #[test]
    fn an_unknown_id_names_the_key_and_the_allowed_values() {
        let e = PropellantChoice::try_from("lox-n2o4".to_string()).unwrap_err();
        assert_eq!(
            e,
            "launcher.propellants: unknown propellant pair 'lox-n2o4' (allowed: lox-rp1, lox-ch4, lox-lh2, lox-ethanol)"
        );
        let m: TankMaterialChoice = serde_json::from_str("\"cfrp\"").unwrap();
        assert_eq!(m, TankMaterialChoice::Cfrp);
        assert_eq!(serde_json::to_string(&m).unwrap(), "\"cfrp\"");
    }
}
