//! Axis groups: a partition of the axes into consecutive runs, written `2Dx1D`, `2Dx2D`, `3D`….

use crate::CoreError;

/// A validated partition of the axes into groups of consecutive axes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AxisGroups {
    sizes: Vec<usize>,
}

impl std::str::FromStr for AxisGroups {
    type Err = CoreError;
    fn from_str(text: &str) -> Result<Self, CoreError> {
        AxisGroups::parse(text)
    }
}

impl AxisGroups {
    /// Parses a layout such as `2Dx1D` (STBN), `2Dx1Dx1D`, `2Dx2D`, `3D` or `1Dx1Dx1D`.
    pub fn parse(text: &str) -> Result<Self, CoreError> {
        let unknown = || CoreError::UnknownGroups(text.to_string());
        let lower = text.trim().to_ascii_lowercase();
        if lower.is_empty() {
            return Err(unknown());
        }
        let mut sizes = Vec::new();
        for part in lower.split('x') {
            let n = part.strip_suffix('d').ok_or_else(unknown)?;
            let n: usize = n.parse().map_err(|_| unknown())?;
            if n == 0 || n > crate::MAX_AXES {
                return Err(unknown());
            }
            sizes.push(n);
        }
        if sizes.iter().sum::<usize>() > crate::MAX_AXES {
            return Err(unknown());
        }
        Ok(Self { sizes })
    }

    /// One group holding all `ndim` axes: ordinary N-D blue noise.
    pub fn single(ndim: usize) -> Self {
        Self { sizes: vec![ndim] }
    }

    /// The axes of each group, in order.
    pub fn groups(&self) -> Vec<Vec<usize>> {
        let mut start = 0;
        self.sizes
            .iter()
            .map(|&n| {
                let g = (start..start + n).collect();
                start += n;
                g
            })
            .collect()
    }

    /// Number of groups.
    pub fn len(&self) -> usize {
        self.sizes.len()
    }

    /// Always false: a layout has at least one group.
    pub fn is_empty(&self) -> bool {
        self.sizes.is_empty()
    }

    /// Axes covered.
    pub fn axes(&self) -> usize {
        self.sizes.iter().sum()
    }

    /// Checks that the groups cover exactly `ndim` axes.
    pub fn check_axes(&self, ndim: usize) -> Result<(), CoreError> {
        if self.axes() != ndim {
            return Err(CoreError::GroupAxisMismatch {
                groups: self.to_string(),
                covered: self.axes(),
                axes: ndim,
            });
        }
        Ok(())
    }
}

impl std::fmt::Display for AxisGroups {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let parts: Vec<String> = self.sizes.iter().map(|n| format!("{n}D")).collect();
        f.write_str(&parts.join("x"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_presets_and_layouts() {
        for (s, g) in [
            ("2D", vec![vec![0, 1]]),
            ("3D", vec![vec![0, 1, 2]]),
            ("2Dx1D", vec![vec![0, 1], vec![2]]),
            ("2Dx1Dx1D", vec![vec![0, 1], vec![2], vec![3]]),
            ("2Dx2D", vec![vec![0, 1], vec![2, 3]]),
            ("3dx1d", vec![vec![0, 1, 2], vec![3]]),
            ("1Dx1Dx1D", vec![vec![0], vec![1], vec![2]]),
        ] {
            assert_eq!(AxisGroups::parse(s).unwrap().groups(), g, "{s}");
        }
        assert_eq!(AxisGroups::parse("2dx1d").unwrap().to_string(), "2Dx1D");
    }

    #[test]
    fn rejects_unknown_layouts() {
        for s in ["", "2", "xD", "0D", "2Dx", "2Dy1D", "9D", "5Dx4D"] {
            assert!(AxisGroups::parse(s).is_err(), "{s}");
        }
        let g = AxisGroups::parse("2Dx1D").unwrap();
        assert!(g.check_axes(3).is_ok());
        assert!(matches!(
            g.check_axes(2),
            Err(CoreError::GroupAxisMismatch { covered: 3, .. })
        ));
    }
}
