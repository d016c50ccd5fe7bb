# Benchmark world: HouseExpo plan 4e7034e3b1d9ca9ea7abec588c4efffb (0.01 m/px, 29.4 m x 11.3 m) at its true
# scale. Start = the free cell with the most clearance.
name: houseexpo_4e70
start: [16.92, 4.62, 0.0]
occupancy: /work/shared/datasets/floorplans/houseexpo/4e7034e3b1d9ca9ea7abec588c4efffb.yaml
