# An unknown person has been out of view for longer than the tracker's leave timeout.
std_msgs/Header header         # stamp of the last image the person was seen in
uint32 person_id               # tracker id from UnknownPersonEntered
