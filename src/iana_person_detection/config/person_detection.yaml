# person_detection node (loaded by launch/person_detection.launch). Numbers are justified in
# docs/benchmarks.md; names follow thesis §4.9.1.1 where it had them.
detector: hog                   # hog (dlib: 99.6 % LFW recall, few false positives) | haar (OpenCV, faster)
scale_factor: 0.5               # detection runs on the ROI scaled by this; recognition uses full resolution
hog_upsample: 1                 # dlib pyramid upsampling: 1 finds faces down to ~40 px in the scaled image (80 px at 720p)
haar_cascade: haarcascade_frontalface_default.xml   # file in /usr/share/opencv4/haarcascades (opencv-data)
haar_min_neighbors: 5           # overlapping raw detections needed to accept a Haar face
haar_min_size: 30               # px in the scaled image: smallest Haar face searched
detection_threads: 2            # HOG's full detection runs on this many column strips in parallel threads (dlib releases
                                # the GIL), so a frame uses the robot's 2 cores: at the home tilt 78.3 ms CPU in 2 strips vs
                                # 65.6 in one (+19 %: the overlap), wall time about half with a free second core, the same
                                # faces found (benchmark_face_band.py --strips 2). 1 = one thread (a busy second core); allowed 1..8
hog_strip_overlap: 192          # px at full resolution shared by neighbouring strips: a face box up to ~130 px wide (0.8 m
                                # away, the nearest of interest) crossing the cut lies whole in one strip; >= 0
start_x: -1                     # px; ROI [start_x, end_x) x [start_y, end_y) in full resolution; -1 = whole image
end_x: 700                      # px
start_y: 0                      # px
end_y: 300                      # px
face_band: true                 # full detection only above the lowest row where a face of interest can appear at the
                                # head's current tilt (joint_states); the whole ROI while no recent tilt is known.
                                # Same recall, 47 % of the CPU at tilt 0, 81 % at -0.3 rad (benchmark_face_band.py, docs/benchmarks.md)
tilt_joint: tilt_joint          # joint in joint_states that tilts the wide camera (URDF; > 0 looks down)
tilt_window_sec: 0.3            # s; the most upward tilt within this of the image stamp is used (the head may move)
joint_state_timeout_sec: 1.0    # s; without a tilt sample this close to the image stamp the whole ROI is searched
camera_height: 0.67             # m; wide camera above the floor (URDF: base 0.0102 + 0.58 + 0.03 + 0.03 + 0.02)
camera_hfov: 1.9199             # rad (110 deg) across the image, equidistant fisheye (thesis §3.2.1, iana_sim)
camera_vfov: 0.9425             # rad (54 deg)
face_min_height: 1.0            # m; lowest chin searched: a seated adult (standing people are higher)
face_min_distance: 0.8          # m; nearest face of interest
face_max_distance: 4.0          # m; farthest face of interest (~25 px there: beyond, faces are too small to embed anyway);
                                # the band ends nearer, where faces get smaller than the full detection finds (below)
face_band_margin: 0.05          # rad (~38 px) below the computed row: servo error, floor slope, a bowed head
face_width: 0.16                # m; width of dlib's face box on a real face (105 px of a 250 px LFW photo of ~0.38 m)
face_band_hog_min_px: 72.0      # px in HOG's top pyramid level (its window is 80 px); / (scale_factor * 2^hog_upsample)
                                # = 72 px at full resolution = faces up to 1.48 m away: the band ends there, farther
                                # (smaller, lower) faces are not found by the full detection anyway (HOG 0.5/1: 72-80 px
                                # 11/11, 64-72 px 18/20, 56-64 px 19/28). At the face tracker's home tilt (-0.35 rad)
                                # 504 instead of 608 rows, 65.4 vs 81.7 ms CPU, no face lost (benchmark_face_band.py).
                                # Haar: haar_min_size / scale_factor. 0 = the band reaches face_max_distance
full_detection_interval: 3      # frames; the whole ROI is searched every 3rd frame (and whenever nobody is tracked),
                                # in between only around recent tracks (a few ms instead of ~90 ms; a newcomer next to
                                # a tracked person waits at most 2 frames)
track_search_margin: 0.75       # tracked search window = the track's last box + 0.75 of its size on every side
track_search_face_px: 100       # px; the window is scaled so the face is 100 px wide (HOG's window is 80 px: no upsampling)
track_search_max_age: 0.5       # s; tracks seen this recently are searched around
min_face_size: 40               # px (full resolution); smaller boxes are not embedded (too little detail)
ignore_images_older_than: 1.0   # s; older frames are dropped unprocessed (buffered frames would lag behind)
match_threshold: 0.5            # mean Euclidean distance of a track's frames to a person mean: known if <= (benchmark: open set)
min_track_frames: 2             # frames after which a face is called known/unknown (entered debounce): each frame
                                # costs a ~125 ms embedding, so 2 frames (+ ~90 ms detection, ~70 ms transport) fit the
                                # 0.5 s greeting (benchmark: 99.9 % of known tracks named, 0 % strangers named at 2 frames)
early_known_frames: 2           # only act when min_track_frames is raised: a clear known face is named after this many
early_known_distance: 0.45      # ... frames if its mean frame distance is <= this (benchmark: 98.6 % of known tracks)
early_unknown_frames: 2         # ... a clear stranger is reported after this many frames
early_unknown_distance: 0.55    # ... if the mean distance to everybody is >= this (benchmark: 97 % of strangers at 2 frames)
max_embeddings_per_frame: 1     # faces embedded per frame (0 = all): two faces entering together are then greeted one
                                # after the other (the one nearest a decision, then the larger, first) instead of both
                                # after 4 embeddings (~0.6 s); a frame then costs at most detection + one embedding
same_track_distance: 0.6        # Euclidean; a face continues a track when this close to its recent mean
overlap_track_distance: 0.75    # Euclidean; ... or this close if its box overlaps the track's last box
min_track_overlap: 0.3          # intersection over union that counts as "the same place as last frame"
reembed_interval_sec: 0.5       # s; a recognised face that stays in place (IoU >= min_reuse_overlap) is re-embedded
                                # only this often: an embedding costs 133 ms CPU, detection at the default ~95 ms
min_reuse_overlap: 0.5          # IoU with a recognised track's last box that lets a face skip the embedding
leave_timeout_sec: 5.0          # s out of view before "left": the original code's memory (10 checks at 2 Hz); 2 s split
                                # tracks in the simulator, where a small face is missed for 2-3 frames in a row
min_confidence_update: 0.8      # confidence = 1 - distance/2; 0.8 = distance 0.4 to the person's mean (benchmark: 85 % of own frames, 0 of 108414 others)
feature_update_interval_sec: 10.0   # s; at most one learnt vector per person per interval, so 30 vectors span minutes
person_max_feature_vector_count: 30 # vectors per person in the local copy (the store enforces its own, same value)
camera_timeout_sec: 5.0         # s without a processed image = camera stopped (error logged; leave timeouts then run on the clock)
gallery_refresh_period_sec: 5.0 # s between get_all_persons reloads (people added meanwhile become known)
model_dir: ""                   # folder with the dlib .dat models; "" = the face_recognition_models package
