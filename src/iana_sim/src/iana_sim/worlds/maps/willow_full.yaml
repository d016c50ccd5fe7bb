# Willow Garage office floor plan, from ros-simulation/stage_ros (world/willow-full.pgm, BSD licence), as
# copied into shared/datasets/floorplans/ros_maps. Scale from stage_ros world/willow-erratic.world:
# floorplan size [54.0 58.7] m for 540 x 587 px, i.e. 0.1 m per pixel. The origin is arbitrary.
image: willow_full.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
