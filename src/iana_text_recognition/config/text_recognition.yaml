# text_recognition_node: loaded into the node's private namespace by launch/text_recognition.launch.
# Pixel values are px of the *working image*: the frame rescaled so that the median name line is
# reference_name_line_height_px high (the thesis' kernels were tuned on zoom frames at that text size).

# --- Thesis detectors (section 4.13.1.1); shapes are [width, height] in px --------------------------
name_detection:
  kernel_grad_shape: [2, 2]          # morphological gradient: strokes -> edges
  kernel_close_shape: [20, 10]       # smears letters and words of one line into one blob, not two lines
  threshold_min_text_ratio: 0.5      # share of blob pixels in a contour's box; clutter is less compact
  threshold_min_height: 15           # px, smaller blobs are noise
  threshold_min_width: 50            # px, shorter blobs are single letters or marks
number_detection:
  kernel_remove_background_shape: [10, 10]  # opening erases the panel's thin tile lines, keeps bold digits
  kernel_grad_shape: [2, 2]
  kernel_close_shape: [100, 50]      # fuses the widely spaced large digits into one blob
  threshold_min_text_ratio: 0.5
  threshold_min_height: 80           # px, the room number is ~3x a name line
  threshold_min_width: 40            # px

# --- Scale and region ----------------------------------------------------------------------------
reference_name_line_height_px: 40.0  # px; puts room digits (~3x a line) above number min height 80
min_scale: 0.5                       # never shrink more (small text would vanish)
max_scale: 4.0                       # never enlarge more (cost grows with the square; lines < 12 px are unreadable)
min_line_height_px: 6                # px at the native scale: smallest line used to estimate the scale
estimate_min_text_ratio: 0.35        # fill ratio (of the rotated rectangle) for the scale estimate's smear
estimate_close_height_px: 3          # px; the estimate's smear is [kernel_close width, this]: keeps slanted lines whole
region_margin_lines: [4.0, 9.0, 8.0, 4.0]  # line heights added left, up, right, down around the lines found

# --- Light and binarisation -----------------------------------------------------------------------
background_kernel_px: 61             # px; lighting estimate, wider than the thickest stroke (~20 px)
max_text_brightness: 0.75            # text is darker than 75 % of the local paper brightness

# --- Crops ----------------------------------------------------------------------------------------
recognize_flattened: false           # false: engines read the camera pixels (PP-OCR drops spaces on flattened crops)
crop_padding_ratio: 0.2              # of the box height, keeps ascenders and the deskewed corners
max_deskew_deg: 10.0                 # deg; larger estimates are noise (short words), keystone is smaller
same_line_gap_ratio: 1.0             # boxes on one line closer than this many line heights are one text
stacked_line_height_ratio: 1.7       # a name box taller than this x the median holds fused rows: split it

# --- Line joining (thesis section 3.13.3) -----------------------------------------------------------
line_join_max_squared_distance_px2: 300.0  # px^2 (17 px = 0.43 line): wrapped rows sit closer, entries farther

# --- Recognition ----------------------------------------------------------------------------------
room_number_engine: rapidocr         # 'rapidocr' or 'tesseract' (docs/benchmarks: Tesseract misreads 5 as 3)
name_line_engine: rapidocr           # 'rapidocr' or 'tesseract'; a missing engine is replaced by the other
language: deu                        # Tesseract language
tesseract_timeout_sec: 5.0           # s per crop (~0.2 s normally); a hung Tesseract is killed, the crop skipped
ocr_threads: 0                       # onnxruntime threads, 0 = one per core
min_confidence: 0.5                  # 0..1; lower readings are mostly false detections
min_name_line_chars: 2               # shorter name lines are stray marks
try_inverted: true                   # no room number found: read the negative too (light text on dark panels)
full_detection_fallback: false       # true: RapidOCR's own detector when the morphology finds nothing (~2-5 s)
fallback_max_side_px: 1280           # px, frame size for that detector

# --- Correction (thesis section 5.7.4) --------------------------------------------------------------
room_number_patterns:                # Python regular expressions, whole text; FHNW 5.2C / 5.2H12, other campuses 32-069T
  - '[0-9]\.[0-9][A-Z][0-9]{0,2}'
  - '[A-Z]{0,2}[0-9]{1,3}-[0-9]{3,4}[A-Z]{0,2}'
max_room_substitutions: 1            # look-alike swaps (5/S, 0/O, 8/B ...) allowed to fit a pattern
lexicon_file: '$(find iana_text_recognition)/config/lexicon_fhnw.txt'  # set by the launch file; '' = none
lexicon_words: []                    # extra single words
lexicon_max_relative_distance: 0.25  # edit distance / length allowed for a correction

# --- Node -----------------------------------------------------------------------------------------
max_rate_hz: 1.0                     # Hz, frames read at most; the newest frame is read, older ones dropped
