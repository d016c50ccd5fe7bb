# A known person came into the camera's view.
std_msgs/Header header         # stamp and optical frame of the image that triggered the event
Person person
sensor_msgs/Image preview_image  # face crop from that image
