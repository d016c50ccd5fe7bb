"""FHNW-style door-sign generator for tests and the benchmark (own code; PIL for text, OpenCV for the camera).

A white plate carries a room number on a tiled grey panel and left-aligned German name lines below it
(first line bold; long lines wrap with a tight line gap, as thesis figure 35 shows). The plate is put on a
wall by a pinhole projection and degraded by light gradients, cast shadows, blur, noise and JPEG, at three
levels. Person names are drawn from a list that the default lexicon does not contain, so the benchmark
also measures text the lexicon cannot fix.
"""

import random
from dataclasses import dataclass, field
from typing import List, Sequence, Tuple

import cv2
import numpy as np
from PIL import Image, ImageDraw, ImageFont

FONT_DIR = '/usr/share/fonts/truetype/dejavu/'
FONT_REGULAR = FONT_DIR + 'DejaVuSans.ttf'
FONT_BOLD = FONT_DIR + 'DejaVuSans-Bold.ttf'

SCHOOLS = ('Hochschule für Technik FHNW', 'Hochschule für Wirtschaft FHNW', 'Hochschule für Life Sciences FHNW',
           'Hochschule für Angewandte Psychologie FHNW', 'Hochschule für Gestaltung und Kunst FHNW')
INSTITUTES = ('Institut für 4D-Technologien', 'Institut für Mobile und Verteilte Systeme', 'Institut für Data Science',
              'Institut für Geomatik', 'Institut für Automation', 'Institut für Interaktive Technologien',
              'Institut für Medizintechnik und Medizininformatik', 'Institut für Produkt- und Produktionsengineering')
ROLES = ('Studiengang Informatik', 'Media-Labor IMVS/I4DS/SGI', 'Laborraum IMVS', 'Sekretariat', 'Büro',
         'Teeküche', 'Besprechungsraum', 'Prüfungsraum', 'Werkstatt', 'Bibliothek', 'Lernzone Süd')
FIRST_NAMES = ('Jürgen', 'Sören', 'Jörg', 'Björn', 'Anna', 'Käthi', 'Beat', 'Urs', 'Müriel', 'Zoë', 'Lukas',
               'Marlène', 'Hans-Peter', 'Dörte', 'Reto', 'Céline')
LAST_NAMES = ('Schröder', 'Weiß', 'Brändli', 'Hügli', 'Müller', 'Kälin', 'Zürcher', 'Grünig', 'Köhler',
              'Strauß', 'Bösch', 'Jäggi', 'Meier', 'Wüthrich', 'Gößwein', 'Nägeli', 'Fässler', 'Rüegg')
TITLES = ('', '', 'Prof. ', 'Dr. ', 'Prof. Dr. ')
ROOM_LETTERS = 'ABCDEFGHK'


@dataclass(frozen=True)
class Level:
    name: str
    yaw_deg: float          # max |yaw| of the plate against the camera
    pitch_deg: float        # max |pitch|
    plate_width: Tuple[float, float]  # share of the frame width
    gradient: float         # max brightness drop across the frame, 0..1
    shadow_probability: float
    shadow_strength: Tuple[float, float]  # brightness factor inside the shadow
    blur_sigma: Tuple[float, float]        # px
    motion_blur_probability: float
    noise_sigma: Tuple[float, float]       # grey levels
    jpeg_quality: Tuple[int, int]


LEVELS = {
    'easy': Level('easy', 5, 3, (0.55, 0.65), 0.1, 0.0, (1, 1), (0.0, 0.5), 0.0, (0, 2), (85, 95)),
    'medium': Level('medium', 20, 6, (0.45, 0.60), 0.25, 0.4, (0.45, 0.7), (0.6, 1.2), 0.0, (3, 6), (60, 85)),
    'hard': Level('hard', 38, 10, (0.32, 0.45), 0.45, 0.8, (0.35, 0.6), (1.0, 2.0), 0.5, (6, 12), (35, 60)),
}


@dataclass
class SignContent:
    room: str
    lines: List[str]  # logical lines (a wrapped line is one entry)


@dataclass
class SyntheticSign:
    image: np.ndarray           # BGR, frame size
    content: SignContent
    level: str
    corners: np.ndarray         # plate corners in the frame (TL, TR, BR, BL), px
    meta: dict = field(default_factory=dict)


def random_room(rng: random.Random) -> str:
    suffix = '' if rng.random() < 0.5 else str(rng.randint(1, 29))
    return '%d.%d%s%s' % (rng.randint(0, 9), rng.randint(0, 4), rng.choice(ROOM_LETTERS), suffix)


def random_content(rng: random.Random) -> SignContent:
    lines = [rng.choice(SCHOOLS), rng.choice(INSTITUTES)]
    for _ in range(rng.randint(0, 2)):
        if rng.random() < 0.5:
            lines.append(rng.choice(ROLES))
        else:
            lines.append(rng.choice(TITLES) + rng.choice(FIRST_NAMES) + ' ' + rng.choice(LAST_NAMES))
    unique = list(dict.fromkeys(lines))
    return SignContent(random_room(rng), unique)


def _wrap(text: str, font: ImageFont.FreeTypeFont, max_width: int) -> List[str]:
    words, rows, current = text.split(' '), [], ''
    for word in words:
        trial = (current + ' ' + word).strip()
        if current and font.getlength(trial) > max_width:
            rows.append(current)
            current = word
        else:
            current = trial
    rows.append(current)
    return rows


def render_plate(content: SignContent, rng: random.Random, width: int = 900, height: int = 560,
                 wrap_width: int = 0) -> Tuple[np.ndarray, List[str]]:
    """Draws the sign itself (gray, frontal); returns it and the lines that fit on the plate.

    wrap_width: px per name line before it wraps (0: the plate's width).
    """
    plate = Image.new('L', (width, height), 245)
    draw = ImageDraw.Draw(plate)
    panel = (30, 30, width - 30, 250)
    draw.rectangle(panel, fill=222)
    pattern = rng.choice(('grid', 'hatch', 'tiles'))
    step = rng.choice((18, 22, 26))
    for x in range(panel[0], panel[2], step):
        if pattern in ('grid', 'tiles'):
            draw.line((x, panel[1], x, panel[3]), fill=185, width=2 if pattern == 'tiles' else 1)
        if pattern == 'hatch':
            draw.line((x, panel[1], min(panel[2], x + (panel[3] - panel[1])), panel[3]), fill=190, width=1)
    for y in range(panel[1], panel[3], step):
        if pattern in ('grid', 'tiles'):
            draw.line((panel[0], y, panel[2], y), fill=185, width=2 if pattern == 'tiles' else 1)
    number_font = ImageFont.truetype(FONT_BOLD, rng.randint(120, 150))
    draw.text((60, 140), content.room, font=number_font, fill=25, anchor='lm')
    size = rng.randint(30, 36)
    y = 280
    max_width = wrap_width or (width - 90)
    drawn = []
    for index, line in enumerate(content.lines):
        font = ImageFont.truetype(FONT_BOLD if index == 0 else FONT_REGULAR, size)
        rows = _wrap(line, font, max_width)
        if y + len(rows) * size > height - 15 or any(font.getlength(r) > width - 60 for r in rows):
            break
        for row in rows:
            draw.text((45, y), row, font=font, fill=25)
            y += int(size * 1.15)  # a wrapped continuation follows tightly
        y += int(size * 0.7)  # the next entry after a visibly larger gap
        drawn.append(line)
    return np.asarray(plate), drawn


def _project_corners(width: float, height: float, yaw: float, pitch: float, focal: float) -> np.ndarray:
    half = np.array([[-width / 2, -height / 2, 0], [width / 2, -height / 2, 0],
                     [width / 2, height / 2, 0], [-width / 2, height / 2, 0]])
    cy, sy, cp, sp = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
    rot_y = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rot_x = np.array([[1, 0, 0], [0, cp, -sp], [0, sp, cp]])
    points = half @ (rot_y @ rot_x).T + np.array([0, 0, 3.0 * width])
    return focal * points[:, :2] / points[:, 2:3]


def _wall(rng: random.Random, frame: Tuple[int, int]) -> np.ndarray:
    base = rng.randint(150, 215)
    tint = np.array([rng.uniform(0.92, 1.0), rng.uniform(0.95, 1.0), rng.uniform(0.95, 1.05)])
    wall = np.full((frame[1], frame[0], 3), base, np.float32) * tint
    texture = cv2.GaussianBlur(np.random.default_rng(rng.randint(0, 2 ** 31)).normal(0, 4, frame[::-1]).astype(np.float32), (0, 0), 3)
    return wall + texture[:, :, None]


def _shadow_mask(rng: random.Random, frame: Tuple[int, int], quad: np.ndarray) -> np.ndarray:
    """A soft- or hard-edged shadow (a door frame or a person) crossing the plate."""
    width, height = frame
    mask = np.zeros((height, width), np.float32)
    cx = rng.uniform(quad[:, 0].min(), quad[:, 0].max())
    slant = rng.uniform(-0.4, 0.4) * height
    polygon = np.array([[cx, 0], [cx + slant, height], [width if rng.random() < 0.5 else 0, height],
                        [width if rng.random() < 0.5 else 0, 0]], np.int32)
    cv2.fillPoly(mask, [polygon], 1.0)
    softness = rng.choice((0.0, 3.0, 15.0, 40.0))
    if softness > 0:
        mask = cv2.GaussianBlur(mask, (0, 0), softness)
    return mask


def render_sign(content: SignContent, level: str, rng: random.Random,
                frame: Tuple[int, int] = (1280, 960)) -> SyntheticSign:
    """Renders content as a camera frame at the given difficulty level ('easy', 'medium', 'hard')."""
    spec = LEVELS[level]
    # Half of the signs are set narrower, so long entries wrap onto a second row (joined by the reader).
    plate, drawn = render_plate(content, rng, wrap_width=0 if rng.random() < 0.5 else rng.randint(450, 650))
    content = SignContent(content.room, drawn)
    ph, pw = plate.shape
    yaw = np.radians(rng.uniform(-spec.yaw_deg, spec.yaw_deg))
    pitch = np.radians(rng.uniform(-spec.pitch_deg, spec.pitch_deg))
    quad = _project_corners(pw, ph, yaw, pitch, focal=1.0)
    target_width = rng.uniform(*spec.plate_width) * frame[0]
    quad *= target_width / (quad[:, 0].max() - quad[:, 0].min())
    quad -= quad.min(axis=0)
    span = quad.max(axis=0)
    offset = np.array([rng.uniform(0.02, 0.98) * max(1.0, frame[0] - span[0]),
                       rng.uniform(0.05, 0.95) * max(1.0, frame[1] - span[1])])
    quad = (quad + offset).astype(np.float32)
    source = np.float32([[0, 0], [pw, 0], [pw, ph], [0, ph]])
    homography = cv2.getPerspectiveTransform(source, quad)
    warped = cv2.warpPerspective(plate.astype(np.float32), homography, frame, flags=cv2.INTER_AREA)
    coverage = cv2.warpPerspective(np.ones_like(plate, np.float32), homography, frame, flags=cv2.INTER_AREA)
    image = _wall(rng, frame)
    image = image * (1 - coverage[:, :, None]) + warped[:, :, None] * coverage[:, :, None]
    # Lighting: a linear gradient in a random direction, then a cast shadow.
    angle = rng.uniform(0, 2 * np.pi)
    xs, ys = np.meshgrid(np.linspace(-1, 1, frame[0]), np.linspace(-1, 1, frame[1]))
    ramp = (xs * np.cos(angle) + ys * np.sin(angle)) / np.sqrt(2) * 0.5 + 0.5
    light = 1.0 - spec.gradient * ramp
    shadowed = rng.random() < spec.shadow_probability
    if shadowed:
        strength = rng.uniform(*spec.shadow_strength)
        light = light * (1.0 - (1.0 - strength) * _shadow_mask(rng, frame, quad))
    image = image * light[:, :, None].astype(np.float32)
    sigma = rng.uniform(*spec.blur_sigma)
    if sigma > 0.05:
        image = cv2.GaussianBlur(image, (0, 0), sigma)
    motion = rng.random() < spec.motion_blur_probability
    if motion:
        length = rng.randint(5, 9)
        kernel = np.zeros((length, length), np.float32)
        kernel[length // 2, :] = 1.0 / length
        rotation = cv2.getRotationMatrix2D((length / 2 - 0.5, length / 2 - 0.5), rng.uniform(0, 180), 1.0)
        kernel = cv2.warpAffine(kernel, rotation, (length, length))
        image = cv2.filter2D(image, -1, kernel / max(kernel.sum(), 1e-6))
    noise = rng.uniform(*spec.noise_sigma)
    if noise > 0:
        image = image + np.random.default_rng(rng.randint(0, 2 ** 31)).normal(0, noise, image.shape)
    image = np.clip(image, 0, 255).astype(np.uint8)
    quality = rng.randint(*spec.jpeg_quality)
    ok, encoded = cv2.imencode('.jpg', image, [cv2.IMWRITE_JPEG_QUALITY, quality])
    image = cv2.imdecode(encoded, cv2.IMREAD_COLOR) if ok else image
    meta = {'yaw_deg': float(np.degrees(yaw)), 'pitch_deg': float(np.degrees(pitch)), 'shadow': shadowed,
            'blur_sigma': sigma, 'motion_blur': motion, 'noise_sigma': noise, 'jpeg_quality': quality,
            'plate_width_px': float(target_width)}
    return SyntheticSign(image, content, level, quad, meta)


def generate(count: int, level: str, seed: int) -> List[SyntheticSign]:
    """count signs at one level; the same seed gives the same signs."""
    rng = random.Random('%s-%d' % (level, seed))
    return [render_sign(random_content(rng), level, rng) for _ in range(count)]


def default_lexicon_entries() -> Sequence[str]:
    """The institutional phrases a FHNW building's lexicon would list (person names deliberately absent)."""
    return SCHOOLS + INSTITUTES + ROLES
