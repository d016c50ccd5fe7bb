# A world from a real plan: the Willow Garage office floor (54 m x 58.7 m), the stage_ros floor plan in
# shared/datasets/floorplans (see maps/willow_full.yaml for source and scale). Unknown (grey) cells are
# outside the building and solid. The robot starts in the wide open area east of the centre (4 m from the nearest wall).
name: willow_garage
start: [38.0, 24.75, 0.0]
wall_height: 2.8
occupancy: maps/willow_full.yaml
unknown_is_occupied: true
