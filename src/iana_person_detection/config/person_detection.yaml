# person_detection node (loaded by launch/person_detection.launch). Numbers are justified in
# docs/benchmarks.md; names follow thesis §4.9.1.1 where it had them.
detector: hog                   # hog (dlib: 99.6 % LFW recall, few false positives) | haar (OpenCV, faster)
scale_factor: 0.5               # detection runs on the ROI scaled by this; recognition uses full resolution
hog_upsample: 1                 # dlib pyramid upsampling: 1 finds faces down to ~40 px in the scaled image (80 px at 720p)
haar_cascade: haarcascade_frontalface_default.xml   # file in /usr/share/opencv4/haarcascades (opencv-data)
haar_min_neighbors: 5           # overlapping raw detections needed to accept a Haar face
haar_min_size: 30               # px in the scaled image: smallest Haar face searched
start_x: -1                     # px; ROI [start_x, end_x) x [start_y, end_y) in full resolution; -1 = whole image
end_x: 700                      # px
start_y: 0                      # px
end_y: 300                      # px
full_detection_interval: 3      # frames; the whole ROI is searched every 3rd frame (and whenever nobody is tracked),
                                # in between only around recent tracks (a few ms instead of ~90 ms; a newcomer next to
                                # a tracked person waits at most 2 frames)
track_search_margin: 0.75       # tracked search window = the track's last box + 0.75 of its size on every side
track_search_face_px: 100       # px; the window is scaled so the face is 100 px wide (HOG's window is 80 px: no upsampling)
track_search_max_age: 0.5       # s; tracks seen this recently are searched around
min_face_size: 40               # px (full resolution); smaller boxes are not embedded (too little detail)
ignore_images_older_than: 1.0   # s; older frames are dropped unprocessed (buffered frames would lag behind)
match_threshold: 0.5            # mean Euclidean distance of a track's frames to a person mean: known if <= (benchmark: open set)
min_track_frames: 3             # frames after which a face is always called known/unknown (entered debounce): each frame
                                # costs a ~125 ms embedding, 3 frames fit the 0.5 s greeting (benchmark: 100 % known named,
                                # 0 % strangers named at 3 frames, as at 5)
early_known_frames: 2           # a clear known face is named after this many frames (0 = wait for min_track_frames):
early_known_distance: 0.45      # ... if its mean frame distance is <= this (benchmark: 98.6 % of known tracks, no stranger below 0.525)
early_unknown_frames: 2         # a clear stranger is reported after this many frames (0 = wait):
early_unknown_distance: 0.55    # ... if the mean distance to everybody is >= this (benchmark: 97 % of strangers at 2 frames;
                                # no known track's 2-frame mean above 0.515, so none declared unknown)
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
