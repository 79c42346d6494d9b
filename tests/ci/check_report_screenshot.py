#!/usr/bin/env python3
"""Checks that a screenshot of a vireloc report.html really shows its plots.

A blank page, a browser error page or a report whose SVGs did not render must fail.
The check reads the PNG itself (zlib + the PNG row filters, standard library only)
and looks for the two kinds of plot the report draws (sim/scenario/report/svg_plot.cpp):

- CDF plots: an axes frame with its grid, i.e. >= 4 thin vertical lines sharing the
  same top and bottom rows plus >= 4 horizontal lines spanning them; inside it there
  must be coloured curve pixels.
- The map top view: a solid panel (a light fill, >= 200 x 150 px) with drawn content
  inside it (occupied cells, the mapping path, attempt dots), some of it coloured.

With --report, the number of plots found must equal the number of <svg> elements in
the HTML, so a plot that failed to render or fell outside the window is noticed; a plot
touching the bottom of the image was cut off by the window and fails too.

Exit codes: 0 the screenshot shows the plots, 1 it does not (the reason is printed),
2 bad input (missing or unreadable file, unsupported PNG, bad arguments).
"""
import argparse
import re
import struct
import sys
import zlib

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
# A pixel is "ink" when a channel differs from the page background by more than this;
# antialiased 1 px grey lines still pass, JPEG-like noise does not exist in PNG.
INK_TOLERANCE = 8
# Coloured (curve, path, dot) pixels: spread between the largest and smallest channel.
SATURATION_MIN = 60
# Shortest vertical line taken as part of a CDF frame or a map panel, pixels; the
# report's CDF axes are 300 px tall, the top view at least 60 px (usually ~600).
MIN_LINE_PX = 150
MIN_PANEL_WIDTH_PX = 200
MIN_CURVE_PIXELS = 150
MIN_MAP_CONTENT_PIXELS = 200
MIN_MAP_COLOUR_PIXELS = 20


class BadInput(Exception):
    pass


class CheckFailed(Exception):
    pass


def _unfilter_up(line, prev):
    """Up filter on whole rows at once: bytewise add mod 256 without carries (SWAR)."""
    n = len(line)
    a = int.from_bytes(line, "big")
    b = int.from_bytes(prev, "big")
    low = int.from_bytes(b"\x7f" * n, "big")
    high = int.from_bytes(b"\x80" * n, "big")
    total = ((a & low) + (b & low)) ^ ((a ^ b) & high)
    return bytearray(total.to_bytes(n, "big"))


def _unfilter_paeth(line, prev, bpp):
    """Paeth filter; p - a = b - c and p - b = a - c spare the predictor itself (hot loop)."""
    for i in range(bpp):
        line[i] = (line[i] + prev[i]) & 255
    for i in range(bpp, len(line)):
        a, b, c = line[i - bpp], prev[i], prev[i - bpp]
        pa, pb = b - c, a - c
        pc = pa + pb
        pa, pb, pc = (pa if pa >= 0 else -pa), (pb if pb >= 0 else -pb), (pc if pc >= 0 else -pc)
        if pa <= pb and pa <= pc:
            line[i] = (line[i] + a) & 255
        elif pb <= pc:
            line[i] = (line[i] + b) & 255
        else:
            line[i] = (line[i] + c) & 255
    return line


def _unfilter_row(kind, line, prev, bpp, path, row):
    if kind == 0:
        return line
    if kind == 2:
        return _unfilter_up(line, prev)
    if kind == 1:
        for i in range(bpp, len(line)):
            line[i] = (line[i] + line[i - bpp]) & 255
        return line
    if kind == 3:
        for i in range(len(line)):
            left = line[i - bpp] if i >= bpp else 0
            line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        return line
    if kind == 4:
        return _unfilter_paeth(line, prev, bpp)
    raise BadInput(f"{path}: row {row}: unknown PNG filter type {kind}")


def read_png_rgb(path):
    """Returns (width, height, rows) with each row an RGB bytearray."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise BadInput(f"{path}: cannot read: {e.strerror}")
    if not data.startswith(PNG_SIGNATURE):
        raise BadInput(f"{path}: not a PNG file (bad signature)")
    pos, header, idat = len(PNG_SIGNATURE), None, []
    while pos + 12 <= len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length] or b"\0\0\0\0")
        if len(body) != length or zlib.crc32(kind + body) != crc:
            raise BadInput(f"{path}: PNG chunk {kind!r} at byte {pos} is truncated or fails its CRC")
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + length
    if header is None or not idat:
        raise BadInput(f"{path}: PNG without IHDR or IDAT")
    width, height, depth, color, _, _, interlace = header
    channels = {2: 3, 6: 4}.get(color)
    if depth != 8 or channels is None or interlace != 0:
        raise BadInput(f"{path}: unsupported PNG (bit depth {depth}, colour type {color}, interlace {interlace});"
                       " expected 8-bit RGB or RGBA, not interlaced")
    try:
        raw = zlib.decompress(b"".join(idat))
    except zlib.error as e:
        raise BadInput(f"{path}: PNG image data does not decompress: {e}")
    stride = width * channels
    if len(raw) != height * (stride + 1):
        raise BadInput(f"{path}: PNG image data is {len(raw)} bytes, expected {height * (stride + 1)}")
    rows, prev = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        line = _unfilter_row(raw[start], bytearray(raw[start + 1:start + 1 + stride]), prev, channels, path, y)
        prev = line
        if channels == 4:  # the page is opaque: drop alpha
            line = bytearray(b for i, b in enumerate(line) if i % 4 != 3)
        rows.append(line)
    return width, height, rows


def most_common_colour(rows, width):
    counts = {}
    for row in rows[::4]:
        for x in range(0, width, 4):
            key = bytes(row[3 * x:3 * x + 3])
            counts[key] = counts.get(key, 0) + 1
    colour, count = max(counts.items(), key=lambda item: item[1])
    return tuple(colour), count / sum(counts.values()), len(counts)


def ink_masks(rows, background):
    """Per row, one byte per pixel: 1 where the pixel differs from the background."""
    tables = [bytes(1 if abs(v - bg) > INK_TOLERANCE else 0 for v in range(256)) for bg in background]
    masks = []
    for row in rows:
        n = len(row) // 3
        combined = 0
        for c in range(3):
            combined |= int.from_bytes(bytes(row[c::3]).translate(tables[c]), "big")
        masks.append(combined.to_bytes(n, "big"))
    return masks


def vertical_runs(masks, width):
    """(x, top, bottom) of every vertical ink run at least MIN_LINE_PX long."""
    runs = []
    pattern = re.compile(b"\x01{%d,}" % MIN_LINE_PX)
    for x, column in enumerate(zip(*masks)):
        for match in pattern.finditer(bytes(column)):
            runs.append((x, match.start(), match.end() - 1))
    return runs


def group_runs(runs):
    """Runs in neighbouring columns with (nearly) the same rows become one line or panel:
    returns (x0, x1, top, bottom)."""
    groups = []
    open_groups = []
    for x, top, bottom in sorted(runs):
        for g in open_groups:
            if g[1] == x - 1 and abs(g[2] - top) <= 3 and abs(g[3] - bottom) <= 3:
                g[1] = x
                break
        else:
            g = [x, x, top, bottom]
            open_groups.append(g)
            groups.append(g)
        open_groups = [g for g in open_groups if g[1] >= x - 1]
    return [tuple(g) for g in groups]


def merge_close_lines(lines):
    """Thin lines a few pixels apart (an antialiased edge and a curve step beside it)."""
    merged = []
    for g in sorted(lines):
        if merged and g[0] - merged[-1][1] <= 4:
            last = merged[-1]
            merged[-1] = (last[0], g[1], min(last[2], g[2]), max(last[3], g[3]))
        else:
            merged.append(g)
    return merged


def find_cdf_frames(lines, masks):
    """Axes frames: >= 4 thin vertical lines with the same top and bottom rows at the
    grid spacing (a gap well above the median gap separates two plots side by side),
    with >= 4 horizontal lines spanning them."""
    thin = [g for g in lines if g[1] - g[0] <= 6]
    by_rows = []
    for g in sorted(thin, key=lambda g: (g[2], g[3], g[0])):
        for group in by_rows:
            if abs(group[0][2] - g[2]) <= 3 and abs(group[0][3] - g[3]) <= 3:
                group.append(g)
                break
        else:
            by_rows.append([g])
    frames = []
    for group in by_rows:
        group = merge_close_lines(group)
        gaps = sorted(b[0] - a[1] for a, b in zip(group, group[1:]))
        if not gaps:
            continue
        max_gap = 1.2 * gaps[len(gaps) // 2]
        clusters = [[group[0]]]
        for a, b in zip(group, group[1:]):
            if b[0] - a[1] > max_gap:
                clusters.append([])
            clusters[-1].append(b)
        for cluster in clusters:
            if len(cluster) < 4:
                continue
            x0, x1 = cluster[0][0], cluster[-1][1]
            top, bottom = min(g[2] for g in cluster), max(g[3] for g in cluster)
            span = x1 - x0 + 1
            full_rows = sum(1 for y in range(top, bottom + 1) if masks[y][x0:x1 + 1].count(1) >= 0.9 * span)
            if full_rows >= 4:
                frames.append((x0, x1, top, bottom))
    return frames


def find_panels(lines):
    """Solid blocks: columns of ink sharing their top and bottom rows over >= 200 px.
    A column broken by a light pixel inside (a white-edged dot) only splits the run, so
    runs within a panel's rows and next to it join it."""
    panels = []
    for g in sorted(lines):
        last = panels[-1] if panels else None
        if last and g[0] - last[1] <= 6 and g[2] >= last[2] - 3 and g[3] <= last[3] + 3:
            panels[-1] = (last[0], max(last[1], g[1]), last[2], last[3])
        elif g[1] - g[0] + 1 >= 20:
            panels.append(g)
    return [p for p in panels if p[1] - p[0] + 1 >= MIN_PANEL_WIDTH_PX]


INK_SPAN = re.compile(b"\x01+")


def count_saturated(rows, masks, box):
    """Coloured pixels in box, looking only at the ink spans of masks (rows of box)."""
    x0, x1, top, bottom = box
    count = 0
    for y in range(top, bottom + 1):
        row = rows[y]
        for span in INK_SPAN.finditer(masks[y - top], x0, x1 + 1):
            for x in range(span.start(), span.end()):
                r, g, b = row[3 * x], row[3 * x + 1], row[3 * x + 2]
                if max(r, g, b) - min(r, g, b) >= SATURATION_MIN:
                    count += 1
    return count


def check(png_path, expect_size, report_path):
    width, height, rows = read_png_rgb(png_path)
    if expect_size and (width, height) != expect_size:
        raise CheckFailed(f"{png_path}: image is {width}x{height} px, expected {expect_size[0]}x{expect_size[1]}")
    background, share, colours = most_common_colour(rows, width)
    if share > 0.995 or colours < 16:
        raise CheckFailed(f"{png_path}: the page is (nearly) uniform: {100 * share:.2f} % background "
                          f"rgb{background}, {colours} colours")
    masks = ink_masks(rows, background)
    lines = group_runs(vertical_runs(masks, width))
    frames = find_cdf_frames(lines, masks)
    panels = find_panels(lines)

    problems, found = [], []
    for box in frames:
        curve = count_saturated(rows, masks[box[2]:box[3] + 1], box)
        found.append(f"CDF plot at x {box[0]}-{box[1]}, y {box[2]}-{box[3]}: {curve} curve px")
        if curve < MIN_CURVE_PIXELS:
            problems.append(f"the CDF plot at x {box[0]}-{box[1]}, y {box[2]}-{box[3]} has no curves "
                            f"({curve} coloured px < {MIN_CURVE_PIXELS})")
    for box in panels:
        x0, x1, top, bottom = box
        # Drawn content: what differs from the panel's own fill (sampled inside its corner).
        fill = tuple(rows[top + 1][3 * (x0 + 1):3 * (x0 + 1) + 3])
        content_masks = ink_masks(rows[top:bottom + 1], fill)
        content = sum(mask[x0:x1 + 1].count(1) for mask in content_masks)
        colour = count_saturated(rows, content_masks, box)
        found.append(f"map panel at x {x0}-{x1}, y {top}-{bottom}: {content} drawn px, {colour} coloured px")
        if content < MIN_MAP_CONTENT_PIXELS or colour < MIN_MAP_COLOUR_PIXELS:
            problems.append(f"the map panel at x {x0}-{x1}, y {top}-{bottom} is empty ({content} drawn px, "
                            f"{colour} coloured px; need {MIN_MAP_CONTENT_PIXELS} and {MIN_MAP_COLOUR_PIXELS})")
    for x0, x1, top, bottom in frames + panels:
        if bottom >= height - 2:
            problems.append(f"the plot at x {x0}-{x1}, y {top}-{bottom} reaches the bottom of the image: the "
                            "window cut it off (take a taller screenshot)")
    plots = len(frames) + len(panels)
    if not frames:
        problems.append("no CDF plot (axes frame with grid lines) found")
    if not panels:
        problems.append("no map panel found")
    if report_path:
        try:
            with open(report_path, encoding="utf-8") as f:
                svgs = len(re.findall(r"<svg[\s>]", f.read()))
        except OSError as e:
            raise BadInput(f"{report_path}: cannot read: {e.strerror}")
        if svgs == 0:
            problems.append(f"{report_path} contains no <svg> plots")
        elif plots != svgs:
            problems.append(f"{report_path} has {svgs} <svg> plots but the screenshot shows {plots} "
                            "(one did not render or is outside the window)")
    summary = f"{png_path}: {width}x{height} px, {len(frames)} CDF plots, {len(panels)} map panels"
    if problems:
        raise CheckFailed(summary + "\n  " + "\n  ".join(found + ["FAIL: " + p for p in problems]))
    return summary + "\n  " + "\n  ".join(found)


def parse_size(text):
    match = re.fullmatch(r"(\d+)x(\d+)", text)
    if not match:
        raise argparse.ArgumentTypeError(f"--size = {text}: must be WIDTHxHEIGHT, e.g. 1400x2400")
    return int(match.group(1)), int(match.group(2))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("png", help="screenshot of report.html")
    parser.add_argument("--size", type=parse_size, help="expected image size WIDTHxHEIGHT")
    parser.add_argument("--report", help="the report.html: its <svg> count must match the plots found")
    args = parser.parse_args()
    try:
        print("report screenshot ok: " + check(args.png, args.size, args.report))
        return 0
    except BadInput as e:
        print(f"check_report_screenshot: {e}", file=sys.stderr)
        return 2
    except CheckFailed as e:
        print(f"check_report_screenshot: the screenshot does not show the report's plots: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
