#!/usr/bin/env python3
"""png_grid.py COLUMNS OUT.png IN.png...: tiles 8-bit RGB PNGs (sar render's output) into a grid,
row by row, each halved (2 x 2 mean); no dependencies beyond Python's standard library.

Used for docs/images/camera_levels.png (docs/results.md, "Robustness")."""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour == 2, f"{path}: not 8-bit RGB"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), width * 3, [], bytearray(width * 3)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 3] if i >= 3 else 0
            b, c = prev[i], prev[i - 3] if i >= 3 else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, rows


def halve(width, height, rows):
    out = []
    for y in range(0, height - 1, 2):
        r0, r1, line = rows[y], rows[y + 1], bytearray()
        for x in range(0, width - 1, 2):
            for ch in range(3):
                s = r0[3 * x + ch] + r0[3 * x + 3 + ch] + r1[3 * x + ch] + r1[3 * x + 3 + ch]
                line.append((s + 2) // 4)
        out.append(line)
    return width // 2, height // 2, out


def write_png(path, width, height, rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    chunk = lambda k, b: struct.pack(">I", len(b)) + k + b + struct.pack(">I", zlib.crc32(k + b))
    open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
                           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    cols, out, paths = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
    tiles = [halve(*read_png(p)) for p in paths]
    w, h = tiles[0][0], tiles[0][1]
    gap, grid_rows = 4, (len(tiles) + cols - 1) // cols
    W, H = cols * w + (cols - 1) * gap, grid_rows * h + (grid_rows - 1) * gap
    canvas = [bytearray(b"\xff" * (3 * W)) for _ in range(H)]
    for i, (tw, th, rows) in enumerate(tiles):
        assert (tw, th) == (w, h), "every image must have one size"
        x0, y0 = (i % cols) * (w + gap), (i // cols) * (h + gap)
        for y in range(h):
            canvas[y0 + y][3 * x0:3 * (x0 + w)] = rows[y]
    write_png(out, W, H, canvas)


if __name__ == "__main__":
    main()
