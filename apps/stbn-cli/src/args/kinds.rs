//! What `--kind` and `--space` name: the mask kinds and the vector sample spaces, each
//! named once.

/// The `--kind` values that are not vector sample spaces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MaskKind {
    /// Spatiotemporal blue noise by void and cluster (eq. 1).
    Stbn,
    /// Filter-adapted void and cluster (FAST's loss; --filter-xy, --filter-z).
    Fast,
    /// Uniform white noise per cell.
    White,
    /// Independent 2-D blue noise per slice.
    Indep2d,
    /// 2-D blue noise plus the golden ratio per frame.
    Golden,
    /// Golden ratio in f32 without the exact offset.
    GoldenNaive,
    /// Golden ratio restarting every --period frames.
    GoldenMod,
    /// Interleaved gradient noise.
    Ign,
    /// A Bayer matrix.
    Bayer,
    /// A Bayer matrix plus the golden ratio per frame.
    BayerOffset,
    /// 2-D vectors through a Hilbert curve.
    Hilbert,
    /// 2-D vectors through a Morton curve.
    Morton,
    /// 2-D points distributed by an --importance image.
    Image,
}

/// Every `--kind`: a mask kind, or the sample space of swap-optimized vectors (the values
/// `--space` takes, named once in [`SpaceArg`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KindArg {
    /// Scalars, baselines, curve inversion, image-distributed points.
    Mask(MaskKind),
    /// Vectors of a sample space.
    Space(SpaceArg),
}

impl KindArg {
    /// The name on the command line.
    pub fn name(self) -> String {
        let value = match self {
            KindArg::Mask(k) => clap::ValueEnum::to_possible_value(&k),
            KindArg::Space(s) => clap::ValueEnum::to_possible_value(&s),
        };
        value.map_or_else(String::new, |v| v.get_name().to_string())
    }
}

/// `--kind`'s values: the mask kinds, then the sample spaces, then `image`, with their help.
pub(super) fn kind_parser() -> impl clap::builder::TypedValueParser<Value = KindArg> {
    use clap::ValueEnum;
    use clap::builder::TypedValueParser;
    let values = MaskKind::value_variants()
        .iter()
        .filter(|k| **k != MaskKind::Image)
        .filter_map(ValueEnum::to_possible_value)
        .chain(
            SpaceArg::value_variants()
                .iter()
                .filter_map(ValueEnum::to_possible_value),
        )
        .chain(MaskKind::Image.to_possible_value());
    clap::builder::PossibleValuesParser::new(values).map(|name| {
        MaskKind::from_str(&name, true)
            .map(KindArg::Mask)
            .or_else(|_| SpaceArg::from_str(&name, true).map(KindArg::Space))
            .expect("clap accepts only these names")
    })
}

/// Sample spaces of filter-adapted vector masks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SpaceArg {
    /// Uniform in [−1, 1].
    Vec1,
    /// Uniform in [−1, 1]².
    Vec2,
    /// Uniform in [−1, 1]³.
    Vec3,
    /// Uniform in [−1, 1]⁴.
    Vec4,
    /// Unit vectors in 2-D.
    Circle,
    /// Unit vectors in 3-D.
    Sphere,
    /// Cosine-weighted unit vectors, z ≥ 0.
    Hemisphere,
}

impl SpaceArg {
    /// The sample space.
    pub fn space(self) -> stbn_core::swap::SampleSpace {
        use stbn_core::swap::SampleSpace;
        match self {
            SpaceArg::Vec1 => SampleSpace::Uniform(1),
            SpaceArg::Vec2 => SampleSpace::Uniform(2),
            SpaceArg::Vec3 => SampleSpace::Uniform(3),
            SpaceArg::Vec4 => SampleSpace::Uniform(4),
            SpaceArg::Circle => SampleSpace::Circle,
            SpaceArg::Sphere => SampleSpace::Sphere,
            SpaceArg::Hemisphere => SampleSpace::Hemisphere,
        }
    }
}
