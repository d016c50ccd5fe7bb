# A person IANA knows, with the face embeddings it recognises them by.
uint32 id                      # database id, > 0
string name                    # display name, 1..64 printable characters
FaceVector[] face_vectors      # newest last; at most person_max_feature_vector_count
