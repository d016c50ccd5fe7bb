# A door sign located in the map: where it hangs and what it says.
std_msgs/Header header         # frame_id "map"; stamp of the latest sighting
uint32 id                      # stable id, > 0
geometry_msgs/Pose pose        # m; sign centre on the wall, x axis pointing out of the wall into the room/corridor
string room_number             # e.g. "5.2C"; empty if not read
string[] name_lines            # name lines top to bottom, e.g. ["Hochschule für Technik FHNW", "Institut für 4D-Technologien"]
uint32 sightings               # how many readings were fused
float32 confidence             # 0..1, fused recogniser confidence
