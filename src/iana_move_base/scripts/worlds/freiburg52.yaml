# Benchmark world: the real Freiburg building 052 scan (ipa_room_segmentation, 0.05 m/px, 32.2 m x 17.7 m) at its
# true scale. Start = the free cell with the most clearance (3.65 m).
name: freiburg52
start: [17.72, 5.22, 0.0]
occupancy: /work/shared/datasets/floorplans/ipa_room_segmentation/Freiburg52_scan.yaml
