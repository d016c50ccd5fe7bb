# A text attached to a place in the map (a room number, a name line, a person's office).
uint8 KIND_ROOM_NUMBER = 0
uint8 KIND_NAME_LINE   = 1
uint8 KIND_OTHER       = 2

uint32 id                      # stable id, > 0
uint8 kind                     # KIND_*
string text                    # the label, UTF-8
geometry_msgs/Pose pose        # m, where the label is (e.g. the door sign) in the MapLabels frame
geometry_msgs/Pose approach_pose  # m, where the robot should stand to reach the label (in front of the door)
