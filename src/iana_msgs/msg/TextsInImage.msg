# All texts read in one camera image.
std_msgs/Header header         # stamp and optical frame of the image
uint32 image_width             # px
uint32 image_height            # px
TextInImage[] texts
