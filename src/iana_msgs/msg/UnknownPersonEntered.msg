# An unknown person came into the camera's view; person_id is a tracker id until the person is stored.
std_msgs/Header header         # stamp and optical frame of the image that triggered the event
uint32 person_id               # tracker id, unique while the node runs
sensor_msgs/Image preview_image  # face crop from that image (shown in the UI's name dialog)
FaceVector[] face_vectors      # embeddings collected so far, for storing the person once named
