# A face embedding (dlib ResNet, 128 dimensions; Euclidean distance < ~0.6 means same person).
float32[128] vector            # unit-free embedding components
