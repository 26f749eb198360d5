#!/usr/bin/env python3
"""Reference decoder for the tests: PNG and APNG (8-bit RGB) through Python's
zlib (the zlib library's inflate and CRC-32), independent of isph's writer.

  pngdecode.py png FILE OUT      every frame's pixels, concatenated, into OUT;
                                 OUT.txt: "W H FRAMES", then per frame
                                 "x y w h delay_num delay_den dispose blend"
  pngdecode.py inflate FILE OUT  zlib.decompress(FILE) into OUT
  pngdecode.py svg FILE          parse FILE as XML; print the count of each element

Any violation (signature, CRC, chunk order, sequence numbers, zlib stream,
filter type, size) prints a message and exits with status 1."""
import struct
import sys
import xml.etree.ElementTree as ET
import zlib


def fail(msg):
    print("pngdecode: " + msg)
    sys.exit(1)


def chunks(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("no PNG signature")
    i = 8
    while i < len(data):
        if i + 12 > len(data):
            fail("truncated chunk at %d" % i)
        n, = struct.unpack(">I", data[i:i + 4])
        kind = data[i + 4:i + 8]
        body = data[i + 8:i + 8 + n]
        crc, = struct.unpack(">I", data[i + 8 + n:i + 12 + n])
        if len(body) != n or zlib.crc32(kind + body) & 0xFFFFFFFF != crc:
            fail("bad CRC or length in chunk %r at %d" % (kind, i))
        yield kind, body
        i += 12 + n
        if kind == b"IEND":
            if i != len(data):
                fail("bytes after IEND")
            return
    fail("no IEND")


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def unfilter(raw, w, h):
    stride = 3 * w
    if len(raw) != h * (stride + 1):
        fail("image data of %d bytes, want %d" % (len(raw), h * (stride + 1)))
    out = bytearray()
    prev = bytearray(stride)
    for j in range(h):
        f = raw[j * (stride + 1)]
        line = bytearray(raw[j * (stride + 1) + 1:(j + 1) * (stride + 1)])
        if f > 4:
            fail("filter type %d in row %d" % (f, j))
        for k in range(stride):
            a = line[k - 3] if k >= 3 else 0
            b = prev[k]
            c = prev[k - 3] if k >= 3 else 0
            if f == 1:
                line[k] = (line[k] + a) & 255
            elif f == 2:
                line[k] = (line[k] + b) & 255
            elif f == 3:
                line[k] = (line[k] + (a + b) // 2) & 255
            elif f == 4:
                line[k] = (line[k] + paeth(a, b, c)) & 255
        out += line
        prev = line
    return bytes(out)


def decode_png(path, out):
    data = open(path, "rb").read()
    width = height = None
    frames = []  # [fctl, compressed data]
    expected_frames = None
    seq = 0
    idat_frame = None
    for kind, body in chunks(data):
        if kind == b"IHDR":
            width, height = struct.unpack(">II", body[:8])
            if body[8:] != b"\x08\x02\x00\x00\x00":
                fail("not 8-bit RGB, deflate, filter 0, no interlace")
        elif kind == b"acTL":
            expected_frames, plays = struct.unpack(">II", body)
        elif kind == b"fcTL":
            s, w, h, x, y, dn, dd, dop, bop = struct.unpack(">IIIIIHHBB", body)
            if s != seq:
                fail("fcTL sequence %d, want %d" % (s, seq))
            seq += 1
            if x + w > width or y + h > height:
                fail("frame outside the picture")
            frames.append([(x, y, w, h, dn, dd, dop, bop), b""])
        elif kind == b"IDAT":
            if idat_frame is None:
                idat_frame = frames[-1] if frames else [(0, 0, width, height, 0, 1, 0, 0), b""]
                if not frames:
                    frames.append(idat_frame)
            idat_frame[1] += body
        elif kind == b"fdAT":
            s, = struct.unpack(">I", body[:4])
            if s != seq:
                fail("fdAT sequence %d, want %d" % (s, seq))
            seq += 1
            frames[-1][1] += body[4:]
    if expected_frames is not None and expected_frames != len(frames):
        fail("acTL says %d frames, found %d" % (expected_frames, len(frames)))
    pixels = b""
    for fctl, z in frames:
        d = zlib.decompressobj()
        raw = d.decompress(z) + d.flush()
        if not d.eof or d.unused_data:
            fail("zlib stream incomplete or followed by bytes")
        pixels += unfilter(raw, fctl[2], fctl[3])
    open(out, "wb").write(pixels)
    with open(out + ".txt", "w") as t:
        t.write("%d %d %d\n" % (width, height, len(frames)))
        for fctl, z in frames:
            t.write("%d %d %d %d %d %d %d %d\n" % fctl)


def main():
    if len(sys.argv) < 3:
        fail(__doc__)
    mode, path = sys.argv[1], sys.argv[2]
    if mode == "png":
        decode_png(path, sys.argv[3])
    elif mode == "inflate":
        open(sys.argv[3], "wb").write(zlib.decompress(open(path, "rb").read()))
    elif mode == "svg":
        counts = {}
        for e in ET.parse(path).getroot().iter():
            tag = e.tag.split("}")[-1]
            counts[tag] = counts.get(tag, 0) + 1
        print(" ".join("%s=%d" % kv for kv in sorted(counts.items())))
    else:
        fail("unknown mode " + mode)


main()
