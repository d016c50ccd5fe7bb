image: tb4_map.pgm
resolution: 0.05
origin: [-13.8, -10.5, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
