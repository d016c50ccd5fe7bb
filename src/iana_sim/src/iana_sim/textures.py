"""Images drawn into camera frames: FHNW-style door-sign plates and people's face photos."""
import glob
import os

import cv2
import numpy as np
from PIL import Image, ImageDraw, ImageFont

FONT_DIR = '/usr/share/fonts/truetype/dejavu'   # fonts-dejavu-core
_BOLD = os.path.join(FONT_DIR, 'DejaVuSans-Bold.ttf')
_REGULAR = os.path.join(FONT_DIR, 'DejaVuSans.ttf')
SIGN_PX_PER_M = 3000       # texture resolution: 0.33 mm per pixel, finer than any camera sees it
# LFW deep-funneled photos are 250 x 250 with the face centred; this crop keeps forehead to chin.
FACE_CROP = (slice(45, 205), slice(60, 190))
FACE_WIDTH_M = 0.20        # m, width of the cropped region on the person's head (an adult face with ears ~0.16 m)
FACE_HEIGHT_M = FACE_WIDTH_M * 160 / 130


def _font(path, size):
    return ImageFont.truetype(path, size)


def render_door_sign(sign):
    """BGR texture of a plate: room number on a tiled panel, name lines on a plain background (thesis 3.13.1).

    Args:
        sign: world.DoorSign (its width and plate_height set the aspect).
    """
    w = int(round(sign.width * SIGN_PX_PER_M))
    h = int(round(sign.plate_height * SIGN_PX_PER_M))
    img = Image.new('RGB', (w, h), (246, 246, 242))
    draw = ImageDraw.Draw(img)
    panel_h = int(0.42 * h)
    margin = int(0.06 * w)
    # The tiled pattern: light grey tiles separated by white grout, as on the FHNW plates.
    tile = max(8, int(0.035 * h))
    for ty in range(0, panel_h, tile):
        for tx in range(0, w, tile):
            shade = 205 + 12 * (((tx // tile) + (ty // tile)) % 2)
            draw.rectangle([tx + 2, ty + 2, tx + tile - 2, ty + tile - 2], fill=(shade, shade, shade - 4))
    room_font = _font(_BOLD, int(0.30 * h))
    bbox = draw.textbbox((0, 0), sign.room, font=room_font)
    draw.text((margin, (panel_h - (bbox[3] - bbox[1])) // 2 - bbox[1]), sign.room, fill=(25, 25, 30), font=room_font)
    y = panel_h + int(0.06 * h)
    line_h = (h - y - int(0.05 * h)) / max(1, len(sign.lines))
    for i, text in enumerate(sign.lines):
        size = int(min(0.75 * line_h, 0.085 * h))
        font = _font(_BOLD if i == 0 else _REGULAR, size)
        # Shrink long lines to the plate width.
        while size > 8 and draw.textlength(text, font=font) > w - 2 * margin:
            size -= 2
            font = _font(_BOLD if i == 0 else _REGULAR, size)
        draw.text((margin, int(y + i * line_h)), text, fill=(30, 30, 35), font=font)
    draw.rectangle([0, 0, w - 1, h - 1], outline=(150, 150, 150), width=max(2, w // 200))
    return cv2.cvtColor(np.asarray(img), cv2.COLOR_RGB2BGR)


def load_face_photos(folder, limit=15):
    """Cropped face photos (BGR) from a folder of JPEG/PNG/PGM images, sorted by name; [] if none."""
    files = sorted(f for ext in ('*.jpg', '*.jpeg', '*.png', '*.pgm')
                   for f in glob.glob(os.path.join(folder, ext)))[:limit]
    faces = []
    for f in files:
        img = cv2.imread(f, cv2.IMREAD_COLOR)
        if img is None:
            continue
        if img.shape[:2] == (250, 250):
            img = img[FACE_CROP]
        faces.append(img)
    return faces
