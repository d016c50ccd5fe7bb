# All faces detected in one camera image.
std_msgs/Header header         # stamp and optical frame of the image the faces were found in
uint32 image_width             # px, width of that image
uint32 image_height            # px, height of that image
FaceBoundingBox[] faces
