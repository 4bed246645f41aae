"""Makes the bad-input corpus's files from valid outputs of `stbn generate` (8x8x2 masks in
each format, made by the commands in this file's docstring of the same folder's README) by
truncating, corrupting and lying. Run: python3 make_fixtures.py VALID_DIR (see cases.txt)."""
import json, os, shutil, struct, sys

src = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))
files = os.path.join(here, "files")
shutil.rmtree(files, ignore_errors=True)
os.makedirs(files)

def read(*p):
    with open(os.path.join(src, *p), "rb") as f:
        return f.read()

def write(name, data):
    path = os.path.join(files, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)

stem = "stbn_scalar_2Dx1D_8x8x2"
png = read("png8", stem + "_0.png")
strip = read("strip", stem + "_strip.png")
npy = read("npy", stem + ".npy")
npyf = read("npy-f32", stem + ".npy")
exr = read("exr", stem + "_0.exr")
dds = read("dds", stem + ".dds")
ktx = read("ktx2", stem + ".ktx2")
binf = read("bin-f32", stem + ".bin")
side = json.loads(read("bin-f32", stem + ".bin.json"))

# PNG and strips
write("empty.png", b"")
write("truncated.png", png[: len(png) // 2])
write("text.png", b"hello, not a png\n")
write("bad_crc.png", png[:40] + bytes([png[40] ^ 0xFF]) + png[41:])
write("strip_8x16.png", strip)  # read with --slice-height 5: not a divisor
# npy
write("empty.npy", b"")
write("truncated.npy", npy[:-7])
write("text.npy", b"not a numpy file at all")
hdr_end = npy.index(b"\n") + 1
def npy_with(header_dict_text, data):
    h = header_dict_text.encode()
    pad = (64 - (10 + len(h) + 1) % 64) % 64
    h = h + b" " * pad + b"\n"
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(h)) + h + data
data_u4 = npy[hdr_end:]
write("lying_shape.npy", npy_with("{'descr': '<u4', 'fortran_order': False, 'shape': (1000000, 1000000), }", data_u4))
write("huge_shape.npy", npy_with("{'descr': '<f8', 'fortran_order': False, 'shape': (4294967296, 4294967296, 4294967296), }", b""))
write("object_dtype.npy", npy_with("{'descr': '|O', 'fortran_order': False, 'shape': (2, 2), }", b"\0" * 32))
write("zero_d.npy", npy_with("{'descr': '<f4', 'fortran_order': False, 'shape': (), }", struct.pack("<f", 0.5)))
write("zero_axis.npy", npy_with("{'descr': '<f4', 'fortran_order': False, 'shape': (0, 8), }", b""))
# A header whose text holds terminal escapes: the error quotes it escaped, on one line.
write("escape_header.npy", npy_with("{'descr': '<u1', 'fortran_order': False, 'shape': (4, 4, \x1b[31mRED\x1b[0m), }", bytes(16)))
vals = [((i * 37) % 128 + 0.5) / 128 for i in range(128)]
def f4(v):
    return struct.pack("<" + "f" * len(v), *v)
shape = "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 8, 8), }"
write("nan.npy", npy_with(shape, f4(vals[:5] + [float("nan")] + vals[6:])))
write("inf.npy", npy_with(shape, f4(vals[:9] + [float("inf")] + vals[10:])))
write("out_of_range.npy", npy_with(shape, f4([v * 5 - 2 for v in vals])))
write("negative_rank.npy", npy_with("{'descr': '<i8', 'fortran_order': False, 'shape': (2, 8, 8), }", struct.pack("<" + "q" * 128, *([-3] + list(range(1, 128))))))
# EXR
write("empty.exr", b"")
write("truncated.exr", exr[: len(exr) - 20])
write("text.exr", b"this is not an openexr image")
# DDS
write("truncated.dds", dds[: len(dds) - 9])
write("magic.dds", b"XXXX" + dds[4:])
big = bytearray(dds)
struct.pack_into("<II", big, 12, 65536, 65536)  # dwHeight, dwWidth
write("lying_size.dds", bytes(big))
# KTX2
write("truncated.ktx2", ktx[: len(ktx) - 9])
write("magic.ktx2", b"\0" * 12 + ktx[12:])
past = bytearray(ktx)
struct.pack_into("<Q", past, 80 + 8, 1 << 40)  # level 0 byteLength
write("past_end.ktx2", bytes(past))
# raw .bin
write("lying.bin", binf)
write("lying.bin.json", json.dumps(dict(side, shape=[100000, 100000, 100])).encode())
write("nobody.bin", binf)  # no sidecar
nanb = bytearray(binf)
struct.pack_into("<f", nanb, 12, float("nan"))
write("nan.bin", bytes(nanb))
write("nan.bin.json", json.dumps(side).encode())
write("short.bin", binf[:-4])
write("short.bin.json", json.dumps(side).encode())
# folders and manifests
os.makedirs(os.path.join(files, "empty_dir"))
os.makedirs(os.path.join(files, "dir.npy"))
write("bad_manifest/manifest.json", b"{ not json")
m = json.loads(read("png8", "manifest.json"))
write("lying_manifest/manifest.json", json.dumps(dict(m, shape=[8, 8, 3])).encode())
for i in range(2):
    write(f"lying_manifest/{stem}_{i}.png", read("png8", f"{stem}_{i}.png"))
write("missing_files/manifest.json", json.dumps(m).encode())
write("unknown_format/manifest.json", json.dumps(dict(m, format="webp")).encode())
write("mixed_sizes/a_0.png", png)
write("mixed_sizes/a_1.png", strip)
# checkpoints (`stbn resume`): the header of crates/stbn-io/src/checkpoint.rs around payloads
# in postcard's encoding of RunCheckpoint {cwd, args, state: None}.
import zlib
def varint(n):
    out = b""
    while True:
        b = n & 0x7F
        n >>= 7
        out += bytes([b | (0x80 if n else 0)])
        if not n:
            return out
def pstr(s):
    return varint(len(s.encode())) + s.encode()
def run_checkpoint(cwd, args):
    return pstr(cwd) + varint(len(args)) + b"".join(pstr(a) for a in args) + b"\x00"
def checkpoint(payload, version=1, declared=None, crc=None):
    d = len(payload) if declared is None else declared
    c = zlib.crc32(payload) if crc is None else crc
    return b"STBNCKPT" + struct.pack("<IQI", version, d, c) + payload
good = run_checkpoint(".", ["generate", "--size", "8x8", "--checkpoint", "x.ckpt"])
write("junk.ckpt", b"not a checkpoint, just text\n")
write("version.ckpt", checkpoint(good, version=7))
write("lying_length.ckpt", checkpoint(good, declared=1 << 60))
write("truncated.ckpt", checkpoint(good)[:-3])
write("bad_crc.ckpt", checkpoint(good, crc=zlib.crc32(good) ^ 1))
write("damaged.ckpt", checkpoint(b"\xff" * 40))
write("args.ckpt", checkpoint(run_checkpoint(".", ["generate", "--bogus"])))
write("analyze.ckpt", checkpoint(run_checkpoint(".", ["analyze", "x.png"])))
write("no_checkpoint.ckpt", checkpoint(run_checkpoint(".", ["generate", "--size", "8x8"])))
write("cwd.ckpt", checkpoint(run_checkpoint("/nonexistent/stbn-run", ["generate"])))
print("wrote", sum(len(fs) for _, _, fs in os.walk(files)), "files")
