# Global planner (GlobalPlanner namespace, as the ROS global_planner package): cost-aware A* on the global costmap.
GlobalPlanner:
  # 8 (Moore neighbourhood) gives optimal 8-connected paths, then any-angle smoothing. 4 (von Neumann) is the
  # thesis' global_planner A* baseline (thesis 3.4.3.1.3, suboptimal staircase paths), kept for comparison.
  connectivity: 8
  use_dijkstra: false    # A* with the octile heuristic: same optimal cost, far fewer cells expanded
  # false: a goal in never-seen space is rejected (turtlebot's navfn allow_unknown: false). Explorers that
  # send frontier goals need true.
  allow_unknown: false
  unknown_cost: 200      # [0..252] cost assumed for unknown cells when allow_unknown: passable but avoided
  # Step cost = length * (neutral_cost + cost_factor * cell cost), navfn's translation. With 0.8 a cell at
  # 0.30 m from a wall (cost 169) costs 3.7x a free cell: the path keeps to the middle where there is room,
  # yet a door is crossed rather than detoured around.
  neutral_cost: 50.0
  cost_factor: 0.8
  smooth_path: true      # straight shortcuts where they cost no more than the grid path (any-angle result)
  default_tolerance: 0.0 # [m] 0: a goal on a blocked cell is refused with a reason instead of moved
  # [0..8] ALT landmarks computed in a background thread once a map has been planned on twice (1.7-1.9 s CPU
  # on a 60 x 60 m map at 5 cm); the worst plan there drops from ~120-150 to 66-74 ms CPU with the same optimal
  # paths (docs/move_base/planner_speed.md). 0: octile heuristic only, no background thread.
  landmarks: 8
