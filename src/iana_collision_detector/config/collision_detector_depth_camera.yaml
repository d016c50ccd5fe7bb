# collision_detector for a limited-FOV depth sensor (Kinect One / ZED via depth-to-laserscan, thesis 3.7.2).

# [rad] inner part of the ~70 deg depth scan that counts as "ahead"; the outer beams see walls to the side.
sector_width: 0.785398
base_frame: base_link
# [beams] a depth camera reports nothing (or below range_min) for objects closer than ~0.5 m; when 20 of the
# ~360 sector beams (about 2.5 deg, a chair leg at 0.5 m) do so, something fills the blind zone: 0 m is published.
too_close_min_count: 20
