# Every label IANA knows for the current map (latched, republished on change).
std_msgs/Header header         # frame_id "map"
MapLabel[] labels
