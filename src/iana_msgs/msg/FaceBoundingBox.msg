# One detected face in image pixel coordinates (origin top-left, x right, y down).
int32 x_min                    # px, left edge (inclusive)
int32 y_min                    # px, top edge (inclusive)
int32 x_max                    # px, right edge (exclusive)
int32 y_max                    # px, bottom edge (exclusive)
float32 confidence             # detector score, 0..1 (1 = certain)
uint32 person_id               # tracker id of the person this face belongs to; 0 = not yet assigned
