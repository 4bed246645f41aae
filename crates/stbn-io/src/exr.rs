//! OpenEXR, the float format engines read: single-part scanline files, uncompressed, 32-bit
//! float channels R, G, B, A (as many as the mask has components). Written and read for
//! vector masks, one file per XY slice.

use std::io::Write;
use std::path::Path;

use crate::IoError;
use crate::atomic::write_atomic;

const MAGIC: [u8; 4] = [0x76, 0x2f, 0x31, 0x01];
const NAMES: [&str; 4] = ["R", "G", "B", "A"];

fn attr(out: &mut Vec<u8>, name: &str, ty: &str, value: &[u8]) {
    out.extend_from_slice(name.as_bytes());
    out.push(0);
    out.extend_from_slice(ty.as_bytes());
    out.push(0);
    out.extend_from_slice(&(value.len() as i32).to_le_bytes());
    out.extend_from_slice(value);
}

fn box2i(w: usize, h: usize) -> Vec<u8> {
    [0i32, 0, w as i32 - 1, h as i32 - 1]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect()
}

/// Writes a `w`×`h` image of `c` float channels (1 to 4, interleaved per pixel, rows top
/// to bottom) atomically.
pub fn write_exr(path: &Path, w: usize, h: usize, c: usize, pixels: &[f32]) -> Result<(), IoError> {
    if !(1..=4).contains(&c) || pixels.len() != w * h * c || w == 0 || h == 0 {
        return Err(IoError::geometry(
            path,
            format!(
                "EXR of {w}x{h} with {c} channels needs {} floats, got {}",
                w * h * c,
                pixels.len()
            ),
        ));
    }
    // Channels are stored in alphabetical order of their names.
    let mut order: Vec<usize> = (0..c).collect();
    order.sort_by_key(|&i| NAMES[i]);
    let mut header = Vec::new();
    header.extend_from_slice(&MAGIC);
    header.extend_from_slice(&2u32.to_le_bytes());
    let mut chlist = Vec::new();
    for &i in &order {
        chlist.extend_from_slice(NAMES[i].as_bytes());
        chlist.push(0);
        chlist.extend_from_slice(&2i32.to_le_bytes()); // FLOAT
        chlist.extend_from_slice(&[0, 0, 0, 0]); // pLinear + reserved
        chlist.extend_from_slice(&1i32.to_le_bytes());
        chlist.extend_from_slice(&1i32.to_le_bytes());
    }
    chlist.push(0);
    attr(&mut header, "channels", "chlist", &chlist);
    attr(&mut header, "compression", "compression", &[0]);
    attr(&mut header, "dataWindow", "box2i", &box2i(w, h));
    attr(&mut header, "displayWindow", "box2i", &box2i(w, h));
    attr(&mut header, "lineOrder", "lineOrder", &[0]);
    attr(
        &mut header,
        "pixelAspectRatio",
        "float",
        &1f32.to_le_bytes(),
    );
    attr(&mut header, "screenWindowCenter", "v2f", &[0; 8]);
    attr(
        &mut header,
        "screenWindowWidth",
        "float",
        &1f32.to_le_bytes(),
    );
    header.push(0);
    let line_bytes = w * c * 4;
    let first = header.len() + 8 * h;
    write_atomic(path, |out| {
        let io = |e| IoError::io(path, e);
        out.write_all(&header).map_err(io)?;
        for y in 0..h {
            let off = (first + y * (8 + line_bytes)) as u64;
            out.write_all(&off.to_le_bytes()).map_err(io)?;
        }
        for y in 0..h {
            out.write_all(&(y as i32).to_le_bytes()).map_err(io)?;
            out.write_all(&(line_bytes as i32).to_le_bytes())
                .map_err(io)?;
            for &ch in &order {
                for x in 0..w {
                    out.write_all(&pixels[(y * w + x) * c + ch].to_le_bytes())
                        .map_err(io)?;
                }
            }
        }
        Ok(())
    })
}

/// Reads a file written by [`write_exr`] (or any single-part, uncompressed scanline EXR of
/// FLOAT channels named R, G, B, A): returns (width, height, channels, interleaved floats).
pub fn read_exr(path: &Path) -> Result<(usize, usize, usize, Vec<f32>), IoError> {
    let bytes = std::fs::read(path).map_err(|e| IoError::io(path, e))?;
    let bad = |m: &str| IoError::format(path, m.to_string());
    if bytes.len() < 8 || bytes[..4] != MAGIC {
        return Err(bad("not an OpenEXR file (missing magic number)"));
    }
    if bytes[4] != 2 || bytes[5] & 0x1e != 0 {
        return Err(bad("only single-part scanline EXR files are supported"));
    }
    let mut at = 8;
    let cstr = |at: &mut usize| -> Result<String, IoError> {
        let end = bytes[*at..]
            .iter()
            .position(|&b| b == 0)
            .ok_or_else(|| bad("truncated header"))?;
        let s = String::from_utf8_lossy(&bytes[*at..*at + end]).into_owned();
        *at += end + 1;
        Ok(s)
    };
    let (mut channels, mut window, mut compression) = (Vec::new(), None, None);
    loop {
        let name = cstr(&mut at)?;
        if name.is_empty() {
            break;
        }
        let _ty = cstr(&mut at)?;
        let size = bytes
            .get(at..at + 4)
            .map(|b| i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
            .ok_or_else(|| bad("truncated header"))?;
        at += 4;
        let value = bytes
            .get(at..at + size)
            .ok_or_else(|| bad("truncated header"))?;
        match name.as_str() {
            "channels" => {
                let mut p = 0;
                while p < value.len() && value[p] != 0 {
                    let end = value[p..]
                        .iter()
                        .position(|&b| b == 0)
                        .ok_or_else(|| bad("bad channel list"))?;
                    let n = String::from_utf8_lossy(&value[p..p + end]).into_owned();
                    p += end + 1;
                    let ty = value
                        .get(p..p + 4)
                        .map(|b| i32::from_le_bytes([b[0], b[1], b[2], b[3]]));
                    if ty != Some(2) {
                        return Err(bad("only FLOAT channels are supported"));
                    }
                    p += 16;
                    channels.push(n);
                }
            }
            "compression" => compression = value.first().copied(),
            "dataWindow" if size == 16 => {
                let v: Vec<i32> = value
                    .chunks(4)
                    .map(|b| i32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                    .collect();
                window = Some((v[0], v[1], v[2], v[3]));
            }
            _ => {}
        }
        at += size;
    }
    if compression != Some(0) {
        return Err(bad("only uncompressed EXR files are supported"));
    }
    let (x0, y0, x1, y1) = window.ok_or_else(|| bad("no dataWindow"))?;
    let (w, h) = ((x1 - x0 + 1).max(0) as usize, (y1 - y0 + 1).max(0) as usize);
    let c = channels.len();
    // Map stored (alphabetical) channels back to R, G, B, A positions.
    let slot: Vec<usize> = channels
        .iter()
        .map(|n| NAMES.iter().position(|k| k == n).filter(|&i| i < c))
        .collect::<Option<_>>()
        .ok_or_else(|| bad("channels must be R, G, B, A (as many as stored)"))?;
    if w == 0 || h == 0 || c == 0 {
        return Err(bad("empty image"));
    }
    let mut out = vec![0f32; w * h * c];
    let mut p = at + 8 * h;
    for _ in 0..h {
        let head = bytes
            .get(p..p + 8)
            .ok_or_else(|| bad("truncated scanlines"))?;
        let y = i32::from_le_bytes([head[0], head[1], head[2], head[3]]) - y0;
        let len = i32::from_le_bytes([head[4], head[5], head[6], head[7]]) as usize;
        if y < 0 || y as usize >= h || len != w * c * 4 {
            return Err(bad("scanline out of range or of the wrong size"));
        }
        let data = bytes
            .get(p + 8..p + 8 + len)
            .ok_or_else(|| bad("truncated scanlines"))?;
        for (k, &s) in slot.iter().enumerate() {
            for x in 0..w {
                let b = &data[(k * w + x) * 4..(k * w + x) * 4 + 4];
                out[(y as usize * w + x) * c + s] = f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
            }
        }
        p += 8 + len;
    }
    Ok((w, h, c, out))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_refuses_garbage() {
        let dir = std::env::temp_dir().join(format!("stbn-exr-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for c in 1..=4 {
            let px: Vec<f32> = (0..5 * 3 * c).map(|i| i as f32 * 0.25 - 1.0).collect();
            let p = dir.join(format!("t{c}.exr"));
            write_exr(&p, 5, 3, c, &px).unwrap();
            assert_eq!(read_exr(&p).unwrap(), (5, 3, c, px));
        }
        let p = dir.join("bad.exr");
        std::fs::write(&p, b"not an exr").unwrap();
        assert!(read_exr(&p).unwrap_err().to_string().contains("OpenEXR"));
        let good = std::fs::read(dir.join("t2.exr")).unwrap();
        std::fs::write(&p, &good[..good.len() - 5]).unwrap();
        assert!(read_exr(&p).unwrap_err().to_string().contains("truncated"));
        assert!(write_exr(&p, 2, 2, 2, &[0.0; 3]).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
