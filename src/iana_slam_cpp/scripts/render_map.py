#!/usr/bin/env python3
"""Renders a map_server map (YAML + PGM) with a slam_offline trajectory on top as a PNG.

usage: render_map.py MAP.yaml TRAJECTORY.txt OUT.png
Standard library only (zlib for the PNG), so it runs anywhere the package builds.
"""
import os
import struct
import sys
import zlib


def read_map(yaml_path):
    meta = {}
    with open(yaml_path) as f:
        for line in f:
            if ':' in line:
                k, v = line.split(':', 1)
                meta[k.strip()] = v.strip()
    image = meta['image']
    if not image.startswith('/'):
        image = os.path.join(os.path.dirname(yaml_path), image)
    with open(image, 'rb') as f:
        data = f.read()
    # P5 header: magic, width, height, maxval, each separated by whitespace (no comments after ours).
    parts, pos = [], 0
    while len(parts) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b'#':
            pos = data.index(b'\n', pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        parts.append(data[pos:end])
        pos = end
    width, height = int(parts[1]), int(parts[2])
    pixels = data[pos + 1:pos + 1 + width * height]
    origin = [float(v) for v in meta['origin'].strip('[]').split(',')]
    return width, height, pixels, float(meta['resolution']), origin


def write_png(path, width, height, rgb_rows):
    raw = b''.join(b'\x00' + bytes(row) for row in rgb_rows)

    def chunk(tag, body):
        return struct.pack('>I', len(body)) + tag + body + struct.pack('>I', zlib.crc32(tag + body) & 0xffffffff)

    png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 2, 0, 0, 0))
    png += chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
    with open(path, 'wb') as f:
        f.write(png)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    width, height, pixels, res, origin = read_map(sys.argv[1])
    rows = []
    for r in range(height):
        row = bytearray()
        for c in range(width):
            v = pixels[r * width + c]
            row += bytes((v, v, v))
        rows.append(row)
    with open(sys.argv[2]) as f:
        for line in f:
            fields = line.split()
            if len(fields) < 4 or line.startswith('#'):
                continue
            x, y = float(fields[1]), float(fields[2])
            c = int((x - origin[0]) / res)
            r = height - 1 - int((y - origin[1]) / res)
            if 0 <= r < height and 0 <= c < width:
                rows[r][3 * c:3 * c + 3] = b'\xd0\x20\x20'
    write_png(sys.argv[3], width, height, rows)


if __name__ == '__main__':
    main()
