"""Minimal 8-bit PNG reading and writing (python3 stdlib only) for the grader's
image reports and hints. An image is (width, height, channels, pixels) with
pixels a bytes-like of height rows of width*channels codes, TOP row first (file
order). Only what support.cpp writes is needed: 8-bit grey/grey+alpha/RGB/RGBA,
not interlaced; everything else is refused (ValueError), never guessed."""
from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass

SIGNATURE = b"\x89PNG\r\n\x1a\n"
MAX_SIDE = 8192
CHANNELS = {0: 1, 4: 2, 2: 3, 6: 4}


@dataclass
class Png:
    width: int
    height: int
    channels: int
    pixels: bytearray  # top row first

    def rgb(self) -> "Png":
        """The same picture with 3 channels (grey replicated, alpha dropped)."""
        if self.channels == 3:
            return self
        c, out = self.channels, bytearray(self.width * self.height * 3)
        px = self.pixels
        for i in range(self.width * self.height):
            if c in (1, 2):
                v = px[i * c]
                out[3 * i: 3 * i + 3] = bytes((v, v, v))
            else:
                out[3 * i: 3 * i + 3] = px[i * c: i * c + 3]
        return Png(self.width, self.height, 3, out)


def read_png(path: str, max_bytes: int = 32 << 20, max_pixels: int | None = None) -> Png:
    """Decodes an 8-bit grey/RGB(A) PNG. Untrusted input: ValueError for anything it does not
    read, and for an image of more than max_pixels pixels before any pixel is decoded (this
    decoder is pure Python: about a second of CPU per million pixels)."""
    with open(path, "rb") as f:
        data = f.read(max_bytes + 1)
    if len(data) > max_bytes:
        raise ValueError(f"{path}: larger than {max_bytes >> 20} MiB")
    if not data.startswith(SIGNATURE):
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, hdr = 8, bytearray(), None
    while pos + 8 <= len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    if hdr is None:
        raise ValueError(f"{path}: no IHDR")
    w, h, depth, ctype, _comp, _filt, interlace = hdr
    if depth != 8 or ctype not in CHANNELS or interlace:
        raise ValueError(f"{path}: only 8-bit non-interlaced grey/RGB(A) PNGs are read")
    if not (0 < w <= MAX_SIDE and 0 < h <= MAX_SIDE):
        raise ValueError(f"{path}: {w}x{h} is out of range")
    if max_pixels is not None and w * h > max_pixels:
        raise ValueError(f"{path}: {w}x{h} is more pixels than the {max_pixels} left to decode")
    c = CHANNELS[ctype]
    stride = w * c
    d = zlib.decompressobj()
    raw = d.decompress(bytes(idat), (stride + 1) * h + 1)
    if len(raw) < (stride + 1) * h:
        raise ValueError(f"{path}: truncated image data")
    out = bytearray(stride * h)
    prev = bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if ft == 1:
            for i in range(c, stride):
                line[i] = (line[i] + line[i - c]) & 255
        elif ft == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif ft == 3:
            for i in range(stride):
                left = line[i - c] if i >= c else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif ft == 4:
            for i in range(stride):
                a = line[i - c] if i >= c else 0
                b = prev[i]
                cc = prev[i - c] if i >= c else 0
                p = a + b - cc
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - cc)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else cc)
                line[i] = (line[i] + pred) & 255
        elif ft != 0:
            raise ValueError(f"{path}: bad filter type {ft}")
        out[y * stride:(y + 1) * stride] = line
        prev = line
    return Png(w, h, c, out)


def _chunk(kind: bytes, body: bytes) -> bytes:
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


def write_png(path: str, img: Png) -> None:
    ctype = {1: 0, 2: 4, 3: 2, 4: 6}[img.channels]
    stride = img.width * img.channels
    raw = bytearray()
    for y in range(img.height):
        raw.append(0)
        raw += img.pixels[y * stride:(y + 1) * stride]
    data = (SIGNATURE + _chunk(b"IHDR", struct.pack(">IIBBBBB", img.width, img.height, 8, ctype, 0, 0, 0)) +
            _chunk(b"IDAT", zlib.compress(bytes(raw), 6)) + _chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(data)
