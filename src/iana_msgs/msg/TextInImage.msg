# One piece of text read in a camera image.
uint8 KIND_ROOM_NUMBER = 0     # e.g. "5.2C", "5.2H12"
uint8 KIND_NAME_LINE   = 1     # e.g. "Institut für 4D-Technologien"

string text                    # recognised text, UTF-8, after lexicon correction
uint8 kind                     # KIND_ROOM_NUMBER or KIND_NAME_LINE
int32 x_min                    # px, bounding box in the image (x right, y down)
int32 y_min                    # px
int32 x_max                    # px
int32 y_max                    # px
float32 confidence             # recogniser confidence, 0..1
