# iana_navigation_node: the single entry point for driving (thesis 3.6).
# The durations must be finite and > 0 (result_timeout >= 0); anything else is logged as an error and the default used.
server_timeout: 5.0          # s to wait for a downstream action server before the goal fails (NAVIGATION_UNAVAILABLE / STUCK)
handover_timeout: 10.0       # s the previous driver gets to stop (move_base brakes and cancels within ~1 s)
poll_period: 0.05            # s between checks of preemption and downstream state: 20 Hz, below one move_base control cycle
result_timeout: 2.0          # s to wait for a downstream result message after its terminal status (actionlib sends them on two topics; without it a timed-out exploration was reported with error_code NONE)
move_base_action: move_base                        # iana_move_base
frontier_action: iana/driver/explore_frontier      # iana_driver frontier_explorer_node
random_action: iana/driver/explore_random          # iana_driver random_explorer_node
base_frame: base_footprint   # GoToResult.final_pose = TF <target frame> -> base_frame at the end (REP 105)
